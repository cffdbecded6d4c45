"""Def. 3 for the c-relation R(ε): a (κ, β, λ)-acASR from Ŝ to S (docs/semantics.md §2.4).

Each check negates its condition and asks for a model: *unsat* for every piece is
*holds*; a model is turned into a counterexample in the design's terms and replayed in
exact arithmetic (relcheck.obligations.replay) before it is reported; *unknown* is
*unknown*.  How the pieces are asked is the strategy's business (relcheck.obligations.strategy).
"""
from __future__ import annotations

from fractions import Fraction

from ..encode.lattice import cell_vars, sym_enabled, sym_successors
from ..model.errors import InternalError
from ..smt import query as smt
from ..smt.text import and_, not_, or_
from .context import CheckContext
from .relation import cell_state, plant_successors, step_bound, xi_magnitudes
from .replay import replay_acasr_step, replay_init_acasr
from .result import Result, Timer
from .strategy import Family, Piece, Run, decide, suprema

ROUTE = "SMT: lattice indices as bounded integers, ε as a real ≥ κ"


def _matched_inputs(rm, ctx, mode, uhat) -> list[tuple]:
    """The plant inputs u matched to û (the finite "∃u" of cond. 2)."""
    plant = rm.plant
    if ctx.plant_inputs() is None and rm.rel.matching.kind == "identity":
        return [tuple(uhat)] if plant.inputs.box.contains(uhat) else []
    return rm.candidates(mode, uhat, ctx.plant_inputs())


def _pieces(rm, edges, cands, split: bool) -> list[dict]:
    """The disjuncts that are asked separately (§2.5): one "all" piece, or — split, for a
    single matched input — one per edge, and per coordinate and sign of the ∞-norm where
    the edge's target mode has a single abstract successor."""
    if not split or len(cands) != 1:
        return [{"label": "all", "u": None, "e": None, "atom": None}]
    out = []
    for ei, e in enumerate(edges):
        alone = sum(f.target == e.target for f in edges) == 1
        if alone and rm.rel.norm == "inf" and rm.grid.spec.out_of_domain == "block":
            out += [{"label": f"e{ei}:coord{a // 2}:{'+-'[a % 2]}", "u": 0, "e": ei, "atom": a}
                    for a in range(2 * len(rm.norm.rows))]
        else:
            out.append({"label": f"e{ei}", "u": 0, "e": ei, "atom": None})
    return out


def _family(ctx, rm, mode, j, uhat, kappa, eps_max, optimise, split) -> Family:
    """(mode m, abstract input û): the negated cond. 2 of Def. 3,

        ∃k ∃ξ ∃ε: ‖x̂(k) − ξ‖ ≤ ρ(ε) ∧ û ∈ Û(x̂) ∧ ∧_{u matched to û} ∨_{edge e} ∃w ∈ W:
            ∧_{abstract successor s in target(e)} (¬present_s ∨ ‖x̂'_s − x'_e(ξ, u, w)‖ > ρ(κ + βε + λd(û, u))).
    """
    plant, grid = rm.plant, rm.grid
    cands = _matched_inputs(rm, ctx, mode, uhat)
    edges_of = [plant.edges_from(mode, u) for u in cands]         # the plant's edges under each matched u

    def open_(q):
        st = cell_state(q, rm, kappa, optimise, eps_max, cell_first=True)
        succs = sym_successors(q, grid, st.cell, mode, uhat, "s")
        q.add(sym_enabled(grid, succs))
        xs = plant_successors(q, plant, edges_of, st.xi, [list(u) for u in cands], "u", xi_magnitudes(rm, st.eps))
        bounds = {ui: step_bound(rm, st.kappa, st.eps, rm.d(uhat, u)) for ui, u in enumerate(cands)}
        atoms: dict = {}

        def failure(piece):
            def build(q):
                fails = []
                for ui, u in enumerate(cands):
                    if piece["u"] is not None and ui != piece["u"]:
                        continue
                    per_edge = []
                    for ei, e in enumerate(edges_of[ui]):
                        if piece["e"] is not None and ei != piece["e"]:
                            continue
                        x1 = xs[(ui, ei)].terms
                        same = [s for s in succs if s.edge.target == e.target]
                        if piece["atom"] is not None:       # the 2n atoms of one (input, edge) serve its 2n pieces
                            key = (ui, ei)
                            if key not in atoms:
                                atoms[key] = rm.norm.smt_beyond_atoms(same[0].point, x1, bounds[ui])
                            per_edge.append(atoms[key][piece["atom"]][2])
                        else:
                            per_edge.append(and_(*[or_(not_(s.present), rm.norm.smt_beyond(s.point, x1, bounds[ui]))
                                                   for s in same]))
                    fails.append(or_(*per_edge))
                return and_(*fails)
            return build

        def replay(q):
            ws = {key: q.values(s.w) for key, s in xs.items()}
            ds = {key: q.values(s.d) for key, s in xs.items() if s.d}
            return replay_acasr_step(rm, mode, j, [int(v) for v in q.values(st.cell.k)], q.values(st.xi),
                                     q.value(st.eps), ws, cands, kappa, ds)
        return [Piece(p["label"], failure(p), replay)
                for p in _pieces(rm, edges_of[0] if cands else (), cands, split)]
    return Family(f"{mode}:u{j}", f"mode {mode}, abstract input {[str(x) for x in uhat]}", open_,
                  cell_vars(grid), relaxed=xi_magnitudes(rm, 0) is not None)


def acasr_step(ctx: CheckContext, role: str = "c", *, kappa=None, eps_max=None,
               oid: str = "c.acasr.step", sup_kappa: list | None = None, executor=None) -> Result:
    """Def. 3, cond. 2, for R(ε) from Ŝ to S:

    ∀ε ≥ κ ∀(x̂, x) ∈ R_X(ε) ∀û ∈ Û(x̂) ∃u ∈ U(x): (x̂, x, û, u) ∈ R(ε) ∧
        ∀x' ∈ r(x, u) ∃x̂' ∈ r̂(x̂, û): (x̂', x') ∈ R_X(κ + βε + λ d(û, u)).

    Negated per (mode m, û).  ``sup_kappa``: instead of deciding, collect the supremum of
    the violating κ of every piece (the tightest-κ search)."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)
    optimise = sup_kappa is not None
    # a polyhedral norm's many rows: its disjuncts are asked one by one (measured faster)
    split = ctx.options.splits(optimise) or (ctx.options.decompose == "auto" and not rm.norm.diagonal)
    families = [_family(ctx, rm, mode, j, uhat, kappa, eps_max, optimise, split)
                for mode in rm.plant.modes for j, uhat in enumerate(rm.grid.inputs)
]
    with Timer() as tm:
        if optimise:
            suprema(run, families, "kappa", sup_kappa)
            cex = None
        else:
            cex = decide(run, families, rm.grid.lattice, executor=executor)
    return run.result(oid, "Def. 3, cond. 2", cex, tm.seconds, route=ROUTE)


def acasr_init(ctx: CheckContext, role="c", *, kappa=None, oid="c.acasr.init", only=None) -> Result:
    """Def. 3, cond. 1: ∀x̂0 ∈ X̂0 ∃x0 ∈ X0: (x̂0, x0) ∈ R_X(κ).  One query per (x̂0, plant
    initial entry); a model is a witness, unsat for every entry a counterexample (x̂0 has
    no related initial state), replayed exactly.  ``only``: a set of Ŝ state ids
    restricting X̂0 (Thm. 1: the initial states of S_C)."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)
    cex = None
    with Timer() as tm:
        for mode, pt in rm.grid.spec.initial:
            if only is not None and rm.grid.state_id(mode, rm.grid.lattice.round_point(pt)) not in only:
                continue
            ok = False
            for si, s in enumerate(e for e in rm.plant.initial if e.mode == mode):
                q = run.query(f"{mode}:{[str(x) for x in pt]}:x0_{si}", expect=smt.SAT)
                x0 = [q.real(f"x0_{i}") for i in range(rm.n)]
                q.add(*_initial_entry(x0, s))
                q.add(rm.norm.smt_within(list(pt), x0, rm.radius(kappa)))
                if run.solve(q) == smt.SAT:
                    ok = True
                    break
            if not ok and not run.unknown:
                cex = replay_init_acasr(rm, mode, pt, kappa)
                if cex is None:
                    raise InternalError(f"{oid}: no-witness answer for {mode} {pt} does not replay")
                break
    return run.result(oid, "Def. 3, cond. 1", cex, tm.seconds, route="SMT per abstract initial state")


def _initial_entry(x0, s) -> list[str]:
    """x0 is the plant initial entry ``s`` (a point or a box)."""
    if s.point is not None:
        return [v == c for v, c in zip(x0, s.point)]
    return [f for v, lo, hi in zip(x0, s.box.lo, s.box.hi) for f in (v >= lo, v <= hi)]
