"""SMT-LIB2 text: the one representation of relcheck's queries.

Every query is built as SMT-LIB2 text and handed to a solver backend
(:mod:`relcheck.smt.z3backend`), which parses it in native code; building formulas
through a solver's Python objects costs far more than solving relcheck's small linear
queries (docs/semantics.md §2.6).  Formulas are plain strings; terms are :class:`Term`:

* a **linear** term keeps its exact rational coefficients (``c``: variable → coefficient,
  ``k``: constant), so that sums and scalings stay linear and comparisons are written in
  the normal form ``Σ a_v·v  op  b``;
* any other term (a product of terms, an ``ite``) is **rendered** text.

Sorts follow SMT-LIB's Reals_Ints theory: a term is ``Int`` when all its variables are
integer and its coefficients integral, else ``Real``; integer variables are cast with
``to_real`` and numerals written as decimals wherever they meet a Real, so the text is well
sorted for strict solvers (cvc5) too.
"""
from __future__ import annotations

from fractions import Fraction

_F = Fraction
_ZERO = Fraction(0)
_ONE = Fraction(1)
_NONE: frozenset = frozenset()


def real_literal(q) -> str:
    """An exact Real numeral: ``3.0``, ``(/ 1.0 3.0)``, ``(- 2.0)``."""
    if type(q) is not _F:
        q = _F(q)
    n, d = q.numerator, q.denominator
    if d == 1:
        return f"{n}.0" if n >= 0 else f"(- {-n}.0)"
    return f"(/ {n}.0 {d}.0)" if n >= 0 else f"(- (/ {-n}.0 {d}.0))"


def int_literal(n: int) -> str:
    """The SMT-LIB2 literal of the integer ``n`` (negative ones as ``(- n)``)."""
    return str(n) if n >= 0 else f"(- {-n})"


class Term:
    """An arithmetic term of SMT-LIB2 text (see the module docstring)."""

    __slots__ = ("c", "k", "ints", "raw", "_sort", "_txt")
    __hash__ = object.__hash__          # comparisons build formulas (strings), not booleans

    def __init__(self, c=None, k=_ZERO, ints=_NONE, raw=None, sort=None):
        self.c, self.k, self.ints, self.raw, self._sort = c, k, ints, raw, sort
        self._txt = None

    @property
    def sort(self) -> str:
        """``Int`` when every variable is integer and every coefficient integral."""
        if self._sort is None:
            c = self.c
            self._sort = "Int" if (self.ints and self.k.denominator == 1 and
                                   all(v in self.ints and a.denominator == 1 for v, a in c.items())) else "Real"
        return self._sort

    # ----------------------------------------------------------------- constructors
    @staticmethod
    def var(name: str, sort: str = "Real") -> "Term":
        """The variable ``name`` of sort ``sort`` (``Real`` or ``Int``)."""
        return Term({name: _ONE}, _ZERO, frozenset((name,)) if sort == "Int" else _NONE, None, sort)

    @staticmethod
    def const(q) -> "Term":
        """The exact rational constant ``q``."""
        return Term({}, q if type(q) is _F else _F(q))

    @staticmethod
    def rendered(text: str, sort: str = "Real") -> "Term":
        """A term given by its text (non-linear: ``ite``, ``abs``), of sort ``sort``."""
        return Term(None, None, _NONE, text, sort)

    @property
    def linear(self) -> bool:
        """Whether the term is a linear combination (not a rendered text)."""
        return self.raw is None

    def __repr__(self):
        return f"Term({self.render()!r}, {self.sort})"

    # -------------------------------------------------------------------- rendering
    def render(self, real: bool | None = None) -> str:
        """The text; ``real``: render as a Real term (casts) even if integer."""
        if self.raw is not None:
            return f"(to_real {self.raw})" if real and self.sort == "Int" else self.raw
        key = bool(real) or self.sort == "Real"
        txt = self._txt
        if txt is not None and txt[0] == key:
            return txt[1]
        out = self._render(key)
        self._txt = (key, out)
        return out

    def _render(self, real: bool) -> str:
        as_int = not real
        parts = []
        for v, a in self.c.items():
            if not a:
                continue
            t = f"(to_real {v})" if (v in self.ints and not as_int) else v
            if a == 1:
                parts.append(t)
            elif a == -1:
                parts.append(f"(- {t})")
            else:
                lit = int_literal(int(a)) if as_int else real_literal(a)
                parts.append(f"(* {lit} {t})")
        if self.k or not parts:
            parts.append(int_literal(int(self.k)) if as_int else real_literal(self.k))
        return parts[0] if len(parts) == 1 else "(+ " + " ".join(parts) + ")"

    # ------------------------------------------------------------------- arithmetic
    def _other(self, o) -> "Term":
        if type(o) is Term:
            return o
        if isinstance(o, bool) or not isinstance(o, (int, Fraction)):
            raise TypeError(f"cannot combine a term with {o!r}")
        return Term.const(o)

    def __add__(self, o):
        o = self._other(o)
        if self.raw is None and o.raw is None:
            c = dict(self.c)
            for v, a in o.c.items():
                c[v] = c[v] + a if v in c else a
            return Term(c, self.k + o.k, (self.ints | o.ints) if o.ints else self.ints)
        return _binary("+", self, o)

    def __radd__(self, o):
        if type(o) is int and o == 0:
            return self
        return self._other(o) + self

    def __neg__(self):
        return self * -1

    def __sub__(self, o):
        return self + (-self._other(o))

    def __rsub__(self, o):
        return self._other(o) - self

    def __mul__(self, o):
        if not isinstance(o, Term):
            if isinstance(o, bool) or not isinstance(o, (int, Fraction)):
                raise TypeError(f"cannot multiply a term by {o!r}")
            s = o if type(o) is _F else _F(o)
            if self.raw is None:
                if s == 1:
                    return self
                if s == -1:
                    return Term({v: -a for v, a in self.c.items()}, -self.k, self.ints)
                return Term({v: a * s for v, a in self.c.items()}, self.k * s, self.ints)
            if s == 1:
                return self
            if s == 0:
                return Term.const(0)
            return Term.rendered(f"(* {real_literal(s)} {self.render(real=True)})", "Real")
        if o.raw is None and not o.c:
            return self * o.k
        if self.raw is None and not self.c:
            return o * self.k
        return _binary("*", self, o)

    def __rmul__(self, o):
        return self * o

    def __mod__(self, o):
        if self.sort != "Int" or type(o) is not int:
            raise TypeError("mod needs an Int term and an int")
        return Term.rendered(f"(mod {self.render()} {o})", "Int")

    # ------------------------------------------------------------------ comparisons
    def _cmp(self, op: str, o) -> str:
        o = self._other(o)
        if self.raw is None and o.raw is None and not o.c and not self.c:
            return "true" if _holds(op, self.k - o.k) else "false"
        mixed = self.sort != o.sort
        return f"({op} {self.render(real=mixed)} {o.render(real=mixed)})"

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
        return not_(self._cmp("=", o))


def _binary(op: str, a: Term, b: Term) -> Term:
    mixed = a.sort != b.sort
    sort = "Int" if a.sort == b.sort == "Int" else "Real"
    return Term.rendered(f"({op} {a.render(real=mixed)} {b.render(real=mixed)})", sort)


def _holds(op: str, k: Fraction) -> bool:
    """``0 op −k``: a comparison whose variables cancelled."""
    return {"<=": 0 <= -k, "<": 0 < -k, ">=": 0 >= -k, ">": 0 > -k, "=": k == 0}[op]


def lin(coeffs, terms, const=0) -> Term:
    """``Σ c_i t_i + const`` with exact rational coefficients (zeros skipped)."""
    c_out: dict = {}
    k = const if type(const) is _F else _F(const)
    ints = _NONE
    rest = []
    for c, t in zip(coeffs, terms):
        if not c:
            continue
        c = c if type(c) is _F else _F(c)
        if type(t) is not Term:
            k += c * t
        elif t.raw is None:
            for v, a in t.c.items():
                c_out[v] = c_out[v] + a * c if v in c_out else a * c
            k += t.k * c
            if t.ints:
                ints = ints | t.ints
        else:
            rest.append(t * c)
    acc = Term(c_out, k, ints)
    for t in rest:
        acc = acc + t
    return acc


# ---------------------------------------------------------------------- formulas
def and_(*fs) -> str:
    """The SMT-LIB2 conjunction of ``fs``, simplified: ``true`` dropped, ``false`` absorbing."""
    fs = [f for f in fs if f is not True and f != "true"]
    if any(f is False or f == "false" for f in fs):
        return "false"
    return "true" if not fs else fs[0] if len(fs) == 1 else "(and " + " ".join(fs) + ")"


def or_(*fs) -> str:
    """The SMT-LIB2 disjunction of ``fs``, simplified: ``false`` dropped, ``true`` absorbing."""
    fs = [f for f in fs if f is not False and f != "false"]
    if any(f is True or f == "true" for f in fs):
        return "true"
    return "false" if not fs else fs[0] if len(fs) == 1 else "(or " + " ".join(fs) + ")"


def not_(f) -> str:
    """The SMT-LIB2 negation of ``f`` (``true``/``false`` folded)."""
    if f is True or f == "true":
        return "false"
    if f is False or f == "false":
        return "true"
    return f"(not {f})"


def ite(cond: str, a: Term, b: Term) -> Term:
    """The term ``(ite cond a b)``; mixed sorts are cast to Real."""
    mixed = a.sort != b.sort
    sort = "Int" if a.sort == b.sort == "Int" else "Real"
    return Term.rendered(f"(ite {cond} {a.render(real=mixed)} {b.render(real=mixed)})", sort)


def abs_(t: Term) -> Term:
    """The term ``|t|`` as ``(ite (>= t 0) t (- t))``."""
    return ite(t >= 0, t, -t)


def comment(text: str) -> str:
    """One SMT-LIB comment line: control characters (newlines included) become spaces, so
    that no text can start a line of its own (docs/report-schema.md, SMT-LIB files)."""
    return "; " + "".join(ch if ch.isprintable() else " " for ch in str(text))


class Script:
    """Declarations and assertions of SMT-LIB2 text, built without a solver: the unit of
    work that a query scope is fed with (:meth:`relcheck.smt.query.Query.add_script`) or
    that a shard carries to another process (:func:`relcheck.smt.z3backend.solve_script`)."""

    __slots__ = ("decls", "asserts")

    def __init__(self, decls=None, asserts=None):
        self.decls: dict[str, str] = dict(decls or {})
        self.asserts: list[str] = list(asserts or [])

    def real(self, name: str) -> Term:
        """Declare the real constant ``name`` and return it as a term."""
        self.decls[name] = "Real"
        return Term.var(name, "Real")

    def int(self, name: str) -> Term:
        """Declare the integer constant ``name`` and return it as a term."""
        self.decls[name] = "Int"
        return Term.var(name, "Int")

    def add(self, *fs):
        """Append the assertions ``fs`` (``true`` dropped)."""
        self.asserts.extend(f for f in fs if f is not True and f != "true")

    def extend(self, other: "Script"):
        """Append another script's declarations and assertions."""
        self.decls.update(other.decls)
        self.asserts.extend(other.asserts)

    def text(self, *, check: bool = True) -> str:
        """The script as SMT-LIB2 text, with ``(check-sat)`` unless ``check`` is False."""
        lines = [f"(declare-const {n} {s})" for n, s in self.decls.items()]
        lines += [f"(assert {a})" for a in self.asserts]
        if check:
            lines.append("(check-sat)")
        return "\n".join(lines) + "\n"
