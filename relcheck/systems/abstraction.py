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
# *Resource budget*), measured on 16 shapes (n = 1..4, 1..30 modes, 1..8 inputs, 1..5
# edges per mode, 10⁴..10⁶ cells), T = C·U·E the bound on the transitions before
# duplicates and blocked pairs are removed, P = C·M·U the (state, input) pairs.  The
# constants below are a fit rounded up: the estimate is 19–59 % above every measured peak
# of at least 10⁵ transitions.
BYTES_PER_TRANSITION = 34
BYTES_PER_CELL_AXIS = 8
BYTES_PER_PAIR = 44           # the per-mode block, the finite system's offset table, per (state, input)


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


def _affine(a, b: int, kgrid, shape, dtype) -> np.ndarray:
    """``b + Σ_j a_j k_j`` on the (broadcast) index arrays, as an array of ``shape``
    (``b`` is added to the first term, before it is broadcast)."""
    T = None
    for aj, kj in zip(a, kgrid):
        if aj:
            term = aj * (kj if dtype is np.int64 else kj.astype(object))
            T = term + b if T is None else T + term
    if T is None:
        return np.full(shape, b, dtype=dtype)
    return np.array(np.broadcast_to(T, shape)) if T.shape != tuple(shape) else T


def _fixed_point_form(a, b: int, D: int, kb):
    """Integers ``(Q, Q0, K, P)`` with ``(t + ½)·2^P ∈ [V − K, V + K + 1)`` for
    ``V = Σ_j Q_j k_j + Q0`` and every cell (``|k_j| ≤ kb_j``), all of ``|V| + K + 1`` below
    2⁶² (int64-safe); ``None`` when no P ≥ 8 with 2^P > 64 K fits.  ``Q_j = ⌊a_j 2^P / D⌋`` and ``Q0 =
    ⌊(b/D + ½) 2^P⌋`` leave errors e ∈ [0, 1) each, so the error Σ_j e_j k_j + e_0 of V lies
    in [−K, K + 1) with ``K = Σ_j kb_j``."""
    K = sum(kb)
    M = -(-(sum(abs(aj) * m for aj, m in zip(a, kb)) + abs(b)) // D) + 1     # ≥ |t + ½| + ½
    P = min(61 - M.bit_length(), 60)
    while P >= 8 and (1 << P) > 64 * K:       # else too many cells would be uncertain
        Q = [(aj << P) // D if m else 0 for aj, m in zip(a, kb)]      # k_j = 0: no term
        Q0 = ((2 * b + D) << (P - 1)) // D
        if sum(abs(q) * m for q, m in zip(Q, kb)) + abs(Q0) + K + 1 < _INT64_SAFE:
            return Q, Q0, K, P
        P -= 1
    return None


def _round_filtered(a, b: int, D: int, kgrid, shape, kb, ties: str) -> np.ndarray | None:
    """``rd((Σ_j a_j k_j + b) / D)`` exactly, for coefficients too large for exact int64
    arithmetic: a fixed-point filter in int64 decides every cell whose rounding the error
    bound of :func:`_fixed_point_form` cannot change; the others (within 2K·2^-P of a
    rounding boundary, the exact ties among them) are recomputed with Python integers.

    With w = (t + ½)·2^P ∈ [V − K, V + K + 1): if no multiple of 2^P lies in [V − K, V + K]
    then t + ½ is not an integer (t is no tie, so every tie rule rounds t to ⌊t + ½⌋) and
    ⌊t + ½⌋ = ⌊(V − K) / 2^P⌋.  ``None`` when no fixed-point form fits int64."""
    form = _fixed_point_form(a, b, D, kb)
    if form is None:
        return None
    Q, Q0, K, P = form
    # L = V − K − 1; with r = (V − K) mod 2^P, a multiple of 2^P lies in [V − K, V + K]
    # iff r = 0 or r + 2K ≥ 2^P, iff L mod 2^P ≥ 2^P − 1 − 2K; otherwise r ≥ 1 and
    # ⌊L / 2^P⌋ = ⌊(V − K) / 2^P⌋ (arithmetic shift: floor for negative L too)
    L = _affine(Q, Q0 - K - 1, kgrid, shape, np.int64)
    mask = (1 << P) - 1
    unsure = (L & mask) >= mask - 2 * K
    k = L >> P
    if unsure.any():
        cells = [np.broadcast_to(kj, shape)[unsure] for kj in kgrid]
        T = np.full(cells[0].shape, b, dtype=object)
        for aj, kj in zip(a, cells):
            if aj:
                T = T + aj * kj.astype(object)
        k[unsure] = round_int_array(T, D, ties)
    return k


def successor_indices(Amap: AffineMap, u, lat: Lattice, kgrid, ties: str) -> list[np.ndarray]:
    """Lattice indices of ``rd(A x̂ + B u + c)`` for every cell (exact).

    ``kgrid`` holds the per-axis lattice indices of the cells: flat arrays of equal length,
    or arrays that broadcast against each other (the builder passes one axis per array,
    ``np.meshgrid(..., sparse=True)``); the results have the broadcast shape.  Each axis
    takes the first route that applies: exact int64 arithmetic when the bounds allow it,
    else the int64 fixed-point filter with the uncertain cells redone in Python integers
    (:func:`_round_filtered`), else Python integers on every cell."""
    shape = np.broadcast_shapes(*(np.shape(kj) for kj in kgrid))
    kb = [max(abs(lo), abs(hi)) for lo, hi in zip(lat.k_lo, lat.k_hi)]
    out = []
    for i in range(lat.n):
        a, b, D = _row_integer_form(Amap, u, lat, i)
        bound = sum(abs(aj) * m for aj, m in zip(a, kb)) + abs(b)
        k = None
        if 2 * bound + D < _INT64_SAFE and 2 * D < _INT64_SAFE and all(abs(aj) < _INT64_SAFE for aj in a) and abs(b) < _INT64_SAFE:
            k = round_int_array(_affine(a, b, kgrid, shape, np.int64), D, ties)
        else:
            k = _round_filtered(a, b, D, kgrid, shape, kb, ties)
            if k is None:    # exact big integers (object arrays): slow but never wrong
                k = round_int_array(_affine(a, b, kgrid, shape, object), D, ties)
        # a successor index beyond the lattice only matters as "outside the domain": clip it
        # to one step outside (exact comparisons), so that it fits int64 (η = 1e-19 with
        # an input of 10 gives k ≈ 5·10¹⁹)
        lo, hi = lat.k_lo[i] - 1, lat.k_hi[i] + 1
        if k.dtype == np.int64:
            out.append(np.clip(k, lo, hi, out=k))
        else:
            out.append(np.minimum(np.maximum(k, lo), hi).astype(np.int64))
    return out


def build_abstraction(design: Design, name: str) -> GridSystem:
    """The grid abstraction ``name``; its finite system is built exactly on first use."""
    spec = design.abstractions[name]
    return GridSystem(spec, design.plant, Lattice.of(spec), design=design)


def _build_table(design: Design, name: str):
    """Build the finite system of the grid abstraction ``name`` exactly (vectorised).

    The successors of one map under one input do not depend on the mode: they are computed
    once per (map, input) on the broadcast index grid and shared by every edge.  Mode by
    mode, a block ``succ[cell, input, edge]`` of successor ids (``nstates`` marks none) is
    filled, sorted along the edges with repeats removed, and read out in C order: the
    transitions come out sorted by (source, input, target) and unique, as FiniteSystem
    stores them."""
    spec = design.abstractions[name]
    plant = design.plant
    lat = Lattice.of(spec)
    axes = [np.arange(lo, hi + 1, dtype=np.int64) for lo, hi in zip(lat.k_lo, lat.k_hi)]
    kgrid = np.meshgrid(*axes, indexing="ij", sparse=True)
    ncells, nU, nM = lat.size, len(spec.inputs), len(plant.modes)
    nstates = nM * ncells
    none = np.int64(nstates)                 # "no successor": sorts after every state id
    strides = np.cumprod((1,) + lat.shape[::-1])[:-1][::-1]
    block_sem = spec.out_of_domain == "block"
    cache: dict = {}

    def successors(mapname: str, j: int):
        """(flat cell index of rd(A x̂ + B û_j + c), inside the domain) for every cell."""
        got = cache.get((mapname, j))
        if got is None:
            kp = successor_indices(plant.maps[mapname], spec.inputs[j], lat, kgrid, spec.ties)
            ok = np.ones(lat.shape, dtype=bool)
            flat = np.zeros(lat.shape, dtype=np.int64)
            for i in range(lat.n):
                ok &= (kp[i] >= lat.k_lo[i]) & (kp[i] <= lat.k_hi[i])
                flat += (kp[i] - lat.k_lo[i]) * strides[i]
            got = cache[(mapname, j)] = (flat.reshape(-1), ok.reshape(-1))
        return got

    dst_parts, pair_parts = [], []
    blocked = dead = 0
    for mi, mode in enumerate(plant.modes):
        per_input = [plant.edges_from(mode, u) for u in spec.inputs]
        E = max((len(es) for es in per_input), default=0)
        succ = np.full((ncells, nU, max(E, 1)), none, dtype=np.int64)
        for j, edges in enumerate(per_input):
            if not edges:                       # no dynamics (the loader refuses it): disabled
                dead += ncells
                continue
            parts = [successors(e.map, j) for e in edges]
            all_ok = np.logical_and.reduce([ok for _, ok in parts])
            any_ok = np.logical_or.reduce([ok for _, ok in parts])
            blocked += int(np.count_nonzero(~all_ok))
            dead += int(np.count_nonzero(~any_ok))
            for ei, (e, (flat, ok)) in enumerate(zip(edges, parts)):
                keep = all_ok if block_sem else ok
                col = succ[:, j, ei]
                col[keep] = flat[keep] + plant.mode_index(e.target) * ncells
        first_pair = mi * ncells * nU
        if E <= 1:                              # at most one successor per pair
            succ = succ.reshape(-1)
            pairs = np.flatnonzero(succ != none)
            dst_parts.append(succ[pairs])
            pairs += first_pair
        else:                                   # two edges may round to the same state
            succ.sort(axis=2)
            rep = succ[:, :, 1:] == succ[:, :, :-1]
            succ[:, :, 1:][rep] = none
            present = succ != none
            dst_parts.append(succ[present])
            pairs = np.repeat(np.arange(first_pair, first_pair + ncells * nU, dtype=np.int64),
                              present.sum(axis=2).reshape(-1))
            del present, rep
        pair_parts.append(pairs)
        del succ, pairs
    cache.clear()
    dst = np.concatenate(dst_parts)
    del dst_parts
    src = np.concatenate(pair_parts)       # the pair x·|U| + u of every transition
    del pair_parts
    inp = src % nU
    src //= nU
    init = np.array(sorted({plant.mode_index(m) * ncells + lat.index_of(lat.round_point(p))
                            for m, p in spec.initial}), dtype=np.int64)

    def state_label(sid, _lat=lat, _n=ncells, _modes=plant.modes):
        m, c = divmod(int(sid), _n)
        return (_modes[m], _lat.point(_lat.k_of(c)))

    system = FiniteSystem(nstates, nU, init, src, inp, dst, state_label=state_label,
                          input_label=lambda j, _u=spec.inputs: _u[j], name=name)
    return system, blocked, dead
