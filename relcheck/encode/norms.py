"""Norms of the grid relations: the exact value and the SMT encodings, in one place.

A relation's norm is ``‖v‖ = ‖W v‖_p`` with ``W = diag(weights)`` and ``p`` ∈ {∞, 1, 2}
(docs/semantics.md §1.1).  :class:`Norm` gives

* the exact value (:meth:`Norm.value`; for the 2-norm its *square*, so that comparisons
  stay rational) and the exact ball test :meth:`Norm.within`, used by every replay;
* the formulas ``‖a − b‖ ≤ r`` and ``‖a − b‖ > r`` over SMT terms (:meth:`Norm.smt_within`,
  :meth:`Norm.smt_beyond`), and for the ∞-norm the 2n disjuncts of ``beyond``
  (:meth:`Norm.smt_beyond_atoms`, the pieces of the decomposition, §2.5);
* :meth:`Norm.level_atoms`: the atoms of "``M ≤`` the smallest level at which two points are
  related", the building block of thm4's successor bound (§5.4).

The encodings and the exact value are written against the same rows ``w_i (a_i − b_i)``, so
the solver and the replay cannot disagree about what a ball is.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..smt.text import Term, abs_, and_, ite, or_, real_literal


@dataclass(frozen=True)
class Norm:
    """``‖v‖ = ‖W v‖_p``: ``p`` is ``"inf"``, ``"1"`` or ``"2"``, ``weights`` the diagonal of W."""

    p: str
    weights: tuple[Fraction, ...]

    @staticmethod
    def of(p: str, n: int, weights=None) -> "Norm":
        """The norm of a relation: ``p`` with the weights W (all 1 when none are given)."""
        w = tuple(Fraction(x) for x in weights) if weights else tuple(Fraction(1) for _ in range(n))
        return Norm(p, w)

    # ------------------------------------------------------------------- exact
    def value(self, v) -> Fraction:
        """‖W v‖ for ∞ and 1; for 2 the *squared* value (compare with squares)."""
        w = self.weights
        if self.p == "inf":
            return max(abs(wi * Fraction(x)) for wi, x in zip(w, v))
        if self.p == "1":
            return sum((abs(wi * Fraction(x)) for wi, x in zip(w, v)), Fraction(0))
        return sum(((wi * Fraction(x)) ** 2 for wi, x in zip(w, v)), Fraction(0))

    def within(self, a, b, bound) -> bool:
        """Exact ``‖W(a − b)‖ ≤ bound`` (false for a negative bound)."""
        bound = Fraction(bound)
        if bound < 0:
            return False
        v = self.value([Fraction(x) - Fraction(y) for x, y in zip(a, b)])
        return v <= (bound * bound if self.p == "2" else bound)

    def level(self, a, b, scale, offset) -> Fraction | None:
        """The smallest ε with ``‖W(a − b)‖ ≤ scale·ε + offset`` (∞/1 norms; None for 2)."""
        if self.p == "2":
            return None
        return (self.value([Fraction(x) - Fraction(y) for x, y in zip(a, b)]) - offset) / scale

    # --------------------------------------------------------------- encodings
    def _rows(self, a, b) -> list[Term]:
        return [(x - y) * wi if isinstance(x, Term) else (Term.const(x) - y) * wi
                for wi, x, y in zip(self.weights, a, b)]

    def smt_within(self, a, b, bound) -> str:
        """``‖W(a − b)‖ ≤ bound`` (a, b: sequences of terms or numbers; bound: a term)."""
        rows = self._rows(a, b)
        if self.p == "inf":
            return and_(*[f for d in rows for f in (d <= bound, -d <= bound)])
        if self.p == "1":
            return sum((abs_(d) for d in rows[1:]), abs_(rows[0])) <= bound
        return and_(bound >= 0, sum((d * d for d in rows[1:]), rows[0] * rows[0]) <= bound * bound)

    def smt_beyond(self, a, b, bound) -> str:
        """``‖W(a − b)‖ > bound``."""
        rows = self._rows(a, b)
        if self.p == "inf":
            return or_(*[f for d in rows for f in (d > bound, -d > bound)])
        if self.p == "1":
            return sum((abs_(d) for d in rows[1:]), abs_(rows[0])) > bound
        return or_(bound < 0, sum((d * d for d in rows[1:]), rows[0] * rows[0]) > bound * bound)

    def smt_beyond_atoms(self, a, b, bound) -> list[tuple[int, int, str]]:
        """∞-norm: the disjuncts ``s·w_i(a_i − b_i) > bound`` of :meth:`smt_beyond`, as
        ``(coordinate, sign, formula)``."""
        out = []
        for i, d in enumerate(self._rows(a, b)):
            out.append((i, +1, d > bound))
            out.append((i, -1, -d > bound))
        return out

    def level_atoms(self, M: Term, a, b, scale, offset, kappa, eps_max=None) -> str:
        """``M ≤ f`` with f = max(κ, e) where e is the smallest level relating ``a`` and ``b``
        (``‖W(a − b)‖ ≤ ρ(e) = scale·e + offset``), and f = +∞ when ``e > eps_max`` (outside the
        band): ``M ≤ κ ∨ ρ(M) ≤ ‖W(a − b)‖ ∨ ‖W(a − b)‖ > ρ(eps_max)``.  (∞- and 1-norms.)"""
        rho_m = M * scale + offset
        rows = self._rows(a, b)
        if self.p == "inf":
            reach = [f for d in rows for f in (rho_m <= d, rho_m <= -d)]
        elif self.p == "1":
            tot = sum((abs_(d) for d in rows[1:]), abs_(rows[0]))
            reach = [rho_m <= tot]
        else:
            raise ValueError("level atoms are defined for the ∞- and 1-norms")
        out = [M <= kappa, *reach]
        if eps_max is not None:
            r = Term.const(scale * Fraction(eps_max) + offset)
            out.append(or_(*[f for d in rows for f in (d > r, -d > r)]) if self.p == "inf" else tot > r)
        return or_(*out)


    # ------------------------------------------------- many points, one term (thm2, thm4)
    def _fast(self, x, *more) -> bool:
        return self.p == "inf" and all(t.linear for t in x) and all(t.linear for t in more)

    def far(self, x, pts, bound: Term) -> list[str]:
        """``‖W(x − p)‖ > bound`` for each exact point ``p``.  For the ∞-norm of linear terms
        the rows' variable parts are rendered once and only the constants change with p:
        with x_i = lin_i + k_i and bound = rl + rk, ``W_i(x_i − p_i) > bound`` is
        ``W_i lin_i − rl > W_i(p_i − k_i) + rk`` (and likewise for the other sign)."""
        if not self._fast(x, bound):
            return [self.smt_beyond(x, list(p), bound) for p in pts]
        rl = bound - bound.k
        pos = [((xi - xi.k) * wi - rl).render(real=True) for xi, wi in zip(x, self.weights)]
        neg = [((xi - xi.k) * -wi - rl).render(real=True) for xi, wi in zip(x, self.weights)]
        out = []
        for p in pts:
            atoms = []
            for i, wi in enumerate(self.weights):
                dc = wi * (p[i] - x[i].k)
                atoms += [f"(> {pos[i]} {real_literal(dc + bound.k)})", f"(> {neg[i]} {real_literal(-dc + bound.k)})"]
            out.append(or_(*atoms))
        return out

    def level_bounds(self, M: Term, x, pts, scale, offset, kappa, eps_max=None) -> list[str]:
        """:meth:`level_atoms` for each exact point ``p`` against the terms ``x`` (the norm is
        symmetric, so the order of p and x does not matter).  ∞-norm fast path as in
        :meth:`far`: with x_i = lin_i + k_i and dc = W_i(p_i − k_i), ``ρ(M) ≤ W_i(p_i − x_i)``
        is ``scale·M + W_i lin_i ≤ dc − offset``."""
        if not self._fast(x, M):
            return [self.level_atoms(M, list(p), x, scale, offset, kappa, eps_max) for p in pts]
        lin = [(xi - xi.k) * wi for xi, wi in zip(x, self.weights)]
        ms = M * scale
        plus = [(ms + li).render(real=True) for li in lin]
        minus = [(ms - li).render(real=True) for li in lin]
        bare = [li.render(real=True) for li in lin]
        kappa_atom = M <= kappa
        r = scale * Fraction(eps_max) + offset if eps_max is not None else None
        out = []
        for p in pts:
            atoms = [kappa_atom]
            for i, wi in enumerate(self.weights):
                dc = wi * (p[i] - x[i].k)
                atoms += [f"(<= {plus[i]} {real_literal(dc - offset)})", f"(<= {minus[i]} {real_literal(-dc - offset)})"]
                if r is not None:
                    atoms += [f"(< {bare[i]} {real_literal(dc - r)})", f"(> {bare[i]} {real_literal(dc + r)})"]
            out.append(or_(*atoms))
        return out

def dmap_term(dm, first, second) -> Term:
    """``d(a, b) = scale·‖a − b‖ + offset`` of a d map (Def. 2's d, ď, d̄: docs/semantics.md
    §1.9) as a term; ``first`` and ``second`` are sequences of terms or numbers."""
    if dm.scale == 0:
        return Term.const(dm.offset)
    diffs = [(x if isinstance(x, Term) else Term.const(x)) - y for x, y in zip(first, second)]
    absd = [abs_(t) for t in diffs]
    tot = absd[0]
    for t in absd[1:]:
        tot = tot + t if dm.norm == "1" else ite(t > tot, t, tot)
    return tot * dm.scale + dm.offset
