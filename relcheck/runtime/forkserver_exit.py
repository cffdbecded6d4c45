"""The LocalCluster's forkserver leaves at once when the command that started it ends.

The last module of :data:`relcheck.runtime.dask_executor.PRELOAD`.  The forkserver (the
process the LocalCluster's workers are forked from) ends when its parent does: it then
raises ``SystemExit``, and the interpreter tears down everything it preloaded
(distributed, z3, numpy, relcheck), about 0.15 s of one core.  The forkserver shares its
parent's stdout and stderr, so a caller that reads them (a pipe, ``| tee``,
``subprocess.run(capture_output=True)``) waits for that teardown before it sees the end
of the output.

Imported by the forkserver's own preload loop (:func:`multiprocessing.forkserver.main`
on the stack), this module registers an exit handler that flushes the standard streams
and the log handlers and leaves with :func:`os._exit`.  The forkserver holds no file,
lock or result of the run: its children (the workers) are forked from it and leave with
``os._exit`` themselves, never through its exit handlers; and nobody waits for its exit
status.  Imported anywhere else, it does nothing.
"""
from __future__ import annotations

import atexit
import os
import sys


def _in_forkserver_preload() -> bool:
    """Whether this import runs inside the forkserver's preload loop."""
    fs = sys.modules.get("multiprocessing.forkserver")
    if fs is None:
        return False
    frame = sys._getframe()
    while frame is not None:
        if frame.f_code is fs.main.__code__:
            return True
        frame = frame.f_back
    return False


def _leave() -> None:
    """The forkserver's first exit handler to run (registered after all the others), and
    its last: nothing in a process forked from it (which inherits the registration)."""
    if os.getpid() != _FORKSERVER_PID:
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
