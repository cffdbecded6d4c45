"""Reports: the terminal table, SMT-LIB2 files, report.json and report.md."""
from __future__ import annotations

import os
import re
from pathlib import Path

from .numbers import fmt


def results_table(results) -> str:
    rows = [("obligation", "verdict", "queries", "time", "note")]
    for r in results:
        note = r.counterexample.summary if r.counterexample else (r.reason or r.route)
        if len(note) > 90:
            note = note[:87] + "..."
        rows.append((r.id, r.verdict, str(r.queries), f"{r.seconds * 1000:.0f} ms", note))
    w = [max(len(row[i]) for row in rows) for i in range(4)]
    out = []
    for n, row in enumerate(rows):
        out.append("  ".join(c.ljust(w[i]) for i, c in enumerate(row[:4])) + "  " + row[4])
        if n == 0:
            out.append("  ".join("-" * x for x in w) + "  " + "-" * 4)
    return "\n".join(out)


def _safe(name: str) -> str:
    return re.sub(r"[^A-Za-z0-9_.-]+", "_", name)


def write_smt2(directory, results) -> list[str]:
    """Write every kept query of ``results`` as ``DIR/<obligation>/<n>.smt2``."""
    d = Path(directory)
    d.mkdir(parents=True, exist_ok=True)
    written = []
    for r in results:
        if not r.smt2:
            continue
        sub = d / _safe(r.id)
        sub.mkdir(exist_ok=True)
        for i, text in enumerate(r.smt2):
            p = sub / f"{i:04d}.smt2"
            p.write_text(text, encoding="utf-8")
            written.append(str(p))
    return written


def parameters_text(params: dict) -> str:
    lines = ["", "parameters:"]
    for role, p in params.items():
        lines.append(f"  {role}: claimed κ = {p['claimed_kappa']}, tightest κ = {p['tightest_kappa_text']}"
                     f" (β = {p['beta']}); smallest β that can hold: {p['smallest_beta_text']}")
    return "\n".join(lines)


def atomic_write(path, text: str):
    """Write ``text`` to ``path`` atomically (temp file + rename)."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.tmp{os.getpid()}")
    tmp.write_text(text, encoding="utf-8")
    os.replace(tmp, path)
