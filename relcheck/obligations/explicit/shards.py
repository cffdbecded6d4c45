"""The explicit engine's step checks (Def. 3 and Def. 2, cond. 2) sharded per mode on an
executor whose tasks leave this process (Dask; docs/scaling.md).

The engine visits its groups per mode and input in a fixed order and stops at the first
violation, so a shard is one mode: it carries the design, the options and the relation
overrides (exact data, no solver state), rebuilds the abstraction in the worker, decides
its mode's groups and returns its :class:`~relcheck.obligations.result.Result`.  The
client merges them in mode order into the result one process gives: the first violated
mode's counterexample (replayed in the worker, in exact arithmetic, and checked again here
by its ``replayed`` flag), the unknown groups of the modes before it, or holds when every
mode holds.  A task that fails or whose worker is lost beyond the executor's retries is
*unknown* for the obligation, with the reason, never holds.
"""
from __future__ import annotations

from ..context import CheckContext
from ..result import HOLDS, UNKNOWN, VIOLATED, Result, Timer


def sharded_step(ctx: CheckContext, kind: str, executor, *, role: str, kappa=None, eps_max=None,
                 oid: str) -> Result | None:
    """``kind`` ``"acASR"`` (Def. 3) or ``"acSR"`` (Def. 2) per mode on ``executor``; None
    when sharding does not apply (no executor, one mode, or an executor that runs tasks in
    this process, where the fork workers already share the work)."""
    from ...runtime.executor import ships_tasks
    modes = ctx.design.plant.modes
    if executor is None or len(modes) < 2 or not ships_tasks(executor):
        return None
    kw = {"role": role, "kappa": kappa, "eps_max": eps_max, "oid": oid}
    items = [(ctx.design, ctx.options, dict(ctx.overrides), kind, kw, mi) for mi in range(len(modes))]
    with Timer() as tm:
        parts = executor.map(mode_shard, items)
    return merge_modes(parts, modes, oid, "Def. 3, cond. 2" if kind == "acASR" else "Def. 2, cond. 2", tm.seconds)


def mode_shard(item) -> Result:
    """One mode's groups, in a worker: ``(design, options, overrides, kind, keywords, mode index)``."""
    from .api import explicit_acasr_step, explicit_acsr_step
    design, options, overrides, kind, kw, mi = item
    ctx = CheckContext(design, options, overrides)
    step = explicit_acasr_step if kind == "acASR" else explicit_acsr_step
    return step(ctx, modes=(mi,), **kw)


def merge_modes(parts, modes, oid: str, ref: str, seconds: float) -> Result:
    """The per-mode results (or :class:`~relcheck.runtime.executor.TaskFailed`) merged in
    mode order as one process decides them."""
    from ...runtime.executor import TaskFailed
    unknown, done = [], []
    for mode, r in zip(modes, parts):
        if isinstance(r, TaskFailed):
            unknown.append(f"mode {mode}: the shard failed ({r})")
            continue
        done.append(r)
        if r.verdict == VIOLATED:
            if r.counterexample is None or not r.counterexample.replayed:
                unknown.append(f"mode {mode}: a violation without a replayed counterexample")
                continue
            break
        if r.verdict == UNKNOWN:
            unknown.append(f"mode {mode}: {r.reason}" if r.reason else f"mode {mode}: undecided")
    first = next((r for r in done if r.verdict == VIOLATED and r.counterexample is not None
                  and r.counterexample.replayed), None)
    verdict = VIOLATED if first is not None else (UNKNOWN if unknown else HOLDS)
    details = dict(done[0].details) if done else {}
    for key in ("groups", "distinct_signatures"):
        if done and all(key in r.details for r in done):
            details[key] = sum(r.details[key] for r in done)
    details["shards"] = {"per": "mode", "tasks": len(parts), "failed": sum(isinstance(r, TaskFailed) for r in parts)}
    route = max(done, key=lambda r: r.queries).route if done else ""
    reason = "; ".join(unknown[:3]) if verdict != HOLDS else ""
    if first is not None:
        reason = first.reason
    return Result(oid, ref, "", verdict, seconds, sum(r.queries for r in done), "explicit", route,
                  first.counterexample if first is not None else None, reason, details,
                  [t for r in done for t in r.smt2])
