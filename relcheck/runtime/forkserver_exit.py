"""The LocalCluster's forkserver leaves at once when the command that started it ends.

The last module of :data:`relcheck.runtime.dask_executor.PRELOAD`.  The forkserver (the
process the LocalCluster's workers are forked from) ends when its parent does: it then
raises ``SystemExit``, and the interpreter tears down everything it preloaded
(distributed, z3, numpy, relcheck).  The forkserver shares its parent's stdout and
stderr, so a caller that reads them (a pipe, ``| tee``,
``subprocess.run(capture_output=True)``) waits for that teardown before it sees the end
of the output: 0.1–0.14 s after the command's exit on the project's machine.

Imported by the forkserver's own preload loop (:func:`multiprocessing.forkserver.main`
on the stack, before it serves its first fork), this module registers an exit handler
that, in the forkserver's own process and after a clean ``SystemExit`` only, flushes the
log handlers and the standard streams and leaves with :func:`os._exit`.  The forkserver
holds no file, lock or result of the run, and nobody waits for its exit status.  The
processes forked from it (the workers) inherit the registration, and the handler does
nothing there (another pid); so does an import anywhere else, a forkserver's child
included (it is forked after the preload loop).
"""
from __future__ import annotations

import atexit
import os
import sys


def _in_forkserver_preload() -> bool:
    """Whether this import runs inside the forkserver's preload loop: the forkserver's
    ``main`` is on the stack, and it has not opened its listener yet (which its children,
    forked from inside ``main`` later, inherit set)."""
    fs = sys.modules.get("multiprocessing.forkserver")
    main = getattr(getattr(fs, "main", None), "__code__", None)
    server = getattr(fs, "_forkserver", None)
    if main is None or server is None or getattr(server, "_forkserver_address", None) is not None:
        return False
    frame = sys._getframe()
    while frame is not None:
        if frame.f_code is main:
            return True
        frame = frame.f_back
    return False


def _leave() -> None:
    """The forkserver's first exit handler to run (registered after all the others), and
    its last.  Not in a process forked from it (another pid), nor after an exception (its
    exit status stays 1, and the rest of its exit runs)."""
    if os.getpid() != _FORKSERVER_PID or getattr(sys, "last_value", None) is not None:
        return
    import logging
    logging.shutdown()
    for stream in (sys.stdout, sys.stderr):
        try:
            stream.flush()
        except (OSError, ValueError, AttributeError):
            pass
    os._exit(0)


ARMED = _in_forkserver_preload()
_FORKSERVER_PID = os.getpid()
if ARMED:
    atexit.register(_leave)
