"""``relcheck show``: a summary of a design and its abstractions."""
from __future__ import annotations

import json

from ..io.loader import load_design
from ..io.summary import design_summary, format_summary
from .budget import require, tables_for


def run(args) -> int:
    """``relcheck show``: the design's summary (:mod:`relcheck.io.summary`), as text or JSON."""
    d = load_design(args.design)
    require(d, tables_for("show", d), getattr(args, "max_memory", None),
            "Coarsen η of that abstraction (halving η on one axis halves its cells), or give a larger "
            "--max-memory if the machine has it.")
    summ = design_summary(d)
    print(json.dumps(summ, indent=2) if args.json else format_summary(summ))
    return 0
