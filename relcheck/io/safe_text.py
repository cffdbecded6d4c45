"""Design-derived text made harmless where it is written (issue 14, item 3).

A design's names follow a grammar (docs/design-format.md, *Names*), but its free text —
``title``, ``reference``, a specification's ``note``, a file name — may hold anything: a
newline that starts a fake Markdown heading or a fake SMT-LIB line, ``<script>``, a run of
backticks that closes a code fence, ANSI escape sequences that repaint the terminal.  Each
sink has one escaper here; every writer of design-derived text calls the one of its sink:

=====================  ==========================================================
sink                   escaper
=====================  ==========================================================
terminal (one line)    :func:`one_line` — ANSI sequences removed, other control and
                       invisible format characters shown as ``\\xNN`` / ``\\uNNNN``
terminal (a block)     :func:`terminal` — the same, newlines and tabs kept
                       (:class:`TerminalWriter`: a stream that applies it)
SMT-LIB ``;`` comment  :func:`comment_line` — :func:`one_line`: no line break can end
                       the comment
Markdown + HTML text   :func:`md_text` — one line; ``& < >`` as entities, Markdown
                       punctuation backslash-escaped, ``|`` escaped for tables
Markdown code span     :func:`md_code` — a backtick fence longer than any run inside
Markdown code block    :func:`md_fence` — a fence longer than any run inside
=====================  ==========================================================

JSON needs none (``json.dumps`` escapes every control character); CSV cells only hold
numbers and names (the csv module quotes, and a name starts with a letter or digit, so no
cell starts with ``= + - @``).
"""
from __future__ import annotations

import re
import unicodedata

# CSI (ESC [ ... final), OSC (ESC ] ... BEL or ESC \), other two-byte ESC sequences, and
# the 8-bit CSI / OSC introducers.
_ANSI = re.compile(r"(?:\x1b\[|\x9b)[0-?]*[ -/]*[@-~]"
                   r"|(?:\x1b\]|\x9d)[^\x07\x1b\x9c]*(?:\x07|\x1b\\|\x9c)?"
                   r"|\x1b[@-Z\\-_]|\x1b")


def _visible(ch: str) -> str:
    o = ord(ch)
    return f"\\x{o:02x}" if o < 0x100 else f"\\u{o:04x}"


def _is_hidden(ch: str, keep: str) -> bool:
    """Control characters (C0, DEL, C1), line/paragraph separators and the invisible
    format characters (bidirectional overrides, zero-width joiners: category Cf)."""
    if ch in keep:
        return False
    return unicodedata.category(ch) in ("Cc", "Cf", "Zl", "Zp")


def terminal(text, keep: str = "\n\t") -> str:
    """``text`` safe to print on a terminal: ANSI escape sequences removed; other control
    and format characters (except those in ``keep``) shown as visible escapes."""
    s = _ANSI.sub("", str(text))
    if s.isascii() and s.isprintable():
        return s
    return "".join(_visible(ch) if _is_hidden(ch, keep) else ch for ch in s)


def one_line(text) -> str:
    """:func:`terminal` with line breaks and tabs escaped too: the text stays on one line."""
    return terminal(text, keep="")


def comment_line(text) -> str:
    """Text for one SMT-LIB ``;`` comment line (what :meth:`relcheck.smt.query.Query.to_smt2`
    should apply to the query name and to every comment): nothing in it can end the
    comment, so it can add no command (no ``(assert false)``, no second
    ``; expected status:`` line)."""
    return one_line(text)


# Inline constructs only: the text never starts a line (it is one line, placed after a
# label or inside a table cell), so block syntax (``#``, ``-``, ``1.``, ``>``) cannot
# trigger; ``< > &`` become entities (no raw HTML, no autolink).
_MD_SPECIAL = re.compile(r"([\\`*_\[\]|~])")


def md_text(text) -> str:
    """Inline Markdown (and HTML) text: rendered literally on one line, in a paragraph or
    a table cell.  No heading, list, link, emphasis, code span, raw HTML or table column
    can start inside it."""
    s = one_line(text)
    s = s.replace("&", "&amp;").replace("<", "&lt;").replace(">", "&gt;")
    return _MD_SPECIAL.sub(r"\\\1", s)


def _longest_run(text: str, ch: str) -> int:
    runs = re.findall(re.escape(ch) + "+", text)
    return max((len(r) for r in runs), default=0)


def md_code(text) -> str:
    """An inline code span holding ``text`` literally (one line; CommonMark: a fence of
    more backticks than the longest run inside, padded with a space when the text starts
    or ends with a backtick)."""
    s = one_line(text)
    fence = "`" * (_longest_run(s, "`") + 1)
    pad = " " if s.startswith("`") or s.endswith("`") or not s.strip() else ""
    return f"{fence}{pad}{s}{pad}{fence}"


def md_fence(body: str, info: str = "") -> str:
    """A fenced code block holding ``body`` literally: the fence is longer than any
    backtick run in the body, so no line of the body can close it."""
    s = terminal(body)
    fence = "`" * max(3, _longest_run(s, "`") + 1)
    return f"{fence}{info}\n{s}\n{fence}\n"


class TerminalWriter:
    """A text stream that passes everything through :func:`terminal` before writing to
    ``stream``: the command line wraps standard output and error in it, so that no ESC
    or other control character reaches the terminal even from a string no escaper saw."""

    def __init__(self, stream):
        self._stream = stream

    def write(self, text) -> int:
        """Write ``text`` with control characters made visible (:func:`terminal`)."""
        self._stream.write(terminal(text))
        return len(text)

    def flush(self):
        """Flush the wrapped stream."""
        self._stream.flush()

    def __getattr__(self, name):          # fileno, isatty, encoding, buffer, ...
        return getattr(self._stream, name)
