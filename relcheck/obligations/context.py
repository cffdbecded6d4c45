"""What an obligation run needs: the design, its built abstractions and relation models,
and the run options (timeout, engine, band, SMT-LIB2 capture)."""
from __future__ import annotations

from dataclasses import dataclass, field
from functools import cached_property

from ..systems.abstraction import GridSystem, build_abstraction
from ..model.design import Design
from ..systems.relations import RelationModel


@dataclass
class Options:
    timeout_s: float = 60.0
    engine: str = "auto"          # auto | symbolic | explicit
    keep_smt2: bool = False
    # split the negated step below the (mode, input) level (docs/semantics.md §2.5):
    # "auto" splits only the tightest-κ optimisation, True / False always / never
    decompose: bool | str = "auto"

    def splits(self, optimising: bool) -> bool:
        return optimising if self.decompose == "auto" else bool(self.decompose)

    @property
    def timeout_ms(self) -> int:
        return max(1, int(self.timeout_s * 1000))


@dataclass
class CheckContext:
    design: Design
    options: Options = field(default_factory=Options)
    overrides: dict = field(default_factory=dict)   # e.g. {"c": Relation(...)} for tightest search

    @cached_property
    def grids(self) -> dict[str, GridSystem]:
        names = {self.design.relations[r].abstraction for r in ("c", "o")}
        return {n: build_abstraction(self.design, n) for n in sorted(names)}

    def relation(self, role: str) -> RelationModel:
        rel = self.overrides.get(role, self.design.relations[role])
        return RelationModel(rel, self.grids[rel.abstraction], self.design.plant)

    def plant_inputs(self):
        p = self.design.plant
        return p.inputs.values if p.inputs.kind == "finite" else None

