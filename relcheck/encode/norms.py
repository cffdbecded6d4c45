"""Norms of the grid relations: the exact value and the SMT encodings, in one place.

A relation's norm is ``‖v‖ = ‖T v‖_p`` with ``p`` ∈ {∞, 1, 2} and ``T`` either
``diag(weights)`` (a weighted norm) or, for the ∞-norm, a k × n matrix of rational
directions ``t_i`` of full column rank: ``‖v‖ = max_i |t_i · v|``, a *polyhedral* norm whose
unit ball is a centrally symmetric polytope (docs/semantics.md §1.1).  :class:`Norm` gives

* the exact value (:meth:`Norm.value`; for the 2-norm its *square*, so that comparisons
  stay rational) and the exact ball test :meth:`Norm.within`, used by every replay;
* the formulas ``‖a − b‖ ≤ r`` and ``‖a − b‖ > r`` over SMT terms (:meth:`Norm.smt_within`,
  :meth:`Norm.smt_beyond`), and for the ∞-norm the 2n disjuncts of ``beyond``
  (:meth:`Norm.smt_beyond_atoms`, the pieces of the decomposition, §2.5);
* :meth:`Norm.level_atoms`: the atoms of "``M ≤`` the smallest level at which two points are
  related", the building block of thm4's successor bound (§5.4).

The encodings and the exact value are written against the same rows ``t_i · (a − b)``
(``w_i (a_i − b_i)`` for a weighted norm), so the solver and the replay cannot disagree about
what a ball is.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction
from functools import cached_property

from ..model.linalg import solve
from ..smt.text import Term, abs_, and_, ite, lin, or_, real_literal


@dataclass(frozen=True)
class Norm:
    """``‖v‖ = ‖T v‖_p``: ``p`` is ``"inf"``, ``"1"`` or ``"2"``; ``T`` the rows (for a
    weighted norm, the rows of ``diag(weights)``)."""

    p: str
    rows: tuple[tuple[Fraction, ...], ...]
    diagonal: bool = True

    @staticmethod
    def of(p: str, n: int, weights=None, directions=None) -> "Norm":
        """The norm of a relation: ``p`` with the weights W (all 1 when none are given), or
        the polyhedral ∞-norm ``max_i |t_i · v|`` of the ``directions`` t_i."""
        if directions:
            return Norm(p, tuple(tuple(Fraction(x) for x in r) for r in directions), False)
        w = tuple(Fraction(x) for x in weights) if weights else tuple(Fraction(1) for _ in range(n))
        return Norm(p, tuple(tuple(wi if j == i else Fraction(0) for j in range(n)) for i, wi in enumerate(w)), True)

    @property
    def weights(self) -> tuple[Fraction, ...]:
        """The diagonal of T (a weighted norm only)."""
        if not self.diagonal:
            raise ValueError("a polyhedral norm has no diagonal weights")
        return tuple(r[i] for i, r in enumerate(self.rows))

    # ------------------------------------------------------------- unit ball
    @cached_property
    def vertices(self) -> tuple[tuple[Fraction, ...], ...]:
        """The vertices of the unit ball {v : |t_i · v| ≤ 1 ∀i} of an ∞-type norm, exact
        (every n of the 2k facet hyperplanes that meet in one point of the ball)."""
        if self.p != "inf":
            raise ValueError("the unit ball's vertices are computed for ∞-type norms")
        n = len(self.rows[0])
        planes = [(r, s) for r in self.rows for s in (1, -1)]
        out = set()
        for combo in itertools.combinations(range(len(planes)), n):
            v = solve([planes[c][0] for c in combo], [Fraction(planes[c][1]) for c in combo])
            if v is not None and all(abs(sum((t * x for t, x in zip(r, v)), Fraction(0))) <= 1 for r in self.rows):
                out.add(tuple(v))
        return tuple(sorted(out))

    @cached_property
    def extent(self) -> tuple[Fraction, ...]:
        """``e_j = max{|v_j| : ‖v‖ ≤ 1}``: the unit ball extends e_j along axis j (so the ball
        of radius r around p lies in the box p ± r·e)."""
        if self.diagonal:                      # ∞-, 1- and 2-balls of diag(w) alike
            return tuple(1 / r[i] for i, r in enumerate(self.rows))
        return tuple(max(abs(v[j]) for v in self.vertices) for j in range(len(self.rows[0])))

    def support(self, a) -> Fraction:
        """``max{a · v : ‖v‖ ≤ 1}`` (exact for the ∞- and 1-type norms; for the 2-norm a
        rational upper bound within 2⁻⁶⁴): the largest change of ``a · x`` over a unit ball,
        which inflates or shrinks a region's constraint by the certified bound."""
        a = [Fraction(x) for x in a]
        if not self.diagonal:
            return max(abs(sum((x * y for x, y in zip(a, v)), Fraction(0))) for v in self.vertices)
        w = self.weights
        if self.p == "inf":
            return sum((abs(x) / wi for x, wi in zip(a, w)), Fraction(0))
        if self.p == "1":
            return max(abs(x) / wi for x, wi in zip(a, w))
        sq = sum(((x / wi) ** 2 for x, wi in zip(a, w)), Fraction(0))
        S = 1 << 64
        return Fraction(math.isqrt(sq.numerator * S * S // sq.denominator) + 1, S)

    def induced(self, A) -> Fraction:
        """The induced norm ``max_{‖v‖ ≤ 1} ‖A v‖`` (∞- and 1-type norms; exact): the largest
        growth of a ball in one step of the linear part A."""
        A = [[Fraction(x) for x in row] for row in A]
        n = len(A)
        if self.diagonal:
            w = self.weights
            M = [[A[i][j] * w[i] / w[j] for j in range(n)] for i in range(n)]
            if self.p == "inf":
                return max(sum((abs(x) for x in row), Fraction(0)) for row in M)
            if self.p == "1":
                return max(sum((abs(M[i][j]) for i in range(n)), Fraction(0)) for j in range(n))
            raise ValueError("the exact induced norm is computed for the ∞- and 1-norms")
        Av = [[sum((A[i][j] * v[j] for j in range(n)), Fraction(0)) for i in range(n)] for v in self.vertices]
        return max(self.value(x) for x in Av)

    def _dots(self, v) -> list[Fraction]:
        if self.diagonal:
            return [r[i] * Fraction(x) for i, (r, x) in enumerate(zip(self.rows, v))]
        v = [Fraction(x) for x in v]
        return [sum((t * x for t, x in zip(r, v) if t), Fraction(0)) for r in self.rows]

    # ------------------------------------------------------------------- exact
    def value(self, v) -> Fraction:
        """‖T v‖ for ∞ and 1; for 2 the *squared* value (compare with squares)."""
        d = self._dots(v)
        if self.p == "inf":
            return max(abs(x) for x in d)
        if self.p == "1":
            return sum((abs(x) for x in d), Fraction(0))
        return sum((x * x for x in d), Fraction(0))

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
        diff = [(x - y) if isinstance(x, Term) else (Term.const(x) - y) for x, y in zip(a, b)]
        if self.diagonal:
            return [d * r[i] for i, (d, r) in enumerate(zip(diff, self.rows))]
        return [lin(r, diff) for r in self.rows]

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

    def _split(self, x):
        """For linear terms x: per row, the variable part ``t_i · (x − x.k)`` and the
        constant ``t_i · x.k`` (rendered once, shared by every point)."""
        var = [xi - xi.k for xi in x]
        if self.diagonal:
            return [v * r[i] for i, (v, r) in enumerate(zip(var, self.rows))], \
                   [r[i] * xi.k for i, (r, xi) in enumerate(zip(self.rows, x))]
        return [lin(r, var) for r in self.rows], [sum((t * xi.k for t, xi in zip(r, x)), Fraction(0)) for r in self.rows]

    def _dot(self, i, p) -> Fraction:
        r = self.rows[i]
        return r[i] * Fraction(p[i]) if self.diagonal else sum((t * Fraction(x) for t, x in zip(r, p) if t), Fraction(0))

    def far(self, x, pts, bound: Term) -> list[str]:
        """``‖T(x − p)‖ > bound`` for each exact point ``p``.  For the ∞-norm of linear terms
        the rows' variable parts are rendered once and only the constants change with p:
        with t_i·x = lin_i + k_i and bound = rl + rk, ``t_i·(x − p) > bound`` is
        ``lin_i − rl > t_i·p − k_i + rk`` (and likewise for the other sign)."""
        if not self._fast(x, bound):
            return [self.smt_beyond(x, list(p), bound) for p in pts]
        rl = bound - bound.k
        var, kk = self._split(x)
        pos = [(v - rl).render(real=True) for v in var]
        neg = [(-v - rl).render(real=True) for v in var]
        out = []
        for p in pts:
            atoms = []
            for i in range(len(self.rows)):
                dc = self._dot(i, p) - kk[i]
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
        lin_, kk = self._split(x)
        ms = M * scale
        plus = [(ms + li).render(real=True) for li in lin_]
        minus = [(ms - li).render(real=True) for li in lin_]
        bare = [li.render(real=True) for li in lin_]
        kappa_atom = M <= kappa
        r = scale * Fraction(eps_max) + offset if eps_max is not None else None
        out = []
        for p in pts:
            atoms = [kappa_atom]
            for i in range(len(self.rows)):
                dc = self._dot(i, p) - kk[i]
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
