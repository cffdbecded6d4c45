"""Side by side with SCOTS v0.2 in one bench run (issue 13, item 4): ``python -m bench
--scots [DIR]`` (or the group ``scots`` of a full run).

SCOTS' DCDC example is built from DIR (``DIR/build.sh OUTDIR`` prints the binary; a C++11
compiler is needed) and run from a scratch directory, several times, interleaved with one
fresh relcheck worker (:func:`relcheck_side`) that builds the c-abstraction of the same
plant and lattice spacing and solves the same safety game (the lattice points of the
domain box).  Recorded under ``scots`` in results.json: both tools' figures, the ratios
relcheck/SCOTS, the load average around each side, or — without SCOTS (no DIR, no
compiler, a failed build) — why the comparison was skipped (relcheck's side still runs).
bench/SCOTS.md says what the comparison means.

What is timed (all wall clock, medians):

* SCOTS: its own "Elapsed time" lines — ``compute_gb`` (the growth-bound abstraction,
  which also fills SCOTS' predecessor arrays, and prints one "out of domain" line per
  blocked pair) and ``solve_invariance_game`` (the safe-set test per cell, the fixed
  point and the winning domain with its valid inputs).  Its peak memory is the ru_maxrss
  of the SCOTS process, the whole process (``os.wait4`` in a small launcher: a child
  forked from the bench itself would count the bench's resident pages too).
* relcheck: ``build_abstraction`` + ``.system`` (the transition table); the predecessor
  lists (``Game``), which SCOTS builds inside its abstraction; ``synthesize_spec`` on the
  built system with the predecessor lists built (the like-for-like game) and cold (on a
  fresh copy of the table, Game included), split into the region masks and
  ``safety``.  Memory: the tracemalloc peak of one untimed build, and the worker's
  resident-set growth during its first build (ru_maxrss minus the resident size before).
"""
from __future__ import annotations

import gc
import os
import re
import shutil
import statistics
import subprocess
import tempfile
import time
from pathlib import Path

from .machine import ROOT, load

BENCH = Path(__file__).resolve().parent
DRAFT = BENCH / "dcdc_scots.toml"       # the draft of the design; the embedded one once shipped
EMBEDDED = "dcdc-boost"
SCOTS_REL = Path("..") / "shared" / "anchors" / "scots-v0.2"


# ------------------------------------------------------------------------ locating
def default_scots_dir() -> Path | None:
    """``../shared/anchors/scots-v0.2`` next to the repository (the repository of a git
    worktree is its main checkout), if it exists."""
    roots = [ROOT]
    try:
        common = subprocess.run(["git", "rev-parse", "--git-common-dir"], cwd=ROOT, capture_output=True,
                                text=True, timeout=20).stdout.strip()
        if common:
            roots.append((ROOT / common).resolve().parent)
    except (OSError, subprocess.SubprocessError):
        pass
    for r in roots:
        d = (r / SCOTS_REL).resolve()
        if d.is_dir():
            return d
    return None


def default_design() -> str:
    """The embedded design ``dcdc-boost`` once it is shipped, else the draft in bench/."""
    from relcheck.io.loader import EMBEDDED as SHIPPED
    return EMBEDDED if EMBEDDED in SHIPPED else str(DRAFT)


def find_compiler() -> str | None:
    """The C++ compiler build.sh will use ($CXX, else g++, else clang++)."""
    cxx = os.environ.get("CXX")
    if cxx:
        return shutil.which(cxx)
    return shutil.which("g++") or shutil.which("clang++")


# --------------------------------------------------------------------- SCOTS' side
def build_scots(scots_dir: Path | None, out: Path) -> tuple[Path | None, str]:
    """Build SCOTS' DCDC example into ``out``: (binary, "") or (None, why not)."""
    if scots_dir is None:
        return None, f"no SCOTS sources (pass --scots DIR; the default {SCOTS_REL} next to the repository does not exist)"
    if not Path(scots_dir).is_dir():
        return None, f"{scots_dir} does not exist"
    script = Path(scots_dir) / "build.sh"
    if not script.is_file():
        return None, f"{scots_dir} has no build.sh"
    if find_compiler() is None:
        return None, "no C++11 compiler (g++ or clang++; or set CXX)"
    try:
        p = subprocess.run(["bash", str(script), str(out)], capture_output=True, text=True, timeout=600)
    except (OSError, subprocess.SubprocessError) as e:
        return None, f"build.sh could not run: {e}"
    if p.returncode != 0:
        tail = (p.stderr or p.stdout).strip().splitlines()[-3:]
        return None, f"build.sh failed (exit {p.returncode}): " + " | ".join(tail)
    lines = p.stdout.strip().splitlines()
    binary = Path(lines[-1]) if lines else None
    if binary is None or not binary.is_file():
        return None, f"build.sh printed no binary (stdout: {p.stdout.strip()[-200:]!r})"
    return binary, ""


_NUM = r"([-+0-9.eE]+)"


def parse_scots_output(text: str) -> dict:
    """The figures SCOTS' dcdc binary prints: the state grid, the abstraction's and the
    game's "Elapsed time", the transitions, the winning domain, the "out of domain" lines
    (one per blocked cell–input pair) and the memory it reports (ru_maxrss / transitions,
    KiB).  ``ValueError`` naming what is missing when the text is not SCOTS' output."""
    def grab(pattern, chunk, what, conv=float):
        m = re.search(pattern, chunk)
        if not m:
            raise ValueError(f"SCOTS' output has no {what}")
        return [conv(x) for x in m.group(1).split()]

    grids = text.split("Uniform grid details:", 1)[-1]
    first_grid = grids.split("Computing the transition function", 1)[0]
    if "Computing the transition function" not in text or "Synthesis:" not in text:
        raise ValueError("SCOTS' output lacks the abstraction or the synthesis section")
    abstraction, synthesis = text.split("Computing the transition function", 1)[1].split("Synthesis:", 1)
    per_axis = grab(r"Number of grid points in each dimension:\s*([0-9 ]+)\n", first_grid, "grid shape", int)
    out = {
        "grid": {"shape": per_axis,
                 "cells": grab(r"Number of grid points:\s*([0-9]+)", first_grid, "number of grid points", int)[0],
                 "eta": grab(r"Distance of grid points \(eta\):\s*([-+0-9.eE ]+)\n", first_grid, "grid spacing"),
                 "lower_left": grab(r"Lower-left grid point:\s*([-+0-9.eE ]+)\n", first_grid, "lower-left point"),
                 "upper_right": grab(r"Upper-right grid point:\s*([-+0-9.eE ]+)\n", first_grid, "upper-right point")},
        "abstraction_s": grab(r"Elapsed time is\s*" + _NUM + r"\s*seconds", abstraction, "abstraction time")[0],
        "transitions": grab(r"Number of transitions:\s*([0-9]+)", abstraction, "number of transitions", int)[0],
        "synthesis_s": grab(r"Elapsed time is\s*" + _NUM + r"\s*seconds", synthesis, "synthesis time")[0],
        "winning": grab(r"Winning domain size:\s*([0-9]+)", synthesis, "winning-domain size", int)[0],
        "out_of_domain_lines": text.count("out of domain"),
    }
    m = re.search(r"Memory per transition:\s*" + _NUM, abstraction)
    if m:
        out["reported_maxrss_kib"] = round(float(m.group(1)) * out["transitions"])
    return out


# A process's ru_maxrss counts the resident pages it had before exec, so a child forked
# from the bench (70 MiB or more) would report at least that.  SCOTS is therefore started by
# this small launcher (a bare interpreter, about 10 MiB): it spawns the binary in the scratch
# directory, waits for it with os.wait4 and prints its rusage.
_LAUNCHER = r"""
import json, math, os, signal, sys, time
binary, scratch, cap = sys.argv[1], sys.argv[2], float(sys.argv[3])
os.chdir(scratch)
fd = os.open("stdout.txt", os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o644)
t0 = time.perf_counter()
pid = os.posix_spawn(binary, [binary], os.environ, file_actions=[(os.POSIX_SPAWN_DUP2, fd, 1)])
signal.signal(signal.SIGALRM, lambda *a: os.kill(pid, signal.SIGKILL))
signal.alarm(max(1, math.ceil(cap)))
_, status, ru = os.wait4(pid, 0)
signal.alarm(0)
print(json.dumps({"wall_s": time.perf_counter() - t0, "exit_code": os.waitstatus_to_exitcode(status),
                  "maxrss_kib": ru.ru_maxrss, "cpu_s": ru.ru_utime + ru.ru_stime,
                  "launcher_maxrss_kib": __import__("resource").getrusage(0).ru_maxrss}))
"""


def run_scots(binary: Path, cap: float) -> dict:
    """One run of the binary in a scratch directory (it writes controller.scs there),
    stdout to a file, its own rusage from the launcher (ru_maxrss in KiB)."""
    import json
    import sys
    scratch = Path(tempfile.mkdtemp(prefix="relcheck-bench-scots-"))
    try:
        load_before = load()
        try:
            p = subprocess.run([sys.executable, "-I", "-S", "-c", _LAUNCHER, str(binary), str(scratch), str(cap)],
                               capture_output=True, text=True, timeout=cap + 60)
            ru = json.loads(p.stdout.strip().splitlines()[-1])
        except (OSError, subprocess.SubprocessError, ValueError, IndexError) as e:
            return {"status": "error", "error": f"the launcher failed: {e}"}
        if ru["exit_code"] < 0:
            timed_out = ru["wall_s"] >= cap
            return {"status": "timeout" if timed_out else "error", "lower_bound_s": cap,
                    "error": f"killed by signal {-ru['exit_code']}"}
        try:
            out = parse_scots_output((scratch / "stdout.txt").read_text(errors="replace"))
        except (OSError, ValueError) as e:           # not SCOTS' output: say so
            return {"status": "error", "error": str(e), "exit_code": ru["exit_code"]}
        out.update({"status": "ok", "exit_code": ru["exit_code"],   # dcdc.cc's main returns 1
                    "wall_s": ru["wall_s"], "cpu_s": ru["cpu_s"], "peak_rss_mib": ru["maxrss_kib"] / 1024,
                    "launcher_peak_rss_mib": ru["launcher_maxrss_kib"] / 1024,
                    "controller_written": (scratch / "controller.scs").is_file(),
                    "load_before": load_before, "load_after": load()})
        return out
    finally:
        shutil.rmtree(scratch, ignore_errors=True)


def scots_summary(runs_: list[dict]) -> dict:
    ok = [r for r in runs_ if r.get("status") == "ok"]
    if not ok:
        return {"status": runs_[-1].get("status", "error") if runs_ else "error",
                "error": runs_[-1].get("error") if runs_ else "not run", "runs": runs_}
    med = lambda k: statistics.median(r[k] for r in ok)  # noqa: E731
    first = ok[0]
    same = all((r["transitions"], r["winning"], r["grid"]["shape"]) ==
               (first["transitions"], first["winning"], first["grid"]["shape"]) for r in ok)
    return {"status": "ok", "n": len(ok), "grid": first["grid"], "transitions": first["transitions"],
            "winning": first["winning"], "blocked_pairs": first["out_of_domain_lines"],
            "abstraction_s": med("abstraction_s"), "synthesis_s": med("synthesis_s"),
            "peak_rss_mib": med("peak_rss_mib"), "wall_s": med("wall_s"),
            "abstraction_runs_s": [r["abstraction_s"] for r in ok], "synthesis_runs_s": [r["synthesis_s"] for r in ok],
            "same_answers": same, "runs": runs_}


# ------------------------------------------------------------------ relcheck's side
def _plain_safety(design):
    """Safety of the c-abstraction's domain box (its lattice points): the game SCOTS
    solves (SCOTS: the cells wholly inside the box), independent of the design's own
    specification (the shipped design may ask for the plant-level guarantee)."""
    from relcheck.model.design import LinearConstraint, Region, Specification
    box = design.abstractions["c"].domain
    n = len(box.lo)
    cons = tuple(LinearConstraint(tuple(int(i == j) for j in range(n)), lo, hi)
                 for i, (lo, hi) in enumerate(zip(box.lo, box.hi)))
    return Specification("safety", safe=Region(cons), note="bench: safety of the domain box")


def relcheck_side(emit, design, repeat=5, budget=20.0):
    """Worker task: relcheck's abstraction and safety game on ``design`` (a path or an
    embedded name), in this fresh process."""
    from relcheck.io.loader import load_design
    from relcheck.synthesis.fixpoints import Game, safety, synthesize_spec
    from relcheck.systems.abstraction import GridSystem, build_abstraction
    from relcheck.systems.finite import FiniteSystem
    from relcheck.systems.spec import spec_masks
    from .measure import peak_rss_mb, rss_mb, runs, summary, traced_peak_mb
    d = load_design(design)
    spec = _plain_safety(d)

    def built():
        g = build_abstraction(d, "c")
        g.system, g.blocked_pairs          # the table, materialised
        return g
    base = rss_mb()
    walls, cpus, g = [], [], None
    for i in range(max(1, repeat)):        # each build with the previous one freed
        g = None
        gc.collect()
        c0, t0 = time.process_time(), time.perf_counter()
        g = built()
        walls.append(time.perf_counter() - t0)
        cpus.append(time.process_time() - c0)
        if i == 0:                         # the first build in this fresh process
            rss_growth, first_peak = peak_rss_mb() - base, peak_rss_mb()
        if sum(walls) >= budget:
            break
    abst = summary(walls, cpus)
    info = {"cells": g.ncells, "shape": list(g.lattice.shape), "modes": len(g.modes), "states": g.system.n_states,
            "inputs": g.system.n_inputs, "transitions": g.system.n_transitions, "blocked_pairs": g.blocked_pairs,
            "eta": [str(e) for e in g.lattice.eta], "domain": {"lo": [str(x) for x in g.spec.domain.lo],
                                                             "hi": [str(x) for x in g.spec.domain.hi]}}
    sysm = g.system

    def copy_of():
        return FiniteSystem(sysm.n_states, sysm.n_inputs, sysm.initial, sysm.src, sysm.inp, sysm.dst,
                            state_label=sysm.state_label, input_label=sysm.input_label, name=sysm.name)

    def cold_grid():
        return GridSystem(g.spec, g.plant, g.lattice, copy_of(), g.blocked_pairs, g.dead_pairs_drop)
    wg, cg, _ = runs(Game.of, repeat, budget, setup=copy_of)
    game = summary(wg, cg)
    wc, cc, res = runs(lambda gs: synthesize_spec(gs, spec), repeat, budget, setup=cold_grid)
    cold = summary(wc, cc)
    Game.of(g.system)                      # the like-for-like game: predecessor lists built
    ww, cw, res = runs(lambda: synthesize_spec(g, spec), repeat, budget)
    warm = summary(ww, cw)
    wm, cm, (safe, _) = runs(lambda: spec_masks(g, spec), repeat, budget)
    ws, cs, res_s = runs(lambda: safety(g.system, safe), repeat, budget)
    if res_s.n_winning != res.n_winning:
        raise AssertionError("safety() and synthesize_spec disagree")
    plant_level = None                   # the design's own promise: guarantee = "plant" (untimed)
    own = d.controller.specification
    if own is not None and own.guarantee == "plant":
        from relcheck.obligations.context import CheckContext
        from relcheck.obligations.plant_guarantee import effective_spec
        plant_level = synthesize_spec(g, effective_spec(CheckContext(d), own)).n_winning
    g = sysm = res_s = None              # freed before the next measurement
    gc.collect()
    peak, _ = traced_peak_mb(built)
    emit({**info, "abstraction": {**abst, "tracemalloc_peak_mib": peak, "rss_growth_mib": rss_growth,
                                  "rss_before_mib": base},
          "game": game, "synthesis_cold": cold, "synthesis": warm, "masks": summary(wm, cm),
          "safety": summary(ws, cs), "winning": res.n_winning, "winning_plant_level": plant_level, "safe": int(safe.sum()),
          "realisable": res.realisable, "spec": spec.note, "peak_rss_mib": first_peak,
          "peak_rss_end_mib": peak_rss_mb(), "median_s": abst["median_s"], "n": abst["n"]})


TASKS = {"scots_relcheck": relcheck_side}


# ------------------------------------------------------------------------ the group
def _ratio(a, b):
    return None if a is None or not b else a / b


def side_by_side(rel: dict, sc: dict) -> dict:
    """Each figure of both tools and the ratio relcheck/SCOTS."""
    ab, syn = rel["abstraction"], rel["synthesis"]
    rows = {
        "abstraction_s": (ab["median_s"], sc["abstraction_s"]),
        "abstraction_with_predecessors_s": (ab["median_s"] + rel["game"]["median_s"], sc["abstraction_s"]),
        "abstraction_peak_mib": (ab["tracemalloc_peak_mib"], sc["peak_rss_mib"]),
        "abstraction_rss_growth_mib": (ab["rss_growth_mib"], sc["peak_rss_mib"]),
        "process_peak_rss_mib": (rel["peak_rss_mib"], sc["peak_rss_mib"]),
        "transitions": (rel["transitions"], sc["transitions"]),
        "synthesis_s": (syn["median_s"], sc["synthesis_s"]),
        "synthesis_cold_s": (rel["synthesis_cold"]["median_s"], sc["synthesis_s"]),
        "safety_fixed_point_s": (rel["safety"]["median_s"], sc["synthesis_s"]),
        "winning": (rel["winning"], sc["winning"]),
        "winning_plant_level": (rel.get("winning_plant_level"), sc["winning"]),
        "states": (rel["states"], sc["grid"]["cells"]),
        "blocked_pairs": (rel["blocked_pairs"], sc["blocked_pairs"]),
    }
    return {k: {"relcheck": a, "scots": b, "ratio": _ratio(a, b)} for k, (a, b) in rows.items()}


LABELS = {
    "abstraction_s": "abstraction (relcheck: build_abstraction + .system)",
    "abstraction_with_predecessors_s": "abstraction + predecessor lists (SCOTS builds them in its abstraction)",
    "abstraction_peak_mib": "abstraction peak memory, MiB (relcheck: tracemalloc; SCOTS: process ru_maxrss)",
    "abstraction_rss_growth_mib": "abstraction memory, MiB (relcheck: resident-set growth of the build)",
    "process_peak_rss_mib": "whole process peak RSS, MiB (relcheck: the worker, interpreter included)",
    "transitions": "transitions",
    "synthesis_s": "safety game (relcheck: synthesize_spec, predecessor lists built)",
    "synthesis_cold_s": "safety game cold (relcheck: synthesize_spec on a fresh table)",
    "safety_fixed_point_s": "fixed point + controller alone (relcheck: safety, masks given)",
    "winning": "winning domain (relcheck: lattice points; SCOTS: cells)",
    "winning_plant_level": "winning domain, plant-level (relcheck: the box shrunk by ρ(ε*); SCOTS: cells)",
    "states": "abstract states (relcheck: 801 × 801 points; SCOTS: 800 × 799 cells)",
    "blocked_pairs": "blocked (state, input) pairs (SCOTS: 'out of domain' lines)",
}


def bench_scots(cfg, R, h, scots_dir=None, design=None):
    """The group: build SCOTS, run it interleaved with one relcheck worker, record."""
    design = design or default_design()
    reps = cfg.get("scots_repeat", 5)
    S = R.setdefault("scots", {})
    S.update({"design": design, "scots_dir": str(scots_dir) if scots_dir else None,
              "load_average": {"start": load()}})
    build_dir = Path(tempfile.mkdtemp(prefix="relcheck-bench-scots-build-"))
    try:
        t0 = time.perf_counter()
        binary, why = build_scots(scots_dir, build_dir)
        S["build_s"] = time.perf_counter() - t0
        runs_ = []
        if binary is not None:
            S["compiler"] = find_compiler()
            for _ in range((reps + 1) // 2):
                runs_.append(run_scots(binary, cfg["cap"]))
        S["load_average"]["after_scots_first_half"] = load()
        res = h.run_task({"task": "scots_relcheck", "design": design, "repeat": reps, "budget": cfg["budget"]},
                         cfg["cap"] * 2)
        rel = h.final(res)
        S["relcheck"] = rel
        S["load_average"]["after_relcheck"] = load()
        if binary is not None:
            for _ in range(reps // 2):
                runs_.append(run_scots(binary, cfg["cap"]))
            S["load_average"]["after_scots_second_half"] = load()
    finally:
        shutil.rmtree(build_dir, ignore_errors=True)
    if binary is None:
        S.update({"status": "skipped", "why": why})
        h.say(f"side by side with SCOTS: skipped — {why}")
    else:
        sc = scots_summary(runs_)
        S["scots"] = sc
        if sc["status"] != "ok":
            S.update({"status": "error", "why": f"SCOTS' run failed: {sc.get('error')}"})
        elif rel.get("status") != "ok":
            S.update({"status": "error", "why": f"relcheck's side failed: {h.fig(rel)}"})
        else:
            S["status"] = "ok"
            S["side_by_side"] = side_by_side(rel, sc)
    S["load_average"]["end"] = load()
    print_side_by_side(S, h)


def print_side_by_side(S: dict, h) -> None:
    rel = S.get("relcheck", {})
    if rel.get("status") == "ok":
        h.say(f"relcheck on {S['design']}: {rel['shape'][0]} × {rel['shape'][1]} lattice points, "
              f"{rel['transitions']} transitions, build {h.fmt_s(rel['abstraction']['median_s'])}, "
              f"safety game {h.fmt_s(rel['synthesis']['median_s'])}, winning {rel['winning']}")
    elif rel:
        h.say(f"relcheck's side: {h.fig(rel)}")
    if S.get("status") != "ok":
        return
    print(f"\nSide by side with SCOTS v0.2 (dcdc; same run, load {S['load_average']['start']} → "
          f"{S['load_average']['end']}; medians of {S['scots']['n']} SCOTS runs and {rel['abstraction']['n']} relcheck runs)")
    print(f"  {'':<76} {'relcheck':>12} {'SCOTS':>12} {'ratio':>8}")
    for k, row in S["side_by_side"].items():
        def f(v, k=k):
            if v is None:
                return "—"
            if k.endswith("_s"):
                return h.fmt_s(v)
            return f"{v:.1f}" if isinstance(v, float) else f"{v}"
        r = "—" if row["ratio"] is None else f"{row['ratio']:.2f}×"
        print(f"  {LABELS[k]:<76} {f(row['relcheck']):>12} {f(row['scots']):>12} {r:>8}")


def scots_targets(R, h) -> list[dict]:
    """Issue 13's targets against SCOTS in the same run."""
    S = R.get("scots")
    if not S:
        return []
    if S.get("status") != "ok":
        why = S.get("why", "not measured")
        return [{"id": f"scots.{k}", "target": t, "figure": f"not measured ({why})", "met": None, "detail": ""}
                for k, t in (("synthesis", "dcdc safety game ≤ 2× SCOTS' invariance game (same run)"),
                             ("abstraction", "dcdc abstraction ≤ 1× SCOTS' time, peak memory ≤ 2× (same run)"))]
    sb = S["side_by_side"]
    syn, cold, fp = sb["synthesis_s"], sb["synthesis_cold_s"], sb["safety_fixed_point_s"]
    ab, abp = sb["abstraction_s"], sb["abstraction_with_predecessors_s"]
    mem, rss = sb["abstraction_peak_mib"], sb["abstraction_rss_growth_mib"]
    return [
        {"id": "scots.synthesis", "target": "dcdc safety game ≤ 2× SCOTS' invariance game (same run)",
         "figure": f"{h.fmt_s(syn['relcheck'])} vs {h.fmt_s(syn['scots'])} = {syn['ratio']:.2f}× "
                   f"(cold, predecessor lists included: {cold['ratio']:.2f}×; fixed point + controller alone: "
                   f"{fp['ratio']:.2f}×)",
         "met": syn["ratio"] <= 2,
         "detail": "synthesize_spec with the predecessor lists built, as SCOTS' are built by its abstraction"},
        {"id": "scots.abstraction", "target": "dcdc abstraction ≤ 1× SCOTS' time, peak memory ≤ 2× (same run)",
         "figure": f"{h.fmt_s(ab['relcheck'])} vs {h.fmt_s(ab['scots'])} = {ab['ratio']:.2f}× "
                   f"(with the predecessor lists {abp['ratio']:.2f}×); memory {mem['relcheck']:.0f} MiB "
                   f"(tracemalloc) / {rss['relcheck']:.0f} MiB (RSS growth) vs {mem['scots']:.0f} MiB = "
                   f"{mem['ratio']:.2f}× / {rss['ratio']:.2f}×",
         "met": ab["ratio"] <= 1 and max(mem["ratio"], rss["ratio"]) <= 2,
         "detail": f"{sb['transitions']['relcheck']} transitions vs SCOTS' {sb['transitions']['scots']}"},
    ]
