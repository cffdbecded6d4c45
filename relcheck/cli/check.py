"""``relcheck check``: the relation obligations (Defs. 2, 3, Sec. 3, side assumptions)."""
from __future__ import annotations

import contextlib
import json

from ..model.errors import RelcheckError
from .budget import over_budget, require, size_text, tables_for
from .exits import EXIT
from ..pipeline.progress import Progress
from ..io.loader import load_design
from ..io.outdir import OutputDir
from ..io.report import results_table, write_smt2
from ..obligations.catalogue import BY_ID, CATALOGUE, run_obligations
from ..obligations.context import CheckContext, Options
from ..obligations.result import UNKNOWN, Result, combine

TABLE_ONLY = "side.uniform-input-r"     # reads Û(x̂) from the c-abstraction's table under every engine


def _budgeted(d, args) -> tuple[list[str] | None, Result | None]:
    """The obligations to run within the memory budget.  With ``--engine symbolic`` no
    relation step builds a table; only side.uniform-input-r reads the c-abstraction's
    table, and when that does not fit it is reported unknown (never holds) instead of
    refusing the run.  Otherwise a design over budget is refused before any work."""
    mm = getattr(args, "max_memory", None)
    selected = [o.id for o in CATALOGUE if not args.only or o.id in args.only]
    if args.engine == "symbolic":
        got = over_budget(d, tables_for("check", d, "symbolic", selected), mm)
        if got is None:
            return args.only, None
        _, need, have, why = got
        skipped = Result(TABLE_ONLY, BY_ID[TABLE_ONLY].reference, "", UNKNOWN, engine="exact", route="not run",
                         reason=f"not run: it reads the enabled inputs from the c-abstraction's transition table, "
                                f"about {size_text(need)}, beyond the memory budget of {size_text(have)} ({why})")
        return [i for i in selected if i != TABLE_ONLY], skipped
    require(d, tables_for("check", d, args.engine, selected), mm,
            "Coarsen η, or run `relcheck check --engine symbolic`, which builds no transition table for the "
            "relation steps.")
    return args.only, None


def run(args) -> int:
    """``relcheck check``: the catalogue's obligations (or ``--only``), the table or JSON, the
    queries in ``--smt2``, and the exit code of their conjunction."""
    d = load_design(args.design)
    if args.only:
        bad = [i for i in args.only if i not in BY_ID]
        if bad:
            raise RelcheckError(f"--only: unknown obligation id {bad[0]!r}; known: {', '.join(BY_ID)}")
    only, skipped = _budgeted(d, args)
    # --smt2 DIR is locked and staged before the work starts (relcheck.io.outdir, docs/output.md)
    od = OutputDir(args.smt2, force=getattr(args, "force", False), option="--smt2", command="check",
                   protect=[args.design]) \
        if args.smt2 else None
    with od if od is not None else contextlib.nullcontext():
        ctx = CheckContext(d, Options(timeout_s=args.timeout, engine=args.engine, keep_smt2=od is not None))
        prog = Progress(not args.quiet and not args.json)
        prog("building abstractions", stage="check")
        ctx.grids
        results = run_obligations(ctx, only, progress=lambda i: prog(i)) if only != [] else []
        if skipped is not None:
            skipped.statement = BY_ID[TABLE_ONLY].render(ctx)
            order = [o.id for o in CATALOGUE]
            results.append(skipped)
            results.sort(key=lambda r: order.index(r.id))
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
