"""The relcheck command line: show, check, synthesize, certify, simulate, export-c, sweep.

Exit codes: 0 holds/certified, 1 violated, 3 unknown, 2 bad input, usage or environment
(one clear line, no traceback), 4 internal error (a bug: please report), 130 interrupted
(Ctrl-C), 141 standard output closed early (``relcheck show | head -1``: quiet, as Unix
tools are).
"""
from __future__ import annotations

import os
import signal
import sys

# Nothing heavy is imported above this line: the interrupt handling of main() is in
# place before numpy, z3 or any command module is loaded (a Ctrl-C during those imports
# is an ordinary KeyboardInterrupt inside main's try).

MAX_TIMEOUT_S = 10 ** 6            # z3 takes the timeout as an unsigned number of ms
MAX_JOBS = 64


def _err_line(text) -> str:
    from ..io.safe_text import one_line
    return f"relcheck: error: {one_line(text)}"


def _design_arg(p):
    p.add_argument("design", nargs="?", default=None,
                   help="design file (.toml) or embedded name; default: the paper's example (mizoguchi-ushio-2016)")


def _timeout(s):
    import argparse
    import math
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number of seconds: {s!r}") from None
    if not math.isfinite(v) or not 0 < v <= MAX_TIMEOUT_S:
        raise argparse.ArgumentTypeError(f"must be a finite number of seconds in (0, {MAX_TIMEOUT_S}]: {s!r}")
    return v


def _int_in(lo: int, hi: int, what: str):
    def parse(s):
        import argparse
        s = s.strip()
        if len(s) > 40 or not s.lstrip("+-").isdigit():
            raise argparse.ArgumentTypeError(f"not an integer: {s[:40]!r}")
        v = int(s)
        if not lo <= v <= hi:
            raise argparse.ArgumentTypeError(f"{what} must lie in [{lo}, {hi}] (got {v})")
        return v
    return parse


def _probability(s):
    import argparse
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {s!r}") from None
    if not 0.0 <= v <= 1.0:          # also refuses nan
        raise argparse.ArgumentTypeError(f"must lie in [0, 1]: {s!r}")
    return v


def _jobs(s):
    """``--jobs N``: N ≥ 1; more than the usable cores is clamped to them (the result is
    the same for every N; only the speed depends on it, and a script written on a large
    machine keeps working on a small one)."""
    from ..runtime.executor import default_jobs
    n = _int_in(1, 10 ** 9, "--jobs")(s)
    return min(n, default_jobs(cap=MAX_JOBS))


def _max_memory(p):
    from .budget import parse_size
    p.add_argument("--max-memory", type=parse_size, default=None, metavar="SIZE",
                   help="memory budget for the transition tables (512M, 4G, ...; default: 3/4 of the available "
                        "memory); a design over it is refused before any work")


def _executor_args(p):
    p.add_argument("--executor", choices=("serial", "fork", "dask"), default=None,
                   help="where independent work runs (default: fork with --jobs > 1); dask needs relcheck[dask]")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="a Dask scheduler, e.g. tcp://HOST:8786 (with --executor dask; default: a LocalCluster)")


def build_parser():
    """The argument parser; each command's handler lives in its own module (``COMMANDS``),
    imported only when that command runs (``relcheck show`` never loads the solver)."""
    import argparse

    class _Parser(argparse.ArgumentParser):
        def error(self, message):
            print(f"{_err_line(message)} (see `{self.prog} --help`)", file=sys.stderr)
            raise SystemExit(2)

    from ..pipeline.simulate import MAX_SEED, MAX_STEPS
    p = _Parser(prog="relcheck", description=__doc__.splitlines()[0])
    p.add_argument("--version", action="version", version="relcheck 0.1.0")
    sub = p.add_subparsers(dest="cmd", parser_class=_Parser)

    s = sub.add_parser("show", help="summarise a design and its abstractions")
    _design_arg(s)
    s.add_argument("--json", action="store_true")
    _max_memory(s)

    c = sub.add_parser("check", help="run the relation obligations (Defs. 2, 3, Sec. 3, side assumptions)")
    _design_arg(c)
    c.add_argument("--only", nargs="+", metavar="ID", help="obligation ids to run")
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--smt2", metavar="DIR", help="write every query as SMT-LIB2 into DIR (replaced as a whole: docs/output.md)")
    c.add_argument("--force", action="store_true", help="replace a --smt2 directory relcheck did not create")
    c.add_argument("--timeout", type=_timeout, default=60.0, metavar="S",
                   help=f"per-query timeout in seconds (0 < S ≤ {MAX_TIMEOUT_S})")
    c.add_argument("--engine", choices=("auto", "symbolic", "explicit"), default="auto")
    c.add_argument("--tightest", action="store_true", help="also compute the tightest κ for the claimed β")
    c.add_argument("--quiet", action="store_true", help="no progress on stderr")
    _max_memory(c)

    s = sub.add_parser("synthesize", help="synthesise Ŝ_C from the specification and certify the state feedback")
    _design_arg(s)
    s.add_argument("--json", action="store_true")
    s.add_argument("--out", metavar="FILE", help="write the controller automaton Ŝ_C as JSON")
    s.add_argument("--force", action="store_true", help="replace an existing --out FILE")
    s.add_argument("--tightest-band", action="store_true",
                   help="also find the smallest δ of the target band |a·ξ − c| ≤ δ that is realisable")
    _max_memory(s)

    c = sub.add_parser("certify", help="the whole pipeline: obligations, synthesis, observer, controller, reports")
    _design_arg(c)
    c.add_argument("--out", metavar="DIR", help="write report.json, report.md, smt2/, controller.json, sc.json, figures/ "
                                                "(DIR is replaced as a whole when the run is complete: docs/output.md)")
    c.add_argument("--force", action="store_true", help="replace an --out directory relcheck did not create")
    c.add_argument("--timeout", type=_timeout, default=60.0, metavar="S",
                   help=f"per-query timeout in seconds (0 < S ≤ {MAX_TIMEOUT_S})")
    c.add_argument("--jobs", type=_jobs, default=None, metavar="N",
                   help="worker processes for the closed-loop queries (default: the usable cores, at most 4; "
                        "1: all in this process; N ≥ 1, and more than the usable cores is clamped to them: "
                        "the results never depend on N)")
    _executor_args(c)
    c.add_argument("--strict", action="store_true", help="exit 1 on any violated hypothesis too")
    c.add_argument("--cross-check", choices=("cvc5",), help="re-solve the written queries with cvc5")
    c.add_argument("--quiet", action="store_true")
    _max_memory(c)

    from . import sweep as sweep_cli          # light: its handler imports the pipeline lazily
    sweep_cli.add_parser(sub, _design_arg, _timeout, _executor_args)

    m = sub.add_parser("simulate", help="simulate the certified closed loop with random dropouts")
    _design_arg(m)
    m.add_argument("--steps", type=_int_in(0, MAX_STEPS, "--steps"), default=60,
                   help=f"closed-loop steps, 0 ≤ N ≤ {MAX_STEPS} (the exact plant state grows with every step)")
    m.add_argument("--seed", type=_int_in(0, MAX_SEED, "--seed"), default=0, help="0 ≤ S ≤ 2^64 − 1")
    m.add_argument("--dropout-rate", type=_probability, default=0.2, metavar="P")
    m.add_argument("--out", metavar="DIR", default=None,
                   help="write trace.csv and the figures (default: ./simulation; replaced as a whole: docs/output.md)")
    m.add_argument("--force", action="store_true", help="replace an --out directory relcheck did not create")
    m.add_argument("--permissive", action="store_true",
                   help="run the permissive output-feedback controller instead of the deployed one")
    _max_memory(m)

    x = sub.add_parser("export-c", help="write a saved deployed controller (controller.json) as C99 files")
    x.add_argument("controller", metavar="CONTROLLER.json", help="DIR/deployed/controller.json of `relcheck certify --out DIR`")
    x.add_argument("--out", metavar="DIR", required=True, help="write controller.c, controller.h and controller.json here")
    x.add_argument("--force", action="store_true", help="write into a non-empty --out directory")
    return p


COMMANDS = {name: f"relcheck.cli.{name}" for name in ("show", "check", "synthesize", "certify", "simulate", "sweep")}
COMMANDS["export-c"] = "relcheck.cli.export_c"


def _stdout_closed() -> int:
    """The reader of standard output went away (``| head -1``): stop quietly.  Standard
    output is pointed at /dev/null so that the final flush cannot fail again."""
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
        os.close(devnull)
    except (OSError, ValueError, AttributeError):
        pass
    return 128 + signal.SIGPIPE if hasattr(signal, "SIGPIPE") else 1


def _reap_children():
    """Kill and reap every child process still there (a pool worker forked while the
    interrupt arrived is known to nobody: ``multiprocessing.Pool`` drops the workers it
    was creating on a KeyboardInterrupt).  Linux lists them in /proc; elsewhere only the
    ones that already ended are reaped."""
    import glob
    pids = set()
    for f in glob.glob(f"/proc/{os.getpid()}/task/*/children"):
        try:
            with open(f) as fh:
                pids.update(int(x) for x in fh.read().split())
        except (OSError, ValueError):
            pass
    for pid in pids:
        try:
            os.kill(pid, signal.SIGKILL)
        except OSError:
            pass
    for pid in pids:
        try:
            os.waitpid(pid, 0)
        except OSError:
            pass
    while True:
        try:
            pid, _ = os.waitpid(-1, os.WNOHANG)
        except OSError:
            return
        if pid == 0:
            return


def _interrupted(hard_exit: bool) -> int:
    """Ctrl-C: one line, exit 130.  By now the commands' ``finally`` blocks have killed
    their helper processes.  As a program, leave at once with ``os._exit``: the
    interpreter's shutdown would otherwise collect half-torn-down z3 contexts and print
    an ``AttributeError`` from ``Context.__del__``."""
    try:
        signal.signal(signal.SIGINT, signal.SIG_IGN)     # a second Ctrl-C cannot interrupt this
    except (ValueError, OSError):                         # not the main thread
        pass
    try:
        print("relcheck: interrupted", file=sys.stderr, flush=True)
    except (OSError, ValueError):
        pass
    if hard_exit:
        _reap_children()
        for f in (sys.stdout, sys.stderr):
            try:
                f.flush()
            except (OSError, ValueError):
                pass
        os._exit(130)
    return 130


def main(argv=None) -> int:
    """Run one command.  ``argv=None`` means the process's own arguments: main is then
    the program, and an interrupt ends the process at once (exit 130)."""
    hard_exit = argv is None
    try:
        try:
            # from here on Ctrl-C is a KeyboardInterrupt (the __main__ modules install an
            # early handler); a SIGINT ignored from the start (a background job) stays ignored
            if hard_exit and signal.getsignal(signal.SIGINT) is not signal.SIG_IGN:
                signal.signal(signal.SIGINT, signal.default_int_handler)
            if hard_exit:     # the last line of defence: nothing printed can drive the terminal
                from ..io.safe_text import TerminalWriter
                sys.stdout, sys.stderr = TerminalWriter(sys.stdout), TerminalWriter(sys.stderr)
            code = _run(argv)
        finally:
            if hard_exit:     # the work is done (or failing): a late Ctrl-C changes nothing
                signal.signal(signal.SIGINT, signal.SIG_IGN)
                _skip_the_last_collection()
        return code
    except KeyboardInterrupt:
        return _interrupted(hard_exit)
    except BrokenPipeError:
        return _stdout_closed()


def _skip_the_last_collection() -> None:
    """The interpreter's exit collects every tracked object once more for reference cycles
    (0.1–0.2 s once distributed, sympy and z3 are loaded) before the process ends; frozen
    objects are left out of it.  Everything relcheck writes is closed before this point
    (relcheck.io.outdir commits --out), objects freed by their last reference are still
    finalized, and the exit handlers and the flushing of stdout and stderr still run."""
    import gc
    gc.freeze()


def _run(argv) -> int:
    import importlib

    from ..model.errors import InternalError, RelcheckError
    parser = build_parser()
    args = parser.parse_args(argv)
    if not args.cmd:
        print(_err_line("no command given; one of " + ", ".join(COMMANDS) + " (see `relcheck --help`)"),
              file=sys.stderr)
        return 2
    try:
        return importlib.import_module(COMMANDS[args.cmd]).run(args)
    except (KeyboardInterrupt, BrokenPipeError):
        raise
    except InternalError as e:
        from ..io.safe_text import one_line
        print(f"relcheck: INTERNAL ERROR (please report): {one_line(e)}", file=sys.stderr)
        return e.exit_code
    except RelcheckError as e:
        print(_err_line(e), file=sys.stderr)
        return e.exit_code
    except MemoryError:
        print(_err_line("out of memory; coarsen η or lower --max-memory so that the estimate refuses the design "
                        "before the work starts"), file=sys.stderr)
        return 2
    except OSError as e:   # the environment: a full disk, a vanished file, a permission
        print(_err_line(f"{e.strerror or type(e).__name__}{': ' + str(e.filename) if e.filename else ''}"),
              file=sys.stderr)
        return 2
    except Exception as e:  # a bug: loud, one line, traceback on request
        if os.environ.get("RELCHECK_DEBUG"):
            raise
        from ..io.safe_text import one_line
        print(f"relcheck: INTERNAL ERROR (please report; RELCHECK_DEBUG=1 shows the traceback): "
              f"{type(e).__name__}: {one_line(e)}", file=sys.stderr)
        return 4


if __name__ == "__main__":
    raise SystemExit(main())
