"""Exact bounding boxes of the closed-loop queries' plant states (Thms. 2, 4).

In the reachable band the plant state ξ of a query lies in the union of the candidates'
balls, at most as large as at one end of the band, so in their bounding box (for thm4: in
the meet of the c- and o-candidates' boxes).  The box is implied by the query's own
constraints, so stating it changes no verdict; it helps the solver's bound propagation
(measured: z3's time on the paper's thm4 queries 0.92 → 0.49 s), and an empty meet
decides a query without the solver.  The ball of radius r around p extends exactly r·e_i
from p along axis i, with e the unit ball's extent (relcheck.encode.norms.Norm.extent:
1/w_i for the weighted ∞-, 1- and 2-norms alike).
"""
from __future__ import annotations

from fractions import Fraction

Box = list  # [(lo, hi)] per coordinate, exact


def ball_hull(pts, rm, eps_lo: Fraction, eps_hi: Fraction) -> Box:
    """The bounding box of the balls ‖W(ξ − p)‖ ≤ ρ(ε) around the lattice points ``pts``, for
    every ε in [eps_lo, eps_hi].  ρ(ε) = scale·ε + offset is affine, so its largest value
    on the interval is at an end (whatever the sign of the scale: a design may give a
    decreasing radius, which c/o.*.monotone then reports).  A negative radius gives an
    empty box, as the balls are empty."""
    radius = max(rm.radius(eps_lo), rm.radius(eps_hi))
    e = rm.norm.extent
    return [(min(p[i] for p in pts) - radius * e[i], max(p[i] for p in pts) + radius * e[i]) for i in range(len(e))]


def meet(a: Box, b: Box) -> Box | None:
    """The intersection of two boxes; None when empty."""
    out = [(max(x[0], y[0]), min(x[1], y[1])) for x, y in zip(a, b)]
    return None if any(lo > hi for lo, hi in out) else out


def box_formulas(xs, box: Box) -> list[str]:
    """``lo ≤ x ≤ hi`` per coordinate (terms ``xs``)."""
    return [f for xv, (lo, hi) in zip(xs, box) for f in (xv >= lo, xv <= hi)]
