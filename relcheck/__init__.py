"""relcheck: a formal relation checker with an SMT backend (Z3) for output-feedback
symbolic control (Mizoguchi & Ushio, V2CPS 2016).

Public API (explicit, no star imports)::

    from relcheck import load_design, build_abstraction, CheckContext, run_obligations

The names are loaded on first use (PEP 562): importing ``relcheck`` (which every
``relcheck.*`` import does first) loads neither numpy nor z3, so that the command line
installs its Ctrl-C handling before any heavy import.
"""
from importlib import import_module

__version__ = "0.1.0"
_API = {"load_design": "relcheck.io.loader", "parse_design": "relcheck.io.loader",
        "build_abstraction": "relcheck.systems.abstraction", "CheckContext": "relcheck.obligations.context",
        "Options": "relcheck.obligations.context", "run_obligations": "relcheck.obligations.catalogue",
        "CATALOGUE": "relcheck.obligations.catalogue"}
__all__ = [*_API, "__version__"]


def __getattr__(name):
    if name in _API:
        value = getattr(import_module(_API[name]), name)
        globals()[name] = value
        return value
    raise AttributeError(f"module 'relcheck' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_API))
