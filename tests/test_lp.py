"""The exact LP of the consistency tests (relcheck.smt.lp) against an independent
reference: plain Fourier–Motzkin down to no variable, written here, on random systems with
strict and non-strict rows, ties on the bounds and empty systems."""
from __future__ import annotations

import random
from fractions import Fraction as F

import pytest

from relcheck.smt import lp


def _reference(rows, nvars):
    """Fourier–Motzkin over Fractions, every variable eliminated pairwise."""
    cur = [(tuple(F(x) for x in a), F(b), s) for a, b, s in rows]
    for v in range(nvars - 1, -1, -1):
        pos = [r for r in cur if r[0][v] > 0]
        neg = [r for r in cur if r[0][v] < 0]
        new = [r for r in cur if r[0][v] == 0]
        for ap, bp, sp in pos:
            for an, bn, sn in neg:
                cp, cn = ap[v], -an[v]
                new.append((tuple(cn * x + cp * y for x, y in zip(ap, an)), cn * bp + cp * bn, sp or sn))
        cur = new
    return all((0 < b) if s else (0 <= b) for _, b, s in cur)


def _random_rows(rng, nvars, m):
    vals = [F(rng.randint(-6, 6), rng.randint(1, 4)) for _ in range(40)]
    rows = []
    for _ in range(m):
        a = tuple(rng.choice(vals) for _ in range(nvars))
        rows.append((a, rng.choice(vals), rng.random() < 0.3))
    return rows


@pytest.mark.parametrize("seed", range(200))
def test_matches_plain_fourier_motzkin(seed):
    rng = random.Random(seed)
    nvars = rng.randint(1, 3)
    rows = _random_rows(rng, nvars, rng.randint(0, 9))
    assert lp.feasible(rows, nvars) == _reference(rows, nvars)


@pytest.mark.parametrize("lo_strict, hi_strict, expected", [
    (False, False, True), (True, False, False), (False, True, False), (True, True, False)])
def test_touching_bounds(lo_strict, hi_strict, expected):
    """x ≥ 1 and x ≤ 1 (each strict or not) in 1-D and with a free second variable."""
    rows = [((F(-2),), F(-2), lo_strict), ((F(3),), F(3), hi_strict)]
    assert lp.feasible(rows, 1) is expected
    rows2 = [((F(-2), F(0)), F(-2), lo_strict), ((F(3), F(0)), F(3), hi_strict), ((F(1), F(1)), F(10), False)]
    assert lp.feasible(rows2, 2) is expected


def test_a_polygon_pair_is_fast_and_exact():
    """Two 48-facet polygons in the plane (the consistency test of a 24-direction norm):
    the last variable is decided by its bounds, not by 10⁶ pairs; the touching case is
    feasible and a gap of 10⁻¹² is not."""
    import math
    dirs = [(F(round(math.cos(math.pi * i / 24) * 1000), 1000), F(round(math.sin(math.pi * i / 24) * 1000), 1000))
            for i in range(24)]

    def ball(cx, cy, r):
        out = []
        for t in dirs:
            k = t[0] * cx + t[1] * cy
            out += [(t, k + r, False), ((-t[0], -t[1]), r - k, False)]
        return out
    r = max(abs(t[0]) for t in dirs)                            # |t·(1, 0)| ≤ r: both balls reach x = 1
    assert lp.feasible(ball(F(0), F(0), r) + ball(F(2), F(0), r), 2) is True
    assert lp.feasible(ball(F(0), F(0), r) + ball(F(2) + F(1, 10 ** 12), F(0), r), 2) is False
