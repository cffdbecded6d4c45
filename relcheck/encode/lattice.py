"""SMT encodings of the grid abstractions: cells, abstract successors, enabled inputs.

A lattice cell is a vector of bounded integer variables ``k`` with ``x̂ = 2η∘k``; the
abstract successor along a mode edge is an integer vector ``k'`` with
``k' = rd((A x̂ + B û + c) / 2η)`` as integer constraints (:func:`relcheck.encode.rounding.round_to`),
so one query covers every cell and the number of queries does not grow with the grid
(docs/semantics.md §2.1–2.2).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

from ..model.design import Edge
from ..smt.text import Term, and_, lin, or_
from .rounding import round_to


@dataclass
class SymCell:
    """A cell of a grid abstraction in a query: the bounded integer indices k and the point
    x̂ = 2ηk as real terms (docs/semantics.md §2.1)."""

    k: list          # integer variables
    point: list      # real terms 2η_i k_i


@dataclass
class SymSucc:
    """One abstract successor along a mode edge: its rounded indices k' = rd(…), its point,
    and the formula ``present`` (it lies in the domain; §2.2)."""

    edge: Edge
    k: list
    point: list
    present: str     # formula: the successor lies in the domain


def sym_cell(q, grid, tag: str) -> SymCell:
    """A cell of ``grid`` (bounded integer indices) and its lattice point."""
    lat = grid.lattice
    k = [q.int(f"{tag}_k{i}") for i in range(lat.n)]
    for i, ki in enumerate(k):
        q.add(ki >= lat.k_lo[i], ki <= lat.k_hi[i])
    return SymCell(k, [ki * (2 * lat.eta[i]) for i, ki in enumerate(k)])


def cell_vars(grid, tag: str = "c") -> list:
    """The integer variables of :func:`sym_cell` with ``tag``, by name."""
    return [Term.var(f"{tag}_k{i}", "Int") for i in range(grid.lattice.n)]


def sym_successors(q, grid, cell: SymCell, mode: str, u, tag: str) -> list[SymSucc]:
    """Abstract successors of ``cell`` in ``mode`` under the constant abstract input ``u``,
    one per mode edge enabled by ``u`` (``rd`` with the grid's tie rule).  Edges with the
    same map round the same point: they share one set of variables, named after the map,
    so the rounding text of a (map, input) is the same in every mode and built once per
    grid (``cell`` must be the :func:`sym_cell` with tag ``c``)."""
    plant = grid.plant
    cache = grid.__dict__.setdefault("_encoded", {})
    maps = list(plant.maps)
    out = []
    for e in plant.edges_from(mode, u):
        key = ("succ", e.map, tuple(u), tag)
        got = cache.get(key)
        if got is None:
            got = cache[key] = _rounded(grid, plant.maps[e.map], u, f"{tag}_m{maps.index(e.map)}")
        kp, pt, present, decls, cons = got
        for name in decls:
            q.int(name)
        q.add(*cons)
        out.append(SymSucc(e, kp, pt, present))
    return out


def _rounded(grid, A, u, tag):
    """The successor indices k' = rd((A x̂ + B u + c)/2η) of the cell ``c_k`` as text."""
    lat = grid.lattice
    k = [Term.var(f"c_k{i}", "Int") for i in range(lat.n)]
    kp = [Term.var(f"{tag}_k{i}", "Int") for i in range(lat.n)]
    cons, present = [], []
    for i in range(lat.n):
        coef = [A.A[i][j] * lat.eta[j] / lat.eta[i] for j in range(lat.n)]
        const = (sum((A.B[i][p] * Fraction(u[p]) for p in range(len(u))), Fraction(0)) + A.c[i]) / (2 * lat.eta[i])
        cons.append(round_to(kp[i], lin(coef, k, const), grid.spec.ties))
        present.append(and_(kp[i] >= lat.k_lo[i], kp[i] <= lat.k_hi[i]))
    pt = [ki * (2 * lat.eta[i]) for i, ki in enumerate(kp)]
    return kp, pt, and_(*present), [f"{tag}_k{i}" for i in range(lat.n)], cons


def sym_enabled(grid, succs: list[SymSucc]) -> str:
    """``û ∈ Û(x̂)``: every successor in the domain (block) or some (drop), §1.4."""
    if grid.spec.out_of_domain == "block":
        return and_(*[s.present for s in succs])
    return or_(*[s.present for s in succs])


def lattice_point(grid, sid) -> list:
    """The exact lattice point of a state id of ``grid`` (constants for the encoders)."""
    return list(grid.lattice.point(grid.state_of(sid)[1]))
