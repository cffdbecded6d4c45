"""Tightest κ of the step condition, decided exactly by the explicit engine.

For the claimed β, κ* is the smallest κ for which the step condition (Def. 3 for an acASR,
Def. 2 for an acSR; the initial condition is not part of it) holds for every ε ≥ κ.  The
set of violating κ is closed downwards, so κ* is the supremum of the violating κ (or 0),
and it is *attained* when the condition holds at κ* itself.

:func:`explicit_tightest` decides it for the ∞- and 1-norms, with disturbances, input boxes,
several successors in a target mode and several matched inputs:

1. **no κ works** (answer "none" with the reason): an expanding map, no matched input, a
   cell at which every matched input fails whatever ξ is (:func:`.closed_kappa.none_reason`);
2. **closed forms** for the pieces with one matched input and one successor
   (:mod:`.closed_kappa`): each threshold is exact and holds at itself;
3. **the exact optimisation** for the other signatures (:mod:`.sup_kappa`): real-only
   queries with κ a variable and an exact LP per polyhedron, started at the closed forms'
   maximum; then one query per signature at κ = κ* decides whether κ* is attained.

A radius that does not grow with ε (scale 0) makes every piece independent of κ: the step
holds for every κ or for none, decided by the explicit engine at κ = 0.
:func:`explicit_tightest_kappa` is the closed form alone (∞-norm, one matched input, one
successor per target mode), as the differential tests use it.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..context import CheckContext
from ..result import HOLDS, VIOLATED
from .api import acasr_groups, acsr_groups, explicit_acasr_step, explicit_acsr_step, unsupported
from .closed_kappa import group_pieces, none_reason, tightest_groups
from .engine import Engine
from .errors import ExplicitUnsupported
from .sup_kappa import raise_best, violated_at
from ...smt import query as smt
from .closed_poly import row_ints, rows_of
from .expanding import slopes_poly
from .tables import residual_ints, w_mid_half

ROUTE_CLOSED = "closed form (explicit engine)"
ROUTE_EXACT = "closed forms + exact optimisation (explicit engine: real-only queries with κ a variable, exact LP)"
ROUTE_NONE = "explicit engine: no κ works"


@dataclass
class TightestAnswer:
    """``status``: "exact" (κ* = ``kappa``, ``attained`` when the step holds at κ*),
    "none" (no κ works for the claimed β: ``reason``) or "unknown" (``reason``)."""

    status: str
    kappa: Fraction | None = None
    attained: bool = False
    reason: str = ""
    route: str = ""
    queries: int = 0
    polyhedra: int = 0
    signatures: int = 0


def explicit_tightest(ctx: CheckContext, role: str) -> TightestAnswer:
    """κ* of the role's step condition, exactly (module docstring).  Raises
    :class:`ExplicitUnsupported` for the 2-norm, a negative radius scale, nearest matching
    against a plant input box (Def. 3) and vector-valued plant input boxes (Def. 2)."""
    eng = Engine(ctx, role, Fraction(0), None, "tightest")
    why = unsupported(eng)
    if why:
        raise ExplicitUnsupported(why)
    if eng.norm not in ("inf", "1"):
        raise ExplicitUnsupported(f"exact tightest κ needs the ∞- or 1-norm (relation {role} uses {eng.norm})")
    sc = eng.rel.scale
    if sc < 0:
        raise ExplicitUnsupported("tightest κ needs a non-negative radius scale")
    if sc == 0:
        return _constant_radius(ctx, role, eng)
    groups, reason = tightest_groups(eng)
    if reason is None:
        reason = next((r for r in (none_reason(eng, g) for g in groups) if r), None)
    if reason:
        return TightestAnswer("none", reason=reason, route=ROUTE_NONE, queries=eng.queries)
    best, problems = Fraction(0), []
    for g in groups:
        t, probs = group_pieces(eng, g)
        if t is not None:
            best = max(best, t)
        problems += probs
    polyhedra = 0
    # the signatures with the largest upper bound first, so that best rises early and the
    # others are skipped: no violation with κ ≥ ub (closed_kappa._problem)
    problems.sort(key=lambda p: (p.ub is not None, p.ub if p.ub is not None else 0), reverse=True)
    for n, prob in enumerate(problems):
        if prob.ub is not None and prob.ub <= best:
            continue
        out = raise_best(eng, prob, best, str(n))
        polyhedra += out.polyhedra
        if out.status == "unknown":
            return TightestAnswer("unknown", reason=out.reason, route=ROUTE_EXACT, queries=eng.queries)
        if out.status == "unbounded":
            return TightestAnswer("none", reason="a residual signature fails for every κ (unbounded exact LP)",
                                  route=ROUTE_NONE, queries=eng.queries)
        best = out.best
    attained = True
    for n, prob in enumerate(problems):
        if prob.ub is not None and prob.ub <= best:
            continue
        st = violated_at(eng, prob, best, str(n))
        if st == smt.UNKNOWN:
            return TightestAnswer("unknown", reason=eng.unknown[-1], route=ROUTE_EXACT, queries=eng.queries)
        if st == smt.SAT:
            attained = False
            break
    return TightestAnswer("exact", best, attained, route=ROUTE_EXACT if problems else ROUTE_CLOSED,
                          queries=eng.queries, polyhedra=polyhedra, signatures=len(problems))


def _constant_radius(ctx, role, eng) -> TightestAnswer:
    """scale = 0: ρ ≡ offset, so the step does not depend on κ (or ε)."""
    if eng.rel.offset < 0:
        return TightestAnswer("exact", Fraction(0), True, route=ROUTE_CLOSED + ": no state is ever related")
    step = explicit_acasr_step if eng.rel.kind == "acASR" else explicit_acsr_step
    r = step(ctx, role, kappa=Fraction(0))
    if r.verdict == HOLDS:
        return TightestAnswer("exact", Fraction(0), True, route=ROUTE_CLOSED + " (constant radius: holds at every κ)",
                              queries=r.queries)
    if r.verdict == VIOLATED:
        return TightestAnswer("none", reason="the radius ρ ≡ offset does not grow with ε, and the step fails at "
                              f"κ = 0, hence at every κ: {r.counterexample.summary}", route=ROUTE_NONE, queries=r.queries)
    return TightestAnswer("unknown", reason=r.reason, route=ROUTE_CLOSED, queries=r.queries)


def _poly_pieces(eng, mname, amap, c, k, kp):
    """:func:`explicit_tightest_kappa`'s pieces for a polyhedral norm or an enclosed map, per
    row t_i (in the rows' own units: W_i = 1): (max|t_i·r − m_i| + H_i + A'_i·offset, A'_i, λd).
    Only the enclosure's relaxation expanding is no closed form of the exact condition."""
    exact, relaxed, _, _ = slopes_poly(eng, mname, amap)
    if relaxed > eng.rel.beta >= exact:
        raise ExplicitUnsupported(f"the map {mname} expands only under the enclosure's linear relaxation")
    return [(row_ints(eng, row, k, kp).max_abs() + row.H + row.Ap * eng.rel.offset, row.Ap, c.lamd)
            for row in rows_of(eng, mname, amap, c.u)]


def explicit_tightest_kappa(ctx: CheckContext, role: str) -> tuple[Fraction | None, bool, Fraction]:
    """The smallest κ for which the step condition (Def. 3 for an acASR, Def. 2 for an
    acSR; the initial condition is not part of it) holds for every ε ≥ κ with the claimed
    β, in closed form for the ∞-norm.

    One (cell, edge, coordinate) piece p holds iff, for every ε in the range,
    ``W_i(|r_i − m_i| + h_i + a_i ρ(ε)) ≤ ρ(κ + βε + λd)`` with ρ(x) = scale·x + offset.
    For scale > 0 divide by scale: ``A_p + G_p ε ≤ κ + βε`` with
    ``A_p = (W_i(|r_i − m_i| + h_i + a_i·offset) − offset)/scale − λd`` and ``G_p = W_i a_i``,
    for every ε ≥ ε_lo(κ) = max(κ, ε0) (ε0 = −offset/scale: ρ(ε) ≥ 0).  It fails for every κ
    when ``G_p > β``; otherwise its left end decides: ``κ ≥ A_p / (1 + β − G_p)`` (when that
    is ≥ ε0) or ``κ ≥ A_p − (β − G_p) ε0``.  Per (mode, input, edge, coordinate) only the
    cell maximising ``|r_i − m_i|`` matters.  (For scale = 0 the radius is the constant
    offset: each piece holds for every κ or for none.)  A polyhedral norm or an enclosed
    map has one piece per row t_i of the norm, with ``W_i = 1``, |t_i·r − m_i| for
    |r_i − m_i|, H_i for h_i and A'_i for a_i (:mod:`.closed_poly`).

    Returns ``(κ*, attained, smallest β)``: κ* = max(0, max_p threshold_p) (attained: the
    conditions are closed, so κ* itself holds); ``None`` (attained False) when no κ works
    for the claimed β (some G_p > β, or a cell fails for every κ: a disabled matched input,
    no matched input, no successor in a target mode); smallest β = max(0, max_p G_p), the
    smallest β for which the slopes allow some κ.  Raises :class:`ExplicitUnsupported` for
    other norms and shapes (several matched inputs, several successors in a target mode,
    plant input boxes for Def. 2).
    """
    eng = Engine(ctx, role, Fraction(0), None, "tightest")
    why = unsupported(eng)
    if why:
        raise ExplicitUnsupported(why)
    if eng.norm != "inf":
        raise ExplicitUnsupported(f"tightest κ in closed form needs the ∞-norm (relation {role} uses {eng.norm})")
    rel, W, n, N = eng.rel, eng.W, eng.lat.n, eng.grid.ncells
    sc, off, beta = rel.scale, rel.offset, rel.beta
    if sc < 0:
        raise ExplicitUnsupported("tightest κ needs a non-negative radius scale")
    if sc == 0 and off < 0:
        return Fraction(0), True, Fraction(0)       # no state is ever related
    eps0 = -off / sc if sc > 0 else None
    if rel.kind == "acASR":
        groups = [(mi, cells, cands) for mi, j, cells, cands in acasr_groups(eng)]
    else:
        groups = [(mi, cells, cands) for mi, ui, cells, cands, u in acsr_groups(eng)]
    always = False
    pieces = []          # (W_i(max|r_i − m_i| + h_i + a_i·offset), W_i a_i, λd)
    for mi, cells, cands in groups:
        if cands is None:
            raise ExplicitUnsupported("plant input boxes are not supported")
        if not cells.any():
            continue
        if not cands:
            always = True
            continue
        if len(cands) > 1:
            raise ExplicitUnsupported("several matched inputs: no closed form")
        c = cands[0]
        live = cells.copy()
        if c.disabled is not None:
            if (cells & c.disabled).any():
                always = True
            live &= ~c.disabled
        for e in eng.edges_of(mi, cands):
            t = eng.plant.modes.index(e.target)
            cnt = c.succ.count(t, N)
            if (live & (cnt == 0)).any():
                always = True
            if (live & (cnt >= 2)).any():
                raise ExplicitUnsupported("several abstract successors in one target mode: no closed form")
            pc, ps = c.succ.pairs.get(t, (np.zeros(0, np.int64), np.zeros(0, np.int64)))
            keep = live[pc]
            pc, ps = pc[keep], ps[keep]
            if len(pc) == 0:
                continue
            amap = eng.plant.maps[e.map]
            k = [kg[pc] for kg in eng.kgrid]
            kp = eng.kp_of(ps)
            if eng.generic:
                pieces += _poly_pieces(eng, e.map, amap, c, k, kp)
                continue
            for i in range(n):
                a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
                m_i, h_i = w_mid_half(amap, i)
                R, D = residual_ints(eng.lat, amap, c.u, k, kp, i, shift=m_i)
                rmax = Fraction(int(np.max(np.abs(R))), D)
                pieces.append((W[i] * (rmax + h_i + a_i * off), W[i] * a_i, c.lamd))
    if sc == 0:        # radius ≡ offset: a piece holds for every κ or for none
        ok = not always and all(lhs <= off for lhs, _, _ in pieces)
        return (Fraction(0), True, Fraction(0)) if ok else (None, False, Fraction(0))
    smallest_beta = max([Fraction(0)] + [g for _, g, _ in pieces])
    if always or any(g > beta for _, g, _ in pieces):
        return None, False, smallest_beta
    kstar = Fraction(0)
    for lhs, G_p, lamd in pieces:
        A_p = (lhs - off) / sc - lamd
        c2 = A_p / (1 + beta - G_p)
        t = c2 if (eps0 is None or c2 >= eps0) else A_p - (beta - G_p) * eps0
        kstar = max(kstar, t)
    return kstar, True, smallest_beta
