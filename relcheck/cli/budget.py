"""The memory budget of a command, checked before the work starts (issue 14, item 4).

Each command knows which transition tables it will build (:func:`tables_for`); their
sizes are estimated from cells × modes × inputs × edges
(:func:`relcheck.systems.abstraction.table_estimate`, constants measured in
docs/design-format.md, *Resource budget*) and compared with the budget: ``--max-memory``
when given, else three quarters of the memory available to this process (the smaller of
``MemAvailable`` in /proc/meminfo and the cgroup's ``memory.max − memory.current``; 4 GiB
when neither can be read).  A design over budget is refused with exit 2, the numbers and
the way out, before anything is built.
"""
from __future__ import annotations

import argparse
import os
import re

from ..model.errors import LimitExceeded
from ..systems.abstraction import TableEstimate, table_estimate, used_abstractions

FALLBACK_AVAILABLE = 4 * 2 ** 30
DEFAULT_SHARE = (3, 4)
_UNITS = {"": 1, "b": 1, "k": 2 ** 10, "kb": 10 ** 3, "kib": 2 ** 10, "m": 2 ** 20, "mb": 10 ** 6, "mib": 2 ** 20,
          "g": 2 ** 30, "gb": 10 ** 9, "gib": 2 ** 30, "t": 2 ** 40, "tb": 10 ** 12, "tib": 2 ** 40}
MAX_SIZE = 2 ** 60


def parse_size(text: str) -> int:
    """``--max-memory`` values: ``512M``, ``4G``, ``1.5GiB``, ``2000000000`` (bytes).
    K, M, G, T and KiB..TiB are powers of 1024; kB, MB, GB, TB powers of 1000."""
    m = re.fullmatch(r"\s*([0-9]+(?:\.[0-9]+)?)\s*([A-Za-z]*)\s*", text or "")
    unit = m.group(2).lower() if m else None
    if not m or unit not in _UNITS:
        raise argparse.ArgumentTypeError(f"not a size: {text!r} (examples: 512M, 4G, 1.5GiB, 2000000000)")
    from fractions import Fraction
    value = int(Fraction(m.group(1)) * _UNITS[unit])
    if not 0 < value <= MAX_SIZE:
        raise argparse.ArgumentTypeError(f"must lie between 1 byte and 1 EiB: {text!r}")
    return value


def _read(path: str) -> str | None:
    try:
        with open(path, "rb") as f:
            return f.read(4096).decode("ascii", "replace")
    except OSError:
        return None


def available_memory() -> tuple[int, str]:
    """(bytes, where the number comes from) of the memory this process may still use."""
    found = []
    info = _read("/proc/meminfo")
    if info:
        m = re.search(r"^MemAvailable:\s+([0-9]+)\s*kB", info, re.M)
        if m:
            found.append((int(m.group(1)) * 1024, "MemAvailable"))
    limit, current = _read("/sys/fs/cgroup/memory.max"), _read("/sys/fs/cgroup/memory.current")
    if limit and current and limit.strip().isdigit() and current.strip().isdigit():
        found.append((max(int(limit) - int(current), 0), "the cgroup memory limit"))
    if not found:
        try:
            found.append((os.sysconf("SC_AVPHYS_PAGES") * os.sysconf("SC_PAGE_SIZE"), "available physical pages"))
        except (ValueError, OSError, AttributeError):
            pass
    if not found:
        return FALLBACK_AVAILABLE, "a fixed fallback (the available memory could not be read)"
    return min(found)


def budget(max_memory: int | None) -> tuple[int, str]:
    """(bytes, description) of the budget: ``--max-memory`` or 3/4 of the available memory."""
    if max_memory is not None:
        return max_memory, "--max-memory"
    avail, src = available_memory()
    num, den = DEFAULT_SHARE
    return avail * num // den, f"{num}/{den} of the available memory ({size_text(avail)}, from {src}); --max-memory changes it"


def size_text(b: int) -> str:
    """A byte count for a message (``1.5 GiB``; ``about 2^N bytes`` beyond 2⁷⁰)."""
    for unit, k in (("TiB", 2 ** 40), ("GiB", 2 ** 30), ("MiB", 2 ** 20), ("KiB", 2 ** 10)):
        if b >= k:
            if b >= 2 ** 70:
                return f"about 2^{b.bit_length() - 1} bytes"
            return f"{b / k:.1f} {unit}"
    return f"{b} bytes"


def _count(k: int) -> str:
    return f"{k:,}" if k.bit_length() < 64 else f"about 10^{int(k.bit_length() * 0.30103)}"


def tables_for(command: str, design, engine: str = "auto", only=None) -> list[str]:
    """The abstractions whose transition tables ``command`` builds (and no other):
    ``show`` the used ones; ``synthesize`` the c-abstraction; ``certify`` and ``simulate``
    both; ``check`` both with the explicit engine, with ``auto`` those the explicit
    fallback may build, and with ``symbolic`` none but the c-abstraction's for
    side.uniform-input-r (which :mod:`relcheck.cli.check` skips over budget)."""
    c = design.relations["c"].abstraction
    o = design.relations["o"].abstraction if "o" in design.relations else c
    if command in ("show",):
        return list(used_abstractions(design))
    if command == "synthesize":
        return [c]
    if command in ("certify", "simulate"):
        return sorted({c, o})
    picked = set()
    selected = (lambda i: not only or i in only)
    if engine in ("auto", "explicit"):
        if selected("c.acasr.step"):
            picked.add(c)
        if selected("o.acsr.step"):
            picked.add(o)
    if selected("side.uniform-input-r"):
        picked.add(c)
    return sorted(picked)


def estimates(design, names) -> list[TableEstimate]:
    """The estimated size of the transition table of each abstraction in ``names``."""
    return [table_estimate(design, n) for n in names]


def over_budget(design, names, max_memory: int | None):
    """``None`` when the tables ``names`` fit the budget, else ``(estimates, need, budget
    bytes, budget description)``."""
    ests = estimates(design, names)
    need = sum(e.bytes for e in ests)
    have, why = budget(max_memory)
    return None if need <= have else (ests, need, have, why)


def require(design, names, max_memory: int | None, way_out: str):
    """Raise :class:`LimitExceeded` (exit 2) when the tables ``names`` do not fit."""
    got = over_budget(design, names, max_memory)
    if got is None:
        return
    ests, need, have, why = got
    parts = "; ".join(f"abstraction {e.name}: {_count(e.cells)} cells × {e.modes} modes × {e.inputs} inputs × "
                      f"{e.edges} edges ≤ {_count(e.transitions)} transitions ≈ {size_text(e.bytes)}" for e in ests)
    raise LimitExceeded(f"the transition tables need about {size_text(need)} ({parts}), more than the memory "
                        f"budget of {size_text(have)} ({why}). {way_out}")
