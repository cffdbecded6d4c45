"""Exact numbers (relcheck.model.numbers) and rounding with tie rules (relcheck.model.lattice).

Every datum of a design is a rational from parsing on (docs/semantics.md §1.3), and the
rounding rd of the abstractions needs a declared tie rule (§1.2).
"""
from __future__ import annotations

import tomllib
from decimal import Decimal
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from relcheck.model.design import TIE_RULES
from relcheck.model.lattice import quantize, round_int_array, round_ratio
from relcheck.io import loader
from relcheck.io.loader import load_design, parse_design
from relcheck.model.numbers import fmt, parse_number, to_json_number, toml_float


PAPER_TEXT = (Path(loader.__file__).parent.parent / "designs" / "mizoguchi-ushio-2016.toml").read_text("utf-8")


# ----------------------------------------------------------------------------- parsing
def test_toml_float_0_032_is_exactly_4_125():
    data = tomllib.loads("u = 0.032\nv = [0.005, 3.6056]", parse_float=toml_float)
    assert data["u"] == F(4, 125) and type(data["u"]) is F
    assert data["v"] == [F(1, 200), F(36056, 10000)]
    assert F(0.032) != F(4, 125)          # the binary double is not 4/125: it must never enter


def test_string_0_032_is_exactly_4_125():
    assert parse_number("0.032") == F(4, 125)
    assert parse_number(" 0.032 ") == F(4, 125)


def test_fraction_string():
    assert parse_number("1/3") == F(1, 3)
    assert parse_number("-2/6") == F(-1, 3)
    assert parse_number(" 1 / -3 ") == F(-1, 3)


def test_embedded_design_numbers_are_exact():
    d = load_design()
    assert d.plant.inputs.values == ((F(4, 125),), (F(8, 125),))
    assert d.plant.maps["delivered"].B == ((F(36056, 10000),), (F(39051, 10000),))
    assert d.abstractions["c"].eta == (F(1, 200), F(1, 200))
    assert d.relations["c"].kappa == F(1, 200) and d.relations["o"].kappa == F(1, 20)
    for value in (d.plant.maps["delivered"].A[0][0], d.relations["c"].beta):
        assert type(value) is F


def test_toml_float_and_string_spellings_agree_in_a_design():
    base = load_design().plant.inputs.values
    text = PAPER_TEXT.replace('values = [0.032, 0.064]', 'values = ["0.032", "8/125"]')
    assert text != PAPER_TEXT
    assert parse_design(text).plant.inputs.values == base


@pytest.mark.parametrize("text, value", [
    ("0", F(0)), ("-0.0", F(0)), ("+2", F(2)), ("1_000", F(1000)), (".5", F(1, 2)),
    ("1e-3", F(1, 1000)), ("-1.5e-3", F(-3, 2000)), ("1E2", F(100)), ("2.5e+1", F(25)),
    ("3.6056", F(36056, 10000)), ("12/8", F(3, 2)),
])
def test_accepted_spellings(text, value):
    assert parse_number(text) == value


def test_integers_and_fractions_pass_through():
    assert parse_number(7) == F(7) and type(parse_number(7)) is F
    assert parse_number(10 ** 40) == F(10 ** 40)
    assert parse_number(F(2, 7)) == F(2, 7)


@pytest.mark.parametrize("value", [
    "1+1", "nan", "NaN", "inf", "-inf", "1/0", "", " ", "2**3", "0x10", "1.", "e5", "1e401",
    "1/3/4", "1.5/2", "sqrt(2)", "__import__('os').system('true')", "1 000", "--1",
    True, False, None, 0.032, 0.5, float("nan"), [1], {"a": 1}, b"1",
])
def test_rejected(value):
    with pytest.raises(ValueError):
        parse_number(value)


def test_booleans_are_not_numbers_even_though_bool_is_int():
    with pytest.raises(ValueError, match="boolean"):
        parse_number(True)


def test_python_floats_are_rejected_with_a_reason():
    with pytest.raises(ValueError, match="binary floats"):
        parse_number(0.032)


@pytest.mark.parametrize("text", ["nan", "+nan", "-nan", "inf", "+inf", "-inf"])
def test_toml_float_rejects_non_finite(text):
    with pytest.raises(ValueError, match="not a finite number"):
        toml_float(text)


def test_overlong_literal_rejected():
    with pytest.raises(ValueError, match="too long"):
        parse_number("1" * 201)


@given(st.integers(-10 ** 30, 10 ** 30), st.integers(1, 10 ** 30))
def test_fraction_strings_roundtrip(p, q):
    assert parse_number(f"{p}/{q}") == F(p, q)
    assert parse_number(to_json_number(F(p, q))) == F(p, q)


@given(st.integers(-10 ** 20, 10 ** 20), st.integers(-30, 30))
def test_decimal_strings_match_decimal_module(mantissa, exponent):
    text = f"{mantissa}e{exponent}"
    assert parse_number(text) == F(Decimal(text)) == F(mantissa) * F(10) ** exponent
    assert toml_float(text) == F(Decimal(text))


@given(st.integers(0, 10 ** 12), st.integers(0, 12))
def test_plain_decimals_match_decimal_module(digits, places):
    s = str(digits).rjust(places + 1, "0")
    text = s[:len(s) - places] + ("." + s[len(s) - places:] if places else "")
    assert parse_number(text) == F(Decimal(text))
    assert parse_number("-" + text) == -F(Decimal(text))


def test_fmt_is_display_only_and_exact_when_short():
    assert fmt(F(4, 125)) == "0.032"
    assert fmt(F(-1, 200)) == "-0.005"
    assert fmt(F(3)) == "3"
    assert fmt(F(1, 3)).startswith("1/3")


# ---------------------------------------------------------------------------- rounding
# t: (half-up, half-down, half-even, half-away, half-toward-zero)
TIE_TABLE = {
    F(5, 2): (3, 2, 2, 3, 2),
    F(-5, 2): (-2, -3, -2, -3, -2),
    F(3, 2): (2, 1, 2, 2, 1),
    F(-3, 2): (-1, -2, -2, -2, -1),
    F(1, 2): (1, 0, 0, 1, 0),
    F(-1, 2): (0, -1, 0, -1, 0),
    F(101, 2): (51, 50, 50, 51, 50),
}


def test_tie_table_covers_every_rule():
    assert TIE_RULES == ("half-up", "half-down", "half-even", "half-away", "half-toward-zero")


@pytest.mark.parametrize("t", sorted(TIE_TABLE))
@pytest.mark.parametrize("rule", TIE_RULES)
def test_round_ratio_ties(t, rule):
    assert round_ratio(t, rule) == TIE_TABLE[t][TIE_RULES.index(rule)]


@pytest.mark.parametrize("t, expected", [
    (F(0), 0), (F(7, 3), 2), (F(-7, 3), -2), (F(13, 5), 3), (F(-13, 5), -3),
    (F(1, 2) - F(1, 10 ** 30), 0), (F(1, 2) + F(1, 10 ** 30), 1), (F(-1, 2) - F(1, 10 ** 30), -1),
    (F(4), 4), (F(-4), -4),
])
@pytest.mark.parametrize("rule", TIE_RULES)
def test_round_ratio_non_ties_ignore_the_rule(t, expected, rule):
    assert round_ratio(t, rule) == expected


@pytest.mark.parametrize("rule", TIE_RULES)
def test_round_int_array_ties(rule):
    ts = sorted(TIE_TABLE)
    T = np.array([t.numerator for t in ts], dtype=np.int64)       # every t has denominator 2
    got = round_int_array(T, 2, rule)
    assert list(got) == [TIE_TABLE[t][TIE_RULES.index(rule)] for t in ts]


def test_unknown_tie_rule_raises():
    with pytest.raises(ValueError, match="unknown tie rule"):
        round_ratio(F(1, 2), "half-odd")
    with pytest.raises(ValueError, match="unknown tie rule"):
        round_int_array(np.array([1]), 2, "half-odd")


@settings(max_examples=300)
@given(st.lists(st.integers(-10 ** 12, 10 ** 12), min_size=1, max_size=40),
       st.integers(1, 10 ** 6), st.sampled_from(TIE_RULES))
def test_round_int_array_agrees_with_round_ratio(values, D, rule):
    got = round_int_array(np.array(values, dtype=np.int64), D, rule)
    assert [int(x) for x in got] == [round_ratio(F(v, D), rule) for v in values]


@settings(max_examples=300)
@given(st.lists(st.integers(-10 ** 9, 10 ** 9), min_size=1, max_size=40),
       st.integers(1, 10 ** 5), st.sampled_from(TIE_RULES))
def test_round_int_array_agrees_on_exact_ties(ks, half, rule):
    D = 2 * half                                   # T / D = k + 1/2 exactly
    values = [(2 * k + 1) * half for k in ks]
    got = round_int_array(np.array(values, dtype=np.int64), D, rule)
    assert [int(x) for x in got] == [round_ratio(F(v, D), rule) for v in values]
    assert all(F(v, D).denominator == 2 for v in values)


@given(st.fractions(), st.sampled_from(TIE_RULES))
def test_round_ratio_is_a_nearest_integer(t, rule):
    k = round_ratio(t, rule)
    assert abs(t - k) <= F(1, 2)
    if abs(t - k) == F(1, 2):
        assert (t - k) in (F(1, 2), F(-1, 2))


# ---------------------------------------------------------------------------- quantize
@pytest.mark.parametrize("v, step, rule, expected", [
    (F(5, 2), F(1), "half-up", F(3)),
    (F(5, 2), F(1), "half-even", F(2)),
    (F(1, 20), F(1, 10), "half-up", F(1, 10)),       # 0.05 on the 0.1 grid: a tie
    (F(1, 20), F(1, 10), "half-down", F(0)),
    (F(-1, 4), F(1, 2), "half-even", F(0)),
    (F(-1, 4), F(1, 2), "half-away", F(-1, 2)),
    (F(-1, 4), F(1, 2), "half-toward-zero", F(0)),
    (F(1, 3), F(1, 10), "half-up", F(3, 10)),
])
def test_quantize_cases(v, step, rule, expected):
    assert quantize(v, step, rule) == expected


def test_quantize_paper_sensor():
    """y = rd_Z(2.7042 ξ1 + 2.2535 ξ2) at ξ = (0.12, 0.12) is 1 (y_c = 0.594924)."""
    out = load_design().plant.outputs["00"]
    yc = sum(c * x for c, x in zip(out.C[0], (F(12, 100), F(12, 100))))
    assert yc == F(594924, 1000000)
    assert quantize(yc, out.step, out.ties) == 1
    assert quantize(F(1, 2), out.step, out.ties) == 1     # half-up: y_c = 0.5 reads 1


@given(st.fractions(), st.fractions(min_value=F(1, 1000), max_value=F(1000)), st.sampled_from(TIE_RULES))
def test_quantize_is_a_nearest_multiple(v, step, rule):
    q = quantize(v, step, rule)
    assert (q / step).denominator == 1
    assert abs(q - v) <= step / 2
