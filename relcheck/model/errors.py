"""One exception root for relcheck, with built-in mixins.

Every error a user can cause is a :class:`RelcheckError`; the CLI turns it into one
clear message and exit code 2.  Messages name the offending key path, the value, what
was expected and a hint.
"""
from __future__ import annotations


class RelcheckError(Exception):
    """Root of every relcheck error."""

    exit_code = 2


class DesignError(RelcheckError, ValueError):
    """A design file or design object is malformed.

    ``path`` is the key path (e.g. ``plant.maps.transmit.A``), ``value`` the offending
    value, ``expected`` what the format documents and ``hint`` how to fix it.
    """

    def __init__(self, path: str, message: str, *, value=None, expected: str | None = None,
                 hint: str | None = None, source: str | None = None):
        self.path = path
        self.value = value
        self.expected = expected
        self.hint = hint
        self.source = source
        self.message = message
        super().__init__(self.render())

    def __reduce__(self):     # picklable (it crosses from forked workers to the parent)
        return (_rebuild, (type(self), self.path, self.message, self.value, self.expected, self.hint, self.source))

    def render(self) -> str:
        """The one-line message: ``[source: ]path: message (got value); expected …. Hint: …``
        (the value cut to 120 characters)."""
        where = f"{self.source}: " if self.source else ""
        text = f"{where}{self.path}: {self.message}" if self.path else f"{where}{self.message}"
        if self.value is not None:
            shown = _shown(self.value)
            if len(shown) > 120:
                shown = shown[:117] + "..."
            text += f" (got {shown})"
        if self.expected:
            text += f"; expected {self.expected}"
        if self.hint:
            text += f". Hint: {self.hint}"
        return text


def _shown(value) -> str:
    """``repr`` of an offending value, bounded: a container is cut after a few hundred
    items, and an integer too long for ``int → str`` is described, not converted."""
    def walk(v, budget):
        budget[0] -= 1
        if budget[0] < 0:
            return "…"
        if isinstance(v, int) and not isinstance(v, bool) and v.bit_length() > 256:
            return f"<an integer of {v.bit_length()} bits>"
        if isinstance(v, (list, tuple)):
            inner = ", ".join(walk(x, budget) for x in v[:20]) + (", …" if len(v) > 20 else "")
            return f"[{inner}]" if isinstance(v, list) else f"({inner}{',' if len(v) == 1 else ''})"
        if isinstance(v, dict):
            items = list(v.items())[:20]
            return "{" + ", ".join(f"{k!r}: {walk(x, budget)}" for k, x in items) + (", …" if len(v) > 20 else "") + "}"
        try:
            r = repr(v)
        except ValueError:                  # e.g. a Fraction beyond the int → str limit
            return f"<{type(v).__name__}>"
        return r[:200]
    return walk(value, [400])


def _rebuild(cls, path, message, value, expected, hint, source):
    return cls(path, message, value=value, expected=expected, hint=hint, source=source)


class DesignFileError(DesignError, OSError):
    """The design file cannot be read (missing, not text, not TOML)."""


class UsageError(RelcheckError, ValueError):
    """A command-line usage error (bad option value, refusing to overwrite...)."""


class OutputError(RelcheckError, OSError):
    """What relcheck writes cannot be written: ``--out`` is in use by another run, or the
    file system refuses (read-only, no space, no permission, a symbolic link where a
    directory must be).  The message names the option, the path and the system's reason;
    the previous result is left as it was (docs/output.md)."""

    def __init__(self, message: str):
        super().__init__(message)

    def __str__(self):
        return self.args[0]

    def __reduce__(self):
        return (type(self), (self.args[0],))


class LimitExceeded(RelcheckError, RuntimeError):
    """A configured limit (observer state cap, memory) was exceeded."""


class InternalError(RelcheckError, AssertionError):
    """A solver model that does not replay, or another broken internal invariant.

    Never a verdict: shown loudly so that the bug is reported.
    """

    exit_code = 4
