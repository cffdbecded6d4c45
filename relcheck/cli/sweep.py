"""``relcheck sweep``: certify or check every combination of design settings."""
from __future__ import annotations

import contextlib
import sys

from ..io.outdir import OutputDir
from ..model.errors import UsageError
from ..pipeline.progress import Progress
from .exits import EXIT


def add_parser(sub, design_arg, positive, executor_args):
    """Add the ``sweep`` subcommand and its options to ``sub`` (docs/distributed.md, *Sweeps*)."""
    w = sub.add_parser("sweep", help="certify or check every combination of design settings (--set KEY=V1,V2,…)")
    design_arg(w)
    w.add_argument("--set", action="append", required=True, metavar="KEY=V1,V2,…",
                   help="a dotted key path of the design and its values, e.g. abstractions.o.eta=1/10,1/20 (repeatable)")
    w.add_argument("--command", choices=("certify", "check"), default="certify")
    w.add_argument("--out", metavar="DIR", help="write sweep.md, sweep.csv, sweep.json, sweep.png")
    w.add_argument("--force", action="store_true", help="replace an --out directory relcheck did not create")
    w.add_argument("--timeout", type=positive, default=60.0, metavar="S", help="per-query timeout in seconds")
    w.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="combinations in parallel (default: the usable cores; with dask: the LocalCluster's workers)")
    executor_args(w)
    w.add_argument("--no-tightest", action="store_true", help="skip the tightest-κ search per combination")
    w.add_argument("--quiet", action="store_true")
    return w


def _progress(prog, n):
    """One progress line per combination as it is done: how many are done, the
    combination, its verdict and its time (or why its task failed)."""
    done = [0]

    def on_row(job, row):
        done[0] += 1
        label = ", ".join(f"{k}={v}" for k, v in job.assignment)
        how = f"{row['seconds']:.1f} s" if row.get("seconds") is not None else row.get("reason", "")
        prog(f"{done[0]}/{n} done: #{job.index + 1} {label}: {row['verdict']} ({how})", stage="sweep")
    return on_row


def run(args) -> int:
    """``relcheck sweep``: validate every combination, run them on the executor, write the table."""
    from ..runtime.executor import default_jobs, make_executor
    from ..pipeline.sweep import exit_verdict, execute, parse_set, plan
    from ..pipeline.sweep_table import markdown, preload_plot, write_sweep
    settings = [parse_set(s) for s in args.set]
    source, jobs = plan(args.design, settings, command=args.command, timeout_s=args.timeout,
                        tightest=not args.no_tightest)           # every variant validated before anything runs
    if args.jobs is not None and args.jobs < 1:
        raise UsageError(f"--jobs must be ≥ 1 (got {args.jobs})")
    prog = Progress(not args.quiet)
    n_jobs = args.jobs if args.jobs is not None else (None if args.executor == "dask" else default_jobs())
    # --out is locked and staged before the work starts (relcheck.io.outdir, docs/output.md)
    od = OutputDir(args.out, force=args.force, command="sweep", protect=[args.design]) if args.out else None
    with od if od is not None else contextlib.nullcontext():
        with make_executor(n_jobs, kind=args.executor or "fork", scheduler=args.scheduler) as ex:
            ex.start(wait=False)         # a LocalCluster starts in the background: the first tasks wait for it
            prog(f"{len(jobs)} combinations on {ex.kind} ({ex.jobs} worker(s))", stage="sweep")
            plot_import = None
            if od is not None and ex.remote:       # the combinations run elsewhere; this process only waits
                ex.start()                         # (for the cluster, whose start imports on this process's threads)
                if not ex.forks_this_process:
                    plot_import = preload_plot()
            sweep = execute(source, jobs, ex, settings, on_row=_progress(prog, len(jobs)))
            if plot_import is not None:
                plot_import.join()
        if od is not None:
            files, note = write_sweep(od.staging, sweep)
            od.commit()
            prog(f"wrote {', '.join(f.name for f in files)} in {args.out}", stage="sweep")
            if note:
                print(f"relcheck: {note}", file=sys.stderr)
    print(markdown(sweep), end="")
    errors = [r for r in sweep.rows if r.get("error") == "InternalError"]
    if errors:
        print(f"relcheck: INTERNAL ERROR (please report) in combination {errors[0]['index'] + 1}: "
              f"{errors[0]['reason']}", file=sys.stderr)
        return 4
    return EXIT[exit_verdict(sweep)]
