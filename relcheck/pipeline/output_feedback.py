"""The output-feedback stage (Secs. 3–4): the symbolic observer S̃ (Def. 5), the
controller bar-S_C (Defs. 6, 7 and Def. 4 with e(·)) and their obligations
ctrl.nonblocking, thm2.observer, thm3.bold-rc and thm4.closed-loop, in the reachable band.

With workers, independent work overlaps:

1. the observer is closed from its initial states (every o-input);
2. thm2 on those observer states runs in a forked child
   (:class:`relcheck.runtime.executor.Background`) while this process builds the controller;
3. the controller's refinements (Def. 4) can add observer states: the observer is closed
   again and thm2 checks the new states here; the two parts merge in state order, so the
   verdict and the first counterexample are those of one run over every state;
4. ctrl.nonblocking and thm3 (finite), then thm4's queries in the workers, without
   waiting for the child (the processes share the cores);
5. the deployable controller (determinised right after the controller is built, since it
   may add observer states that step 3 then covers): thm4.deployed and
   ctrl.nonblocking.deployed (docs/deployment.md).

With one job the same steps run one after the other.  On an executor whose tasks leave
this process (Dask) nothing is forked: step 2 is one task that carries the design to a
worker, builds the same observer there (its states' fingerprint is compared with this
one's) and decides thm2 on its states while this process builds the controller; the
states step 3 adds are sent as shards from a helper thread while this one sends thm4's
(the client mostly waits on the cluster; the obligations only read the built observer
and controller).
"""
from __future__ import annotations

from ..obligations.result import Timer


def _thm2_job(key):
    from ..runtime.executor import shared
    ctx, obs, bids = shared(key)
    return _thm2_timed(ctx, obs, bids)


def _thm2_timed(ctx, obs, bids, executor=None):
    from ..obligations.thm2 import thm2_parts
    with Timer() as tm:
        parts = thm2_parts(ctx, obs, bids, executor=executor)
    return parts, tm.seconds


def _first_observer(ctx):
    """The observer closed from its initial states (step 1), as the client and a worker
    build it, and its states' fingerprint."""
    from ..systems.controller import make_observer
    obs = make_observer(ctx)
    with Timer() as t_close:
        obs.initial_beliefs()
        obs.close()
    return obs, tuple(tuple(sorted(b)) for b in obs.beliefs), t_close.seconds


def thm2_first_task(item) -> tuple:
    """In a Dask worker (step 2 there): ``(design, options, overrides, (start, stop))`` in;
    the observer built from them as the client builds it, thm2 on its states start…stop−1;
    ``(the states' fingerprint, the parts, seconds)`` out."""
    from ..obligations.context import CheckContext
    design, options, overrides, (start, stop) = item
    ctx = CheckContext(design, options, overrides)
    obs, fingerprint, t_close = _first_observer(ctx)
    parts, seconds = _thm2_timed(ctx, obs, range(start, min(stop, len(obs.beliefs))))
    return fingerprint, parts, t_close + seconds


def _first_parts(got: list, fingerprint, ctx, obs, first, ex) -> tuple:
    """thm2's parts for the first observer states from the answers of
    :func:`thm2_first_task`, in state order: a failed task is unknown with the reason; a
    worker whose observer is not this one's (never seen: the construction is
    deterministic) is not trusted, and those states are decided here."""
    from ..runtime.executor import TaskFailed
    parts, seconds = [], 0.0
    for g in got:
        if isinstance(g, TaskFailed):
            parts.append((0, [f"thm2 on the first {len(first)} observer states: a task failed: {g}"], None, []))
        elif g[0] != fingerprint:
            return _thm2_timed(ctx, obs, first, ex)
        else:
            parts += g[1]
            seconds = max(seconds, g[2])
    return parts, seconds


ORDER = ("ctrl.nonblocking", "thm2.observer", "thm3.bold-rc", "thm4.closed-loop", "thm4.deployed",
         "ctrl.nonblocking.deployed")
FEW = 16          # added observer states checked without the worker pool


def output_feedback(ctx, sc, *, jobs: int = 1, say=None, on_controller=None, executor=None):
    """Build the observer and the controller on ``sc`` and decide their obligations.
    ``on_controller(K)`` is called as soon as the controller is built.  Returns
    ``(controller, {obligation id: Result})`` in the order of :data:`ORDER`."""
    from ..systems.controller import build_controller
    from ..runtime.executor import Background, Threaded, chunks, make_executor, ships_tasks
    from ..obligations import thm2, thm4
    from ..obligations import nonblocking, thm3
    say = say or (lambda *a, **k: None)
    ex = executor or make_executor(jobs)
    obs, fingerprint, t_close = _first_observer(ctx)
    first = range(len(obs.beliefs))
    shards = ships_tasks(ex)
    # step 2 on Dask: a task that builds the same observer in a worker (sent once the cluster is up)
    task = ex.submit(thm2_first_task, [(ctx.design, ctx.options, dict(ctx.overrides), (r.start, r.stop))
                                       # one worker left for the relation obligations' task
                                       for r in chunks(len(first), max(1, ex.jobs - 1))]) if shards else None
    bg = None if shards else Background(_thm2_job, "thm2-first", (ctx, obs, first), jobs)
    try:
        if jobs > 1 or shards:
            say(f"thm2.observer on {len(first)} observer states ({'a task on the cluster' if shards else 'in the background'})",
                stage="closed loop")
        K = build_controller(ctx, sc, observer=obs)
        _deploy(ctx, K, say)       # before the observer is closed again: it may add observer states
        if on_controller is not None:
            on_controller(K)
        out = {}
        say("ctrl.nonblocking", stage="closed loop")
        out["ctrl.nonblocking"] = nonblocking.ctrl_nonblocking(ctx, K)
        say("thm3.bold-rc", stage="closed loop")
        out["thm3.bold-rc"] = thm3.thm3_bold_rc(ctx, K)
        with Timer() as t_rest:
            obs.close()            # the states the controller's refinements added; a few are
            # checked here at once (a worker pool would cost more than they do)
            added = range(len(first), len(obs.beliefs))
            rest = [] if shards else thm2.thm2_parts(ctx, obs, added, executor=ex if len(added) > FEW else None)
        if shards:                 # the added states' shards, sent from a thread while thm4's are built here
            bg = Threaded(lambda: _thm2_timed(ctx, obs, added, ex))
        # thm4 does not wait for the child: its workers share the cores with it
        say("thm4.closed-loop", stage="closed loop")
        out["thm4.closed-loop"] = thm4.thm4_closed_loop(ctx, K, executor=ex)
        if K.deployed is not None:
            from ..obligations import deployed as dep
            say("thm4.deployed", stage="closed loop")
            out["thm4.deployed"] = dep.thm4_deployed(ctx, K, K.det, K.deployed, out["thm4.closed-loop"], executor=ex)
            out["thm4.deployed"].details["deploy"] = K.deploy_stats
            out["ctrl.nonblocking.deployed"] = dep.ctrl_nonblocking_deployed(ctx, K.det, K.deployed)
        say("thm2.observer", stage="closed loop")
        parts, t_first = bg.result()
        if shards:                 # the first states' parts come first (state order)
            rest, (parts, t_first) = parts, _first_parts(task.result(), fingerprint, ctx, obs, first, ex)
    except BaseException:
        for helper in (bg, task):
            if helper is not None:
                helper.cancel()
        raise
    out["thm2.observer"] = thm2.thm2_result(parts + rest, t_close + t_first + t_rest.seconds)
    return K, {k: out[k] for k in ORDER if k in out}


def _deploy(ctx, K, say):
    """The deployable controller (docs/deployment.md) when the belief game is won:
    ``K.det`` (M_det), ``K.deployed`` (D) and ``K.deploy_stats``; None when it is lost."""
    K.det = K.deployed = None
    K.deploy_stats = {}
    if K.game_won:
        from ..systems.deployed import deploy
        say("determinise and minimise", stage="closed loop")
        K.det, K.deployed, K.deploy_stats = deploy(K, ctx.design)
