"""A grid system whose transition table is computed on demand, cell by cell.

:class:`relcheck.obligations.context.CheckContext` builds every abstraction eagerly
(:func:`relcheck.systems.abstraction.build_abstraction`), which needs memory linear in the number
of cells: beyond about 10⁷ cells on this machine it cannot be built at all.  The symbolic
engine does not read the table (its queries encode the rounding); only the exact replay of a
counterexample reads ``system.post`` / ``system.enabled`` of one cell.  For the large
symbolic benchmarks the bench therefore installs a :class:`LazyGridSystem`, which computes
those per cell with the library's own exact rounding (:func:`successor_indices`) and the
same block/drop rule as the builder; :func:`check_against_builder` compares it with the
builder on a small lattice before it is used.
"""
from __future__ import annotations

import numpy as np

from relcheck.systems.abstraction import GridSystem, build_abstraction, successor_indices
from relcheck.model.lattice import Lattice
from relcheck.obligations.context import CheckContext, Options


class LazySystem:
    def __init__(self, design, name: str, lat: Lattice):
        self.spec = design.abstractions[name]
        self.plant = design.plant
        self.lat = lat
        self.ncells = lat.size
        self.n_states = len(self.plant.modes) * self.ncells
        self.n_inputs = len(self.spec.inputs)
        self.initial = np.array(sorted({self.plant.modes.index(m) * self.ncells + lat.index_of(lat.round_point(p))
                                        for m, p in self.spec.initial}), dtype=np.int64)
        self.name = name

    @property
    def offsets(self):
        # the explicit engine reads the whole table through ``offsets``: signal that there
        # is none, the way the library's callers expect (tightest_kappa falls back to the
        # symbolic optimisation route)
        from relcheck.obligations.explicit import ExplicitUnsupported
        raise ExplicitUnsupported("lazy grid system (bench): no materialised transition table")

    @property
    def n_transitions(self):
        raise NotImplementedError("lazy system: the transition table is not materialised")

    def post(self, x: int, u: int) -> np.ndarray:
        mi, c = divmod(int(x), self.ncells)
        mode = self.plant.modes[mi]
        k = self.lat.k_of(c)
        kgrid = [np.array([ki], dtype=np.int64) for ki in k]
        out, oks = [], []
        for e in self.plant.edges_from(mode):
            kp = [int(v[0]) for v in successor_indices(self.plant.maps[e.map], self.spec.inputs[u], self.lat,
                                                         kgrid, self.spec.ties)]
            ok = self.lat.contains_k(kp)
            oks.append(ok)
            if ok:
                out.append(self.plant.modes.index(e.target) * self.ncells + self.lat.index_of(kp))
        if self.spec.out_of_domain == "block" and not all(oks):
            out = []
        return np.array(sorted(set(out)), dtype=np.int64)

    def enabled(self, x: int) -> list[int]:
        return [u for u in range(self.n_inputs) if len(self.post(x, u))]


def lazy_grid(design, name: str) -> GridSystem:
    spec = design.abstractions[name]
    lat = Lattice.of(spec)
    return GridSystem(spec, design.plant, lat, LazySystem(design, name, lat), -1, -1)


def lazy_context(design, timeout_s: float = 600.0, lazy=("c",)) -> CheckContext:
    """A CheckContext whose abstractions named in ``lazy`` are :class:`LazyGridSystem`."""
    ctx = CheckContext(design, Options(timeout_s=timeout_s))
    names = {design.relations[r].abstraction for r in ("c", "o")}
    ctx.__dict__["grids"] = {n: (lazy_grid(design, n) if n in lazy else build_abstraction(design, n))
                             for n in sorted(names)}
    return ctx


def check_against_builder(design, name: str = "c") -> int:
    """Every ``post`` of the lazy system equals the built table's (small lattices only)."""
    built = build_abstraction(design, name).system
    lz = lazy_grid(design, name).system
    for x in range(built.n_states):
        for u in range(built.n_inputs):
            a, b = built.post(x, u), lz.post(x, u)
            if not np.array_equal(np.sort(a), b):
                raise AssertionError(f"lazy system differs from the builder at state {x}, input {u}: {a} vs {b}")
    return built.n_states * built.n_inputs
