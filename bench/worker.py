"""Run one benchmark task in this (fresh) process: ``python -m bench.worker '<json>'``.

The JSON names the task (:data:`bench.tasks.TASKS`) and its keyword arguments.  Results
are printed as lines ``BENCH {json}``, one per ``emit``, flushed immediately."""
from __future__ import annotations

import json
import sys
import traceback


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    task = json.loads(argv[0])
    from .tasks import TASKS

    def emit(obj):
        print("BENCH " + json.dumps(obj, default=str), flush=True)
    try:
        TASKS[task.pop("task")](emit, **task)
    except Exception as e:  # reported to the parent as a crash of this task
        emit({"error": f"{type(e).__name__}: {e}", "traceback": traceback.format_exc()[-4000:]})
        return 1
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
