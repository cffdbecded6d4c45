"""``relcheck synthesize``: Ŝ_C from the specification, spec.asr, side.restrictive-rc, thm1."""
from __future__ import annotations

import json

from ..model.errors import UsageError
from .budget import require, tables_for
from .exits import EXIT
from ..io.loader import load_design
from ..io.outdir import check_output_file, publish_file
from ..io.report import results_table
from ..model.numbers import fmt, to_json_number
from ..obligations.catalogue import BY_ID
from ..obligations.context import CheckContext
from ..obligations.finite import check_restrictive_rc, check_spec_asr
from ..obligations.result import combine
from ..obligations.thm1 import composed_reachable, thm1_state_feedback
from ..pipeline.certify import Certification
from ..synthesis.fixpoints import build_sc, synthesize_spec
from ..synthesis.fixpoints import tightest_band
from ..systems.spec import band_candidates, band_region


def run(args) -> int:
    """``relcheck synthesize``: Ŝ_C from the specification, with spec.asr,
    side.restrictive-rc and thm1.state-feedback; ``--out`` writes Ŝ_C as JSON."""
    d = load_design(args.design)
    require(d, tables_for("synthesize", d), getattr(args, "max_memory", None),
            "Coarsen η of the c-abstraction (halving η on one axis halves its cells); "
            "`relcheck check --engine symbolic` checks the relations without building the table.")
    force = getattr(args, "force", False)
    if args.out:
        check_output_file(args.out, force=force)        # refused before the work starts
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
        publish_file(args.out, json.dumps(sc.to_json(), indent=1), force=force)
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
    return EXIT[combine(r.verdict for r in cert.results[3:])]


def _tightest_band(grid, spec) -> dict:
    """The smallest δ for which the specification, with its target band |a·ξ − c| ≤ δ
    (c the centre of the target's single constraint), is realisable (exact search over
    the distinct values of the cells)."""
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
