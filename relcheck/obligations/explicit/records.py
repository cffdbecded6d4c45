"""The explicit engine's records: a matched input of one group (:class:`Cand`) and a
violation found in a group (:class:`Violation`), before it is replayed."""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from .tables import Succ

# status of one transition pair (cell, successor): the plant successor can / cannot leave
# the successor's ball alone, or the solver could not tell
PASS, FAIL, UNK = 0, 1, -1


@dataclass
class Cand:
    """One matched input of a (mode, input) group: ∃u (Def. 3) or ∃ǔ (Def. 2)."""

    idx: int                    # index in the candidate list (replay's key)
    j: int                      # abstract input index (successor table)
    u: tuple                    # plant input of the plant successor
    lamd: Fraction              # λ d(·, ·)
    succ: Succ
    disabled: np.ndarray | None  # bool (N,): the abstract input is disabled at the cell (Def. 2)


@dataclass
class Violation:
    """A cell, δ = ξ − x̂, ε and the disturbance ``ws[(candidate, edge)]`` used along each
    reported edge; ``exact`` False for a model with algebraic numbers."""

    cell: int
    delta: list
    eps: Fraction
    ws: dict
    exact: bool = True
    direction: list | None = None     # δ = ρ(ε)·direction for a large ε (expanding map)
    # the enclosure terms of enclosed maps: d[(candidate, edge)] given as values, or as
    # (signs σ, map name, plant input): d_k = σ_k·(the exact bound at the witness's ξ and w)
    ds: dict = field(default_factory=dict)
    dsign: dict = field(default_factory=dict)
    relaxed: bool = False             # found under the enclosure's linear relaxation (may not replay)
    more: list = field(default_factory=list)    # further witnesses to try when this one does not replay
