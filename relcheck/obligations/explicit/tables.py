"""The explicit engine's data: successor tables read from the built finite system, and the
exact residuals of the abstract successors.

The abstract successors are read from the *built* finite system (``grid.system``: the
transition table produced by the numpy rounding of :mod:`relcheck.systems.abstraction`,
so block/drop are whatever the builder did), never from an SMT encoding of rounding.

Write ξ = x̂ + δ and, for an abstract successor s reached along edge e, the exact residual
``r = s − (A_e x̂ + B_e u + c_e)``; the distance is ``‖W(r − A_e δ − E_e w)‖``, so the problem
of one cell depends on the cell only through its residuals (cells with equal residuals
are decided once: np.unique on the integer numerators, :func:`unique_rows`).

A disturbance ``E w`` with w in the box W enters through :func:`w_mid_half` (the range of
``(E w)_i``), :func:`w_vertices` (the vertices of W, where the sup of a convex function
over W is attained) and :func:`w_any` (one point of W, for failures that do not depend on
w).
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

# integers below this bound are exact in int64 arithmetic (sums of a few products stay
# below 2^63); above it the residuals are Python integers (object arrays)
INT64_SAFE = 2 ** 62


def sgn(x) -> int:
    """The sign of ``x``: −1, 0 or 1."""
    return (x > 0) - (x < 0)


# ----------------------------------------------------------------- successor tables
@dataclass
class Succ:
    """Successors of every cell of one mode under one abstract input, by target mode:
    the transition pairs ``(cell, successor cell)`` read from the built finite system."""

    enabled: np.ndarray                 # bool (N,)
    pairs: dict                         # target mode index -> (cell array, successor cell array)
    counts: dict                        # target mode index -> int (N,)

    def count(self, t: int, n: int) -> np.ndarray:
        """The number of successors in target mode ``t`` of each of the ``n`` cells."""
        c = self.counts.get(t)
        return c if c is not None else np.zeros(n, dtype=np.int64)


def succ_table(grid, mi: int, j: int) -> Succ:
    """The successor table of mode index ``mi`` under abstract input index ``j``."""
    sysm = grid.system
    N = grid.ncells
    nU = sysm.n_inputs
    sids = mi * N + np.arange(N, dtype=np.int64)
    start = sysm.offsets[sids * nU + j]
    end = sysm.offsets[sids * nU + j + 1]
    cnt = (end - start).astype(np.int64)
    pairs, counts = {}, {}
    tot = int(cnt.sum())
    if tot:
        cell_of = np.repeat(np.arange(N, dtype=np.int64), cnt)
        pos = np.arange(tot, dtype=np.int64) + np.repeat(start - (np.cumsum(cnt) - cnt), cnt)
        d = sysm.dst[pos]
        dm, dc = d // N, d % N
        for t in np.unique(dm):
            sel = dm == t
            pairs[int(t)] = (cell_of[sel], dc[sel])
            counts[int(t)] = np.bincount(cell_of[sel], minlength=N).astype(np.int64)
    return Succ(cnt > 0, pairs, counts)


# ------------------------------------------------------------------- exact residuals
def residual_ints(lat, amap, u, k, kp, i, shift=Fraction(0)):
    """``(R, D)`` with ``R / D = 2η_i k'_i − (A (2η∘k))_i − (B u)_i − c_i − shift`` exactly,
    ``R`` an integer array (int64 when the bounds allow it, else Python ints)."""
    n = lat.n
    ca = 2 * lat.eta[i]
    cb = [-amap.A[i][j] * 2 * lat.eta[j] for j in range(n)]
    c0 = -(sum((amap.B[i][p] * Fraction(u[p]) for p in range(len(u))), Fraction(0)) + amap.c[i] + shift)
    D = math.lcm(ca.denominator, c0.denominator, *(c.denominator for c in cb))
    ia, i0 = int(ca * D), int(c0 * D)
    ib = [int(c * D) for c in cb]
    kmax = [max(abs(lo), abs(hi)) for lo, hi in zip(lat.k_lo, lat.k_hi)]
    bound = abs(ia) * kmax[i] + sum(abs(b) * km for b, km in zip(ib, kmax)) + abs(i0)
    if bound < INT64_SAFE:
        R = ia * kp[i].astype(np.int64) + i0
        for b, kj in zip(ib, k):
            if b:
                R = R + b * kj.astype(np.int64)
    else:
        R = np.full(len(k[0]), i0, dtype=object) + ia * kp[i].astype(object)
        for b, kj in zip(ib, k):
            if b:
                R = R + b * kj.astype(object)
    return R, D


def unique_rows(cols):
    """Distinct rows of integer columns: ``(rows as tuples, inverse index array)``."""
    if all(c.dtype != object for c in cols):
        M = np.stack(cols, axis=1)
        uniq, inv = np.unique(M, axis=0, return_inverse=True)
        return [tuple(int(x) for x in row) for row in uniq], np.asarray(inv).reshape(-1)
    seen: dict = {}
    inv = np.empty(len(cols[0]), dtype=np.int64)
    for p in range(len(cols[0])):
        inv[p] = seen.setdefault(tuple(int(c[p]) for c in cols), len(seen))
    return list(seen), inv


# ------------------------------------------------------------------- disturbances
def w_mid_half(amap, i):
    """``(m_i, h_i)``: ``(E w)_i`` ranges over ``[m_i − h_i, m_i + h_i]`` for ``w ∈ W``."""
    if amap.E is None:
        return Fraction(0), Fraction(0)
    m = sum((e * (lo + hi) / 2 for e, lo, hi in zip(amap.E[i], amap.W.lo, amap.W.hi)), Fraction(0))
    h = sum((abs(e) * (hi - lo) / 2 for e, lo, hi in zip(amap.E[i], amap.W.lo, amap.W.hi)), Fraction(0))
    return m, h


def w_vertices(amap):
    """The vertices of the box W (``[()]`` for a map without disturbance)."""
    if amap.E is None:
        return [()]
    return list(itertools.product(*[sorted({lo, hi}) for lo, hi in zip(amap.W.lo, amap.W.hi)]))


def w_any(amap):
    """One point of W (its lower corner); ``[]`` for a map without disturbance."""
    return [] if amap.E is None else list(amap.W.lo)


def Ew(amap, w, i):
    """``(E w)_i`` exactly (0 without disturbance)."""
    if amap.E is None or not w:
        return Fraction(0)
    return sum((e * x for e, x in zip(amap.E[i], w)), Fraction(0))


def sqrt_up(x: Fraction, bits: int = 64) -> Fraction:
    """A rational upper bound of √x (x ≥ 0), within 2^-bits of it (relative to 1)."""
    x = Fraction(x)
    if x <= 0:
        return Fraction(0)
    S = 1 << bits
    return Fraction(math.isqrt((x.numerator * S * S) // x.denominator) + 1, S)


# ------------------------------------------------- exact rows of a polyhedral norm
# the int64 approximation of a row is used only when its error bound leaves this many
# bits of resolution above it (otherwise the exact Python-integer path)
APPROX_SPARE_BITS = 20


class RowInts:
    """Exact values ``X_p = Σ_k ca_k k'_k,p + Σ_j cb_j k_j,p + c0`` (rational coefficients)
    over the transition pairs p, compared with rational thresholds in integer arithmetic.

    Three representations, all exact in what they answer:

    * ``int64``: ``X = R / D`` with the common denominator D, when the bound of |R| is below
      INT64_SAFE (the integer path of :func:`residual_ints`);
    * ``object``: the same with Python integers;
    * ``approx``: for huge denominators (the dyadic centres of enclosed maps), ``R`` is the
      int64 sum of the coefficients rounded at a scale S = 2^s, with an exact integer error
      bound ``err`` (``|S·X − R| ≤ err``): a comparison that the bound decides is decided,
      and the few pairs it leaves open are evaluated exactly with Python integers."""

    def __init__(self, lat, ca, cb, c0, k, kp):
        coefs = [Fraction(x) for x in list(ca) + list(cb)]
        c0 = Fraction(c0)
        self.arrs = list(kp) + list(k)
        kmax = [max(abs(lo), abs(hi)) for lo, hi in zip(lat.k_lo, lat.k_hi)] * 2
        D = math.lcm(c0.denominator, *(c.denominator for c in coefs))
        self.ints, self.i0, self.D = [int(c * D) for c in coefs], int(c0 * D), D
        bound = sum(abs(b) * km for b, km in zip(self.ints, kmax)) + abs(self.i0)
        n = len(self.arrs[0]) if self.arrs else 0
        if bound < INT64_SAFE:
            self.kind, self.S, self.err = "int64", D, 0
            self.R = self._sum([np.int64(b) for b in self.ints], self.i0, np.int64, n)
            return
        mag = sum((abs(c) * km for c, km in zip(coefs, kmax)), abs(c0)) + 1
        s = (INT64_SAFE // 4 // math.ceil(mag)).bit_length() - 1          # S·mag < INT64_SAFE/4
        if s >= APPROX_SPARE_BITS + (sum(kmax) + 2).bit_length():
            S = 1 << s
            ri = [round(c * S) for c in coefs]
            r0 = round(c0 * S)
            self.kind, self.S = "approx", S
            self.err = math.ceil(sum((abs(c * S - r) * km for c, r, km in zip(coefs, ri, kmax)), abs(c0 * S - r0)))
            self.R = self._sum([np.int64(r) for r in ri], r0, np.int64, n)
            return
        self.kind, self.S, self.err = "object", D, 0
        self.R = self._sum(self.ints, self.i0, object, n)

    def _sum(self, coefs, const, dtype, n, idx=None):
        out = np.full(n if idx is None else len(idx), const, dtype=dtype)
        for b, arr in zip(coefs, self.arrs):
            if b:
                a = arr if idx is None else arr[idx]
                out = out + b * a.astype(dtype)
        return out

    def _exact(self, idx) -> np.ndarray:
        """The exact numerators D·X at the positions ``idx`` (Python integers)."""
        return self._sum(self.ints, self.i0, object, len(self.arrs[0]), idx)

    def gt(self, tau) -> np.ndarray:
        """Exactly ``|X_p| > tau`` for every pair (bool array)."""
        A = np.abs(self.R)
        ft = math.floor(Fraction(tau) * self.S)
        if self.kind != "approx":
            if ft >= INT64_SAFE and self.kind == "int64":
                return np.zeros(len(A), dtype=bool)      # int64 residuals are below 2^62
            return np.asarray(A > max(ft, -1), dtype=bool)
        # |S·X − R| ≤ err: |R| > ft + err ⇒ |X| > tau;  |R| ≤ ft − err ⇒ |X| ≤ tau
        hi_t, lo_t = ft + self.err, ft - self.err       # |R| < INT64_SAFE: clamp into int64's range
        sure = A > max(hi_t, -1) if hi_t < INT64_SAFE else np.zeros(len(A), dtype=bool)
        never = A <= min(lo_t, INT64_SAFE) if lo_t >= 0 else np.zeros(len(A), dtype=bool)
        out = sure
        open_ = np.flatnonzero(~sure & ~never)
        if len(open_):
            fd = math.floor(Fraction(tau) * self.D)
            out = out.copy()
            out[open_] = np.abs(self._exact(open_)) > fd
        return out

    def value(self, pos: int) -> Fraction:
        """The exact X at one pair."""
        return Fraction(int(self._exact(np.array([pos], dtype=np.int64))[0]), self.D)

    def max_abs(self) -> Fraction:
        """The exact max_p |X_p| (there is at least one pair)."""
        A = np.abs(self.R)
        if self.kind != "approx":
            return Fraction(int(np.max(A)), self.D)
        m = int(np.max(A))
        cand = np.flatnonzero(A >= m - 2 * self.err)        # the true max is ≥ (m − err)/S
        return Fraction(int(np.max(np.abs(self._exact(cand)))), self.D)

    def magnitude(self) -> np.ndarray:
        """|R| (a ranking of |X| up to the error bound; for choosing among witnesses)."""
        return np.abs(self.R)
