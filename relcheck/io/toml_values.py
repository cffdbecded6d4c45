"""Validated reading of parsed TOML values (docs/design-format.md): tables that track
their keys (unknown keys are errors), exact numbers, vectors, matrices, boxes and names,
each error with its key path (:class:`relcheck.model.errors.DesignError`).

The core (tables, numbers, vectors, matrices, names) is :mod:`relcheck.io.validate`, which
also validates the JSON files relcheck reads; this module adds what is TOML's own (float
literals kept exact, nesting depth) and boxes, under the names :mod:`relcheck.io.loader`
imports.  Nothing here knows the design format's sections.
"""
from __future__ import annotations

from ..model.design import Box
from ..model.numbers import toml_float
from .validate import (MAX_LIST, MAX_TEXT, BadFloat, Shown, Table, count_text, entries, error, key_text,  # noqa: F401
                       matrix, name, number, one_of, shown, vector, vector_or_scalar)

MAX_DEPTH = 24               # nesting of arrays and tables (a design needs about 6)

# The names the loader uses (kept as they were before the core moved to validate.py).
_Table = Table
_BadFloat = BadFloat
_Shown = Shown
_plain = shown
_key = key_text
_one_of = one_of
_derr = error
_entries = entries


def _name(v, path: str, what: str, source) -> str:
    """A user-chosen identifier (docs/design-format.md, *Names*)."""
    return name(v, path, what, source)


def _num(v, path, source):
    """An exact number (:func:`relcheck.io.validate.number`)."""
    return number(v, path, source)


def _vector(v, path, source, n=None):
    """A vector of exact numbers (:func:`relcheck.io.validate.vector`)."""
    return vector(v, path, source, n)


def _vec_or_scalar(v, path, source, n=None):
    """A vector or a bare number (:func:`relcheck.io.validate.vector_or_scalar`)."""
    return vector_or_scalar(v, path, source, n)


def _matrix(v, path, source, rows=None, cols=None):
    """A matrix of exact numbers (:func:`relcheck.io.validate.matrix`)."""
    return matrix(v, path, source, rows, cols)


def _parse_float(text: str):
    """``parse_float`` hook for :func:`tomllib.loads`: an exact :class:`Fraction`, or a
    :class:`BadFloat` marker that the validator reports with its key path."""
    try:
        return toml_float(text)
    except ValueError as e:
        return BadFloat(text, str(e))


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
