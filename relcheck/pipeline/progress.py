"""Progress on stderr for long work (stage, item, elapsed time).  Library code takes a
``progress`` callable; only the CLI creates one that prints."""
from __future__ import annotations

import sys
import time


class Progress:
    """A progress callable: ``progress(item, stage=…)`` prints ``[elapsed] stage: item`` on
    stderr when enabled (only the command line creates an enabled one)."""

    def __init__(self, enabled: bool = True, stream=None):
        self.enabled = enabled
        self.stream = stream or sys.stderr
        self.t0 = time.perf_counter()
        self.stage = ""

    def __call__(self, item: str, stage: str | None = None):
        if stage:
            self.stage = stage
        if self.enabled:
            el = time.perf_counter() - self.t0
            print(f"[{el:7.2f}s] {self.stage + ': ' if self.stage else ''}{item}", file=self.stream, flush=True)
