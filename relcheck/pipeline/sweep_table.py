"""The outputs of a sweep (:mod:`relcheck.pipeline.sweep`): a Markdown table sorted so
that the coarsest passing combination comes first, a CSV table in combination order,
sweep.json, and a plot of verdict, tightest κ, sizes and time per combination.

Everything is written by :func:`write_sweep` into one directory.
"""
from __future__ import annotations

import csv
import io
import json
import threading
from fractions import Fraction
from pathlib import Path

from .sweep import PASS, Sweep, display

SCHEMA = "relcheck.sweep/1"
RANK = {"certified": 0, "holds": 0, "unknown": 1, "violated": 2}
COLUMNS = (("verdict", "verdict"), ("tightest_kappa_c", "tightest κ (c)"), ("tightest_kappa_o", "tightest κ' (o)"),
           ("c_states", "Ŝ states"), ("o_states", "Š states"), ("observer_states", "observer"),
           ("controller_states", "controller"), ("seconds", "time (s)"))


def ranked(sweep: Sweep) -> list[dict]:
    """Passing first, then unknown, then violated; within each, the coarsest (fewest
    abstraction states Ŝ + Š) first, then in combination order."""
    def size(r):
        return (r["c_states"] or 0) + (r["o_states"] or 0) if r["c_states"] is not None else float("inf")
    return sorted(sweep.rows, key=lambda r: (RANK.get(r["verdict"], 1), size(r), r["index"]))


def coarsest(sweep: Sweep) -> dict | None:
    """The passing combination with the fewest abstraction states (None if none passes)."""
    best = ranked(sweep)[:1]
    return best[0] if best and best[0]["verdict"] == PASS[sweep.command] else None


def markdown(sweep: Sweep) -> str:
    """The table for a reader: verdict first (passing in bold), sorted by :func:`ranked`."""
    keys = sweep.keys
    n_pass = sum(r["verdict"] == PASS[sweep.command] for r in sweep.rows)
    best = coarsest(sweep)
    head = [f"# relcheck sweep: {sweep.design}", "",
            f"`relcheck {sweep.command}` on {len(sweep.rows)} combinations of "
            + ", ".join(f"`{k}`" for k in keys) + f": {PASS[sweep.command]} in {n_pass} of {len(sweep.rows)}.", ""]
    what = "is certified" if sweep.command == "certify" else "holds"
    if best:
        head += [f"**Coarsest combination that {what}:** "
                 + ", ".join(f"`{k}={best['values'][k]}`" for k in keys)
                 + f" (Ŝ {best['c_states']} states, Š {best['o_states']} states).", ""]
    else:
        head += [f"**No combination {what}.**", ""]
    cols = ["#", "verdict"] + [f"`{k}`" for k in keys] + [t for c, t in COLUMNS[1:]] + ["not holding / reason"]
    lines = ["| " + " | ".join(cols) + " |", "|" + "|".join("---" for _ in cols) + "|"]
    for r in ranked(sweep):
        v = r["verdict"]
        cells = [str(r["index"] + 1), f"**{v}**" if v == PASS[sweep.command] else v]
        cells += [r["values"][k] for k in keys]
        cells += [display(r[c]) for c, _ in COLUMNS[1:]]
        cells.append(_notes(r))
        lines.append("| " + " | ".join(c.replace("|", "\\|") for c in cells) + " |")
    ex = sweep.executor
    foot = ["", f"Executor: {ex.get('kind')}, {ex.get('workers')} worker(s)"
            + (f" at {ex['scheduler']}" if ex.get("scheduler") else "") + f"; {sweep.seconds:.1f} s in all."]
    return "\n".join(head + lines + foot) + "\n"


def _notes(r) -> str:
    if r.get("reason", "").startswith("task failed"):
        return r["reason"][:200]
    text = ", ".join(r.get("not_holding", []))
    return text[:200] + ("…" if len(text) > 200 else "")


def csv_text(sweep: Sweep) -> str:
    """One row per combination, in combination order; exact numbers as ``p/q``."""
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    fields = ["index"] + sweep.keys + [c for c, _ in COLUMNS] + ["not_holding", "reason"]
    w.writerow(fields)
    for r in sweep.rows:
        w.writerow([r["index"] + 1] + [r["values"][k] for k in sweep.keys]
                   + ["" if r[c] is None else r[c] for c, _ in COLUMNS]
                   + ["; ".join(r.get("not_holding", [])), r.get("reason", "")])
    return buf.getvalue()


def sweep_json(sweep: Sweep) -> dict:
    """sweep.json: the settings, every row and the coarsest certifying combination."""
    return {"schema": SCHEMA, "design": sweep.design, "command": sweep.command,
            "settings": [{"key": s.key, "values": list(s.texts)} for s in sweep.settings],
            "executor": sweep.executor, "seconds": round(sweep.seconds, 3),
            "coarsest": (coarsest(sweep) or {}).get("index"), "rows": sweep.rows}


def write_sweep(out: Path, sweep: Sweep) -> tuple[list[Path], str]:
    """sweep.md, sweep.csv, sweep.json and sweep.png into ``out`` (prepared by the
    caller); returns the files written and a note ("" or why the plot was skipped)."""
    out = Path(out)
    files = []
    for name, text in (("sweep.md", markdown(sweep)), ("sweep.csv", csv_text(sweep)),
                       ("sweep.json", json.dumps(sweep_json(sweep), indent=1, ensure_ascii=False) + "\n")):
        (out / name).write_text(text, encoding="utf-8")
        files.append(out / name)
    note = plot_sweep(sweep, out / "sweep.png")
    if not note:
        files.append(out / "sweep.png")
    return files, note


def _float(v):
    """For the plot's axes only (never for a verdict)."""
    try:
        return float(Fraction(v))
    except (TypeError, ValueError, ZeroDivisionError):
        return None


def preload_plot() -> threading.Thread:
    """Import the plot's matplotlib modules in a helper thread, and return it (join it
    before :func:`plot_sweep`).  For a sweep whose combinations run outside this process
    (a Dask cluster, once it is up), which meanwhile only waits: the import, most of the
    plot's time, then no longer follows the last combination.  Not beside a fork
    executor, which forks this process while the tasks run (a child would inherit the
    import's locks)."""
    def load():
        try:
            from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: F401
            from matplotlib.figure import Figure  # noqa: F401
        except Exception:        # plot_sweep imports them again and says why it cannot plot
            pass
    t = threading.Thread(target=load, name="relcheck-plot-import", daemon=True)
    t.start()
    return t


def plot_sweep(sweep: Sweep, path: Path) -> str:
    """Time, abstraction sizes and tightest κ per combination, coloured by verdict.
    Returns "" or the note why it was skipped (no matplotlib)."""
    try:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure
    except ImportError:
        return "plot skipped: matplotlib is not installed (pip install 'relcheck[plots]')"
    colour = {"certified": "tab:green", "holds": "tab:green", "violated": "tab:red", "unknown": "tab:gray"}
    rows = sweep.rows
    x = list(range(len(rows)))
    labels = [", ".join(r["values"][k] for k in sweep.keys) for r in rows]
    cs = [colour.get(r["verdict"], "tab:gray") for r in rows]
    fig = Figure(figsize=(max(6.0, 0.5 * len(rows) + 2), 8), constrained_layout=True)
    FigureCanvasAgg(fig)
    ax1, ax2, ax3 = fig.subplots(3, 1, sharex=True)
    ax1.bar(x, [r["seconds"] or 0 for r in rows], color=cs)
    ax1.set_ylabel("time (s)")
    ax1.set_title(f"relcheck sweep ({sweep.command}): {sweep.design}\ngreen: {PASS[sweep.command]}, red: violated, "
                  "grey: unknown", fontsize=9)
    ax2.bar(x, [(r["c_states"] or 0) + (r["o_states"] or 0) for r in rows], color=cs)
    ax2.set_ylabel("Ŝ + Š states")
    sizes = [(r["c_states"] or 0) + (r["o_states"] or 0) for r in rows]
    if min(sizes, default=0) > 0 and max(sizes) > 20 * min(sizes):
        ax2.set_yscale("log")
    for key, mark, name in (("tightest_kappa_c", "o", "κ (c)"), ("tightest_kappa_o", "s", "κ' (o)")):
        pts = [(i, _float(r[key])) for i, r in enumerate(rows) if _float(r[key]) is not None]
        if pts:
            ax3.plot([p[0] for p in pts], [p[1] for p in pts], mark, label=f"tightest {name}")
    ax3.set_ylabel("tightest κ")
    if ax3.get_legend_handles_labels()[0]:
        ax3.legend(fontsize=8)
    ax3.set_xticks(x)
    ax3.set_xticklabels(labels, rotation=60, ha="right", fontsize=7)
    ax3.set_xlabel(", ".join(sweep.keys))
    fig.savefig(path, dpi=110)
    return ""
