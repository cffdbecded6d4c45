"""Rounding to the nearest integer with a declared tie rule, as an integer constraint
(docs/semantics.md §1.2, §2.2).

``k = round(t)`` for an integer variable ``k`` and a real term ``t``:

    k − ½ < t < k + ½                       (inner)
    ∨ (t = k − ½ ∧ [t rounds up to k])      (the lower tie)
    ∨ (t = k + ½ ∧ [t rounds down to k])    (the upper tie)

The bracketed condition is the tie rule; it is the same rule as
:func:`relcheck.model.lattice.round_ratio` (the replay) and
:func:`relcheck.model.lattice.round_int_array` (the abstraction builder).
"""
from __future__ import annotations

from fractions import Fraction

from ..smt.text import Term, and_, or_

HALF = Fraction(1, 2)


def round_to(k: Term, t: Term, ties: str) -> str:
    """The formula ``k = round(t)`` with the tie rule ``ties``."""
    inner = and_(k - HALF < t, t < k + HALF)
    at_low = t == k - HALF          # a tie that rounds up to k
    at_high = t == k + HALF         # a tie that rounds down to k
    if ties == "half-up":
        return or_(inner, at_low)
    if ties == "half-down":
        return or_(inner, at_high)
    if ties == "half-even":
        return or_(inner, and_(or_(at_low, at_high), (k % 2) == 0))
    if ties == "half-away":
        return or_(inner, and_(at_low, t > 0), and_(at_high, t < 0))
    if ties == "half-toward-zero":
        return or_(inner, and_(at_low, t < 0), and_(at_high, t > 0))
    raise ValueError(f"unknown tie rule {ties!r}")
