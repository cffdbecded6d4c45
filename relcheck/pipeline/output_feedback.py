"""The output-feedback stage (Secs. 3–4): the symbolic observer S̃ (Def. 5), the
controller bar-S_C (Defs. 6, 7 and Def. 4 with e(·)) and their obligations
ctrl.nonblocking, thm2.observer, thm3.bold-rc and thm4.closed-loop, in the reachable band.

With workers, independent work overlaps:

1. the observer is closed from its initial states (every o-input);
2. thm2 on those observer states runs in a forked child
   (:class:`relcheck.pipeline.executor.Background`) while this process builds the controller;
3. the controller's refinements (Def. 4) can add observer states: the observer is closed
   again and thm2 checks the new states here; the two parts merge in state order, so the
   verdict and the first counterexample are those of one run over every state;
4. ctrl.nonblocking and thm3 (finite), then thm4's queries in the workers, without
   waiting for the child (the processes share the cores).

With one job the same steps run one after the other.
"""
from __future__ import annotations

from ..obligations.result import Timer


def _thm2_job(key):
    from .executor import shared
    from ..obligations.closed_loop import thm2_parts
    ctx, obs, bids = shared(key)
    with Timer() as tm:
        parts = thm2_parts(ctx, obs, bids)
    return parts, tm.seconds


ORDER = ("ctrl.nonblocking", "thm2.observer", "thm3.bold-rc", "thm4.closed-loop")
FEW = 16          # added observer states checked without the worker pool


def output_feedback(ctx, sc, *, jobs: int = 1, say=None, on_controller=None, executor=None):
    """Build the observer and the controller on ``sc`` and decide their obligations.
    ``on_controller(K)`` is called as soon as the controller is built.  Returns
    ``(controller, {obligation id: Result})`` in the order of :data:`ORDER`."""
    from ..systems.controller import build_controller, make_observer
    from .executor import Background, make_executor
    from ..obligations import closed_loop as cl
    from ..obligations import nonblocking, thm3
    say = say or (lambda *a, **k: None)
    ex = executor or make_executor(jobs)
    obs = make_observer(ctx)
    with Timer() as t_close:
        obs.initial_beliefs()
        obs.close()
    first = range(len(obs.beliefs))
    bg = Background(_thm2_job, "thm2-first", (ctx, obs, first), jobs)
    try:
        if jobs > 1:
            say(f"thm2.observer on {len(first)} observer states (in the background)", stage="closed loop")
        K = build_controller(ctx, sc, observer=obs)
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
            rest = cl.thm2_parts(ctx, obs, added, executor=ex if len(added) > FEW else None)
        # thm4 does not wait for the child: its workers share the cores with it
        say("thm4.closed-loop", stage="closed loop")
        out["thm4.closed-loop"] = cl.thm4_closed_loop(ctx, K, executor=ex)
        say("thm2.observer", stage="closed loop")
        parts, t_first = bg.result()
    except BaseException:
        bg.cancel()
        raise
    out["thm2.observer"] = cl.thm2_result(parts + rest, t_close.seconds + t_first + t_rest.seconds)
    return K, {k: out[k] for k in ORDER}
