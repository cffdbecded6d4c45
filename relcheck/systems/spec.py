"""Specification sets on a grid abstraction, evaluated exactly.

An abstract state ``(m, x̂)`` of a grid abstraction Ŝ (lattice point ``x̂_i = 2 η_i k_i``)
belongs to a :class:`~relcheck.model.design.Region` iff its mode is allowed and its lattice point
satisfies every linear constraint ``lo ≤ a · x̂ ≤ hi`` *exactly*.  Each constraint is
scaled to integers once (``a_i · 2η_i``, ``lo`` and ``hi`` over one common denominator)
and evaluated on the integer lattice indices with numpy integer arithmetic (Python big
integers in object arrays when int64 could overflow); a constraint on one axis only is
an interval of that axis's index, computed once and broadcast.  No binary float is used.
"""
from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from .abstraction import GridSystem
from ..model.design import LinearConstraint, Region, Specification
from ..model.errors import DesignError

_INT64_SAFE = 2 ** 62


def _integer_form(grid: GridSystem, a) -> tuple[list[int], int]:
    """``a · x̂ = (Σ_i n_i k_i) / D`` for lattice indices ``k``: returns ``(n, D)``."""
    lat = grid.lattice
    if len(a) != lat.n:
        raise DesignError("controller.specification", "a constraint has the wrong dimension",
                          value=len(a), expected=f"{lat.n} coefficients")
    coef = [Fraction(ai) * 2 * e for ai, e in zip(a, lat.eta)]
    D = math.lcm(*(c.denominator for c in coef))
    return [int(c * D) for c in coef], D


def linear_numerators(grid: GridSystem, a) -> tuple[np.ndarray, int]:
    """Exact values of ``a · x̂`` on every cell, as integer numerators over one
    denominator: returns ``(N, D)`` with ``a · x̂(cell) = N[cell] / D``.  ``N`` is int64
    when that cannot overflow, else an object array of Python integers."""
    lat = grid.lattice
    num, D = _integer_form(grid, a)
    kgrid = lat.k_grid()
    bound = sum(abs(n) * max(abs(lo), abs(hi)) for n, lo, hi in zip(num, lat.k_lo, lat.k_hi))
    big = bound >= _INT64_SAFE
    N = np.zeros(lat.size, dtype=object if big else np.int64)
    for n, k in zip(num, kgrid):
        if n:
            N = N + (n * (k.astype(object) if big else k))
    return N, D


def _constraint_cells(grid: GridSystem, c: LinearConstraint) -> np.ndarray:
    """Cells whose lattice point satisfies ``lo ≤ a · x̂ ≤ hi`` (exact)."""
    N, D = linear_numerators(grid, c.a)
    ok = np.ones(grid.lattice.size, dtype=bool)
    # lo ≤ N/D  ⇔  lo·D ≤ N ; compare with the exact rational lo·D = p/q: q·N ≥ p
    for bound, ge in ((c.lo, True), (c.hi, False)):
        if bound is None:
            continue
        t = Fraction(bound) * D
        p, q = t.numerator, t.denominator
        lhs = _scaled(N, q, p)
        ok &= (lhs >= p) if ge else (lhs <= p)
    return np.asarray(ok, dtype=bool)


def _scaled(N: np.ndarray, q: int, p: int) -> np.ndarray:
    """``N · q`` exactly, in int64 when ``|N| q`` and ``|p|`` stay far from overflow."""
    if N.dtype != object:
        m = int(np.abs(N).max(initial=0))
        if m * q < _INT64_SAFE and q < _INT64_SAFE and abs(p) < _INT64_SAFE:   # (q too: N may be 0)
            return N * q
        N = N.astype(object)
    return N * q


def _region_cells(grid: GridSystem, constraints) -> np.ndarray:
    """Cells whose lattice point satisfies every constraint (exact).

    A constraint with one nonzero coefficient, ``lo ≤ a_i · 2η_i k_i ≤ hi``, is an interval
    of the index ``k_i`` with exact integer ends (ceil/floor of Fractions); the intervals of
    each axis are intersected and the axis masks broadcast to the cells (row-major).  Every
    other constraint is evaluated on every cell (:func:`_constraint_cells`)."""
    lat = grid.lattice
    k_lo, k_hi = list(lat.k_lo), list(lat.k_hi)        # the allowed index interval per axis
    general = []
    for c in constraints:
        num, _ = _integer_form(grid, c.a)               # (checks the dimension)
        axes = [i for i, n in enumerate(num) if n]
        if len(axes) != 1:
            general.append(c)
            continue
        i = axes[0]
        coef = Fraction(c.a[i]) * 2 * lat.eta[i]        # a · x̂ = coef · k_i, coef ≠ 0
        for bound, is_lo in ((c.lo, True), (c.hi, False)):
            if bound is None:
                continue
            t = Fraction(bound) / coef
            # lo ≤ coef·k ⇔ k ≥ lo/coef if coef > 0, k ≤ lo/coef if coef < 0 (hi: reversed)
            if is_lo == (coef > 0):
                k_lo[i] = max(k_lo[i], math.ceil(t))
            else:
                k_hi[i] = min(k_hi[i], math.floor(t))
    cells = np.ones(1, dtype=bool)
    for lo, hi, first, last in zip(lat.k_lo, lat.k_hi, k_lo, k_hi):
        axis = np.zeros(hi - lo + 1, dtype=bool)
        if first <= last:
            axis[first - lo:last - lo + 1] = True
        cells = (cells[:, None] & axis[None, :]).reshape(-1)
    for c in general:
        cells &= _constraint_cells(grid, c)
    return cells


def region_mask(grid: GridSystem, region: Region | None, path: str = "region") -> np.ndarray:
    """Boolean mask over the abstract states of ``grid``: ``(m, x̂)`` is in ``region`` iff
    ``m`` is one of ``region.modes`` (all modes when ``None``) and ``x̂`` satisfies every
    constraint exactly.  ``region=None`` is the set of all states."""
    nmodes, ncells = len(grid.modes), grid.ncells
    if region is None:
        return np.ones(nmodes * ncells, dtype=bool)
    cells = _region_cells(grid, region.constraints)
    if region.modes is None:
        modes = np.ones(nmodes, dtype=bool)
    else:
        unknown = [m for m in region.modes if m not in grid.modes]
        if unknown:
            raise DesignError(f"{path}.modes", "names an unknown mode", value=unknown[0],
                              expected="one of " + ", ".join(grid.modes))
        modes = np.array([m in region.modes for m in grid.modes], dtype=bool)
    return (modes[:, None] & cells[None, :]).reshape(-1)


def spec_masks(grid: GridSystem, spec: Specification,
               path: str = "controller.specification") -> tuple[np.ndarray, np.ndarray | None]:
    """``(safe, target)`` masks of a specification (``target`` is ``None`` for safety)."""
    safe = region_mask(grid, spec.safe, f"{path}.safe")
    if spec.kind == "safety":
        return safe, None
    if spec.target is None:
        raise DesignError(f"{path}.target", f"a {spec.kind} specification needs a target",
                          hint="add target = { constraints = [...] }")
    return safe, region_mask(grid, spec.target, f"{path}.target")


def band_candidates(grid: GridSystem, a, center) -> list[Fraction]:
    """The sorted distinct exact values ``|a · x̂ − center|`` over the cells of ``grid``:
    the only values of δ at which the band ``|a · x̂ − center| ≤ δ`` changes."""
    N, D = linear_numerators(grid, a)
    t = Fraction(center) * D
    p, q = t.numerator, t.denominator
    vals = np.unique(np.abs(_scaled(N, q, p) - p)).tolist()
    return [Fraction(int(v), D * q) for v in vals]


def band_region(a, center, delta, modes=None) -> Region:
    """The region ``center − δ ≤ a · ξ ≤ center + δ`` (optionally on some modes)."""
    a = tuple(Fraction(x) for x in a)
    center, delta = Fraction(center), Fraction(delta)
    return Region(constraints=(LinearConstraint(a, center - delta, center + delta),),
                  modes=None if modes is None else tuple(modes))
