"""The 1-norm of one successor: exact vertex enumeration.

The sup over (δ, w) of ``‖W(r − Aδ − Ew)‖₁`` with ‖Wδ‖₁ ≤ ρ and w ∈ W is the sup of a
convex function over the cross-polytope × box, attained at a vertex: δ = ±ρ/W_j e_j and
w a vertex of W (2n·2^p exact evaluations).  As a function of ε it is convex (a sup of
norms of affine functions of ρ(ε)), so the end points of the ε range decide; the unbounded
case with a positive asymptotic slope is the expanding case (:mod:`.expanding`).
"""
from __future__ import annotations

from fractions import Fraction

from ...model.errors import InternalError
from .tables import Ew, w_vertices


def one_norm_at(eng, amap, bc, r, eps):
    """Exact sup of ‖W(r − Aδ − Ew)‖₁ over the vertices δ = ±ρ/W_j e_j, w ∈ vert W at a
    fixed ε: None when within ρ(bc + βε), else a witness (δ, ε, w, exact)."""
    W, n = eng.W, eng.lat.n
    rho = eng.rho(eps)
    b = eng.succ_radius(bc, eps)
    best = None
    for wv in w_vertices(amap):
        base = [r[i] - Ew(amap, wv, i) for i in range(n)]
        for j in range(n):
            for s in ((1, -1) if rho > 0 else (1,)):
                val = sum((W[i] * abs(base[i] - s * rho * amap.A[i][j] / W[j]) for i in range(n)), Fraction(0))
                if best is None or val > best[0]:
                    best = (val, j, s, wv)
    val, j, s, wv = best
    if val <= b:
        return None
    delta = [s * rho / W[j] if jj == j else Fraction(0) for jj in range(n)]
    return delta, eps, list(wv), True


def one_norm_far(eng, amap, bc, r):
    """Positive asymptotic slope (1-norm): the column of largest weighted sum; double ε
    until the vertex value exceeds the bound (it grows with that slope)."""
    W, n = eng.W, eng.lat.n
    j = max(range(n), key=lambda jj: sum((W[i] * abs(amap.A[i][jj]) / W[jj] for i in range(n)), Fraction(0)))
    wv = w_vertices(amap)[0]
    eps = max(eng.lo, Fraction(1))
    for _ in range(4096):
        rho = eng.rho(eps)
        b = eng.succ_radius(bc, eps)
        for s in (1, -1):
            val = sum((W[i] * abs(r[i] - Ew(amap, wv, i) - s * rho * amap.A[i][j] / W[j]) for i in range(n)),
                      Fraction(0))
            if val > b:
                delta = [s * rho / W[j] if jj == j else Fraction(0) for jj in range(n)]
                return delta, eps, list(wv), True
        eps *= 2
    raise InternalError(f"{eng.oid}: no large ε found along a positive slope")
