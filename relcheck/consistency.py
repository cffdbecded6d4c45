"""Exact consistency tests of the observer and the controller for ∞-norm relations:
"is there a plant state ξ in these balls whose successor x' lies in those balls and
measures y'?" — a tiny LP decided by :mod:`relcheck.lp` (exact rationals).

Variables are ``(ξ_1..ξ_n, w_1..w_q, u_1..u_m)``: the plant state, the disturbance of the
map (if any) and, for a box input set, the plant input.
"""
from __future__ import annotations

from fractions import Fraction

from . import lp


def _zero(k):
    return (Fraction(0),) * k


def consistent_inf(plant, amap, u, xi_balls, xp_balls, out_mode, y, u_cell=None) -> bool | None:
    """``u``: the plant input (constant) or None with ``u_cell`` = per-dimension
    ``(lo, hi, hi_strict)`` bounds.  Balls are ``(weights, centre, radius)`` of the
    weighted ∞-norm.  Returns None when the elimination is too large."""
    n = plant.n
    q = len(amap.E[0]) if amap.E is not None else 0
    m = plant.m if u is None else 0
    nv = n + q + m
    rows = []
    # ξ coefficient rows
    eye = [tuple(Fraction(int(i == j)) for j in range(nv)) for i in range(n)]
    # the balls of each side intersect in a box: two rows per axis instead of two per ball
    if xi_balls:
        box = _box(xi_balls, n)
        if box is None:
            return False
        for i in range(n):
            rows.append((eye[i], box[1][i], False))
            rows.append((tuple(-x for x in eye[i]), -box[0][i], False))
    # successor x' = A ξ + E w + B u + c
    coef, const = [], []
    for i in range(n):
        a = list(amap.A[i]) + (list(amap.E[i]) if q else []) + (list(amap.B[i]) if m else [])
        coef.append(tuple(Fraction(x) for x in a))
        k = amap.c[i]
        if u is not None:
            k += sum((Fraction(b) * Fraction(uu) for b, uu in zip(amap.B[i], u)), Fraction(0))
        const.append(k)
    if xp_balls:
        pbox = _box(xp_balls, n)
        if pbox is None:
            return False
        for i in range(n):
            rows.append((coef[i], pbox[1][i] - const[i], False))
            rows.append((tuple(-x for x in coef[i]), const[i] - pbox[0][i], False))
    if q:
        for p in range(q):
            e = tuple(Fraction(int(j == n + p)) for j in range(nv))
            rows.append((e, amap.W.hi[p], False))
            rows.append((tuple(-x for x in e), -amap.W.lo[p], False))
    if m:
        for p, (lo, hi, hi_strict) in enumerate(u_cell):
            e = tuple(Fraction(int(j == n + q + p)) for j in range(nv))
            rows.append((e, hi, hi_strict))
            rows.append((tuple(-x for x in e), -lo, False))
    out = plant.outputs[out_mode]
    if out.kind == "constant":
        if tuple(out.value) != tuple(y):
            return False
    else:
        for r, row in enumerate(out.C):
            a = tuple(sum((row[i] * coef[i][j] for i in range(n)), Fraction(0)) for j in range(nv))
            cst = sum((row[i] * const[i] for i in range(n)), Fraction(0))
            rows += lp.output_rows(a, cst, Fraction(y[r]), out.step, out.ties)
    return lp.feasible(rows, nv)


def _box(balls, n):
    """The intersection of (at least one) weighted ∞-norm balls ``(weights, centre,
    radius)``: the box ``(lo, hi)``, or None when it is empty."""
    lo, hi = None, None
    for wts, c, r in balls:
        r = Fraction(r)
        l_ = [Fraction(c[i]) - r / wts[i] for i in range(n)]
        h_ = [Fraction(c[i]) + r / wts[i] for i in range(n)]
        lo = l_ if lo is None else [max(a, b) for a, b in zip(lo, l_)]
        hi = h_ if hi is None else [min(a, b) for a, b in zip(hi, h_)]
    if any(a > b for a, b in zip(lo, hi)):
        return None
    return lo, hi


def nearest_cell(rm, uc, inputs, box):
    """The input cell matched to the abstract input ``uc`` (scalar, nearest; ties to the
    larger input), intersected with the box: ``[(lo, hi, hi_strict)]``."""
    vals = sorted(v[0] for v in inputs)
    i = vals.index(uc[0])
    lo = (vals[i - 1] + vals[i]) / 2 if i > 0 else box.lo[0]
    hi = (vals[i] + vals[i + 1]) / 2 if i + 1 < len(vals) else box.hi[0]
    strict = i + 1 < len(vals)
    return [(max(lo, box.lo[0]), min(hi, box.hi[0]), strict and hi <= box.hi[0])]
