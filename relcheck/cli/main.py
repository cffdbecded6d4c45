"""The relcheck command line: show, check, synthesize, certify, simulate, sweep.

Exit codes: 0 holds/certified, 1 violated, 3 unknown, 2 bad input or usage (one clear
message, no traceback), 4 internal error (a solver model that does not replay).
"""
from __future__ import annotations

import argparse
import importlib
import sys

from ..model.errors import InternalError, RelcheckError
from . import sweep as sweep_cli          # light: its handler imports the pipeline lazily


class _Parser(argparse.ArgumentParser):
    def error(self, message):
        self.print_usage(sys.stderr)
        print(f"relcheck: error: {message}", file=sys.stderr)
        raise SystemExit(2)


def _design_arg(p):
    p.add_argument("design", nargs="?", default=None,
                   help="design file (.toml) or embedded name; default: the paper's example (mizoguchi-ushio-2016)")


def _positive(s):
    try:
        v = float(s)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {s!r}") from None
    if not v > 0:
        raise argparse.ArgumentTypeError(f"must be positive: {s!r}")
    return v


def _executor_args(p):
    p.add_argument("--executor", choices=("serial", "fork", "dask"), default=None,
                   help="where independent work runs (default: fork with --jobs > 1); dask needs relcheck[dask]")
    p.add_argument("--scheduler", metavar="ADDRESS", default=None,
                   help="a Dask scheduler, e.g. tcp://HOST:8786 (with --executor dask; default: a LocalCluster)")


def build_parser() -> argparse.ArgumentParser:
    """The argument parser; each command's handler lives in its own module (``COMMANDS``),
    imported only when that command runs (``relcheck show`` never loads the solver)."""
    p = _Parser(prog="relcheck", description=__doc__.splitlines()[0])
    p.add_argument("--version", action="version", version="relcheck 0.1.0")
    sub = p.add_subparsers(dest="cmd", parser_class=_Parser)

    s = sub.add_parser("show", help="summarise a design and its abstractions")
    _design_arg(s)
    s.add_argument("--json", action="store_true")

    c = sub.add_parser("check", help="run the relation obligations (Defs. 2, 3, Sec. 3, side assumptions)")
    _design_arg(c)
    c.add_argument("--only", nargs="+", metavar="ID", help="obligation ids to run")
    c.add_argument("--json", action="store_true", help="print the results as JSON")
    c.add_argument("--smt2", metavar="DIR", help="write every query as SMT-LIB2 into DIR")
    c.add_argument("--timeout", type=_positive, default=60.0, metavar="S", help="per-query timeout in seconds")
    c.add_argument("--engine", choices=("auto", "symbolic", "explicit"), default="auto")
    c.add_argument("--tightest", action="store_true", help="also compute the tightest κ for the claimed β")
    c.add_argument("--quiet", action="store_true", help="no progress on stderr")

    s = sub.add_parser("synthesize", help="synthesise Ŝ_C from the specification and certify the state feedback")
    _design_arg(s)
    s.add_argument("--json", action="store_true")
    s.add_argument("--out", metavar="FILE", help="write the controller automaton Ŝ_C as JSON")
    s.add_argument("--tightest-band", action="store_true",
                   help="also find the smallest δ of the target band |a·ξ − c| ≤ δ that is realisable")

    c = sub.add_parser("certify", help="the whole pipeline: obligations, synthesis, observer, controller, reports")
    _design_arg(c)
    c.add_argument("--out", metavar="DIR", help="write report.json, report.md, smt2/, controller.json, figures/")
    c.add_argument("--force", action="store_true", help="write into a non-empty --out directory")
    c.add_argument("--timeout", type=_positive, default=60.0, metavar="S", help="per-query timeout in seconds")
    c.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes for the closed-loop queries (default: the usable cores, at most 4; "
                        "1: all in this process)")
    _executor_args(c)
    c.add_argument("--strict", action="store_true", help="exit 1 on any violated hypothesis too")
    c.add_argument("--cross-check", choices=("cvc5",), help="re-solve the written queries with cvc5")
    c.add_argument("--quiet", action="store_true")

    sweep_cli.add_parser(sub, _design_arg, _positive, _executor_args)

    m = sub.add_parser("simulate", help="simulate the certified closed loop with random dropouts")
    _design_arg(m)
    m.add_argument("--steps", type=int, default=60)
    m.add_argument("--seed", type=int, default=0)
    m.add_argument("--dropout-rate", type=float, default=0.2, metavar="P")
    m.add_argument("--out", metavar="DIR", default=None)
    m.add_argument("--force", action="store_true")
    return p


COMMANDS = {name: f"relcheck.cli.{name}" for name in ("show", "check", "synthesize", "certify", "simulate", "sweep")}


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not args.cmd:
        parser.print_help()
        return 2
    try:
        return importlib.import_module(COMMANDS[args.cmd]).run(args)
    except InternalError as e:
        print(f"relcheck: INTERNAL ERROR (please report): {e}", file=sys.stderr)
        return e.exit_code
    except RelcheckError as e:
        print(f"relcheck: error: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print("relcheck: interrupted", file=sys.stderr)
        return 130
    except Exception as e:  # a bug: loud, one line, traceback on request
        import os
        if os.environ.get("RELCHECK_DEBUG"):
            raise
        print(f"relcheck: INTERNAL ERROR (please report; RELCHECK_DEBUG=1 shows the traceback): "
              f"{type(e).__name__}: {e}", file=sys.stderr)
        return 4


if __name__ == "__main__":
    raise SystemExit(main())
