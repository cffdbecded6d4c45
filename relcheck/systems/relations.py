"""Grid relations R(ε) (eq. R(epsilon)_ex) and Ř(ε) (eq. checkR(epsilon)_ex) and their
exact semantics.

A relation relates a plant state ``(ξ, m)`` and an abstract state ``(x̂ = 2ηk, m̂)`` at
level ε iff ``m = m̂`` and ``‖W(ξ − x̂)‖ ≤ ρ(ε) = scale·ε + offset``; inputs are related by
the matching.  The norm is the ∞-norm unless the design says otherwise (READING.md,
decision 1).  This module gives both the exact evaluation (for replay) and the SMT
encodings (through :class:`relcheck.smt.query.Query`, never importing z3).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from .abstraction import GridSystem
from ..model.design import Plant, Relation
from .grid import round_ratio


@dataclass
class RelationModel:
    rel: Relation
    grid: GridSystem
    plant: Plant

    @property
    def n(self) -> int:
        return self.plant.n

    @property
    def weights(self) -> tuple[Fraction, ...]:
        return self.rel.weights or tuple(Fraction(1) for _ in range(self.n))

    def radius(self, eps: Fraction) -> Fraction:
        """ρ(ε) = scale·ε + offset."""
        return self.rel.scale * Fraction(eps) + self.rel.offset

    # ----------------------------------------------------------------- exact values
    def norm_value(self, v) -> Fraction:
        """‖W v‖ for inf and 1; for 2 the *squared* value (compare with squares)."""
        w = self.weights
        if self.rel.norm == "inf":
            return max(abs(wi * Fraction(x)) for wi, x in zip(w, v))
        if self.rel.norm == "1":
            return sum((abs(wi * Fraction(x)) for wi, x in zip(w, v)), Fraction(0))
        return sum(((wi * Fraction(x)) ** 2 for wi, x in zip(w, v)), Fraction(0))

    def within(self, a, b, bound: Fraction) -> bool:
        """Exact ``‖W(a − b)‖ ≤ bound``."""
        bound = Fraction(bound)
        if bound < 0:
            return False
        v = self.norm_value([Fraction(x) - Fraction(y) for x, y in zip(a, b)])
        return v <= (bound * bound if self.rel.norm == "2" else bound)

    def distance_text(self, a, b) -> str:
        from ..model.numbers import fmt
        v = self.norm_value([Fraction(x) - Fraction(y) for x, y in zip(a, b)])
        if self.rel.norm == "2":
            return f"sqrt({fmt(v)})"
        return fmt(v)

    def d(self, u_first, u_second) -> Fraction:
        return self.rel.d(u_first, u_second)

    # -------------------------------------------------------------- input matching
    def candidates(self, mode: str, u_first, second_inputs) -> list[tuple]:
        """Inputs of the second system related to ``u_first`` in ``mode`` (finite)."""
        mt = self.rel.matching
        u_first = tuple(Fraction(x) for x in u_first)
        if second_inputs is None:   # the plant's input set is a box
            box = self.plant.inputs.box
            if mt.kind == "identity":
                return [u_first] if box.contains(u_first) else []
            if mt.kind == "pairs":
                return [b for a, b in mt.by_mode.get(mode, mt.pairs) if tuple(a) == u_first and box.contains(b)]
            raise ValueError("the nearest matching maps plant inputs to abstract inputs (use it on the o-relation)")
        if mt.kind == "identity":
            return [u for u in second_inputs if tuple(u) == u_first]
        if mt.kind == "nearest":
            best = nearest_input(u_first, second_inputs)
            return [best] if best is not None else []
        pairs = mt.by_mode.get(mode, mt.pairs)
        return [b for a, b in pairs if tuple(a) == u_first and (second_inputs is None or b in second_inputs)]

    # ---------------------------------------------------------------- SMT encoding
    def smt_within(self, q, a, b, bound):
        """Formula ``‖W(a − b)‖ ≤ bound`` (a, b sequences of terms)."""
        w = self.weights
        diffs = [q.const(wi) * (q.to_real(x) - q.to_real(y)) for wi, x, y in zip(w, a, b)]
        if self.rel.norm == "inf":
            return q.And(*[q.And(dv <= bound, -dv <= bound) for dv in diffs])
        if self.rel.norm == "1":
            return sum((q.abs(dv) for dv in diffs[1:]), q.abs(diffs[0])) <= bound
        return q.And(bound >= 0, sum((dv * dv for dv in diffs[1:]), diffs[0] * diffs[0]) <= bound * bound)

    def smt_beyond(self, q, a, b, bound):
        """Formula ``‖W(a − b)‖ > bound``."""
        return q.Not(self.smt_within(q, a, b, bound))

    def smt_beyond_atoms(self, q, a, b, bound):
        """For the ∞-norm: the disjuncts ``s·W_i(a_i − b_i) > bound`` of ``beyond``."""
        w = self.weights
        out = []
        for i, (wi, x, y) in enumerate(zip(w, a, b)):
            dv = q.const(wi) * (q.to_real(x) - q.to_real(y))
            out.append((i, +1, dv > bound))
            out.append((i, -1, -dv > bound))
        return out

    def smt_d(self, q, u_first_terms, u_second):
        """Term ``d(u1, u2)`` with u1 symbolic or constant and u2 constant."""
        dm = self.rel.d
        if dm.scale == 0:
            return q.const(dm.offset)
        diffs = [q.to_real(x) - q.const(y) if not isinstance(x, Fraction) else q.const(x - y)
                 for x, y in zip(u_first_terms, u_second)]
        absd = [q.abs(t) for t in diffs]
        if dm.norm == "1":
            tot = absd[0]
            for t in absd[1:]:
                tot = tot + t
        else:
            tot = absd[0]
            for t in absd[1:]:
                tot = q.If(t > tot, t, tot)
        return q.const(dm.scale) * tot + q.const(dm.offset)


def nearest_input(u, inputs):
    """The abstract input nearest to ``u`` in the ∞-norm; ties to the larger input
    (half-up), then to list order.  Exact."""
    best, bestd = None, None
    for v in inputs:
        dd = max(abs(Fraction(a) - Fraction(b)) for a, b in zip(u, v))
        if bestd is None or dd < bestd or (dd == bestd and tuple(v) > tuple(best)):
            best, bestd = tuple(v), dd
    return best


def smt_round(q, kp, t_term, ties: str):
    """Constraints ``kp = round(t)`` (integer ``kp``, real term ``t``) with the tie rule:
    the same rule as :func:`relcheck.systems.grid.round_ratio`."""
    k = q.to_real(kp)
    half = q.const(Fraction(1, 2))
    inner = q.And(k - half < t_term, t_term < k + half)
    at_low = t_term == k - half       # t is a tie rounding up to kp
    at_high = t_term == k + half      # t is a tie rounding down to kp
    if ties == "half-up":
        return q.Or(inner, at_low)
    if ties == "half-down":
        return q.Or(inner, at_high)
    if ties == "half-even":
        even = (kp % 2) == 0
        return q.Or(inner, q.And(q.Or(at_low, at_high), even))
    if ties == "half-away":
        return q.Or(inner, q.And(at_low, t_term > 0), q.And(at_high, t_term < 0))
    if ties == "half-toward-zero":
        return q.Or(inner, q.And(at_low, t_term < 0), q.And(at_high, t_term > 0))
    raise ValueError(ties)


def exact_round(t: Fraction, ties: str) -> int:
    return round_ratio(t, ties)
