"""Obligations on the observer and the output-feedback controller (Thms. 2–4, Sec. 4).

All are checked over the *reachable* implementable systems built by
:mod:`relcheck.systems.observer` and :mod:`relcheck.systems.controller`, at least over the reachable band
of the error bound (READING.md, decision 8): ε1 ∈ [κ, κ/(1−β)] for R and
ε2 ∈ [κ', κ'/(1−β')] for Ř.  thm2 and thm4 are SMT queries over the continuous plant,
one per (reachable state, mode, plant input, plant edge); thm3 is exact and finite.
"""
from __future__ import annotations

from fractions import Fraction

from ..smt import query as smt
from ..model.errors import InternalError, LimitExceeded
from ..model.numbers import fmt
from ..systems.relations import smt_round
from . import bounds
from ..encode.lattice import sym_plant_succ
from .replay import plant_output
from ..pipeline.executor import shared
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result, Timer


def sym_output(q, plant, mode, x_terms, tag):
    """Integer variables ``k_r`` with ``H(x) = step · k`` (quantized), or the constant."""
    out = plant.outputs[mode]
    if out.kind == "constant":
        return None, tuple(out.value)
    ks = []
    for r, row in enumerate(out.C):
        kv = q.int(f"{tag}_y{r}")
        q.add(smt_round(q, kv, q.lin([c / out.step for c in row], x_terms), out.ties))
        ks.append(kv)
    return ks, None


def output_equals(q, plant, mode, ks, const, y):
    if const is not None:
        return q.true() if tuple(const) == tuple(y) else q.false()
    out = plant.outputs[mode]
    fs = []
    for kv, yv in zip(ks, y):
        t = Fraction(yv) / out.step
        if t.denominator != 1:
            return q.false()
        fs.append(kv == int(t))
    return q.And(*fs)


def _pt(v):
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


# ===================================================================== Thm. 2
def thm2_observer(ctx, obs, *, band=True, executor=None) -> Result:
    """Thm. 2: R'(ε) = {(x, x̃, u, ǔ) : ∃x̌ ∈ x̃: (x, x̌, u, ǔ) ∈ Ř(ε)} is a (κ',β',λ')-acSR from
    (S, Y, H) to the reachable observer S̃:  ∀ε ∈ [κ', ε2*] ∀(x, x̃) ∈ R'_X(ε) ∀u ∃ǔ:
    ∀x' ∈ r(x, u): (x', r̃(x̃, ǔ, H(x'))) ∈ R'_X(κ' + β'ε + λ'ď(u, ǔ)).  Negated per
    (observer state, mode, u, edge): a related plant state whose successor is far from
    every candidate of the observer's successor for its own measurement (or whose
    measurement the observer has no successor for)."""
    with Timer() as tm:
        obs.close()      # every successor computed here, before any fork
        parts = thm2_parts(ctx, obs, range(len(obs.beliefs)), band=band, executor=executor)
    return thm2_result(parts, tm.seconds, band)


def thm2_parts(ctx, obs, bids, *, band=True, executor=None) -> list:
    """thm2's queries for the observer states ``bids`` (their successors computed: see
    :meth:`relcheck.systems.observer.Observer.close`), in the executor's workers: a list of parts
    for :func:`thm2_result`.  Parts of disjoint state ranges, concatenated in state order,
    make the result of the union."""
    from ..pipeline.executor import SerialExecutor, chunks
    ex = executor or SerialExecutor()
    bids = list(bids)
    return ex.run(_thm2_states, [[bids[i] for i in r] for r in chunks(len(bids), ex.jobs)], {"thm2": (ctx, obs, band)})


def thm2_result(parts, seconds, band=True) -> Result:
    return _merged("thm2.observer", "Thm. 2 (eq. def_R'(epsilon))", parts, seconds,
                   "SMT per (observer state, o-input, mode, edge)" + (", ε in the band" if band else ", every ε ≥ κ'"))


def _merged(oid, ref, parts, seconds, route) -> Result:
    """One verdict from the chunks' (queries, unknown reasons, counterexample, scripts):
    the first counterexample in state order, else unknown if any piece was, else holds."""
    unknown = [u for p in parts for u in p[1]]
    cex = next((p[2] for p in parts if p[2] is not None), None)
    verdict = VIOLATED if cex else (UNKNOWN if unknown else HOLDS)
    return Result(oid, ref, "", verdict, seconds, sum(p[0] for p in parts), "symbolic", route, cex,
                  "; ".join(unknown[:3]), smt2=[t for p in parts for t in p[3]])


def _thm2_states(bids):
    ctx, obs, band = shared("thm2")
    if obs.rm.rel.norm == "inf" and obs.rm.plant.inputs.kind == "finite":
        return _thm2_states_text(ctx, obs, band, bids)
    rm, plant, grid = obs.rm, obs.rm.plant, obs.grid
    rel = rm.rel
    queries, unknown, cex = 0, [], None
    q = None
    if True:
        for b in bids:
            for j in range(len(grid.inputs)):
                us = obs.plant_inputs_for(j)
                if us is None:
                    us = [None]
                succ = obs.successors(b, j)
                for u in us:
                    for mode in plant.modes:
                        xs = [s for s in sorted(obs.beliefs[b]) if grid.state_of(s)[0] == mode]
                        if not xs:
                            continue
                        if q is None:
                            q = smt.Query("thm2.observer", timeout_ms=ctx.options.timeout_ms)
                        q.push()
                        xi = [q.real(f"xi{i}") for i in range(plant.n)]
                        eps = q.real("eps")
                        q.add(eps >= q.const(rel.kappa))
                        if band:
                            q.add(eps <= q.const(obs.eps_star))
                        rho = q.const(rel.scale) * eps + q.const(rel.offset)
                        q.add(q.Or(*[rm.smt_within(q, xi, [q.const(c) for c in grid.lattice.point(grid.state_of(s)[1])], rho)
                                     for s in xs]))
                        if u is None:
                            u_terms, ucons = obs._u_terms(q, j, "in")
                            q.add(ucons)
                        else:
                            u_terms = list(u)
                        for ei, e in enumerate(plant.edges_from(mode)):
                            queries += 1
                            q.name = f"thm2.observer:b{b}:j{j}:{mode}:e{ei}"
                            q.push()
                            xp, ws = sym_plant_succ(q, plant, plant.maps[e.map], xi, u_terms, "p")
                            bound = q.const(rel.kappa) + q.const(rel.beta) * eps + q.const(rel.lam) * rm.smt_d(q, u_terms, grid.inputs[j])
                            rb = q.const(rel.scale) * bound + q.const(rel.offset)
                            ks, const = sym_output(q, plant, e.target, xp, "y")
                            cases, known = [], []
                            for y, b2 in succ.items():
                                eq = output_equals(q, plant, e.target, ks, const, y)
                                known.append(eq)
                                far = [rm.smt_beyond(q, xp, [q.const(c) for c in grid.lattice.point(grid.state_of(s)[1])], rb)
                                       for s in sorted(obs.beliefs[b2]) if grid.state_of(s)[0] == e.target]
                                cases.append(q.And(eq, *far))
                            cases.append(q.And(*[q.Not(k) for k in known]))
                            q.add(q.Or(*cases))
                            r = q.check()
                            if r == smt.UNKNOWN:
                                unknown.append(f"{q.name}: {q.reason}")
                            elif r == smt.SAT:
                                xiv, epsv = q.values(xi), q.value(eps)
                                uv = tuple(q.values(u_terms)) if u is None else tuple(u)
                                wv = q.values(ws) if ws else None
                                cex = _replay_thm2(obs, b, j, mode, e, xs, xiv, epsv, uv, wv, band)
                                if cex is None:
                                    raise InternalError(f"thm2.observer: model of {q.name} does not replay")
                            q.pop()
                            if cex:
                                break
                        q.pop()
                        if cex:
                            break
                    if cex:
                        break
                if cex:
                    break
            if cex:
                break
    return queries, unknown, cex, []


def _thm2_states_text(ctx, obs, band, bids):
    """thm2 per (observer state, o-input, plant input, mode, edge), formulas as SMT-LIB2
    text (∞-norm, finite plant inputs)."""
    from ..smt.text import Text, and_, or_
    rm, plant, grid = obs.rm, obs.rm.plant, obs.grid
    rel = rm.rel
    w = rm.weights
    n = plant.n
    queries, unknown, cex = 0, [], None
    scripts = []
    q = smt.Query("thm2.observer", timeout_ms=ctx.options.timeout_ms, logic="QF_LRA")   # reals only
    far_cache: dict = {}
    succ_cache: dict = {}

    points: dict = {}

    def point(sid):
        p = points.get(sid)
        if p is None:
            p = points[sid] = list(grid.lattice.point(grid.state_of(sid)[1]))
        return p

    balls: dict = {}

    def ball(sid):
        """‖W(ξ − x̌)‖∞ ≤ ρ(ε) as text, shared by every observer state holding x̌."""
        if sid not in balls:
            from ..smt.text import Text, Lin
            T_ = Text()
            xi_ = [Lin.var(f"xi{i}") for i in range(n)]
            balls[sid] = _inf_within(T_, w, xi_, point(sid), Lin.var("eps") * rel.scale + rel.offset)
        return balls[sid]

    for b in bids:
        for j in range(len(grid.inputs)):
            succ = obs.successors(b, j)
            for u in obs.plant_inputs_for(j):
                dterm = rel.lam * rm.d(u, grid.inputs[j])
                for mode in plant.modes:
                    xs = [s_ for s_ in sorted(obs.beliefs[b]) if grid.state_of(s_)[0] == mode]
                    if not xs:
                        continue
                    T0 = Text()
                    xi = [T0.real(f"xi{i}") for i in range(n)]
                    eps = T0.real("eps")
                    T0.add(T0.cmp(eps, ">=", rel.kappa))
                    if band:
                        T0.add(T0.cmp(eps, "<=", obs.eps_star))
                    T0.add(or_(*[ball(s_) for s_ in xs]))
                    # in the band ξ lies in the box of the candidates' balls at their largest radius
                    # over [κ', ε*] (stated: it helps bound propagation; relcheck.obligations.bounds)
                    box = bounds.ball_hull([point(s_) for s_ in xs], rm, rel.kappa, obs.eps_star) if band else None
                    if box is not None:
                        T0.add(*bounds.box_text(T0, xi, box))

                    def build(T, item, mode=mode, u=u, j=j, succ=succ, dterm=dterm):
                        """The failure along edge ``ei``: H(x') = y with x' far from every
                        candidate of the observer's successor for y, or an unknown y."""
                        ei, e = item
                        out = plant.outputs[e.target]
                        xp, ws, ks, w_in = _succ_text(succ_cache, (mode, ei, u), T, plant.maps[e.map], xi, u, out, tag=ei)
                        rb = (eps * rel.beta + (rel.kappa + dterm)) * rel.scale + rel.offset
                        cases, known = [], []
                        for y, b2 in succ.items():
                            eq = _output_is_cached(succ_cache, (mode, ei, u), T, out, ks, y)
                            known.append(eq)
                            key = (mode, ei, u, j, b2)       # shared by every observer state reaching b2
                            far = far_cache.get(key)
                            if far is None:
                                far = far_cache[key] = _far_from(T, w, xp, rb, [point(s_) for s_ in sorted(obs.beliefs[b2])
                                                                                if grid.state_of(s_)[0] == e.target])
                            cases.append(and_(eq, *far))
                        return and_(*w_in, _failure(cases, known))

                    def replay(item, b=b, j=j, mode=mode, xs=xs, u=u):
                        ei, e = item
                        nw = len(e_w(plant.maps[e.map]))
                        xiv = [q.value(q.real_named(f"xi{i}")) for i in range(n)]
                        epsv = q.value(q.real_named("eps"))
                        wv = [q.value(q.real_named(f"w{ei}_{p}")) for p in range(nw)] if nw else None
                        return _replay_thm2(obs, b, j, mode, e, xs, xiv, epsv, tuple(u), wv, band)

                    q.push()
                    q.add_smtlib(T0.decls, T0.asserts)
                    # every edge of the mode in one query (measured faster than one per edge)
                    nq, cex = _solve_edges(ctx, q, T0, list(enumerate(plant.edges_from(mode))), build, replay,
                                           lambda its, b=b, j=j, mode=mode: f"thm2.observer:b{b}:j{j}:{mode}:" +
                                           "+".join(f"e{ei}" for ei, _ in its), scripts, unknown)
                    queries += nq
                    q.pop()
                    if cex:
                        return queries, unknown, cex, scripts
    return queries, unknown, cex, scripts


def _replay_thm2(obs, b, j, mode, e, xs, xi, eps, u, w, band):
    rm, plant, grid = obs.rm, obs.rm.plant, obs.grid
    rel = rm.rel
    if eps < rel.kappa or (band and eps > obs.eps_star):
        return None
    near = [s for s in xs if rm.within(xi, grid.lattice.point(grid.state_of(s)[1]), rm.radius(eps))]
    if not near:
        return None
    amap = plant.maps[e.map]
    xp = amap.apply(xi, u, w)
    y = plant_output(plant, e.target, xp)
    succ = obs.successors(b, j)
    bound = rel.kappa + rel.beta * eps + rel.lam * rm.d(u, grid.inputs[j])
    if y in succ:
        cands = [s for s in sorted(obs.beliefs[succ[y]]) if grid.state_of(s)[0] == e.target]
        if any(rm.within(xp, grid.lattice.point(grid.state_of(s)[1]), rm.radius(bound)) for s in cands):
            return None
        what = f"no candidate of the observer's successor for y' = {_pt(y)} lies within {fmt(rm.radius(bound))}"
    else:
        what = f"the observer has no successor for the measurement y' = {_pt(y)}"
    return Counterexample({"observer_state": b, "observer_candidates": obs.describe(b), "o_input": [str(x) for x in grid.inputs[j]],
                           "plant_state": [str(x) for x in xi], "mode": mode, "plant_input": [str(x) for x in u],
                           "epsilon": str(eps), "edge": f"{e.source}→{e.target}", "plant_successor": [str(x) for x in xp],
                           "measurement": [str(x) for x in y]},
                          f"observer state {b}: plant state {_pt(xi)} (mode {mode}, ε = {fmt(eps)}) moves along "
                          f"{e.source}→{e.target} to {_pt(xp)} and {what}", replayed=True)


# ===================================================================== Thm. 4
def thm4_closed_loop(ctx, K, *, band=True, executor=None) -> Result:
    """Thm. 4: bar-R_C(ε) (eq. def_bf_RCbar(epsilon)) is a (κ+κ', max{β,β'}, max{λ,λ'})-acASR
    from bar-S_C to (S, Y, H), on the reachable controller:

    ∀q ∀ε1 ∈ [κ, ε1*] ∀ε2 ∈ [κ', ε2*] ∀x with (x̂, x) ∈ R_X(ε1), (x, x̌) ∈ Ř_X(ε2) for some
    x̂ ∈ bold-x̂, x̌ ∈ x̃, for the controller's input and the matched u, ∀x' ∈ r(x, u):
    the successor q' = δ(q, H(x')) exists and ∃ε1' ∈ [κ, ε1*] ∃ε2' ∈ [κ', ε2*] with
    ε1' + ε2' ≤ κ+κ' + max β (ε1+ε2) + max λ d̄, x̂' ∈ bold-x̂', x̌' ∈ x̃': (x̂', x') ∈ R_X(ε1'),
    (x', x̌') ∈ Ř_X(ε2').  (Without ``band``: ε1 ≥ κ, ε2 ≥ κ' unbounded and no upper limits
    on ε1', ε2'.)  The successors staying in the band makes the certificate inductive."""
    from ..pipeline.executor import SerialExecutor, chunks
    if "2" in (K.c.rel.norm, K.o.rel.norm):
        return Result("thm4.closed-loop", "Thm. 4 (eq. def_bf_RCbar(epsilon))", "", UNKNOWN, 0, 0, "symbolic", "",
                      reason="thm4 is encoded for the ∞ and 1 norms; a 2-norm relation is not supported here")
    init_cex = _thm4_init(K)
    if init_cex is not None:
        return Result("thm4.closed-loop", "Thm. 4 (eq. def_bf_RCbar(epsilon))", "", VIOLATED, 0, 0, "exact",
                      "initial condition (Def. 3, cond. 1)", init_cex)
    ex = executor or SerialExecutor()
    with Timer() as tm:
        parts = ex.run(_thm4_states, chunks(len(K.states), ex.jobs), {"thm4": (ctx, K, band)})
    return _merged("thm4.closed-loop", "Thm. 4 (eq. def_bf_RCbar(epsilon))", parts, tm.seconds,
                   "SMT per (controller state, mode, edge)" + (", ε1, ε2 in the band" if band else ", every ε ≥ κ+κ'"))


def _thm4_states(qids):
    ctx, K, band = shared("thm4")
    if K.c.rel.norm == "inf" and K.o.rel.norm == "inf":
        return _thm4_states_text(ctx, K, band, qids)
    c, o = K.c, K.o
    plant = c.plant
    cr, orl = c.rel, o.rel
    bmax, lmax = max(cr.beta, orl.beta), max(cr.lam, orl.lam)
    dbar = ctx.design.controller.dbar
    queries, unknown, cex = 0, [], None
    q = None
    if True:
        for qid in qids:
            cands, b = K.states[qid]
            v = K.choice.get(qid)
            if v is None or not cands:
                continue          # reported by ctrl.nonblocking
            j, u, jo = K.matched_inputs(v, cands)
            dterm = lmax * dbar(c.grid.inputs[j], o.grid.inputs[jo])
            obs_c = sorted(K.observer.beliefs[b])
            for mode in plant.modes:
                xh = [K.sc.states[i] for i in sorted(cands) if c.grid.state_of(K.sc.states[i])[0] == mode]
                xc = [s for s in obs_c if o.grid.state_of(s)[0] == mode]
                if not xh or not xc:
                    continue
                if q is None:
                    q = smt.Query("thm4.closed-loop", timeout_ms=ctx.options.timeout_ms)
                q.push()
                xi = [q.real(f"xi{i}") for i in range(plant.n)]
                e1, e2 = q.real("eps1"), q.real("eps2")
                q.add(e1 >= q.const(cr.kappa), e2 >= q.const(orl.kappa))
                if band:
                    q.add(e1 <= q.const(K.eps1), e2 <= q.const(K.eps2))
                pt = lambda g, s: [q.const(x) for x in g.lattice.point(g.state_of(s)[1])]
                q.add(q.Or(*[c.smt_within(q, pt(c.grid, s), xi, q.const(cr.scale) * e1 + q.const(cr.offset)) for s in xh]))
                q.add(q.Or(*[o.smt_within(q, xi, pt(o.grid, s), q.const(orl.scale) * e2 + q.const(orl.offset)) for s in xc]))
                for ei, e in enumerate(plant.edges_from(mode)):
                    queries += 1
                    q.name = f"thm4.closed-loop:q{qid}:{mode}:e{ei}"
                    q.push()
                    xp, ws = sym_plant_succ(q, plant, plant.maps[e.map], xi, list(u), "p")
                    B = q.const(cr.kappa + orl.kappa + dterm) + q.const(bmax) * (e1 + e2)
                    ks, const = sym_output(q, plant, e.target, xp, "y")
                    cases, known = [], []
                    for y, q2 in K.trans[qid].items():
                        eq = output_equals(q, plant, e.target, ks, const, y)
                        known.append(eq)
                        c2, b2 = K.states[q2]
                        h2 = [K.sc.states[i] for i in sorted(c2) if c.grid.state_of(K.sc.states[i])[0] == e.target]
                        o2 = [s for s in sorted(K.observer.beliefs[b2]) if o.grid.state_of(s)[0] == e.target]
                        # bad ⟺ min_{x̂'} f(x̂') + min_{x̌'} g(x̌') > B with f = max(κ, d1) (∞ beyond
                        # the band), g likewise: the pair minimum separates, so with fresh reals
                        # M1 ≤ f(x̂') ∀x̂' and M2 ≤ g(x̌') ∀x̌', bad ⟺ ∃M1, M2: M1 + M2 > B
                        # (linear size instead of one disjunction per pair).
                        M1, M2 = q.real(f"M1_{len(cases)}"), q.real(f"M2_{len(cases)}")
                        bad = [M1 + M2 > B]
                        for sh in h2:
                            bad.append(_lower_bound(q, c, cr, M1, pt(c.grid, sh), xp, K.eps1 if band else None))
                        for so in o2:
                            bad.append(_lower_bound(q, o, orl, M2, xp, pt(o.grid, so), K.eps2 if band else None))
                        cases.append(q.And(eq, *bad))
                    cases.append(q.And(*[q.Not(k) for k in known]))
                    q.add(q.Or(*cases))
                    r = q.check()
                    if r == smt.UNKNOWN:
                        unknown.append(f"{q.name}: {q.reason}")
                    elif r == smt.SAT:
                        vals = dict(xi=q.values(xi), e1=q.value(e1), e2=q.value(e2), w=q.values(ws) if ws else None)
                        cex = _replay_thm4(K, qid, mode, e, xh, xc, u, dterm, band, **vals)
                        if cex is None:
                            raise InternalError(f"thm4.closed-loop: model of {q.name} does not replay")
                    q.pop()
                    if cex:
                        break
                q.pop()
                if cex:
                    break
            if cex:
                break
    return queries, unknown, cex, []


def _output_is_cached(cache, key, T, out, ks, y) -> str:
    """:func:`_text_output_is` for the successor terms of ``key`` (mode, edge, input),
    built once per measurement y."""
    k = (*key, "y", y)
    if k not in cache:
        cache[k] = _text_output_is(T, out, ks, y)
    return cache[k]


def _failure(cases, known) -> str:
    """One edge's failure: one of ``cases`` (a measurement and its bad condition), or a
    measurement none of ``known`` is."""
    from ..smt.text import and_, not_, or_
    return or_(*cases, and_(*[not_(k_) for k_ in known]))


def _solve_edges(ctx, q, T0, items, build, replay, name, scripts, unknown):
    """Decide the failure along any of ``items`` (plant edges) in one query, on top of T0
    (already asserted).  ``build(T, item)`` writes an item's failure formula into T with
    variables of its own apart from T0's, so ∃ distributes over the disjunction and the
    query is satisfiable iff some item's is (docs/semantics.md §5.2).  *unsat* decides every
    item.  A model is replayed item by item (``replay(item)`` → counterexample or None);
    one of them must replay.  *unknown* is retried item by item, so that the undecided
    ones are named.  Returns (queries, counterexample)."""
    from ..smt.text import Text, or_
    T = Text()
    T.decls.update(T0.decls)
    T.add(or_(*[build(T, it) for it in items]))
    q.name = name(items)
    q.push()
    q.add_smtlib(T.decls, T.asserts)
    if ctx.options.keep_smt2:
        scripts.append(_script(q.name, T0, T))
    r = q.check()
    cex = None
    if r == smt.SAT:
        cex = next((c_ for c_ in map(replay, items) if c_ is not None), None)
        if cex is None:
            raise InternalError(f"{q.name}: the solver's model does not replay")
    reason = q.reason
    q.pop()
    if r != smt.UNKNOWN:
        return 1, cex
    if len(items) == 1:
        unknown.append(f"{q.name}: {reason}")
        return 1, None
    total = 1
    for it in items:
        n_, cex = _solve_edges(ctx, q, T0, [it], build, replay, name, scripts, unknown)
        total += n_
        if cex:
            break
    return total, cex


def _script(name, T0, T) -> str:
    """One query of a text path as a stand-alone SMT-LIB2 script."""
    decls = {**T0.decls, **T.decls}
    lines = [f"; relcheck query {name}", "; expected status: unsat", "(set-info :status unsat)"]
    lines += [f"(declare-const {v} {srt})" for v, srt in decls.items()]
    lines += [f"(assert {a})" for a in T0.asserts + T.asserts]
    lines.append("(check-sat)")
    return "\n".join(lines)


def _thm4_init(K):
    """Def. 3, cond. 1 for bar-R_C: every plant initial state x0 is related at level κ+κ'
    (ε1 = κ, ε2 = κ') to the initial controller state of its measurement y0 — exact:
    finite for initial points, one small query per (box, measurement) for boxes."""
    from .replay import plant_output
    c, o, plant = K.c, K.o, K.c.plant

    def related(s0_mode, x0):
        """None when x0 is related to the initial state of H(x0); else the reason."""
        y0 = plant_output(plant, s0_mode, x0)
        qid = K.initial_by_y.get(y0)
        if qid is None:
            return f"the controller has no initial state for the measurement y0 = {_pt(y0)}"
        cands, b = K.states[qid]
        near_c = any(c.grid.state_of(K.sc.states[i])[0] == s0_mode and
                     c.within(c.grid.lattice.point(c.grid.state_of(K.sc.states[i])[1]), x0, c.radius(c.rel.kappa))
                     for i in cands)
        near_o = any(o.grid.state_of(x)[0] == s0_mode and
                     o.within(x0, o.grid.lattice.point(o.grid.state_of(x)[1]), o.radius(o.rel.kappa))
                     for x in K.observer.beliefs[b])
        return None if near_c and near_o else f"it is related to no initial controller state at level κ+κ' (y0 = {_pt(y0)})"

    def cex(s0, x0, why):
        return Counterexample({"plant_initial": [str(x) for x in x0], "mode": s0.mode},
                              f"the plant initial state {_pt(x0)} (mode {s0.mode}): {why}", replayed=True)

    for s0 in plant.initial:
        if s0.point is not None:
            why = related(s0.mode, tuple(s0.point))
            if why:
                return cex(s0, s0.point, why)
            continue
        x0 = _box_initial_escape(K, s0)
        if x0 is not None:
            why = related(s0.mode, x0)
            if why is None or not s0.box.contains(x0):
                raise InternalError(f"thm4.closed-loop: initial-condition model {_pt(x0)} does not replay")
            return cex(s0, x0, why)
    return None


def _box_initial_escape(K, s0):
    """∃x0 ∈ box: H(x0) = y0 and x0 is not related to the initial state of y0 (for each
    known y0), or H(x0) is no known y0.  A model (exact rationals), or None."""
    c, o, plant, q = K.c, K.o, K.c.plant, K.q
    xs = [q.real(f"ini_x{i}") for i in range(plant.n)]
    box = [q.And(x >= q.const(lo), x <= q.const(hi)) for x, lo, hi in zip(xs, s0.box.lo, s0.box.hi)]
    cst = lambda pt: [q.const(v) for v in pt]
    # H(x0) as integer levels k_r = round((C x0)_r / step), constrained once, so that "H(x0) ≠ y0"
    # is a plain disequality of levels (a fresh level per formula would make ¬(H = y0) trivial)
    out = plant.outputs[s0.mode]
    levels = []
    if out.kind == "quantized":
        for r_, row in enumerate(out.C):
            kv = q.int(f"ini_y{r_}")
            box.append(smt_round(q, kv, q.lin([cc / out.step for cc in row], xs), out.ties))
            levels.append(kv)

    def output_is(y):
        if out.kind == "constant":
            return q.true() if tuple(out.value) == tuple(y) else q.false()
        ks = [Fraction(v) / out.step for v in y]
        if any(k.denominator != 1 for k in ks):
            return q.false()
        return q.And(*[kv == int(k) for kv, k in zip(levels, ks)])
    known, cases = [], []
    for y0, qid in sorted(K.initial_by_y.items()):
        cands, b = K.states[qid]
        eq = output_is(y0)
        known.append(eq)
        far_c = [c.smt_beyond(q, cst(c.grid.lattice.point(c.grid.state_of(K.sc.states[i])[1])), xs,
                              q.const(c.radius(c.rel.kappa)))
                 for i in cands if c.grid.state_of(K.sc.states[i])[0] == s0.mode]
        far_o = [o.smt_beyond(q, xs, cst(o.grid.lattice.point(o.grid.state_of(x)[1])), q.const(o.radius(o.rel.kappa)))
                 for x in K.observer.beliefs[b] if o.grid.state_of(x)[0] == s0.mode]
        cases.append(q.And(eq, q.Or(q.And(*far_c), q.And(*far_o))))
    cases.append(q.And(*[q.Not(k) for k in known]))
    for case in cases:
        q.solver.push()
        try:
            q.add(*box, case)
            r = q.check()
            if r == smt.UNKNOWN:
                raise LimitExceeded(f"thm4.closed-loop: initial-condition query undecided: {q.reason}")
            if r == smt.SAT:
                return tuple(q.values(xs))
        finally:
            q.solver.pop()
    return None


def _text_plant_succ(T, amap, xi, u, tag=""):
    """x' = A ξ + B u + c + E w as text terms, with w ∈ W declared (``w{tag}_p``) and
    bounded in T."""
    from ..smt.text import Lin
    ws = []
    if amap.E is not None:
        ws = [T.real(f"w{tag}_{p}") for p in range(len(amap.E[0]))]
        for p, wv in enumerate(ws):
            T.add(T.cmp(wv, ">=", amap.W.lo[p]), T.cmp(wv, "<=", amap.W.hi[p]))
    xp = []
    for i in range(len(amap.A)):
        t = Lin.const(amap.c[i] + sum((amap.B[i][p] * u[p] for p in range(len(u))), Fraction(0)))
        for jj, a in enumerate(amap.A[i]):
            if a:
                t = t + xi[jj] * a
        for p, wv in enumerate(ws):
            if amap.E[i][p]:
                t = t + wv * amap.E[i][p]
        xp.append(t)
    return xp, ws


def e_w(amap) -> list:
    """The disturbance coordinates of a map (none without E)."""
    return [] if amap.E is None else list(range(len(amap.E[0])))


def _in_mode(g, sids, mode) -> tuple:
    """The states of ``sids`` (ids of grid ``g``) in channel mode ``mode``."""
    return tuple(x for x in sids if g.state_of(x)[0] == mode)


def _succ_text(cache, key, T, amap, xi, u, out, tag=""):
    """:func:`_text_plant_succ` and :func:`_text_output` into T, built once per ``key``
    (mode, edge, plant input): the successor's terms do not depend on the state.  Returns
    (x' terms, w variables, output terms, the constraints w ∈ W): the caller puts the
    last inside the edge's own formula, so that a merged query stays a plain disjunction
    of the edges' queries (:func:`_solve_edges`)."""
    from ..smt.text import Text
    got = cache.get(key)
    if got is None:
        T1 = Text()
        xp, ws = _text_plant_succ(T1, amap, xi, u, tag)
        ks = _text_output(T1, out, xp)
        got = cache[key] = (xp, ws, ks, dict(T1.decls), set(T1.ints), list(T1.asserts))
    xp, ws, ks, decls, ints, asserts = got
    T.decls.update(decls)
    T.ints |= ints
    return xp, ws, ks, asserts


def _text_output(T, out, xp) -> list:
    """The terms t_r = (C x')_r / step of a quantized output (H(x') = step · round(t)),
    as linear terms; no variables are added, so the queries stay in linear real arithmetic."""
    from ..smt.text import Lin
    ts = []
    if out.kind == "quantized":
        for row in out.C:
            term = Lin.const(0)
            for cc, xx in zip(row, xp):
                term = term + xx * (cc / out.step)
            ts.append(term)
    return ts


def _text_output_is(T, out, ts, y) -> str:
    """Formula H(x') = y over the terms of :func:`_text_output`: each t_r lies in the
    interval of reals that round to y_r / step (the tie rule's strictness,
    :func:`relcheck.smt.lp.level_interval`).  These intervals partition ℝ, so the negation of
    the known levels is exactly "some other measurement"."""
    from ..smt.lp import level_interval
    from ..smt.text import and_
    if out.kind == "constant":
        return "true" if tuple(out.value) == tuple(y) else "false"
    eqs = []
    for term, yv in zip(ts, y):
        tt = Fraction(yv) / out.step
        if tt.denominator != 1:
            return "false"
        lo, lo_s, hi, hi_s = level_interval(int(tt), out.ties)
        eqs += [T.cmp(term, ">" if lo_s else ">=", lo), T.cmp(term, "<" if hi_s else "<=", hi)]
    return and_(*eqs)


def _inf_within(T, w, a, b, r):
    """``‖W(a − b)‖∞ ≤ r`` as text (a, b: lists of Lin or numbers; r: Lin)."""
    from ..smt.text import and_
    out = []
    for wi, x, y in zip(w, a, b):
        dv = (x - y) * wi if hasattr(x, "c") else (Lin_const(x) - y) * wi
        out += [T.cmp(dv, "<=", r), T.cmp(dv * -1, "<=", r)]
    return and_(*out)


def Lin_const(x):
    from ..smt.text import Lin
    return Lin.const(x)


def _far_from(T, w, xp, rb, pts) -> list[str]:
    """``‖W(x' − p)‖∞ > rb`` for each point p, rendered from precomputed parts: with
    x'_i = lin_i + k_i and rb = rl + rk, the atoms are W_i lin_i − rl > W_i(p_i − k_i) + rk
    and −W_i lin_i − rl > −W_i(p_i − k_i) + rk."""
    from ..smt.text import Lin, num, or_
    rl, rk = Lin(dict(rb.c)), rb.k
    pos = [(Lin(dict(x.c)) * wi - rl).render(T.ints) for x, wi in zip(xp, w)]
    neg = [(Lin(dict(x.c)) * -wi - rl).render(T.ints) for x, wi in zip(xp, w)]
    out = []
    for p in pts:
        atoms = []
        for i, wi in enumerate(w):
            dc = wi * (p[i] - xp[i].k)
            atoms.append(f"(> {pos[i]} {num(dc + rk)})")
            atoms.append(f"(> {neg[i]} {num(-dc + rk)})")
        out.append(or_(*atoms))
    return out


def _inf_beyond(T, w, a, b, r):
    from ..smt.text import or_
    out = []
    for wi, x, y in zip(w, a, b):
        dv = (x - y) * wi if hasattr(x, "c") else (Lin_const(x) - y) * wi
        out += [T.cmp(dv, ">", r), T.cmp(dv * -1, ">", r)]
    return or_(*out)


def _thm4_states_text(ctx, K, band, qids):
    """thm4 per (state, mode, edge) with the formulas built as SMT-LIB2 text (∞-norm)."""
    from ..smt.text import Lin, Text, and_, or_
    c, o = K.c, K.o
    plant = c.plant
    cr, orl = c.rel, o.rel
    bmax, lmax = max(cr.beta, orl.beta), max(cr.lam, orl.lam)
    dbar = ctx.design.controller.dbar
    wc, wo = c.weights, o.weights
    queries, unknown, cex = 0, [], None
    scripts = []
    q = smt.Query("thm4.closed-loop", timeout_ms=ctx.options.timeout_ms, logic="QF_LRA")   # reals only
    n = plant.n

    lb_cache: dict = {}
    succ_cache: dict = {}
    decided: set = set()
    balls: dict = {}

    def ball(role, sid, make):
        """The ball of one candidate as text, shared by every controller state holding it."""
        if (role, sid) not in balls:
            balls[(role, sid)] = make()
        return balls[(role, sid)]

    points: dict = {}

    def point(g, sid):
        p = points.get((id(g), sid))
        if p is None:
            p = points[(id(g), sid)] = list(g.lattice.point(g.state_of(sid)[1]))
        return p

    def lower_bounds(T, rel, wts, M, pts, xp, eps_max):
        """``M ≤ max(κ, e(p))`` (or e(p) beyond the band) for each lattice point p, where
        e(p) is the level of ‖W(p − x')‖ (= ‖W(x' − p)‖ in the ∞-norm) — rendered
        straight to text from precomputed parts (the ∞-norm is symmetric, so only the
        atoms' constants depend on p)."""
        from ..smt.text import num
        sc, off = rel.scale, rel.offset
        # x'_i = lin_i + k_i; W_i(p_i − x'_i) = W_i p_i − W_i k_i − W_i lin_i
        lin = [Lin(dict(x.c)) * wi for x, wi in zip(xp, wts)]
        kk = [x.k * wi for x, wi in zip(xp, wts)]
        ms = (M * sc)
        plus = [(ms + l_).render(T.ints) for l_ in lin]          # sc·M + W_i lin_i
        minus = [(ms - l_).render(T.ints) for l_ in lin]         # sc·M − W_i lin_i
        bare = [l_.render(T.ints) for l_ in lin]
        kappa_atom = T.cmp(M, "<=", rel.kappa)
        r = rel.scale * eps_max + rel.offset if eps_max is not None else None
        out = []
        for p in pts:
            atoms = [kappa_atom]
            for i, wi in enumerate(wts):
                dc = wi * p[i] - kk[i]                     # dv = dc − W_i lin_i
                # ρ(M) ≤ dv  ⟺ sc·M + W_i lin_i ≤ dc − off ;  ρ(M) ≤ −dv ⟺ sc·M − W_i lin_i ≤ −dc − off
                atoms.append(f"(<= {plus[i]} {num(dc - off)})")
                atoms.append(f"(<= {minus[i]} {num(-dc - off)})")
                if r is not None:   # |dv| > r: W_i lin_i < dc − r  or  W_i lin_i > dc + r
                    atoms.append(f"(< {bare[i]} {num(dc - r)})")
                    atoms.append(f"(> {bare[i]} {num(dc + r)})")
            out.append(or_(*atoms))
        return out

    for qid in qids:
        cands, b = K.states[qid]
        v = K.choice.get(qid)
        if v is None or not cands:
            continue
        j, u, jo = K.matched_inputs(v, cands)
        dterm = lmax * dbar(c.grid.inputs[j], o.grid.inputs[jo])
        obs_c = sorted(K.observer.beliefs[b])
        for mode in plant.modes:
            xh = [K.sc.states[i] for i in sorted(cands) if c.grid.state_of(K.sc.states[i])[0] == mode]
            xc = [s_ for s_ in obs_c if o.grid.state_of(s_)[0] == mode]
            if not xh or not xc:
                continue
            T0 = Text()
            xi = [T0.real(f"xi{i}") for i in range(n)]
            e1, e2 = T0.real("eps1"), T0.real("eps2")
            T0.add(T0.cmp(e1, ">=", cr.kappa), T0.cmp(e2, ">=", orl.kappa))
            if band:
                T0.add(T0.cmp(e1, "<=", K.eps1), T0.cmp(e2, "<=", K.eps2))
            T0.add(or_(*[ball("c", sh, lambda: _inf_within(T0, wc, point(c.grid, sh), xi, e1 * cr.scale + cr.offset))
                         for sh in xh]))
            T0.add(or_(*[ball("o", so, lambda: _inf_within(T0, wo, xi, point(o.grid, so), e2 * orl.scale + orl.offset))
                         for so in xc]))
            edges = plant.edges_from(mode)
            todo = []
            for ei, e in enumerate(edges):
                # controller states that agree on this mode's candidates, the input and the
                # successors along e pose the same query: decide it once
                key = (mode, ei, u, j, jo, tuple(xh), tuple(xc),
                       tuple((y, _in_mode(c.grid, [K.sc.states[i] for i in sorted(K.states[q2][0])], e.target),
                              _in_mode(o.grid, sorted(K.observer.beliefs[K.states[q2][1]]), e.target))
                             for y, q2 in K.trans[qid].items()))
                if key not in decided:
                    decided.add(key)
                    todo.append((ei, e))
            if not todo:
                continue
            # in the band, ξ lies in the box of both candidate sets' balls at their largest radius
            # (relcheck.obligations.bounds); no ξ at all decides every edge
            box = bounds.meet(bounds.ball_hull([point(c.grid, x_) for x_ in xh], c, cr.kappa, K.eps1),
                              bounds.ball_hull([point(o.grid, x_) for x_ in xc], o, orl.kappa, K.eps2)) if band else None
            if band and box is None:
                continue
            if box is not None:
                T0.add(*bounds.box_text(T0, xi, box))     # stated: it helps bound propagation

            def build(T, item, qid=qid, mode=mode, u=u, dterm=dterm):
                """The failure along edge ``ei``: H(x') = y with no pair of the successor's
                candidates near x', or a measurement the controller has no successor for."""
                ei, e = item
                out = plant.outputs[e.target]
                xp, ws, ks, w_in = _succ_text(succ_cache, (mode, ei, u), T, plant.maps[e.map], xi, u, out, tag=ei)
                B = (e1 + e2) * bmax + (cr.kappa + orl.kappa + dterm)
                cases, known = [], []
                for ci, (y, q2) in enumerate(K.trans[qid].items()):
                    eq = _output_is_cached(succ_cache, (mode, ei, u), T, out, ks, y)
                    known.append(eq)
                    c2, b2 = K.states[q2]
                    h2 = [K.sc.states[i] for i in sorted(c2) if c.grid.state_of(K.sc.states[i])[0] == e.target]
                    o2 = [s_ for s_ in sorted(K.observer.beliefs[b2]) if o.grid.state_of(s_)[0] == e.target]
                    M1, M2 = T.real(f"M1_{ei}_{ci}"), T.real(f"M2_{ei}_{ci}")
                    skey = ("sum", ei, ci, dterm)
                    if skey not in lb_cache:
                        lb_cache[skey] = T.cmp(M1 + M2, ">", B)
                    bad = [lb_cache[skey]]
                    # the atoms depend on the state only through (edge, input, successor
                    # points): many controller states share them
                    for role, rel, wts, M, g, pts, em in (("c", cr, wc, M1, c.grid, h2, K.eps1),
                                                          ("o", orl, wo, M2, o.grid, o2, K.eps2)):
                        lkey = (role, ei, mode, u, tuple(pts), ci)
                        got = lb_cache.get(lkey)
                        if got is None:
                            got = lb_cache[lkey] = lower_bounds(T, rel, wts, M, [point(g, x_) for x_ in pts], xp,
                                                                em if band else None)
                        bad += got
                    cases.append(and_(eq, *bad))
                return and_(*w_in, _failure(cases, known))

            def replay(item, qid=qid, mode=mode, xh=xh, xc=xc, u=u, dterm=dterm):
                ei, e = item
                nw = len(e_w(plant.maps[e.map]))
                vals = dict(xi=[q.value(q.real_named(f"xi{i}")) for i in range(n)],
                            e1=q.value(q.real_named("eps1")), e2=q.value(q.real_named("eps2")),
                            w=[q.value(q.real_named(f"w{ei}_{p}")) for p in range(nw)] if nw else None)
                return _replay_thm4(K, qid, mode, e, xh, xc, u, dterm, band, **vals)

            q.push()
            q.add_smtlib(T0.decls, T0.asserts)
            for group in [[t] for t in todo]:      # one query per edge (measured faster than merged)
                nq, cex = _solve_edges(ctx, q, T0, group, build, replay,
                                       lambda its, qid=qid, mode=mode: f"thm4.closed-loop:q{qid}:{mode}:" +
                                       "+".join(f"e{ei}" for ei, _ in its), scripts, unknown)
                queries += nq
                if cex:
                    break
            q.pop()
            if cex:
                break
        if cex:
            break
    return queries, unknown, cex, scripts


def _lower_bound(q, rm, rel, M, a, b, eps_max):
    """``M ≤ f`` where f = max(κ, e) with e the ε-level of ‖W(a − b)‖, and f = ∞ when
    e > eps_max (outside the band): ``e > eps_max ∨ M ≤ κ ∨ ρ(M) ≤ ‖W(a − b)‖``."""
    rho_m = q.const(rel.scale) * M + q.const(rel.offset)
    w = rm.weights
    diffs = [q.const(wi) * (q.to_real(x) - q.to_real(y)) for wi, x, y in zip(w, a, b)]
    if rel.norm == "inf":
        reach = [q.Or(rho_m <= dv, rho_m <= -dv) for dv in diffs]
    else:
        tot = q.abs(diffs[0])
        for dv in diffs[1:]:
            tot = tot + q.abs(dv)
        reach = [rho_m <= tot]
    out = [M <= q.const(rel.kappa), *reach]
    if eps_max is not None:
        out.append(rm.smt_beyond(q, a, b, q.const(rm.radius(eps_max))))
    return q.Or(*out)


def _dist_term(q, rm, a, b, rel):
    """‖W(a − b)‖ as a term (∞ or 1 norm), divided by the radius scale and offset removed
    so that it compares with ε directly."""
    w = rm.weights
    diffs = [q.const(wi) * (q.to_real(x) - q.to_real(y)) for wi, x, y in zip(w, a, b)]
    absd = [q.abs(t) for t in diffs]
    tot = absd[0]
    for t in absd[1:]:
        tot = tot + t if rel.norm == "1" else q.If(t > tot, t, tot)
    return (tot - q.const(rel.offset)) * q.const(1 / rel.scale)


def _replay_thm4(K, qid, mode, e, xh, xc, u, dterm, band, xi, e1, e2, w):
    c, o, plant = K.c, K.o, K.c.plant
    cr, orl = c.rel, o.rel
    if e1 < cr.kappa or e2 < orl.kappa or (band and (e1 > K.eps1 or e2 > K.eps2)):
        return None
    if not any(c.within(c.grid.lattice.point(c.grid.state_of(s)[1]), xi, c.radius(e1)) for s in xh):
        return None
    if not any(o.within(xi, o.grid.lattice.point(o.grid.state_of(s)[1]), o.radius(e2)) for s in xc):
        return None
    xp = plant.maps[e.map].apply(xi, u, w)
    y = plant_output(plant, e.target, xp)
    B = cr.kappa + orl.kappa + dterm + max(cr.beta, orl.beta) * (e1 + e2)
    trans = K.trans[qid]
    if y in trans:
        c2, b2 = K.states[trans[y]]
        for i in c2:
            sh = K.sc.states[i]
            if c.grid.state_of(sh)[0] != e.target:
                continue
            d1 = (c.norm_value([a - bb for a, bb in zip(c.grid.lattice.point(c.grid.state_of(sh)[1]), xp)]) - cr.offset) / cr.scale
            for so in K.observer.beliefs[b2]:
                if o.grid.state_of(so)[0] != e.target:
                    continue
                d2 = (o.norm_value([a - bb for a, bb in zip(xp, o.grid.lattice.point(o.grid.state_of(so)[1]))]) - orl.offset) / orl.scale
                if max(cr.kappa, d1) + max(orl.kappa, d2) <= B and (not band or (d1 <= K.eps1 and d2 <= K.eps2)):
                    return None
        what = f"no pair of successor candidates relates x' within κ+κ'+max β·ε = {fmt(B)}"
    else:
        what = f"the controller has no successor for the measurement y' = {_pt(y)}"
    return Counterexample({"state": qid, "trace": K.trace(qid), "candidates": K.candidates_of(qid),
                           "observer_candidates": K.observer.describe(K.states[qid][1]),
                           "plant_state": [str(x) for x in xi], "mode": mode, "epsilon1": str(e1), "epsilon2": str(e2),
                           "plant_input": [str(x) for x in u], "edge": f"{e.source}→{e.target} ({e.map})",
                           "plant_successor": [str(x) for x in xp], "measurement": [str(x) for x in y], "bound": str(B)},
                          f"controller state {qid} (reached by {len(K.trace(qid))} steps): plant state {_pt(xi)} "
                          f"(ε1 = {fmt(e1)}, ε2 = {fmt(e2)}) moves along {e.source}→{e.target} to {_pt(xp)} and {what}",
                          replayed=True)
