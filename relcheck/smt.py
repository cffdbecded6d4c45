"""The solver backend: the only module of relcheck that imports z3.

Encoders build formulas through a :class:`Query` (variables, exact rational constants,
connectives); the backend runs them with a timeout and maps models back to exact
:class:`~fractions.Fraction` values.  ``unknown`` and timeouts are reported with the
solver's reason and become the verdict *unknown*, never *holds*.  Every query can be
written as SMT-LIB2 (:meth:`Query.to_smt2`) with its obligation id and expected status
in comments, so that any other solver can re-check it.
"""
from __future__ import annotations

import time
from fractions import Fraction

import z3

from .errors import InternalError

SAT, UNSAT, UNKNOWN = "sat", "unsat", "unknown"
DEFAULT_TIMEOUT_MS = 60_000


def solver_name() -> str:
    return f"z3 {z3.get_version_string()}"


def _frac(v) -> Fraction:
    """Exact value of a z3 numeral (rational; algebraic numbers are approximated and
    flagged by the caller through :meth:`Query.value_is_exact`)."""
    if z3.is_int_value(v):
        return Fraction(v.as_long())
    if z3.is_rational_value(v):
        return Fraction(v.numerator_as_long(), v.denominator_as_long())
    if z3.is_algebraic_value(v):
        r = v.approx(40)
        return Fraction(r.numerator_as_long(), r.denominator_as_long())
    raise TypeError(f"not a numeral: {v}")


class Query:
    """One satisfiability query.  Formulas are z3 expressions combined with Python
    operators; constants must go through :meth:`const` so that they stay exact."""

    def __init__(self, name: str, *, timeout_ms: int = DEFAULT_TIMEOUT_MS, expect: str = UNSAT,
                 logic: str | None = None, optimize: bool = False, share: "Query | None" = None):
        self.name = name
        self.expect = expect
        self.timeout_ms = int(timeout_ms)
        # ``share``: reuse that query's solver context (creating one costs milliseconds);
        # each query still has its own solver, variables are identified by name
        self.ctx = share.ctx if share is not None else z3.Context()
        self.optimize = optimize
        if optimize:
            self.solver = z3.Optimize(ctx=self.ctx)
        elif logic:
            self.solver = z3.SolverFor(logic, ctx=self.ctx)
        else:
            self.solver = z3.Solver(ctx=self.ctx)
        self.solver.set("timeout", self.timeout_ms)
        self.vars: dict[str, object] = {}
        self._model = None
        self.reason = ""
        self.seconds = 0.0
        self._objective = None
        self.comments: list[str] = []
        self._named: dict = {}
        self._declared: dict = {}      # names declared to the solver by add_smtlib (name -> sort)

    # -- terms ---------------------------------------------------------------------
    def real(self, name: str):
        v = z3.Real(name, self.ctx)
        self.vars[name] = v
        return v

    def int(self, name: str):
        v = z3.Int(name, self.ctx)
        self.vars[name] = v
        return v

    def const(self, q) -> object:
        q = Fraction(q)
        return z3.RealVal(f"{q.numerator}/{q.denominator}", self.ctx)

    def to_real(self, e):
        return z3.ToReal(e) if z3.is_int(e) else e

    def lin(self, coeffs, terms, const=0):
        """``Σ c_i t_i + const`` with exact rational coefficients (zeros skipped)."""
        acc = self.const(const)
        for c, t in zip(coeffs, terms):
            c = Fraction(c)
            if c == 0:
                continue
            t = self.to_real(t)
            acc = acc + (t if c == 1 else self.const(c) * t)
        return acc

    def And(self, *fs):
        fs = [f for f in fs if f is not True]
        if any(f is False for f in fs):
            return z3.BoolVal(False, self.ctx)
        return z3.And(*fs) if fs else z3.BoolVal(True, self.ctx)

    def Or(self, *fs):
        fs = [f for f in fs if f is not False]
        if any(f is True for f in fs):
            return z3.BoolVal(True, self.ctx)
        return z3.Or(*fs) if fs else z3.BoolVal(False, self.ctx)

    def Not(self, f):
        return z3.Not(f)

    def If(self, c, a, b):
        return z3.If(c, a, b)

    def abs(self, e):
        return z3.If(e >= 0, e, -e)

    def true(self):
        return z3.BoolVal(True, self.ctx)

    def false(self):
        return z3.BoolVal(False, self.ctx)

    def add(self, *fs):
        for f in fs:
            if f is True:
                continue
            if f is False:
                f = self.false()
            self.solver.add(f)

    def add_smtlib(self, decls: dict, assertions: list[str]):
        """Assert SMT-LIB2 assertions (text, see relcheck.smtlib) over the constants
        ``decls`` (name → "Real" | "Int"), parsed by the solver in native code."""
        lines = []
        for name, sort in decls.items():
            known = self._declared.get(name)
            if known is not None and known != sort:
                # the solver keeps its declarations: one name has one sort per query
                raise InternalError(f"{self.name}: SMT-LIB name {name!r} reused as {sort} (declared {known})")
            if name not in self._named:
                self._named[name] = z3.Real(name, self.ctx) if sort == "Real" else z3.Int(name, self.ctx)
            if known is None:
                self._declared[name] = sort
                lines.append(f"(declare-const {name} {sort})")
        # parsed straight into the solver: no AST vector crosses into Python.  The solver
        # keeps its declarations across push/pop, so each name is declared once; constants
        # are identified by name and sort, so they are the ones of _named.
        lines += [f"(assert {a})" for a in assertions]
        if lines:
            self.solver.from_string("\n".join(lines))

    def real_named(self, name: str):
        v = self._named.get(name)
        return v if v is not None else z3.Real(name, self.ctx)

    def int_named(self, name: str):
        v = self._named.get(name)
        return v if v is not None else z3.Int(name, self.ctx)

    def set_timeout(self, ms: int):
        self.timeout_ms = int(ms)
        self.solver.set("timeout", self.timeout_ms)

    def push(self):
        self.solver.push()

    def pop(self):
        self.solver.pop()

    def maximize(self, term):
        if not self.optimize:
            raise TypeError("maximize needs Query(optimize=True)")
        self._objective = self.solver.maximize(term)

    # -- solving -------------------------------------------------------------------
    def check(self) -> str:
        t0 = time.perf_counter()
        try:
            r = self.solver.check()
        except z3.Z3Exception as e:  # e.g. resource limits
            self.seconds = time.perf_counter() - t0
            self.reason = f"solver error: {e}"
            return UNKNOWN
        self.seconds = time.perf_counter() - t0
        if r == z3.sat:
            self._model = self.solver.model()
            return SAT
        if r == z3.unsat:
            return UNSAT
        self.reason = self.solver.reason_unknown() or "unknown"
        if "timeout" in self.reason or "canceled" in self.reason:
            self.reason = f"timeout after {self.timeout_ms / 1000:g} s ({self.reason})"
        return UNKNOWN

    def value(self, var) -> Fraction:
        """Exact value of ``var`` in the model (0 when the model leaves it free)."""
        v = self._model.eval(var, model_completion=True)
        return _frac(v)

    def value_is_exact(self, var) -> bool:
        v = self._model.eval(var, model_completion=True)
        return z3.is_int_value(v) or z3.is_rational_value(v)

    def values(self, vs) -> list[Fraction]:
        return [self.value(v) for v in vs]

    def objective_value(self):
        """``(value, strict)`` of the optimum: ``strict`` when the supremum is not
        attained (z3 reports ``v - epsilon``); ``None`` when unbounded."""
        val = self._objective.value()
        s = str(val)
        if "oo" in s:
            return None
        if z3.is_rational_value(val) or z3.is_int_value(val):
            return _frac(val), False
        # forms like (+ 1/200 (* -1 epsilon))
        lo = self._objective.lower()
        up = self._objective.upper()
        for b in (up, lo):
            try:
                return _parse_eps(b), True
            except ValueError:
                continue
        raise ValueError(f"cannot read optimum {s}")

    def to_smt2(self) -> str:
        """The query as an SMT-LIB2 script with the obligation id and expected status."""
        head = [f"; relcheck query {self.name}", f"; expected status: {self.expect}"]
        head += [f"; {c}" for c in self.comments]
        if self.optimize:
            body = self.solver.sexpr()
        else:
            body = self.solver.to_smt2()
        if "(check-sat)" not in body:
            body += "\n(check-sat)\n"
        return "\n".join(head) + "\n(set-info :status " + (self.expect if self.expect in (SAT, UNSAT) else "unknown") + ")\n" + body


def _parse_eps(expr) -> Fraction:
    """Read the rational part of an optimum ``c ± k·epsilon``."""
    if z3.is_rational_value(expr) or z3.is_int_value(expr):
        return _frac(expr)
    if z3.is_add(expr):
        parts = [expr.arg(i) for i in range(expr.num_args())]
        rat = [p for p in parts if z3.is_rational_value(p) or z3.is_int_value(p)]
        if len(rat) == 1:
            return _frac(rat[0])
        if not rat:
            return Fraction(0)
    if z3.is_mul(expr) or z3.is_const(expr):
        return Fraction(0)
    raise ValueError(str(expr))


def check_smt2(text: str, timeout_ms: int = DEFAULT_TIMEOUT_MS) -> str:
    """Re-solve an SMT-LIB2 script with z3 (used by tests of the written queries)."""
    ctx = z3.Context()
    s = z3.Solver(ctx=ctx)
    s.set("timeout", timeout_ms)
    s.from_string(text)
    r = s.check()
    return SAT if r == z3.sat else UNSAT if r == z3.unsat else UNKNOWN


class Scratch(Query):
    """A reusable query for many small feasibility checks (push/pop), e.g. the observer's
    candidate filter: one context, one solver."""

    def feasible(self, *fs) -> str:
        """``sat``/``unsat``/``unknown`` of the conjunction ``fs`` (on top of what is added)."""
        self.solver.push()
        try:
            self.add(*fs)
            return self.check()
        finally:
            self.solver.pop()
