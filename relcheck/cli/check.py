"""``relcheck check``: the relation obligations (Defs. 2, 3, Sec. 3, side assumptions)."""
from __future__ import annotations

import contextlib
import json

from ..model.errors import RelcheckError
from .exits import EXIT
from ..pipeline.progress import Progress
from ..io.loader import load_design
from ..io.outdir import OutputDir
from ..io.report import results_table, write_smt2
from ..obligations.catalogue import BY_ID, run_obligations
from ..obligations.context import CheckContext, Options
from ..obligations.result import combine


def run(args) -> int:
    d = load_design(args.design)
    if args.only:
        bad = [i for i in args.only if i not in BY_ID]
        if bad:
            raise RelcheckError(f"--only: unknown obligation id {bad[0]!r}; known: {', '.join(BY_ID)}")
    # --smt2 DIR is locked and staged before the work starts (relcheck.io.outdir, docs/output.md)
    od = OutputDir(args.smt2, force=getattr(args, "force", False), option="--smt2", command="check",
                   protect=[args.design]) \
        if args.smt2 else None
    with od if od is not None else contextlib.nullcontext():
        ctx = CheckContext(d, Options(timeout_s=args.timeout, engine=args.engine, keep_smt2=od is not None))
        prog = Progress(not args.quiet and not args.json)
        prog("building abstractions", stage="check")
        ctx.grids
        results = run_obligations(ctx, args.only, progress=lambda i: prog(i))
        params = {}
        if args.tightest:
            from ..obligations.tightest import tightest_parameters
            prog("tightest parameters")
            params = tightest_parameters(ctx)
        verdict = combine(r.verdict for r in results)
        if od is not None:
            write_smt2(od.staging, results)
            od.commit()
    if args.json:
        print(json.dumps({"design": d.title, "verdict": verdict,
                          "obligations": [r.to_json() for r in results], "parameters": params}, indent=2))
    else:
        print(results_table(results))
        if params:
            from ..io.report import parameters_text
            print(parameters_text(params))
        print(f"\noverall: {verdict}")
    return EXIT[verdict]
