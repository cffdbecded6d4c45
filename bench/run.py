"""relcheck's benchmark suite (issue 8).  ``python -m bench [--quick]`` or ``python bench/run.py``.

Every measurement runs in a fresh worker process (:mod:`bench.worker`) with a wall-clock
cap; a worker that exceeds it is killed and the point is recorded as ``> cap`` (never as a
pass).  Each point is run several times (until a repeat count or a time budget is reached)
and the median is reported with n.  Writes ``results.json`` and one PNG per curve into the
output directory (``bench/`` for the full run, ``bench/quick/`` for ``--quick``) and prints
the table of targets.

``python -m bench --scots [DIR]`` runs the side by side with SCOTS v0.2 alone (the group
``scots``, :mod:`bench.scots`; bench/SCOTS.md); a run of some groups only (``--only``,
``--scots``) updates their keys in an existing results.json and records itself under
``partial_runs``.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile
import time
from datetime import datetime, timezone
from pathlib import Path

if __package__ in (None, ""):          # python bench/run.py
    sys.path.insert(0, str(Path(__file__).resolve().parent.parent))
    __package__ = "bench"

from bench import scaleout, scots  # noqa: E402
from bench.machine import ROOT, load, machine, tree  # noqa: E402

BENCH = Path(__file__).resolve().parent
SCOTS = {"dcdc_synthesis_s": 0.009, "vehicle_synthesis_s": 0.14, "dcdc_abstraction_s": 0.30, "dcdc_abstraction_mb": 49}
T0 = time.perf_counter()


def say(msg: str):
    print(f"[{time.perf_counter() - T0:7.1f}s] {msg}", flush=True)


# ---------------------------------------------------------------------- configuration
def config(quick: bool) -> dict:
    from bench.designs import side_for
    if quick:
        return {
            "sym_proof": {"P": [2, 3, "paper", 6, 9, 12], "D2": [3, 6, 9, 12]},
            "sym_cex": {"P": [3, "paper", 5, 9], "D2": [3, 5]},
            "sym_tightest": {"D2": [2, 3]},
            "explicit": {"D2": [2, 3, 4, 5], "P": [3, "paper"]},
            "abstraction": [2, 3, 4, 5],
            "synthesis": {"dcdc": [1e4, 1e5, 1e6, "scots"], "vehicle": [1e4, 1e6, "scots"]},
            "observer": ["1/5", "1/10", "1/20"],
            "certify": {"mizoguchi-ushio-2016": 1, "quantized-inputs": 1},
            "repeat": 3, "budget": 10.0, "cap": 120, "cex_cap": 15, "tightest_cap": 20,
            "explicit_cap": 300, "observer_cap": 120, "certify_cap": 300, "side_for": side_for,
            "dask_certify_repeat": 1, "dask_sweep_rounds": 1, "scots_repeat": 3,
        }
    return {
        "sym_proof": {"P": [2, 3, "paper", 4, 5, 6, 7, 8, 9, 10, 11, 12], "D2": [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]},
        "sym_cex": {"P": [2, 3, "paper", 4, 5, 6, 7, 8, 9, 10, 11, 12], "D2": [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12]},
        "sym_tightest": {"D2": [2, 3, 4, 5, 6]},
        "explicit": {"D2": [2, 3, 4, 5, 6, 7], "P": [2, 3, "paper", 4, 5, 6]},
        "abstraction": [2, 3, 4, 5, 6],
        "synthesis": {"dcdc": [1e4, 1e5, 1e6, "scots", 1e7, 4e7], "vehicle": [1e4, 1e5, 1e6, 1e7, "scots", 4e7]},
        "observer": ["1/5", "1/10", "1/20", "1/40"],
        "certify": {"mizoguchi-ushio-2016": 3, "quantized-inputs": 3},
        "repeat": 5, "budget": 20.0, "cap": 180, "cex_cap": 45, "tightest_cap": 45,
        "explicit_cap": 600, "observer_cap": 150, "certify_cap": 400, "side_for": side_for,
        "dask_certify_repeat": 5, "dask_sweep_rounds": 5, "scots_repeat": 5,
    }


MUST_RUN = {("sym_cex", "P", 9), ("sym_proof", "P", 9), ("sym_proof", "P", 3), ("sym_cex", "P", 3)}


def side_of(cfg, p):
    return 41 if p == "paper" else cfg["side_for"](10 ** p)


# --------------------------------------------------------------------------- workers
def run_task(task: dict, cap: float) -> dict:
    """Run one task in a fresh worker; returns {"status", "events", "elapsed_s", ...}."""
    cmd = [sys.executable, "-m", "bench.worker", json.dumps(task)]
    t0 = time.perf_counter()
    proc = subprocess.Popen(cmd, cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    status = "ok"
    try:
        out, err = proc.communicate(timeout=cap)
    except subprocess.TimeoutExpired:
        proc.kill()                       # our own worker, by its handle
        out, err = proc.communicate()
        status = "timeout"
    elapsed = time.perf_counter() - t0
    events = []
    for line in (out or "").splitlines():
        if line.startswith("BENCH "):
            try:
                events.append(json.loads(line[6:]))
            except json.JSONDecodeError:
                pass
    if status == "ok" and (proc.returncode != 0 or any("error" in e for e in events)):
        status = "error"
    res = {"status": status, "events": events, "elapsed_s": elapsed, "cap_s": cap}
    if status == "error":
        errs = [e for e in events if "error" in e]
        res["error"] = errs[0]["error"] if errs else (err or "")[-2000:]
        res["traceback"] = errs[0].get("traceback") if errs else (err or "")[-4000:]
    return res


def final(res: dict) -> dict:
    """The last event with a median (the task's summary), merged with the status."""
    evs = [e for e in res["events"] if "median_s" in e]
    out = dict(evs[-1]) if evs else {}
    out.update({"status": res["status"], "elapsed_s": res["elapsed_s"]})
    if res["status"] == "timeout":
        out["lower_bound_s"] = res["cap_s"]
    if res["status"] == "error":
        out["error"] = res.get("error")
        out["traceback"] = res.get("traceback")
    return out


def fmt_s(x):
    if x is None:
        return "—"
    if x < 1e-3:
        return f"{x * 1e6:.0f} µs"
    if x < 1:
        return f"{x * 1e3:.1f} ms"
    return f"{x:.2f} s"


def fig(pt: dict) -> str:
    if pt.get("status") == "timeout":
        return f"> {pt['lower_bound_s']:.0f} s (killed at the cap)"
    if pt.get("status") == "error":
        return "error: " + str(pt.get("error"))[:120]
    if pt.get("status") == "skipped":
        return "not run (" + pt.get("why", "") + ")"
    return f"{fmt_s(pt.get('median_s'))} (median of {pt.get('n')})"


# ------------------------------------------------------------------------- engines
def bench_engines(cfg, R):
    eng = R.setdefault("engines", {})
    say("lazy grid systems against the builder")
    lc = run_task({"task": "lazy_check"}, cfg["cap"])
    eng["lazy_check"] = lc["events"][-1] if lc["events"] else {"status": lc["status"], "error": lc.get("error")}
    if lc["status"] != "ok":
        R["notes"].append("the lazy grid system disagreed with the builder or crashed: " + str(lc.get("error")))
    for key, kappa, capk in (("sym_proof", "eta", "cap"), ("sym_cex", "0.99eta", "cex_cap")):
        for fam, sizes in cfg[key].items():
            pts = eng.setdefault("symbolic", {}).setdefault(fam, {}).setdefault(kappa, [])
            exceeded = None
            for p in sizes:
                side = side_of(cfg, p)
                base = {"p": p, "side": side, "cells": side * side}
                if exceeded is not None and (key, fam, p) not in MUST_RUN:
                    pts.append({**base, "status": "skipped", "why": f"a smaller lattice ({exceeded} cells) exceeded the cap"})
                    continue
                res = run_task({"task": "sym_step", "family": fam, "side": side, "kappa": kappa,
                                "repeat": cfg["repeat"], "budget": cfg["budget"]}, cfg[capk])
                pt = {**base, **final(res)}
                pts.append(pt)
                say(f"symbolic c.acasr.step {fam} κ={kappa} {side * side:.3g} cells: {pt.get('verdict', pt['status'])} {fig(pt)}")
                if pt["status"] != "ok" and exceeded is None:
                    exceeded = side * side
    for fam, sizes in cfg["sym_tightest"].items():
        pts = eng.setdefault("symbolic_tightest", {}).setdefault(fam, [])
        exceeded = None
        for p in sizes:
            side = side_of(cfg, p)
            base = {"p": p, "side": side, "cells": side * side}
            if exceeded is not None:
                pts.append({**base, "status": "skipped", "why": f"a smaller lattice ({exceeded} cells) exceeded the cap"})
                continue
            res = run_task({"task": "sym_tightest", "family": fam, "side": side, "repeat": 3,
                            "budget": cfg["budget"]}, cfg["tightest_cap"])
            pt = {**base, **final(res)}
            pts.append(pt)
            say(f"tightest κ, symbolic route, {fam} {side * side:.3g} cells: {pt.get('kappa', '')} {fig(pt)}")
            if pt["status"] != "ok":
                exceeded = side * side
    for fam, sizes in cfg["explicit"].items():
        pts = eng.setdefault("explicit", {}).setdefault(fam, [])
        stop = None
        for p in sizes:
            side = side_of(cfg, p)
            base = {"p": p, "side": side, "cells": side * side}
            if stop is not None:
                pts.append({**base, "status": "skipped", "why": stop})
                continue
            big = side * side >= 5 * 10 ** 6
            res = run_task({"task": "explicit", "family": fam, "side": side, "repeat": 1 if big else cfg["repeat"],
                            "budget": 0.0 if big else cfg["budget"]}, cfg["explicit_cap"])
            pt = {**base, "status": res["status"], "elapsed_s": res["elapsed_s"], "ops": {}}
            started = {}
            for e in res["events"]:
                if "started" in e:
                    started[e["op"]] = e["started"]
                elif "op" in e:
                    pt["ops"][e["op"]] = e
            if res["status"] == "timeout":
                for op, t in started.items():
                    if op not in pt["ops"]:
                        pt["ops"][op] = {"status": "timeout", "lower_bound_s": max(0.0, time.time() - t)}
                stop = f"the {side * side:.3g}-cell lattice exceeded the cap"
            if res["status"] == "error":
                pt["error"], pt["traceback"] = res.get("error"), res.get("traceback")
                stop = "error at a smaller size"
            pts.append(pt)
            ops = pt["ops"]
            say(f"explicit {fam} {side * side:.3g} cells: build {fmt_s(ops.get('build', {}).get('median_s'))}, " +
                ", ".join(f"{op} {ops[op].get('verdict', ops[op].get('kappa', ''))} {fmt_s(ops[op].get('median_s'))}"
                          for op in ("proof", "cex", "tightest_closed", "tightest_auto") if op in ops and "median_s" in ops[op])
                + ("" if res["status"] == "ok" else f" [{res['status']}]"))
    eng["crossover"] = crossovers(eng)


def _series(points, key=lambda p: p.get("median_s")):
    out = []
    for p in points:
        v = key(p)
        if v is not None and p.get("status", "ok") == "ok":
            out.append((p["cells"], v))
    return sorted(out)


def _interp(series, x):
    """log-log interpolation of a sorted series at x (None outside its range)."""
    for (x0, y0), (x1, y1) in zip(series, series[1:]):
        if x0 <= x <= x1:
            if x1 == x0:
                return y0
            t = (math.log(x) - math.log(x0)) / (math.log(x1) - math.log(x0))
            return math.exp(math.log(y0) + t * (math.log(y1) - math.log(y0)))
    return dict(series).get(x)


def _cross(a, b):
    """Cells where series a (explicit) and b (symbolic) cross: the symbolic series is
    interpolated (log-log) at the explicit sizes, and the first sign change of log(a/b)
    is interpolated again."""
    pairs = [(x, ya, _interp(b, x)) for x, ya in a]
    pairs = [(x, ya, yb) for x, ya, yb in pairs if yb]
    prev = None
    for x, ya, yb in pairs:
        r = math.log(ya / yb)
        if prev is not None and (prev[1] < 0) != (r < 0):
            x0, r0 = prev
            t = r0 / (r0 - r)
            return {"cells": round(math.exp(math.log(x0) + t * (math.log(x) - math.log(x0)))),
                    "faster_below": "explicit" if r0 < 0 else "symbolic"}
        prev = (x, r)
    if not pairs:
        return None
    return {"cells": None, "faster_everywhere": "explicit" if all(ya < yb for _, ya, yb in pairs) else "symbolic",
            "range": [pairs[0][0], pairs[-1][0]]}


def crossovers(eng) -> dict:
    out = {}
    for fam in ("D2", "P"):
        ex = eng.get("explicit", {}).get(fam, [])
        sy = eng.get("symbolic", {}).get(fam, {})
        for what, op, kappa in (("proof", "proof", "eta"), ("counterexample", "cex", "0.99eta")):
            s = _series(sy.get(kappa, []))
            e_check = _series(ex, lambda p, op=op: p["ops"].get(op, {}).get("median_s"))
            e_total = _series(ex, lambda p, op=op: (p["ops"][op]["median_s"] + p["ops"]["build"]["median_s"])
                              if "median_s" in p["ops"].get(op, {}) and "build" in p["ops"] else None)
            out[f"{fam}:{what}"] = {"check_only": _cross(e_check, s), "with_build": _cross(e_total, s)}
    return out


# ------------------------------------------------------------------ synthesis, build
def bench_synthesis(cfg, R):
    from bench.randsys import dcdc_shape_for, vehicle_shape_for
    syn = R.setdefault("synthesis", {"references": {"dcdc": {"states": 639200, "inputs": 2, "transitions": 3.78e6,
                                                                 "scots_s": SCOTS["dcdc_synthesis_s"], "game": "invariance"},
                                                        "vehicle": {"states": 91035, "inputs": 49, "transitions": 3.58e7,
                                                                    "scots_s": SCOTS["vehicle_synthesis_s"], "game": "reach-avoid"}}})
    for kind, sizes in cfg["synthesis"].items():
        pts = syn.setdefault(kind, [])
        for m in sizes:
            if m == "scots":
                shape = [800, 799] if kind == "dcdc" else [51, 51, 35]
            else:
                shape = list(dcdc_shape_for(int(m)) if kind == "dcdc" else vehicle_shape_for(int(m)))
            res = run_task({"task": "synthesis", "shape_kind": kind, "shape": shape, "repeat": cfg["repeat"],
                            "budget": cfg["budget"]}, cfg["cap"] * 2)
            pt = {"target_transitions": m, "shape": shape, "scots_shape": m == "scots", **final(res)}
            pts.append(pt)
            if pt["status"] == "ok":
                say(f"synthesis {kind} {pt['transitions']:.3g} transitions: full {fmt_s(pt['full']['median_s'])} "
                    f"(predecessor lists {fmt_s(pt['game']['median_s'])}, fixed point {fmt_s(pt['solve']['median_s'])}), "
                    f"tracemalloc peak {pt['tracemalloc_peak_mb']:.1f} MiB")
            else:
                say(f"synthesis {kind} {shape}: {fig(pt)}")
    res = run_task({"task": "paper_synthesis"}, cfg["cap"])
    syn["paper"] = final(res)
    say(f"synthesis on the paper's Ŝ: {fig(syn['paper'])}")


def bench_abstraction(cfg, R):
    ab = R.setdefault("abstraction", {"reference": {"scots_dcdc_s": SCOTS["dcdc_abstraction_s"],
                                                    "scots_dcdc_mb": SCOTS["dcdc_abstraction_mb"],
                                                    "scots_dcdc_transitions": 3.78e6}})
    pts = ab.setdefault("P", [])
    for p in cfg["abstraction"]:
        side = side_of(cfg, p)
        res = run_task({"task": "abstraction", "kind": "P", "side": side, "repeat": cfg["repeat"],
                        "budget": cfg["budget"]}, cfg["cap"])
        pt = {"p": p, "side": side, **final(res)}
        pts.append(pt)
        say(f"abstraction (paper plant, 4 modes) {side * side:.3g} cells: {fig(pt)}"
            + (f", {pt['transitions']:.3g} transitions, tracemalloc peak {pt['tracemalloc_peak_mb']:.1f} MiB"
               if pt["status"] == "ok" else ""))
    res = run_task({"task": "abstraction", "kind": "dcdc", "shape": [800, 799], "repeat": cfg["repeat"],
                    "budget": cfg["budget"]}, cfg["cap"])
    ab["dcdc"] = final(res)
    say(f"abstraction DCDC-sized (800 × 799, 2 inputs): {fig(ab['dcdc'])} (SCOTS 0.30 s)")


# --------------------------------------------------------------- observer, certify
def bench_observer(cfg, R):
    pts = R.setdefault("observer", [])
    for eta in cfg["observer"]:
        paper = eta == "1/20"
        res = run_task({"task": "observer", "o_eta": eta, "repeat": 3 if paper else 1,
                        "budget": 30.0 if paper else 0.0}, cfg["observer_cap"] * (2 if paper else 1))
        pt = {"o_eta": eta, "paper": paper, **final(res)}
        for e in res["events"]:
            if "o_states" in e and "o_acsr_step" in e:
                pt.update({k: e[k] for k in ("o_states", "o_transitions", "o_acsr_step", "o_acsr_step_s")})
            if "run" in e:
                pt.setdefault("runs", []).append(e)
            if "partial" in e:
                pt.setdefault("partials", []).append(e)
            if "parallel_total_s" in e:
                pt["parallel"] = {"jobs": e["parallel_jobs"], "total_s": e["parallel_total_s"], **e["parallel"]}
        pts.append(pt)
        say(f"observer + controller, o-grid η' = {eta} ({pt.get('o_states', '?')} o-states): {fig(pt)}")


STAGE_RE = re.compile(r"^\[\s*([0-9.]+)s\]\s*(?:([^:]+):\s*)?(.*)$")


def certify_cold(name: str, cap: float) -> dict:
    """``relcheck certify NAME`` in a fresh process.  Its progress lines on stderr are
    time-stamped here as they arrive (parent clock, from the process start), so the stage
    durations include the start-up (interpreter, imports) before the first line and the
    report writing after the last one."""
    import threading
    exe = Path(sys.executable).with_name("relcheck")
    cmd = [str(exe)] if exe.exists() else [sys.executable, "-m", "relcheck.cli"]
    out = Path(tempfile.mkdtemp(prefix="relcheck-bench-"))
    try:
        r0 = os.times()
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd + ["certify", name, "--out", str(out / "o"), "--force"], cwd=tempfile.gettempdir(),
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, bufsize=1)
        stdout_chunks, lines = [], []
        th = threading.Thread(target=lambda: stdout_chunks.append(proc.stdout.read()), daemon=True)
        th.start()
        timer = threading.Timer(cap, proc.kill)      # our own child, by its handle
        timer.start()
        for line in proc.stderr:
            lines.append((time.perf_counter() - t0, line.rstrip("\n")))
        proc.wait()
        wall = time.perf_counter() - t0
        killed = not timer.is_alive() and proc.returncode < 0
        timer.cancel()
        th.join(timeout=10)
        if killed:
            return {"status": "timeout", "lower_bound_s": cap}
        r1 = os.times()
        cpu = (r1.children_user - r0.children_user) + (r1.children_system - r0.children_system)
        items = []
        for t, line in lines:
            m = STAGE_RE.match(line.strip())
            if m:
                items.append((t, (m.group(2) or "").strip(), m.group(3).strip()))
        stages = [{"at_s": 0.0, "stage": "start-up (interpreter, imports)", "item": "", "seconds": items[0][0] if items else wall}]
        for i, (t, st, it) in enumerate(items):
            nxt = items[i + 1][0] if i + 1 < len(items) else wall
            stages.append({"at_s": t, "stage": st, "item": it, "seconds": max(0.0, nxt - t)})
        rep = {}
        rp = out / "o" / "report.json"
        if rp.exists():
            rep = json.loads(rp.read_text())
        ok = proc.returncode in (0, 1, 3)
        return {"status": "ok" if ok else "error", "exit_code": proc.returncode,
                "wall_s": wall, "cpu_s": cpu, "verdict": rep.get("verdict"), "report_seconds": rep.get("seconds"),
                "obligations": [{"id": o["id"], "verdict": o["verdict"], "seconds": o["seconds"], "queries": o.get("queries")}
                                for o in rep.get("obligations", [])],
                "sizes": rep.get("sizes"), "stages": stages,
                "stderr_tail": "" if ok else "\n".join(l for _, l in lines)[-1500:]}
    finally:
        shutil.rmtree(out, ignore_errors=True)


def bench_certify(cfg, R):
    res = run_task({"task": "paper_obligations"}, cfg["cap"])
    R["check_paper"] = final(res)
    if R["check_paper"].get("obligations"):
        worst = max(R["check_paper"]["obligations"], key=lambda o: o["median_s"])
        say(f"relcheck check on the paper (warm, median of {worst['n']}): slowest {worst['id']} {fmt_s(worst['median_s'])}")
    cer = R.setdefault("certify", {})
    for name, reps in cfg["certify"].items():
        runs_ = []
        for i in range(reps):
            r = certify_cold(name, cfg["certify_cap"])
            runs_.append(r)
            say(f"relcheck certify {name} (cold, run {i + 1}/{reps}): "
                + (f"{r['verdict']} in {fmt_s(r['wall_s'])} wall, {fmt_s(r['cpu_s'])} CPU" if r["status"] == "ok"
                   else f"{r['status']} {r.get('stderr_tail', '')[-300:]}"))
            if r["status"] != "ok":
                break
        ok = [r for r in runs_ if r["status"] == "ok"]
        entry = {"runs": runs_, "n": len(ok)}
        if ok:
            entry["median_s"] = statistics.median(r["wall_s"] for r in ok)
            entry["median_cpu_s"] = statistics.median(r["cpu_s"] for r in ok)
            ids = [o["id"] for o in ok[0]["obligations"]]
            entry["obligations"] = [{"id": i, "verdict": ok[0]["obligations"][k]["verdict"],
                                     "median_s": statistics.median(
                                         next(o["seconds"] for o in r["obligations"] if o["id"] == i) for r in ok)}
                                    for k, i in enumerate(ids)]
            stage_tot = {}
            for r in ok:
                per = {}
                for s in r["stages"]:
                    per[s["stage"]] = per.get(s["stage"], 0.0) + s["seconds"]
                for k, v in per.items():
                    stage_tot.setdefault(k, []).append(v)
            entry["stages_median_s"] = {k: statistics.median(v) for k, v in stage_tot.items()}
            entry["verdict"] = ok[0]["verdict"]
            entry["sizes"] = ok[0]["sizes"]
        else:
            entry["status"] = runs_[-1]["status"] if runs_ else "not run"
            entry["lower_bound_s"] = runs_[-1].get("lower_bound_s") if runs_ else None
        cer[name] = entry


def bench_deployed(cfg, R):
    """The deployable controller on the shipped designs (issue 16)."""
    dep = R.setdefault("deployed", {})
    for name in ("mizoguchi-ushio-2016", "quantized-inputs"):
        res = run_task({"task": "deployed", "design": name, "repeat": 3 if cfg["repeat"] <= 3 else 5},
                       cfg["certify_cap"])
        pt = final(res)
        dep[name] = pt
        if "sizes" in pt:
            med = pt["median"]
            say(f"deployed controller of {name}: {pt['sizes']['deployed']} states (permissive {pt['sizes']['permissive']}); "
                f"determinise+minimise {fmt_s(med['deploy_s'])}, thm4.deployed {fmt_s(med['thm4_deployed_s'])} = "
                f"{100 * med['overhead_fraction']:.1f}% of certify ({fmt_s(med['certify_s'])}, one process)")


# -------------------------------------------------------------------------- targets
def _pt(points, p):
    return next((x for x in points if x.get("p") == p), None)


CLOSED_LOOP = ("ctrl.nonblocking", "thm2.observer", "thm3.bold-rc", "thm4.closed-loop", "thm4.deployed",
               "ctrl.nonblocking.deployed")


def targets(R) -> list[dict]:
    T = []

    def add(tid, text, figure, met, detail=""):
        T.append({"id": tid, "target": text, "figure": figure, "met": met, "detail": detail})

    cer = R.get("certify", {}).get("mizoguchi-ushio-2016", {})
    allobs = cer.get("obligations")
    # issue 3's obligations (the relations, the output condition, the side assumptions and
    # the finite ones); the closed-loop ones have their own target (observer-paper, < 2 s)
    obs = [o for o in allobs or [] if o["id"] not in CLOSED_LOOP]
    if obs:
        slow = [o for o in obs if o["median_s"] >= 0.05]
        worst = max(obs, key=lambda o: o["median_s"])
        closed = "; ".join(f"{o['id']} {fmt_s(o['median_s'])}" for o in allobs if o["id"] in CLOSED_LOOP)
        add("paper-obligations", "every relation obligation of the paper's example < 50 ms (in certify)",
            f"max {fmt_s(worst['median_s'])} ({worst['id']}); {len(slow)} of {len(obs)} at or over 50 ms",
            not slow, "; ".join(f"{o['id']} {fmt_s(o['median_s'])}" for o in sorted(slow, key=lambda o: -o["median_s"]))
            + (f" (closed loop, under observer-paper: {closed})" if closed else ""))
    else:
        add("paper-obligations", "every relation obligation of the paper's example < 50 ms (in certify)",
            "not measured", None)
    chk = R.get("check_paper", {}).get("obligations")
    if chk:
        slow = [o for o in chk if o["median_s"] >= 0.05]
        worst = max(chk, key=lambda o: o["median_s"])
        add("paper-obligations-check", "every relation obligation of the paper's example < 50 ms (relcheck check)",
            f"max {fmt_s(worst['median_s'])} ({worst['id']}), median of {worst['n']} warm runs; "
            f"{len(slow)} of {len(chk)} at or over 50 ms", not slow,
            "; ".join(f"{o['id']} {fmt_s(o['median_s'])}" for o in sorted(chk, key=lambda o: -o["median_s"])[:4]))
    symP = R.get("engines", {}).get("symbolic", {}).get("P", {})
    a, b = _pt(symP.get("eta", []), 3), _pt(symP.get("eta", []), 9)
    if a and b and a.get("status") == "ok" and b.get("status") == "ok":
        ratio = b["median_s"] / a["median_s"]
        add("proof-1e9", "c.acasr.step proof on 10⁹ cells ≤ 2 × the 10³-cell proof",
            f"{fmt_s(b['median_s'])} vs {fmt_s(a['median_s'])}: {ratio:.2f}×", ratio <= 2,
            "paper plant (4 modes), symbolic engine, κ = η")
    else:
        add("proof-1e9", "c.acasr.step proof on 10⁹ cells ≤ 2 × the 10³-cell proof",
            fig(b or {"status": "skipped", "why": "not measured"}), False if b and b.get("status") == "timeout" else None)
    c = _pt(symP.get("0.99eta", []), 9)
    if c:
        ok = c.get("status") == "ok" and c.get("verdict") == "violated"
        add("cex-1e9", "counterexample (κ = 0.99η) on 10⁹ cells < 10 s",
            fig(c) + (f", verdict {c.get('verdict')}" if c.get("status") == "ok" else ""),
            bool(ok and c["median_s"] < 10), "paper plant (4 modes), symbolic engine")
    syn = R.get("synthesis", {})
    for kind, ref in (("dcdc", SCOTS["dcdc_synthesis_s"]), ("vehicle", SCOTS["vehicle_synthesis_s"])):
        pt = next((x for x in syn.get(kind, []) if x.get("scots_shape")), None)
        if pt and pt.get("status") == "ok":
            full, solve = pt["full"]["median_s"], pt["solve"]["median_s"]
            game = "invariance" if kind == "dcdc" else "reach-avoid"
            add(f"synthesis-{kind}", f"synthesis within 10× of SCOTS ({kind}, {game}: {ref} s → ≤ {10 * ref:g} s)",
                f"{fmt_s(full)} = {full / ref:.0f}× (fixed point alone, predecessor lists built: {fmt_s(solve)} = {solve / ref:.0f}×)",
                full <= 10 * ref, f"{pt['states']} states, {pt['inputs']} inputs, {pt['transitions']} transitions (random, SCOTS-shaped)")
        elif pt:
            add(f"synthesis-{kind}", f"synthesis within 10× of SCOTS ({kind})", fig(pt), False)
    ab = R.get("abstraction", {}).get("dcdc")
    if ab and ab.get("status") == "ok":
        add("abstraction-dcdc", "abstraction building within 3× of SCOTS' DCDC (0.30 s → ≤ 0.90 s)",
            f"{fmt_s(ab['median_s'])} = {ab['median_s'] / 0.30:.1f}×; tracemalloc peak {ab['tracemalloc_peak_mb']:.0f} MiB (SCOTS 49 MB)",
            ab["median_s"] <= 0.90, f"{ab['cells']} cells, {ab['inputs']} inputs, {ab['transitions']} transitions")
    for name in ("mizoguchi-ushio-2016", "quantized-inputs"):
        e = R.get("certify", {}).get(name)
        if e is None:
            continue
        if "median_s" in e:
            add(f"certify-{name}", f"relcheck certify {name} end to end, cold < 5 s",
                f"{fmt_s(e['median_s'])} wall, {fmt_s(e['median_cpu_s'])} CPU (median of {e['n']}); verdict {e['verdict']}",
                e["median_s"] < 5)
        else:
            add(f"certify-{name}", f"relcheck certify {name} end to end, cold < 5 s", f"{e.get('status')}", False)
    obp = next((x for x in R.get("observer", []) if x.get("paper")), None)
    if obp:
        if obp.get("status") == "ok":
            m = obp.get("median", {})
            par = obp.get("parallel")
            best = min(obp["median_s"], par["total_s"]) if par else obp["median_s"]
            add("observer-paper", "observer + controller of the paper with their obligations < 2 s",
                f"{fmt_s(obp['median_s'])} in one process (build {fmt_s(m.get('build_controller'))}, thm2 {fmt_s(m.get('thm2.observer'))}, "
                f"thm3 {fmt_s(m.get('thm3.bold-rc'))}, thm4 {fmt_s(m.get('thm4.closed-loop'))})"
                + (f"; {fmt_s(par['total_s'])} with {par['jobs']} workers (median of 3; thm2 overlapping the controller "
                   f"build, thm4 in the workers)" if par else ""), best < 2)
        else:
            add("observer-paper", "observer + controller of the paper with their obligations < 2 s", fig(obp), False)
    ps = syn.get("paper")
    if ps and ps.get("status") == "ok":
        add("synthesis-paper", "synthesis on the paper's Ŝ < 20 ms",
            f"{fmt_s(ps['median_s'])} ({ps.get('kind')}, {ps.get('states')} states; build_sc {fmt_s(ps['build_sc']['median_s'])})",
            ps["median_s"] < 0.020)
    dp = R.get("deployed", {}).get("mizoguchi-ushio-2016", {})
    if "sizes" in dp:
        add("deployed-size", "deployed controller of the paper's example ≤ 27 states (the paper's size)",
            f"{dp['sizes']['deployed']} states (permissive {dp['sizes']['permissive']})", dp["sizes"]["deployed"] <= 27)
        med = dp["median"]
        add("deployed-overhead", "determinise + minimise + thm4.deployed ≤ 20% of certify on the paper",
            f"{fmt_s(med['overhead_s'])} = {100 * med['overhead_fraction']:.1f}% of {fmt_s(med['certify_s'])}",
            med["overhead_fraction"] <= 0.20)
        obj = dp.get("object_size")
        add("deployed-footprint", "the C step function's footprint for the paper's controller (stated)",
            f"tables {dp['footprint']['flash_table_bytes']} B const, state {dp['footprint']['ram_bytes']} B"
            + (f"; object text {obj['text']} B, data {obj['data']} B, bss {obj['bss']} B ({obj['flags']})" if obj else ""),
            True)
    return T


def print_targets(T):
    print("\nTargets")
    w = max(len(t["target"]) for t in T) if T else 10
    for t in T:
        status = "met" if t["met"] else ("not met" if t["met"] is False else "not measured")
        print(f"  {t['target']:<{w}}  {status:<12}  {t['figure']}")


# ----------------------------------------------------------------------------- main
GROUPS = ("engines", "synthesis", "abstraction", "observer", "certify", "deployed", "dask", "scots")
GROUP_KEYS = {"engines": ("engines",), "synthesis": ("synthesis",), "abstraction": ("abstraction",),
              "observer": ("observer",), "certify": ("check_paper", "certify"), "deployed": ("deployed",),
              "dask": ("dask",), "scots": ("scots",)}


def merge_partial(path: Path, R: dict, groups) -> dict:
    """A run of some groups only updates their keys in an existing results.json (the
    other groups' figures stay, with the header of the run that made them); the run is
    recorded under ``partial_runs`` (groups, times, tree, load).  Without a file, R."""
    try:
        old = json.loads(path.read_text())
    except (OSError, ValueError):
        return R
    for g in groups:
        for k in GROUP_KEYS[g]:
            if k in R:
                old[k] = R[k]
    old.setdefault("partial_runs", []).append(
        {"groups": list(groups), "command": R["command"], "started": R["started"], "finished": R["finished"],
         "elapsed_s": R["elapsed_s"], "tree": R["tree"], "load_average": R["load_average"],
         "machine": {k: R["machine"].get(k) for k in ("cpu_model", "cores_usable", "memory_gib", "python")},
         "notes": R["notes"]})
    return old


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m bench", description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="a short smoke run (a few minutes)")
    ap.add_argument("--out", type=Path, default=None, help="output directory (default bench/, or bench/quick/ with --quick)")
    ap.add_argument("--only", nargs="*", choices=GROUPS, help="run only these groups")
    ap.add_argument("--scots", nargs="?", const="", default=None, metavar="DIR",
                    help="side by side with SCOTS v0.2: build its DCDC example from DIR (default "
                         "../shared/anchors/scots-v0.2 next to the repository) and run it with relcheck's DCDC "
                         "pipeline; alone, it runs only that group")
    ap.add_argument("--scots-design", default=None, metavar="DESIGN",
                    help="relcheck's DCDC design for --scots (default: the embedded dcdc-boost once shipped, "
                         "else bench/dcdc_scots.toml)")
    args = ap.parse_args(argv)
    scots_dir = (Path(args.scots).resolve() if args.scots else scots.default_scots_dir())
    out = args.out or (BENCH / "quick" if args.quick else BENCH)
    out.mkdir(parents=True, exist_ok=True)
    cfg = config(args.quick)
    R = {"mode": "quick" if args.quick else "full",
         "command": "python -m bench" + " ".join([""] + list(argv if argv is not None else sys.argv[1:])),
         "started": datetime.now(timezone.utc).isoformat(timespec="seconds"),
         "machine": machine(), "tree": tree(), "load_average": {"start": load()},
         "method": {"timing": "wall time (time.perf_counter) and CPU time (time.process_time) of the call, in a fresh "
                              "worker process per point; median over n runs (n up to a repeat count, fewer when a time "
                              "budget is used up)",
                    "memory": "tracemalloc peak of one separate untimed call (numpy array buffers are traced), and the "
                              "worker's peak RSS growth (ru_maxrss minus the resident size before the call)",
                    "caps": "each worker has a wall-clock cap; a killed worker is reported as '> cap', larger sizes of "
                            "the same curve are then skipped",
                    "lazy_grid": "symbolic-engine points use a grid system whose transitions are computed per cell on "
                                 "demand (bench/lazy.py), because CheckContext builds the whole table eagerly; it is "
                                 "compared with the builder first (engines.lazy_check)"},
         "notes": []}
    say(f"relcheck benchmarks ({R['mode']}) on {R['machine'].get('cpu_model')}, {R['machine']['cores_usable']} cores, "
        f"load {R['load_average']['start']}")
    groups = args.only or (["scots"] if args.scots is not None else list(GROUPS))
    here = sys.modules[__name__]
    for gname in groups:
        {"engines": bench_engines, "synthesis": bench_synthesis, "abstraction": bench_abstraction,
         "observer": bench_observer, "certify": bench_certify, "deployed": bench_deployed,
         "dask": lambda c, r: scaleout.bench_dask(c, r, here),
         "scots": lambda c, r: scots.bench_scots(c, r, here, scots_dir, args.scots_design)}[gname](cfg, R)
        R["load_average"][f"after_{gname}"] = load()
    R["load_average"]["end"] = load()
    R["finished"] = datetime.now(timezone.utc).isoformat(timespec="seconds")
    R["elapsed_s"] = elapsed = time.perf_counter() - T0
    if set(groups) != set(GROUPS):
        R = merge_partial(out / "results.json", R, groups)
    R["targets"] = targets(R) + scaleout.dask_targets(R, here) + scots.scots_targets(R, here)
    (out / "results.json").write_text(json.dumps(R, indent=1, default=str, ensure_ascii=False) + "\n")
    try:
        from bench.plots import plot_all
        R["figures"] = plot_all(R, out)
        (out / "results.json").write_text(json.dumps(R, indent=1, default=str, ensure_ascii=False) + "\n")
    except Exception as e:
        import traceback
        traceback.print_exc()
        R["notes"].append(f"plotting failed: {e}")
    print_targets(R["targets"])
    print(f"\nwrote {out / 'results.json'} and {len(R.get('figures', []))} PNGs in {out} ({elapsed / 60:.1f} min)")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
