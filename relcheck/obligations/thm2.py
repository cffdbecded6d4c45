"""Thm. 2: R'(ε) (eq. def_R'(epsilon)) is a (κ', β', λ')-acSR from (S, Y, H) to the
reachable implementable observer S̃ (docs/semantics.md §5.2):

    ∀ε ∈ [κ', ε2*] ∀(x, x̃) ∈ R'_X(ε) ∀u ∀ǔ matched to u ∀x' ∈ r(x, u):
        x̃' := r̃(x̃, ǔ, H(x')) exists ∧ ∃x̌' ∈ x̃': (x', x̌') ∈ Ř_X(κ' + β'ε + λ'ď(u, ǔ)).

Negated per (observer state x̃, o-input ǔ, plant input u, mode): ∃ξ ∃ε ∃ edge e ∃w: ξ within
ρ(ε) of a candidate of x̃ in the mode, and x' = x'_e(ξ, u, w) measures a y' the observer has
no successor for, or every candidate of r̃(x̃, ǔ, y') in x''s mode is farther than the bound.
The edges of one mode are one query (relcheck.obligations.closed.solve_edges).
"""
from __future__ import annotations

from ..encode.norms import dmap_term
from ..encode.plant import input_box, input_matched
from ..model.numbers import fmt
from ..runtime.executor import SerialExecutor, chunks, shared, ships_tasks
from ..smt.text import Script, Term, and_, or_
from ..systems.outputs import plant_output
from . import bounds
from .closed import (EdgeTerms, Site, measured_failure, merged, names, pt, relaxed_replay, session, solve_edges,
                     solve_sites)
from .relation import xi_magnitudes
from .result import VIOLATED, Counterexample, Result, Timer
from .triangle import ObserverBound, probe_thm2, usable_observer

OID, REF = "thm2.observer", "Thm. 2 (eq. def_R'(epsilon))"


def thm2_observer(ctx, obs, *, band=True, executor=None, shards=None) -> Result:
    """thm2 on every state of the observer ``obs`` (closed under every o-input first);
    beyond the band a few far plant states are replayed first (:func:`.triangle.probe_thm2`)."""
    with Timer() as tm:
        obs.close()      # every successor computed here, before any fork
        cex = None if band else probe_thm2(obs, _sites(_Encoder(ctx, obs, band), range(len(obs.beliefs))), _replay)
        parts = [] if cex is not None else \
            thm2_parts(ctx, obs, range(len(obs.beliefs)), band=band, executor=executor, shards=shards)
    if cex is not None:
        return Result(OID, REF, "", VIOLATED, tm.seconds, 0, "exact", "exact replay of a far plant state, every ε ≥ κ'",
                      cex)
    return thm2_result(parts, tm.seconds, band)


def thm2_parts(ctx, obs, bids, *, band=True, executor=None, shards=None) -> list:
    """thm2's queries for the observer states ``bids`` (their successors computed: see
    :meth:`relcheck.systems.observer.Observer.close`), in the executor's workers: a list of
    parts for :func:`thm2_result`.  Parts of disjoint state ranges, concatenated in state
    order, make the result of the union.  ``shards`` (default: whether the executor's
    tasks leave this process, Dask): every query a self-contained script sent to the
    executor, the models replayed here (:func:`relcheck.obligations.closed.solve_sites`);
    else chunks of states in one solver session each, inherited through fork."""
    ex = executor or SerialExecutor()
    bids = list(bids)
    if ships_tasks(ex) if shards is None else shards:
        return [_shards(ctx, obs, bids, band, ex)]
    return ex.run(_states, [[bids[i] for i in r] for r in chunks(len(bids), ex.jobs)], {"thm2": (ctx, obs, band)})


def thm2_result(parts, seconds, band=True) -> Result:
    return merged(OID, REF, parts, seconds, "SMT per (observer state, o-input, mode, edge)" +
                  (" the exact triangle bound does not prove, ε in the band" if band else ", every ε ≥ κ'"))


class _Encoder:
    """The text of thm2's queries for one observer, with what states share cached."""

    def __init__(self, ctx, obs, band):
        self.ctx, self.obs, self.band = ctx, obs, band
        self.rm, self.plant, self.grid = obs.rm, obs.rm.plant, obs.grid
        self.points: dict = {}
        self.balls: dict = {}
        self.far: dict = {}
        self.xi = [Term.var(f"xi{i}") for i in range(self.plant.n)]
        self.eps = Term.var("eps")
        # ξ lies in an observer candidate's ball of radius ρ(ε): |ξ_j| ≤ M_j + e_j ρ(ε)
        self.edges = EdgeTerms(self.plant, xi_magnitudes(self.rm, self.eps))
        # sites the exact triangle bound proves are not asked (relcheck.obligations.triangle)
        self.bound = ObserverBound(obs) if usable_observer(obs, band) else None

    def point(self, sid):
        p = self.points.get(sid)
        if p is None:
            p = self.points[sid] = list(self.grid.lattice.point(self.grid.state_of(sid)[1]))
        return p

    def in_mode(self, bid, mode) -> list:
        return [s for s in sorted(self.obs.beliefs[bid]) if self.grid.state_of(s)[0] == mode]

    def common(self, xs, j, u) -> tuple[Script, list]:
        """ξ, ε (in the band), ξ in some candidate's ball, the band's bounding box; for a box
        input set the plant input u and "u is matched to ǔ_j".  Returns (T0, u terms)."""
        rel = self.rm.rel
        T0 = Script()
        for i in range(self.plant.n):
            T0.real(f"xi{i}")
        T0.real("eps")
        T0.add(self.eps >= rel.kappa)
        if self.band:
            T0.add(self.eps <= self.obs.eps_star)
        T0.add(or_(*[self._ball(s) for s in xs]))
        box = bounds.ball_hull([self.point(s) for s in xs], self.rm, rel.kappa, self.obs.eps_star) if self.band else None
        if box is not None:          # implied; it helps the solver's bound propagation
            T0.add(*bounds.box_formulas(self.xi, box))
        if u is not None:
            return T0, list(u)
        uv, cons = input_box(T0, self.plant.inputs.box, "in_u")
        T0.add(*cons, input_matched(self.rm, uv, self.grid.inputs[j], self.grid.inputs))
        return T0, uv

    def _ball(self, sid) -> str:
        if sid not in self.balls:      # shared by every observer state holding x̌
            rel = self.rm.rel
            self.balls[sid] = self.rm.norm.smt_within(self.xi, self.point(sid), self.eps * rel.scale + rel.offset)
        return self.balls[sid]

    def failure(self, T, item, mode, j, u_terms, succ):
        """The failure along edge ``ei``: H(x') = y with x' far from every candidate of the
        observer's successor for y, or a measurement with no successor."""
        ei, e = item
        rel = self.rm.rel
        s, ts, decls = self.edges.successor(mode, ei, e, u_terms, self.xi)
        T.decls.update(decls)
        rb = (self.eps * rel.beta + dmap_term(rel.d, u_terms, self.grid.inputs[j]) * rel.lam + rel.kappa) \
            * rel.scale + rel.offset
        out = self.plant.outputs[e.target]
        ukey = self.edges.key(u_terms)
        cases, known = [], []
        for y, b2 in succ.items():
            eq = self.edges.measures(mode, ei, u_terms, out, ts, y)
            known.append(eq)
            key = (mode, ei, ukey, j, b2)          # shared by every observer state reaching b2
            far = self.far.get(key)
            if far is None:
                far = self.far[key] = self.rm.norm.far(s.terms, [self.point(x) for x in self.in_mode(b2, e.target)], rb)
            cases.append(and_(eq, *far))
        return and_(*s.bounds, measured_failure(cases, known))

    def replay(self, m, site, item):
        """A model ``m`` (a query or a shard's model) of the query at ``site`` replayed
        along edge ``item`` (:func:`_replay`)."""
        b, j, u, mode, xs, u_terms = site
        ei, e = item
        s, _, _ = self.edges.successor(mode, ei, e, u_terms, self.xi)
        uv = tuple(u) if u is not None else tuple(m.values(u_terms))
        xi, w = m.values(self.xi), m.values(s.w) if s.w else None
        return relaxed_replay(self.plant.maps[e.map], xi, uv, w, m.values(s.d) if s.d else None,
                              lambda d: _replay(self.obs, b, j, mode, e, xs, xi, m.value(self.eps), uv, w,
                                                self.band, d))

    def read(self, site, items) -> tuple:
        """The variables :meth:`replay` reads along ``items``."""
        b, j, u, mode, xs, u_terms = site
        out = names(self.xi, [self.eps], u_terms if u is None else None)
        for ei, e in items:
            s, _, _ = self.edges.successor(mode, ei, e, u_terms, self.xi)
            out += names(s.w, s.d)
        return out


def _sites(enc, bids):
    """thm2's query sites in state order: (b, j, u, mode, the candidates of b in the mode,
    the observer's successors of (b, j))."""
    obs, plant, grid = enc.obs, enc.plant, enc.grid
    for b in bids:
        for j in range(len(grid.inputs)):
            succ = obs.successors(b, j)
            us = obs.plant_inputs_for(j)
            for u in (us if us is not None else [None]):
                for mode in plant.modes:
                    xs = enc.in_mode(b, mode)
                    if xs and not (enc.bound is not None and enc.bound.holds_site(b, j, u, mode, xs, succ)):
                        yield b, j, u, mode, xs, succ


def _name(b, j, mode, items) -> str:
    return f"{OID}:b{b}:j{j}:{mode}:" + "+".join(f"e{ei}" for ei, _ in items)


def _states(bids):
    """thm2's queries for the observer states ``bids`` (one executor chunk)."""
    ctx, obs, band = shared("thm2")
    enc = _Encoder(ctx, obs, band)
    queries, unknown, scripts = 0, [], []
    q = session(OID, ctx.options.timeout_ms)
    for b, j, u, mode, xs, succ in _sites(enc, bids):
        T0, u_terms = enc.common(xs, j, u)
        q.push()
        q.add_script(T0)
        edges = list(enumerate(enc.plant.edges_from(mode, u)))
        nq, cex = solve_edges(ctx.options.timeout_ms, ctx.options.keep_smt2, q, T0, edges,
                              lambda T, it, mode=mode, j=j, ut=u_terms, succ=succ: enc.failure(T, it, mode, j, ut, succ),
                              lambda it, site=(b, j, u, mode, xs, u_terms): enc.replay(q, site, it),
                              lambda its, b=b, j=j, mode=mode: _name(b, j, mode, its), scripts, unknown)
        queries += nq
        q.pop()
        if cex:
            return queries, unknown, cex, scripts
    return queries, unknown, None, scripts


def _shards(ctx, obs, bids, band, executor) -> tuple:
    """thm2's queries for the observer states ``bids`` as shards on ``executor``: one
    part (every state's queries, one merged query per site as in :func:`_states`)."""
    enc = _Encoder(ctx, obs, band)

    def sites():                  # built as the waves need them
        for b, j, u, mode, xs, succ in _sites(enc, bids):
            T0, u_terms = enc.common(xs, j, u)
            site = (b, j, u, mode, xs, u_terms)
            yield Site(T0, list(enumerate(enc.plant.edges_from(mode, u))),
                       lambda T, it, mode=mode, j=j, ut=u_terms, succ=succ: enc.failure(T, it, mode, j, ut, succ),
                       lambda m, it, site=site: enc.replay(m, site, it), lambda its, site=site: enc.read(site, its),
                       lambda its, b=b, j=j, mode=mode: _name(b, j, mode, its), merge=True)
    return solve_sites(executor, sites(), ctx.options.timeout_ms, ctx.options.keep_smt2)


def _replay(obs, b, j, mode, e, xs, xi, eps, u, w, band, d=None):
    """Re-derive a thm2 violation exactly (None if the model is not one)."""
    rm, plant, grid = obs.rm, obs.rm.plant, obs.grid
    rel = rm.rel
    if eps < rel.kappa or (band and eps > obs.eps_star):
        return None
    if not any(rm.within(xi, grid.lattice.point(grid.state_of(s)[1]), rm.radius(eps)) for s in xs):
        return None
    amap = plant.maps[e.map]
    if not amap.admits(xi, u, w, d) or not e.enabled(u):
        return None
    if plant.inputs.kind == "box" and not plant.inputs.box.contains(u):
        return None
    xp = amap.apply(xi, u, w, d)
    y = plant_output(plant, e.target, xp)
    succ = obs.successors(b, j)
    bound = rel.kappa + rel.beta * eps + rel.lam * rm.d(u, grid.inputs[j])
    if y in succ:
        cands = [s for s in sorted(obs.beliefs[succ[y]]) if grid.state_of(s)[0] == e.target]
        if any(rm.within(xp, grid.lattice.point(grid.state_of(s)[1]), rm.radius(bound)) for s in cands):
            return None
        what = f"no candidate of the observer's successor for y' = {pt(y)} lies within {fmt(rm.radius(bound))}"
    else:
        what = f"the observer has no successor for the measurement y' = {pt(y)}"
    return Counterexample({"observer_state": b, "observer_candidates": obs.describe(b), "o_input": [str(x) for x in grid.inputs[j]],
                           "plant_state": [str(x) for x in xi], "mode": mode, "plant_input": [str(x) for x in u],
                           "epsilon": str(eps), "edge": f"{e.source}→{e.target}", "plant_successor": [str(x) for x in xp],
                           "w": [str(x) for x in w] if w else None, "d": [str(x) for x in d] if d else None,
                           "measurement": [str(x) for x in y]},
                          f"observer state {b}: plant state {pt(xi)} (mode {mode}, ε = {fmt(eps)}) moves along "
                          f"{e.source}→{e.target} to {pt(xp)} and {what}", replayed=True)
