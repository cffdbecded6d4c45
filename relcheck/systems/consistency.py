"""Exact consistency tests of the observer and the controller for ∞-norm relations:
"is there a plant state ξ in these balls whose successor x' lies in those balls and
measures y'?" — a tiny LP decided by :mod:`relcheck.smt.lp` (exact rationals).

Variables are ``(ξ_1..ξ_n, w_1..w_q, u_1..u_m)``: the plant state, the disturbance of the
map (if any) and, for a box input set, the plant input.
"""
from __future__ import annotations

from fractions import Fraction

from ..smt import lp


def consistent_inf(plant, amap, u, xi_balls, xp_balls, out_mode, y, u_cell=None, memo=None) -> bool | None:
    """``u``: the plant input (constant) or None with ``u_cell`` = per-dimension
    ``(lo, hi, hi_strict)`` bounds.  Balls are ``(weights, centre, radius)`` of the
    weighted ∞-norm; each side's balls enter as their intersection box (two rows per
    axis).  ``memo``: a dict kept by the caller across calls, holding the rows that depend
    only on (map, input, output mode, measurement).  Returns None when the elimination is
    too large."""
    n = plant.n
    if xi_balls:
        box = _box(xi_balls, n)
        if box is None:
            return False
    if xp_balls:
        pbox = _box(xp_balls, n)
        if pbox is None:
            return False
    key = (id(amap), u, out_mode, y, None if u_cell is None else tuple(u_cell))
    got = memo.get(key) if memo is not None else None
    if got is None:
        got = _static_rows(plant, amap, u, out_mode, y, u_cell)
        if memo is not None:
            memo[key] = got + (amap,)        # the map is kept alive with its id
    eye, coef, const, static, nv = got[:5]
    if static is False:
        return False
    rows = []
    if xi_balls:
        for i in range(n):
            rows.append((eye[i][0], box[1][i], False))
            rows.append((eye[i][1], -box[0][i], False))
    if xp_balls:
        for i in range(n):
            rows.append((coef[i][0], pbox[1][i] - const[i], False))
            rows.append((coef[i][1], const[i] - pbox[0][i], False))
    return lp.feasible_integer(lp.integer_rows(rows) + static, nv)


def _static_rows(plant, amap, u, out_mode, y, u_cell):
    """The rows of a consistency LP that do not depend on the balls: the disturbance box,
    the input cell and the measurement; with the unit rows of ξ and the successor's
    coefficient rows (each with its negation) and constants.  ``False`` rows: the
    measurement is impossible in that mode."""
    n = plant.n
    q = len(amap.E[0]) if amap.E is not None else 0
    m = plant.m if u is None else 0
    nv = n + q + m
    unit = [tuple(Fraction(int(i == j)) for j in range(nv)) for i in range(nv)]
    neg = lambda a: tuple(-x for x in a)
    eye = [(unit[i], neg(unit[i])) for i in range(n)]
    # successor x' = A ξ + E w + B u + c
    coef, const = [], []
    for i in range(n):
        a = tuple(Fraction(x) for x in list(amap.A[i]) + (list(amap.E[i]) if q else []) + (list(amap.B[i]) if m else []))
        coef.append((a, neg(a)))
        k = amap.c[i]
        if u is not None:
            k += sum((Fraction(b) * Fraction(uu) for b, uu in zip(amap.B[i], u)), Fraction(0))
        const.append(k)
    rows = []
    for p in range(q):
        rows.append((unit[n + p], amap.W.hi[p], False))
        rows.append((neg(unit[n + p]), -amap.W.lo[p], False))
    if m:
        for p, (lo, hi, hi_strict) in enumerate(u_cell):
            rows.append((unit[n + q + p], hi, hi_strict))
            rows.append((neg(unit[n + q + p]), -lo, False))
    out = plant.outputs[out_mode]
    if out.kind == "constant":
        if tuple(out.value) != tuple(y):
            return eye, coef, const, False, nv
    else:
        for r, row in enumerate(out.C):
            a = tuple(sum((row[i] * coef[i][0][j] for i in range(n)), Fraction(0)) for j in range(nv))
            cst = sum((row[i] * const[i] for i in range(n)), Fraction(0))
            rows += lp.output_rows(a, cst, Fraction(y[r]), out.step, out.ties)
    return eye, coef, const, lp.integer_rows(rows), nv


def _box(balls, n):
    """The intersection of (at least one) weighted ∞-norm balls ``(weights, centre,
    radius)``: the box ``(lo, hi)``, or None when it is empty."""
    lo, hi = None, None
    for wts, c, r in balls:
        r = r if type(r) is Fraction else Fraction(r)
        if lo is None:
            lo = [c[i] - r / wts[i] for i in range(n)]
            hi = [c[i] + r / wts[i] for i in range(n)]
            continue
        for i in range(n):
            d = r / wts[i]
            a, b = c[i] - d, c[i] + d
            if a > lo[i]:
                lo[i] = a
            if b < hi[i]:
                hi[i] = b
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
