"""SMT shards as pure tasks: an SMT-LIB2 script in, a status and exact model values out.

A :class:`SmtTask` carries everything its query needs (the script declares and asserts
all of it), so any executor can decide it in any process or on any machine
(:mod:`relcheck.runtime.executor`); :func:`solve_task` is the pure step, built on
:func:`relcheck.smt.query.solve_script`.  The client then replays a ``sat`` answer's model
exactly in the plant's own data, as for a query solved in the process: a shard never
decides a verdict by itself.

An :class:`SmtScopes` carries several queries on one common part, decided in one solver
with push and pop as a local session decides them (the closed-loop obligations' T0 and
its edges): status only, the client asks a satisfiable one again as an :class:`SmtTask`
for its model.  Decisions reuse a solver context per worker thread (a fresh context
costs more than a small query); a model always comes from a fresh one, so that it
depends on its task alone.

A task that fails on its worker (it raised, or its worker was lost beyond the
executor's retries) comes back from :func:`solve_tasks` as an ``unknown`` answer whose
``reason`` starts with ``task failed``: its obligation is then unknown, never holds.
"""
from __future__ import annotations

import re
import threading
import time
from dataclasses import dataclass, field
from fractions import Fraction

from ..model.errors import InternalError
from .query import DEFAULT_TIMEOUT_MS, SAT, UNKNOWN, UNSAT, Query, solve_script, solver_name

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

    def model(self) -> "Model":
        """The model, read as a :class:`relcheck.smt.query.Query`'s is (``value``,
        ``values``): what a replay written for a query in this process reads."""
        return Model(self.name, self.exact())

    def why(self, timeout_ms: int) -> str:
        """The reason for unknown in the words of :meth:`relcheck.smt.query.Query.check`."""
        if self.status == UNKNOWN and not self.failed and ("timeout" in self.reason or "canceled" in self.reason):
            return f"timeout after {timeout_ms / 1000:g} s ({self.reason})"
        return self.reason

    def decision(self) -> tuple:
        """What must agree across executors: everything but the time."""
        return self.name, self.status, tuple(sorted(self.values.items())), self.reason, self.solver

    @property
    def failed(self) -> bool:
        return self.status == UNKNOWN and self.reason.startswith(FAILED)


class Model:
    """A shard's model in the client: the exact values of its task's ``read`` constants,
    by name (a variable term or its name, as :meth:`relcheck.smt.query.Query.value`)."""

    __slots__ = ("name", "_values")

    def __init__(self, name: str, values: dict):
        self.name, self._values = name, values

    def value(self, var) -> Fraction:
        key = var if isinstance(var, str) else var_name(var)
        try:
            return self._values[key]
        except KeyError:
            raise KeyError(f"{self.name}: the task does not read {key!r}") from None

    def values(self, vs) -> list[Fraction]:
        return [self.value(v) for v in vs]


def var_name(term) -> str:
    """The name of a variable term (:class:`relcheck.smt.text.Term`)."""
    c = getattr(term, "c", None)
    if not c or len(c) != 1 or term.k or getattr(term, "raw", None) is not None:
        raise TypeError(f"not a variable: {term!r}")
    return next(iter(c))


_DECL = re.compile(r"^\(declare-const (\S+) ", re.M)


def declared(script: str) -> tuple[str, ...]:
    """The constants a script declares (``declare-const`` lines), in order."""
    return tuple(_DECL.findall(script))


def auto_batch(n: int, workers: int, *, per_worker: int = 4, cap: int = 250) -> int:
    """Shards per executor task for ``n`` small shards on ``workers``: about ``per_worker``
    executor tasks per worker (the load stays balanced), at most ``cap`` shards in one (a
    lost worker loses little), so that a task carries far more solver work than the
    cluster's per-task overhead (docs/distributed.md)."""
    return max(1, min(cap, -(-n // (max(1, workers) * per_worker))))


@dataclass(frozen=True)
class SmtScopes:
    """Several queries on one common part, decided in one solver as a local session decides
    them: the common part (``decls``: (name, sort) pairs, ``asserts``: SMT-LIB2 formulas)
    once, then each of ``queries``, ``(name, decls, asserts)``, in a scope of its own (push,
    assert, check, pop), in order.  Self-contained like an :class:`SmtTask`; its answers
    carry the status alone (a model of an incremental solver depends on the scopes before
    it: the client asks a satisfiable query again as a stand-alone :class:`SmtTask`)."""

    name: str
    decls: tuple
    asserts: tuple
    queries: tuple
    timeout_ms: int = DEFAULT_TIMEOUT_MS
    logic: str | None = None

    @property
    def names(self) -> list[str]:
        return [n for n, _, _ in self.queries]


def solve_task(task: SmtTask) -> SmtAnswer:
    """Decide ``task`` (pure: the same task gives the same answer wherever it runs).  The
    decision is made in this thread's reused solver context (a fresh context costs more
    than a small query); a sat task is solved again in a fresh context for its model,
    which then depends on the task alone, not on what the reused context saw before."""
    t0 = time.perf_counter()
    status, values, reason = solve_script(task.script, (), task.timeout_ms, task.logic, _root().session.ctx)
    if status == SAT and task.read:
        status, values, reason = solve_script(task.script, task.read, task.timeout_ms, task.logic)
    if status == UNKNOWN and reason == INTERRUPTED:
        raise KeyboardInterrupt     # z3 takes a Ctrl-C during check() as "cancel": it is the user's
    return SmtAnswer(task.name, status, values, reason, time.perf_counter() - t0, solver_name())


def solve_scopes(task: SmtScopes) -> list[SmtAnswer]:
    """Decide every query of ``task`` in order, in this thread's reused solver: the common
    part in a scope, each query in a scope on top (the statuses do not depend on what the
    solver decided before; no model is read).  One status-only answer per query."""
    try:
        return _scopes_in(_scoped(task.logic), task)
    except InternalError:        # a name declared with another sort by an earlier task
        _LOCAL.scoped.pop(task.logic, None)
        return _scopes_in(Query(task.name, logic=task.logic, share=_root()), task)


def _scopes_in(q: Query, task: SmtScopes) -> list[SmtAnswer]:
    q.name = task.name
    q.set_timeout(task.timeout_ms)
    out = []
    q.push()
    try:
        q.add_text(dict(task.decls), list(task.asserts))
        for name, decls, asserts in task.queries:
            t0 = time.perf_counter()
            q.push()
            q.add_text(dict(decls), list(asserts))
            status = q.check()
            reason = q.session.reason
            q.pop()
            if status == UNKNOWN and reason == INTERRUPTED:
                raise KeyboardInterrupt
            out.append(SmtAnswer(name, status, {}, reason, time.perf_counter() - t0, solver_name()))
    finally:
        q.pop()
    return out


def solve_any(task):
    """:func:`solve_scopes` for an :class:`SmtScopes`, else :func:`solve_task`."""
    return solve_scopes(task) if isinstance(task, SmtScopes) else solve_task(task)


_LOCAL = threading.local()
REUSE = 500          # tasks per reused context (what a context caches stays bounded)


def _root() -> Query:
    """This thread's reused solver context (a query whose session's context the tasks
    share), renewed every :data:`REUSE` tasks with the reused solvers of :func:`_scoped`."""
    n = getattr(_LOCAL, "n", REUSE)
    if n >= REUSE:
        _LOCAL.root, _LOCAL.scoped, n = Query("relcheck-shards"), {}, 0
    _LOCAL.n = n + 1
    return _LOCAL.root


def _scoped(logic) -> Query:
    """This thread's reused solver for :class:`SmtScopes` of ``logic`` (a new solver costs
    more than the small queries it decides)."""
    root = _root()
    q = _LOCAL.scoped.get(logic)
    if q is None:
        q = _LOCAL.scoped[logic] = Query("relcheck-scopes", logic=logic, share=root)
    return q


def solve_batch(tasks: list) -> list:
    """Several tasks in one executor task (amortises the per-task overhead)."""
    return [solve_any(t) for t in tasks]


def solve_tasks(executor, tasks, *, batch: int = 1, solve=solve_any) -> list:
    """Every task decided on ``executor`` (:class:`relcheck.runtime.executor.Executor`;
    None: in this process), answers in task order (an :class:`SmtAnswer` per
    :class:`SmtTask`, a list of them per :class:`SmtScopes`); ``batch`` tasks per executor
    task.  A failed executor task gives ``unknown`` answers with the failure as the
    reason.  ``solve`` is the per-task function (module-level, picklable; tests inject
    failures)."""
    return submit_tasks(executor, tasks, batch=batch, solve=solve).answers()


class Submitted:
    """Tasks sent by :func:`submit_tasks`: :meth:`answers` waits for them."""

    def __init__(self, tasks, groups, batch, pending):
        self.tasks, self.groups, self.batch, self.pending = tasks, groups, batch, pending

    def answers(self) -> list:
        from ..runtime.executor import TaskFailed
        out = []
        for group, res in zip(self.groups, self.pending.result()):
            members = group if self.batch > 1 else [group]
            if isinstance(res, TaskFailed):
                out += [_failed(t, f"{FAILED}: {res.reason}") for t in members]
            else:
                out += [_checked(t, a) for t, a in zip(members, res if self.batch > 1 else [res])]
        return out

    def cancel(self) -> None:
        self.pending.cancel()


def submit_tasks(executor, tasks, *, batch: int = 1, solve=solve_any) -> Submitted:
    """:func:`solve_tasks` in two steps: the tasks sent now (on the Dask executor they run
    while the caller prepares more), the answers from :meth:`Submitted.answers`."""
    from ..runtime.executor import SerialExecutor
    tasks = list(tasks)
    ex = executor if executor is not None else SerialExecutor()
    if batch <= 1:
        groups, fn = tasks, solve
    else:
        groups = [tasks[i:i + batch] for i in range(0, len(tasks), batch)]
        fn = solve_batch if solve is solve_any else _Batched(solve)
    return Submitted(tasks, groups, batch, ex.submit(fn, groups))


def _failed(task, reason: str):
    if isinstance(task, SmtScopes):
        return [SmtAnswer(n, UNKNOWN, {}, reason) for n in task.names]
    return SmtAnswer(task.name, UNKNOWN, {}, reason)


def _checked(task, a):
    """An answer that is not one for ``task`` (another relcheck on the worker, a broken
    solve step) is unknown, never taken as a decision."""
    if isinstance(task, SmtScopes):
        ok = (isinstance(a, list) and len(a) == len(task.queries) and
              all(isinstance(x, SmtAnswer) and x.name == n and x.status in STATUSES and not x.values
                  for x, n in zip(a, task.names)))
    else:
        ok = (isinstance(a, SmtAnswer) and a.name == task.name and a.status in STATUSES
              and (a.status != SAT or set(a.values) == set(task.read)))
    return a if ok else _failed(task, f"{FAILED}: malformed answer {a!r:.200}")


class _Batched:
    """``solve`` over a batch, picklable."""

    def __init__(self, solve):
        self.solve = solve

    def __call__(self, tasks):
        return [self.solve(t) for t in tasks]
