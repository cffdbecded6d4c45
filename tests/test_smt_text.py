"""smt.Query's text mode (smt.Term: Python operators that write SMT-LIB2 text) against
its z3-object mode: random formulas built through the same calls in both modes must be
equivalent (z3 proves ``object ≠ text`` unsat).  Covers +, −, ·, unary −, the reflected
operators, comparisons both ways, ==, !=, mod, ite, abs, lin, to_real, Int/Real mixing,
negative literals and Python bools inside And/Or."""
from __future__ import annotations

import random
from fractions import Fraction as F

import pytest
import z3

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
    return v.sort == "Int" if q.text else z3.is_int(v)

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



def _equivalent(seed) -> bool | None:
    qo = smt.Query("o")
    qt = smt.Query("t", text=True, share=qo)
    try:
        fo = formula(qo, random.Random(seed), make(qo), 3)
    except (z3.Z3Exception, TypeError, AttributeError):
        return None                       # not a formula the object mode builds either
    ft = formula(qt, random.Random(seed), make(qt), 3)
    if ft is True or ft is False:
        ftz = z3.BoolVal(ft, qo.ctx)
    else:
        decl = "(declare-const x Real)(declare-const y Real)(declare-const i Int)(declare-const j Int)"
        ftz = z3.parse_smt2_string(decl + f"(assert {ft})", ctx=qo.ctx)[0]
    if fo is True or fo is False:
        fo = z3.BoolVal(fo, qo.ctx)
    s = z3.Solver(ctx=qo.ctx)
    s.set("timeout", 5000)
    s.add(fo != ftz)
    return s.check() == z3.unsat


@pytest.mark.parametrize("block", range(4))
def test_text_terms_mean_what_z3_objects_mean(block):
    seeds = range(block * 250, (block + 1) * 250)
    results = [_equivalent(s) for s in seeds]
    bad = [s for s, r in zip(seeds, results) if r is False]
    assert not bad, f"text and object formulas differ for seeds {bad[:5]}"
    assert sum(r is True for r in results) > 150       # most draws are formulas of both modes


def test_text_mode_reads_models_by_name_and_keeps_scopes():
    q = smt.Query("t", text=True)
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
