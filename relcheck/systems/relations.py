"""Grid relations R(ε) (eq. R(epsilon)_ex) and Ř(ε) (eq. checkR(epsilon)_ex) and their
exact semantics.

A relation relates a plant state ``(ξ, m)`` and an abstract state ``(x̂ = 2ηk, m̂)`` at
level ε iff ``m = m̂`` and ``‖W(ξ − x̂)‖ ≤ ρ(ε) = scale·ε + offset``; inputs are related by
the matching (docs/semantics.md §1.1).  The norm — its exact value and its SMT encodings —
is :class:`relcheck.encode.norms.Norm`; this module adds the radius ρ, the input matching
and the d map.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

from ..encode.norms import Norm, dmap_term
from ..model.design import Plant, Relation
from ..model.numbers import fmt
from .abstraction import GridSystem


@dataclass
class RelationModel:
    """A relation of the design on its grid: R(ε) (eq. R(epsilon)_ex) or Ř(ε) (eq.
    checkR(epsilon)_ex), with its exact norm, radius ρ, input matching and d map
    (docs/semantics.md §1.1)."""

    rel: Relation
    grid: GridSystem
    plant: Plant

    @property
    def n(self) -> int:
        """The plant's state dimension n."""
        return self.plant.n

    @cached_property
    def norm(self) -> Norm:
        """The relation's norm ‖W·‖ (:class:`relcheck.encode.norms.Norm`: exact value and encodings)."""
        return Norm.of(self.rel.norm, self.n, self.rel.weights, getattr(self.rel, "directions", None))

    @property
    def weights(self) -> tuple[Fraction, ...]:
        """The weights W = diag(weights) of the norm."""
        return self.norm.weights

    def radius(self, eps: Fraction) -> Fraction:
        """ρ(ε) = scale·ε + offset."""
        return self.rel.scale * Fraction(eps) + self.rel.offset

    # ----------------------------------------------------------------- exact values
    def norm_value(self, v) -> Fraction:
        """‖W v‖ for ∞ and 1; for 2 the *squared* value (compare with squares)."""
        return self.norm.value(v)

    def within(self, a, b, bound: Fraction) -> bool:
        """Exact ``‖W(a − b)‖ ≤ bound``."""
        return self.norm.within(a, b, bound)

    def distance_text(self, a, b) -> str:
        """‖W(a − b)‖ for a report (exact; ``sqrt(…)`` for the 2-norm)."""
        v = self.norm_value([Fraction(x) - Fraction(y) for x, y in zip(a, b)])
        return f"sqrt({fmt(v)})" if self.rel.norm == "2" else fmt(v)

    def d(self, u_first, u_second) -> Fraction:
        """d(a, b) = scale·‖a − b‖ + offset on input vectors (ď for Ř; docs/semantics.md §1.9)."""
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
    def smt_within(self, q, a, b, bound) -> str:
        """Formula ``‖W(a − b)‖ ≤ bound`` (a, b: sequences of terms or numbers)."""
        return self.norm.smt_within(a, b, bound)

    def smt_beyond(self, q, a, b, bound) -> str:
        """Formula ``‖W(a − b)‖ > bound``."""
        return self.norm.smt_beyond(a, b, bound)

    def smt_beyond_atoms(self, q, a, b, bound):
        """For the ∞-norm: the disjuncts ``s·W_i(a_i − b_i) > bound`` of ``beyond``."""
        return self.norm.smt_beyond_atoms(a, b, bound)

    def smt_d(self, q, u_first_terms, u_second):
        """Term ``d(u1, u2)`` with u1 symbolic or constant and u2 constant."""
        return dmap_term(self.rel.d, u_first_terms, u_second)


def nearest_input(u, inputs):
    """The abstract input nearest to ``u`` in the ∞-norm; ties to the larger input
    (half-up), then to list order.  Exact."""
    best, bestd = None, None
    for v in inputs:
        dd = max(abs(Fraction(a) - Fraction(b)) for a, b in zip(u, v))
        if bestd is None or dd < bestd or (dd == bestd and tuple(v) > tuple(best)):
            best, bestd = tuple(v), dd
    return best
