"""Shared SMT encodings of the grid abstractions and the affine plant.

A lattice cell is a vector of bounded integer variables ``k`` with ``x̂ = 2η∘k``; the
abstract successor along a mode edge is an integer vector ``k'`` with
``k' = rd((A x̂ + B û + c) / 2η)`` as integer constraints (:func:`relcheck.systems.relations.smt_round`),
so one query covers every cell and the number of queries does not grow with the grid.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..systems.abstraction import GridSystem
from ..model.design import AffineMap, Edge, Plant
from ..systems.relations import smt_round


@dataclass
class SymCell:
    k: list          # integer variables
    point: list      # real terms 2η_i k_i


@dataclass
class SymSucc:
    edge: Edge
    k: list
    point: list
    present: object  # formula: the successor lies in the domain


def sym_cell(q, grid: GridSystem, tag: str) -> SymCell:
    lat = grid.lattice
    k = [q.int(f"{tag}_k{i}") for i in range(lat.n)]
    for i, ki in enumerate(k):
        q.add(ki >= lat.k_lo[i], ki <= lat.k_hi[i])
    pt = [q.const(2 * lat.eta[i]) * q.to_real(k[i]) for i in range(lat.n)]
    return SymCell(k, pt)


def sym_successors(q, grid: GridSystem, cell: SymCell, mode: str, u, tag: str) -> list[SymSucc]:
    """Abstract successors of ``cell`` in ``mode`` under the constant abstract input ``u``,
    one per mode edge (``rd`` with the grid's tie rule)."""
    lat = grid.lattice
    plant = grid.plant
    out = []
    by_map: dict = {}      # edges with the same map round the same point: one set of variables
    for ei, e in enumerate(plant.edges_from(mode)):
        if e.map in by_map:
            kp, pt, present = by_map[e.map]
            out.append(SymSucc(e, kp, pt, present))
            continue
        A = plant.maps[e.map]
        kp = [q.int(f"{tag}_e{ei}_k{i}") for i in range(lat.n)]
        present = []
        for i in range(lat.n):
            coef = [A.A[i][j] * lat.eta[j] / lat.eta[i] for j in range(lat.n)]
            const = (sum((A.B[i][p] * Fraction(u[p]) for p in range(len(u))), Fraction(0)) + A.c[i]) / (2 * lat.eta[i])
            t = q.lin(coef, cell.k, const)
            q.add(smt_round(q, kp[i], t, grid.spec.ties))
            present.append(q.And(kp[i] >= lat.k_lo[i], kp[i] <= lat.k_hi[i]))
        pt = [q.const(2 * lat.eta[i]) * q.to_real(kp[i]) for i in range(lat.n)]
        by_map[e.map] = (kp, pt, q.And(*present))
        out.append(SymSucc(e, kp, pt, by_map[e.map][2]))
    return out


def sym_enabled(q, grid: GridSystem, succs: list[SymSucc]):
    """``û ∈ Û(x̂)``: every successor in the domain (block) or some (drop)."""
    if grid.spec.out_of_domain == "block":
        return q.And(*[s.present for s in succs])
    return q.Or(*[s.present for s in succs])


def sym_plant_succ(q, plant: Plant, amap: AffineMap, xi, u_terms, tag: str):
    """Plant successor ``A ξ + B u + c + E w`` with fresh ``w ∈ W``; returns (terms, w vars)."""
    ws = []
    if amap.E is not None:
        ws = [q.real(f"{tag}_w{p}") for p in range(len(amap.E[0]))]
        for p, wv in enumerate(ws):
            q.add(wv >= q.const(amap.W.lo[p]), wv <= q.const(amap.W.hi[p]))
    out = []
    for i in range(plant.n):
        t = q.lin(amap.A[i], xi, amap.c[i])
        for p, up in enumerate(u_terms):
            b = amap.B[i][p]
            if b == 0:
                continue
            t = t + (q.const(b * up) if isinstance(up, Fraction) else q.const(b) * up)
        if ws:
            t = t + q.lin(amap.E[i], ws)
        out.append(t)
    return out, ws
