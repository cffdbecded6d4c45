"""An exact linear programme: maximise a linear objective over a polyhedron given with one
of its points, in rational arithmetic (the simplex method with Bland's rule).

The tightest-κ optimisation (:mod:`.sup_kappa`) uses it on one polyhedron of the negated
step condition at a time: the polyhedron is the closure of a conjunction of linear atoms
that a solver model satisfies, so a feasible point is known and no phase one is needed.
Variables are free (each is split into a positive and a negative part); rows are
``Σ_v a_v x_v ≤ b``.  Every number is a :class:`fractions.Fraction`; Bland's rule (the
smallest eligible index enters and leaves) rules out cycling, so the method ends.

(The project's other exact LP tool, :mod:`relcheck.smt.lp`, decides feasibility by
Fourier–Motzkin elimination; it has no optimum routine, and projecting out a dozen
variables there would be far slower than a few pivots.)
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ...model.errors import InternalError


@dataclass
class LPResult:
    """``unbounded``: the objective grows without bound; otherwise ``value`` is the exact
    maximum, attained at the vertex ``point`` (a dict over the variables)."""

    unbounded: bool
    value: Fraction | None = None
    point: dict | None = None


def maximize(objective: dict, rows: list, start: dict) -> LPResult:
    """max Σ c_v x_v subject to ``rows`` (pairs ``(coefficients dict, bound)`` meaning
    Σ a_v x_v ≤ bound), from the feasible point ``start``.  Variables missing from
    ``start`` start at 0."""
    names = sorted({v for a, _ in rows for v in a} | set(objective))
    x0 = {v: Fraction(start.get(v, 0)) for v in names}
    V, R = len(names), len(rows)
    # y = x − x0 = p − m with p, m ≥ 0; rows a·(p − m) + s = b − a·x0 ≥ 0 (s ≥ 0 the slacks)
    T = []
    for i, (a, b) in enumerate(rows):
        rhs = Fraction(b) - sum((Fraction(c) * x0[v] for v, c in a.items()), Fraction(0))
        if rhs < 0:
            raise InternalError(f"exact LP: the start point violates row {i} by {-rhs}")
        coef = [Fraction(a.get(v, 0)) for v in names]
        row = coef + [-c for c in coef] + [Fraction(int(k == i)) for k in range(R)] + [rhs]
        T.append(row)
    c = [Fraction(objective.get(v, 0)) for v in names]
    z = [-x for x in c] + list(c) + [Fraction(0)] * R + [Fraction(0)]    # z − c·y = 0
    basis = [2 * V + i for i in range(R)]
    while True:
        enter = next((j for j in range(2 * V + R) if z[j] < 0), None)
        if enter is None:
            break
        best = None
        for i, row in enumerate(T):
            if row[enter] > 0:
                ratio = row[-1] / row[enter]
                if best is None or ratio < best[0] or (ratio == best[0] and basis[i] < basis[best[1]]):
                    best = (ratio, i)
        if best is None:
            return LPResult(True)
        _pivot(T, z, best[1], enter)
        basis[best[1]] = enter
    y = [Fraction(0)] * (2 * V + R)
    for i, bv in enumerate(basis):
        y[bv] = T[i][-1]
    point = {v: x0[v] + y[k] - y[V + k] for k, v in enumerate(names)}
    value = sum((cv * point[v] for v, cv in zip(names, c)), Fraction(0))
    return LPResult(False, value, point)


def _pivot(T, z, r, j):
    piv = T[r][j]
    T[r] = [x / piv for x in T[r]]
    for i, row in enumerate(T):
        if i != r and row[j] != 0:
            f = row[j]
            T[i] = [a - f * b for a, b in zip(row, T[r])]
    if z[j] != 0:
        f = z[j]
        z[:] = [a - f * b for a, b in zip(z, T[r])]
