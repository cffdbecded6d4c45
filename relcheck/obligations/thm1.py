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
from ..systems.finite import reachable_mask
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result

OID = "thm1.state-feedback"
REF = "Thm. 1 (eq. R_C(epsilon))"


def composed_reachable(sc, grid):
    """The reachable part of S_C = Ŝ_C ×_{R̂_C} Ŝ (Def. 4).

    Returns ``(initial, pairs, n_states)``: the Ŝ state ids of S_C's initial states, the
    enabled (state, input) pairs of its reachable states as ``{(mode index, Ŝ input): cell
    mask}`` (an input is enabled when its composed successor set is non-empty), and the
    number of reachable states of S_C.

    S_C's transitions are those (x̂_C, û_C, x̂'_C) of Ŝ_C with (x̂, û, x̂') ∈ r̂ for
    x̂ = states[x̂_C], û the base input of û_C and x̂' = states[x̂'_C] (R̂_CX is the
    identity): one sorted-key lookup per transition, then one graph search."""
    S = grid.system
    X0 = set(int(x) for x in S.initial)
    init = [i for i in sc.initial if sc.states[i] in X0]
    t = sc.transitions
    states = np.asarray(sc.states, dtype=np.int64)
    if not len(t) or not init:
        return sorted({sc.states[i] for i in init}), {}, len(set(init))
    i, v, j = t[:, 0], t[:, 1], t[:, 2]
    x, u, y = states[i], sc.base_inputs(i, v), states[j]
    U, N = S.n_inputs, S.n_states
    keys = (S.src.astype(np.int64) * U + S.inp) * N + S.dst
    order = None if np.all(keys[1:] >= keys[:-1]) else np.argsort(keys, kind="stable")
    skeys = keys if order is None else keys[order]
    want = (x * U + u) * N + y
    pos = np.minimum(np.searchsorted(skeys, want), len(skeys) - 1)
    ok = skeys[pos] == want                          # (x̂, û, x̂') ∈ r̂
    seen = reachable_mask(sc.n_states, i[ok], j[ok], init)
    live = ok & seen[i]                              # enabled pairs of reachable states
    pairs: dict[tuple[int, int], np.ndarray] = {}
    m_of, cell_of = np.divmod(x[live], grid.ncells)
    for (m, uu) in set(zip(m_of.tolist(), u[live].tolist())):
        sel = (m_of == m) & (u[live] == uu)
        mask = np.zeros(grid.ncells, dtype=bool)
        mask[cell_of[sel]] = True
        pairs[(int(m), int(uu))] = mask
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
    from .def3 import acasr_init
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
