"""Thm. 4: bar-R_C(ε) (eq. def_bf_RCbar(epsilon)) is a (κ+κ', max{β,β'}, max{λ,λ'})-acASR
from the reachable controller bar-S_C to (S, Y, H), over the product band
(docs/semantics.md §5.4):

    ∀q ∀ε1 ∈ [κ, ε1*] ∀ε2 ∈ [κ', ε2*] ∀x with (x̂, x) ∈ R_X(ε1), (x, x̌) ∈ Ř_X(ε2) for some
    x̂ ∈ bold-x̂, x̌ ∈ x̃, for the controller's input and its matched u, ∀x' ∈ r(x, u):
        q' = δ(q, H(x')) exists ∧ ∃ε1' ∈ [κ, ε1*] ∃ε2' ∈ [κ', ε2*] ∃x̂' ∈ bold-x̂' ∃x̌' ∈ x̃':
            ε1' + ε2' ≤ κ+κ' + max β·(ε1+ε2) + max λ·d̄ ∧ (x̂', x') ∈ R_X(ε1') ∧ (x', x̌') ∈ Ř_X(ε2').

Without the band: ε1 ≥ κ, ε2 ≥ κ' unbounded and no upper limits on ε1', ε2'.  The
successor levels staying in the band make the certificate inductive.  Negated per
(controller state, mode, edge); the pair minimum separates, so "for every pair" is two
fresh reals M1 ≤ f(x̂') ∀x̂', M2 ≤ g(x̌') ∀x̌' with M1 + M2 > bound (linear size).
"""
from __future__ import annotations

from ..encode.output import levels
from ..model.errors import InternalError, LimitExceeded
from ..model.numbers import fmt
from ..runtime.executor import SerialExecutor, chunks, shared, ships_tasks
from ..smt import query as smt
from ..smt.text import Script, Term, and_, not_, or_
from ..systems.outputs import plant_output
from . import bounds
from .closed import (EdgeTerms, Site, measured_failure, merged, names, pt, relaxed_replay, session, solve_edges,
                     solve_sites)
from .relation import xi_magnitudes
from .triangle import SiteBound, probe_thm4, usable
from .result import UNKNOWN, VIOLATED, Counterexample, Result, Timer

OID, REF = "thm4.closed-loop", "Thm. 4 (eq. def_bf_RCbar(epsilon))"


def thm4_closed_loop(ctx, K, *, band=True, executor=None, oid: str = OID, shards=None) -> Result:
    """thm4 on the reachable controller ``K``: the initial condition exactly, then the
    step condition in the executor's workers.  ``shards`` (default: whether the
    executor's tasks leave this process, Dask): every query a self-contained script sent
    to the executor, the models replayed here; else chunks of states in one solver
    session each, inherited through fork."""
    if "2" in (K.c.rel.norm, K.o.rel.norm):
        return Result(oid, REF, "", UNKNOWN, 0, 0, "symbolic", "",
                      reason="thm4 is encoded for the ∞ and 1 norms; a 2-norm relation is not supported here")
    init_cex = _initial(K)
    if init_cex is not None:
        return Result(oid, REF, "", VIOLATED, 0, 0, "exact", "initial condition (Def. 3, cond. 1)", init_cex)
    ex = executor or SerialExecutor()
    if not band:                      # beyond the band: far plant states replayed first
        with Timer() as tp:
            cex = probe_thm4(K, _sites(_Encoder(ctx, K, band), range(len(K.states))), _replay)
        if cex is not None:
            return Result(oid, REF, "", VIOLATED, tp.seconds, 0, "exact",
                          "exact replay of a far plant state, every ε ≥ κ+κ'", cex)
    with Timer() as tm:
        if ships_tasks(ex) if shards is None else shards:
            parts = [_shards(ctx, K, band, ex)]
        else:
            parts = ex.run(_states, chunks(len(K.states), ex.jobs), {"thm4": (ctx, K, band)})
    res = merged(OID, REF, parts, tm.seconds,
                 ("SMT per (controller state, mode, edge) the exact triangle bound does not prove"
                  if usable(K, band) else "SMT per (controller state, mode, edge)")
                 + (", ε1, ε2 in the band" if band else ", every ε ≥ κ+κ'"))
    res.id = oid
    return res


class _Encoder:
    """The text of thm4's queries for one controller, with what states share cached."""

    def __init__(self, ctx, K, band):
        self.ctx, self.K, self.band = ctx, K, band
        self.c, self.o, self.plant = K.c, K.o, K.c.plant
        cr, orl = self.c.rel, self.o.rel
        self.bmax, self.lmax = max(cr.beta, orl.beta), max(cr.lam, orl.lam)
        self.xi = [Term.var(f"xi{i}") for i in range(self.plant.n)]
        self.e1, self.e2 = Term.var("eps1"), Term.var("eps2")
        # ξ lies in a c-candidate's ball of radius ρ_c(ε1): |ξ_j| ≤ M_j + e_j ρ_c(ε1)
        self.edges = EdgeTerms(self.plant, xi_magnitudes(self.c, self.e1))
        self.points: dict = {}
        self.balls: dict = {}
        self.lower: dict = {}
        # sites the exact triangle bound proves are not asked (relcheck.obligations.triangle)
        self.bound = SiteBound(K, self.bmax) if usable(K, band) else None

    def point(self, g, sid):
        p = self.points.get((id(g), sid))
        if p is None:
            p = self.points[(id(g), sid)] = list(g.lattice.point(g.state_of(sid)[1]))
        return p

    def common(self, xh, xc) -> Script | None:
        """ξ related to a controller candidate at ε1 and to an observer candidate at ε2, the
        levels in the band, and ξ in the meet of both candidate sets' bounding boxes (None:
        the meet is empty, no ξ is related at all)."""
        c, o, K = self.c, self.o, self.K
        T0 = Script()
        for i in range(self.plant.n):
            T0.real(f"xi{i}")
        T0.real("eps1")
        T0.real("eps2")
        T0.add(self.e1 >= c.rel.kappa, self.e2 >= o.rel.kappa)
        if self.band:
            T0.add(self.e1 <= K.eps1, self.e2 <= K.eps2)
            box = bounds.meet(bounds.ball_hull([self.point(c.grid, x) for x in xh], c, c.rel.kappa, K.eps1),
                              bounds.ball_hull([self.point(o.grid, x) for x in xc], o, o.rel.kappa, K.eps2))
            if box is None:
                return None
        T0.add(or_(*[self._ball("c", x) for x in xh]), or_(*[self._ball("o", x) for x in xc]))
        if self.band:
            T0.add(*bounds.box_formulas(self.xi, box))      # implied; it helps bound propagation
        return T0

    def _ball(self, role, sid) -> str:
        """A candidate's ball, shared by every controller state holding it."""
        if (role, sid) not in self.balls:
            rm, eps = (self.c, self.e1) if role == "c" else (self.o, self.e2)
            p = self.point(rm.grid, sid)
            r = eps * rm.rel.scale + rm.rel.offset
            self.balls[(role, sid)] = rm.norm.smt_within(p, self.xi, r) if role == "c" else \
                rm.norm.smt_within(self.xi, p, r)
        return self.balls[(role, sid)]

    def failure(self, T, item, qid, mode, u, dterm):
        """The failure along edge ``ei``: H(x') = y with no pair of the successor's
        candidates near x' within the bound, or a measurement with no successor."""
        ei, e = item
        K, c, o = self.K, self.c, self.o
        s, ts, decls = self.edges.successor(mode, ei, e, u, self.xi)
        T.decls.update(decls)
        B = (self.e1 + self.e2) * self.bmax + (c.rel.kappa + o.rel.kappa + dterm)
        out = self.plant.outputs[e.target]
        cases, known = [], []
        for ci, (y, q2) in enumerate(K.trans[qid].items()):
            eq = self.edges.measures(mode, ei, u, out, ts, y)
            known.append(eq)
            c2, b2 = K.states[q2]
            h2 = [K.sc.states[i] for i in sorted(c2) if c.grid.state_of(K.sc.states[i])[0] == e.target]
            o2 = [x for x in sorted(K.observer.beliefs[b2]) if o.grid.state_of(x)[0] == e.target]
            M1, M2 = T.real(f"M1_{ei}_{ci}"), T.real(f"M2_{ei}_{ci}")
            bad = [M1 + M2 > B]
            # the atoms depend on the state only through (edge, input, successor points)
            for role, rm, M, g, pts, em in (("c", c, M1, c.grid, h2, K.eps1), ("o", o, M2, o.grid, o2, K.eps2)):
                key = (role, ei, mode, u, tuple(pts), ci)
                got = self.lower.get(key)
                if got is None:
                    got = self.lower[key] = rm.norm.level_bounds(M, s.terms, [self.point(g, x) for x in pts],
                                                                 rm.rel.scale, rm.rel.offset, rm.rel.kappa,
                                                                 em if self.band else None)
                bad += got
            cases.append(and_(eq, *bad))
        return and_(*s.bounds, measured_failure(cases, known))

    def replay(self, m, site, item):
        """A model ``m`` (a query or a shard's model) of the query at ``site`` replayed
        along edge ``item`` (:func:`_replay`)."""
        qid, mode, xh, xc, u, dterm = site
        ei, e = item
        s, _, _ = self.edges.successor(mode, ei, e, u, self.xi)
        xi, w = m.values(self.xi), m.values(s.w) if s.w else None
        return relaxed_replay(self.plant.maps[e.map], xi, u, w, m.values(s.d) if s.d else None,
                              lambda d: _replay(self.K, qid, mode, e, xh, xc, u, dterm, self.band, xi=xi,
                                                e1=m.value(self.e1), e2=m.value(self.e2), w=w, d=d))

    def read(self, site, items) -> tuple:
        """The variables :meth:`replay` reads along ``items``."""
        qid, mode, xh, xc, u, dterm = site
        out = names(self.xi, [self.e1, self.e2])
        for ei, e in items:
            s, _, _ = self.edges.successor(mode, ei, e, u, self.xi)
            out += names(s.w, s.d)
        return out


def _in_mode(g, sids, mode) -> tuple:
    return tuple(x for x in sids if g.state_of(x)[0] == mode)


def _sites(enc, qids):
    """thm4's query sites in state order: (qid, mode, the controller's and the observer's
    candidates in the mode, u, the bound's d̄ term, the edges still to ask, T0).  States
    that agree on a mode's candidates, the input and the successors along an edge pose the
    same query: it is asked once (the first time, in state order)."""
    K, c, o, plant = enc.K, enc.c, enc.o, enc.plant
    dbar = enc.ctx.design.controller.dbar
    decided: set = set()
    for qid in qids:
        cands, b = K.states[qid]
        v = K.choice.get(qid)
        if v is None or not cands:
            continue                      # reported by ctrl.nonblocking
        j, u, jo = K.matched_inputs(v, cands)
        dterm = enc.lmax * dbar(c.grid.inputs[j], o.grid.inputs[jo])
        obs_c = sorted(K.observer.beliefs[b])
        for mode in plant.modes:
            xh = [K.sc.states[i] for i in sorted(cands) if c.grid.state_of(K.sc.states[i])[0] == mode]
            xc = [x for x in obs_c if o.grid.state_of(x)[0] == mode]
            if not xh or not xc:
                continue
            todo = []
            for ei, e in enumerate(plant.edges_from(mode, u)):
                key = (mode, ei, u, j, jo, tuple(xh), tuple(xc),
                       tuple((y, _in_mode(c.grid, [K.sc.states[i] for i in sorted(K.states[q2][0])], e.target),
                              _in_mode(o.grid, sorted(K.observer.beliefs[K.states[q2][1]]), e.target))
                             for y, q2 in K.trans[qid].items()))
                if key not in decided:
                    decided.add(key)
                    todo.append((ei, e))
            if enc.bound is not None:
                todo = [it for it in todo if not enc.bound.holds(qid, mode, xh, xc, u, dterm, it[1])]
            if not todo:
                continue
            T0 = enc.common(xh, xc)
            if T0 is not None:
                yield (qid, mode, xh, xc, u, dterm), todo, T0


def _name(qid, mode, items) -> str:
    return f"{OID}:q{qid}:{mode}:" + "+".join(f"e{ei}" for ei, _ in items)


def _states(qids):
    """thm4's queries for the controller states ``qids`` (one executor chunk)."""
    ctx, K, band = shared("thm4")
    enc = _Encoder(ctx, K, band)
    queries, unknown, scripts = 0, [], []
    q = session(OID, ctx.options.timeout_ms)
    for site, todo, T0 in _sites(enc, qids):
        qid, mode, _, _, u, dterm = site
        q.push()
        q.add_script(T0)
        for item in todo:             # one query per edge (measured faster than merged here)
            nq, cex = solve_edges(ctx.options.timeout_ms, ctx.options.keep_smt2, q, T0, [item],
                                  lambda T, it, qid=qid, mode=mode, u=u, dterm=dterm: enc.failure(T, it, qid, mode, u, dterm),
                                  lambda it, site=site: enc.replay(q, site, it),
                                  lambda its, qid=qid, mode=mode: _name(qid, mode, its), scripts, unknown)
            queries += nq
            if cex:
                q.pop()
                return queries, unknown, cex, scripts
        q.pop()
    return queries, unknown, None, scripts


def _shards(ctx, K, band, executor) -> tuple:
    """thm4's queries as shards on ``executor``: one part (one query per (site, edge), as
    in :func:`_states`; the deduplication is the client's)."""
    enc = _Encoder(ctx, K, band)

    def sites():                  # built as the waves need them
        for site, todo, T0 in _sites(enc, range(len(K.states))):
            qid, mode, _, _, u, dterm = site
            yield Site(T0, todo, lambda T, it, qid=qid, mode=mode, u=u, dterm=dterm: enc.failure(T, it, qid, mode, u, dterm),
                       lambda m, it, site=site: enc.replay(m, site, it), lambda its, site=site: enc.read(site, its),
                       lambda its, qid=qid, mode=mode: _name(qid, mode, its))
    return solve_sites(executor, sites(), ctx.options.timeout_ms, ctx.options.keep_smt2)


def _replay(K, qid, mode, e, xh, xc, u, dterm, band, xi, e1, e2, w, d=None):
    """Re-derive a thm4 violation exactly (None if the model is not one)."""
    c, o, plant = K.c, K.o, K.c.plant
    cr, orl = c.rel, o.rel
    if e1 < cr.kappa or e2 < orl.kappa or (band and (e1 > K.eps1 or e2 > K.eps2)):
        return None
    if not any(c.within(c.grid.lattice.point(c.grid.state_of(s)[1]), xi, c.radius(e1)) for s in xh):
        return None
    if not any(o.within(xi, o.grid.lattice.point(o.grid.state_of(s)[1]), o.radius(e2)) for s in xc):
        return None
    amap = plant.maps[e.map]
    if not amap.admits(xi, u, w, d) or not e.enabled(u):
        return None
    xp = amap.apply(xi, u, w, d)
    y = plant_output(plant, e.target, xp)
    B = cr.kappa + orl.kappa + dterm + max(cr.beta, orl.beta) * (e1 + e2)
    trans = K.trans[qid]
    if y in trans:
        c2, b2 = K.states[trans[y]]
        for i in c2:
            sh = K.sc.states[i]
            if c.grid.state_of(sh)[0] != e.target:
                continue
            d1 = c.norm.level(c.grid.lattice.point(c.grid.state_of(sh)[1]), xp, cr.scale, cr.offset)
            for so in K.observer.beliefs[b2]:
                if o.grid.state_of(so)[0] != e.target:
                    continue
                d2 = o.norm.level(xp, o.grid.lattice.point(o.grid.state_of(so)[1]), orl.scale, orl.offset)
                if max(cr.kappa, d1) + max(orl.kappa, d2) <= B and (not band or (d1 <= K.eps1 and d2 <= K.eps2)):
                    return None
        what = f"no pair of successor candidates relates x' within κ+κ'+max β·ε = {fmt(B)}"
    else:
        what = f"the controller has no successor for the measurement y' = {pt(y)}"
    return Counterexample({"state": qid, "trace": K.trace(qid), "candidates": K.candidates_of(qid),
                           "observer_candidates": K.observer.describe(K.states[qid][1]),
                           "plant_state": [str(x) for x in xi], "mode": mode, "epsilon1": str(e1), "epsilon2": str(e2),
                           "plant_input": [str(x) for x in u], "edge": f"{e.source}→{e.target} ({e.map})",
                           "w": [str(x) for x in w] if w else None, "d": [str(x) for x in d] if d else None,
                           "plant_successor": [str(x) for x in xp], "measurement": [str(x) for x in y], "bound": str(B)},
                          f"controller state {qid} (reached by {len(K.trace(qid))} steps): plant state {pt(xi)} "
                          f"(ε1 = {fmt(e1)}, ε2 = {fmt(e2)}) moves along {e.source}→{e.target} to {pt(xp)} and {what}",
                          replayed=True)


# ----------------------------------------------------------- the initial condition
def _initial(K):
    """Def. 3, cond. 1 for bar-R_C: every plant initial state x0 is related at level κ+κ'
    (ε1 = κ, ε2 = κ') to the initial controller state of its measurement y0 — exact:
    finite for initial points, one small query per (box, measurement) for boxes."""
    c, o, plant = K.c, K.o, K.c.plant

    def related(mode, x0):
        """None when x0 is related to the initial state of H(x0); else the reason."""
        y0 = plant_output(plant, mode, x0)
        qid = K.initial_by_y.get(y0)
        if qid is None:
            return f"the controller has no initial state for the measurement y0 = {pt(y0)}"
        cands, b = K.states[qid]
        near_c = any(c.grid.state_of(K.sc.states[i])[0] == mode and
                     c.within(c.grid.lattice.point(c.grid.state_of(K.sc.states[i])[1]), x0, c.radius(c.rel.kappa))
                     for i in cands)
        near_o = any(o.grid.state_of(x)[0] == mode and
                     o.within(x0, o.grid.lattice.point(o.grid.state_of(x)[1]), o.radius(o.rel.kappa))
                     for x in K.observer.beliefs[b])
        return None if near_c and near_o else f"it is related to no initial controller state at level κ+κ' (y0 = {pt(y0)})"

    for s0 in plant.initial:
        x0 = tuple(s0.point) if s0.point is not None else _box_escape(K, s0)
        if x0 is None:
            continue
        why = related(s0.mode, x0)
        if s0.point is None and (why is None or not s0.box.contains(x0)):
            raise InternalError(f"{OID}: initial-condition model {pt(x0)} does not replay")
        if why:
            return Counterexample({"plant_initial": [str(x) for x in x0], "mode": s0.mode},
                                  f"the plant initial state {pt(x0)} (mode {s0.mode}): {why}", replayed=True)
    return None


def _box_escape(K, s0):
    """∃x0 in the initial box: H(x0) = y0 and x0 is not related to the initial state of y0
    (for each known y0), or H(x0) is no known y0.  A model (exact rationals), or None."""
    c, o, plant = K.c, K.o, K.c.plant
    out = plant.outputs[s0.mode]
    for case in range(len(K.initial_by_y) + 1):
        q = smt.Query(f"{OID}:initial", timeout_ms=60_000, expect=smt.UNSAT)
        xs = [q.real(f"ini_x{i}") for i in range(plant.n)]
        q.add(*[f for x, lo, hi in zip(xs, s0.box.lo, s0.box.hi) for f in (x >= lo, x <= hi)])
        _, cons = levels(q, out, xs, "ini")
        q.add(*cons)
        ts = [q.var(f"ini_y{r}") for r in range(len(out.C))] if out.kind == "quantized" else []
        known = []
        for k, (y0, qid) in enumerate(sorted(K.initial_by_y.items())):
            eq = _level_is(out, ts, y0)
            known.append(eq)
            if k != case:
                continue
            cands, b = K.states[qid]
            far_c = [c.norm.smt_beyond(list(c.grid.lattice.point(c.grid.state_of(K.sc.states[i])[1])), xs,
                                       c.radius(c.rel.kappa))
                     for i in cands if c.grid.state_of(K.sc.states[i])[0] == s0.mode]
            far_o = [o.norm.smt_beyond(xs, list(o.grid.lattice.point(o.grid.state_of(x)[1])), o.radius(o.rel.kappa))
                     for x in K.observer.beliefs[b] if o.grid.state_of(x)[0] == s0.mode]
            q.add(eq, or_(and_(*far_c), and_(*far_o)))
        if case == len(K.initial_by_y):
            q.add(*[not_(k) for k in known])
        r = q.check()
        if r == smt.UNKNOWN:
            raise LimitExceeded(f"{OID}: initial-condition query undecided: {q.reason}")
        if r == smt.SAT:
            return tuple(q.values(xs))
    return None


def _level_is(out, ks, y) -> str:
    """``H(x0) = y`` over the integer levels ``ks`` of a quantized output (or the constant)."""
    if out.kind == "constant":
        return "true" if tuple(out.value) == tuple(y) else "false"
    lv = [y_ / out.step for y_ in y]
    if any(v.denominator != 1 for v in lv):
        return "false"
    return and_(*[k == int(v) for k, v in zip(ks, lv)])

