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

from ..model.errors import InternalError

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


def _lit(x, sort: str) -> str:
    """An exact numeral in SMT-LIB2 (integer sort: an integer literal)."""
    if sort == "Int" and (type(x) is int or (isinstance(x, Fraction) and x.denominator == 1)):
        x = int(x)
        return str(x) if x >= 0 else f"(- {-x})"
    return _num(Fraction(x))


def _num(q: Fraction) -> str:
    if q.denominator == 1:
        return f"{q.numerator}.0" if q >= 0 else f"(- {-q.numerator}.0)"
    p = f"(/ {abs(q.numerator)}.0 {q.denominator}.0)"
    return p if q >= 0 else f"(- {p})"


class Term:
    """An arithmetic term of a text-mode :class:`Query`: its SMT-LIB2 text and sort.

    Python operators build the text directly (formulas are plain strings), which costs a
    fraction of building z3's Python objects; the solver parses the text natively.  Int
    terms are cast with ``to_real`` wherever they meet a Real, so the text is well sorted.
    """

    __slots__ = ("s", "sort")
    __hash__ = object.__hash__

    def __init__(self, s: str, sort: str = "Real"):
        self.s, self.sort = s, sort

    def __repr__(self):
        return f"Term({self.s!r}, {self.sort})"

    def _pair(self, o):
        """(self text, other text, result sort) with casts where the sorts differ."""
        if isinstance(o, Term):
            if self.sort == o.sort:
                return self.s, o.s, self.sort
            a = self.s if self.sort == "Real" else f"(to_real {self.s})"
            b = o.s if o.sort == "Real" else f"(to_real {o.s})"
            return a, b, "Real"
        if isinstance(o, bool) or not isinstance(o, (int, Fraction)):
            raise TypeError(f"cannot combine a term with {o!r}")
        if self.sort == "Int" and (type(o) is int or o.denominator == 1):
            return self.s, _lit(o, "Int"), "Int"
        a = self.s if self.sort == "Real" else f"(to_real {self.s})"
        return a, _num(Fraction(o)), "Real"

    def _bin(self, op, o, rev=False):
        a, b, sort = self._pair(o)
        return Term(f"({op} {b} {a})" if rev else f"({op} {a} {b})", sort)

    def __add__(self, o):
        return self._bin("+", o)

    def __radd__(self, o):
        return self if (type(o) is int and o == 0) else self._bin("+", o, True)

    def __sub__(self, o):
        return self._bin("-", o)

    def __rsub__(self, o):
        return self._bin("-", o, True)

    def __mul__(self, o):
        return self._bin("*", o)

    def __rmul__(self, o):
        return self._bin("*", o, True)

    def __neg__(self):
        return Term(f"(- {self.s})", self.sort)

    def __mod__(self, o):
        if self.sort != "Int" or type(o) is not int:
            raise TypeError("mod needs an Int term and an int")
        return Term(f"(mod {self.s} {o})", "Int")

    def _cmp(self, op, o) -> str:
        a, b, _ = self._pair(o)
        return f"({op} {a} {b})"

    def __le__(self, o):
        return self._cmp("<=", o)

    def __lt__(self, o):
        return self._cmp("<", o)

    def __ge__(self, o):
        return self._cmp(">=", o)

    def __gt__(self, o):
        return self._cmp(">", o)

    def __eq__(self, o):
        return self._cmp("=", o)

    def __ne__(self, o):
        return f"(not {self._cmp('=', o)})"


def _t_and(fs) -> str:
    fs = [f for f in fs if f is not True and f != "true"]
    if any(f is False or f == "false" for f in fs):
        return "false"
    return "true" if not fs else fs[0] if len(fs) == 1 else "(and " + " ".join(fs) + ")"


def _t_or(fs) -> str:
    fs = [f for f in fs if f is not False and f != "false"]
    if any(f is True or f == "true" for f in fs):
        return "true"
    return "false" if not fs else fs[0] if len(fs) == 1 else "(or " + " ".join(fs) + ")"


class Query:
    """One satisfiability query.  Formulas are z3 expressions combined with Python
    operators; constants must go through :meth:`const` so that they stay exact.

    ``text=True``: the same interface builds SMT-LIB2 text instead (:class:`Term` for
    terms, strings for formulas), handed to the solver at :meth:`push` and
    :meth:`check`; models are read back by variable name.  Encoders are written once
    and run in either mode.
    """

    def __init__(self, name: str, *, timeout_ms: int = DEFAULT_TIMEOUT_MS, expect: str = UNSAT,
                 logic: str | None = None, optimize: bool = False, share: "Query | None" = None,
                 text: bool = False):
        self.name = name
        self.text = text
        self._pending: list[str] = []      # text mode: assertions not yet given to the solver
        self._new: dict[str, str] = {}     # text mode: names not yet declared (name -> sort)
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
        if self.text:
            return self._text_var(name, "Real")
        v = z3.Real(name, self.ctx)
        self.vars[name] = v
        return v

    def int(self, name: str):
        if self.text:
            return self._text_var(name, "Int")
        v = z3.Int(name, self.ctx)
        self.vars[name] = v
        return v

    def _text_var(self, name: str, sort: str) -> Term:
        known = self._declared.get(name) or self._new.get(name)
        if known is not None and known != sort:
            raise InternalError(f"{self.name}: variable {name!r} reused as {sort} (declared {known})")
        if known is None:
            self._new[name] = sort
        v = Term(name, sort)
        self.vars[name] = v
        return v

    def const(self, q) -> object:
        q = Fraction(q)
        if self.text:
            return Term(_num(q), "Real")
        return z3.RealVal(f"{q.numerator}/{q.denominator}", self.ctx)

    def to_real(self, e):
        if self.text:
            return Term(f"(to_real {e.s})", "Real") if e.sort == "Int" else e
        return z3.ToReal(e) if z3.is_int(e) else e

    def lin(self, coeffs, terms, const=0):
        """``Σ c_i t_i + const`` with exact rational coefficients (zeros skipped)."""
        if self.text:
            parts = []
            for c, t in zip(coeffs, terms):
                c = Fraction(c)
                if c:
                    s = t.s if t.sort == "Real" else f"(to_real {t.s})"
                    parts.append(s if c == 1 else f"(* {_num(c)} {s})")
            const = Fraction(const)
            if const or not parts:
                parts.append(_num(const))
            return Term(parts[0] if len(parts) == 1 else "(+ " + " ".join(parts) + ")", "Real")
        acc = self.const(const)
        for c, t in zip(coeffs, terms):
            c = Fraction(c)
            if c == 0:
                continue
            t = self.to_real(t)
            acc = acc + (t if c == 1 else self.const(c) * t)
        return acc

    def And(self, *fs):
        if self.text:
            return _t_and(fs)
        fs = [f for f in fs if f is not True]
        if any(f is False for f in fs):
            return z3.BoolVal(False, self.ctx)
        return z3.And(*fs) if fs else z3.BoolVal(True, self.ctx)

    def Or(self, *fs):
        if self.text:
            return _t_or(fs)
        fs = [f for f in fs if f is not False]
        if any(f is True for f in fs):
            return z3.BoolVal(True, self.ctx)
        return z3.Or(*fs) if fs else z3.BoolVal(False, self.ctx)

    def Not(self, f):
        if self.text:
            return "false" if f is True or f == "true" else "true" if f is False or f == "false" else f"(not {f})"
        return z3.Not(f)

    def If(self, c, a, b):
        if self.text:
            x, y, sort = a._pair(b)
            return Term(f"(ite {c} {x} {y})", sort)
        return z3.If(c, a, b)

    def abs(self, e):
        return self.If(e >= 0, e, -e)

    def true(self):
        return "true" if self.text else z3.BoolVal(True, self.ctx)

    def false(self):
        return "false" if self.text else z3.BoolVal(False, self.ctx)

    def add(self, *fs):
        if self.text:
            for f in fs:
                if f is True or f == "true":
                    continue
                self._pending.append("false" if f is False else f)
            return
        for f in fs:
            if f is True:
                continue
            if f is False:
                f = self.false()
            self.solver.add(f)

    def add_smtlib(self, decls: dict, assertions: list[str]):
        """Assert SMT-LIB2 assertions (text, see relcheck.smt.text) over the constants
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
        if self.optimize:
            # z3's Optimize forgets the declarations of earlier from_string calls
            lines = [f"(declare-const {n} {s})" for n, s in self._declared.items()]
        # parsed straight into the solver: no AST vector crosses into Python.  The solver
        # keeps its declarations across push/pop, so each name is declared once; constants
        # are identified by name and sort, so they are the ones of _named.
        lines += [f"(assert {a})" for a in assertions]
        if lines:
            self.solver.from_string("\n".join(lines))

    def _flush(self):
        """Text mode: declare the new names and assert the pending text."""
        if self._pending or self._new:
            new, self._new = self._new, {}
            pending, self._pending = self._pending, []
            self.add_smtlib(new, pending)

    def _z3(self, v):
        """The solver's constant of a variable (text mode: by name)."""
        if isinstance(v, Term):
            sort = self._declared.get(v.s) or self._new.get(v.s)
            if sort is None:
                raise InternalError(f"{self.name}: {v.s!r} is not a variable of this query")
            return self.real_named(v.s) if sort == "Real" else self.int_named(v.s)
        return v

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
        if self.text:
            self._flush()
        self.solver.push()

    def pop(self):
        self._pending.clear()          # text not yet asserted belongs to the popped scope
        self.solver.pop()

    def maximize(self, term):
        if not self.optimize:
            raise TypeError("maximize needs Query(optimize=True)")
        if self.text:
            self._flush()
        self._objective = self.solver.maximize(self._z3(term))

    # -- solving -------------------------------------------------------------------
    def check(self) -> str:
        if self.text:
            self._flush()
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
        v = self._model.eval(self._z3(var), model_completion=True)
        return _frac(v)

    def value_is_exact(self, var) -> bool:
        v = self._model.eval(self._z3(var), model_completion=True)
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
        if self.text:
            self._flush()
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


def solve_script(script: str, read=(), timeout_ms: int = DEFAULT_TIMEOUT_MS, logic: str | None = None):
    """Decide a self-contained SMT-LIB2 script (declarations and assertions; a
    ``(check-sat)`` in it is ignored) in a fresh context: ``(status, values, reason)`` with
    ``values`` the exact model values of the constants named in ``read`` (rationals as
    ``"p/q"`` strings, only when sat; an irrational algebraic value is reported as
    unknown) and ``reason`` the solver's reason for unknown.  Pure: it can run in any
    process or on any machine (the executor's shards)."""
    ctx = z3.Context()
    s = z3.SolverFor(logic, ctx=ctx) if logic else z3.Solver(ctx=ctx)
    s.set("timeout", int(timeout_ms))
    try:
        s.from_string(script)
        r = s.check()
    except z3.Z3Exception as e:
        return UNKNOWN, {}, f"solver error: {e}"
    if r == z3.unsat:
        return UNSAT, {}, ""
    if r != z3.sat:
        return UNKNOWN, {}, s.reason_unknown() or "unknown"
    m = s.model()
    decls = {d.name(): d for d in m.decls()}
    values = {}
    for name in read:
        d = decls.get(name)
        if d is None:
            values[name] = "0"          # unconstrained in the model
            continue
        v = m[d]
        if not (z3.is_int_value(v) or z3.is_rational_value(v)):
            return UNKNOWN, {}, f"the model gives {name} an irrational value"
        values[name] = str(_frac(v))
    return SAT, values, ""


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
