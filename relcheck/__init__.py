"""relcheck: a formal relation checker with an SMT backend (Z3) for output-feedback
symbolic control (Mizoguchi & Ushio, V2CPS 2016).

Public API (explicit, no star imports)::

    from relcheck import load_design, build_abstraction, CheckContext, run_obligations
"""
from .systems.abstraction import build_abstraction
from .io.loader import load_design, parse_design
from .obligations.catalogue import CATALOGUE, run_obligations
from .obligations.context import CheckContext, Options

__version__ = "0.1.0"
__all__ = ["load_design", "parse_design", "build_abstraction", "CheckContext", "Options",
           "run_obligations", "CATALOGUE", "__version__"]
