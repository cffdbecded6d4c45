"""Waiting in the tests for an event (a file, a process state), never for a fixed time: a
condition polled until it holds, with a bound that only a hung run reaches.  Also called
inside tasks that run in forked and Dask workers (they import it from this directory, as
they import the test module that sent them)."""
import time


def until(cond, timeout_s: float = 60.0, poll_s: float = 0.01):
    """The first true value of ``cond()``, polled every ``poll_s``; None once ``timeout_s``
    has passed without one."""
    end = time.monotonic() + timeout_s
    while True:
        v = cond()
        if v:
            return v
        if time.monotonic() >= end:
            return None
        time.sleep(poll_s)
