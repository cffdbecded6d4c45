"""SMT encodings of the output map H (Sec. 3): ``y = step · round(C x / step)`` with the
sensor's tie rule, or a constant per mode.

Two exact forms, for two uses:

* :func:`levels`: integer level variables ``k_r`` with ``k_r = round((C x)_r / step)``
  (rounding constraints, §2.2) — for comparing two outputs (the output condition);
* :func:`measures`: "H(x) = y" for a known y, as the interval of reals that round to each
  level (:func:`relcheck.model.lattice.level_interval`), with no integer variable, so the
  closed-loop queries stay in linear real arithmetic (§5.2, §5.4).  The intervals of all
  levels partition ℝ, so the negation of the known measurements is exactly "some other
  measurement".
"""
from __future__ import annotations

from fractions import Fraction

from ..model.lattice import level_interval
from ..smt.text import and_, lin
from .rounding import round_to


def level_terms(out, x) -> list:
    """``t_r = (C x)_r / step`` for a quantized output (H(x)_r = step · round(t_r))."""
    return [lin([c / out.step for c in row], x) for row in out.C]


def levels(q, out, x, tag: str):
    """``(level variables, constraints)`` with ``H(x) = step · levels``; ``(None, [])`` for
    a constant output."""
    if out.kind == "constant":
        return None, []
    ks, cons = [], []
    for r, t in enumerate(level_terms(out, x)):
        k = q.int(f"{tag}_y{r}")
        cons.append(round_to(k, t, out.ties))
        ks.append(k)
    return ks, cons


def measures(out, ts, y) -> str:
    """``H(x) = y`` over the terms ``ts`` of :func:`level_terms` (ignored for a constant
    output)."""
    if out.kind == "constant":
        return "true" if tuple(out.value) == tuple(y) else "false"
    eqs = []
    for t, yv in zip(ts, y):
        lv = Fraction(yv) / out.step
        if lv.denominator != 1:
            return "false"
        lo, lo_strict, hi, hi_strict = level_interval(int(lv), out.ties)
        eqs += [t > lo if lo_strict else t >= lo, t < hi if hi_strict else t <= hi]
    return and_(*eqs)
