"""Exact consistency tests of the observer and the controller for ∞-type relations
(weighted or polyhedral ∞-norms): "is there a plant state ξ in these balls whose successor
x' lies in those balls and measures y'?" — a tiny LP decided by :mod:`relcheck.smt.lp`
(exact rationals).

Variables are ``(ξ_1..ξ_n, w_1..w_q, u_1..u_m)``: the plant state, the disturbance of the
map (if any) and, for a box input set, the plant input.  A ball of an ∞-type norm is an
intersection of slabs ``|t_i · (x − c)| ≤ r``; the balls of one side enter as the
intersection of their slabs (two rows per distinct direction).  For an enclosed (sampled)
map the successor carries the term d of docs/semantics.md §1.13; it is bounded here by a
constant over the ξ balls' bounding box, which makes the test a superset filter (sound:
the observer and the controller may keep more candidates, and thm2 / thm4 decide).
"""
from __future__ import annotations

from fractions import Fraction

from ..smt import lp


def consistent_inf(plant, amap, u, xi_balls, xp_balls, out_mode, y, u_cell=None, memo=None) -> bool | None:
    """``u``: the plant input (constant) or None with ``u_cell`` = per-dimension
    ``(lo, hi, hi_strict)`` bounds.  Balls are ``(norm, centre, radius)`` of ∞-type norms
    (relcheck.encode.norms.Norm).  ``memo``: a dict kept by the caller across calls,
    holding the rows that depend only on (map, input, output mode, measurement).  Returns
    None when the elimination is too large."""
    n = plant.n
    if xi_balls:
        box = _slabs_memo(xi_balls, memo)
        if box is None:
            return False
    if xp_balls:
        pbox = _slabs_memo(xp_balls, memo)
        if pbox is None:
            return False
    key = (id(amap), u, out_mode, y, None if u_cell is None else tuple(u_cell))
    got = memo.get(key) if memo is not None else None
    if got is None:
        got = _static_rows(plant, amap, u, out_mode, y, u_cell)
        got = got + (_static_rows(plant, amap, u, out_mode, y, u_cell, measurement=False)[3],)
        if memo is not None:
            memo[key] = got = got + (amap, {})   # the map is kept alive with its id; rows per direction
    eye, coef, const, static, nv = got[:5]
    if static is False:
        return False
    pad = (Fraction(0),) * (nv - n)
    b = _d_bound(plant, amap, u, xi_balls) if amap.radius is not None and xi_balls else None
    rows = []
    if xi_balls:
        for t, (lo, hi) in box.items():
            rows.append((t + pad, hi, False))
            rows.append((tuple(-x for x in t) + pad, -lo, False))
    if xp_balls:
        along = got[7] if len(got) > 7 else {}
        for t, (lo, hi) in pbox.items():
            ak = along.get(t)
            if ak is None:          # t·(A, E, B) and t·(c + B u): fixed per (map, input, direction)
                ak = along[t] = (tuple(sum((t[i] * coef[i][0][j] for i in range(n) if t[i]), Fraction(0)) for j in range(nv)),
                                 sum((t[i] * const[i] for i in range(n) if t[i]), Fraction(0)))
            a, k = ak
            slack = sum((abs(t[i]) * b[i] for i in range(n)), Fraction(0)) if b else Fraction(0)
            rows.append((a, hi - k + slack, False))
            rows.append((tuple(-x for x in a), k - lo + slack, False))
    extra = _output_slack_rows(plant, amap, coef, const, out_mode, y, b, nv) if b else None
    if extra is not None:          # the measurement with the d term: the relaxed rows replace the static ones
        static = got[5]
        return lp.feasible_integer(lp.integer_rows(rows + extra) + static, nv)
    return lp.feasible_integer(lp.integer_rows(rows) + got[3], nv)


def _static_rows(plant, amap, u, out_mode, y, u_cell, measurement=True):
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
    elif measurement:
        for r, row in enumerate(out.C):
            a = tuple(sum((row[i] * coef[i][0][j] for i in range(n)), Fraction(0)) for j in range(nv))
            cst = sum((row[i] * const[i] for i in range(n)), Fraction(0))
            rows += lp.output_rows(a, cst, Fraction(y[r]), out.step, out.ties)
    return eye, coef, const, lp.integer_rows(rows), nv


def _slabs_memo(balls, memo):
    """:func:`_slabs`, remembered in ``memo`` by the balls' exact data (a controller asks
    about the same few balls for every measurement and edge)."""
    if memo is None:
        return _slabs(balls)
    key = ("slabs",) + tuple((id(norm), tuple(c), r) for norm, c, r in balls)
    got = memo.get(key)
    if got is None:
        got = memo[key] = (_slabs(balls), [norm for norm, _, _ in balls])   # the norms kept alive with their ids
    return got[0]


def _slabs(balls):
    """The intersection of (at least one) balls ``(norm, centre, radius)`` of ∞-type norms
    as slabs ``{direction: (lo, hi)}`` with ``lo ≤ t · x ≤ hi`` (directions scaled so their
    largest coefficient is 1, so that parallel rows of different balls meet), or None when
    it is empty."""
    out: dict = {}
    for norm, c, r in balls:
        r = r if type(r) is Fraction else Fraction(r)
        for row in norm.rows:
            s = max(abs(x) for x in row)
            t = tuple(x / s for x in row)
            tc = sum((ti * Fraction(ci) for ti, ci in zip(t, c) if ti), Fraction(0))
            lo, hi = tc - r / s, tc + r / s
            got = out.get(t)
            if got is None:
                out[t] = (lo, hi)
            else:
                out[t] = (max(got[0], lo), min(got[1], hi))
    if any(lo > hi for lo, hi in out.values()):
        return None
    return out


def _d_bound(plant, amap, u, xi_balls):
    """A constant bound on the enclosure term |d_i| over the first ξ ball's bounding box
    (the ball lies in centre ± radius·extent; |w| and, for a box input set, |u| at their
    boxes' ends)."""
    norm, c, r = xi_balls[0]
    big = [abs(Fraction(cj)) + Fraction(r) * e for cj, e in zip(c, norm.extent)]
    if u is None:
        u = [max(abs(lo), abs(hi)) for lo, hi in zip(plant.inputs.box.lo, plant.inputs.box.hi)]
    w = [max(abs(lo), abs(hi)) for lo, hi in zip(amap.W.lo, amap.W.hi)] if amap.E is not None else None
    return amap.radius.bound(big, u, w)


def _output_slack_rows(plant, amap, coef, const, out_mode, y, b, nv):
    """The measurement rows of :func:`_static_rows` relaxed by the enclosure term's bound
    (``|(C d)_r| ≤ Σ_i |C_ri| b_i``); None for a constant output (d does not matter)."""
    out = plant.outputs[out_mode]
    if out.kind == "constant":
        return None
    n = plant.n
    rows = []
    for r, row in enumerate(out.C):
        a = tuple(sum((row[i] * coef[i][0][j] for i in range(n)), Fraction(0)) for j in range(nv))
        cst = sum((row[i] * const[i] for i in range(n)), Fraction(0))
        slack = sum((abs(row[i]) * b[i] for i in range(n)), Fraction(0)) / out.step
        got = lp.output_rows(a, cst, Fraction(y[r]), out.step, out.ties)
        rows += got if len(got) != 2 else [(a_, k + slack, strict) for a_, k, strict in got]
    return rows


def nearest_cell(rm, uc, inputs, box):
    """The input cell matched to the abstract input ``uc`` (scalar, nearest; ties to the
    larger input), intersected with the box: ``[(lo, hi, hi_strict)]``."""
    vals = sorted(v[0] for v in inputs)
    i = vals.index(uc[0])
    lo = (vals[i - 1] + vals[i]) / 2 if i > 0 else box.lo[0]
    hi = (vals[i] + vals[i + 1]) / 2 if i + 1 < len(vals) else box.hi[0]
    strict = i + 1 < len(vals)
    return [(max(lo, box.lo[0]), min(hi, box.hi[0]), strict and hi <= box.hi[0])]
