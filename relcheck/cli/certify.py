"""``relcheck certify``: the whole pipeline and its reports."""
from __future__ import annotations

import contextlib
import sys

from ..model.errors import UsageError
from ..io.outdir import OutputDir
from .budget import require, tables_for
from .exits import EXIT
from ..pipeline.progress import Progress
from ..io.loader import load_design
from ..io.report import write_certification, results_table
from ..io.safe_text import one_line
from ..obligations.context import Options
from ..pipeline.certify import certify
from ..runtime.executor import make_executor


WAY_OUT = ("Coarsen η of that abstraction (halving η on one axis halves its cells); "
           "`relcheck check --engine symbolic` checks the relations without building the tables.")


def run(args) -> int:
    """``relcheck certify``: the pipeline (:func:`relcheck.pipeline.certify.certify`), the
    reports in ``--out`` and the exit code of the overall verdict (0, 1, 3)."""
    d = load_design(args.design)
    require(d, tables_for("certify", d), getattr(args, "max_memory", None), WAY_OUT)
    prog = Progress(not args.quiet)
    workers = args.jobs                       # --executor dask: the LocalCluster's size (None: the usable cores)
    if args.jobs is None:
        from ..runtime.executor import default_jobs
        args.jobs = default_jobs()
    if args.jobs < 1:                      # the parser refuses it; here for callers of run()
        raise UsageError(f"--jobs must be ≥ 1 (got {args.jobs})")
    # --out is locked and staged before the work starts (relcheck.io.outdir, docs/output.md)
    od = OutputDir(args.out, force=args.force, command="certify", protect=[args.design]) \
        if args.out else None
    cert = None
    with od if od is not None else contextlib.nullcontext():
        if od is not None and od.recovered:
            print(f"relcheck: {args.out}: repaired what a killed run left behind ({od.recovered})", file=sys.stderr)
        try:
            if args.executor == "serial":
                args.jobs = 1
            with make_executor(workers if args.executor == "dask" else args.jobs, kind=args.executor,
                               scheduler=args.scheduler, local_jobs=args.jobs) as ex:
                cert = certify(d, Options(timeout_s=args.timeout, keep_smt2=od is not None), progress=prog,
                               jobs=args.jobs, figures_dir=None if od is None else od.staging / "figures", executor=ex)
            cert.extra["executor"] = ex.describe()
            if args.cross_check:
                from ..pipeline.crosscheck import cross_check
                prog("cvc5", stage="cross-check")
                cert.extra["cross_check"] = cross_check(cert)
            if od is not None:
                prog(f"writing {one_line(args.out)}", stage="report")
                write_certification(cert, od.staging, run_id=od.run_id)
                od.commit()
        except BaseException:
            if cert is not None and cert.figure_worker is not None:
                cert.figure_worker.cancel()   # it draws into the staging directory that is being removed
            raise
    return _summary(cert, d, args)


def _summary(cert, d, args) -> int:
    print(results_table(cert.results))
    s = cert.sizes
    if s:
        paper = d.source == "mizoguchi-ushio-2016"
        if "observer_states" in s:
            print(f"\nsizes: Ŝ {s['c_abstraction_states']} states, Š {s['o_abstraction_states']}, Ŝ_C {s['spec_states']}, "
                  f"observer {s['observer_states']}{' (paper: 10)' if paper else ''}, "
                  f"controller {s['controller_states']}{' (paper: 27)' if paper else ''}"
                  + (f", deployed {s['deployed_controller_states']}" if s.get("deployed_controller_states") is not None else ""))
        else:
            print(f"\nsizes: Ŝ {s['c_abstraction_states']} states, {s['c_abstraction_transitions']} transitions; "
                  f"winning domain {s.get('winning_states')} states; Ŝ_C {s['spec_states']} (state feedback)")
    print(f"verdict: {cert.verdict} — {one_line(cert.basis)}")
    code = EXIT[cert.verdict]
    if args.strict and code == 0 and any(r.verdict == "violated" for r in cert.results):
        code = 1
    cc = cert.extra.get("cross_check")
    if cc and cc.get("disagreements"):
        print(f"relcheck: INTERNAL ERROR: cvc5 disagrees with z3 on {len(cc['disagreements'])} quer(ies); "
              "see extra.cross_check in report.json", file=sys.stderr)
        return 4
    if cc and cc.get("agree"):
        print(f"cross-check: cvc5 agrees on every query ({cc.get('queries', '?')} re-solved)")
    elif cc:
        print("cross-check: cvc5 could not decide every query (see extra.cross_check); the verdict is z3's")
    return code
