"""The common part of the relation obligations' queries (Defs. 2, 3) and their
monotonicity condition.

Every step query speaks about one lattice cell (bounded integer indices, §2.1), a plant
state ξ related to it at a level ε ≥ κ (a real variable, so one query covers every ε:
§1.5, §2.3), and the plant successors of ξ along the mode's edges (relcheck.encode.plant).
"""
from __future__ import annotations

from dataclasses import dataclass

from ..encode.lattice import sym_cell
from ..encode.plant import successor
from .context import CheckContext
from .replay import replay_monotone
from .result import Timer
from .strategy import Family, Piece, Run, decide


@dataclass
class CellState:
    """The common part of a relation query (docs/semantics.md §2.5): the cell, the plant
    state ξ, ε and κ (a constant, or the optimiser's variable)."""

    cell: object          # SymCell
    xi: list              # the plant state's terms
    eps: object           # ε
    kappa: object         # κ: a constant, or the optimiser's variable


def cell_state(q, rm, kappa, optimise: bool, eps_max=None, cell_first=False) -> CellState:
    """A lattice cell, a plant state ξ and ε ≥ κ (≤ eps_max when given) with
    ‖W(ξ − cell)‖ ≤ ρ(ε), written as ‖W(x̂ − ξ)‖ for the acASR (``cell_first``, the
    relation's own order).  With ``optimise`` κ is a variable ≥ 0 to be maximised (the
    tightest-κ search, relcheck.obligations.tightest)."""
    rel = rm.rel
    cell = sym_cell(q, rm.grid, "c")
    xi = [q.real(f"xi{i}") for i in range(rm.plant.n)]
    eps = q.real("eps")
    if optimise:
        kap = q.real("kappa")
        q.add(kap >= 0)
        q.maximize(kap)
    else:
        kap = q.const(kappa)
    q.add(eps >= kap)
    if eps_max is not None:
        q.add(eps <= eps_max)
    cache = rm.grid.__dict__.setdefault("_encoded", {})
    key = ("ball", rm.norm, rel.scale, rel.offset, cell_first)      # the same text in every family
    if key not in cache:
        a, b = (cell.point, xi) if cell_first else (xi, cell.point)
        cache[key] = rm.norm.smt_within(a, b, eps * rel.scale + rel.offset)
    q.add(cache[key])
    return CellState(cell, xi, eps, kap)


def xi_magnitudes(rm, eps):
    """Linear upper bounds of |ξ_j| for a plant state related to a cell at level ε: the
    lattice's largest |x̂_j| plus the ball's extent ρ(ε)·e_j (the enclosure term's bound,
    relcheck.encode.plant.successor); None when no map is an enclosure."""
    if not any(m.radius is not None for m in rm.plant.maps.values()):
        return None
    lat, ext = rm.grid.lattice, rm.norm.extent
    big = [max(abs(2 * e * lo), abs(2 * e * hi)) for e, lo, hi in zip(lat.eta, lat.k_lo, lat.k_hi)]
    rho = eps * rm.rel.scale + rm.rel.offset
    return [rho * x + b for x, b in zip(ext, big)]


def plant_successors(q, plant, edges_of, xi, inputs, tag, xi_abs=None) -> dict:
    """``{(input index, edge index): PlantSucc}`` along the edges ``edges_of[i]`` that input
    ``i`` enables, with the bounds w ∈ W (and d's) asserted; edges with the same exact
    undisturbed map share the successor's terms."""
    out = {}
    for ui, u in enumerate(inputs):
        edges = edges_of[ui]
        for ei, e in enumerate(edges):
            same = next((out[(ui, f)] for f in range(ei) if edges[f].map == e.map), None)
            amap = plant.maps[e.map]
            if same is not None and amap.E is None and amap.radius is None:
                out[(ui, ei)] = same
                continue
            s = successor(q, plant.maps[e.map], xi, u, f"{tag}{ui}e{ei}", xi_abs)
            q.add(*s.bounds)
            out[(ui, ei)] = s
    return out


def step_bound(rm, kap, eps, dterm):
    """The radius ρ(κ + βε + λ·d) of the successor's level (Defs. 2, 3, cond. 2)."""
    rel = rm.rel
    return (kap + eps * rel.beta + dterm * rel.lam) * rel.scale + rel.offset


def monotone(ctx: CheckContext, role: str, oid: str):
    """R(ε) ⊆ R(ε') for all κ ≤ ε ≤ ε' (Defs. 2, 3).  Negated, one query:
    ∃ε ≤ ε' ∃(x̂, ξ): related at ε and not at ε' (modes and inputs do not depend on ε)."""
    rm = ctx.relation(role)
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)

    def open_(q):
        cell = sym_cell(q, rm.grid, "c")
        xi = [q.real(f"xi{i}") for i in range(rm.n)]
        e1, e2 = q.real("eps"), q.real("eps2")
        q.add(e1 >= rm.rel.kappa, e1 <= e2)
        rho = lambda e: e * rm.rel.scale + rm.rel.offset

        def replay(q):
            return replay_monotone(rm, [int(v) for v in q.values(cell.k)], q.values(xi), q.value(e1), q.value(e2))
        return [Piece("all", lambda q: q.And(rm.norm.smt_within(cell.point, xi, rho(e1)),
                                             rm.norm.smt_beyond(cell.point, xi, rho(e2))), replay)]
    with Timer() as tm:
        cex = decide(run, [Family("all", "monotonicity", open_)], short_first=False)
    ref = "Def. 3" if rm.rel.kind == "acASR" else "Def. 2"
    return run.result(oid, ref + " (monotonicity)", cex, tm.seconds, route="SMT, one query")
