"""Verdicts and evidence of a proof obligation.

Three verdicts: ``holds``, ``violated``, ``unknown``.  ``unknown`` is never reported as
``holds``; every ``violated`` carries a counterexample that was replayed exactly
(``Counterexample.replayed``) outside the solver.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from typing import Any

HOLDS, VIOLATED, UNKNOWN = "holds", "violated", "unknown"
VERDICTS = (HOLDS, VIOLATED, UNKNOWN)


@dataclass
class Counterexample:
    """A concrete witness, in the design's own terms; every number an exact string."""

    data: dict[str, Any]
    summary: str
    replayed: bool = False

    def to_json(self) -> dict:
        """``summary``, ``replayed`` and the obligation's own keys (docs/report-schema.md,
        *Counterexamples*)."""
        return {"summary": self.summary, "replayed": self.replayed, **self.data}


@dataclass
class Result:
    """The verdict of one obligation with its evidence."""

    id: str
    reference: str
    statement: str
    verdict: str
    seconds: float = 0.0
    queries: int = 0
    engine: str = ""
    route: str = ""
    counterexample: Counterexample | None = None
    reason: str = ""            # why unknown / notes
    details: dict[str, Any] = field(default_factory=dict)
    smt2: list[str] = field(default_factory=list)   # SMT-LIB2 texts of the queries (when kept)

    def __post_init__(self):
        if self.verdict not in VERDICTS:
            raise ValueError(f"bad verdict {self.verdict!r}")
        if self.verdict == VIOLATED and self.counterexample is None:
            raise ValueError(f"{self.id}: a violated verdict needs a counterexample")

    def to_json(self) -> dict:
        """The obligation's entry of report.json (docs/report-schema.md, *Obligations*), without
        its ``smt2`` paths, which the report writer adds."""
        return {
            "id": self.id,
            "reference": self.reference,
            "statement": self.statement,
            "verdict": self.verdict,
            "seconds": round(self.seconds, 6),
            "queries": self.queries,
            "engine": self.engine,
            "route": self.route,
            "reason": self.reason,
            "counterexample": self.counterexample.to_json() if self.counterexample else None,
            "details": self.details,
        }


class Timer:
    """A context manager that measures the wall-clock seconds of its block (``.seconds``)."""

    def __enter__(self):
        self.t0 = time.perf_counter()
        return self

    def __exit__(self, *exc):
        self.seconds = time.perf_counter() - self.t0
        return False


def combine(verdicts) -> str:
    """Conjunction of verdicts: violated beats unknown beats holds."""
    vs = list(verdicts)
    if VIOLATED in vs:
        return VIOLATED
    if UNKNOWN in vs:
        return UNKNOWN
    return HOLDS
