"""The exact supremum of the violating κ for one residual signature: real-only queries
and an exact LP, alternately.

For one signature (the residuals of a cell's abstract successors, as in :mod:`.joint`),
the negated step condition with κ as a variable is a finite union of polyhedra in
(κ, ε, δ, w[, u, t]) (strict inequalities for "beyond")::

    ∃κ ∃ε ∃δ ∃w:  ε ≥ κ ∧ ρ(ε) ≥ 0 ∧ ‖Wδ‖ ≤ ρ(ε) ∧ w ∈ W ∧
        ∧_{clause u} ∨_{edge e} ∧_{successor residual r} ‖W(r − A_e δ − E_e w)‖ > ρ(κ + λd_u + βε)

with ‖v‖∞ > b ⟺ ∨_{i, ±} ±W_i v_i > b and ‖v‖₁ > b ⟺ ∨_{σ ∈ {±1}ⁿ} Σ σ_i W_i v_i > b (the
balls are conjunctions of the same forms).  The set of violating κ is closed downwards (a
witness at κ is one at every smaller κ: ε ≥ κ still holds and the bound shrinks), so its
supremum κ* is what the tightest κ needs.  :func:`raise_best` finds it exactly:

1. ask the solver (linear real arithmetic, complete) for a violation with κ > best;
2. *unsat*: no polyhedron reaches above best — done;
3. *sat*: the model is rational; choose, in every disjunction, a disjunct that it
   satisfies.  The conjunction of the chosen atoms is a polyhedron P that contains the
   model, so sup_P κ = max over the closure of P, an exact LP (:mod:`.lp`) started at the
   model.  best := that maximum (it exceeds the old best), and repeat.

There are finitely many polyhedra and each is visited at most once, so the loop ends; an
unbounded LP means that the step fails for every κ.  A plant input box of Def. 2 adds u
(in the matched input's rounding cell, half-open) and t ≥ |u − ǔ| for ď(u, ǔ)
(the bound grows with t, so ∃t ≥ |u − ǔ| is the same as t = |u − ǔ|).

A polyhedral norm gives the forms ±t_i·v.  An enclosed map adds its term d to the plant
successor, with the engines' relaxed bound |d_k| ≤ D_k + G_k ρ(ε) + Σ_q rE_kq a_q, where
a_q ≤ w_q ∨ a_q ≤ −w_q (∃a_q ≤ |w_q| is a_q = |w_q|, since the bound grows with a_q).
"""
from __future__ import annotations

import itertools
from dataclasses import dataclass
from fractions import Fraction

from ...model.errors import InternalError
from ...smt import query as smt
from .closed_poly import enclosure_parts
from .lp import maximize

# a linear form is a dict {variable name: coefficient}, the constant under the key "";
# an atom ("atom", form, strict) means form < 0 (strict) or form ≤ 0; trees nest them
ZERO = Fraction(0)


def _lin(*terms, const=ZERO) -> dict:
    """Σ coefficient·variable + const from (coefficient, name) pairs."""
    out = {"": Fraction(const)}
    for c, v in terms:
        if c:
            out[v] = out.get(v, ZERO) + Fraction(c)
    return out


def _add(a: dict, b: dict, f=Fraction(1)) -> dict:
    out = dict(a)
    for v, c in b.items():
        out[v] = out.get(v, ZERO) + f * c
    return out


def _le(form):           # form ≤ 0
    return ("atom", form, False)


def _lt(form):           # form < 0
    return ("atom", form, True)


def _value(form, vals) -> Fraction:
    return form.get("", ZERO) + sum((c * vals[v] for v, c in form.items() if v), ZERO)


@dataclass
class USpec:
    """A plant input box of Def. 2 (scalar inputs): u ranges over the rounding cell of the
    matched ǔ, ``lo`` (closed when ``lo_closed``) to ``hi`` (closed when ``hi_closed``),
    and ď(u, ǔ) = d_scale·|u − ǔ| + d_offset; ``u0`` the input the residuals refer to."""

    lo: Fraction
    lo_closed: bool
    hi: Fraction
    hi_closed: bool
    uc: Fraction
    u0: Fraction
    d_scale: Fraction
    d_offset: Fraction


class SupProblem:
    """The negated step condition of one signature with κ a variable (module docstring).
    ``clauses``: ((candidate index, λd or None, ((edge index, map name, residuals), …)), …)
    as in :mod:`.joint`; ``uspec``: a plant input box (with λd None), or None."""

    def __init__(self, eng, clauses, uspec: USpec | None = None):
        self.eng, self.clauses, self.uspec = eng, clauses, uspec
        self.ub: Fraction | None = None      # an upper bound of the violating κ (None: unknown)
        n = eng.lat.n
        self.d = [f"d{i}" for i in range(n)]
        self.tree = ("and", self._base() + [self._clause(c) for c in clauses])

    def _norm_forms(self, v):
        """The linear forms whose maximum is ‖W v‖ (v a list of forms)."""
        norm = self.eng.rm.norm
        if not norm.diagonal:
            return [_sum([_add({}, vk, s * t) for t, vk in zip(row, v) if t]) for row in norm.rows for s in (1, -1)]
        W = self.eng.W
        if self.eng.norm == "inf":
            return [_add({}, vi, s * W[i]) for i, vi in enumerate(v) for s in (1, -1)]
        return [_sum([_add({}, vi, s * W[i]) for i, (vi, s) in enumerate(zip(v, sig))])
                for sig in itertools.product((1, -1), repeat=len(v))]

    def _base(self):
        eng, rel = self.eng, self.eng.rel
        rho = _lin((rel.scale, "e"), const=rel.offset)
        out = [_le(_lin((1, "k"), (-1, "e"))),                   # ε ≥ κ
               _le(_add({}, rho, Fraction(-1)))]                  # ρ(ε) ≥ 0
        out += [_le(_add(f, rho, Fraction(-1))) for f in self._norm_forms([_lin((1, x)) for x in self.d])]
        us = self.uspec
        if us is not None:
            out.append((_le if us.lo_closed else _lt)(_lin((-1, "u"), const=us.lo)))
            out.append((_le if us.hi_closed else _lt)(_lin((1, "u"), const=-us.hi)))
            out.append(_le(_lin((1, "u"), (-1, "t"), const=-us.uc)))        # t ≥ u − ǔ
            out.append(_le(_lin((-1, "u"), (-1, "t"), const=us.uc)))        # t ≥ ǔ − u
        for cidx, _, opts in self.clauses:
            for ei, mname, _, u in opts:
                amap = eng.plant.maps[mname]
                if amap.E is not None:
                    for p, (lo, hi) in enumerate(zip(amap.W.lo, amap.W.hi)):
                        w = f"w_{cidx}_{ei}_{p}"
                        out += [_le(_lin((-1, w), const=lo)), _le(_lin((1, w), const=-hi))]
                if amap.radius is not None:
                    out += self._enclosure(cidx, ei, amap, u, rho)
        return out

    def _enclosure(self, cidx, ei, amap, u, rho):
        """|d_k| ≤ D_k + G_k ρ(ε) + Σ_q rE_kq a_q with a_q ≤ |w_q| (module docstring)."""
        D, G = enclosure_parts(self.eng, amap, u)
        rE = amap.radius.E
        out = []
        if rE is not None:
            for p in range(len(amap.E[0])):
                a, w = f"a_{cidx}_{ei}_{p}", f"w_{cidx}_{ei}_{p}"
                out.append(("or", [_le(_lin((1, a), (-1, w))), _le(_lin((1, a), (1, w)))]))
        for k in range(self.eng.lat.n):
            bound = _add(_lin(const=D[k]), rho, G[k])
            if rE is not None:
                bound = _add(bound, _lin(*[(c, f"a_{cidx}_{ei}_{p}") for p, c in enumerate(rE[k])]))
            dk = _lin((1, f"dd_{cidx}_{ei}_{k}"))
            out += [_le(_add(dk, bound, Fraction(-1))), _le(_add(_add({}, dk, Fraction(-1)), bound, Fraction(-1)))]
        return out

    def _bound(self, lamd):
        """ρ(κ + λd + βε) as a form (λd a constant, or λ'(d_scale·t + d_offset) for a box)."""
        rel = self.eng.rel
        if lamd is None:
            us = self.uspec
            inner = _lin((1, "k"), (rel.beta, "e"), (rel.lam * us.d_scale, "t"), const=rel.lam * us.d_offset)
        else:
            inner = _lin((1, "k"), (rel.beta, "e"), const=lamd)
        return _add(_lin(const=rel.offset), inner, rel.scale)

    def _clause(self, clause):
        cidx, lamd, opts = clause
        eng, n = self.eng, self.eng.lat.n
        b = self._bound(lamd)
        alts = []
        for ei, mname, res, _u in opts:
            amap = eng.plant.maps[mname]
            far = []
            for r in res:
                v = []
                for i in range(n):
                    f = _lin(*[(-amap.A[i][j], self.d[j]) for j in range(n)], const=r[i])
                    if amap.radius is not None:
                        f = _add(f, _lin((-1, f"dd_{cidx}_{ei}_{i}")))
                    if amap.E is not None:
                        f = _add(f, _lin(*[(-e, f"w_{cidx}_{ei}_{p}") for p, e in enumerate(amap.E[i])]))
                    if self.uspec is not None:        # r refers to u0: − B(u − u0)
                        f = _add(f, _lin((-amap.B[i][0], "u"), const=amap.B[i][0] * self.uspec.u0))
                    v.append(f)
                # beyond: some form of ‖W v‖ exceeds b
                far.append(("or", [_lt(_add(b, f, Fraction(-1))) for f in self._norm_forms(v)]))
            alts.append(("and", far))
        return ("or", alts)

    # ------------------------------------------------------------ solver and LP
    def variables(self):
        """The names of the real variables of the tree, sorted."""
        names = set()
        _collect(self.tree, names)
        names.discard("")
        return sorted(names)

    def build(self, q):
        """Assert the tree in ``q``; returns {name: solver variable}."""
        vs = {v: q.real(v) for v in self.variables()}
        q.add(_to_q(q, vs, self.tree))
        return vs

    def polyhedron(self, vals):
        """LP rows of the closure of the conjunction of atoms that ``vals`` satisfies."""
        atoms: list = []
        if not _choose(self.tree, vals, atoms):
            raise InternalError("sup κ: the solver's model does not satisfy the formula exactly")
        return [({v: c for v, c in f.items() if v and c}, -f.get("", ZERO)) for f in atoms]


def _sum(forms):
    out: dict = {}
    for f in forms:
        out = _add(out, f)
    return out


def _collect(tree, names):
    if tree[0] == "atom":
        names.update(tree[1])
    else:
        for t in tree[1]:
            _collect(t, names)


def _to_q(q, vs, tree):
    if tree[0] == "atom":
        form, strict = tree[1], tree[2]
        keys = [v for v in form if v]
        term = q.lin([form[v] for v in keys], [vs[v] for v in keys], form.get("", ZERO))
        return term < q.const(0) if strict else term <= q.const(0)
    parts = [_to_q(q, vs, t) for t in tree[1]]
    return q.And(*parts) if tree[0] == "and" else q.Or(*parts)


def _choose(tree, vals, atoms) -> bool:
    """Append to ``atoms`` a conjunction of atoms of ``tree`` that ``vals`` satisfies and
    that implies ``tree``; False when ``vals`` does not satisfy ``tree``."""
    if tree[0] == "atom":
        x = _value(tree[1], vals)
        if (x < 0) if tree[2] else (x <= 0):
            atoms.append(tree[1])
            return True
        return False
    if tree[0] == "and":
        return all(_choose(t, vals, atoms) for t in tree[1])
    for t in tree[1]:
        trial: list = []
        if _choose(t, vals, trial):
            atoms.extend(trial)
            return True
    return False


@dataclass
class SupOutcome:
    """``status``: "below" (no violation with κ > best: best stands), "unbounded" (a
    violation for every κ), "unknown" (a solver answer was unknown, ``reason``); ``best``
    the raised supremum."""

    status: str
    best: Fraction
    reason: str = ""
    polyhedra: int = 0


def raise_best(eng, prob: SupProblem, best: Fraction, label: str) -> SupOutcome:
    """Raise ``best`` to the supremum of the violating κ of ``prob`` when that is larger
    (module docstring, steps 1–3)."""
    eng.queries += 1
    q = smt.Query(f"{eng.oid}:explicit:sup:{label}", timeout_ms=eng.ctx.options.timeout_ms, expect=smt.UNSAT)
    q.comments.append("explicit engine, tightest κ: κ a variable, one residual signature")
    vs = prob.build(q)
    count = 0
    while True:
        q.push()
        q.add(vs["k"] > q.const(best))
        st = eng.check(q)
        if st == smt.UNSAT:
            q.pop()
            return SupOutcome("below", best, polyhedra=count)
        if st == smt.UNKNOWN:
            q.pop()
            return SupOutcome("unknown", best, f"{q.name}: {q.reason}", count)
        if not all(q.value_is_exact(v) for v in vs.values()):
            q.pop()
            return SupOutcome("unknown", best, f"{q.name}: an irrational model of a linear query", count)
        vals = {name: q.value(v) for name, v in vs.items()}
        q.pop()
        count += 1
        got = maximize({"k": Fraction(1)}, prob.polyhedron(vals), vals)
        if got.unbounded:
            return SupOutcome("unbounded", best, polyhedra=count)
        if got.value <= best:
            raise InternalError(f"{q.name}: the exact LP did not raise κ above {best} ({got.value})")
        best = got.value


def violated_at(eng, prob: SupProblem, kappa: Fraction, label: str) -> str:
    """Is the signature violated at κ = ``kappa`` exactly?  smt.SAT / UNSAT / UNKNOWN."""
    eng.queries += 1
    q = smt.Query(f"{eng.oid}:explicit:at:{label}", timeout_ms=eng.ctx.options.timeout_ms, expect=smt.UNSAT)
    vs = prob.build(q)
    q.add(vs["k"] == q.const(kappa))
    return eng.check(q)
