"""The z3 backend: the only module of relcheck that imports z3.

A :class:`Session` is one z3 solver (or optimiser) fed with SMT-LIB2 text
(:mod:`relcheck.smt.text`), parsed natively by ``from_string``; models are read back by
constant name as exact :class:`~fractions.Fraction` values.  ``unknown`` and timeouts come
back with the solver's reason.  Nothing here knows about obligations: the solver
interface is :class:`relcheck.smt.query.Query` (pySMT's ``solvers/solver.py`` plays the
same role); the cvc5 cross-check (:mod:`relcheck.pipeline.crosscheck`) re-solves the same text.
"""
from __future__ import annotations

import time
from fractions import Fraction

import z3

SAT, UNSAT, UNKNOWN = "sat", "unsat", "unknown"


def solver_name() -> str:
    """The solver and its version for the reports, e.g. ``"z3 4.13.0"``."""
    return f"z3 {z3.get_version_string()}"


def exact(v) -> Fraction:
    """Exact value of a z3 numeral (an algebraic number is approximated: callers check
    :meth:`Session.value_is_exact` and replay the point exactly before using it)."""
    if z3.is_int_value(v):
        return Fraction(v.as_long())
    if z3.is_rational_value(v):
        return Fraction(v.numerator_as_long(), v.denominator_as_long())
    if z3.is_algebraic_value(v):
        r = v.approx(40)
        return Fraction(r.numerator_as_long(), r.denominator_as_long())
    raise TypeError(f"not a numeral: {v}")


class Session:
    """One solver context fed with text.  ``share``: reuse another session's context
    (creating one costs milliseconds); each session still has its own solver."""

    def __init__(self, *, logic: str | None = None, optimize: bool = False, timeout_ms: int = 60_000,
                 share: "Session | None" = None):
        self.ctx = share.ctx if share is not None else z3.Context()
        self.optimize = optimize
        if optimize:
            self.solver = z3.Optimize(ctx=self.ctx)
        elif logic:
            self.solver = z3.SolverFor(logic, ctx=self.ctx)
        else:
            self.solver = z3.Solver(ctx=self.ctx)
        self.set_timeout(timeout_ms)
        self._model = None
        self._consts: dict = {}          # name -> z3 constant (for reading models)
        self._objective = None
        self.reason = ""
        self.seconds = 0.0

    def set_timeout(self, ms: int):
        """The solver's time limit in milliseconds."""
        self.solver.set("timeout", int(ms))

    def feed(self, decls: dict, assertions: list[str], all_decls: dict | None = None):
        """Declare ``decls`` (name → sort) and assert ``assertions`` (text).  The optimiser
        forgets the declarations of earlier calls, so it is given ``all_decls`` again."""
        for name, sort in decls.items():
            if name not in self._consts:
                self._consts[name] = z3.Real(name, self.ctx) if sort == "Real" else z3.Int(name, self.ctx)
        shown = all_decls if self.optimize and all_decls is not None else decls
        lines = [f"(declare-const {n} {s})" for n, s in shown.items()]
        lines += [f"(assert {a})" for a in assertions]
        if lines:
            self.solver.from_string("\n".join(lines))

    def push(self):
        """Open a solver scope."""
        self.solver.push()

    def pop(self):
        """Close the innermost solver scope."""
        self.solver.pop()

    def maximize(self, name: str):
        """Maximise the constant ``name`` (an optimiser session)."""
        self._objective = self.solver.maximize(self._consts[name])

    def check(self) -> str:
        """``sat``, ``unsat`` or ``unknown`` (with :attr:`reason`); a z3 exception (a resource
        limit) is ``unknown`` with the exception as the reason, never a verdict."""
        t0 = time.perf_counter()
        self.reason = ""
        try:
            r = self.solver.check()
        except z3.Z3Exception as e:          # resource limits and the like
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
        return UNKNOWN

    def _eval(self, name: str):
        c = self._consts.get(name)
        if c is None:
            raise KeyError(name)
        return self._model.eval(c, model_completion=True)

    def value(self, name: str) -> Fraction:
        """Exact model value of the constant ``name`` (0 when the model leaves it free)."""
        return exact(self._eval(name))

    def value_is_exact(self, name: str) -> bool:
        """Whether the model value of ``name`` is an integer or a rational (not algebraic)."""
        v = self._eval(name)
        return z3.is_int_value(v) or z3.is_rational_value(v)

    def objective_value(self):
        """``(value, strict)`` of the optimum: ``strict`` when the supremum is not attained
        (z3 reports ``v − epsilon``); ``None`` when unbounded."""
        val = self._objective.value()
        if "oo" in str(val):
            return None
        if z3.is_rational_value(val) or z3.is_int_value(val):
            return exact(val), False
        for b in (self._objective.upper(), self._objective.lower()):
            try:
                return _rational_part(b), True
            except ValueError:
                continue
        raise ValueError(f"cannot read optimum {val}")


def _rational_part(expr) -> Fraction:
    """The rational part of an optimum ``c ± k·epsilon``."""
    if z3.is_rational_value(expr) or z3.is_int_value(expr):
        return exact(expr)
    if z3.is_add(expr):
        parts = [expr.arg(i) for i in range(expr.num_args())]
        rat = [p for p in parts if z3.is_rational_value(p) or z3.is_int_value(p)]
        if len(rat) == 1:
            return exact(rat[0])
        if not rat:
            return Fraction(0)
    if z3.is_mul(expr) or z3.is_const(expr):
        return Fraction(0)
    raise ValueError(str(expr))


def solve_script(script: str, read=(), timeout_ms: int = 60_000, logic: str | None = None, context=None):
    """Decide a self-contained SMT-LIB2 script (declarations and assertions; a
    ``(check-sat)`` in it is ignored) in a fresh context: ``(status, values, reason)`` with
    ``values`` the exact model values of the constants named in ``read`` (rationals as
    ``"p/q"`` strings, only when sat; an irrational algebraic value is reported as
    unknown) and ``reason`` the solver's reason for unknown.  Pure: it can run in any
    process or on any machine (the executor's shards).  ``context``: a session's context
    (:attr:`Session.ctx`) to decide in instead (creating one costs milliseconds); a model
    then depends on what that context saw before."""
    ctx = z3.Context() if context is None else context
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
        values[name] = str(exact(v))
    return SAT, values, ""
