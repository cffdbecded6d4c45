"""Limits (issue 7): solver timeouts give unknown, never holds; the observer's state cap
gives a clear LimitExceeded, not a hang; the loader, fuzzed, raises nothing but
RelcheckError."""
from __future__ import annotations

import dataclasses
import math
import os
import subprocess
import sys
import time
import tomllib
from functools import lru_cache
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relcheck.smt import query as smt
from relcheck.model.errors import LimitExceeded, RelcheckError
from relcheck.io.loader import _embedded_text, load_design, parse_design
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext, Options

CASES = Path(__file__).parent / "designs" / "cases"
SHIPPED = ("mizoguchi-ushio-2016", "quantized-inputs")


@lru_cache(maxsize=None)
def normal(name) -> dict:
    return {r.id: r.verdict for r in run_obligations(CheckContext(load_design(name)))}


# ============================================================== solver timeouts
def test_query_timeout_is_unknown():
    """A hard query (x³ + y³ + z³ = 33 over the integers) with a 1 ms budget."""
    q = smt.Query("hard", timeout_ms=1)
    x, y, z = q.int("x"), q.int("y"), q.int("z")
    q.add(x * x * x + y * y * y + z * z * z == 33, x > 10 ** 6)
    t0 = time.perf_counter()
    assert q.check() == smt.UNKNOWN
    assert q.reason
    assert time.perf_counter() - t0 < 10


@pytest.mark.parametrize("name", [*SHIPPED, str(CASES / "output-aligned.toml")])
def test_tiny_real_timeout_never_changes_a_verdict(name):
    """Options(timeout_s=1e-6) (1 ms per query): every obligation is either unknown (with
    the timeout as its reason) or has its normal verdict; never a holds it does not have.
    (How much finishes within 1 ms depends on the machine; that an unknown solver answer
    always becomes unknown is checked deterministically below, with a forced unknown.)"""
    res = run_obligations(CheckContext(load_design(name), Options(timeout_s=1e-6)))
    for r in res:
        assert r.verdict in ("unknown", normal(name)[r.id]), (r.id, r.verdict)
        if r.verdict == "unknown":
            assert "timeout" in r.reason or "canceled" in r.reason, r.reason
            assert r.counterexample is None


@pytest.fixture
def forced_unknown(monkeypatch):
    def check(self):
        self.reason = "timeout (forced by the test)"
        return smt.UNKNOWN
    monkeypatch.setattr(smt.Query, "check", check)


@pytest.mark.parametrize("name", ["base-2d", "box-inputs"])
def test_every_solver_unknown_becomes_unknown(forced_unknown, name):
    """Every query answers unknown: each obligation that asked the solver is unknown
    (the symbolic engine alone), with the solver's reason."""
    res = run_obligations(CheckContext(load_design(CASES / f"{name}.toml"), Options(engine="symbolic")))
    asked = [r for r in res if r.queries > 0]
    assert len(asked) >= 6
    for r in asked:
        assert r.verdict == "unknown", (r.id, r.verdict)
        assert "forced" in r.reason
        assert r.counterexample is None


@pytest.fixture(scope="module")
def paper_normal():
    return dict(normal("mizoguchi-ushio-2016"))   # module scope: computed before any patch


def test_auto_engine_falls_back_without_upgrading_unknown(paper_normal, forced_unknown):
    """With every solver answer unknown, 'auto' may still decide a step with the explicit
    engine (no solver): then its verdict is the normal one; everything that needed the
    solver is unknown."""
    res = run_obligations(CheckContext(load_design("mizoguchi-ushio-2016")))
    for r in res:
        if r.verdict != "unknown":
            assert r.queries == 0 and r.engine in ("explicit", "exact"), (r.id, r.engine)
            assert r.verdict == paper_normal[r.id], r.id
    assert sum(r.verdict == "unknown" for r in res) >= 5


# =============================================================== observer cap
def _capped(cap):
    d = load_design(CASES / "certify-small.toml")
    return dataclasses.replace(d, controller=dataclasses.replace(d.controller, observer_cap=cap))


@pytest.mark.parametrize("cap", [1, 2])
def test_observer_cap_is_a_clear_limit_error(cap):
    from relcheck.pipeline.certify import certify
    t0 = time.perf_counter()
    with pytest.raises(LimitExceeded) as ei:
        certify(_capped(cap), Options(), tightest=False)
    assert time.perf_counter() - t0 < 60
    msg = str(ei.value)
    assert "cap" in msg and "observer_cap" in msg and f"= {cap}" in msg
    assert ei.value.exit_code == 2


def test_observer_cap_from_the_cli(tmp_path):
    text = (CASES / "certify-small.toml").read_text(encoding="utf-8").replace(
        "[controller]\n", "[controller]\nobserver_cap = 2\n", 1)
    p = tmp_path / "capped.toml"
    p.write_text(text, encoding="utf-8")
    r = subprocess.run([sys.executable, "-m", "relcheck.cli", "certify", str(p), "--quiet"],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 2, r.stderr
    assert "Traceback" not in r.stderr
    [line] = r.stderr.strip().splitlines()
    assert "observer state cap exceeded" in line and "observer_cap = 2" in line


# ================================================================== loader fuzz
def toml_string(s: str) -> str:
    """A TOML basic string (json.dumps would write surrogate pairs, which TOML rejects)."""
    out = []
    for ch in s:
        if ch in '"\\':
            out.append("\\" + ch)
        elif ord(ch) < 0x20 or ord(ch) == 0x7F:
            out.append(f"\\u{ord(ch):04x}")
        else:
            out.append(ch)
    return '"' + "".join(out) + '"'


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v) if ("." in repr(v) or "e" in repr(v)) else repr(v) + ".0"
    if isinstance(v, RawNumber):
        return v.text
    if isinstance(v, str):
        return toml_string(v)
    if isinstance(v, list):
        return "[" + ", ".join(toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{toml_string(str(k))} = {toml_value(x)}" for k, x in v.items()) + " }"
    raise TypeError(type(v))


def to_toml(doc: dict) -> str:
    """A document as TOML: one ``key = value`` line per top-level key (inline tables)."""
    return "\n".join(f"{toml_string(str(k))} = {toml_value(v)}" for k, v in doc.items()) + "\n"


class RawNumber:
    """A TOML float literal kept as written (what the loader's parse_float hook sees)."""

    def __init__(self, text):
        self.text = text


KEYS = ["format", "title", "plant", "dimension", "modes", "maps", "A", "B", "c", "E", "W", "lo", "hi", "edges", "from",
        "to", "map", "inputs", "kind", "values", "outputs", "C", "step", "ties", "value", "initial", "mode", "point", "box",
        "abstractions", "eta", "out_of_domain", "grid", "relations", "abstraction", "kappa", "beta", "lambda", "norm",
        "weights", "scale", "offset", "pairs", "by_mode", "d", "controller", "dbar", "specification", "target", "safe",
        "constraints", "a", "observer_cap", "automaton", "note", "domain", "reference", "o", "00", "run"]
NUM_TEXT = st.sampled_from(["0.5", "1e-3", "-1.5e-3", "1e400", "1e-400", "3.6056", "0.0", "-0.0", "1_000.5", "nan",
                            "inf", "-inf", "1e308", "2.5E+1"]).map(RawNumber)
SCALARS = st.one_of(
    st.integers(min_value=-10 ** 30, max_value=10 ** 30), st.integers(min_value=-3, max_value=20), st.booleans(),
    NUM_TEXT, st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from(["half-up", "half-sideways", "block", "drop", "plant", "identity", "nearest", "inf", "2", "acASR",
                     "acSR", "recurrence", "finite", "box", "quantized", "constant", "1/3", "1/0", " 0.5 ", "0x10",
                     "__import__('os').system('true')", "", "00", "c", "o", "run"]),
    st.text(max_size=12))
KEY = st.one_of(st.sampled_from(KEYS), st.text(min_size=1, max_size=6))
VALUES = st.recursive(SCALARS, lambda inner: st.one_of(st.lists(inner, max_size=4),
                                                        st.dictionaries(KEY, inner, max_size=5)), max_leaves=25)


def assert_only_relcheck_errors(text: str):
    try:
        parse_design(text, source="fuzz")
    except RelcheckError as e:
        msg = str(e)
        assert msg and "\n" not in msg, repr(msg)
    except Exception as e:   # anything else escaping parse_design is a bug
        raise AssertionError(f"{type(e).__name__} escaped parse_design: {e}\n--- input ---\n{text[:2000]}") from e


# 200 examples per strategy by default; a longer run: RELCHECK_FUZZ_EXAMPLES=5000 pytest tests/test_limits.py -k fuzz
FUZZ = settings(max_examples=int(os.environ.get("RELCHECK_FUZZ_EXAMPLES", "200")), deadline=None,
                suppress_health_check=[HealthCheck.too_slow])


TABLE = st.dictionaries(KEY, VALUES, max_size=8)
DOCS = st.one_of(
    st.dictionaries(KEY, VALUES, max_size=8),
    st.fixed_dictionaries({"plant": st.dictionaries(KEY, VALUES, max_size=10),
                           "abstractions": st.dictionaries(KEY, TABLE, max_size=3),
                           "relations": st.dictionaries(st.sampled_from(["c", "o", "x"]), TABLE, max_size=3)},
                          optional={"format": SCALARS, "controller": TABLE, "title": SCALARS}))


@FUZZ
@given(DOCS)
def test_fuzz_random_documents(doc):
    assert_only_relcheck_errors(to_toml(doc))


def _shipped_doc(name):
    return tomllib.loads(_embedded_text(name), parse_float=RawNumber)


def _paths(v, prefix=()):
    yield prefix
    if isinstance(v, dict):
        for k, x in v.items():
            yield from _paths(x, prefix + (k,))
    elif isinstance(v, list):
        for i, x in enumerate(v):
            yield from _paths(x, prefix + (i,))


def _set(doc, path, op, new):
    if not path:
        return
    *head, last = path
    cur = doc
    for p in head:
        cur = cur[p]
    if op == "replace":
        cur[last] = new
    elif op == "delete":
        del cur[last]
    elif op == "add" and isinstance(cur, dict):
        cur[f"{last}_x" if isinstance(last, str) else "extra"] = new
    elif op == "add":
        cur.append(new)


@FUZZ
@given(st.sampled_from(SHIPPED), st.data())
def test_fuzz_structural_mutations_of_the_shipped_designs(name, data):
    doc = _shipped_doc(name)
    for _ in range(data.draw(st.integers(1, 3))):
        paths = [p for p in _paths(doc) if p]
        path = data.draw(st.sampled_from(paths))
        op = data.draw(st.sampled_from(["replace", "replace", "delete", "add"]))
        try:
            _set(doc, path, op, data.draw(VALUES))
        except (KeyError, IndexError, TypeError):
            pass
    assert_only_relcheck_errors(to_toml(doc))


@FUZZ
@given(st.sampled_from(SHIPPED), st.data())
def test_fuzz_text_mutations_of_the_shipped_designs(name, data):
    text = _embedded_text(name)
    for _ in range(data.draw(st.integers(1, 4))):
        i = data.draw(st.integers(0, len(text)))
        j = data.draw(st.integers(i, min(len(text), i + 40)))
        op = data.draw(st.sampled_from(["delete", "insert", "replace", "duplicate-line", "swap-digit"]))
        if op == "delete":
            text = text[:i] + text[j:]
        elif op == "insert":
            text = text[:i] + data.draw(st.text(max_size=10)) + text[i:]
        elif op == "replace":
            text = text[:i] + data.draw(st.sampled_from(["-1", "0", "1e999", "\"x\"", "[]", "{}", "true", "nan", "=",
                                                          "[[", "\x00", "1/0", "0.0000001"])) + text[j:]
        elif op == "duplicate-line":
            lines = text.splitlines(keepends=True)
            k = data.draw(st.integers(0, len(lines) - 1))
            text = "".join(lines[:k + 1] + [lines[k]] + lines[k + 1:])
        else:
            digits = [k for k, ch in enumerate(text) if ch.isdigit()]
            k = data.draw(st.sampled_from(digits))
            text = text[:k] + data.draw(st.sampled_from("0123456789")) + text[k + 1:]
    assert_only_relcheck_errors(text)


def test_fuzz_harness_round_trips_the_shipped_designs():
    """The serialiser is faithful: an unmutated shipped design re-serialised still loads
    to the same design."""
    for name in SHIPPED:
        again = parse_design(to_toml(_shipped_doc(name)), source=name)
        orig = load_design(name)
        assert again.plant == orig.plant and again.relations == orig.relations
        assert again.abstractions == orig.abstractions and again.controller == orig.controller


# ================================================================ memory budget
def _grid_design(side, modes, inputs, fan, n=2):
    """A design with ``side``ⁿ cells per mode, ``modes`` modes in a ring with ``fan``
    edges each, ``inputs`` abstract inputs (built in code: no file)."""
    from fractions import Fraction as F
    from relcheck.model.design import AffineMap, Box, Design, Edge, GridAbstraction, InitialState, InputSet, Output, Plant
    names = tuple(f"m{i}" for i in range(modes))
    A = tuple(tuple(F(1, 2) if i == j else F(0) for j in range(n)) for i in range(n))
    plant = Plant(n=n, modes=names, maps={"f": AffineMap(A=A, B=tuple((F(1),) for _ in range(n)))},
                  edges=tuple(Edge(names[i], names[(i + k) % modes], "f") for i in range(modes) for k in range(fan)),
                  inputs=InputSet.finite([(F(j, 10 * inputs),) for j in range(inputs)]),
                  outputs={m: Output.constant([0]) for m in names},
                  initial=(InitialState(names[0], point=(F(0),) * n),))
    eta = F(1, 2 * (side - 1))
    ga = GridAbstraction("c", eta=(eta,) * n, domain=Box((F(0),) * n, (F(1),) * n), inputs=plant.inputs.values,
                         initial=((names[0], (F(0),) * n),))
    return Design("memory", plant, {"c": ga}, {})


@pytest.mark.parametrize("side,modes,inputs,fan,n", [(100, 1, 1, 1, 2), (60, 4, 2, 2, 2), (40, 3, 3, 3, 2),
                                                      (20000, 2, 2, 2, 1), (12, 3, 2, 2, 3)])
def test_table_estimate_bounds_the_measured_peak(side, modes, inputs, fan, n):
    """The estimate (docs/design-format.md, *Resource budget*) is above the builder's
    tracemalloc peak (numpy's buffers are traced) and within 2× of it: the constants are
    neither unsafe nor so loose that they refuse designs that fit."""
    import gc
    import tracemalloc
    from relcheck.systems.abstraction import _build_table, table_estimate
    d = _grid_design(side, modes, inputs, fan, n)
    est = table_estimate(d, "c")
    assert est.cells == side ** n and est.transitions == side ** n * inputs * modes * fan
    gc.collect()
    tracemalloc.start()
    try:
        system, _, _ = _build_table(d, "c")
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    assert system.n_transitions <= est.transitions
    assert peak <= est.bytes <= 2 * peak + 2 ** 21, (peak, est.bytes)


def test_budget_sizes_and_the_available_memory():
    import argparse
    from relcheck.cli.budget import available_memory, budget, parse_size
    assert parse_size("512M") == 512 * 2 ** 20 and parse_size("1.5GiB") == 3 * 2 ** 29
    assert parse_size("2GB") == 2 * 10 ** 9 and parse_size("1000") == 1000 and parse_size(" 4 g ") == 4 * 2 ** 30
    for bad in ("", "0", "-1G", "lots", "1e9", "4X", "nan", "9" * 30):
        with pytest.raises(argparse.ArgumentTypeError):
            parse_size(bad)
    avail, source = available_memory()
    assert avail > 0 and source
    assert budget(12345) == (12345, "--max-memory")
    b, why = budget(None)
    assert b == avail * 3 // 4 and "available memory" in why


def test_memory_over_budget_is_refused_before_any_work(monkeypatch):
    """Nothing is built when the estimate is over the budget: the refusal names the
    numbers and the way out."""
    from relcheck.cli.budget import require
    from relcheck.systems import abstraction
    monkeypatch.setattr(abstraction, "_build_table", lambda *a: pytest.fail("a table was built"))
    d = _grid_design(1000, 4, 2, 2)
    with pytest.raises(LimitExceeded) as ei:
        require(d, ["c"], 10 * 2 ** 20, "Coarsen η.")
    msg = str(ei.value)
    assert "1,000,000 cells × 4 modes × 2 inputs × 8 edges" in msg and "10.0 MiB (--max-memory)" in msg
    assert msg.endswith("Coarsen η.") and ei.value.exit_code == 2
    require(d, ["c"], 2 ** 40, "")        # fits: no error, still nothing built
