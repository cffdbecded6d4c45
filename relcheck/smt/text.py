"""SMT-LIB2 text for linear formulas, built without the solver's Python objects.

Building formulas through z3's Python API costs far more than solving the small linear
queries of the closed-loop obligations; text is cheap to build and parsed by the solver
in native code (:meth:`relcheck.smt.query.Query.add_smtlib`).  Every coefficient is an exact
rational.  A linear term is a :class:`Lin` (variable → coefficient, plus a constant).
"""
from __future__ import annotations

from fractions import Fraction


_F = Fraction


def _frac(x) -> Fraction:
    return x if type(x) is _F else _F(x)


def num(q) -> str:
    q = _frac(q)
    if q.denominator == 1:
        return str(q.numerator) if q >= 0 else f"(- {-q.numerator})"
    p = f"(/ {abs(q.numerator)} {q.denominator})"
    return p if q >= 0 else f"(- {p})"


class Lin:
    """``Σ c_v · v + k``; int variables are named in ``ints`` and cast with to_real."""

    __slots__ = ("c", "k")

    def __init__(self, c=None, k=Fraction(0)):
        self.c = c or {}
        self.k = _frac(k)

    @staticmethod
    def var(name) -> "Lin":
        return Lin({name: Fraction(1)})

    @staticmethod
    def const(k) -> "Lin":
        return Lin({}, Fraction(k))

    def __add__(self, o):
        if not isinstance(o, Lin):
            return Lin(dict(self.c), self.k + _frac(o))
        c = dict(self.c)
        for v, a in o.c.items():
            c[v] = c.get(v, 0) + a
        return Lin(c, self.k + o.k)

    def __sub__(self, o):
        return self + (o * -1 if isinstance(o, Lin) else -_frac(o))

    def __mul__(self, s):
        if s == 1:
            return Lin(dict(self.c), self.k)
        s = _frac(s)
        return Lin({v: a * s for v, a in self.c.items()}, self.k * s)

    __rmul__ = __mul__

    def render(self, ints=()) -> str:
        parts = []
        for v, a in self.c.items():
            if a == 0:
                continue
            t = f"(to_real {v})" if v in ints else v
            parts.append(t if a == 1 else f"(* {num(a)} {t})")
        return "(+ " + " ".join(parts) + ")" if len(parts) > 1 else (parts[0] if parts else "0.0")


class Text:
    """A growing list of declarations and assertions."""

    def __init__(self):
        self.decls: dict[str, str] = {}
        self.ints: set[str] = set()
        self.asserts: list[str] = []

    def real(self, name) -> Lin:
        self.decls[name] = "Real"
        return Lin.var(name)

    def int(self, name) -> Lin:
        self.decls[name] = "Int"
        self.ints.add(name)
        return Lin.var(name)

    def cmp(self, lhs: Lin, op: str, rhs) -> str:
        """``lhs op rhs`` (``rhs`` a Lin or number), normalised as ``Σ c v  op  k``."""
        d = lhs - rhs
        terms = Lin(d.c)
        return f"({op} {terms.render(self.ints)} {num(-d.k)})" if terms.c else \
            ("true" if _holds(op, d.k) else "false")

    def add(self, *fs: str):
        self.asserts.extend(f for f in fs if f != "true")

    def script(self) -> str:
        lines = [f"(declare-const {n} {s})" for n, s in self.decls.items()]
        lines += [f"(assert {a})" for a in self.asserts]
        return "\n".join(lines)


def _holds(op, k) -> bool:
    # "0 op -k" i.e. 0 op (−k) for the normalised form Σ(...) op −k with no variables
    return {"<=": 0 <= -k, "<": 0 < -k, ">=": 0 >= -k, ">": 0 > -k, "=": k == 0}[op]


def or_(*fs) -> str:
    fs = [f for f in fs if f != "false"]
    if "true" in fs:
        return "true"
    return "false" if not fs else fs[0] if len(fs) == 1 else "(or " + " ".join(fs) + ")"


def and_(*fs) -> str:
    fs = [f for f in fs if f != "true"]
    if "false" in fs:
        return "false"
    return "true" if not fs else fs[0] if len(fs) == 1 else "(and " + " ".join(fs) + ")"


def not_(f) -> str:
    return "false" if f == "true" else "true" if f == "false" else f"(not {f})"


def round_to(t: Text, kname: str, term: Lin, ties: str) -> str:
    """``k = round(term)`` with the tie rule (as :func:`relcheck.systems.relations.smt_round`)."""
    k = Lin.var(kname)
    half = Fraction(1, 2)
    inner = and_(t.cmp(k - half, "<", term), t.cmp(term, "<", k + half))
    at_low = t.cmp(term, "=", k - half)
    at_high = t.cmp(term, "=", k + half)
    if ties == "half-up":
        return or_(inner, at_low)
    if ties == "half-down":
        return or_(inner, at_high)
    if ties == "half-even":
        return or_(inner, and_(or_(at_low, at_high), f"(= (mod {kname} 2) 0)"))
    if ties == "half-away":
        return or_(inner, and_(at_low, t.cmp(term, ">", 0)), and_(at_high, t.cmp(term, "<", 0)))
    if ties == "half-toward-zero":
        return or_(inner, and_(at_low, t.cmp(term, "<", 0)), and_(at_high, t.cmp(term, ">", 0)))
    raise ValueError(ties)
