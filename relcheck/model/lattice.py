"""Lattices ``[A]_η = {x ∈ A : x = 2kη}`` and rounding with declared tie rules.

``rd`` of the paper (rd_2, rd_1 to the 2η lattice, rd_Z for the sensor) needs a tie
rule because ties occur with the example's exact decimals (docs/semantics.md §1.2).  The
same rule is used by the abstraction builder (vectorised integer arithmetic here), the
SMT encoder (:func:`relcheck.encode.rounding.round_to`), the interval form of the
closed-loop and LP encodings (:func:`level_interval`) and the exact replay.
"""
from __future__ import annotations

import functools
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .design import GridAbstraction


def round_ratio(t: Fraction, ties: str) -> int:
    """Nearest integer to the exact rational ``t`` with the tie rule ``ties``."""
    if ties not in ("half-up", "half-down", "half-even", "half-away", "half-toward-zero"):
        raise ValueError(f"unknown tie rule {ties!r}")
    t = Fraction(t)
    fl = math.floor(t)
    frac = t - fl
    if frac != Fraction(1, 2):
        return fl + 1 if frac > Fraction(1, 2) else fl
    if ties == "half-up":
        return fl + 1
    if ties == "half-down":
        return fl
    if ties == "half-even":
        return fl if fl % 2 == 0 else fl + 1
    if ties == "half-away":
        return fl + 1 if t > 0 else fl
    if ties == "half-toward-zero":
        return fl if t > 0 else fl + 1
    raise ValueError(f"unknown tie rule {ties!r}")


def round_int_array(T: np.ndarray, D: int, ties: str) -> np.ndarray:
    """Vectorised :func:`round_ratio` of ``T / D`` for an integer array ``T`` and
    integer ``D > 0`` (exact: integer arithmetic only)."""
    T = np.asarray(T)
    two_t = 2 * T
    q, r = (two_t + D) // (2 * D), (two_t + D) % (2 * D)   # q = floor(T/D + 1/2): half-up (object arrays too)
    tie = r == 0
    if ties == "half-up":
        return q
    if ties == "half-down":
        return np.where(tie, q - 1, q)
    if ties == "half-even":
        return np.where(tie & (q % 2 != 0), q - 1, q)
    if ties == "half-away":
        return np.where(tie & (T < 0), q - 1, q)
    if ties == "half-toward-zero":
        return np.where(tie & (T > 0), q - 1, q)
    raise ValueError(f"unknown tie rule {ties!r}")


def quantize(v: Fraction, step: Fraction, ties: str) -> Fraction:
    """``step · round(v / step)``: the quantizer of a sensor (rd_Z for step 1)."""
    return step * round_ratio(Fraction(v) / step, ties)


def level_interval(k: int, ties: str) -> tuple[Fraction, bool, Fraction, bool]:
    """The reals t with ``round(t) = k`` under the tie rule (:func:`round_ratio`):
    ``(lo, lo_strict, hi, hi_strict)`` with lo = k − ½, hi = k + ½.  The intervals of all
    integers k partition ℝ."""
    lo, hi = Fraction(2 * k - 1, 2), Fraction(2 * k + 1, 2)
    if ties == "half-up":
        lo_strict, hi_strict = False, True
    elif ties == "half-down":
        lo_strict, hi_strict = True, False
    elif ties == "half-even":
        lo_strict = hi_strict = (k % 2 != 0)
    elif ties == "half-away":
        if k > 0:
            lo_strict, hi_strict = False, True
        elif k < 0:
            lo_strict, hi_strict = True, False
        else:
            lo_strict, hi_strict = True, True
    elif ties == "half-toward-zero":
        if k > 0:
            lo_strict, hi_strict = True, False
        elif k < 0:
            lo_strict, hi_strict = False, True
        else:
            lo_strict, hi_strict = False, False
    else:
        raise ValueError(ties)
    return lo, lo_strict, hi, hi_strict


@dataclass(frozen=True)
class Lattice:
    """The lattice points of one grid abstraction: axis ``i`` holds ``2 η_i k`` for
    ``k`` in ``[k_lo[i], k_hi[i]]``; cells are numbered row-major (last axis fastest)."""

    eta: tuple[Fraction, ...]
    k_lo: tuple[int, ...]
    k_hi: tuple[int, ...]
    ties: str

    @staticmethod
    def of(a: GridAbstraction) -> "Lattice":
        """The lattice ``[A]_η`` of the abstraction ``a``: the indices k with 2ηk inside its domain."""
        lo = tuple(math.ceil(l / (2 * e)) for l, e in zip(a.domain.lo, a.eta))
        hi = tuple(math.floor(h / (2 * e)) for h, e in zip(a.domain.hi, a.eta))
        return Lattice(a.eta, lo, hi, a.ties)

    @property
    def n(self) -> int:
        """The dimension n."""
        return len(self.eta)

    @functools.cached_property
    def shape(self) -> tuple[int, ...]:
        """The number of lattice points along each axis."""
        return tuple(h - l + 1 for l, h in zip(self.k_lo, self.k_hi))

    @functools.cached_property
    def size(self) -> int:
        """The number of cells (lattice points) of the domain."""
        return math.prod(self.shape)

    def point(self, k) -> tuple[Fraction, ...]:
        """The lattice point x̂ = 2ηk of the index ``k`` (exact)."""
        return tuple(2 * e * int(ki) for e, ki in zip(self.eta, k))

    def index_of(self, k) -> int:
        """The row-major cell number of the index ``k``."""
        idx = 0
        for ki, lo, s in zip(k, self.k_lo, self.shape):
            idx = idx * s + (int(ki) - lo)
        return idx

    def k_of(self, index: int) -> tuple[int, ...]:
        """The index k of the cell number ``index`` (inverse of :meth:`index_of`)."""
        out = []
        for lo, s in zip(reversed(self.k_lo), reversed(self.shape)):
            index, r = divmod(int(index), s)
            out.append(lo + r)
        return tuple(reversed(out))

    def contains_k(self, k) -> bool:
        """Whether the index ``k`` lies in the domain's index box."""
        return all(lo <= ki <= hi for ki, lo, hi in zip(k, self.k_lo, self.k_hi))

    def round_point(self, x) -> tuple[int, ...]:
        """Lattice index of ``rd(x)`` (exact)."""
        return tuple(round_ratio(Fraction(xi) / (2 * e), self.ties) for xi, e in zip(x, self.eta))

    def k_grid(self) -> list[np.ndarray]:
        """Per-axis integer index arrays of all cells (flattened, row-major)."""
        axes = [np.arange(lo, hi + 1, dtype=np.int64) for lo, hi in zip(self.k_lo, self.k_hi)]
        mesh = np.meshgrid(*axes, indexing="ij")
        return [m.reshape(-1) for m in mesh]
