"""What an obligation run needs: the design, its built abstractions and relation models,
and the run options (timeout, engine, SMT-LIB2 capture, decomposition)."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

from ..systems.abstraction import GridSystem, build_abstraction
from ..model.design import Design
from ..systems.relations import RelationModel


@dataclass
class Options:
    """How an obligation run asks its queries: the per-query timeout, the engine (``auto``,
    ``symbolic``, ``explicit``), whether the SMT-LIB2 texts are kept for the report, and the
    decomposition of the negated step (docs/semantics.md §2.5)."""

    timeout_s: float = 60.0
    engine: str = "auto"          # auto | symbolic | explicit
    keep_smt2: bool = False
    # split the negated step below the (mode, input) level (docs/semantics.md §2.5):
    # "auto" splits only the tightest-κ optimisation, True / False always / never
    decompose: bool | str = "auto"

    def splits(self, optimising: bool) -> bool:
        """Whether the negated step is split below the (mode, input) level: with ``"auto"``
        only when ``optimising`` (the tightest-κ search)."""
        return optimising if self.decompose == "auto" else bool(self.decompose)

    @property
    def timeout_ms(self) -> int:
        """The per-query timeout in milliseconds (at least 1)."""
        return max(1, int(self.timeout_s * 1000))


@dataclass
class CheckContext:
    """What an obligation needs: the design, the options, the built grid abstractions (built
    once, on first use) and, per role (``c``, ``o``), the relation model; ``overrides``
    replaces a relation (the tightest-κ search tries other κ this way)."""

    design: Design
    options: Options = field(default_factory=Options)
    overrides: dict = field(default_factory=dict)   # e.g. {"c": Relation(...)} for tightest search
    # where the explicit engine may send per-mode shards (an executor whose tasks leave this
    # process, Dask: relcheck.obligations.explicit.shards); never pickled with the context
    executor: object = field(default=None, compare=False, repr=False)

    def __getstate__(self):
        state = dict(self.__dict__)
        state["executor"] = None
        return state

    @cached_property
    def grids(self) -> dict[str, GridSystem]:
        """The grid abstractions the relations use, by name (Ŝ and Š; built on first use)."""
        names = {self.design.relations[r].abstraction for r in self.roles}
        return {n: build_abstraction(self.design, n) for n in sorted(names)}

    @property
    def roles(self) -> tuple[str, ...]:
        """The relations of the design: ("c", "o"), or ("c",) for a state-feedback design."""
        return tuple(r for r in ("c", "o") if r in self.design.relations)

    def relation(self, role: str) -> RelationModel:
        """The :class:`~relcheck.systems.relations.RelationModel` of role ``c`` (R, Def. 3) or
        ``o`` (Ř, Def. 2), with ``overrides`` applied."""
        rel = self.overrides.get(role, self.design.relations[role])
        return RelationModel(rel, self.grids[rel.abstraction], self.design.plant)

    def plant_inputs(self):
        """The plant's input values when U is finite; None for a box input set."""
        p = self.design.plant
        return p.inputs.values if p.inputs.kind == "finite" else None

