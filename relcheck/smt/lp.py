"""Exact feasibility of small systems of linear inequalities (Fourier–Motzkin elimination
over the rationals, strict inequalities included).

Used by the observer and the controller for their ∞-norm consistency tests, which are
tiny LPs (a few variables): exact, independent of the SMT solver, and much faster than a
solver round trip.  A row is ``(a, b, strict)`` meaning ``a·x < b`` (strict) or ``a·x ≤ b``.
"""
from __future__ import annotations

import math
from fractions import Fraction

from ..model.lattice import level_interval

Row = tuple[tuple[Fraction, ...], Fraction, bool]
MAX_ROWS = 4000


def _integer_row(a, b, s):
    a = [x if isinstance(x, Fraction) else Fraction(x) for x in a]
    b = b if isinstance(b, Fraction) else Fraction(b)
    den = math.lcm(*(x.denominator for x in a), b.denominator)
    ia = [x.numerator * (den // x.denominator) for x in a]
    ib = b.numerator * (den // b.denominator)
    g = math.gcd(*ia, ib)
    if g > 1:
        ia = [x // g for x in ia]
        ib //= g
    return tuple(ia), ib, bool(s)


def _tighten(rows):
    """Keep, for each coefficient vector, only the tightest bound."""
    best = {}
    for a, b, s in rows:
        old = best.get(a)
        if old is None or b < old[0] or (b == old[0] and s and not old[1]):
            best[a] = (b, s)
    return [(a, b, s) for a, (b, s) in best.items()]


def feasible(rows: list[Row], nvars: int) -> bool | None:
    """True/False for the exact feasibility of the system; None if elimination blew up
    (more than MAX_ROWS rows: the caller falls back to the SMT solver).  Rows are scaled
    to integers; each elimination step combines a positive and a negative row so that
    the variable cancels, and bounds with equal coefficients keep only the tightest."""
    return feasible_integer([_integer_row(a, b, s) for a, b, s in rows], nvars)


def integer_rows(rows: list[Row]) -> list:
    """Rows scaled to integer coefficients (for :func:`feasible_integer`)."""
    return [_integer_row(a, b, s) for a, b, s in rows]


def feasible_integer(rows: list, nvars: int) -> bool | None:
    """:func:`feasible` of rows already scaled by :func:`integer_rows`."""
    cur = _tighten(rows)
    for v in range(nvars - 1, -1, -1):
        if v <= 1:
            return _last_two(cur) if v == 1 else _Bounds().fold_all(cur)
        pos, neg, new = [], [], []
        for r in cur:
            c = r[0][v]
            (pos if c > 0 else neg if c < 0 else new).append(r)
        for ap, bp, sp in pos:
            cp = ap[v]
            for an, bn, sn in neg:
                cn = -an[v]
                a = tuple(cn * x + cp * y for x, y in zip(ap, an))
                bb = cn * bp + cp * bn
                g = math.gcd(*a, bb)
                if g > 1:
                    a = tuple(x // g for x in a)
                    bb //= g
                new.append((a, bb, sp or sn))
        cur = []
        for a, bb, s in new:
            if not any(a):
                if (s and not 0 < bb) or (not s and not 0 <= bb):
                    return False
                continue
            cur.append((a, bb, s))
        cur = _tighten(cur)
        if len(cur) > MAX_ROWS:
            return None
    return True


class _Bounds:
    """The bounds on x_0 of rows in x_0 alone, kept as integer fractions (num, den > 0)
    with their strictness; rows 0 ≤ b are checked as they come."""

    def __init__(self):
        self.lo = self.hi = None          # (num, den, strict)
        self.ok = True

    def fold(self, c: int, b: int, s: bool) -> None:
        """Add the row c·x ≤ b (c·x < b when s)."""
        if c == 0:
            if (s and not 0 < b) or (not s and not 0 <= b):
                self.ok = False
        elif c > 0:                                   # x ≤ b/c
            h = self.hi
            if h is None or b * h[1] < h[0] * c or (b * h[1] == h[0] * c and s):
                self.hi = (b, c, s)
        else:                                         # x ≥ b/c = (−b)/(−c)
            lo = self.lo
            if lo is None or -b * lo[1] > lo[0] * -c or (-b * lo[1] == lo[0] * -c and s):
                self.lo = (-b, -c, s)

    def feasible(self) -> bool:
        if not self.ok:
            return False
        if self.lo is None or self.hi is None:
            return True
        (ln, ld, ls), (hn, hd, hs) = self.lo, self.hi
        return ln * hd < hn * ld or (ln * hd == hn * ld and not ls and not hs)

    def fold_all(self, rows) -> bool:
        for a, b, s in rows:
            self.fold(a[0], b, s)
        return self.feasible()


def _last_two(rows) -> bool:
    """Feasibility of rows in (x_0, x_1): eliminate x_1 pairwise and fold each combined row
    straight into the bounds of x_0, exactly (no row is stored; the pairwise elimination
    of x_0 as well would be quadratic in the combined rows)."""
    acc = _Bounds()
    pos, neg = [], []
    for a, b, s in rows:
        c1 = a[1]
        if c1 > 0:
            pos.append((a[0], c1, b, s))
        elif c1 < 0:
            neg.append((a[0], -c1, b, s))
        else:
            acc.fold(a[0], b, s)
            if not acc.ok:
                return False
    for a0p, cp, bp, sp in pos:
        for a0n, cn, bn, sn in neg:
            acc.fold(cn * a0p + cp * a0n, cn * bp + cp * bn, sp or sn)
        if not acc.ok:
            return False
    return acc.feasible()


def box_rows(coef_rows, const, lo, hi) -> list[Row]:
    """Rows for ``lo_i ≤ coef_i·x + const_i ≤ hi_i``."""
    out = []
    for a, c, l, h in zip(coef_rows, const, lo, hi):
        out.append((tuple(a), h - c, False))
        out.append((tuple(-x for x in a), c - l, False))
    return out


def output_rows(row_coef, const, y: Fraction, step: Fraction, ties: str) -> list[Row]:
    """Rows for ``round((row·x + const)/step) = y/step`` with the tie rule (see
    :func:`relcheck.model.lattice.round_ratio`)."""
    k = y / step
    if k.denominator != 1:
        return [((Fraction(0),) * len(row_coef), Fraction(-1), False)]   # infeasible
    a = tuple(Fraction(x) / step for x in row_coef)
    c = Fraction(const) / step
    # t = a·x + c must lie in the level interval of k
    lo, lo_strict, hi, hi_strict = level_interval(int(k), ties)
    return [(a, hi - c, hi_strict), (tuple(-x for x in a), c - lo, lo_strict)]
