"""The solver interface: one satisfiability query, built as SMT-LIB2 text.

Encoders build formulas through a :class:`Query` (variables, exact rational constants,
connectives; :class:`relcheck.smt.text.Term` terms, string formulas); the query hands the
text to its backend session (:mod:`relcheck.smt.z3backend`) at :meth:`Query.push` and
:meth:`Query.check`, and maps models back to exact :class:`~fractions.Fraction` values by
variable name.  ``unknown`` and timeouts are reported with the solver's reason and become
the verdict *unknown*, never *holds*.  Every query can be written as a stand-alone
SMT-LIB2 script (:meth:`Query.to_smt2`): exactly the text that was decided, with its
obligation id and expected status in comments, so that any other solver can re-check it.
"""
from __future__ import annotations

from fractions import Fraction

from ..model.errors import InternalError
from . import z3backend
from .text import Script, Term, and_, comment, ite, lin, not_, or_
from .z3backend import SAT, UNKNOWN, UNSAT, solve_script, solver_name  # noqa: F401 (the interface)

DEFAULT_TIMEOUT_MS = 60_000


class Query:
    """One query (or a family of queries in scopes).  ``share``: reuse that query's solver
    context.  Variables are identified by name; a name has one sort per query."""

    def __init__(self, name: str, *, timeout_ms: int = DEFAULT_TIMEOUT_MS, expect: str = UNSAT,
                 logic: str | None = None, optimize: bool = False, share: "Query | None" = None):
        self.name = name
        self.expect = expect
        self.logic = logic
        self.optimize = optimize
        self.timeout_ms = int(timeout_ms)
        self._share = share
        self._session: z3backend.Session | None = None   # created when first needed: a query can be
        # used as a pure script builder (to_smt2) without a solver context
        self.comments: list[str] = []
        self.reason = ""
        self.last = UNKNOWN                      # the answer of the last check
        self._sorts: dict[str, str] = {}         # every name declared (name -> sort)
        self._new: dict[str, str] = {}           # declared but not yet given to the solver
        self._pending: list[str] = []            # asserted but not yet given to the solver
        self._frames: list[list[str]] = [[]]     # assertions given to the solver, per scope

    @property
    def session(self) -> z3backend.Session:
        """The backend session (:class:`relcheck.smt.z3backend.Session`), created on first use
        (a query used only to build a script never creates one)."""
        if self._session is None:
            share = self._share.session if self._share is not None else None
            self._session = z3backend.Session(logic=self.logic, optimize=self.optimize, timeout_ms=self.timeout_ms,
                                              share=share)
        return self._session

    # ------------------------------------------------------------------------ terms
    def _var(self, name: str, sort: str) -> Term:
        known = self._sorts.get(name)
        if known is not None and known != sort:
            raise InternalError(f"{self.name}: variable {name!r} reused as {sort} (declared {known})")
        if known is None:
            self._sorts[name] = sort
            self._new[name] = sort
        return Term.var(name, sort)

    def real(self, name: str) -> Term:
        """The real variable ``name`` (declared on first use; a name has one sort per query)."""
        return self._var(name, "Real")

    def int(self, name: str) -> Term:
        """The integer variable ``name`` (declared on first use)."""
        return self._var(name, "Int")

    def var(self, name: str) -> Term:
        """The variable ``name`` declared earlier (to read its value)."""
        sort = self._sorts.get(name)
        if sort is None:
            raise InternalError(f"{self.name}: {name!r} is not a variable of this query")
        return Term.var(name, sort)

    @staticmethod
    def const(q) -> Term:
        """The exact rational constant ``q``."""
        return Term.const(q)

    @staticmethod
    def to_real(e: Term) -> Term:
        """``e`` as a real term (identity: integer terms are cast where they meet a real)."""
        return e               # terms are cast where they meet a Real (relcheck.smt.text)

    @staticmethod
    def lin(coeffs, terms, const=0) -> Term:
        """``Σ c_i t_i + const`` with exact rational coefficients."""
        return lin(coeffs, terms, const)

    # --------------------------------------------------------------------- formulas
    @staticmethod
    def And(*fs) -> str:
        """The conjunction of the formulas ``fs`` (``true`` for none)."""
        return and_(*fs)

    @staticmethod
    def Or(*fs) -> str:
        """The disjunction of the formulas ``fs`` (``false`` for none)."""
        return or_(*fs)

    @staticmethod
    def Not(f) -> str:
        """The negation of ``f``."""
        return not_(f)

    @staticmethod
    def If(cond, a: Term, b: Term) -> Term:
        """The term ``if cond then a else b``."""
        return ite(cond, a, b)

    def abs(self, e: Term) -> Term:
        """The term ``|e|``."""
        return ite(e >= 0, e, -e)

    @staticmethod
    def true() -> str:
        """The formula ``true``."""
        return "true"

    @staticmethod
    def false() -> str:
        """The formula ``false``."""
        return "false"

    def add(self, *fs):
        """Assert the formulas ``fs`` in the current scope (given to the solver at the next
        :meth:`push` or :meth:`check`)."""
        for f in fs:
            if f is True or f == "true":
                continue
            self._pending.append("false" if f is False else f)

    def add_text(self, decls: dict, assertions: list[str]):
        """Assert prepared text over the constants ``decls`` (name → "Real" | "Int")."""
        for name, sort in decls.items():
            self._var(name, sort)
        self._pending.extend(a for a in assertions if a != "true")

    def add_script(self, script: Script):
        """Assert a :class:`relcheck.smt.text.Script` (its declarations and assertions)."""
        self.add_text(script.decls, script.asserts)

    # ----------------------------------------------------------------------- scopes
    def _flush(self):
        if self._pending or self._new:
            new, self._new = self._new, {}
            pending, self._pending = self._pending, []
            self.session.feed(new, pending, self._sorts)
            self._frames[-1].extend(pending)

    def push(self):
        """Open a scope (what is asserted from now on is dropped by :meth:`pop`)."""
        self.last = UNKNOWN
        self._flush()
        self.session.push()
        self._frames.append([])

    def pop(self):
        """Close the innermost scope, with the assertions made in it."""
        self.last = UNKNOWN
        self._pending.clear()          # text not yet asserted belongs to the popped scope
        self.session.pop()
        self._frames.pop()

    def set_timeout(self, ms: int):
        """The solver's time limit in milliseconds, for the next checks."""
        self.timeout_ms = int(ms)
        if self._session is not None:
            self._session.set_timeout(self.timeout_ms)

    def maximize(self, term: Term):
        """Maximise the variable ``term`` (a query with ``optimize=True``: the tightest κ)."""
        if not self.optimize:
            raise TypeError("maximize needs Query(optimize=True)")
        if not term.linear or len(term.c) != 1 or term.k:
            raise TypeError("maximize takes a variable")
        self._flush()
        self.session.maximize(next(iter(term.c)))

    # ---------------------------------------------------------------------- solving
    def check(self) -> str:
        """``sat``, ``unsat`` or ``unknown`` of what is asserted; :attr:`reason` says why when
        ``unknown`` (a timeout is named as such, and becomes the verdict unknown, never holds)."""
        self._flush()
        r = self.session.check()
        self.last = r
        self.reason = self.session.reason
        if r == UNKNOWN and ("timeout" in self.reason or "canceled" in self.reason):
            self.reason = f"timeout after {self.timeout_ms / 1000:g} s ({self.reason})"
        return r

    def feasible(self, *fs) -> str:
        """``sat``/``unsat``/``unknown`` of the conjunction ``fs`` on top of what is asserted
        (a scratch scope: the observer's and the controller's small tests)."""
        self.push()
        try:
            self.add(*fs)
            return self.check()
        finally:
            self.pop()

    @property
    def seconds(self) -> float:
        """The solver time of the last check."""
        return self._session.seconds if self._session is not None else 0.0

    @staticmethod
    def _name(var) -> str:
        if isinstance(var, Term) and var.linear and len(var.c) == 1 and not var.k:
            return next(iter(var.c))
        if isinstance(var, str):
            return var
        raise InternalError(f"not a variable: {var!r}")

    def value(self, var) -> Fraction:
        """Exact value of ``var`` (a variable term or its name) in the model."""
        return self.session.value(self._name(var))

    def value_is_exact(self, var) -> bool:
        """Whether the model value of ``var`` is rational (not an algebraic approximation)."""
        return self.session.value_is_exact(self._name(var))

    def values(self, vs) -> list[Fraction]:
        """The exact model values of the variables ``vs``."""
        return [self.value(v) for v in vs]

    def objective_value(self):
        """``(value, strict)`` of the optimum after :meth:`maximize` (``None`` when unbounded)."""
        return self.session.objective_value()

    # ---------------------------------------------------------------------- scripts
    def to_smt2(self) -> str:
        """The query as a stand-alone SMT-LIB2 script: exactly the assertions in force (the
        text that was decided), with the obligation id and the expected status (the answer
        that supports *holds*) in comments, and the solver's answer as ``:status``."""
        status = self.last if self.last in (SAT, UNSAT) else "unknown"      # the answer, once decided
        lines = [comment(f"relcheck query {self.name}"), comment(f"expected status: {self.expect}")]
        lines += [comment(c) for c in self.comments]
        lines.append(f"(set-info :status {status})")
        lines += [f"(declare-const {n} {s})" for n, s in self._sorts.items()]
        lines += [f"(assert {a})" for frame in self._frames for a in frame]
        lines += [f"(assert {a})" for a in self._pending]
        lines.append("(check-sat)")
        return "\n".join(lines) + "\n"


def check_smt2(text: str, timeout_ms: int = DEFAULT_TIMEOUT_MS) -> str:
    """Re-solve an SMT-LIB2 script with z3 (tests of the written queries)."""
    return solve_script(text, (), timeout_ms)[0]


Scratch = Query          # the observer's and the controller's small feasibility tests
