"""``relcheck show``: a summary of a design and its abstractions."""
from __future__ import annotations

import json
from ..io.loader import load_design
from ..io.summary import design_summary, format_summary


def run(args) -> int:
    d = load_design(args.design)
    summ = design_summary(d)
    print(json.dumps(summ, indent=2) if args.json else format_summary(summ))
    return 0
