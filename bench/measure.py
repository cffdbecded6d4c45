"""Timing and memory helpers shared by the benchmark tasks.

* wall time: ``time.perf_counter``; CPU time: ``time.process_time`` (this process, all
  threads).  Both are recorded so that contention from other processes on the machine shows
  up as wall ≫ CPU.
* memory: ``tracemalloc`` peak of the measured call (numpy registers its array buffers
  with tracemalloc, so this counts the arrays), measured in a separate, untimed run; and
  the worker process's peak resident set (``ru_maxrss``) — every task runs in a fresh
  worker process.
"""
from __future__ import annotations

import gc
import resource
import statistics
import time
import tracemalloc


def rss_mb() -> float:
    """Current resident set size of this process (MiB)."""
    with open("/proc/self/statm") as f:
        pages = int(f.read().split()[1])
    return pages * resource.getpagesize() / 2 ** 20


def peak_rss_mb() -> float:
    """Peak resident set size of this process so far (MiB; ru_maxrss is KiB on Linux)."""
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024


def runs(fn, repeat: int = 3, budget_s: float = 30.0, setup=None):
    """Call ``fn()`` up to ``repeat`` times (at least once), stopping early once the
    measured time exceeds ``budget_s``.  ``setup()`` (untimed) runs before each call and its
    value is passed to ``fn``.  Returns ``(walls, cpus, last value)``."""
    walls, cpus, value = [], [], None
    total = 0.0
    for i in range(max(1, repeat)):
        arg = setup() if setup else None
        gc.collect()
        c0, t0 = time.process_time(), time.perf_counter()
        value = fn(arg) if setup else fn()
        t1, c1 = time.perf_counter(), time.process_time()
        walls.append(t1 - t0)
        cpus.append(c1 - c0)
        total += t1 - t0
        if total >= budget_s:
            break
    return walls, cpus, value


def traced_peak_mb(fn, setup=None) -> tuple[float, object]:
    """tracemalloc peak (MiB) of one call of ``fn`` (``setup`` untimed and untraced)."""
    arg = setup() if setup else None
    gc.collect()
    tracemalloc.start()
    tracemalloc.reset_peak()
    try:
        value = fn(arg) if setup else fn()
        _, peak = tracemalloc.get_traced_memory()
    finally:
        tracemalloc.stop()
    return peak / 2 ** 20, value


def summary(walls, cpus) -> dict:
    return {"median_s": statistics.median(walls), "min_s": min(walls), "max_s": max(walls),
            "n": len(walls), "wall_s": walls, "cpu_s": cpus, "median_cpu_s": statistics.median(cpus)}
