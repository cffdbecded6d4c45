"""The ∞-norm closed form of one successor, vectorised over the transition pairs.

With ``(E w)_i ∈ [m_i − h_i, m_i + h_i]`` and ``a_i = Σ_j |A_ij| / W_j``::

    sup_{‖Wδ‖∞ ≤ ρ, w ∈ W} W_i |r_i − (Aδ)_i − (Ew)_i| = W_i (|r_i − m_i| + h_i + ρ a_i),

attained (δ_j = −s·sgn(A_ij)·ρ/W_j, w at a vertex, s = sgn(r_i − m_i)).  The excess over
the radius, ``W_i(|r_i − m_i| + h_i + a_i ρ(ε)) − ρ(κ + βε + λd)``, is affine in ε with slope
``scale·(W_i a_i − β)``, so ``∀ε ∈ [κ, ε_max]`` is decided at the end point that the sign of
the slope selects.  Per (edge, coordinate) this is one comparison of an exact integer array
``|D_i (r_i − m_i)|`` with an integer threshold: int64 when the bounds allow it, Python
integers (object arrays) otherwise.
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import tables
from .records import FAIL, PASS, Violation
from .tables import residual_ints, sgn, w_mid_half


def pairs_inf(eng, c, ei, amap, pc, k, kp):
    """Status (PASS/FAIL per pair) and a witness maker for candidate ``c`` along edge
    ``ei`` (map ``amap``), for the pairs with cells ``pc`` (indices ``k``) and successor
    indices ``kp``."""
    W, n = eng.W, eng.lat.n
    sc, beta = eng.rel.scale, eng.rel.beta
    bc = eng.kappa + c.lamd
    fail = np.zeros(len(pc), dtype=bool)
    coord = np.full(len(pc), -1, dtype=np.int64)
    info = []
    for i in range(n):
        a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
        m_i, h_i = w_mid_half(amap, i)
        R, D = residual_ints(eng.lat, amap, c.u, k, kp, i, shift=m_i)
        gamma = sc * (W[i] * a_i - beta)
        info.append((R, D, a_i, m_i, h_i, gamma))
        if gamma > 0 and eng.hi is None:
            viol = np.ones(len(pc), dtype=bool)
        else:
            es = eng.hi if gamma > 0 else eng.lo
            tau = D * (eng.succ_radius(bc, es) / W[i] - h_i - a_i * eng.rho(es))
            ft = math.floor(tau)
            if ft >= tables.INT64_SAFE and R.dtype != object:
                continue            # int64 residuals are below 2^62: none exceeds ft
            viol = np.abs(R) > max(ft, -1)
        coord[viol & ~fail] = i
        fail |= viol

    def witness(pos):
        i = int(coord[pos])
        R, D, a_i, m_i, h_i, gamma = info[i]
        Rv = int(R[pos])
        if gamma > 0 and eng.hi is None:
            alpha = W[i] * (Fraction(abs(Rv), D) + h_i + a_i * eng.rel.offset) - sc * bc - eng.rel.offset
            eps = max(eng.lo, Fraction(math.floor(-alpha / gamma) + 1))
        else:
            eps = eng.hi if gamma > 0 else eng.lo
        s = 1 if Rv >= 0 else -1
        rho = eng.rho(eps)
        delta = [-s * sgn(amap.A[i][j]) * rho / W[j] for j in range(n)]
        if amap.E is None:
            w = []
        else:
            w = [(lo + hi) / 2 - s * sgn(amap.E[i][p]) * (hi - lo) / 2
                 for p, (lo, hi) in enumerate(zip(amap.W.lo, amap.W.hi))]
        return Violation(int(pc[pos]), delta, eps, {(c.idx, ei): w})
    return np.where(fail, FAIL, PASS).astype(np.int64), witness
