"""The relation obligations' entry points under their former module name (kept while the
README's examples and saved scripts move to relcheck.obligations.def2 / def3 /
relation / output_condition)."""
from .def2 import acsr_init, acsr_step
from .def3 import acasr_init, acasr_step
from .output_condition import output_consistency
from .relation import monotone

__all__ = ["acasr_step", "acasr_init", "acsr_step", "acsr_init", "monotone", "output_consistency"]
