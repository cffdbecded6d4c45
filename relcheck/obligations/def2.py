"""Def. 2 for the o-relation Ř(ε): a (κ', β', λ')-acSR from S to Š (docs/semantics.md §2.4).

As for Def. 3 (relcheck.obligations.def3): the negated condition per (mode, plant input)
is asked by the strategy, and a model is replayed exactly before it is reported.
"""
from __future__ import annotations

from fractions import Fraction

from ..encode.lattice import cell_vars, sym_enabled, sym_successors
from ..encode.norms import dmap_term
from ..encode.plant import input_box, input_matched
from ..model.errors import InternalError
from ..smt import query as smt
from ..smt.text import and_, not_, or_
from .context import CheckContext
from .def3 import ROUTE, _initial_entry
from .relation import cell_state, plant_successors, step_bound, xi_magnitudes
from .replay import replay_acsr_step, replay_init_acsr
from .result import Result, Timer
from .strategy import Family, Piece, Run, decide, suprema


def _pieces(rm, edges, cands, split: bool) -> list[dict]:
    """One "all" piece, or — split, for a single matched abstract input of a finite u —
    the disabled case and one piece per edge (per coordinate and sign of the ∞-norm where
    the target mode has a single abstract successor): §2.5."""
    if not split or len(cands) != 1 or cands[0][1] is not None:
        return [{"label": "all", "kind": "all", "c": None, "e": None, "atom": None}]
    out = [{"label": "blocked", "kind": "blocked", "c": 0, "e": None, "atom": None}]
    for ei, e in enumerate(edges):
        alone = sum(f.target == e.target for f in edges) == 1
        if alone and rm.rel.norm == "inf" and rm.grid.spec.out_of_domain == "block":
            out += [{"label": f"e{ei}:coord{a // 2}:{'+-'[a % 2]}", "kind": "edge", "c": 0, "e": ei, "atom": a}
                    for a in range(2 * len(rm.norm.rows))]
        else:
            out.append({"label": f"e{ei}", "kind": "edge", "c": 0, "e": ei, "atom": None})
    return out


def _family(rm, mode, ui, u, kappa, eps_max, optimise, split) -> Family:
    """(mode m, plant input u; u a variable over the box when U is a box): the negated
    cond. 2 of Def. 2,

        ∃k ∃ξ ∃ε: ‖ξ − x̌(k)‖ ≤ ρ(ε) ∧ ∧_{ǔ matched to u} ( ǔ ∉ Ǔ(x̌) ∨ ∨_{edge e} ∃w ∈ W:
            ∧_{abstract successor s in target(e)} (¬present_s ∨ ‖x'_e(ξ, u, w) − x̌'_s‖ > ρ(κ' + β'ε + λ'ď(u, ǔ))) ).
    """
    plant, grid, rel = rm.plant, rm.grid, rm.rel
    if u is not None:
        cands = [(c, None) for c in rm.candidates(mode, u, grid.inputs)]
    else:
        cands = [(c, "sel") for c in grid.inputs]       # every ǔ, guarded by "ǔ is matched to u"
    edges = plant.edges_from(mode, u)

    def open_(q):
        st = cell_state(q, rm, kappa, optimise, eps_max)
        if u is None:
            uvars, cons = input_box(q, plant.inputs.box, "u")
            q.add(*cons)
            u_terms = uvars
        else:
            uvars, u_terms = None, list(u)
        succ = [sym_successors(q, grid, st.cell, mode, uc, f"s{ci}") for ci, (uc, _) in enumerate(cands)]
        xs = plant_successors(q, plant, [edges] * len(cands), st.xi, [u_terms] * len(cands), "c", xi_magnitudes(rm, st.eps))
        enabled = {ci: (sym_enabled(grid, succ[ci]), step_bound(rm, st.kappa, st.eps, dmap_term(rel.d, u_terms, uc)))
                   for ci, (uc, _) in enumerate(cands)}
        atoms: dict = {}

        def failure(piece):
            def build(q):
                clauses = []
                for ci, (uc, sel) in enumerate(cands):
                    if piece["c"] is not None and ci != piece["c"]:
                        continue
                    en, bound = enabled[ci]
                    if piece["kind"] == "blocked":
                        clauses.append(not_(en))
                        continue
                    per_edge = [] if piece["kind"] == "edge" else [not_(en)]
                    for ei, e in enumerate(edges):
                        if piece["e"] is not None and ei != piece["e"]:
                            continue
                        x1 = xs[(ci, ei)].terms
                        same = [s for s in succ[ci] if s.edge.target == e.target]
                        if piece["atom"] is not None:
                            if (ci, ei) not in atoms:
                                atoms[(ci, ei)] = rm.norm.smt_beyond_atoms(x1, same[0].point, bound)
                            per_edge.append(atoms[(ci, ei)][piece["atom"]][2])
                        else:
                            per_edge.append(and_(*[or_(not_(s.present), rm.norm.smt_beyond(x1, s.point, bound))
                                                   for s in same]))
                    fail = or_(*per_edge)
                    if piece["kind"] == "edge":
                        fail = and_(en, fail)
                    if sel is not None:
                        fail = or_(not_(input_matched(rm, uvars, uc, grid.inputs)), fail)
                    clauses.append(fail)
                return and_(*clauses)
            return build

        def replay(q):
            uv = tuple(q.values(uvars)) if uvars is not None else tuple(u)
            ws = {key: q.values(s.w) for key, s in xs.items()}
            ds = {key: q.values(s.d) for key, s in xs.items() if s.d}
            return replay_acsr_step(rm, mode, uv, [int(v) for v in q.values(st.cell.k)], q.values(st.xi),
                                    q.value(st.eps), ws, kappa, ds)
        return [Piece(p["label"], failure(p), replay) for p in _pieces(rm, edges, cands, split)]
    label = f"{mode}:u{ui if ui is not None else 'box'}"
    return Family(label, f"mode {mode}, plant input {'box' if u is None else [str(x) for x in u]}", open_,
                  cell_vars(grid), relaxed=xi_magnitudes(rm, 0) is not None)


def acsr_step(ctx: CheckContext, role: str = "o", *, kappa=None, eps_max=None,
              oid: str = "o.acsr.step", sup_kappa: list | None = None, executor=None) -> Result:
    """Def. 2, cond. 2, for Ř(ε) from S to Š:

    ∀ε ≥ κ' ∀(x, x̌) ∈ Ř_X(ε) ∀u ∈ U(x) ∃ǔ ∈ Ǔ(x̌): (x, x̌, u, ǔ) ∈ Ř(ε) ∧
        ∀x' ∈ r(x, u) ∃x̌' ∈ ř(x̌, ǔ): (x', x̌') ∈ Ř_X(κ' + β'ε + λ' ď(u, ǔ)).

    Negated per (mode m, u) (u symbolic when U is a box).  ``sup_kappa``: collect the
    supremum of the violating κ of every piece instead of deciding."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)
    optimise = sup_kappa is not None
    # a polyhedral norm's many rows: its disjuncts are asked one by one (measured faster)
    split = ctx.options.splits(optimise) or (ctx.options.decompose == "auto" and not rm.norm.diagonal)
    inputs = ctx.plant_inputs()
    u_list = list(enumerate(inputs)) if inputs is not None else [(None, None)]
    families = [_family(rm, mode, ui, u, kappa, eps_max, optimise, split)
                for mode in rm.plant.modes for ui, u in u_list]
    with Timer() as tm:
        if optimise:
            suprema(run, families, "kappa", sup_kappa)
            cex = None
        else:
            cex = decide(run, families, None, executor=executor)
    return run.result(oid, "Def. 2, cond. 2", cex, tm.seconds, route=ROUTE)


def acsr_init(ctx: CheckContext, role="o", *, kappa=None, oid="o.acsr.init") -> Result:
    """Def. 2, cond. 1: ∀x0 ∈ X0 ∃x̌0 ∈ X̌0: (x0, x̌0) ∈ Ř_X(κ').  Negated per plant initial
    entry: ∃x0 in it, far from every abstract initial state of its mode."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)
    cex = None
    with Timer() as tm:
        for si, s in enumerate(rm.plant.initial):
            q = run.query(f"x0_{si}")
            x0 = [q.real(f"x0_{i}") for i in range(rm.n)]
            q.add(*_initial_entry(x0, s))
            targets = [pt for m, pt in rm.grid.spec.initial if m == s.mode]
            q.add(*[rm.norm.smt_beyond(x0, list(pt), rm.radius(kappa)) for pt in targets])
            if run.solve(q) == smt.SAT:
                cex = replay_init_acsr(rm, s.mode, q.values(x0), kappa)
                if cex is None:
                    raise InternalError(f"{oid}: model does not replay")
                break
    return run.result(oid, "Def. 2, cond. 1", cex, tm.seconds, route="SMT per plant initial entry")
