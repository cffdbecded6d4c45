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
            with ctx.Pool(self.jobs) as pool:
                return pool.map(fn, items, chunksize=1)
        finally:
            for k in state:
                _SHARED.pop(k, None)


def make_executor(jobs: int | None):
    if not jobs or jobs <= 1 or "fork" not in mp.get_all_start_methods():
        return SerialExecutor()
    return ForkExecutor(jobs)


def chunks(n: int, parts: int) -> list[range]:
    """``range(n)`` cut into about ``parts`` contiguous pieces."""
    parts = max(1, min(parts, n))
    size = -(-n // parts) if n else 1
    return [range(i, min(n, i + size)) for i in range(0, n, size)]
