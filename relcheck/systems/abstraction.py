"""Exact grid abstractions Ŝ and Š of an affine plant (Sec. 6).

``r̂(x̂, û)`` holds, for every mode edge ``m → m'`` with map ``(A, B, c)``, the state
``(rd(A x̂ + B û + c), m')``.  The rounding is exact integer arithmetic on the lattice
indices (``x̂ = 2ηk``), vectorised with numpy.  A successor outside the domain box
disables ``û`` at ``x̂`` (``block``) or is removed (``drop``) (docs/semantics.md §1.4).

Disturbances ``E w`` are not part of the abstraction: it is built from the nominal map
(``w = 0``) and the relation obligations quantify over every ``w ∈ W``, so κ has to
absorb the disturbance.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..model.design import AffineMap, Design, GridAbstraction, Plant
from ..model.lattice import Lattice, round_int_array
from .finite import FiniteSystem

_INT64_SAFE = 2 ** 62

# Peak memory of _build_table (tracemalloc, numpy buffers included; docs/design-format.md,
# *Resource budget*), measured on 14 shapes (n = 1..4, 1..30 modes, 1..8 inputs, 1..5
# edges per mode, 10⁴..10⁶ cells): peak ≈ 97 B × T + 29 B × n·C, T = C·U·E the bound on
# the transitions before duplicates and blocked pairs are removed.  The constants below
# are those rounded up (the estimate was 12-25 % above every measured peak).
BYTES_PER_TRANSITION = 104
BYTES_PER_CELL_AXIS = 32
BYTES_PER_PAIR = 16           # the finite system's offset table, per (state, input)


@dataclass(frozen=True)
class TableEstimate:
    """What building the transition table of one grid abstraction costs (an upper
    bound): ``cells`` per mode × ``modes``, ``inputs`` abstract inputs, ``edges`` mode
    edges in all; ``transitions`` ≤ cells · inputs · edges."""

    name: str
    cells: int
    modes: int
    inputs: int
    edges: int
    n: int

    @property
    def transitions(self) -> int:
        """An upper bound on the transitions: cells · inputs · edges."""
        return self.cells * self.inputs * self.edges

    @property
    def bytes(self) -> int:
        """The estimated peak bytes of building the table (docs/design-format.md, *Resource budget*)."""
        return (BYTES_PER_TRANSITION * self.transitions + BYTES_PER_CELL_AXIS * self.n * self.cells
                + BYTES_PER_PAIR * self.cells * self.modes * self.inputs + 2 ** 20)


def table_estimate(design: Design, name: str) -> TableEstimate:
    """The memory bound of :func:`_build_table` for the abstraction ``name`` (exact
    integers; nothing is allocated)."""
    spec = design.abstractions[name]
    p = design.plant
    return TableEstimate(name, Lattice.of(spec).size, len(p.modes), len(spec.inputs), len(p.edges), p.n)


def used_abstractions(design: Design) -> tuple[str, ...]:
    """The abstractions the pipeline uses: those of the c- and o-relations (sorted)."""
    return tuple(sorted({design.relations[r].abstraction for r in ("c", "o") if r in design.relations}))


class GridSystem:
    """A grid abstraction together with its finite system and the design data.

    The transition table (``system``, ``blocked_pairs``, ``dead_pairs_drop``) is built on
    first use: the symbolic engine never needs it (its queries encode the rounding), so a
    lattice of 10⁹ or more cells can be checked without materialising it.  Single cells are
    available exactly through :meth:`cell_successors` (Fraction arithmetic, independent of
    the vectorised builder), which the replay of counterexamples uses."""

    def __init__(self, spec: GridAbstraction, plant: Plant, lattice: Lattice, system: FiniteSystem | None = None,
                 blocked_pairs: int | None = None, dead_pairs_drop: int | None = None, design: Design | None = None):
        self.spec, self.plant, self.lattice = spec, plant, lattice
        self._system, self._blocked, self._dead = system, blocked_pairs, dead_pairs_drop
        self._design = design
        self._state_cache: dict = {}

    def _build(self):
        if self._system is None:
            built = _build_table(self._design, self.spec.name)
            self._system, self._blocked, self._dead = built
        return self._system

    @property
    def system(self) -> FiniteSystem:
        """The finite system Ŝ (Def. 1), built on first use."""
        return self._build()

    @property
    def blocked_pairs(self) -> int:
        """(state, input) pairs with some successor outside the domain."""
        self._build()
        return self._blocked

    @property
    def dead_pairs_drop(self) -> int:
        """Pairs with every successor outside the domain (disabled under drop too)."""
        self._build()
        return self._dead

    def cell_successors(self, sid: int, j: int) -> list[int]:
        """r̂(x̂, û_j) of one state, exactly (empty when û_j is disabled at x̂)."""
        mode, k = self.state_of(sid)
        lat = self.lattice
        out, leaves = set(), False
        for e in self.plant.edges_from(mode, self.spec.inputs[j]):
            kp = lat.round_point(self.plant.maps[e.map].apply(lat.point(k), self.spec.inputs[j]))
            if lat.contains_k(kp):
                out.add(self.state_id(e.target, kp))
            else:
                leaves = True
        if leaves and self.spec.out_of_domain == "block":
            return []
        return sorted(out)

    def cell_enabled(self, sid: int) -> list[int]:
        """Û(x̂) of one state, exactly."""
        return [j for j in range(len(self.spec.inputs)) if self.cell_successors(sid, j)]

    @property
    def modes(self) -> tuple[str, ...]:
        """The plant's modes (the abstraction has the plant's mode edges; docs/semantics.md §1.12)."""
        return self.plant.modes

    @property
    def ncells(self) -> int:
        """The number of lattice cells per mode."""
        return self.lattice.size

    def state_id(self, mode: str, k) -> int:
        """The state id of (``mode``, lattice index ``k``)."""
        return self.plant.mode_index(mode) * self.ncells + self.lattice.index_of(k)

    def state_of(self, sid: int) -> tuple[str, tuple[int, ...]]:
        """(mode, lattice index) of the state id ``sid``."""
        got = self._state_cache.get(sid)
        if got is None:
            m, c = divmod(int(sid), self.ncells)
            got = self._state_cache[sid] = (self.plant.modes[m], self.lattice.k_of(c))
        return got

    def describe_state(self, sid: int) -> dict:
        """The state ``sid`` for a report: mode, index and exact point."""
        mode, k = self.state_of(sid)
        return {"mode": mode, "index": list(k), "point": [str(x) for x in self.lattice.point(k)]}

    @property
    def inputs(self) -> tuple[tuple[Fraction, ...], ...]:
        """The abstract inputs Û of the abstraction."""
        return self.spec.inputs


def _row_integer_form(Amap: AffineMap, u, lat: Lattice, i: int):
    """``t_i = (A x̂ + B u + c)_i / (2η_i) = (Σ_j a_j k_j + b) / D`` with integers."""
    eta = lat.eta
    coef = [Amap.A[i][j] * eta[j] / eta[i] for j in range(lat.n)]
    const = (sum((Amap.B[i][q] * u[q] for q in range(len(u))), Fraction(0)) + Amap.c[i]) / (2 * eta[i])
    D = math.lcm(*(c.denominator for c in coef), const.denominator)
    return [int(c * D) for c in coef], int(const * D), D


def successor_indices(Amap: AffineMap, u, lat: Lattice, kgrid, ties: str) -> list[np.ndarray]:
    """Lattice indices of ``rd(A x̂ + B u + c)`` for every cell (exact)."""
    out = []
    for i in range(lat.n):
        a, b, D = _row_integer_form(Amap, u, lat, i)
        bound = sum(abs(aj) * max(abs(lo), abs(hi)) for aj, lo, hi in zip(a, lat.k_lo, lat.k_hi)) + abs(b)
        if 2 * bound + D < _INT64_SAFE and 2 * D < _INT64_SAFE and all(abs(aj) < _INT64_SAFE for aj in a) and abs(b) < _INT64_SAFE:
            T = np.full(kgrid[0].shape, b, dtype=np.int64)
            for aj, kj in zip(a, kgrid):
                if aj:
                    T += aj * kj
            k = round_int_array(T, D, ties)
        else:  # exact big integers (object arrays): slow but never wrong
            T = np.full(kgrid[0].shape, b, dtype=object)
            for aj, kj in zip(a, kgrid):
                if aj:
                    T = T + aj * kj.astype(object)
            k = round_int_array(T, D, ties)
        # a successor index beyond the lattice only matters as "outside the domain": clip it
        # to one step outside (exact comparisons), so that it fits int64 (η = 1e-19 with
        # an input of 10 gives k ≈ 5·10¹⁹)
        lo, hi = lat.k_lo[i] - 1, lat.k_hi[i] + 1
        out.append(np.minimum(np.maximum(k, lo), hi).astype(np.int64))
    return out


def build_abstraction(design: Design, name: str) -> GridSystem:
    """The grid abstraction ``name``; its finite system is built exactly on first use."""
    spec = design.abstractions[name]
    return GridSystem(spec, design.plant, Lattice.of(spec), design=design)


def _build_table(design: Design, name: str):
    """Build the finite system of the grid abstraction ``name`` exactly (vectorised)."""
    spec = design.abstractions[name]
    plant = design.plant
    lat = Lattice.of(spec)
    kgrid = lat.k_grid()
    ncells = lat.size
    nU = len(spec.inputs)
    cell_ids = np.arange(ncells, dtype=np.int64)
    src_parts, inp_parts, dst_parts = [], [], []
    blocked = dead = 0
    strides = np.cumprod((1,) + lat.shape[::-1])[:-1][::-1]
    for mi, mode in enumerate(plant.modes):
        for j, u in enumerate(spec.inputs):
            edges = plant.edges_from(mode, u)
            succ, oks = [], []
            for e in edges:
                kp = successor_indices(plant.maps[e.map], u, lat, kgrid, spec.ties)
                ok = np.ones(ncells, dtype=bool)
                flat = np.zeros(ncells, dtype=np.int64)
                for i in range(lat.n):
                    ok &= (kp[i] >= lat.k_lo[i]) & (kp[i] <= lat.k_hi[i])
                    flat += (kp[i] - lat.k_lo[i]) * strides[i]
                tgt = plant.mode_index(e.target)
                succ.append(tgt * ncells + flat)
                oks.append(ok)
            all_ok = np.logical_and.reduce(oks)
            any_ok = np.logical_or.reduce(oks)
            blocked += int(np.count_nonzero(~all_ok))
            dead += int(np.count_nonzero(~any_ok))
            for s, ok in zip(succ, oks):
                keep = all_ok if spec.out_of_domain == "block" else ok
                src_parts.append(mi * ncells + cell_ids[keep])
                inp_parts.append(np.full(int(np.count_nonzero(keep)), j, dtype=np.int64))
                dst_parts.append(s[keep])
    src = np.concatenate(src_parts)
    inp = np.concatenate(inp_parts)
    dst = np.concatenate(dst_parts)
    nstates = len(plant.modes) * ncells
    # remove duplicate transitions (two edges may round to the same state)
    if nstates * nU * nstates < 2 ** 63:
        key = (src * nU + inp) * nstates + dst
        key, first = np.unique(key, return_index=True)
    else:                         # the packed key would overflow int64: sort the triples
        order = np.lexsort((dst, inp, src))
        src, inp, dst = src[order], inp[order], dst[order]
        first = np.flatnonzero(np.concatenate(([True], (np.diff(src) != 0) | (np.diff(inp) != 0)
                                               | (np.diff(dst) != 0))))
    src, inp, dst = src[first], inp[first], dst[first]
    init = np.array(sorted({plant.mode_index(m) * ncells + lat.index_of(lat.round_point(p))
                            for m, p in spec.initial}), dtype=np.int64)

    def state_label(sid, _lat=lat, _n=ncells, _modes=plant.modes):
        m, c = divmod(int(sid), _n)
        return (_modes[m], _lat.point(_lat.k_of(c)))

    system = FiniteSystem(nstates, nU, init, src, inp, dst, state_label=state_label,
                          input_label=lambda j, _u=spec.inputs: _u[j], name=name)
    return system, blocked, dead
