"""One executor interface for independent work (``--jobs N``, ``--executor``).

An executor maps a pure function over items (:meth:`Executor.map`): the function is
module-level (picklable by reference), each item is picklable data that carries its own
inputs, and the results come back in item order, a :class:`TaskFailed` marker in place of
each task that raised (or whose worker was lost beyond the retries): the caller turns a
marker into unknown for its obligation, never into holds.

- :class:`SerialExecutor` runs in this process;
- :class:`ForkExecutor` runs in N worker processes forked from this one;
- :class:`relcheck.runtime.dask_executor.DaskExecutor` runs on a Dask distributed
  cluster (a ``LocalCluster`` or a scheduler at an address), across machines.

The older form ``run(fn, items, state)`` serves the work that inherits large,
unpicklable state (the built controller, the observer) through fork: ``fn`` reads it with
:func:`shared`.  Only the serial and fork executors can do that; the Dask executor runs
such work in a local fork pool (counted apart in :meth:`describe`).  The obligations ask
:func:`ships_tasks` and, on an executor whose tasks leave this process, send their
queries as self-contained shards instead (:mod:`relcheck.smt.task`).
"""
from __future__ import annotations

import multiprocessing as mp
from dataclasses import dataclass
from typing import Callable, Iterable, Protocol

KINDS = ("serial", "fork", "dask")


@dataclass(frozen=True)
class TaskFailed:
    """In place of a task's result: the task raised (``error`` is the exception's type)
    or its worker was lost more often than the executor retries."""

    reason: str
    error: str = ""

    def __str__(self):
        return self.reason


class Executor(Protocol):
    kind: str          # "serial" | "fork" | "dask"
    jobs: int          # workers

    def map(self, fn: Callable, items: Iterable, on_done: Callable | None = None) -> list:
        """``[fn(i) for i in items]`` (or :class:`TaskFailed` per failed item), in item order.
        ``on_done(k, result)``: called in this thread as each item ``k`` is done, in the
        order they finish (for progress on long tasks)."""

    def submit(self, fn: Callable, items: Iterable):
        """``map`` in two steps: a handle whose ``result()`` is ``map``'s list and whose
        ``cancel()`` drops what is left.  The Dask executor sends the tasks at once (the
        caller prepares more meanwhile); the others run them here, at the call."""

    def run(self, fn: Callable, items: Iterable, state: dict) -> list:
        """``map`` for functions that read inherited ``state`` with :func:`shared`
        (exceptions propagate)."""

    def describe(self) -> dict:
        """For report.json (``extra.executor``): kind, scheduler, workers, tasks."""

    def prepare(self) -> None:
        """Do now, in this thread, what starting the workers needs and can do before the
        caller forks its own helpers (imports, helper processes), so that a later
        ``start(wait=False)`` has less to do beside the caller's work."""

    def start(self, wait: bool = True) -> None:
        """Have the workers ready now (else with the first task); ``wait=False``: begin
        starting them while the caller goes on."""

    def close(self) -> None:
        """Release the workers (a context manager does it on leaving)."""


_SHARED = {}


def shared(key):
    """The shared state installed by :meth:`Executor.run` (in the workers too)."""
    return _SHARED[key]


class _Base:
    """Counting and the context-manager protocol shared by the executors."""

    kind = "serial"
    jobs = 1
    tasks = 0
    remote = False     # whether map's tasks run outside this process's memory (no fork)

    def describe(self) -> dict:
        return {"kind": self.kind, "scheduler": None, "workers": self.jobs, "tasks": self.tasks}

    def submit(self, fn: Callable, items: Iterable) -> "Done":
        return Done(self.map(fn, items))

    def prepare(self) -> None:
        pass

    def start(self, wait: bool = True) -> None:
        pass

    def close(self) -> None:
        pass

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
        return False


class Done:
    """A submitted map whose results are there already (:meth:`Executor.submit`)."""

    def __init__(self, results: list):
        self._results = results

    def result(self, on_done: Callable | None = None) -> list:
        for k, r in enumerate(self._results if on_done is not None else ()):
            on_done(k, r)
        return self._results

    def cancel(self) -> None:
        pass


def ships_tasks(executor) -> bool:
    """Whether ``executor``'s tasks run away from this process's memory (Dask): work that
    reads inherited state must then be sent as self-contained shards, and no helper should
    be forked beside its client."""
    return bool(getattr(executor, "remote", False))


def guarded(fn: Callable, item):
    """``fn(item)``, or the :class:`TaskFailed` marker of the exception it raised
    (Ctrl-C and exits still propagate)."""
    try:
        return fn(item)
    except Exception as e:
        return failure(e)


def failure(e: BaseException) -> TaskFailed:
    return TaskFailed(f"{type(e).__name__}: {e}", type(e).__name__)


class _Guard:
    """``guarded(fn, ·)`` as a picklable callable (for a worker pool)."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, item):
        return guarded(self.fn, item)


class _Indexed:
    """``(k, item) -> (k, fn(item))``, picklable: results that come back out of order."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, pair):
        k, item = pair
        return k, self.fn(item)


class SerialExecutor(_Base):
    kind = "serial"
    jobs = 1

    def run(self, fn: Callable, items: Iterable, state: dict):
        _SHARED.update(state)
        try:
            out = [fn(i) for i in items]
            self.tasks += len(out)
            return out
        finally:
            for k in state:
                _SHARED.pop(k, None)

    def map(self, fn: Callable, items: Iterable, on_done: Callable | None = None) -> list:
        out = []
        for k, i in enumerate(items):
            out.append(guarded(fn, i))
            if on_done is not None:
                on_done(k, out[-1])
        self.tasks += len(out)
        return out


class ForkExecutor(_Base):
    kind = "fork"

    def __init__(self, jobs: int):
        self.jobs = jobs

    def run(self, fn: Callable, items: Iterable, state: dict):
        items = list(items)
        if len(items) <= 1:
            out = SerialExecutor().run(fn, items, state)
        else:
            _SHARED.update(state)
            try:
                out = _pool_map(fn, items, self.jobs)
            finally:
                for k in state:
                    _SHARED.pop(k, None)
        self.tasks += len(items)
        return out

    def map(self, fn: Callable, items: Iterable, on_done: Callable | None = None) -> list:
        """The tasks in forked workers.  A worker that dies (killed, out of memory) is not
        survived here: the pool waits for it (the Dask executor reschedules instead)."""
        items = list(items)
        if len(items) <= 1:
            out = SerialExecutor().map(fn, items, on_done)
        else:
            out = _pool_map(_Guard(fn), items, self.jobs, on_done)
        self.tasks += len(items)
        return out


def _pool_map(fn, items, jobs, on_done=None):
    ctx = mp.get_context("fork")
    # Ctrl-C goes to the whole process group: the workers ignore it, this process gets
    # KeyboardInterrupt and leaving the ``with`` terminates them
    with _sigint_blocked():      # a Ctrl-C while a worker starts waits until it ignores SIGINT
        pool = ctx.Pool(min(jobs, len(items)), initializer=_ignore_sigint)
    with pool:
        if on_done is not None:
            return _as_done(pool.imap_unordered(_Indexed(fn), list(enumerate(items)), chunksize=1), len(items), on_done)
        res = pool.map_async(fn, items, chunksize=1)
        while True:        # short waits: a Ctrl-C taken by another thread still gets here
            try:
                return res.get(timeout=0.2)
            except mp.TimeoutError:
                pass


def _as_done(results, n, on_done) -> list:
    """The ``(k, result)`` pairs of an unordered pool map, in item order, each one passed to
    ``on_done`` as it arrives (in short waits, as above)."""
    out, left = [None] * n, n
    while left:
        try:
            k, r = results.next(timeout=0.2)
        except mp.TimeoutError:
            continue
        out[k], left = r, left - 1
        on_done(k, r)
    return out


def _ignore_sigint():
    """In a forked worker: Ctrl-C is the parent's to handle.  SIGINT may arrive blocked
    (:func:`_sigint_blocked`): ignored first, then unblocked, so that none is taken here."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if hasattr(signal, "pthread_sigmask"):
        signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})


class _sigint_blocked:
    """SIGINT blocked in this thread while forking: a child inherits the mask, so a Ctrl-C
    between its fork and its :func:`_ignore_sigint` cannot raise KeyboardInterrupt there
    (it would die without a result); in this process the Ctrl-C is delivered on leaving."""

    def __enter__(self):
        import signal
        self.on = hasattr(signal, "pthread_sigmask")
        if self.on:
            signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
        return self

    def __exit__(self, *exc):
        import signal
        if self.on:
            signal.pthread_sigmask(signal.SIG_UNBLOCK, {signal.SIGINT})
        return False


def child_setup():
    """In a forked helper: leave Ctrl-C to the parent (which kills its helpers), and on
    Linux die with the parent (PR_SET_PDEATHSIG), so that a killed certify leaves nothing
    running or writing."""
    import signal
    import sys
    _ignore_sigint()
    if sys.platform.startswith("linux"):
        try:
            import ctypes
            ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, int(signal.SIGKILL))   # PR_SET_PDEATHSIG
        except Exception:
            pass


class interrupts_redelivered:
    """While active, a Ctrl-C that Python swallowed — its KeyboardInterrupt raised inside a
    callback whose exceptions are only reported ("Exception ignored in …": a gc callback,
    ``__del__``, an at-fork hook), which Dask's in-process scheduler makes frequent — is
    raised again in the main thread instead of being lost (by a helper thread, shortly
    after, so that it does not land in the reporting hook itself)."""

    def __enter__(self):
        import sys
        import threading
        self.previous, self.pending, self.done = sys.unraisablehook, threading.Event(), False

        def hook(unraisable):
            if isinstance(unraisable.exc_value, KeyboardInterrupt):
                self.pending.set()
            else:
                self.previous(unraisable)

        def redeliver():
            import _thread
            import time
            while True:
                self.pending.wait()
                if self.done:
                    return
                self.pending.clear()
                time.sleep(0.05)                 # the main thread leaves the hook first
                _thread.interrupt_main()
        sys.unraisablehook = hook
        threading.Thread(target=redeliver, name="relcheck-interrupts", daemon=True).start()
        return self

    def __exit__(self, *exc):
        import sys
        sys.unraisablehook = self.previous
        self.done = True
        self.pending.set()
        return False


def fork_helper() -> int:
    """``os.fork()`` for a helper child: SIGINT stays blocked from before the fork until
    the child has run :func:`child_setup` (Ctrl-C ignored there), so a Ctrl-C at that
    moment is the parent's alone: the child never dies of it without a result."""
    import os
    blocked = _sigint_blocked().__enter__()
    try:
        pid = os.fork()
    except BaseException:
        blocked.__exit__()
        raise
    if pid == 0:
        child_setup()
    else:
        blocked.__exit__()
    return pid


def kill_child(pid):
    """Kill and reap a forked child (used when this process is interrupted)."""
    import os
    import signal
    try:
        os.kill(pid, signal.SIGKILL)
    except ProcessLookupError:
        pass
    try:
        os.waitpid(pid, 0)
    except ChildProcessError:
        pass


class Background:
    """One call ``fn(key)`` run in a forked child while this process goes on (the state
    under ``key`` is inherited, not sent; the result comes back pickled through a pipe);
    :meth:`result` waits for it.  A bare ``os.fork`` (no pool, no helper threads in this
    process).  Without fork, or with ``jobs`` = 1, the call runs in :meth:`result`."""

    def __init__(self, fn: Callable, key: str, state, jobs: int = 2):
        import os
        self.fn, self.key = fn, key
        _SHARED[key] = state
        self._pid = self._fd = None
        if jobs > 1 and hasattr(os, "fork"):
            r, w = os.pipe()
            pid = fork_helper()
            if pid == 0:                      # the child: compute, send, never return into the caller
                code = 1
                try:
                    os.close(r)
                    try:
                        payload, code = _dumps(("ok", fn(key))), 0
                    except BaseException as e:    # sent to the parent, which raises it
                        payload = _dumps(("error", e))
                    with os.fdopen(w, "wb") as f:
                        f.write(payload)
                finally:
                    os._exit(code)
            os.close(w)
            self._pid, self._fd = pid, r

    def cancel(self):
        """Stop the child without waiting for its result (after an interruption)."""
        import os
        if self._pid is not None:
            kill_child(self._pid)
            self._pid = None
        if self._fd is not None:
            os.close(self._fd)
            self._fd = None
        _SHARED.pop(self.key, None)

    def result(self):
        import os
        import pickle
        try:
            if self._pid is None:
                return self.fn(self.key)
            _wait_readable(self._fd)
            fd, self._fd = self._fd, None          # the file object owns it from here
            with os.fdopen(fd, "rb") as f:
                data = f.read()
            os.waitpid(self._pid, 0)
            self._pid = None
            from ..model.errors import InternalError
            if not data:
                raise InternalError(f"the background worker for {self.key!r} died without a result")
            try:
                kind, value = pickle.loads(data)
            except Exception as e:
                raise InternalError(f"the background worker's result for {self.key!r} cannot be read: {e}") from None
            if kind == "error":
                raise value
            return value
        finally:
            _SHARED.pop(self.key, None)


class Threaded:
    """One call ``fn()`` run in a helper thread of this process while the caller goes on
    (for work that mostly waits on an executor whose tasks leave this process: its
    client-side Python shares the interpreter lock); :meth:`result` waits for it in short
    slices (a Ctrl-C gets through) and raises its exception.  Nothing is forked."""

    def __init__(self, fn: Callable):
        import threading
        self._box: dict = {}
        self._thread = threading.Thread(target=self._run, args=(fn,), name="relcheck-threaded", daemon=True)
        self._thread.start()

    def _run(self, fn):
        try:
            self._box["value"] = fn()
        except BaseException as e:     # raised again by result(); never printed by the thread
            self._box["error"] = e

    def result(self):
        while self._thread.is_alive():
            self._thread.join(0.2)
        if "error" in self._box:
            raise self._box["error"]
        return self._box["value"]

    def cancel(self):
        """Abandon the call: the caller closes the executor, which cancels its tasks; the
        thread then ends with an error nobody reads."""


def _wait_readable(fd):
    """Wait for ``fd`` in short slices: a Ctrl-C handled by another thread (z3 keeps timer
    threads) still reaches this one between slices, instead of after the child is done."""
    import select
    while not select.select([fd], [], [], 0.2)[0]:
        pass


def _dumps(obj) -> bytes:
    import pickle
    try:
        return pickle.dumps(obj)
    except Exception:                          # an unpicklable exception: keep its text
        from ..model.errors import InternalError
        kind, value = obj
        return pickle.dumps((kind, InternalError(f"{type(value).__name__}: {value}")))


def default_jobs(cap: int = 4) -> int:
    """The usable cores (the process's CPU affinity), at most ``cap``: the CLI's default.
    1 off Linux, where forking a process that has used the solver is less dependable."""
    import os
    import sys
    if not sys.platform.startswith("linux"):
        return 1
    try:
        n = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        n = os.cpu_count() or 1
    return max(1, min(cap, n))


def make_executor(jobs: int | None, kind: str | None = None, scheduler: str | None = None, **dask_options):
    """The executor for ``--jobs`` / ``--executor`` / ``--scheduler``.  ``kind`` None:
    fork with ``jobs`` > 1 where fork exists, else serial.  ``"dask"``: a
    :class:`relcheck.runtime.dask_executor.DaskExecutor` on ``scheduler`` (an address such
    as ``tcp://10.0.0.5:8786``), or on a ``LocalCluster`` of ``jobs`` workers (default: the
    usable cores) that it closes on :meth:`Executor.close`."""
    from ..model.errors import UsageError
    if kind not in (None,) + KINDS:
        raise UsageError(f"--executor: unknown executor {kind!r}; known: {', '.join(KINDS)}")
    if scheduler is not None and kind != "dask":
        raise UsageError("--scheduler needs --executor dask")
    if kind == "dask":
        from .dask_executor import DaskExecutor
        return DaskExecutor(scheduler=scheduler, workers=jobs, **dask_options)
    if kind == "serial" or not jobs or jobs <= 1 or "fork" not in mp.get_all_start_methods():
        return SerialExecutor()
    return ForkExecutor(jobs)


def usable_cores() -> int:
    """The cores this process may run on (its CPU affinity)."""
    import os
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def chunks(n: int, parts: int) -> list[range]:
    """``range(n)`` cut into about ``parts`` contiguous pieces."""
    parts = max(1, min(parts, n))
    size = -(-n // parts) if n else 1
    return [range(i, min(n, i + size)) for i in range(0, n, size)]
