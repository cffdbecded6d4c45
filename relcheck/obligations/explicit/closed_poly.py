"""The closed form of one successor for an ∞-type norm ‖v‖ = max_i |t_i · v| (a polyhedral
norm, or a weighted one with t_i = W_i e_i) and for enclosed maps, vectorised over the
transition pairs.

With ξ = x̂ + δ, δ ∈ ρ(ε)·B (B the unit ball), w ∈ W and the enclosure term d of an enclosed
map (relcheck.encode.plant.successor: |d_k| ≤ Σ_j rA_kj |ξ_j| + Σ_p rB_kp |u_p| + rc_k +
Σ_q rE_kq |w_q|), the distance of the plant successor to an abstract successor s along row
i is |t_i · (r − Aδ − Ew − d)| with the exact residual r = s − (A x̂ + B u + c).  As the
symbolic engine does (relcheck.obligations.relation.xi_magnitudes), |ξ_j| is bounded by
the linear relaxation M_j + e_j ρ(ε) (M_j the lattice's largest |x̂_j|, e the ball's extent),
so that both engines decide the same relaxed condition; then, per row i::

    sup_{δ, w, d} |t_i·(r − Aδ − Ew − d)| = |t_i·r − m_i| + H_i + A'_i ρ(ε),

    a_i   = max_{v ∈ vert B} |t_i A v|                   (attained at a vertex v*),
    m_i, h_i: max(α + P_i, −α + N_i) = |α − m_i| + h_i with P_i (N_i) the sup over the box W
          of −(+)(t_i E) w + Σ_q c_iq |w_q|, c_iq = Σ_k |t_ik| rE_kq (separable per q: end
          points); without rE, m_i = t_i E w_mid and h_i = Σ_p |(t_i E)_p| (W_hi − W_lo)_p/2,
    H_i   = h_i + Σ_k |t_ik| (Σ_j rA_kj M_j + Σ_p rB_kp |u_p| + rc_k),
    A'_i  = a_i + Σ_k |t_ik| Σ_j rA_kj e_j.

The excess over ρ(κ + βε + λd) is affine in ε with slope scale·(A'_i − β), so ∀ε ∈ [κ, ε_max]
is decided at the end point the slope selects: per (edge, row) one exact comparison
|t_i·r − m_i| > τ (:class:`.tables.RowInts`).  For a weighted norm and an exact map this is
:mod:`.closed_inf`'s formula multiplied by W_i (that module keeps deciding those).

Witness: δ = −s ρ v*, w the vertex of W that attains the sup, d_k = −s·sgn(t_ik)·(its exact
bound at the witness ξ) (s the sign of t_i·r − m_i).  For an enclosed map the witness is
replayed with the exact bound; when only the relaxation fails it does not replay, and the
violation is undecided (:attr:`.records.Violation.relaxed`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .records import FAIL, PASS, Violation
from .tables import RowInts, sgn

ZERO = Fraction(0)
TRIES = 8            # witnesses tried per failing row of an enclosed map (module docstring)


@dataclass(frozen=True)
class Row:
    """One row t_i of the norm for one (map, plant input): the closed form's constants."""

    i: int
    t: tuple
    g: tuple                 # t_i A
    a: Fraction              # max over the unit ball of |t_i A v|
    vstar: tuple             # a point of the unit ball with t_i A v* = a (a vertex)
    m: Fraction              # the disturbance's centre on this row
    H: Fraction              # h_i + the enclosure's constant part
    Ap: Fraction             # a_i + the enclosure's slope
    wsign: dict              # s → the disturbance that attains the sup (s = sign of t_i r − m_i)
    c0: Fraction             # −t_i·(B u + c) − m_i: X = t_i·(2η∘k') − g·(2η∘k) + c0


def enclosed(amap) -> bool:
    """Whether the map is a validated enclosure (a sampled map with radii, §1.13)."""
    return amap.radius is not None


def xi_bound(eng) -> tuple[list, list]:
    """(M, e): |ξ_j| ≤ M_j + e_j ρ(ε) for a plant state related to a cell (the symbolic
    engine's relaxation, relcheck.obligations.relation.xi_magnitudes)."""
    lat = eng.lat
    M = [max(abs(2 * e * lo), abs(2 * e * hi)) for e, lo, hi in zip(lat.eta, lat.k_lo, lat.k_hi)]
    return M, list(eng.rm.norm.extent)


def enclosure_parts(eng, amap, u) -> tuple[list, list]:
    """Per coordinate k: (D_k, G_k) with |d_k| ≤ D_k + G_k ρ(ε) + Σ_q rE_kq |w_q| under the
    relaxation (zeros for an exact map)."""
    n = eng.lat.n
    if amap.radius is None:
        return [ZERO] * n, [ZERO] * n
    r = amap.radius
    M, e = xi_bound(eng)
    D = [sum((a * x for a, x in zip(r.A[k], M)), ZERO) + sum((b * abs(Fraction(x)) for b, x in zip(r.B[k], u)), ZERO)
         + r.c[k] for k in range(n)]
    G = [sum((a * x for a, x in zip(r.A[k], e)), ZERO) for k in range(n)]
    return D, G


def _ball_max(eng, g):
    """(max_{v ∈ B} |g·v|, a maximising point with g·v ≥ 0)."""
    norm = eng.rm.norm
    if norm.diagonal:
        W = eng.W
        return sum((abs(x) / w for x, w in zip(g, W)), ZERO), tuple(Fraction(sgn(x)) / w for x, w in zip(g, W))
    best, arg = None, None
    for v in norm.vertices:
        val = sum((x * y for x, y in zip(g, v)), ZERO)
        if best is None or abs(val) > best:
            best, arg = abs(val), v if val >= 0 else tuple(-y for y in v)
    return best, arg


def _w_row(amap, t, n):
    """(m, h, {s: w}) of the disturbance on row t (module docstring)."""
    if amap.E is None:
        return ZERO, ZERO, {1: [], -1: []}
    f = [sum((t[k] * amap.E[k][q] for k in range(n)), ZERO) for q in range(len(amap.E[0]))]
    rE = amap.radius.E if amap.radius is not None else None
    c = [sum((abs(t[k]) * rE[k][q] for k in range(n)), ZERO) if rE is not None else ZERO for q in range(len(f))]
    P, N, ws = ZERO, ZERO, {1: [], -1: []}
    for q, (lo, hi) in enumerate(zip(amap.W.lo, amap.W.hi)):
        for s in (1, -1):
            phi = {x: -s * f[q] * x + c[q] * abs(x) for x in (lo, hi)}
            if c[q] == 0:          # :mod:`.closed_inf`'s choice (the midpoint when f_q = 0)
                wq = (lo + hi) / 2 - s * sgn(f[q]) * (hi - lo) / 2
            else:
                wq = hi if phi[hi] >= phi[lo] else lo
            ws[s].append(wq)
            if s == 1:
                P += max(phi.values())
            else:
                N += max(phi.values())
    return (N - P) / 2, (N + P) / 2, ws


def rows_of(eng, mname, amap, u) -> list[Row]:
    """The rows of the closed form for map ``mname`` under plant input ``u`` (cached)."""
    key = (mname, tuple(u))
    if key in eng.row_cache:
        return eng.row_cache[key]
    n = eng.lat.n
    D, G = enclosure_parts(eng, amap, u)
    out = []
    for i, t in enumerate(eng.rm.norm.rows):
        g = tuple(sum((t[k] * amap.A[k][j] for k in range(n)), ZERO) for j in range(n))
        a, vstar = _ball_max(eng, g)
        m, h, ws = _w_row(amap, t, n)
        H = h + sum((abs(t[k]) * D[k] for k in range(n)), ZERO)
        Ap = a + sum((abs(t[k]) * G[k] for k in range(n)), ZERO)
        tBc = sum((t[k] * (sum((amap.B[k][p] * Fraction(u[p]) for p in range(len(u))), ZERO) + amap.c[k])
                   for k in range(n)), ZERO)
        out.append(Row(i, tuple(t), g, a, vstar, m, H, Ap, ws, -tBc - m))
    eng.row_cache[key] = out
    return out


def row_ints(eng, row: Row, k, kp) -> RowInts:
    """X = t_i·r − m_i over the pairs (cells k, successors kp), exactly."""
    eta = eng.lat.eta
    return RowInts(eng.lat, [t * 2 * e for t, e in zip(row.t, eta)], [-x * 2 * e for x, e in zip(row.g, eta)],
                   row.c0, k, kp)


def threshold(eng, row: Row, bc, eps) -> Fraction:
    """τ(ε): the pair fails along this row at ε iff |t_i·r − m_i| > τ(ε)."""
    return eng.succ_radius(bc, eps) - row.H - row.Ap * eng.rho(eps)


def pairs_poly(eng, c, ei, mname, amap, pc, k, kp):
    """Status (PASS/FAIL per pair) and a witness maker for candidate ``c`` along edge ``ei``
    (map ``amap``), for the pairs with cells ``pc`` (indices ``k``) and successor indices
    ``kp``; the witness maker has ``order(positions)``: the failing pairs to try, best
    first (for an enclosed map a few: the largest margins on the row, and the cells
    farthest out along each axis, where the relaxation |ξ_j| ≤ M_j + e_j ρ is tight)."""
    sc, beta = eng.rel.scale, eng.rel.beta
    bc = eng.kappa + c.lamd
    rows = rows_of(eng, mname, amap, c.u)
    fail = np.zeros(len(pc), dtype=bool)
    coord = np.full(len(pc), -1, dtype=np.int64)
    info = []
    for row in rows:
        X = row_ints(eng, row, k, kp)
        gamma = sc * (row.Ap - beta)
        info.append((X, gamma))
        if gamma > 0 and eng.hi is None:
            viol = np.ones(len(pc), dtype=bool)
        else:
            viol = X.gt(threshold(eng, row, bc, eng.hi if gamma > 0 else eng.lo))
        coord[viol & ~fail] = row.i
        fail |= viol

    def witness(pos):
        row = rows[int(coord[pos])]
        X, gamma = info[row.i]
        Xv = X.value(pos)
        if gamma > 0 and eng.hi is None:
            alpha = abs(Xv) + row.H + row.Ap * eng.rel.offset - sc * bc - eng.rel.offset
            eps = max(eng.lo, Fraction(math.floor(-alpha / gamma) + 1))
        else:
            eps = eng.hi if gamma > 0 else eng.lo
        s = 1 if Xv >= 0 else -1
        rho = eng.rho(eps)
        delta = [-s * rho * v for v in row.vstar]
        dsign = {}
        if enclosed(amap):
            dsign[(c.idx, ei)] = (tuple(-s * sgn(x) for x in row.t), mname, c.u)
        return Violation(int(pc[pos]), delta, eps, {(c.idx, ei): list(row.wsign[s])}, dsign=dsign,
                         relaxed=enclosed(amap))

    def order(positions):
        positions = np.asarray(positions)
        if not enclosed(amap) or len(positions) == 1:
            return [int(positions[0])]
        i = int(coord[positions[0]])
        same = positions[coord[positions] == i]
        mag = info[i][0].magnitude()[same]
        top = same[np.argsort(-mag, kind="stable")[:TRIES]]
        out = [int(p) for p in top]
        for kj in k:
            out += [int(positions[int(np.argmax(kj[positions]))]), int(positions[int(np.argmin(kj[positions]))])]
        return list(dict.fromkeys(out))
    witness.order = order
    return np.where(fail, FAIL, PASS).astype(np.int64), witness
