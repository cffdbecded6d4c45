"""Thm. 3: bold-R_C(ε) (eq. def_bf_RC(epsilon)) is a (κ+κ', max{β,β'}, max{λ,λ'})-acASR from
bold-S_C to the observer S̃, checked exactly and finitely on the reachable controller
(docs/semantics.md §5.3)."""
from __future__ import annotations

from fractions import Fraction

from ..model.numbers import fmt
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result, Timer


def _pt(v):
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


def _D(K, cands, b):
    """max over observer candidates x̌ of min over controller candidates x̂ (same mode)
    of ‖x̂ − x̌‖ (∞ when some x̌ has no candidate of its mode)."""
    c, o = K.c, K.o
    memo = K.__dict__.setdefault("_thm3_dist", {})      # ‖x̂ − x̌‖ per (Ŝ_C index, Š id), or None across modes
    worst = Fraction(0)
    for s in K.observer.beliefs[b]:
        best = None
        for i in cands:
            key = (i, s)
            dv = memo.get(key, False)
            if dv is False:
                mo, ko = o.grid.state_of(s)
                mc, kc = c.grid.state_of(K.sc.states[i])
                dv = memo[key] = None if mc != mo else \
                    c.norm_value([a - bb for a, bb in zip(c.grid.lattice.point(kc), o.grid.lattice.point(ko))])
            if dv is None:
                continue
            best = dv if best is None or dv < best else best
        if best is None:
            return None
        worst = max(worst, best)
    return worst


def thm3_bold_rc(ctx, K) -> Result:
    """Thm. 3: bold-R_C(ε) (eq. def_bf_RC(epsilon)) is a (κ+κ', max{β,β'}, max{λ,λ'})-acASR
    from bold-S_C to S̃, on the reachable controller.  With equal norms, unit radii and the
    ∞/1-norm, (bold-x̂, x̃) ∈ bold-R_X(ε) iff D = max_{x̌∈x̃} min_{x̂∈bold-x̂} ‖x̂ − x̌‖ ≤ ε
    (two balls meet iff their centres are within the sum of the radii), so the conditions
    are exact and finite: D(q0) ≤ κ+κ' and D(q') ≤ κ+κ' + max β · max(D(q), κ+κ') +
    max λ · d̄(û, ǔ) along every reachable transition, with every bold successor non-empty."""
    c, o = K.c.rel, K.o.rel
    if K.c.norm != K.o.norm or c.norm == "2" or (c.scale, c.offset, o.scale, o.offset) != (1, 0, 1, 0):
        return Result("thm3.bold-rc", "Thm. 3", "", UNKNOWN, 0.0, 0, "exact", "",
                      reason="thm3 needs equal ∞/1 norms and weights and unit radii for R and Ř")
    with Timer() as tm:
        k0 = c.kappa + o.kappa
        bmax, lmax = max(c.beta, o.beta), max(c.lam, o.lam)
        dbar = ctx.design.controller.dbar
        cex = None
        for qid in K.initial:
            cands, b = K.states[qid]
            D = _D(K, cands, b)
            if not cands or D is None or D > k0:
                cex = Counterexample({"state": qid, "D": None if D is None else str(D), "bound": str(k0)},
                                     f"initial controller state {qid}: its candidates cover the observer's only within "
                                     f"{'∞' if D is None else fmt(D)} > κ+κ' = {fmt(k0)}", replayed=True)
                break
        for qid in range(len(K.states)):
            if cex:
                break
            cands, b = K.states[qid]
            v = K.choice.get(qid)
            if v is None or not cands:
                continue
            D = _D(K, cands, b)
            j, u, jo = K.matched_inputs(v, cands)
            bound = k0 + bmax * max(D, k0) + lmax * dbar(K.c.grid.inputs[j], K.o.grid.inputs[jo])
            for y, q2 in K.trans[qid].items():
                c2, b2 = K.states[q2]
                D2 = _D(K, c2, b2) if c2 else None
                if D2 is None or D2 > bound:
                    cex = Counterexample({"state": qid, "successor": q2, "measurement": [str(x) for x in y],
                                          "D": str(D), "D_successor": None if D2 is None else str(D2), "bound": str(bound),
                                          "trace": K.trace(q2)},
                                         f"controller state {qid} → {q2} on y' = {_pt(y)}: the successor's candidates cover "
                                         f"the observer's within {'∞ (no candidate)' if D2 is None else fmt(D2)} > {fmt(bound)}",
                                         replayed=True)
                    break
    return Result("thm3.bold-rc", "Thm. 3 (eq. def_bf_RC(epsilon))", "", VIOLATED if cex else HOLDS, tm.seconds, 0,
                  "exact", "finite, over the reachable controller", cex)
