"""The Dask benchmarks (issue 17), run by ``python -m bench --only dask``: the per-task
overhead on loopback, certify on a LocalCluster against the fork executor, and a sweep
on 2 workers against one after another (tasks in :mod:`bench.tasks`).  ``h`` is
:mod:`bench.run` (its helpers: run_task, final, say, fmt_s, fig)."""
from __future__ import annotations


def bench_dask(cfg, R, h):
    """Issue 17: the Dask executor's per-task overhead on loopback, certify on a
    LocalCluster of 2 workers against the fork executor, and a sweep of 8 combinations of
    the paper's η' and κ' on 2 workers against one after another."""
    try:
        import distributed  # noqa: F401
    except ImportError:
        R["dask"] = {"status": "skipped", "why": "dask is not installed (pip install 'relcheck[dask]')"}
        h.say("dask: skipped (not installed)")
        return
    D = R.setdefault("dask", {})
    for key, task, cap in (("overhead", {"task": "dask_overhead", "repeat": cfg["repeat"]}, cfg["cap"]),
                           ("certify", {"task": "dask_certify", "repeat": cfg["dask_certify_repeat"]}, cfg["certify_cap"]),
                           ("sweep", {"task": "dask_sweep", "rounds": cfg["dask_sweep_rounds"]}, cfg["certify_cap"] * 3)):
        D[key] = h.final(h.run_task(task, cap))
    o = D["overhead"]
    if o.get("status") == "ok":
        h.say(f"dask per task on loopback: {h.fmt_s(o['empty_per_task_s'])} (empty, pipelined), "
            f"{h.fmt_s(o['round_trip_s'])} (one task, round trip); small SMT tasks "
            f"{h.fmt_s(o['dask_smt_overhead_per_task_s'])} beyond a perfect split ({o['smt_tasks']} tasks of "
            f"{h.fmt_s(o['serial_smt_per_task_s'])})")
    for key in ("certify", "sweep"):
        pt = D[key]
        if pt.get("status") == "ok":
            h.say(f"dask {key}: {pt['ratio']:.2f}× the {'fork executor' if key == 'certify' else 'serial sweep'}"
                  + (f" (fork executor {pt['fork_ratio']:.2f}×)" if "fork_ratio" in pt else "")
                  + (f"; on a running cluster {pt['running_ratio']:.2f}×" if "running_ratio" in pt else ""))
        else:
            h.say(f"dask {key}: {h.fig(pt)}")


def dask_targets(R, h) -> list[dict]:
    D = R.get("dask") or {}
    if not D or D.get("status") == "skipped":
        return []
    out = []
    c, s, o = D.get("certify", {}), D.get("sweep", {}), D.get("overhead", {})
    out.append({"id": "dask.certify", "target": "certify on a LocalCluster (2 workers) ≤ 1.5× the fork executor",
                "figure": f"{c['ratio']:.2f}× ({h.fmt_s(c['dask']['median_s'])} vs {h.fmt_s(c['fork']['median_s'])})"
                if c.get("status") == "ok" else h.fig(c),
                "met": (c["ratio"] <= 1.5) if c.get("status") == "ok" else None,
                "detail": (f"{c['dask']['executor']['tasks']} executor tasks (thm2, thm4, one for the relation obligations "
                           f"and the tightest κ), "
                           f"{c['dask']['executor']['local_tasks']} in the local pool; the LocalCluster's start included; "
                           f"load average {min(c['fork']['loads'] + c['dask']['loads']):.1f}–"
                           f"{max(c['fork']['loads'] + c['dask']['loads']):.1f}")
                if c.get("status") == "ok" and c["dask"].get("executor") else ""})
    out.append({"id": "dask.sweep", "target": "sweep of 8 η'×κ' combinations on 2 workers ≤ 0.6× one after another",
                "figure": f"{s['ratio']:.2f}× ({h.fmt_s(s['dask_s'])} vs {h.fmt_s(s['serial_s'])})"
                if s.get("status") == "ok" else h.fig(s),
                "met": (s["ratio"] <= 0.6 and s["same_rows"]) if s.get("status") == "ok" else None,
                "detail": (f"median of {s['rounds']} interleaved rounds, the LocalCluster's start included; the same jobs on "
                           f"2 forked processes (no scheduler): {s['fork_ratio']:.2f}×, Dask/fork {s['dask_over_fork']:.2f}×; "
                           + (f"on 2 workers of a cluster started before (--scheduler): {s['running_ratio']:.2f}×; "
                              if "running_ratio" in s else "") +
                           f"a job runs {s['job_slowdown_in_parallel']:.2f}× slower when two run at once on this machine; "
                           + (f"the output ends {h.fmt_s(s['output_tail_s']['dask'])} after the command's exit on the "
                              f"LocalCluster ({h.fmt_s(s['output_tail_s']['fork'])} with fork); "
                              if "output_tail_s" in s else "") +
                           f"load average {min(s['loads']):.1f}–{max(s['loads']):.1f}")
                if s.get("status") == "ok" and "fork_ratio" in s else ""})
    out.append({"id": "dask.overhead", "target": "report the per-task overhead (scheduling + transfer) on loopback",
                "figure": f"{h.fmt_s(o['empty_per_task_s'])} per empty task, {h.fmt_s(o['round_trip_s'])} round trip, "
                          f"{h.fmt_s(o['dask_smt_overhead_per_task_s'])} per small SMT task"
                if o.get("status") == "ok" else h.fig(o),
                "met": True if o.get("status") == "ok" else None})
    return out


