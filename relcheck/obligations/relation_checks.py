"""Symbolic (SMT) checks of Defs. 2 and 3 for the grid relations, and the output
condition of Sec. 3.

Each check negates its obligation and asks Z3 for a model: *unsat* for every piece is
*holds*; a model is turned into a counterexample in the design's terms and replayed in
exact arithmetic (:mod:`relcheck.obligations.replay`) before it is reported; *unknown*
is *unknown*.  ε is a real variable constrained by ``ε ≥ κ`` so one query covers every
ε at once (READING.md, decision 5).

Decomposition (docs/semantics.md): the negated step condition is an existential
formula; where it is a disjunction (over plant edges, and for the ∞-norm over
coordinates and signs of ``‖v‖∞ > b``) it can be split into one query per disjunct.
This is sound and complete: ``∃x. φ1 ∨ φ2`` is satisfiable iff ``∃x. φ1`` or ``∃x. φ2``
is.  Splitting is only done where the disjunction is at the top (a single matched input
and a single abstract edge per target mode), and by default only for the tightest-κ
optimisation (``Options.decompose``); decisions ask one query per (mode, input).

The queries are built as SMT-LIB2 text (``smt.Query(text=True)``, module flag ``TEXT``).
"""
from __future__ import annotations

from fractions import Fraction

from ..smt import query as smt
from .context import CheckContext
from ..encode.lattice import sym_cell, sym_enabled, sym_plant_succ, sym_successors
from .replay import (replay_acasr_step, replay_acsr_step, replay_init_acasr, replay_init_acsr,
                     replay_monotone, replay_output_consistency)
from .result import HOLDS, UNKNOWN, VIOLATED, Result, Timer
from ..model.errors import InternalError


TEXT = True                 # build the queries as SMT-LIB2 text (docs/semantics.md §2.6)
FIRST_PASS_MS = 50
WINDOW_MS = 250
WINDOW_CELLS = 10 ** 4      # lattices larger than this get the window pass
WINDOW = 64                 # cells per axis of a window


def _windows(lat):
    """One window of WINDOW cells per axis at the lattice's lower corner (the rest of the
    lattice, its upper boundary included, is covered by the full passes)."""
    lo = [(a, min(b, a + WINDOW - 1)) for a, b in zip(lat.k_lo, lat.k_hi)]
    return [tuple(zip(*lo))]


class _Run:
    """Bookkeeping of one obligation: queries, SMT-LIB2 texts, unknown reasons."""

    def __init__(self, ctx: CheckContext, oid: str):
        self.ctx, self.oid = ctx, oid
        self.queries = 0
        self.smt2: list[str] = []
        self.unknown: list[str] = []

    def query(self, label: str, expect=smt.UNSAT, **kw) -> smt.Query:
        """A query for one (mode, input) family.  Decision queries in text mode reuse one
        solver, each family in a scope of its own (creating and dropping a solver costs
        about as much as a small check); the optimiser gets a fresh one per family."""
        self.queries += 1
        last = getattr(self, "_last", None)
        name = f"{self.oid}:{label}"
        if TEXT and last is not None and last.text and not last.optimize and not kw.get("optimize") \
                and not kw.get("logic"):
            last.pop()                       # the previous family's scope
            last.name, last.expect, last.comments = name, expect, []
            last.set_timeout(self.ctx.options.timeout_ms)
            last.push()
            return last
        self._last = smt.Query(name, timeout_ms=self.ctx.options.timeout_ms, expect=expect, share=last, text=TEXT, **kw)
        if TEXT and not kw.get("optimize"):
            self._last.push()
        return self._last

    def solve(self, q: smt.Query) -> str:
        r = q.check()
        if self.ctx.options.keep_smt2:
            self.smt2.append(q.to_smt2())
        if r == smt.UNKNOWN:
            self.unknown.append(f"{q.name}: {q.reason}")
        return r


def _ex(values):
    return [str(v) for v in values]


# ============================================================ Def. 3 step (acASR)
def acasr_step(ctx: CheckContext, role: str = "c", *, kappa=None, eps_max=None,
               oid: str = "c.acasr.step", sup_kappa: list | None = None) -> Result:
    """Def. 3, cond. 2, for R(ε) from Ŝ to S:

    ∀ε ≥ κ ∀(x̂, x) ∈ R_X(ε) ∀û ∈ Û(x̂) ∃u ∈ U(x): (x̂, x, û, u) ∈ R(ε) ∧
        ∀x' ∈ r(x, u) ∃x̂' ∈ r̂(x̂, û): (x̂', x') ∈ R_X(κ + βε + λ d(û, u)).

    Negated per (mode m, û): ∃k ∃ξ ∃ε: ‖x̂ − ξ‖ ≤ ρ(ε), û ∈ Û(x̂), and for every matched u
    some plant edge e and w with every abstract successor in e's target mode too far.
    """
    rm = ctx.relation(role)
    grid, plant, rel = rm.grid, rm.plant, rm.rel
    kappa = rel.kappa if kappa is None else Fraction(kappa)
    run = _Run(ctx, oid)
    plant_inputs = ctx.plant_inputs()
    with Timer() as tm:
        cex = None
        # Passes: first every piece with a short budget, so that a counterexample in a
        # later piece is not held up by a hard (number-theoretic) piece; then the deferred
        # pieces with the full timeout.  Sound either way: violated rests on one replayed
        # model, holds on every piece being unsat.
        deferred = set()
        short = min(ctx.options.timeout_ms, FIRST_PASS_MS)
        passes = (1, 2) if sup_kappa is None and short < ctx.options.timeout_ms else (2,)
        # On a large lattice a pass 0 first looks for a counterexample in a small window of
        # cells at the lattice's corner (a model there is a genuine counterexample; an
        # unsat window proves nothing and is forgotten).
        windows = _windows(grid.lattice) if sup_kappa is None and grid.lattice.size > WINDOW_CELLS else []
        if windows and 1 in passes:
            passes = (1, 0, 2)         # the window pass runs on the pieces pass 1 deferred
        for pass_no in passes:
            for mode in plant.modes:
                for j, uhat in enumerate(grid.inputs):
                    if plant_inputs is None:
                        cands = [tuple(uhat)] if (rel.matching.kind == "identity" and plant.inputs.box.contains(uhat)) else \
                            rm.candidates(mode, uhat, None)
                    else:
                        cands = rm.candidates(mode, uhat, plant_inputs)
                    if pass_no in (0, 2) and 1 in passes and not any(k[:2] == (mode, j) for k in deferred):
                        continue
                    # the common part of every piece of (mode, û): built once, pieces pushed on top
                    q = run.query(f"{mode}:u{j}", optimize=sup_kappa is not None)
                    run.queries -= 1
                    cell, xi, eps, kap = _cell_state(q, rm, kappa, sup_kappa, eps_max, cell_first=True)
                    succs = sym_successors(q, grid, cell, mode, uhat, "s")
                    q.add(sym_enabled(q, grid, succs))
                    edges = plant.edges_from(mode)
                    plant_succ = _plant_succs(q, plant, edges, xi, [list(u) for u in cands], "u")
                    atom_cache: dict = {}
                    bounds: dict = {}
                    for piece in _acasr_pieces(rm, mode, cands, ctx.options.splits(sup_kappa is not None)):
                        if pass_no in (0, 2) and 1 in passes and (mode, j, piece["label"]) not in deferred:
                            continue
                        q.set_timeout(short if pass_no == 1 else min(ctx.options.timeout_ms, WINDOW_MS) if pass_no == 0
                                      else ctx.options.timeout_ms)
                        run.queries += 1
                        q.name = f"{oid}:{mode}:u{j}:{piece['label']}"
                        q.comments = [f"mode {mode}, abstract input {_ex(uhat)}, piece {piece['label']}"]
                        q.push()
                        wvars = {}
                        fails = []
                        for ui, u in enumerate(cands):
                            if piece["u"] is not None and ui != piece["u"]:
                                continue
                            # R_X(κ + βε + λd): the radius ρ(·) = scale·(·) + offset of that level
                            if ui not in bounds:
                                bounds[ui] = q.const(rel.scale) * (kap + q.const(rel.lam * rm.d(uhat, u)) +
                                                                   q.const(rel.beta) * eps) + q.const(rel.offset)
                            bound = bounds[ui]
                            per_e = []
                            for ei, e in enumerate(edges):
                                if piece["e"] is not None and ei != piece["e"]:
                                    continue
                                xp, ws = plant_succ[(ui, ei)]
                                wvars[(ui, ei)] = ws
                                same = [s for s in succs if s.edge.target == e.target]
                                if piece["atom"] is not None:
                                    s = same[0]
                                    # the 2n atoms of one (input, edge) serve its 2n pieces
                                    akey = (ui, ei, piece["u"])
                                    if akey not in atom_cache:
                                        atom_cache[akey] = rm.smt_beyond_atoms(q, s.point, xp, bound)
                                    per_e.append(atom_cache[akey][piece["atom"]][2])
                                else:
                                    per_e.append(q.And(*[q.Or(q.Not(s.present), rm.smt_beyond(q, s.point, xp, bound))
                                                         for s in same]))
                            fails.append(q.Or(*per_e))
                        q.add(q.And(*fails))
                        if pass_no == 0:
                            r = smt.UNSAT
                            for lo, hi in windows:
                                q.push()
                                q.add(*[q.And(kv >= a, kv <= b) for kv, a, b in zip(cell.k, lo, hi)])
                                r = q.check()
                                if r == smt.SAT:
                                    break
                                q.pop()
                            if r != smt.SAT:
                                q.pop()
                                continue
                        else:
                            r = run.solve(q)
                        if pass_no == 1 and r == smt.UNKNOWN:
                            run.unknown.pop()            # decided in the second pass
                            if ctx.options.keep_smt2:
                                run.smt2.pop()
                            deferred.add((mode, j, piece["label"]))
                            q.pop()
                            continue
                        if sup_kappa is not None:
                            _collect_sup(q, r, kap, sup_kappa, run)
                            q.pop()
                            continue
                        if r == smt.SAT:
                            k = [int(v) for v in q.values(cell.k)]
                            xiv = q.values(xi)
                            epsv = q.value(eps)
                            ws = {key: q.values(v) for key, v in wvars.items()}
                            cex = replay_acasr_step(rm, mode, j, k, xiv, epsv, ws, cands, kappa)
                            if cex is None:
                                raise InternalError(f"{oid}: solver model for {q.name} does not replay exactly: "
                                                    f"k={k} xi={_ex(xiv)} eps={epsv}")
                        q.pop()
                        if pass_no == 0:
                            q.pop()          # the window's scope
                        if cex:
                            break
                    if cex:
                        break
                if cex:
                    break

            if cex or (pass_no == 1 and not deferred):
                break
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    return Result(oid, "Def. 3, cond. 2", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT: lattice indices as bounded integers, ε as a real ≥ κ", cex,
                  "; ".join(run.unknown[:3]), smt2=run.smt2)


def _acasr_pieces(rm, mode, cands, decompose):
    plant = rm.plant
    edges = plant.edges_from(mode)
    if not decompose or len(cands) != 1:
        return [{"label": "all", "u": None, "e": None, "atom": None}]
    pieces = []
    for ei, e in enumerate(edges):
        same = [f for f in edges if f.target == e.target]
        if len(same) == 1 and rm.rel.norm == "inf" and rm.grid.spec.out_of_domain == "block":
            for a in range(2 * plant.n):
                pieces.append({"label": f"e{ei}:coord{a // 2}:{'+-'[a % 2]}", "u": 0, "e": ei, "atom": a})
        else:
            pieces.append({"label": f"e{ei}", "u": 0, "e": ei, "atom": None})
    return pieces


# ============================================================= Def. 2 step (acSR)
def acsr_step(ctx: CheckContext, role: str = "o", *, kappa=None, eps_max=None,
              oid: str = "o.acsr.step", sup_kappa: list | None = None) -> Result:
    """Def. 2, cond. 2, for Ř(ε) from S to Š:

    ∀ε ≥ κ' ∀(x, x̌) ∈ Ř_X(ε) ∀u ∈ U(x) ∃ǔ ∈ Ǔ(x̌): (x, x̌, u, ǔ) ∈ Ř(ε) ∧
        ∀x' ∈ r(x, u) ∃x̌' ∈ ř(x̌, ǔ): (x', x̌') ∈ Ř_X(κ' + β'ε + λ' ď(u, ǔ)).

    Negated per (mode m, u) (u symbolic when U is a box): ∃k ∃ξ ∃ε: ‖ξ − x̌‖ ≤ ρ(ε) and
    for every ǔ matched to u: ǔ disabled at x̌, or some plant edge e and w with every
    abstract successor in e's target mode too far.
    """
    rm = ctx.relation(role)
    grid, plant, rel = rm.grid, rm.plant, rm.rel
    kappa = rel.kappa if kappa is None else Fraction(kappa)
    run = _Run(ctx, oid)
    plant_inputs = ctx.plant_inputs()
    with Timer() as tm:
        cex = None
        u_list = list(enumerate(plant_inputs)) if plant_inputs is not None else [(None, None)]
        for mode in plant.modes:
            for ui, u in u_list:
                if u is not None:
                    cands = [(c, None) for c in rm.candidates(mode, u, grid.inputs)]
                else:
                    cands = [(c, "sel") for c in grid.inputs]
                q = run.query(f"{mode}:u{ui if ui is not None else 'box'}", optimize=sup_kappa is not None)
                run.queries -= 1
                cell, xi, eps, kap = _cell_state(q, rm, kappa, sup_kappa, eps_max)
                if u is None:
                    uvars = [q.real(f"u{p}") for p in range(plant.m)]
                    box = plant.inputs.box
                    for p, uv in enumerate(uvars):
                        q.add(uv >= q.const(box.lo[p]), uv <= q.const(box.hi[p]))
                    u_terms = uvars
                else:
                    uvars = None
                    u_terms = list(u)
                edges = plant.edges_from(mode)
                cand_succ = [sym_successors(q, grid, cell, mode, uc, f"s{ci}") for ci, (uc, sel) in enumerate(cands)]
                plant_succ = _plant_succs(q, plant, edges, xi, [u_terms] * len(cands), "c")
                atom_cache: dict = {}
                enabled = {}
                for piece in _acsr_pieces(rm, mode, cands, ctx.options.splits(sup_kappa is not None)):
                    run.queries += 1
                    q.name = f"{oid}:{mode}:u{ui if ui is not None else 'box'}:{piece['label']}"
                    q.push()
                    wvars = {}
                    clauses = []
                    for ci, (uc, sel) in enumerate(cands):
                        if piece["c"] is not None and ci != piece["c"]:
                            continue
                        succs = cand_succ[ci]
                        if ci not in enabled:        # built once per candidate, shared by the pieces
                            enabled[ci] = (sym_enabled(q, grid, succs),
                                           q.const(rel.scale) * (kap + q.const(rel.beta) * eps + q.const(rel.lam) *
                                                                 rm.smt_d(q, u_terms, uc)) + q.const(rel.offset))
                        en, bound = enabled[ci]
                        if piece["kind"] == "blocked":
                            clauses.append(q.Not(en))
                            continue
                        per_e = [] if piece["kind"] == "edge" else [q.Not(en)]
                        if piece["kind"] == "edge":
                            q.add(en)
                        for ei, e in enumerate(edges):
                            if piece["e"] is not None and ei != piece["e"]:
                                continue
                            xp, ws = plant_succ[(ci, ei)]
                            wvars[(ci, ei)] = ws
                            same = [s for s in succs if s.edge.target == e.target]
                            if piece["atom"] is not None:
                                akey = (ci, ei)      # the 2n atoms of one (o-input, edge) serve its 2n pieces
                                if akey not in atom_cache:
                                    atom_cache[akey] = rm.smt_beyond_atoms(q, xp, same[0].point, bound)
                                per_e.append(atom_cache[akey][piece["atom"]][2])
                            else:
                                per_e.append(q.And(*[q.Or(q.Not(s.present), rm.smt_beyond(q, xp, s.point, bound))
                                                     for s in same]))
                        fail = q.Or(*per_e)
                        if sel is not None:
                            fail = q.Or(q.Not(_nearest_sel(q, rm, uvars, uc, grid.inputs)), fail)
                        clauses.append(fail)
                    q.add(q.And(*clauses))
                    r = run.solve(q)
                    if sup_kappa is not None:
                        _collect_sup(q, r, kap, sup_kappa, run)
                        q.pop()
                        continue
                    if r == smt.SAT:
                        k = [int(v) for v in q.values(cell.k)]
                        xiv = q.values(xi)
                        epsv = q.value(eps)
                        uv = tuple(q.values(uvars)) if uvars is not None else tuple(u)
                        ws = {key: q.values(v) for key, v in wvars.items()}
                        cex = replay_acsr_step(rm, mode, uv, k, xiv, epsv, ws, kappa)
                        if cex is None:
                            raise InternalError(f"{oid}: solver model for {q.name} does not replay exactly: "
                                                f"k={k} xi={_ex(xiv)} eps={epsv} u={_ex(uv)}")
                    q.pop()
                    if cex:
                        break
                if cex:
                    break
            if cex:
                break
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    return Result(oid, "Def. 2, cond. 2", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT: lattice indices as bounded integers, ε as a real ≥ κ", cex,
                  "; ".join(run.unknown[:3]), smt2=run.smt2)


def _cell_state(q, rm, kappa, sup_kappa, eps_max, cell_first=False):
    """The common part of a step query (Defs. 2, 3): a lattice cell, a plant state ξ and
    ε ≥ κ (≤ eps_max when given) with ‖W(ξ − cell)‖ ≤ ρ(ε), written as ‖W(x̂ − ξ)‖ for the
    acASR (``cell_first``, the relation's own order).  Returns (cell, ξ, ε, κ term)."""
    rel = rm.rel
    cell = sym_cell(q, rm.grid, "c")
    xi = [q.real(f"xi{i}") for i in range(rm.plant.n)]
    eps = q.real("eps")
    kap = _kappa_term(q, kappa, sup_kappa)
    q.add(eps >= kap)
    if eps_max is not None:
        q.add(eps <= q.const(eps_max))
    a, b = (cell.point, xi) if cell_first else (xi, cell.point)
    q.add(rm.smt_within(q, a, b, q.const(rel.scale) * eps + q.const(rel.offset)))
    return cell, xi, eps, kap


def _plant_succs(q, plant, edges, xi, inputs, tag):
    """{(input index, edge index): (successor terms, w vars)}; edges with the same
    undisturbed map share the successor's terms."""
    out = {}
    for ui, u in enumerate(inputs):
        for ei, e in enumerate(edges):
            same = next((out[(ui, f)] for f in range(ei) if edges[f].map == e.map), None)
            out[(ui, ei)] = same if same is not None and plant.maps[e.map].E is None else \
                sym_plant_succ(q, plant, plant.maps[e.map], xi, u, f"{tag}{ui}e{ei}")
    return out


def _kappa_term(q, kappa, sup_kappa):
    """κ as a constant, or (tightest-κ search) as a variable ≥ 0 to be maximised."""
    if sup_kappa is None:
        return q.const(kappa)
    k = q.real("kappa")
    q.add(k >= 0)
    q.maximize(k)
    return k


def _collect_sup(q, r, kap, out, run):
    """Record the supremum of the violating κ of one piece: ``(value, attained)``;
    ``None`` value = violated for every κ; no entry when the piece never fails."""
    if r == smt.SAT:
        opt = q.objective_value()
        if opt is None:
            out.append((q.name, None, False))
        else:
            val, strict = opt
            out.append((q.name, val, not strict))


def _nearest_sel(q, rm, uvars, uc, inputs):
    """Formula: ``uc`` is the input matched to the symbolic ``u`` by the relation."""
    kind = rm.rel.matching.kind
    if kind == "identity":
        return q.And(*[uv == q.const(c) for uv, c in zip(uvars, uc)])
    if kind != "nearest":
        raise ValueError("pairs matching needs a finite plant input set")
    # scalar inputs: u is matched to uc iff it lies in uc's rounding cell (ties to the larger)
    vals = sorted(v[0] for v in inputs)
    i = vals.index(uc[0])
    lo = (vals[i - 1] + vals[i]) / 2 if i > 0 else None
    hi = (vals[i] + vals[i + 1]) / 2 if i + 1 < len(vals) else None
    cons = []
    if lo is not None:
        cons.append(uvars[0] >= q.const(lo))
    if hi is not None:
        cons.append(uvars[0] < q.const(hi))
    return q.And(*cons)


def _acsr_pieces(rm, mode, cands, decompose):
    plant = rm.plant
    edges = plant.edges_from(mode)
    if not decompose or len(cands) != 1 or cands[0][1] is not None:
        return [{"label": "all", "kind": "all", "c": None, "e": None, "atom": None}]
    pieces = [{"label": "blocked", "kind": "blocked", "c": 0, "e": None, "atom": None}]
    for ei, e in enumerate(edges):
        same = [f for f in edges if f.target == e.target]
        if len(same) == 1 and rm.rel.norm == "inf" and rm.grid.spec.out_of_domain == "block":
            for a in range(2 * plant.n):
                pieces.append({"label": f"e{ei}:coord{a // 2}:{'+-'[a % 2]}", "kind": "edge", "c": 0, "e": ei, "atom": a})
        else:
            pieces.append({"label": f"e{ei}", "kind": "edge", "c": 0, "e": ei, "atom": None})
    return pieces


# =================================================================== cond. 1 (init)
def acasr_init(ctx: CheckContext, role="c", *, kappa=None, oid="c.acasr.init", only=None) -> Result:
    """Def. 3, cond. 1: ∀x̂0 ∈ X̂0 ∃x0 ∈ X0: (x̂0, x0) ∈ R_X(κ).  One query per x̂0; a
    model is a witness, unsat a counterexample (x̂0 has no related initial state).
    ``only``: a set of Ŝ state ids restricting X̂0 (Thm. 1: the initial states of S_C)."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = _Run(ctx, oid)
    cex = None
    with Timer() as tm:
        for mode, pt in rm.grid.spec.initial:
            if only is not None and rm.grid.state_id(mode, rm.grid.lattice.round_point(pt)) not in only:
                continue
            inits = [s for s in rm.plant.initial if s.mode == mode]
            ok = False
            for si, s in enumerate(inits):
                q = run.query(f"{mode}:{_ex(pt)}:x0_{si}", expect=smt.SAT)
                x0 = [q.real(f"x0_{i}") for i in range(rm.n)]
                if s.point is not None:
                    q.add(*[v == q.const(c) for v, c in zip(x0, s.point)])
                else:
                    q.add(*[q.And(v >= q.const(lo), v <= q.const(hi)) for v, lo, hi in zip(x0, s.box.lo, s.box.hi)])
                q.add(rm.smt_within(q, [q.const(c) for c in pt], x0, q.const(rm.radius(kappa))))
                r = run.solve(q)
                if r == smt.SAT:
                    ok = True
                    break
            if not ok and not run.unknown:
                cex = replay_init_acasr(rm, mode, pt, kappa)
                if cex is None:
                    raise InternalError(f"{oid}: no-witness answer for {mode} {pt} does not replay")
                break
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    return Result(oid, "Def. 3, cond. 1", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT per abstract initial state", cex, "; ".join(run.unknown[:3]), smt2=run.smt2)


def acsr_init(ctx: CheckContext, role="o", *, kappa=None, oid="o.acsr.init") -> Result:
    """Def. 2, cond. 1: ∀x0 ∈ X0 ∃x̌0 ∈ X̌0: (x0, x̌0) ∈ Ř_X(κ').  Negated per plant initial
    entry: ∃x0 in it, far from every abstract initial state of its mode."""
    rm = ctx.relation(role)
    kappa = rm.rel.kappa if kappa is None else Fraction(kappa)
    run = _Run(ctx, oid)
    cex = None
    with Timer() as tm:
        for si, s in enumerate(rm.plant.initial):
            q = run.query(f"x0_{si}")
            x0 = [q.real(f"x0_{i}") for i in range(rm.n)]
            if s.point is not None:
                q.add(*[v == q.const(c) for v, c in zip(x0, s.point)])
            else:
                q.add(*[q.And(v >= q.const(lo), v <= q.const(hi)) for v, lo, hi in zip(x0, s.box.lo, s.box.hi)])
            targets = [pt for m, pt in rm.grid.spec.initial if m == s.mode]
            q.add(*[rm.smt_beyond(q, x0, [q.const(c) for c in pt], q.const(rm.radius(kappa))) for pt in targets])
            if run.solve(q) == smt.SAT:
                cex = replay_init_acsr(rm, s.mode, q.values(x0), kappa)
                if cex is None:
                    raise InternalError(f"{oid}: model does not replay")
                break
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    return Result(oid, "Def. 2, cond. 1", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT per plant initial entry", cex, "; ".join(run.unknown[:3]), smt2=run.smt2)


# ======================================================================= monotone
def monotone(ctx: CheckContext, role: str, oid: str) -> Result:
    """R(ε) ⊆ R(ε') for all κ ≤ ε ≤ ε' (Defs. 2, 3).  Negated: ∃ε ≤ ε' ∃(x̂, ξ) related
    at ε and not at ε' (modes and inputs do not depend on ε)."""
    rm = ctx.relation(role)
    run = _Run(ctx, oid)
    with Timer() as tm:
        q = run.query("all")
        cell = sym_cell(q, rm.grid, "c")
        xi = [q.real(f"xi{i}") for i in range(rm.n)]
        e1, e2 = q.real("eps"), q.real("eps2")
        q.add(e1 >= q.const(rm.rel.kappa), e1 <= e2)
        rho = lambda e: q.const(rm.rel.scale) * e + q.const(rm.rel.offset)
        q.add(rm.smt_within(q, cell.point, xi, rho(e1)), rm.smt_beyond(q, cell.point, xi, rho(e2)))
        cex = None
        if run.solve(q) == smt.SAT:
            cex = replay_monotone(rm, [int(v) for v in q.values(cell.k)], q.values(xi), q.value(e1), q.value(e2))
            if cex is None:
                raise InternalError(f"{oid}: model does not replay")
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    ref = "Def. 3" if rm.rel.kind == "acASR" else "Def. 2"
    return Result(oid, ref + " (monotonicity)", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT, one query", cex, "; ".join(run.unknown[:3]), smt2=run.smt2)


# ============================================================ output condition
def output_consistency(ctx: CheckContext, role: str = "o", oid: str = "o.output-consistency") -> Result:
    """Sec. 3: ∀x1, x2 ∈ X ∀x̌ ∈ X̌: (x1, x̌), (x2, x̌) ∈ Ř_X(ε) ⇒ H(x1) = H(x2), for every
    ε ≥ κ'.  Negated per (mode, output row): two plant states near one cell with
    different quantized outputs.  Tried first at ε = κ' (the tightest witness)."""
    rm = ctx.relation(role)
    plant = rm.plant
    run = _Run(ctx, oid)
    cex = None
    with Timer() as tm:
        for fixed in (True, False):
            for mode in plant.modes:
                out = plant.outputs[mode]
                if out.kind != "quantized":
                    continue
                for row in range(len(out.C)):
                    q = run.query(f"{mode}:y{row}:{'eps=kappa' if fixed else 'eps>=kappa'}")
                    cell = sym_cell(q, rm.grid, "c")
                    x1 = [q.real(f"xa{i}") for i in range(plant.n)]
                    x2 = [q.real(f"xb{i}") for i in range(plant.n)]
                    eps = q.real("eps")
                    q.add(eps == q.const(rm.rel.kappa) if fixed else eps >= q.const(rm.rel.kappa))
                    rho = q.const(rm.rel.scale) * eps + q.const(rm.rel.offset)
                    q.add(rm.smt_within(q, x1, cell.point, rho), rm.smt_within(q, x2, cell.point, rho))
                    from ..systems.relations import smt_round
                    y1, y2 = q.int("y1"), q.int("y2")
                    q.add(smt_round(q, y1, q.lin([c / out.step for c in out.C[row]], x1), out.ties))
                    q.add(smt_round(q, y2, q.lin([c / out.step for c in out.C[row]], x2), out.ties))
                    q.add(y1 < y2)
                    if run.solve(q) == smt.SAT:
                        cex = replay_output_consistency(rm, mode, [int(v) for v in q.values(cell.k)],
                                                        q.values(x1), q.values(x2), q.value(eps))
                        if cex is None:
                            raise InternalError(f"{oid}: model does not replay")
                        break
                if cex:
                    break
            if cex or run.unknown:
                break
    verdict = VIOLATED if cex else (UNKNOWN if run.unknown else HOLDS)
    return Result(oid, "Sec. 3, output condition", "", verdict, tm.seconds, run.queries, "symbolic",
                  "SMT per (mode, output row)", cex, "; ".join(run.unknown[:3]), smt2=run.smt2)
