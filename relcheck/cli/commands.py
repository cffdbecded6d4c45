"""CLI handlers of the pipeline commands: synthesize, certify, simulate."""
from __future__ import annotations

import json
from pathlib import Path

from ..model.errors import UsageError
from ..pipeline.progress import Progress

EXIT = {"holds": 0, "certified": 0, "violated": 1, "unknown": 3}


def _prepare_out(path, force: bool) -> Path:
    """Create DIR; refuse a non-empty directory relcheck did not create unless --force."""
    d = Path(path)
    if d.exists() and not d.is_dir():
        raise UsageError(f"--out {path}: exists and is not a directory")
    if d.exists() and any(d.iterdir()) and not (d / ".relcheck").exists() and not force:
        raise UsageError(f"--out {path}: directory is not empty and was not created by relcheck; "
                         "use --force to write into it")
    d.mkdir(parents=True, exist_ok=True)
    (d / ".relcheck").write_text("written by relcheck\n", encoding="utf-8")
    return d


def cmd_synthesize(args) -> int:
    from ..io.loader import load_design
    from ..obligations.context import CheckContext
    from ..obligations.finite import check_restrictive_rc, check_spec_asr
    from ..obligations.catalogue import BY_ID
    from ..io.report import atomic_write, results_table
    from ..synthesis.fixpoints import build_sc, synthesize_spec
    from ..pipeline.certify import Certification
    from ..obligations.thm1 import composed_reachable, thm1_state_feedback
    d = load_design(args.design)
    if d.controller.specification is None:
        raise UsageError("the design has no [controller.specification]")
    ctx = CheckContext(d)
    g = ctx.relation("c").grid
    res = synthesize_spec(g, d.controller.specification)
    sc = build_sc(g, res)
    cert = Certification(d, ctx, sc=sc, synthesis=res)
    results = [BY_ID[i].run(ctx) for i in ("c.acasr.monotone", "c.acasr.init", "c.acasr.step")]
    cert.results = results
    if sc.n_states:
        cert.results += [check_spec_asr(sc, g), check_restrictive_rc(sc, g)]
        cert.results.append(thm1_state_feedback(ctx, cert))
    out = {"specification": d.controller.specification.kind, "winning_states": res.n_winning,
           "realisable": res.realisable, "losing_initial": [g.describe_state(int(x)) for x in res.losing_initial],
           "controller_states": sc.n_states, "controller_transitions": sc.n_transitions,
           "S_C_states": composed_reachable(sc, g)[2] if sc.n_states else 0, "obligations": [r.to_json() for r in cert.results[3:]]}
    if args.tightest_band:
        out["tightest_band"] = _tightest_band(g, d.controller.specification)
    if args.out:
        atomic_write(args.out, json.dumps(sc.to_json(), indent=1))
    if args.json:
        print(json.dumps(out, indent=2))
    else:
        print(f"specification: {out['specification']}; winning domain: {res.n_winning} of {g.system.n_states} states; "
              f"realisable: {res.realisable}")
        if not res.realisable:
            print("losing initial states: " + ", ".join(f"{s['mode']} {s['point']}" for s in out["losing_initial"]))
        print(f"Ŝ_C (reachable): {sc.n_states} states, {sc.n_transitions} transitions; S_C = Ŝ_C ×_R̂C Ŝ has {out['S_C_states']} reachable states (R̂_C is the identity)")
        print(results_table(cert.results[3:]))
        if "tightest_band" in out:
            tb = out["tightest_band"]
            print(f"tightest band: {tb['text']}")
    if not res.realisable:
        return 1
    from ..obligations.result import combine
    return EXIT[combine(r.verdict for r in cert.results[3:])]


def _tightest_band(grid, spec) -> dict:
    """The smallest δ for which the specification, with its target band |a·ξ − c| ≤ δ
    (c the centre of the target's single constraint), is realisable (exact search over
    the distinct values of the cells)."""
    from ..model.numbers import fmt, to_json_number
    from ..systems.spec import band_candidates, band_region
    from ..synthesis.fixpoints import tightest_band
    t = spec.target
    if t is None or len(t.constraints) != 1 or t.constraints[0].lo is None or t.constraints[0].hi is None:
        raise UsageError("--tightest-band needs a target with one two-sided constraint {a, lo, hi}")
    con = t.constraints[0]
    centre = (con.lo + con.hi) / 2
    band = tightest_band(grid, lambda dl: band_region(con.a, centre, dl, t.modes), band_candidates(grid, con.a, centre),
                         kind=spec.kind, safe=spec.safe)
    if band.delta is None:
        return {"delta": None, "text": f"no band around {fmt(centre)} makes the {spec.kind} specification realisable"}
    return {"delta": to_json_number(band.delta), "centre": to_json_number(centre),
            "text": f"δ = {fmt(band.delta)} around {fmt(centre)}: {fmt(centre - band.delta)} ≤ a·ξ ≤ {fmt(centre + band.delta)}"
                    f" (state feedback; the output-feedback controller may need more)"}


def cmd_certify(args) -> int:
    from ..pipeline.certify import certify
    from ..io.loader import load_design
    from ..obligations.context import Options
    from ..io.report import write_certification, results_table
    d = load_design(args.design)
    out = _prepare_out(args.out, args.force) if args.out else None
    prog = Progress(not args.quiet)
    if args.jobs is None:
        from ..pipeline.executor import default_jobs
        args.jobs = default_jobs()
    if args.jobs < 1:
        raise UsageError(f"--jobs must be ≥ 1 (got {args.jobs})")
    cert = certify(d, Options(timeout_s=args.timeout, keep_smt2=out is not None), progress=prog, jobs=args.jobs,
                   figures_dir=None if out is None else Path(out) / "figures")
    if args.cross_check:
        from ..pipeline.crosscheck import cross_check
        prog("cvc5", stage="cross-check")
        cert.extra["cross_check"] = cross_check(cert)
    if out is not None:
        prog(f"writing {out}", stage="report")
        write_certification(cert, out)
    print(results_table(cert.results))
    s = cert.sizes
    if s:
        paper = d.source == "mizoguchi-ushio-2016"
        print(f"\nsizes: Ŝ {s['c_abstraction_states']} states, Š {s['o_abstraction_states']}, Ŝ_C {s['spec_states']}, "
              f"observer {s['observer_states']}{' (paper: 10)' if paper else ''}, "
              f"controller {s['controller_states']}{' (paper: 27)' if paper else ''}")
    print(f"verdict: {cert.verdict} — {cert.basis}")
    code = EXIT[cert.verdict]
    if args.strict and code == 0 and any(r.verdict == "violated" for r in cert.results):
        code = 1
    cc = cert.extra.get("cross_check")
    if cc and cc.get("disagreements"):
        print(f"relcheck: INTERNAL ERROR: cvc5 disagrees with z3 on {len(cc['disagreements'])} quer(ies); "
              "see extra.cross_check in report.json", file=__import__("sys").stderr)
        return 4
    if cc and cc.get("agree"):
        print(f"cross-check: cvc5 agrees on every query ({cc.get('queries', '?')} re-solved)")
    elif cc:
        print("cross-check: cvc5 could not decide every query (see extra.cross_check); the verdict is z3's")
    return code


def cmd_simulate(args) -> int:
    from ..pipeline.simulate import run_simulation
    return run_simulation(args)


COMMANDS = {"synthesize": cmd_synthesize, "certify": cmd_certify, "simulate": cmd_simulate}


def add_parsers(sub, design_arg, positive):
    s = sub.add_parser("synthesize", help="synthesise Ŝ_C from the specification and certify the state feedback")
    design_arg(s)
    s.add_argument("--json", action="store_true")
    s.add_argument("--out", metavar="FILE", help="write the controller automaton Ŝ_C as JSON")
    s.add_argument("--tightest-band", action="store_true",
                   help="also find the smallest δ of the target band |a·ξ − c| ≤ δ that is realisable")
    c = sub.add_parser("certify", help="the whole pipeline: obligations, synthesis, observer, controller, reports")
    design_arg(c)
    c.add_argument("--out", metavar="DIR", help="write report.json, report.md, smt2/, controller.json, figures/")
    c.add_argument("--force", action="store_true", help="write into a non-empty --out directory")
    c.add_argument("--timeout", type=positive, default=60.0, metavar="S", help="per-query timeout in seconds")
    c.add_argument("--jobs", type=int, default=None, metavar="N",
                   help="worker processes for the closed-loop queries (default: the usable cores, at most 4; "
                        "1: all in this process)")
    c.add_argument("--strict", action="store_true", help="exit 1 on any violated hypothesis too")
    c.add_argument("--cross-check", choices=("cvc5",), help="re-solve the written queries with cvc5")
    c.add_argument("--quiet", action="store_true")
    m = sub.add_parser("simulate", help="simulate the certified closed loop with random dropouts")
    design_arg(m)
    m.add_argument("--steps", type=int, default=60)
    m.add_argument("--seed", type=int, default=0)
    m.add_argument("--dropout-rate", type=float, default=0.2, metavar="P")
    m.add_argument("--out", metavar="DIR", default=None)
    m.add_argument("--force", action="store_true")
