"""Exact numbers: every datum of a design is a rational from parsing on.

The only accepted spellings are documented in docs/design-format.md: integers,
decimals (``0.032``, ``-1.5e-3``) and fractions (``1/3``).  Nothing is evaluated as
code: this is a small explicit parser, not ``eval`` or ``sympify``.
"""
from __future__ import annotations

import re
from fractions import Fraction

_DECIMAL = re.compile(r"[+-]?(?:[0-9]+(?:_[0-9]+)*)?(?:\.[0-9]+(?:_[0-9]+)*)?(?:[eE][+-]?[0-9]+)?")
_INT = re.compile(r"[+-]?[0-9]+")
_MAX_LEN = 200
_MAX_EXP = 400


def _parse_decimal(text: str) -> Fraction | None:
    t = text.replace("_", "")
    if not t or not _DECIMAL.fullmatch(text) or not re.search(r"[0-9]", t.split("e")[0].split("E")[0]):
        return None
    mant, _, exp = t.lower().partition("e")
    if exp and abs(int(exp)) > _MAX_EXP:
        return None
    sign = -1 if mant.startswith("-") else 1
    mant = mant.lstrip("+-")
    whole, _, frac = mant.partition(".")
    num = int((whole or "0") + frac)
    value = Fraction(num, 10 ** len(frac)) * sign
    if exp:
        e = int(exp)
        value = value * (Fraction(10) ** e)
    return value


def parse_number(value) -> Fraction:
    """Return the exact rational a design datum denotes.

    Accepts ``int``, :class:`Fraction`, and strings ``"0.032"``, ``"1/3"``, ``"-2"``,
    ``"1e-3"``.  Raises ``ValueError`` for anything else (booleans, binary floats,
    expressions).
    """
    if isinstance(value, bool):
        raise ValueError("a boolean is not a number")
    if isinstance(value, Fraction):
        return value
    if isinstance(value, int):
        return Fraction(value)
    if isinstance(value, float):
        raise ValueError("binary floats are not accepted; write the decimal as text or in TOML")
    if isinstance(value, str):
        text = value.strip()
        if len(text) > _MAX_LEN:
            raise ValueError("number literal too long")
        if "/" in text:
            num, _, den = text.partition("/")
            num, den = num.strip(), den.strip()
            if not _INT.fullmatch(num) or not _INT.fullmatch(den):
                raise ValueError("a fraction is integer/integer, e.g. 1/3")
            d = int(den)
            if d == 0:
                raise ValueError("zero denominator")
            return Fraction(int(num), d)
        parsed = _parse_decimal(text)
        if parsed is None:
            raise ValueError("not a number: use an integer, a decimal or integer/integer")
        return parsed
    raise ValueError(f"not a number (type {type(value).__name__})")


def toml_float(text: str) -> Fraction:
    """``parse_float`` hook for :func:`tomllib.loads`: TOML floats become exact."""
    if text.lower().lstrip("+-") in ("inf", "nan"):
        raise ValueError(f"{text} is not a finite number")
    parsed = _parse_decimal(text)
    if parsed is None:
        raise ValueError(f"bad float literal {text!r}")
    return parsed


def fmt(q: Fraction | int, digits: int = 6) -> str:
    """Human rendering of an exact rational: ``0.032`` when the decimal is exact and
    short, else ``p/q (≈decimal)``.  Display only."""
    q = Fraction(q)
    if q.denominator == 1:
        return str(q.numerator)
    d = q.denominator
    twos = fives = 0
    while d % 2 == 0:
        d //= 2
        twos += 1
    while d % 5 == 0:
        d //= 5
        fives += 1
    if d == 1 and max(twos, fives) <= 12:
        places = max(twos, fives)
        s = f"{abs(q.numerator) * 10 ** places // q.denominator}".rjust(places + 1, "0")
        s = s[:-places] + "." + s[-places:]
        s = s.rstrip("0").rstrip(".")
        return ("-" if q < 0 else "") + s
    return f"{q.numerator}/{q.denominator} (≈{float(q):.{digits}g})"


def to_json_number(q: Fraction) -> str:
    """Exact textual form used in JSON outputs (``"4/125"`` or ``"3"``)."""
    q = Fraction(q)
    return str(q.numerator) if q.denominator == 1 else f"{q.numerator}/{q.denominator}"
