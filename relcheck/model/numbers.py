"""Exact numbers: every datum of a design is a rational from parsing on.

The only accepted spellings are documented in docs/design-format.md: integers,
decimals (``0.032``, ``-1.5e-3``) and fractions (``1/3``).  Nothing is evaluated as
code: this is a small explicit parser, not ``eval`` or ``sympify``.
"""
from __future__ import annotations

import math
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
    """``parse_float`` hook for :func:`tomllib.loads`: TOML floats become exact (with the
    same length cap as number strings)."""
    if text.lower().lstrip("+-") in ("inf", "nan"):
        raise ValueError(f"{text} is not a finite number")
    if len(text) > _MAX_LEN:
        raise ValueError(f"number literal too long ({len(text)} characters; at most {_MAX_LEN})")
    parsed = _parse_decimal(text)
    if parsed is None:
        raise ValueError(f"bad float literal {text!r}")
    return parsed


_SHOWN_DIGITS = 120      # fmt shows p/q exactly up to about this many digits


def int_text(n: int) -> str:
    """``str(n)`` for an integer of any size (Python refuses ``int → str`` beyond 4,300
    digits; relcheck's own exact values may be longer, e.g. a long simulation)."""
    n = int(n)
    if n.bit_length() < 12000:          # < 3,613 digits: within the interpreter's limit
        return str(n)
    if n < 0:
        return "-" + int_text(-n)
    k = int(n.bit_length() * 0.30103) // 2      # split at 10^k, about half the digits
    hi, lo = divmod(n, 10 ** k)
    return int_text(hi) + int_text(lo).rjust(k, "0")


def approx_text(q, digits: int = 6) -> str:
    """``q`` to ``digits`` significant digits, for any size (no float overflow, no
    int → str limit): ``1.5e+500``, ``0.333333``."""
    q = Fraction(q)
    if q == 0:
        return "0"
    try:
        f = float(q)
        if f != 0 and math.isfinite(f) and abs(f) >= 1e-300:
            return f"{f:.{digits}g}"
    except OverflowError:
        pass
    a = abs(q)
    e = int((a.numerator.bit_length() - a.denominator.bit_length()) * 0.30103)
    scaled = a / Fraction(10) ** e
    while scaled >= 10:
        scaled, e = scaled / 10, e + 1
    while scaled < 1:
        scaled, e = scaled * 10, e - 1
    return f"{'-' if q < 0 else ''}{float(scaled):.{digits}g}e{e:+d}"


def _digits(q: Fraction) -> int:
    return int((q.numerator.bit_length() + q.denominator.bit_length()) * 0.30103) + 1


def fmt(q: Fraction | int, digits: int = 6) -> str:
    """Human rendering of an exact rational: ``0.032`` when the decimal is exact and
    short, else ``p/q (≈decimal)``; beyond about 120 digits only ``≈decimal`` with the
    size of the exact value.  Display only."""
    q = Fraction(q)
    if _digits(q) > _SHOWN_DIGITS:
        return f"≈{approx_text(q, digits)} (exact value of about {_digits(q)} digits)"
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
    return f"{q.numerator}/{q.denominator} (≈{approx_text(q, digits)})"


def to_json_number(q: Fraction) -> str:
    """Exact textual form used in JSON outputs (``"4/125"`` or ``"3"``), for any size."""
    q = Fraction(q)
    return int_text(q.numerator) if q.denominator == 1 else f"{int_text(q.numerator)}/{int_text(q.denominator)}"
