"""The relation obligations beside the certify pipeline: the catalogue (Defs. 2, 3, the
output condition, the side assumptions) and the tightest κ.  Nothing later in the
pipeline needs them until Thm. 1 (the synthesis, the observer and the controller do
not), so they run while the controller is built:

- with the fork executor, in a forked child (:class:`relcheck.runtime.executor.Background`);
- on Dask, as one task that carries its own inputs (the design, the options, the
  relation overrides: exact data) to a worker, sent as soon as the cluster is up; the
  explicit engine's per-mode shards are its sub-tasks on the same cluster
  (:func:`relcheck.runtime.dask_executor.from_task`), the tightest κ's search runs in
  the task (one confirmation after another: a round trip each would cost more).  A task that
  fails makes every relation obligation unknown with the reason, never holds;
- serially (``jobs`` = 1), in this process, at once.

:meth:`Relations.join` puts their results first in ``cert.results``.
"""
from __future__ import annotations

from ..obligations.catalogue import CATALOGUE, run_obligations
from ..obligations.result import UNKNOWN, Result


def _relations_job(key):
    """The relation obligations (the catalogue) and, when asked, the tightest κ."""
    from ..runtime.executor import shared
    from ..obligations.tightest import tightest_parameters
    ctx, tightest, progress = shared(key)
    results = run_obligations(ctx, progress=progress)
    return results, (tightest_parameters(ctx) if tightest else {})


def relations_task(item) -> tuple:
    """In a Dask worker: ``(design, options, overrides, tightest)`` in, ``(results, the
    tightest parameters, the sub-tasks sent)`` out."""
    from ..obligations.context import CheckContext
    from ..obligations.tightest import tightest_parameters
    from ..runtime.dask_executor import from_task
    design, options, overrides, tightest = item
    ctx = CheckContext(design, options, overrides)
    with from_task() as ex:
        ctx.executor = ex                  # the explicit engine's per-mode shards
        results = run_obligations(ctx)
    # the tightest κ here, in the task: its search asks one confirmation after another, each
    # far cheaper than a round trip to the scheduler (the paper: the task takes 0.5 s, and
    # 1.5 s with its 50 confirmations as sub-tasks)
    ctx.executor = None
    params = tightest_parameters(ctx) if tightest else {}
    return results, params, ex.tasks


class Relations:
    """The relation obligations and the tightest κ while the pipeline goes on (see the
    module docstring): :meth:`send` starts them, :meth:`join` waits and puts their
    results first, :meth:`cancel` stops them."""

    def __init__(self, cert, tightest, jobs, say, executor=None):
        self.cert, self.tightest, self.say, self.done = cert, tightest, say, False
        self.ex, self.bg, self.task = executor, None, None
        if executor is None:
            from ..runtime.executor import Background
            # in a child too: its lines (stage "obligations", the same clock) interleave with ours
            progress = (lambda i: say(i, stage="obligations"))
            self.bg = Background(_relations_job, "relations", (cert.ctx, tightest, progress), jobs)
            if jobs > 1:
                say("relation obligations and tightest κ (in the background)", stage="obligations")

    def send(self):
        """On Dask: send the task (at once if the cluster is up, else by the thread that
        starts it; the caller does not wait)."""
        if self.ex is not None and self.task is None:
            ctx = self.cert.ctx
            self.task = self.ex.submit(relations_task, [(ctx.design, ctx.options, dict(ctx.overrides), self.tightest)])
            self.say("relation obligations and tightest κ (a task on the cluster)", stage="obligations")

    def ready(self) -> bool:
        """Whether :meth:`join` would not wait (on Dask: the task has come back)."""
        if self.done:
            return True
        futures = getattr(self.task, "futures", None)
        return bool(futures) and all(f.done() for f in futures)

    def cancel(self):
        """Stop them (kills the child, drops the task)."""
        if not self.done:
            self.done = True
            if self.bg is not None:
                self.bg.cancel()
            if self.task is not None:
                self.task.cancel()

    def join(self):
        """Wait for the relation obligations and put their results first."""
        if self.done:
            return
        if self.bg is not None:
            results, params = self.bg.result()      # (if interrupted here, cancel() still kills the child)
        else:
            self.send()
            results, params = self._from_task(self.task.result()[0])
        self.done = True
        self.cert.results[:0] = results
        self.cert.parameters = params

    def _from_task(self, got) -> tuple:
        from ..runtime.executor import TaskFailed
        if isinstance(got, TaskFailed):
            ctx = self.cert.ctx
            why = f"the relation obligations' task failed: {got}"
            return [Result(ob.id, ob.reference, ob.render(ctx), UNKNOWN, reason=why) for ob in CATALOGUE
                    if set(ob.needs) <= set(ctx.roles)], {}
        results, params, sub = got
        self.ex.add_tasks(sub)
        return results, params
