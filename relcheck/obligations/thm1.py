"""Thm. 1 (state feedback): R_C(ε) (eq. R_C(epsilon)) is a (κ, β, λ)-acASR from the
composed system S_C = Ŝ_C ×_{R̂_C} Ŝ (Def. 4, reachable part) to the plant S.

Two routes, in this order:

* **by the theorem**: spec.asr and c.acasr.{monotone, init, step} hold, so Thm. 1 gives
  the conclusion;
* **directly**, when a hypothesis fails: the conditions of Def. 3 are re-checked on S_C
  itself.  S_C's states are pairs (x̂_C, x̂) with x̂ = states[x̂_C] (R̂_CX is the identity),
  its inputs (û_C, û) with û the base input of û_C, and its successors

      r_C((x̂_C, x̂), (û_C, û)) = {(x̂'_C, x̂') : x̂'_C ∈ r̂_C(x̂_C, û_C), x̂' ∈ r̂(x̂, û), (x̂'_C, x̂') ∈ R̂_CX}.

  When spec.asr holds (r̂(x̂, û) ⊆ r̂_C(x̂_C, û_C) as Ŝ states), the abstract successors
  seen from a reachable pair are exactly r̂(x̂, û), so Def. 3's step condition on S_C is
  c.acasr.step restricted to the reachable (cell, mode, input) pairs of S_C, decided
  per cell by the explicit engine::

      ∀ε ≥ κ ∀ reachable (x̂_C, x̂) ∀ξ ∈ R_X(ε)(x̂) ∀(û_C, û) ∈ U_C(x̂_C, x̂) ∃u:
          ∀ξ' ∈ r(ξ, u) ∃x̂' ∈ r̂(x̂, û): ‖x̂' − ξ'‖ ≤ ρ(κ + βε + λd(û, u))

  The initial condition is c.acasr.init restricted to S_C's initial states, and
  monotonicity (a property of the radius ρ alone: R_X(ε) is translation invariant) is
  replayed on an initial cell of S_C.  When spec.asr fails the successors of S_C are a
  proper subset of r̂ and the direct route answers unknown.
"""
from __future__ import annotations

import time
from fractions import Fraction

import numpy as np

from .context import CheckContext
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result

OID = "thm1.state-feedback"
REF = "Thm. 1 (eq. R_C(epsilon))"


def composed_reachable(sc, grid):
    """The reachable part of S_C = Ŝ_C ×_{R̂_C} Ŝ (Def. 4).

    Returns ``(initial, pairs, n_states)``: the Ŝ state ids of S_C's initial states, the
    enabled (state, input) pairs of its reachable states as ``{(mode index, Ŝ input): cell
    mask}`` (an input is enabled when its composed successor set is non-empty), and the
    number of reachable states of S_C."""
    S, C = grid.system, sc.system()
    X0 = set(int(x) for x in S.initial)
    init = [i for i in sc.initial if sc.states[i] in X0]
    seen = np.zeros(sc.n_states, dtype=bool)
    seen[init] = True
    stack = list(init)
    pairs: dict[tuple[int, int], np.ndarray] = {}
    while stack:
        i = stack.pop()
        x = sc.states[i]
        m, cell = divmod(int(x), grid.ncells)
        for v in C.enabled(i):
            u = sc.base_input(i, v)
            post_hat = set(S.post(x, u).tolist())
            succ = [int(j) for j in C.post(i, v) if sc.states[int(j)] in post_hat]
            if not succ:
                continue
            mask = pairs.setdefault((m, u), np.zeros(grid.ncells, dtype=bool))
            mask[cell] = True
            for j in succ:
                if not seen[j]:
                    seen[j] = True
                    stack.append(j)
    return sorted({sc.states[i] for i in init}), pairs, int(seen.sum())


def thm1_state_feedback(ctx: CheckContext, cert) -> Result:
    """Thm. 1 by the theorem, or directly on S_C (see the module docstring)."""
    t0 = time.perf_counter()
    res = _verdict(ctx, cert)
    res.id, res.reference = OID, REF
    res.seconds = time.perf_counter() - t0
    return res


def _verdict(ctx, cert) -> Result:
    hyp = {i: cert.result(i) for i in ("spec.asr", "c.acasr.init", "c.acasr.step", "c.acasr.monotone")}
    if all(h is not None and h.verdict == HOLDS for h in hyp.values()):
        return Result(OID, REF, "", HOLDS, 0, 0, "theorem", "by Thm. 1: spec.asr and c.acasr.{monotone,init,step} hold")
    if cert.sc is None:
        return Result(OID, REF, "", UNKNOWN, 0, 0, "direct", reason="no Ŝ_C")
    sa = hyp["spec.asr"]
    if sa is None or sa.verdict != HOLDS:
        return Result(OID, REF, "", UNKNOWN, 0, 0, "direct",
                      reason="spec.asr does not hold, so S_C's successors are not those of Ŝ and the direct "
                             "check on S_C is not available")
    rm = ctx.relation("c")
    init, pairs, _ = composed_reachable(cert.sc, rm.grid)
    if not init:
        return Result(OID, REF, "", UNKNOWN, 0, 0, "direct", reason="S_C has no initial state")
    failing = [i for i, h in hyp.items() if h is None or h.verdict != HOLDS]
    note = "directly on S_C's reachable part (" + ", ".join(f"{i}: {hyp[i].verdict if hyp[i] else 'absent'}"
                                                            for i in failing) + ")"
    queries = 0
    # Def. 3, monotonicity: independent of the cell, replayed on an initial cell of S_C
    mono = hyp["c.acasr.monotone"]
    if mono is None or mono.verdict == UNKNOWN:
        return Result(OID, REF, "", UNKNOWN, 0, 0, "direct", reason="c.acasr.monotone is unknown")
    if mono.verdict == VIOLATED:
        ce = _translate_monotone(rm, mono.counterexample, init[0])
        if ce is not None:
            return Result(OID, REF, "", VIOLATED, 0, 0, "direct", note + "; monotonicity", ce)
        return Result(OID, REF, "", UNKNOWN, 0, 0, "direct",
                      reason="c.acasr.monotone is violated but its counterexample does not transfer to S_C")
    # Def. 3, cond. 1 on S_C's initial states
    from .relation_checks import acasr_init
    ini = hyp["c.acasr.init"]
    if ini is None or ini.verdict != HOLDS:
        r = acasr_init(ctx, "c", oid=OID, only=set(init))
        queries += r.queries
        if r.verdict == VIOLATED:
            r.route, r.engine, r.reason = note + "; initial condition", "direct", ""
            r.counterexample = Counterexample({**r.counterexample.data, "in_S_C": True},
                                              "initial state of S_C: " + r.counterexample.summary, replayed=True)
            return r
        if r.verdict == UNKNOWN:
            return Result(OID, REF, "", UNKNOWN, 0, queries, "direct", reason="initial condition: " + r.reason)
    # Def. 3, cond. 2 on S_C's reachable (state, input) pairs
    step = hyp["c.acasr.step"]
    if step is not None and step.verdict == HOLDS:
        return Result(OID, REF, "", HOLDS, 0, queries, "direct", note + "; the step holds on all of Ŝ")
    from .catalogue import explicit_fits
    from .explicit import explicit_acasr_step
    if not explicit_fits(ctx, "c"):
        return Result(OID, REF, "", UNKNOWN, 0, queries, "direct",
                      reason="c.acasr.step does not hold and the c-abstraction is too large for the per-cell check on S_C")
    r = explicit_acasr_step(ctx, "c", oid=OID, pairs=pairs)
    r.queries += queries
    r.route = note + "; step: " + r.route
    r.engine = "direct/" + r.engine
    if r.verdict == VIOLATED:
        r.counterexample = Counterexample({**r.counterexample.data, "in_S_C": True},
                                          "on S_C: " + r.counterexample.summary, replayed=r.counterexample.replayed)
    r.details["S_C_pairs"] = int(sum(int(m.sum()) for m in pairs.values()))
    return r


def _translate_monotone(rm, ce, sid):
    """Move a monotonicity counterexample (cell k, ξ) to the cell of Ŝ state ``sid`` by the
    translation ξ ↦ ξ + (x̂_sid − x̂_k) and replay it there."""
    from .replay import replay_monotone
    d = ce.data
    k = tuple(d["cell"]["index"])
    _, k2 = rm.grid.state_of(sid)
    lat = rm.grid.lattice
    p, p2 = lat.point(k), lat.point(k2)
    xi = [Fraction(x) - a + b for x, a, b in zip(d["plant_state"], p, p2)]
    out = replay_monotone(rm, list(k2), xi, Fraction(d["epsilon"]), Fraction(d["epsilon_prime"]))
    if out is not None:
        out = Counterexample({**out.data, "in_S_C": True}, "at an initial state of S_C: " + out.summary, replayed=True)
    return out
