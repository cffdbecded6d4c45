"""The 2-norm of one successor: exact shortcuts, then one real-only NRA query.

At a fixed ε the question is ∃δ: ‖Wδ‖₂² ≤ ρ² ∧ ∨_{w vertex} ‖W(r − Aδ − Ew)‖₂² > b² (the
sup over the box W of a convex function is attained at a vertex; squares are compared, so
no square root is taken).  Before the query, exact shortcuts: a test point (δ = 0 or
±ρ/W_j e_j at a vertex of W) that already fails is a witness, and a rational upper bound
of the sup by the triangle inequality that is already within b is a pass.
"""
from __future__ import annotations

from fractions import Fraction

from ...smt import query as smt
from .tables import Ew, sqrt_up, w_any, w_mid_half, w_vertices


def two_norm_at(eng, amap, bc, r, eps):
    """None (within ρ(bc + βε) for every δ and w), "unknown", or a witness (δ, ε, w, exact)."""
    W, n = eng.W, eng.lat.n
    rho = eng.rho(eps)
    b = eng.succ_radius(bc, eps)
    if b < 0:
        return eng.zero(), eps, w_any(amap), True
    verts = w_vertices(amap)
    got = _test_points(eng, amap, r, rho, b, verts)
    if got is not None:
        return got[0], eps, got[1], True
    mh = [w_mid_half(amap, i) for i in range(n)]
    ub = (sqrt_up(sum(((W[i] * (r[i] - mh[i][0])) ** 2 for i in range(n)), Fraction(0)))
          + sqrt_up(sum(((W[i] * mh[i][1]) ** 2 for i in range(n)), Fraction(0)))
          + rho * op2_up(eng, amap))
    if ub <= b:
        return None
    eng.queries += 1
    q = smt.Query(f"{eng.oid}:explicit:{eng.queries}", timeout_ms=eng.ctx.options.timeout_ms,
                  expect=smt.UNSAT, logic="QF_NRA")
    q.comments.append(f"explicit engine, 2-norm: residual {[str(x) for x in r]} at ε = {eps}")
    d = [q.real(f"d{i}") for i in range(n)]
    wd = [q.const(W[i]) * d[i] for i in range(n)]
    q.add(sum((t * t for t in wd[1:]), wd[0] * wd[0]) <= q.const(rho * rho))
    alts = []
    for wv in verts:
        terms = [q.const(W[i]) * q.lin([-a for a in amap.A[i]], d, r[i] - Ew(amap, wv, i)) for i in range(n)]
        alts.append(sum((t * t for t in terms[1:]), terms[0] * terms[0]) > q.const(b * b))
    q.add(q.Or(*alts))
    st = eng.check(q)
    if st == smt.UNSAT:
        return None
    if st == smt.UNKNOWN:
        return "unknown"
    delta = q.values(d)
    exact = all(q.value_is_exact(x) for x in d)
    # the vertex that the model uses (exactly; else the first: the witness search re-checks)
    wv = verts[0]
    for cand in verts:
        if _sq_dist(eng, amap, r, delta, cand) > b * b:
            wv = cand
            break
    return delta, eps, list(wv), exact


def _sq_dist(eng, amap, r, delta, wv):
    """‖W(r − Aδ − Ew)‖₂², exact."""
    W, n = eng.W, eng.lat.n
    return sum(((W[i] * (r[i] - sum((a * x for a, x in zip(amap.A[i], delta)), Fraction(0))
                         - Ew(amap, wv, i))) ** 2 for i in range(n)), Fraction(0))


def _test_points(eng, amap, r, rho, b, verts):
    """A failing test point (δ, w vertex), or None."""
    W, n = eng.W, eng.lat.n
    for wv in verts:
        base = [r[i] - Ew(amap, wv, i) for i in range(n)]
        pts = [eng.zero()] + [[(s * rho / W[j] if jj == j else Fraction(0)) for jj in range(n)]
                              for j in range(n) for s in (1, -1)]
        for delta in pts:
            val = sum(((W[i] * (base[i] - sum((a * x for a, x in zip(amap.A[i], delta)), Fraction(0)))) ** 2
                       for i in range(n)), Fraction(0))
            if val > b * b:
                return delta, list(wv)
    return None


def op2_up(eng, amap) -> Fraction:
    """A rational upper bound of ‖W A W⁻¹‖₂: min(Frobenius, √(‖·‖₁‖·‖∞))."""
    key = ("op2", id(amap))
    if key not in eng.slope_cache:
        W, n = eng.W, eng.lat.n
        M = [[W[i] * amap.A[i][j] / W[j] for j in range(n)] for i in range(n)]
        fro = sum((x * x for row in M for x in row), Fraction(0))
        n1 = max(sum((abs(M[i][j]) for i in range(n)), Fraction(0)) for j in range(n))
        ninf = max(sum((abs(x) for x in row), Fraction(0)) for row in M)
        eng.slope_cache[key] = sqrt_up(min(fro, n1 * ninf))
    return eng.slope_cache[key]
