"""The relcheck command line: show, check, synthesize, certify, simulate.

Exit codes: 0 holds/certified, 1 violated, 3 unknown, 2 bad input or usage (one clear
message, no traceback), 4 internal error (a solver model that does not replay).
"""
from __future__ import annotations

import argparse
import json
import sys

from ..model.errors import InternalError, RelcheckError
from ..pipeline.progress import Progress

EXIT = {"holds": 0, "certified": 0, "violated": 1, "unknown": 3}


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


def build_parser() -> argparse.ArgumentParser:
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
    from .commands import add_parsers
    add_parsers(sub, _design_arg, _positive)
    return p


def _cmd_show(args) -> int:
    from ..io.loader import load_design
    from ..io.summary import design_summary, format_summary
    d = load_design(args.design)
    summ = design_summary(d)
    print(json.dumps(summ, indent=2) if args.json else format_summary(summ))
    return 0


def _cmd_check(args) -> int:
    from ..io.loader import load_design
    from ..obligations.catalogue import BY_ID, run_obligations
    from ..obligations.context import CheckContext, Options
    from ..obligations.result import combine
    from ..io.report import results_table, write_smt2
    d = load_design(args.design)
    if args.only:
        bad = [i for i in args.only if i not in BY_ID]
        if bad:
            raise RelcheckError(f"--only: unknown obligation id {bad[0]!r}; known: {', '.join(BY_ID)}")
    ctx = CheckContext(d, Options(timeout_s=args.timeout, engine=args.engine, keep_smt2=bool(args.smt2)))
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
    if args.smt2:
        write_smt2(args.smt2, results)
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


def main(argv=None) -> int:
    parser = build_parser()
    args = parser.parse_args(argv)
    if not args.cmd:
        parser.print_help()
        return 2
    handler = {"show": _cmd_show, "check": _cmd_check}
    extra = _extra_commands()
    handler.update(extra)
    try:
        return handler[args.cmd](args)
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


def _extra_commands():
    """Commands registered by later pipeline stages (synthesize, certify, simulate)."""
    out = {}
    try:
        from .commands import COMMANDS
        out.update(COMMANDS)
    except ImportError:
        pass
    return out


if __name__ == "__main__":
    raise SystemExit(main())
