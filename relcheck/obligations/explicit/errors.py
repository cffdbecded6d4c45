"""The explicit engine's error: a design shape without an exact closed form."""
from __future__ import annotations

from ...model.errors import RelcheckError


class ExplicitUnsupported(RelcheckError):
    """The explicit engine has no exact closed form for this design's shape."""
