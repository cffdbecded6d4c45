"""Expanding maps: when ε is unbounded and the growth of the ε-ball exceeds the
contraction, every cell fails for a large ε.

The asymptotic slope in ε of sup‖·‖ − ρ(bc + βε) is scale·(‖W A W⁻¹‖ − β), where the sup
is over the ε-ball and the disturbance box.  When it is positive, the exact direction u
(δ = ρ(ε)·u with ‖W u‖ ≤ 1 and ‖W A u‖ > β) gives a failure at every cell for ε large
enough, found by doubling ε and replaying (:meth:`.engine.Engine.witness`).  The induced
∞-norm is the largest weighted row sum, the induced 1-norm the largest weighted column
sum; the 2-norm asks an exact NRA query (a quadratic form positive somewhere).
"""
from __future__ import annotations

from fractions import Fraction

from ...smt import query as smt
from .closed_poly import rows_of
from .tables import sgn, sqrt_up


def expanding(eng, mname, amap):
    """An exact expanding direction of map ``mname`` when the slope is positive, else None;
    "unknown" when the solver cannot tell (2-norm).  Cached per map."""
    if mname in eng.slope_cache:
        return eng.slope_cache[mname]
    W, n, sc, beta = eng.W, eng.lat.n, eng.rel.scale, eng.rel.beta
    M = [[W[i] * amap.A[i][j] / W[j] for j in range(n)] for i in range(n)]
    out = None
    if sc <= 0:
        out = None
    elif eng.norm == "inf":
        i = max(range(n), key=lambda ii: sum((abs(x) for x in M[ii]), Fraction(0)))
        if sum((abs(x) for x in M[i]), Fraction(0)) > beta:
            out = [sgn(amap.A[i][j]) / W[j] for j in range(n)]
    elif eng.norm == "1":
        j = max(range(n), key=lambda jj: sum((abs(M[ii][jj]) for ii in range(n)), Fraction(0)))
        if sum((abs(M[ii][j]) for ii in range(n)), Fraction(0)) > beta:
            out = [(1 / W[j] if jj == j else Fraction(0)) for jj in range(n)]
    else:
        out = _two_norm_direction(eng, mname, M, beta)
    eng.slope_cache[mname] = out
    return out


def _two_norm_direction(eng, mname, M, beta):
    """∃v: ‖W A W⁻¹ v‖² > β²‖v‖² (a quadratic form positive somewhere), exact NRA; the
    model is normalised by a rational upper bound of ‖v‖₂ and kept only if it still
    expands exactly."""
    n = len(M)
    eng.queries += 1
    q = smt.Query(f"{eng.oid}:explicit:slope:{mname}", timeout_ms=eng.ctx.options.timeout_ms,
                  expect=smt.SAT, logic="QF_NRA")
    v = [q.real(f"v{i}") for i in range(n)]
    Mv = [q.lin(M[i], v) for i in range(n)]
    lhs = sum((t * t for t in Mv[1:]), Mv[0] * Mv[0])
    rhs = sum((t * t for t in v[1:]), v[0] * v[0])
    q.add(lhs > q.const(beta * beta) * rhs)
    st = eng.check(q)
    if st != smt.SAT:
        return "unknown" if st == smt.UNKNOWN else None
    W = eng.W
    vv = q.values(v)
    for bits in (64, 128, 256):
        N = sqrt_up(sum((x * x for x in vv), Fraction(0)), bits)
        Mvv = [sum((M[i][j] * vv[j] for j in range(n)), Fraction(0)) for i in range(n)]
        if N > 0 and sum((x * x for x in Mvv), Fraction(0)) > beta * beta * N * N:
            return [vv[j] / (N * W[j]) for j in range(n)]
    return "unknown"


def growth(norm, amap):
    """The exact asymptotic growth of a ball in one step of ``amap`` (with its enclosure),
    for an ∞-type norm ‖v‖ = max_i |t_i·v| or a weighted 1-norm: ``(value, direction,
    row)``.  ∞: the max over the unit ball's vertices v and rows i of |t_i A v| + Σ_k |t_ik|
    Σ_j rA_kj |v_j| (a convex function of v, so a vertex attains it; ``direction`` with
    t_i A v ≥ 0); 1: the max over the vertices ±e_j/W_j of Σ_i W_i (|(A v)_i| + Σ_j rA_ij
    |v_j|) (row None).  Without an enclosure this is the induced norm."""
    n = len(amap.A)
    rA = amap.radius.A if amap.radius is not None else [[Fraction(0)] * n for _ in range(n)]
    if norm.p == "1":
        W = norm.weights
        vals = [sum((W[i] * (abs(amap.A[i][j]) + rA[i][j]) for i in range(n)), Fraction(0)) / W[j] for j in range(n)]
        j = max(range(n), key=lambda jj: vals[jj])
        return vals[j], [(1 / W[j] if jj == j else Fraction(0)) for jj in range(n)], None
    best = None
    for i, t in enumerate(norm.rows):
        g = [sum((t[k] * amap.A[k][j] for k in range(n)), Fraction(0)) for j in range(n)]
        spread = [sum((abs(t[k]) * rA[k][j] for k in range(n)), Fraction(0)) for j in range(n)]
        if norm.diagonal:
            # the box's best vertex is v_j = sgn(g_j)/W_j (|v_j| = 1/W_j at every vertex); where
            # g_j = 0 only the enclosure needs v_j ≠ 0 (:func:`expanding`'s direction otherwise)
            W = norm.weights
            v = [Fraction(sgn(x)) / w if x else (1 / w if c else Fraction(0)) for x, c, w in zip(g, spread, W)]
            val = sum((abs(x) / w + c / w for x, c, w in zip(g, spread, W)), Fraction(0))
            if best is None or val > best[0]:
                best = (val, v, i)
            continue
        for v in norm.vertices:
            gv = sum((x * y for x, y in zip(g, v)), Fraction(0))
            val = abs(gv) + sum((c * abs(y) for c, y in zip(spread, v)), Fraction(0))
            if best is None or val > best[0]:
                best = (val, list(v) if gv >= 0 else [-y for y in v], i)
    return best


def slopes_poly(eng, mname, amap):
    """∞-type norm, map A with enclosure radii rA (none: 0): ``(exact, relaxed, direction,
    row)``.  ``exact``, ``direction`` and ``row`` are :func:`growth`'s; ``relaxed`` = max_i
    a_i + Σ_k |t_ik| Σ_j rA_kj e_j, the growth under the engines' relaxation
    |ξ_j| ≤ M_j + e_j ρ (≥ exact).  Cached per map."""
    key = ("poly", mname)
    if key in eng.slope_cache:
        return eng.slope_cache[key]
    exact, direction, row = growth(eng.rm.norm, amap)
    relaxed = max(r.Ap for r in rows_of(eng, mname, amap, (Fraction(0),) * eng.plant.m))
    out = (exact, relaxed, direction, row)
    eng.slope_cache[key] = out
    return out


def expanding_poly(eng, mname, amap):
    """The expanding case of :func:`slopes_poly` (scale > 0, ε unbounded): ``(direction,
    d signs)`` when the exact slope exceeds β (d_k = sgn(t_ik)·(its bound) along the row
    that expands: every cell fails for a large ε), "relaxed" when only the relaxation's
    slope does (undecided), else None."""
    if eng.rel.scale <= 0:
        return None
    exact, relaxed, direction, i = slopes_poly(eng, mname, amap)
    if exact > eng.rel.beta:
        return direction, tuple(sgn(x) for x in eng.rm.norm.rows[i])
    if relaxed > eng.rel.beta:
        return "relaxed"
    return None
