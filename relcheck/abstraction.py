"""Exact grid abstractions Ŝ and Š of an affine plant (Sec. 6).

``r̂(x̂, û)`` holds, for every mode edge ``m → m'`` with map ``(A, B, c)``, the state
``(rd(A x̂ + B û + c), m')``.  The rounding is exact integer arithmetic on the lattice
indices (``x̂ = 2ηk``), vectorised with numpy.  A successor outside the domain box
disables ``û`` at ``x̂`` (``block``) or is removed (``drop``) (READING.md, decision 4).

Disturbances ``E w`` are not part of the abstraction: it is built from the nominal map
(``w = 0``) and the relation obligations quantify over every ``w ∈ W``, so κ has to
absorb the disturbance.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from .design import AffineMap, Design, GridAbstraction, Plant
from .grid import Lattice, round_int_array
from .systems import FiniteSystem

_INT64_SAFE = 2 ** 62


@dataclass
class GridSystem:
    """A grid abstraction together with its finite system and the design data."""

    spec: GridAbstraction
    plant: Plant
    lattice: Lattice
    system: FiniteSystem
    blocked_pairs: int        # (state, input) pairs with some successor outside the domain
    dead_pairs_drop: int      # pairs with every successor outside (disabled under drop too)

    @property
    def modes(self) -> tuple[str, ...]:
        return self.plant.modes

    @property
    def ncells(self) -> int:
        return self.lattice.size

    def state_id(self, mode: str, k) -> int:
        return self.plant.modes.index(mode) * self.ncells + self.lattice.index_of(k)

    def state_of(self, sid: int) -> tuple[str, tuple[int, ...]]:
        m, c = divmod(int(sid), self.ncells)
        return self.plant.modes[m], self.lattice.k_of(c)

    def describe_state(self, sid: int) -> dict:
        mode, k = self.state_of(sid)
        return {"mode": mode, "index": list(k), "point": [str(x) for x in self.lattice.point(k)]}

    @property
    def inputs(self) -> tuple[tuple[Fraction, ...], ...]:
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
            out.append(round_int_array(T, D, ties))
        else:  # exact big integers (object arrays): slow but never wrong
            T = np.full(kgrid[0].shape, b, dtype=object)
            for aj, kj in zip(a, kgrid):
                if aj:
                    T = T + aj * kj.astype(object)
            out.append(round_int_array(T, D, ties).astype(np.int64))
    return out


def build_abstraction(design: Design, name: str) -> GridSystem:
    """Build the finite system of the grid abstraction ``name`` exactly."""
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
        edges = plant.edges_from(mode)
        for j, u in enumerate(spec.inputs):
            succ, oks = [], []
            for e in edges:
                kp = successor_indices(plant.maps[e.map], u, lat, kgrid, spec.ties)
                ok = np.ones(ncells, dtype=bool)
                flat = np.zeros(ncells, dtype=np.int64)
                for i in range(lat.n):
                    ok &= (kp[i] >= lat.k_lo[i]) & (kp[i] <= lat.k_hi[i])
                    flat += (kp[i] - lat.k_lo[i]) * strides[i]
                tgt = plant.modes.index(e.target)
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
    # remove duplicate transitions (two edges may round to the same state)
    key = (src * nU + inp) * (len(plant.modes) * ncells) + dst
    key, first = np.unique(key, return_index=True)
    src, inp, dst = src[first], inp[first], dst[first]
    init = np.array(sorted({plant.modes.index(m) * ncells + lat.index_of(lat.round_point(p))
                            for m, p in spec.initial}), dtype=np.int64)
    nstates = len(plant.modes) * ncells

    def state_label(sid, _lat=lat, _n=ncells, _modes=plant.modes):
        m, c = divmod(int(sid), _n)
        return (_modes[m], _lat.point(_lat.k_of(c)))

    system = FiniteSystem(nstates, nU, init, src, inp, dst, state_label=state_label,
                          input_label=lambda j, _u=spec.inputs: _u[j], name=name)
    return GridSystem(spec, plant, lat, system, blocked, dead)
