"""The SMT-LIB2 text terms (relcheck.smt.text.Term, built through relcheck.smt.query.Query's
Python operators) against exact arithmetic: random formulas are built twice through the
same calls, once as text and once over Python Fractions at a random point; z3 must find
the text formula true at that point exactly when the exact evaluation is.  Covers +, −,
·, unary −, the reflected operators, comparisons both ways, ==, !=, mod, ite, abs, lin,
to_real, Int/Real mixing, negative literals and Python bools inside And/Or."""
from __future__ import annotations

import random
from fractions import Fraction as F

import pytest

from relcheck.smt import query as smt


def rnum(r):
    c = r.random()
    if c < 0.3: return r.randint(-5, 5)
    if c < 0.6: return F(r.randint(-7, 7), r.randint(1, 4))
    return F(r.randint(-5, 5))

def build(q, r, vars_, depth):
    """random arithmetic term (returns (term, is_int_sort_guess))"""
    if depth == 0 or r.random() < 0.25:
        c = r.random()
        if c < 0.6: return r.choice(vars_)
        return q.const(rnum(r))
    op = r.choice(["+", "-", "*c", "c*", "neg", "radd", "rsub", "rmul", "lin", "ite", "abs", "to_real", "mod", "c-", "+c", "sum"])
    a = build(q, r, vars_, depth - 1)
    if op == "+": return a + build(q, r, vars_, depth - 1)
    if op == "-": return a - build(q, r, vars_, depth - 1)
    if op == "*c": return a * rnum(r) if not isinstance(rnum(r), bool) else a
    if op == "c*": return q.const(rnum(r)) * a
    if op == "neg": return -a
    if op == "radd": return rnum(r) + a
    if op == "rsub": return rnum(r) - a
    if op == "rmul": return rnum(r) * a
    if op == "c-": return q.const(rnum(r)) - a
    if op == "+c": return a + rnum(r)
    if op == "sum": return sum([a, build(q, r, vars_, depth - 1)])
    if op == "lin":
        ts = [build(q, r, vars_, depth - 1) for _ in range(r.randint(1, 3))]
        return q.lin([rnum(r) for _ in ts], ts, rnum(r))
    if op == "ite": return q.If(formula(q, r, vars_, depth - 1), a, build(q, r, vars_, depth - 1))
    if op == "abs": return q.abs(a)
    if op == "to_real": return q.to_real(a)
    if op == "mod":
        ints = [v for v in vars_ if is_int(q, v)]
        v = r.choice(ints)
        return v % r.choice([2, 3, 5])
    return a

def is_int(q, v):
    return isinstance(v, int) if isinstance(q, Exact) else v.sort == "Int"

def formula(q, r, vars_, depth):
    c = r.random()
    if depth <= 0 or c < 0.5:
        a = build(q, r, vars_, max(depth - 1, 0) + 1)
        op = r.choice(["<=", "<", ">=", ">", "==", "!=", "r<=", "r=="])
        b = build(q, r, vars_, 1) if r.random() < 0.6 else rnum(r)
        if op == "<=": return a <= b
        if op == "<": return a < b
        if op == ">=": return a >= b
        if op == ">": return a > b
        if op == "==": return a == b
        if op == "!=": return a != b
        if op == "r<=": return rnum(r) <= a
        if op == "r==": return rnum(r) == a
    op = r.choice(["and", "or", "not", "andb", "orb"])
    fs = [formula(q, r, vars_, depth - 1) for _ in range(r.randint(0, 3))]
    if op == "and": return q.And(*fs)
    if op == "or": return q.Or(*fs)
    if op == "not": return q.Not(formula(q, r, vars_, depth - 1))
    if op == "andb": return q.And(*fs, r.choice([True, False]))
    if op == "orb": return q.Or(*fs, r.choice([True, False]))

def make(q):
    return [q.real("x"), q.real("y"), q.int("i"), q.int("j")]


class Exact:
    """Query's formula-building interface over exact values at one point."""

    def __init__(self, point):
        self.point = point

    def real(self, name):
        return self.point[name]

    int = real

    @staticmethod
    def const(c):
        return F(c)

    @staticmethod
    def to_real(e):
        return e

    @staticmethod
    def lin(coeffs, terms, const=0):
        return sum((F(c) * t for c, t in zip(coeffs, terms)), F(const))

    @staticmethod
    def If(c, a, b):
        return a if c else b

    @staticmethod
    def abs(e):
        return abs(e)

    @staticmethod
    def And(*fs):
        return all(fs)

    @staticmethod
    def Or(*fs):
        return any(fs)

    @staticmethod
    def Not(f):
        return not f


def _agrees(seed) -> bool | None:
    r = random.Random(seed ^ 0x5EED)
    point = {"x": F(r.randint(-9, 9), r.randint(1, 3)), "y": F(r.randint(-9, 9), r.randint(1, 3)),
             "i": r.randint(-6, 6), "j": r.randint(-6, 6)}
    q = smt.Query("t")
    try:
        exact = formula(Exact(point), random.Random(seed), make(Exact(point)), 3)
    except (TypeError, ZeroDivisionError):
        return None
    text = formula(q, random.Random(seed), make(q), 3)
    x, y, i, j = (q.var(n) for n in "xyij")
    q.add(x == point["x"], y == point["y"], i == point["i"], j == point["j"])
    q.add(text if isinstance(text, str) else ("true" if text else "false"))
    got = q.check()
    return got == (smt.SAT if exact else smt.UNSAT)


@pytest.mark.parametrize("block", range(4))
def test_text_terms_mean_what_exact_arithmetic_means(block):
    seeds = range(block * 250, (block + 1) * 250)
    results = [_agrees(s) for s in seeds]
    bad = [s for s, ok in zip(seeds, results) if ok is False]
    assert not bad, f"text formulas and exact evaluation differ for seeds {bad[:5]}"
    assert sum(ok is True for ok in results) > 200       # most draws are formulas


def test_queries_read_models_by_name_and_keep_scopes():
    q = smt.Query("t")
    x, i = q.real("x"), q.int("i")
    q.add(x > F(1, 3), i == 2 * x)
    q.push()
    q.add(x < 0)
    assert q.check() == smt.UNSAT
    q.pop()
    assert q.check() == smt.SAT
    assert q.value(x) > F(1, 3) and q.value(i) == 2 * q.value(x)
    with pytest.raises(Exception):
        q.int("x")                        # one name, one sort


def test_written_script_is_what_was_decided():
    """to_smt2 holds exactly the assertions in force: a popped scope is gone, and the
    script re-solves to the same answer, with that answer as its :status."""
    q = smt.Query("t")
    x = q.real("x")
    q.add(x > 1)
    q.push()
    q.add(x < 0)
    assert q.check() == smt.UNSAT
    text = q.to_smt2()
    assert "(set-info :status unsat)" in text and smt.check_smt2(text) == smt.UNSAT
    q.pop()
    assert q.check() == smt.SAT
    text = q.to_smt2()
    assert "(< x" not in text and "(set-info :status sat)" in text and smt.check_smt2(text) == smt.SAT


def test_comment_lines_cannot_start_a_line_of_their_own():
    q = smt.Query("t\n(assert false)")
    q.comments = ["mode m\r\n(assert false)", "; expected status: sat"]
    q.add(q.real("x") > 0)
    q.check()
    text = q.to_smt2()
    assert all(line.startswith(";") or line.startswith("(") for line in text.splitlines())
    assert [line for line in text.splitlines() if line.startswith("(assert")] == ["(assert (> x 0.0))"]
