"""SMT shards as pure tasks: an SMT-LIB2 script in, a status and exact model values out.

A :class:`SmtTask` carries everything its query needs (the script declares and asserts
all of it), so any executor can decide it in any process or on any machine
(:mod:`relcheck.pipeline.executor`); :func:`solve_task` is the pure step, built on
:func:`relcheck.smt.query.solve_script`.  The client then replays a ``sat`` answer's model
exactly in the plant's own data, as for a query solved in the process: a shard never
decides a verdict by itself.

A task that fails on its worker (it raised, or its worker was lost beyond the
executor's retries) comes back from :func:`solve_tasks` as an ``unknown`` answer whose
``reason`` starts with ``task failed``: its obligation is then unknown, never holds.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction

from .query import DEFAULT_TIMEOUT_MS, SAT, UNKNOWN, UNSAT, solve_script, solver_name

STATUSES = (SAT, UNSAT, UNKNOWN)
FAILED = "task failed"
INTERRUPTED = "interrupted from keyboard"      # z3's reason_unknown after a SIGINT during check()


@dataclass(frozen=True)
class SmtTask:
    """One self-contained query: ``script`` (SMT-LIB2 declarations and assertions), the
    constants ``read`` from a model, the solver's ``timeout_ms`` and ``logic``."""

    name: str
    script: str
    read: tuple[str, ...] = ()
    timeout_ms: int = DEFAULT_TIMEOUT_MS
    logic: str | None = None


@dataclass
class SmtAnswer:
    """The decision of one :class:`SmtTask`: ``status`` sat/unsat/unknown; ``values`` the
    exact model values of the task's ``read`` constants as ``"p/q"`` strings (sat only);
    ``reason`` why unknown; ``seconds`` the solve time on the worker; ``solver`` the
    worker's solver (``"z3 4.x"``)."""

    name: str
    status: str
    values: dict = field(default_factory=dict)
    reason: str = ""
    seconds: float = 0.0
    solver: str = ""

    def exact(self) -> dict[str, Fraction]:
        """The model values as rationals."""
        return {k: Fraction(v) for k, v in self.values.items()}

    def decision(self) -> tuple:
        """What must agree across executors: everything but the time."""
        return self.name, self.status, tuple(sorted(self.values.items())), self.reason, self.solver

    @property
    def failed(self) -> bool:
        return self.status == UNKNOWN and self.reason.startswith(FAILED)


def solve_task(task: SmtTask) -> SmtAnswer:
    """Decide ``task`` in a fresh solver context (pure: the same task gives the same
    answer wherever it runs)."""
    t0 = time.perf_counter()
    status, values, reason = solve_script(task.script, task.read, task.timeout_ms, task.logic)
    if status == UNKNOWN and reason == INTERRUPTED:
        raise KeyboardInterrupt     # z3 takes a Ctrl-C during check() as "cancel": it is the user's
    return SmtAnswer(task.name, status, values, reason, time.perf_counter() - t0, solver_name())


def solve_batch(tasks: list) -> list:
    """Several tasks in one executor task (amortises the per-task overhead)."""
    return [solve_task(t) for t in tasks]


def solve_tasks(executor, tasks, *, batch: int = 1, solve=solve_task) -> list[SmtAnswer]:
    """Every task decided on ``executor`` (:class:`relcheck.pipeline.executor.Executor`;
    None: in this process), answers in task order; ``batch`` tasks per executor task.  A
    failed executor task gives ``unknown`` answers with the failure as the reason.
    ``solve`` is the per-task function (module-level, picklable; tests inject failures)."""
    from ..pipeline.executor import SerialExecutor, TaskFailed
    tasks = list(tasks)
    ex = executor if executor is not None else SerialExecutor()
    if batch <= 1:
        groups, fn = tasks, solve
    else:
        groups = [tasks[i:i + batch] for i in range(0, len(tasks), batch)]
        fn = solve_batch if solve is solve_task else _Batched(solve)
    out = []
    for group, res in zip(groups, ex.map(fn, groups)):
        members = group if batch > 1 else [group]
        if isinstance(res, TaskFailed):
            out += [SmtAnswer(t.name, UNKNOWN, {}, f"{FAILED}: {res.reason}") for t in members]
        else:
            out += [_checked(t, a) for t, a in zip(members, res if batch > 1 else [res])]
    return out


def _checked(task: SmtTask, a) -> SmtAnswer:
    """An answer that is not one for ``task`` (another relcheck on the worker, a broken
    solve step) is unknown, never taken as a decision."""
    ok = (isinstance(a, SmtAnswer) and a.name == task.name and a.status in STATUSES
          and (a.status != SAT or set(a.values) == set(task.read)))
    return a if ok else SmtAnswer(task.name, UNKNOWN, {}, f"{FAILED}: malformed answer {a!r:.200}")


class _Batched:
    """``solve`` over a batch, picklable."""

    def __init__(self, solve):
        self.solve = solve

    def __call__(self, tasks):
        return [self.solve(t) for t in tasks]
