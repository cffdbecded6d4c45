"""The one validator core of relcheck's input files: the design (TOML,
:mod:`relcheck.io.loader` through :mod:`relcheck.io.toml_values`), the explicit Ŝ_C
automaton (:mod:`relcheck.synthesis.automaton`), the output-feedback controller
(:class:`relcheck.systems.controller.ControllerTable`) and the deployed controller
(:class:`relcheck.systems.deployed.DeployedController`), all JSON.

A :class:`Table` wraps one parsed table (TOML) or object (JSON) and tracks the keys that
were read, so that an unknown key is reported with its path; the functions below check
numbers (exact: :func:`relcheck.model.numbers.parse_number`), vectors, matrices, indices
and names.  Every error is a :class:`relcheck.model.errors.DesignError` that names the key
path (``plant.maps.f.A[1]``, ``controller.states[3].transitions[0].to``), the offending
value, what was expected and a hint.  Nothing here knows a file format's sections.

The caps on hostile files (byte size, JSON nesting depth, value count, number length) are
applied before parsing, in :mod:`relcheck.io.inputfile`; the caps here bound what a
parsed value may hold (list length, text length, integer size).
"""
from __future__ import annotations

import json
import re
from fractions import Fraction

from ..model.design import NAME_PATTERN, is_name
from ..model.errors import DesignError
from ..model.numbers import fmt, parse_number

MAX_LIST = 100000
MAX_TEXT = 10000             # characters of a free-text string (title, reference, note)
MAX_INT_BITS = 665           # |n| < 2^665 ≈ 10^200: the 200-character cap of number strings

TOML, JSON = "toml", "json"  # the two dialects: they differ only in words ("table"/"object")
_CONTAINER = {TOML: ("must be a table", "a TOML table"), JSON: ("not a JSON object", "a JSON object")}
_FLOAT_HINT = {TOML: "write the number as a TOML decimal or a string, e.g. 0.032 or \"4/125\"",
               JSON: 'write the number as a string, e.g. "0.032" or "4/125"'}


def count_text(k: int) -> str:
    """A count for a message; huge ones as a power of ten (never a 4,300-digit int→str)."""
    k = int(k)
    if k.bit_length() < 64:
        return f"{k:,}"
    return f"about 10^{int(k.bit_length() * 0.30103)}"


class Shown(str):
    """A value rendered for an error message: a ``str`` (JSON-friendly) whose repr has
    no quotes, so the message reads ``(got [0.5, 0])``."""

    def __repr__(self):
        return str.__str__(self)


def shown(v):
    """``v`` as shown in an error message: exact numbers as ``0.005`` (not
    ``Fraction(1, 200)``), booleans as TOML and JSON spell them, huge integers described."""
    if isinstance(v, bool):
        return Shown("true" if v else "false")
    if isinstance(v, int) and v.bit_length() >= 64:
        return Shown(f"an integer of {v.bit_length()} bits")
    if isinstance(v, Fraction):
        return Shown(fmt(v))
    if isinstance(v, list):
        return [shown(x) for x in v]
    if isinstance(v, tuple):
        return tuple(shown(x) for x in v)
    if isinstance(v, dict):
        return {k: shown(x) for k, x in v.items()}
    return v


class BadFloat:
    """A float literal that has no exact finite value (``nan``, ``inf``, an exponent
    beyond the documented range).  The TOML parser keeps it as this marker
    (:func:`relcheck.io.toml_values._parse_float`) so that :func:`number` reports it with
    its key path instead of a bare parse error."""

    __slots__ = ("text", "reason")

    def __init__(self, text: str, reason: str):
        self.text, self.reason = text, reason

    def __repr__(self):
        return self.text


_BARE_KEY = re.compile(r"[A-Za-z0-9_.+\-\[\]]{1,200}")


def key_text(key) -> str:
    """A key as it appears in a key path: bare when it is a plain name, else quoted as a
    JSON string (control characters, quotes and line breaks escaped)."""
    key = str(key)
    return key if _BARE_KEY.fullmatch(key) else json.dumps(key)


def one_of(names, limit: int = 12) -> str:
    """``"one of a, b, c"`` for an ``expected`` text, cut after ``limit`` names."""
    names = list(names)
    shown_names = ", ".join(names[:limit])
    return "one of " + (shown_names if len(names) <= limit else f"{shown_names}, … ({len(names)} in all)")


def error(path: str, message: str, *, value=None, source=None, **kw) -> DesignError:
    """The :class:`DesignError` at ``path`` (``value`` rendered by :func:`shown`)."""
    return DesignError(path, message, value=shown(value), source=source, **kw)


def name(v, path: str, what: str, source=None) -> str:
    """A user-chosen identifier (docs/design-format.md, *Names*)."""
    if not is_name(v):
        raise error(path, f"not a valid {what} name", value=v,
                    expected=f"a name matching {NAME_PATTERN} (a letter or digit, then up to 63 letters, "
                             "digits or _ . + -)", source=source)
    return v


def entries(k: int) -> str:
    """``"1 entry"``, ``"3 entries"``."""
    return f"{k} entry" if k == 1 else f"{k} entries"


class Table:
    """A table (TOML) or object (JSON) being validated: tracks which keys were read, so
    that :meth:`finish` reports an unknown key with its path.  ``dialect`` (``"toml"``,
    the default, or ``"json"``) chooses the words of the messages only."""

    def __init__(self, data, path: str, source=None, dialect: str = TOML):
        if not isinstance(data, dict):
            msg, expected = _CONTAINER[dialect]
            raise error(path, msg, value=data, expected=expected if dialect == TOML else None, source=source)
        self.data, self.path, self.source, self.dialect, self.used = data, path, source, dialect, set()

    def sub(self, key) -> str:
        """The key path of ``key`` in this table."""
        key = key_text(key)
        return f"{self.path}.{key}" if self.path else key

    def err(self, key: str | None, msg: str, **kw) -> DesignError:
        """An error at ``key`` of this table (at the table itself when ``key`` is None)."""
        return error(self.sub(key) if key else self.path, msg, source=self.source, **kw)

    def has(self, key: str) -> bool:
        """Whether the table has ``key`` (without marking it read)."""
        return key in self.data

    def get(self, key: str, default=None, required: bool = False):
        """The raw value of ``key`` (marked read), ``default`` when absent; a missing
        required key is an error."""
        self.used.add(key)
        if key not in self.data:
            if required:
                hint = (f"add `{key} = ...` to [{self.path or 'top level'}]" if self.dialect == TOML else
                        f"add \"{key}\" to {self.path or 'the top-level object'}")
                raise self.err(key, "missing required key", hint=hint)
            return default
        return self.data[key]

    def table(self, key: str, required: bool = False) -> "Table | None":
        """The sub-table (sub-object) at ``key``, or None when absent and not required."""
        v = self.get(key, None, required)
        if v is None:
            return None
        return Table(v, self.sub(key), self.source, self.dialect)

    def number(self, key: str, default=None, required: bool = False) -> Fraction | None:
        """The exact number at ``key`` (:func:`number`)."""
        v = self.get(key, default, required)
        if v is None:
            return None
        return number(v, self.sub(key), self.source, self.dialect)

    def integer(self, key: str, default=None, required: bool = False, lo: int | None = None,
                hi: int | None = None) -> int | None:
        """The integer at ``key``, in [lo, hi) when bounds are given (:func:`integer`)."""
        v = self.get(key, default, required)
        if v is None:
            return None
        return integer(v, self.sub(key), lo, hi, self.source)

    def string(self, key: str, default=None, required=False, choices=None) -> str | None:
        """The string at ``key`` (at most :data:`MAX_TEXT` characters; one of ``choices``
        when given)."""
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

    def list(self, key: str, default=None, required: bool = False, nonempty: bool = False,
             what: str | None = None) -> list | None:
        """The list at ``key`` (:func:`array`)."""
        v = self.get(key, default, required)
        if v is None:
            return None
        return array(v, self.sub(key), self.source, nonempty=nonempty, what=what)

    def tables(self, key: str, default=None, required: bool = False, what: str | None = None) -> list["Table"]:
        """The list of tables (objects) at ``key``, each as a :class:`Table`."""
        v = self.list(key, default, required, what=what)
        if v is None:
            return []
        return [Table(x, f"{self.sub(key)}[{i}]", self.source, self.dialect) for i, x in enumerate(v)]

    def refuse_unknown(self, known) -> None:
        """Refuse, before anything else is read, a key that is not in ``known``."""
        unknown = sorted(set(self.data) - set(known))
        if unknown:
            raise self.err(unknown[0], "unknown key", expected="one of " + ", ".join(sorted(known)))

    def finish(self):
        """Refuse a key that was never read (an unknown key, or a misspelt one)."""
        unknown = sorted(set(self.data) - self.used)
        if unknown:
            raise self.err(unknown[0], "unknown key", value=self.data[unknown[0]],
                           hint="check the spelling against docs/design-format.md")


_NUMBER_CHARS = set("0123456789+-./eE_ \t\n\r\f\v")


def number(v, path, source=None, dialect: str = TOML) -> Fraction:
    """The exact rational ``v`` denotes (docs/design-format.md, *Numbers*: an integer, a
    decimal or a fraction string; docs/semantics.md §1.3).  Binary floats, booleans,
    expressions, non-finite values and integers over 200 digits are errors."""
    if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > MAX_INT_BITS:
        raise error(path, "not an exact number: integer too long", value=Shown(f"an integer of {v.bit_length()} bits"),
                    expected="at most 200 digits", source=source)
    if isinstance(v, BadFloat):
        raise error(path, f"not an exact number: {v.reason}", value=v,
                    expected="a finite integer, decimal or fraction", source=source)
    if isinstance(v, float):
        raise error(path, "not an exact number: binary floats are not accepted", value=v,
                    hint=_FLOAT_HINT[dialect], source=source)
    if isinstance(v, str) and not set(v) <= _NUMBER_CHARS:
        raise error(path, "not an exact number: text that is not a number literal (relcheck never "
                    "evaluates expressions)", value=v,
                    expected="an integer, a decimal (0.032) or a fraction string (\"1/3\")", source=source)
    try:
        return parse_number(v)
    except ValueError as e:
        why = str(e)
        if why.startswith("not a number"):
            why = why[len("not a number"):].lstrip(": ")
        why = why if why.startswith("(") else ": " + why
        raise error(path, f"not an exact number{' ' if why.startswith('(') else ''}{why}", value=v,
                    expected="an integer, a decimal (0.032) or a fraction string (\"1/3\")",
                    source=source) from None


def integer(v, path, lo: int | None = None, hi: int | None = None, source=None, *, what: str | None = None) -> int:
    """An integer (not a boolean, not 2.0) in [lo, hi) when the bounds are given.  Out of
    range, the message is "index out of range", or "not WHAT" when ``what`` names it
    (``"a state id"``)."""
    if isinstance(v, bool) or not isinstance(v, int):
        raise error(path, "must be an integer", value=v, source=source)
    if (lo is not None and v < lo) or (hi is not None and v >= hi):
        rng = (f"an integer in [{lo}, {hi})" if lo is not None and hi is not None else
               f"an integer ≥ {lo}" if lo is not None else f"an integer < {hi}")
        raise error(path, "index out of range" if what is None else f"not {what}", value=v, expected=rng,
                    source=source)
    return v


def index(v, path, n: int, source=None, *, what: str | None = None) -> int:
    """An index into a list of ``n`` entries: an integer in [0, n)."""
    return integer(v, path, 0, n, source, what=what)


def array(v, path, source=None, *, nonempty: bool = False, what: str | None = None) -> list:
    """A list (JSON array) of at most :data:`MAX_LIST` entries, non-empty when asked.
    ``what`` describes the list in the message ("must be WHAT")."""
    if not isinstance(v, list) or (nonempty and not v):
        raise error(path, f"must be {what or ('a non-empty list' if nonempty else 'a list')}", value=v, source=source)
    if len(v) > MAX_LIST:
        raise error(path, "list too long", expected=f"at most {MAX_LIST} entries", source=source)
    return v


def vector(v, path, source=None, n=None, dialect: str = TOML, *, nonempty: bool = False) -> tuple[Fraction, ...]:
    """A list of exact numbers (of length ``n`` when given; non-empty when asked)."""
    if not isinstance(v, list):
        raise error(path, "must be a list of numbers", value=v, source=source)
    if n is not None and len(v) != n:
        raise error(path, f"has length {len(v)}", value=v, expected=f"length {n}", source=source)
    if nonempty and not v:
        raise error(path, "must be a non-empty list of numbers", value=v, source=source)
    if len(v) > MAX_LIST:
        raise error(path, "list too long", expected=f"at most {MAX_LIST} entries", source=source)
    return tuple(number(x, f"{path}[{i}]", source, dialect) for i, x in enumerate(v))


def vector_or_scalar(v, path, source=None, n=None, dialect: str = TOML) -> tuple[Fraction, ...]:
    """A vector, or a bare number meaning a 1-vector (only allowed when ``n`` is 1 or
    unknown)."""
    if isinstance(v, list):
        return vector(v, path, source, n, dialect)
    if isinstance(v, dict):
        raise error(path, "must be a list of numbers", value=v, source=source,
                    expected=f"a list of {n} numbers" if n is not None else None)
    if n is not None and n != 1:
        raise error(path, f"a single number is a 1-vector here, but vectors have {n} entries",
                    value=v, expected=f"a list of {n} numbers", source=source)
    return (number(v, path, source, dialect),)


def matrix(v, path, source=None, rows=None, cols=None) -> tuple[tuple[Fraction, ...], ...]:
    """A non-empty list of equally long rows of exact numbers (``rows`` × ``cols`` when
    given)."""
    if not isinstance(v, list) or not v or not all(isinstance(r, list) for r in v):
        raise error(path, "must be a non-empty list of rows", value=v,
                    expected="a matrix such as [[1, 0], [0, 1]]", source=source)
    if rows is not None and len(v) != rows:
        raise error(path, f"has {len(v)} rows", value=v, expected=f"{rows} rows", source=source)
    width = cols if cols is not None else len(v[0])
    out = []
    for i, r in enumerate(v):
        if len(r) != width:
            raise error(f"{path}[{i}]", f"row has {entries(len(r))}", value=r,
                        expected=f"{entries(width)} (one per column)", source=source)
        out.append(vector(r, f"{path}[{i}]", source))
    return tuple(out)


def json_header(t: Table, kind: str, what: str, expected_kind: str | None = None, default: bool = False) -> None:
    """Check the ``kind`` and ``format`` keys every relcheck JSON file carries: ``kind``
    must be ``kind`` (the file is ``what``) and ``format`` must be 1.  With ``default`` a
    missing key means the expected value (the hand-written Ŝ_C automaton)."""
    k = t.get("kind", kind if default else None, required=not default)
    if k != kind:
        raise t.err("kind", f"not {what}", value=k, expected=expected_kind or json.dumps(kind))
    f = t.get("format", 1 if default else None, required=not default)
    if isinstance(f, bool) or f != 1:
        raise t.err("format", "unsupported format version", value=f, expected="1")
