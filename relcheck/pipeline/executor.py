"""One small executor interface for independent work (``--jobs N``).

An executor maps a picklable function over picklable items.  ``SerialExecutor`` runs in
the process; ``ForkExecutor`` runs chunks in N worker processes forked from this one, so
that the (large, unpicklable) shared state — the built controller, the observer — is
inherited rather than sent.  A distributed engine (Dask, for instance) can implement the
same ``map`` to run the same work across machines without touching the obligations.
"""
from __future__ import annotations

import multiprocessing as mp
from typing import Callable, Iterable

_SHARED = {}


def shared(key):
    """The shared state installed by :meth:`Executor.run` (in the workers too)."""
    return _SHARED[key]


class SerialExecutor:
    jobs = 1

    def run(self, fn: Callable, items: Iterable, state: dict):
        _SHARED.update(state)
        try:
            return [fn(i) for i in items]
        finally:
            for k in state:
                _SHARED.pop(k, None)


class ForkExecutor:
    def __init__(self, jobs: int):
        self.jobs = jobs

    def run(self, fn: Callable, items: Iterable, state: dict):
        items = list(items)
        if len(items) <= 1:
            return SerialExecutor().run(fn, items, state)
        _SHARED.update(state)
        try:
            ctx = mp.get_context("fork")
            # Ctrl-C goes to the whole process group: the workers ignore it, this process
            # gets KeyboardInterrupt and leaving the ``with`` terminates them
            with ctx.Pool(self.jobs, initializer=_ignore_sigint) as pool:
                res = pool.map_async(fn, items, chunksize=1)
                while True:        # short waits: a Ctrl-C taken by another thread still gets here
                    try:
                        return res.get(timeout=0.2)
                    except mp.TimeoutError:
                        pass
        finally:
            for k in state:
                _SHARED.pop(k, None)


def _ignore_sigint():
    import signal
    signal.signal(signal.SIGINT, signal.SIG_IGN)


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
            pid = os.fork()
            if pid == 0:                      # the child: compute, send, never return into the caller
                code = 1
                try:
                    child_setup()                 # Ctrl-C is the parent's to handle (it kills us)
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


def make_executor(jobs: int | None):
    if not jobs or jobs <= 1 or "fork" not in mp.get_all_start_methods():
        return SerialExecutor()
    return ForkExecutor(jobs)


def chunks(n: int, parts: int) -> list[range]:
    """``range(n)`` cut into about ``parts`` contiguous pieces."""
    parts = max(1, min(parts, n))
    size = -(-n // parts) if n else 1
    return [range(i, min(n, i + size)) for i in range(0, n, size)]
