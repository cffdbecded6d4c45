"""Reading untrusted input files: regular files only, with a real byte cap.

A design file or an automaton file named on the command line may be anything: a FIFO
(``open`` would block until a writer comes), ``/dev/zero`` (endless; its size is reported
as 0), a directory, a socket, a file that grows while it is read.  :func:`read_capped`
checks the type with ``os.stat`` before opening, opens with ``O_NONBLOCK`` (a FIFO
swapped in after the check cannot block), checks the opened descriptor again with
``fstat``, and reads at most ``cap + 1`` bytes whatever the file system says the size is.

:func:`load_json` parses JSON with caps on the nesting depth, the number of values and
the length of number literals (a "JSON bomb" is refused before ``json`` sees it).
"""
from __future__ import annotations

import json
import os
import re
import stat

from ..model.errors import DesignFileError

MAX_JSON_DEPTH = 64
MAX_JSON_VALUES = 20_000_000
MAX_JSON_NUMBER = 200            # characters of one number literal


def _kind(mode: int) -> str:
    for test, name in ((stat.S_ISDIR, "a directory"), (stat.S_ISFIFO, "a FIFO (named pipe)"),
                       (stat.S_ISSOCK, "a socket"), (stat.S_ISCHR, "a character device"),
                       (stat.S_ISBLK, "a block device")):
        if test(mode):
            return name
    return "not a regular file"


def read_capped(path, cap: int, what: str = "design file", missing_hint: str | None = None) -> bytes:
    """The bytes of the regular file ``path`` (at most ``cap`` of them).

    Raises :class:`DesignFileError` (exit 2) when the path does not exist, is not a
    regular file, cannot be read or holds more than ``cap`` bytes."""
    name = os.fsdecode(path)
    try:
        st = os.stat(path)
    except FileNotFoundError:
        raise DesignFileError("", f"{what} not found: {name}", hint=missing_hint) from None
    except OSError as e:
        raise DesignFileError("", f"cannot read {name}: {e.strerror}") from None
    if not stat.S_ISREG(st.st_mode):
        raise DesignFileError("", f"{name} is {_kind(st.st_mode)}, not a {what}",
                              hint="give the path of a regular file")
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0) | getattr(os, "O_NOCTTY", 0)
    try:
        fd = os.open(path, flags)
    except OSError as e:
        raise DesignFileError("", f"cannot read {name}: {e.strerror}") from None
    try:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):       # replaced between the checks
            raise DesignFileError("", f"{name} is {_kind(st.st_mode)}, not a {what}")
        chunks, total = [], 0
        while total <= cap:
            try:
                b = os.read(fd, min(1 << 20, cap + 1 - total))
            except BlockingIOError:            # cannot happen for a regular file
                raise DesignFileError("", f"cannot read {name}: it would block") from None
            if not b:
                break
            chunks.append(b)
            total += len(b)
    except OSError as e:
        raise DesignFileError("", f"cannot read {name}: {e.strerror}") from None
    finally:
        os.close(fd)
    if total > cap:
        raise DesignFileError("", f"{name} is too large for a {what} (more than {cap:,} bytes)",
                              expected=f"at most {cap:,} bytes")
    return b"".join(chunks)


_STRING = re.compile(r'"(?:[^"\\]|\\.)*"', re.S)
_LONG_NUMBER = re.compile(r"[-0-9][-+0-9.eE]{%d,}" % MAX_JSON_NUMBER)


def _json_shape(text: str, source: str):
    """Refuse a JSON text whose nesting depth, value count or number literals exceed the
    caps, before the parser allocates anything (strings are blanked first, then the
    brackets are counted with numpy: linear and fast)."""
    import numpy as np
    bare = _STRING.sub('""', text)
    m = _LONG_NUMBER.search(bare)
    if m:
        raise DesignFileError("", f"{source}: a JSON number of {len(m.group())} characters",
                              expected=f"at most {MAX_JSON_NUMBER}")
    if bare.count(",") + bare.count(":") > MAX_JSON_VALUES:
        raise DesignFileError("", f"{source}: more than {MAX_JSON_VALUES:,} JSON values")
    brackets = np.frombuffer(re.sub(r"[^\[\]{}]", "", bare).encode("ascii"), dtype=np.uint8)
    if brackets.size:
        step = np.where((brackets == ord("[")) | (brackets == ord("{")), 1, -1)
        if int(np.cumsum(step).max()) > MAX_JSON_DEPTH:
            raise DesignFileError("", f"{source}: JSON nested more than {MAX_JSON_DEPTH} levels deep")


def load_json(path, cap: int, what: str = "JSON file"):
    """Parse the JSON file ``path`` within the caps (decimals kept as strings, so that
    they stay exact: ``parse_float=str``)."""
    raw = read_capped(path, cap, what)
    name = os.fsdecode(path)
    try:
        text = raw.decode("utf-8-sig")
    except UnicodeDecodeError as e:
        raise DesignFileError("", f"{name}: not UTF-8 text (byte {e.start})") from None
    _json_shape(text, name)
    try:
        return json.loads(text, parse_float=str)
    except json.JSONDecodeError as e:
        raise DesignFileError("", f"{name}: malformed JSON: {e.msg} (line {e.lineno}, column {e.colno})") from None
    except (ValueError, RecursionError) as e:
        raise DesignFileError("", f"{name}: JSON not accepted: {type(e).__name__}") from None
