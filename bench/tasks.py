"""The benchmark tasks.  Each runs in a fresh worker process (:mod:`bench.worker`) and
emits its results with ``emit`` (one JSON object per call, flushed at once, so that a task
killed by its time cap still hands back what it finished)."""
from __future__ import annotations

import contextlib
import time
from fractions import Fraction as F

from .measure import peak_rss_mb, rss_mb, runs, summary, traced_peak_mb

FAMILIES = ("P", "D2")


def _family(name):
    from .designs import channel_design, paper_scaled
    return {"P": paper_scaled, "D2": channel_design}[name]


def _built(design, name):
    """build_abstraction with its transition table materialised (the library may build the
    table lazily on first use of ``.system``; the timing must include it)."""
    from relcheck.systems.abstraction import build_abstraction
    g = build_abstraction(design, name)
    g.system, g.blocked_pairs          # force the table
    return g


def _kappa(which):
    from .designs import ETA
    return {"eta": ETA, "0.99eta": F(99, 100) * ETA}[which]


# ------------------------------------------------------------------ lazy grid check
def lazy_check(emit, families=FAMILIES, side=30):
    from .lazy import check_against_builder
    out = {}
    for fam in families:
        out[fam] = check_against_builder(_family(fam)(side))
    emit({"pairs_compared": out, "side": side})


# --------------------------------------------------------------- symbolic c.acasr.step
def sym_step(emit, family, side, kappa, repeat=3, budget=30.0, timeout_s=600.0):
    """c.acasr.step with the symbolic engine on a side × side c-lattice (lazy grid)."""
    from relcheck.obligations.def3 import acasr_step
    from .lazy import lazy_context
    design = _family(family)(side)
    k = _kappa(kappa)

    def once():
        ctx = lazy_context(design, timeout_s=timeout_s)
        return acasr_step(ctx, kappa=k)
    extra = {}
    if side * side <= 10 ** 4:     # small lattices: how many (state, input) pairs are enabled at all
        from relcheck.systems.abstraction import build_abstraction
        extra["enabled_pairs"] = int(build_abstraction(design, "c").system.enabled_matrix().sum())
    emit({"started": time.time()})
    w, c, r = runs(once, repeat, budget)
    emit({**summary(w, c), **extra, "verdict": r.verdict, "queries": r.queries, "reason": r.reason,
          "counterexample": r.counterexample.summary if r.counterexample else None,
          "cells": side * side, "states": side * side * len(design.plant.modes), "peak_rss_mb": peak_rss_mb()})


def sym_tightest(emit, family, side, repeat=1, budget=30.0, timeout_s=600.0):
    """tightest_kappa(ctx, 'c') on a lazy grid: the explicit closed form is unavailable
    (no table), so the library takes its symbolic route (z3 Optimize per piece)."""
    from relcheck.obligations.tightest import tightest_kappa
    from .lazy import lazy_context
    design = _family(family)(side)

    def once():
        return tightest_kappa(lazy_context(design, timeout_s=timeout_s), "c")
    emit({"started": time.time()})
    w, c, r = runs(once, repeat, budget)
    emit({**summary(w, c), "kappa": r.get("tightest_kappa_text"), "route": r.get("route"),
          "confirmation": r.get("confirmation"), "cells": side * side, "peak_rss_mb": peak_rss_mb()})


# ------------------------------------------------------------------- explicit engine
def explicit(emit, family, side, ops=("proof", "cex", "tightest_closed", "tightest_auto"),
             repeat=3, budget=30.0, timeout_s=600.0):
    """Build the c-abstraction once (timed), then run the explicit engine's checks on it.
    ``tightest_auto`` is the library's ``tightest_kappa`` (closed form + symbolic
    confirmation queries at κ* and κ* − 10⁻¹²)."""
    from relcheck.obligations.context import CheckContext, Options
    from relcheck.obligations.explicit import explicit_acasr_step, explicit_tightest_kappa
    from relcheck.obligations.tightest import tightest_kappa
    design = _family(family)(side)
    base = rss_mb()
    ctx = CheckContext(design, Options(timeout_s=timeout_s))
    t0 = time.perf_counter()
    grids = {n: _built(design, n) for n in sorted({design.relations[r].abstraction for r in ("c", "o")})}
    tb = time.perf_counter() - t0
    ctx.__dict__["grids"] = grids
    g = grids["c"].system
    emit({"op": "build", "median_s": tb, "n": 1, "wall_s": [tb], "cells": side * side, "states": g.n_states,
          "transitions": g.n_transitions, "enabled_pairs": int(g.enabled_matrix().sum()),
          "rss_growth_mb": peak_rss_mb() - base})
    for op in ops:
        emit({"op": op, "started": time.time()})
        if op == "proof":
            fn = lambda: explicit_acasr_step(ctx, kappa=_kappa("eta"))
        elif op == "cex":
            fn = lambda: explicit_acasr_step(ctx, kappa=_kappa("0.99eta"))
        elif op == "tightest_closed":
            fn = lambda: explicit_tightest_kappa(ctx, "c")
        else:
            fn = lambda: tightest_kappa(ctx, "c")
        w, c, r = runs(fn, repeat, budget)
        info = {}
        if op in ("proof", "cex"):
            info = {"verdict": r.verdict, "route": r.route, "queries": r.queries, "reason": r.reason}
        elif op == "tightest_closed":
            info = {"kappa": str(r[0]), "attained": r[1]}
        else:
            info = {"kappa": r.get("tightest_kappa_text"), "route": r.get("route"), "confirmation": r.get("confirmation")}
        emit({"op": op, **summary(w, c), **info, "peak_rss_mb": peak_rss_mb()})


# --------------------------------------------------------------- abstraction building
def abstraction(emit, kind, side=None, shape=None, repeat=3, budget=30.0):
    """build_abstraction(design, 'c'): kind 'P' (the paper's 4-mode plant, side × side
    c-lattice) or 'dcdc' (one-mode affine plant on a shape[0] × shape[1] lattice, 2 inputs)."""
    from .designs import diag_design, paper_scaled
    design = paper_scaled(side) if kind == "P" else diag_design(shape=tuple(shape))
    base = rss_mb()
    w, c, g = runs(lambda: _built(design, "c"), repeat, budget)
    rss = peak_rss_mb() - base
    sysm = g.system
    info = {"cells": g.ncells, "states": sysm.n_states, "inputs": sysm.n_inputs, "transitions": sysm.n_transitions,
            "blocked_pairs": g.blocked_pairs}
    del g, sysm
    peak, _ = traced_peak_mb(lambda: _built(design, "c"))
    emit({**summary(w, c), **info, "tracemalloc_peak_mb": peak, "rss_growth_mb": rss})


# ------------------------------------------------------------------------ synthesis
def synthesis(emit, shape_kind, shape, repeat=5, budget=30.0):
    """Random SCOTS-shaped game: 'dcdc' (safety) or 'vehicle' (reach-avoid).  Times: the
    predecessor lists (Game) on a fresh system, the fixed point with the Game built
    (repeated), and the full call on a fresh system (Game + fixed point)."""
    import numpy as np
    from relcheck.synthesis.fixpoints import Game, reach_avoid, safety
    from relcheck.systems.finite import FiniteSystem
    from .randsys import dcdc_like, vehicle_like
    t0 = time.perf_counter()
    if shape_kind == "dcdc":
        sysm, safe = dcdc_like(tuple(shape))
        target = None
        solve = lambda s: safety(s, safe)
    else:
        sysm, safe, target = vehicle_like(tuple(shape))
        solve = lambda s: reach_avoid(s, safe, target)
    tgen = time.perf_counter() - t0

    def fresh():
        return FiniteSystem(sysm.n_states, sysm.n_inputs, sysm.initial, sysm.src, sysm.inp, sysm.dst)
    info = {"states": sysm.n_states, "inputs": sysm.n_inputs, "transitions": sysm.n_transitions,
            "generate_s": tgen, "safe": int(np.count_nonzero(safe)),
            "target": None if target is None else int(np.count_nonzero(target))}
    # full call on a fresh system (Game + fixed point)
    wf, cf, r = runs(solve, repeat, budget, setup=fresh)
    # Game alone, and the fixed point with the Game cached
    wg, cg, _ = runs(Game.of, repeat, budget, setup=fresh)
    s = fresh()
    Game.of(s)
    ws, cs, r = runs(lambda: solve(s), repeat, budget)
    base = rss_mb()
    peak, _ = traced_peak_mb(solve, setup=fresh)
    emit({**info, "full": summary(wf, cf), "game": summary(wg, cg), "solve": summary(ws, cs),
          "median_s": summary(wf, cf)["median_s"], "winning": r.n_winning, "iterations": r.iterations,
          "tracemalloc_peak_mb": peak, "rss_growth_mb": peak_rss_mb() - base,
          "array_mb": (sysm.src.nbytes + sysm.inp.nbytes + sysm.dst.nbytes) / 2 ** 20})


def paper_synthesis(emit, repeat=10, budget=10.0):
    """synthesize_spec on the paper's Ŝ (fresh system each time, so the Game is built),
    and build_sc."""
    from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
    from .designs import paper
    d = paper()
    spec = d.controller.specification
    mk = lambda: _built(d, "c")
    w, c, res = runs(lambda g: synthesize_spec(g, spec), repeat, budget, setup=mk)
    g = mk()
    res = synthesize_spec(g, spec)
    wb, cb, sc = runs(lambda: build_sc(g, res), repeat, budget)
    emit({**summary(w, c), "kind": spec.kind, "states": g.system.n_states, "transitions": g.system.n_transitions,
          "winning": res.n_winning, "realisable": res.realisable, "build_sc": summary(wb, cb), "sc_states": sc.n_states})


def paper_obligations(emit, repeat=7):
    """The relation obligations of the paper's design as ``relcheck check`` runs them
    (run_obligations, default options), in one warm process: each obligation's median."""
    import statistics
    from relcheck.obligations.catalogue import run_obligations
    from relcheck.obligations.context import CheckContext
    from .designs import paper
    d = paper()
    ctx = CheckContext(d)
    ctx.grids
    per: dict = {}
    verdicts = {}
    for _ in range(repeat + 1):          # the first run warms the imports and caches: dropped
        res = run_obligations(ctx)
        for r in res:
            per.setdefault(r.id, []).append(r.seconds)
            verdicts[r.id] = r.verdict
    obs = [{"id": k, "verdict": verdicts[k], "median_s": statistics.median(v[1:]), "n": len(v) - 1} for k, v in per.items()]
    emit({"obligations": obs, "median_s": max(o["median_s"] for o in obs)})    # the slowest one


# ------------------------------------------------------------ observer and controller
def observer(emit, o_eta, repeat=1, budget=60.0):
    """Observer + output-feedback controller of the paper's design with the o-grid η
    changed (κ' = η'), and their obligations (ctrl.nonblocking, thm2, thm3, thm4 in the
    band), through relcheck.pipeline.output_feedback as certify runs them.  Ŝ_C is synthesised
    first (untimed here).  One process, then (repeat > 1) the CLI's default workers."""
    from relcheck.obligations.def2 import acsr_step
    from relcheck.obligations.context import CheckContext, Options
    from relcheck.pipeline.output_feedback import output_feedback
    from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
    from .designs import o_grid_design
    d = o_grid_design(F(o_eta))

    def once(jobs):
        ctx = CheckContext(d, Options(timeout_s=600))
        cg = ctx.relation("c").grid
        ctx.relation("o").grid.system
        sc = build_sc(cg, synthesize_spec(cg, d.controller.specification))
        t0 = time.perf_counter()
        K, res = output_feedback(ctx, sc, jobs=jobs)
        row = {"total": time.perf_counter() - t0, "build_controller": K.seconds}
        row.update({k: r.seconds for k, r in res.items()})
        return K, res, sc, row

    rows = []
    for i in range(max(1, repeat)):
        if i == 0:
            ctx = CheckContext(d, Options(timeout_s=600))
            og = ctx.relation("o").grid
            ostep = acsr_step(ctx)
            emit({"o_states": og.system.n_states, "o_transitions": og.system.n_transitions,
                  "o_acsr_step": ostep.verdict, "o_acsr_step_s": ostep.seconds})
        K, res, sc, row = once(1)
        rows.append(row)
        obs_used = sorted({b for _, b in K.states})
        emit({"run": i, **row, "verdicts": {k: r.verdict for k, r in res.items()},
              "queries": {k: r.queries for k, r in res.items()}, "observer_states": len(obs_used),
              "observer_states_built": len(K.observer.beliefs), "controller_states": len(K.states),
              "sc_states": sc.n_states, "o_states": og.system.n_states})
        if sum(r["total"] for r in rows) > budget:
            break
    if repeat > 1:
        # with the CLI's default workers: thm2 overlaps the controller build, thm4 in workers
        from relcheck.runtime.executor import default_jobs
        jobs = default_jobs()
        par = sorted((once(jobs)[3] for _ in range(3)), key=lambda r: r["total"])
        emit({"parallel_jobs": jobs, "parallel_total_s": par[1]["total"],      # the median run
              "parallel_runs_s": [r["total"] for r in par], "parallel": par[1]})
    import statistics
    med = {k: statistics.median(r[k] for r in rows) for k in rows[0]}
    emit({"median": med, "n": len(rows), "median_s": med["total"], "peak_rss_mb": peak_rss_mb()})


# ------------------------------------------------------------ the deployed controller
def deployed(emit, design="mizoguchi-ushio-2016", repeat=5, budget=60.0):
    """The deployable controller (issue 16) inside certify (one process, ``jobs=1``): the
    time of determinise + minimise + merge, thm4.deployed and ctrl.nonblocking.deployed
    against certify's total, the sizes, and the C export's footprint (``size`` of the
    object file compiled with ``cc -Os``, when a compiler is there)."""
    import shutil
    import statistics
    import subprocess
    import tempfile
    from pathlib import Path
    from relcheck.io.c_export import footprint, write_deployed
    from relcheck.io.loader import load_design
    from relcheck.pipeline.certify import certify
    rows, cert = [], None
    for i in range(max(1, repeat)):
        t0 = time.perf_counter()
        cert = certify(load_design(design), tightest=False, jobs=1)
        total = time.perf_counter() - t0
        K = cert.controller
        r4, nb = cert.result("thm4.deployed"), cert.result("ctrl.nonblocking.deployed")
        row = {"certify_s": total, "deploy_s": K.deploy_stats["seconds"], "thm4_deployed_s": r4.seconds,
               "nonblocking_deployed_s": nb.seconds, "thm4_closed_loop_s": cert.result("thm4.closed-loop").seconds}
        row["overhead_s"] = row["deploy_s"] + row["thm4_deployed_s"] + row["nonblocking_deployed_s"]
        row["overhead_fraction"] = row["overhead_s"] / total
        rows.append(row)
        emit({"run": i, **row})
        if sum(r["certify_s"] for r in rows) > budget:
            break
    K = cert.controller
    D = K.deployed
    med = {k: statistics.median(r[k] for r in rows) for k in rows[0]}
    out = {"median": med, "n": len(rows), "median_s": med["overhead_s"], "verdict": cert.verdict,
           "sizes": {"permissive": len(K.states), "determinised": len(K.det.states), "hopcroft": D.hopcroft_states,
                     "deployed": D.n_states},
           "heuristic": K.deploy_stats, "thm4_deployed": cert.result("thm4.deployed").details,
           "thm4_deployed_queries": cert.result("thm4.deployed").queries, "footprint": footprint(D)}
    cc = shutil.which("cc")
    if cc:
        d = Path(tempfile.mkdtemp(prefix="relcheck-bench-c-"))
        try:
            write_deployed(D, d)
            subprocess.run([cc, "-std=c99", "-Os", "-c", str(d / "controller.c"), "-o", str(d / "c.o")], check=True)
            sz = subprocess.run(["size", str(d / "c.o")], capture_output=True, text=True)
            if sz.returncode == 0:
                text, data, bss = (int(x) for x in sz.stdout.splitlines()[1].split()[:3])
                out["object_size"] = {"text": text, "data": data, "bss": bss, "compiler": cc, "flags": "-std=c99 -Os"}
        finally:
            shutil.rmtree(d, ignore_errors=True)
    emit(out)


TASKS = {f.__name__: f for f in (lazy_check, sym_step, sym_tightest, explicit, abstraction, synthesis,
                                 paper_synthesis, paper_obligations, observer, deployed)}



# ------------------------------------------------------------------ Dask (issue 17)
def _noop(x):
    return x


def _small_smt_tasks(copies=3):
    """The real SMT shards of certify-small (relation checks, thm2, thm4: 2–6 KB scripts),
    ``copies`` times over: small tasks, as the closed-loop shards are."""
    import re
    from pathlib import Path
    from relcheck.io.loader import load_design
    from relcheck.obligations.context import Options
    from relcheck.pipeline.certify import certify
    from relcheck.smt.task import SmtTask
    d = load_design(Path(__file__).resolve().parent.parent / "tests" / "designs" / "cases" / "certify-small.toml")
    cert = certify(d, Options(keep_smt2=True), tightest=False, jobs=1)
    scripts = [t for r in cert.results for t in r.smt2]
    return [SmtTask(f"s{c}-{i}", t, tuple(re.findall(r"\(declare-(?:fun|const) (\S+)", t)))
            for c in range(copies) for i, t in enumerate(scripts)]


def dask_overhead(emit, workers=2, n_empty=200, repeat=5, budget=20.0):
    """The per-task overhead of the Dask executor on loopback (a LocalCluster: client,
    scheduler and worker processes talk TCP over 127.0.0.1): empty tasks (scheduling and
    transfer only), one-task round trips, and small SMT tasks against the same tasks solved
    in this process; the fork executor (a pool per map) for comparison."""
    import statistics
    from relcheck.runtime.executor import ForkExecutor, make_executor
    from relcheck.smt.task import solve_tasks
    smt = _small_smt_tasks()
    sizes = sorted(len(t.script) for t in smt)
    w, c, serial = runs(lambda: solve_tasks(None, smt), repeat, budget)
    out = {"workers": workers, "smt_tasks": len(smt), "script_bytes_median": sizes[len(sizes) // 2],
           "serial_smt_s": statistics.median(w)}
    with make_executor(workers, kind="dask") as ex:
        ex.map(_noop, range(4 * workers))                  # warm: the workers' imports
        solve_tasks(ex, smt[:4 * workers])
        w, c, _ = runs(lambda: ex.map(_noop, range(n_empty)), repeat, budget)
        out["empty_tasks"] = n_empty
        out["empty_per_task_s"] = statistics.median(w) / n_empty
        w, c, _ = runs(lambda: ex.map(_noop, [0]), max(repeat, 20), budget)
        out["round_trip_s"] = statistics.median(w)
        w, c, answers = runs(lambda: solve_tasks(ex, smt), repeat, budget)
        out["dask_smt_s"] = statistics.median(w)
        w, c, _ = runs(lambda: solve_tasks(ex, smt, batch=10), repeat, budget)
        out["dask_smt_batch10_s"] = statistics.median(w)
        out["same_answers"] = [a.decision() for a in answers] == [a.decision() for a in serial]
        out["executor"] = ex.describe()
    fx = ForkExecutor(workers)
    w, c, _ = runs(lambda: fx.map(_noop, range(n_empty)), repeat, budget)
    out["fork_empty_per_task_s"] = statistics.median(w) / n_empty
    w, c, _ = runs(lambda: solve_tasks(fx, smt), repeat, budget)
    out["fork_smt_s"] = statistics.median(w)
    n = len(smt)
    # beyond a perfect split of the serial work over the workers, per task
    out["dask_smt_overhead_per_task_s"] = (out["dask_smt_s"] - out["serial_smt_s"] / workers) / n
    out["serial_smt_per_task_s"] = out["serial_smt_s"] / n
    emit({**out, "median_s": out["empty_per_task_s"], "n": repeat})


# the README's worker settings ("A cluster" in docs/distributed.md): as a user starts them
CLUSTER_ENV = {"DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED": "False", "DASK_DISTRIBUTED__ADMIN__TICK__INTERVAL": "1s",
               "DASK_DISTRIBUTED__ADMIN__SYSTEM_MONITOR__INTERVAL": "2s",
               "DASK_DISTRIBUTED__WORKER__MEMORY__MONITOR_INTERVAL": "1s"}


@contextlib.contextmanager
def running_cluster(workers=2):
    """``dask scheduler`` and ``dask worker`` processes on 127.0.0.1, started as a user
    starts them (the README's settings), before the runs that use them; stopped after.
    Yields the scheduler's address."""
    import json
    import os
    import signal
    import subprocess
    import sys
    import tempfile
    from pathlib import Path
    dask_cmd = str(Path(sys.executable).parent / "dask")
    procs = []
    with tempfile.TemporaryDirectory() as d:
        sfile = Path(d) / "scheduler.json"
        env = {**os.environ, **CLUSTER_ENV}

        def start(*args):
            procs.append(subprocess.Popen([dask_cmd, *args], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                          cwd=d, env=env, start_new_session=True))
        try:
            start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(sfile))
            end = time.monotonic() + 120
            while not sfile.exists() or not sfile.read_text().strip():
                if time.monotonic() > end or procs[0].poll() is not None:
                    raise RuntimeError("dask scheduler did not start")
                time.sleep(0.05)
            address = json.loads(sfile.read_text())["address"]
            start("worker", address, "--host", "127.0.0.1", "--nthreads", "1", "--nworkers", str(workers),
                  "--no-dashboard", "--local-directory", d)
            import distributed
            with distributed.Client(address, timeout="60s", set_as_default=False) as c:
                c.wait_for_workers(workers, timeout=120)
            yield address
        finally:
            for p in procs:
                for sig in (signal.SIGTERM, signal.SIGKILL):
                    if p.poll() is None:
                        os.killpg(p.pid, sig)
                        try:
                            p.wait(timeout=15)
                        except subprocess.TimeoutExpired:
                            pass


def _run_read(cmd, timeout):
    """Run ``cmd`` with its stdout and stderr read through pipes, as a script or CI reads
    them: ``(the completed process, the seconds from its exit to the end of its output)``."""
    import subprocess
    import threading
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    exited = []
    waiter = threading.Thread(target=lambda: (p.wait(), exited.append(time.perf_counter())), daemon=True)
    waiter.start()
    try:
        out, err = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        p.communicate()
        raise
    eof = time.perf_counter()
    waiter.join()
    return subprocess.CompletedProcess(cmd, p.returncode, out, err), max(0.0, eof - exited[0])


def dask_sweep(emit, workers=2, rounds=3):
    """``relcheck sweep`` of 8 combinations of the paper's η' (abstractions.o.eta) and κ'
    (relations.o.kappa), each run a fresh process as a user runs it: one after another
    (``--executor serial``), on ``workers`` forked processes (``fork``), on a LocalCluster
    of ``workers`` (``dask``, its start included) and on a cluster of ``workers`` started
    before the runs (``dask-running``: ``--scheduler``, as the README starts one), the four
    interleaved round by round so that they see the same machine, in an order that rotates
    from one round to the next (none always follows the same one).  The fork executor's
    ratio is this machine's ceiling for any executor: the same jobs in ``workers``
    processes with no scheduler between them."""
    import json
    import statistics
    import subprocess
    import sys
    import tempfile
    from .machine import load
    sets = ["--set", "abstractions.o.eta=0.05,0.04", "--set", "relations.o.kappa=0.05,0.06,0.08,0.1"]
    walls = {"serial": [], "fork": [], "dask": [], "dask-running": []}
    job_s, loads, rows, executor = {k: [] for k in walls}, [], {}, None
    tails = {k: [] for k in walls}
    kinds = list(walls)
    with running_cluster(workers) as address:
        for r in range(rounds):
            for kind in kinds[r % len(kinds):] + kinds[:r % len(kinds)]:
                how = ["--executor", "dask", "--scheduler", address] if kind == "dask-running" else ["--executor", kind]
                with tempfile.TemporaryDirectory() as d:
                    loads.append(load()[0])
                    t0 = time.perf_counter()
                    p, tail = _run_read([sys.executable, "-m", "relcheck.cli", "sweep", *sets, *how,
                                         "--jobs", str(workers), "--quiet", "--out", f"{d}/o"], timeout=900)
                    walls[kind].append(time.perf_counter() - t0)
                    tails[kind].append(tail)
                    if p.returncode not in (0, 1, 3):
                        raise RuntimeError(p.stderr[-2000:])
                    with open(f"{d}/o/sweep.json") as f:
                        doc = json.load(f)
                job_s[kind].append(sum(r["seconds"] or 0 for r in doc["rows"]))
                rows.setdefault(kind, [{k: v for k, v in r.items() if k != "seconds"} for r in doc["rows"]])
                executor = doc["executor"] if kind == "dask" else executor
                emit({"kind": kind, "wall_s": walls[kind][-1], "job_seconds": job_s[kind][-1]})
    med = {k: statistics.median(v) for k, v in walls.items()}
    emit({"serial_s": med["serial"], "dask_s": med["dask"], "fork_s": med["fork"], "running_s": med["dask-running"],
          "walls_s": walls, "ratio": med["dask"] / med["serial"], "fork_ratio": med["fork"] / med["serial"],
          "running_ratio": med["dask-running"] / med["serial"], "dask_over_fork": med["dask"] / med["fork"],
          # how much slower one job runs when `workers` run at once (the machine, not the executor)
          "job_slowdown_in_parallel": statistics.median(job_s["fork"]) / statistics.median(job_s["serial"]),
          "combinations": len(rows["serial"]), "workers": workers, "rounds": rounds, "loads": loads,
          "same_rows": all(v == rows["serial"] for v in rows.values()),
          # from the command's exit to the end of its output (the pipes closed by every
          # process that holds them: a LocalCluster's forkserver too)
          "output_tail_s": {k: statistics.median(v) for k, v in tails.items()},
          "executor": executor, "median_s": med["dask"], "n": rounds})


def dask_certify(emit, workers=2, name="mizoguchi-ushio-2016", repeat=3):
    """``relcheck certify`` (cold, a fresh process) with the fork executor and with
    ``--executor dask`` on a LocalCluster of ``workers`` (its start included), the two
    interleaved run by run so that both see the same load (the machine is shared), the
    first of each pair alternating."""
    import json
    import statistics
    import subprocess
    import sys
    import tempfile
    from .machine import load
    out = {kind: {"walls_s": [], "loads": []} for kind in ("fork", "dask")}
    pair = (("fork", ["--jobs", str(workers)]), ("dask", ["--executor", "dask", "--jobs", str(workers)]))
    for r in range(repeat):
        for kind, extra in pair[::-1] if r % 2 else pair:
            with tempfile.TemporaryDirectory() as d:
                out[kind]["loads"].append(load()[0])
                t0 = time.perf_counter()
                p = subprocess.run([sys.executable, "-m", "relcheck.cli", "certify", name, "--quiet", "--out",
                                    f"{d}/o", *extra], capture_output=True, text=True, timeout=600)
                out[kind]["walls_s"].append(time.perf_counter() - t0)
                if p.returncode not in (0, 1, 3):
                    raise RuntimeError(p.stderr[-2000:])
                with open(f"{d}/o/report.json") as f:
                    rep = json.load(f)
            out[kind].update(verdict=rep["verdict"], executor=rep["extra"].get("executor"))
    for kind in out:
        out[kind]["median_s"] = statistics.median(out[kind]["walls_s"])
    out["ratio"] = out["dask"]["median_s"] / out["fork"]["median_s"]
    emit({**out, "median_s": out["dask"]["median_s"], "n": repeat})


TASKS.update({f.__name__: f for f in (dask_overhead, dask_sweep, dask_certify)})

from .scots import TASKS as _SCOTS_TASKS  # noqa: E402  (the side by side with SCOTS, issue 13)

TASKS.update(_SCOTS_TASKS)
