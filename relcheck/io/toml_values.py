"""Validated reading of parsed TOML values (docs/design-format.md): tables that track
their keys (unknown keys are errors), exact numbers, vectors, matrices, boxes and names,
each error with its key path (:class:`relcheck.model.errors.DesignError`).

Used by :mod:`relcheck.io.loader`; nothing here knows the design format's sections.
"""
from __future__ import annotations

import json
import re
from fractions import Fraction

from ..model.design import NAME_PATTERN, Box, is_name
from ..model.errors import DesignError
from ..model.numbers import fmt, parse_number, toml_float

MAX_LIST = 100000
MAX_TEXT = 10000             # characters of a free-text string (title, reference, note)
MAX_DEPTH = 24               # nesting of arrays and tables (a design needs about 6)


def count_text(k: int) -> str:
    """A count for a message; huge ones as a power of ten (never a 4,300-digit int→str)."""
    k = int(k)
    if k.bit_length() < 64:
        return f"{k:,}"
    return f"about 10^{int(k.bit_length() * 0.30103)}"


def _plain(v):
    """Value as shown in an error message: exact numbers as ``0.005`` (not
    ``Fraction(1, 200)``), booleans as TOML spells them."""
    if isinstance(v, bool):
        return _Shown("true" if v else "false")
    if isinstance(v, int) and v.bit_length() >= 64:
        return _Shown(f"an integer of {v.bit_length()} bits")
    if isinstance(v, Fraction):
        return _Shown(fmt(v))
    if isinstance(v, list):
        return [_plain(x) for x in v]
    if isinstance(v, tuple):
        return tuple(_plain(x) for x in v)
    if isinstance(v, dict):
        return {k: _plain(x) for k, x in v.items()}
    return v


class _Shown(str):
    """A value rendered for an error message: a ``str`` (JSON-friendly) whose repr has
    no quotes, so the message reads ``(got [0.5, 0])``."""

    def __repr__(self):
        return str.__str__(self)


class _BadFloat:
    """A TOML float literal that has no exact finite value (``nan``, ``inf``, an
    exponent beyond the documented range).  Parsing keeps it as this marker so that
    the validator reports it with its key path instead of a bare TOML error."""

    __slots__ = ("text", "reason")

    def __init__(self, text: str, reason: str):
        self.text, self.reason = text, reason

    def __repr__(self):
        return self.text


def _parse_float(text: str):
    try:
        return toml_float(text)
    except ValueError as e:
        return _BadFloat(text, str(e))


_BARE_KEY = re.compile(r"[A-Za-z0-9_.+\-\[\]]{1,200}")


def _key(key) -> str:
    """A key as it appears in a key path: bare when it is a plain name, else quoted as a
    JSON string (control characters, quotes and line breaks escaped)."""
    key = str(key)
    return key if _BARE_KEY.fullmatch(key) else json.dumps(key)


def _one_of(names, limit: int = 12) -> str:
    names = list(names)
    shown = ", ".join(names[:limit])
    return "one of " + (shown if len(names) <= limit else f"{shown}, … ({len(names)} in all)")


def _name(v, path: str, what: str, source) -> str:
    """A user-chosen identifier (docs/design-format.md, *Names*)."""
    if not is_name(v):
        raise _derr(path, f"not a valid {what} name", value=v,
                    expected=f"a name matching {NAME_PATTERN} (a letter or digit, then up to 63 letters, "
                             "digits or _ . + -)", source=source)
    return v


def _derr(path: str, message: str, *, value=None, source=None, **kw) -> DesignError:
    return DesignError(path, message, value=_plain(value), source=source, **kw)


class _Table:
    """A TOML table being validated: tracks which keys were read, so that unknown
    keys are reported with their path."""

    def __init__(self, data, path: str, source: str):
        if not isinstance(data, dict):
            raise _derr(path, "must be a table", value=data, expected="a TOML table",
                              source=source)
        self.data, self.path, self.source, self.used = data, path, source, set()

    def sub(self, key: str) -> str:
        key = _key(key)
        return f"{self.path}.{key}" if self.path else key

    def err(self, key: str | None, msg: str, **kw) -> DesignError:
        return _derr(self.sub(key) if key else self.path, msg, source=self.source, **kw)

    def has(self, key: str) -> bool:
        return key in self.data

    def get(self, key: str, default=None, required: bool = False):
        self.used.add(key)
        if key not in self.data:
            if required:
                raise self.err(key, "missing required key", hint=f"add `{key} = ...` to [{self.path or 'top level'}]")
            return default
        return self.data[key]

    def table(self, key: str, required: bool = False) -> "_Table | None":
        v = self.get(key, None, required)
        if v is None:
            return None
        return _Table(v, self.sub(key), self.source)

    def number(self, key: str, default=None, required: bool = False) -> Fraction | None:
        v = self.get(key, default, required)
        if v is None:
            return None
        return _num(v, self.sub(key), self.source)

    def string(self, key: str, default=None, required=False, choices=None) -> str | None:
        v = self.get(key, default, required)
        if v is None:
            return None
        if not isinstance(v, str):
            raise self.err(key, "must be a string", value=v)
        if len(v) > MAX_TEXT:
            raise self.err(key, f"text too long ({len(v)} characters)", expected=f"at most {MAX_TEXT}")
        if choices is not None and v not in choices:
            raise self.err(key, "unknown value", value=v, expected="one of " + ", ".join(map(repr, choices)))
        return v

    def finish(self):
        unknown = sorted(set(self.data) - self.used)
        if unknown:
            raise self.err(unknown[0], "unknown key", value=self.data[unknown[0]],
                           hint="check the spelling against docs/design-format.md")


_MAX_INT_BITS = 665          # |n| < 2^665 ≈ 10^200: the 200-character cap of number strings


def _num(v, path, source) -> Fraction:
    if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > _MAX_INT_BITS:
        raise _derr(path, "not an exact number: integer too long", value=_Shown(f"an integer of {v.bit_length()} bits"),
                    expected="at most 200 digits", source=source)
    if isinstance(v, _BadFloat):
        raise _derr(path, f"not an exact number: {v.reason}", value=v,
                    expected="a finite integer, decimal or fraction", source=source)
    if isinstance(v, str) and not set(v) <= _NUMBER_CHARS:
        raise _derr(path, "not an exact number: text that is not a number literal (relcheck never "
                    "evaluates expressions)", value=v,
                    expected="an integer, a decimal (0.032) or a fraction string (\"1/3\")", source=source)
    try:
        return parse_number(v)
    except ValueError as e:
        why = str(e)
        if why.startswith("not a number"):
            why = why[len("not a number"):].lstrip(": ")
        why = why if why.startswith("(") else ": " + why
        raise _derr(path, f"not an exact number{' ' if why.startswith('(') else ''}{why}", value=v,
                          expected="an integer, a decimal (0.032) or a fraction string (\"1/3\")",
                          source=source) from None


_NUMBER_CHARS = set("0123456789+-./eE_ \t\n\r\f\v")


def _entries(k: int) -> str:
    return f"{k} entry" if k == 1 else f"{k} entries"


def _vector(v, path, source, n=None) -> tuple[Fraction, ...]:
    if not isinstance(v, list):
        raise _derr(path, "must be a list of numbers", value=v, source=source)
    if n is not None and len(v) != n:
        raise _derr(path, f"has length {len(v)}", value=v, expected=f"length {n}", source=source)
    if len(v) > MAX_LIST:
        raise _derr(path, "list too long", expected=f"at most {MAX_LIST} entries", source=source)
    return tuple(_num(x, f"{path}[{i}]", source) for i, x in enumerate(v))


def _vec_or_scalar(v, path, source, n=None) -> tuple[Fraction, ...]:
    """A vector, or a bare number meaning a 1-vector (only allowed when ``n`` is 1 or
    unknown)."""
    if isinstance(v, list):
        return _vector(v, path, source, n)
    if n is not None and n != 1:
        raise _derr(path, f"a single number is a 1-vector here, but vectors have {n} entries",
                    value=v, expected=f"a list of {n} numbers", source=source)
    return (_num(v, path, source),)


def _matrix(v, path, source, rows=None, cols=None) -> tuple[tuple[Fraction, ...], ...]:
    if not isinstance(v, list) or not v or not all(isinstance(r, list) for r in v):
        raise _derr(path, "must be a non-empty list of rows", value=v,
                          expected="a matrix such as [[1, 0], [0, 1]]", source=source)
    if rows is not None and len(v) != rows:
        raise _derr(path, f"has {len(v)} rows", value=v, expected=f"{rows} rows", source=source)
    width = cols if cols is not None else len(v[0])
    out = []
    for i, r in enumerate(v):
        if len(r) != width:
            raise _derr(f"{path}[{i}]", f"row has {_entries(len(r))}", value=r,
                        expected=f"{_entries(width)} (one per column)", source=source)
        out.append(_vector(r, f"{path}[{i}]", source))
    return tuple(out)


def _box(t: _Table, n: int) -> Box:
    lo = _vector(t.get("lo", required=True), t.sub("lo"), t.source, n)
    hi = _vector(t.get("hi", required=True), t.sub("hi"), t.source, n)
    for i, (a, b) in enumerate(zip(lo, hi)):
        if a > b:
            raise t.err("hi", f"hi[{i}] < lo[{i}]", value=[a, b], expected="lo ≤ hi")
    t.finish()
    return Box(lo, hi)


def _point_or_box(t: _Table, n: int):
    if t.has("point") == t.has("box"):
        raise t.err(None, "give exactly one of `point` and `box`", value=sorted(t.data))
    if t.has("point"):
        return _vector(t.get("point"), t.sub("point"), t.source, n), None
    return None, _box(t.table("box"), n)


def _depth(v) -> int:
    """Nesting depth of parsed TOML data (iterative: no recursion on hostile input)."""
    deepest, stack = 0, [(v, 1)]
    while stack:
        x, d = stack.pop()
        if isinstance(x, dict):
            x = list(x.values())
        if isinstance(x, list):
            deepest = max(deepest, d)
            if d <= MAX_DEPTH:
                stack.extend((y, d + 1) for y in x if isinstance(y, (list, dict)))
    return deepest
