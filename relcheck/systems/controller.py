"""The output-feedback controller bar-S_C = bold-S_C ×_{bold-R_C(ε)} S̃ (Defs. 6, 7, Thm. 4),
built reachable-only and output-determined (docs/semantics.md §1.7).

A controller state is ``(bold-x̂_C, x̃)``: the candidate set of Ŝ_C states (R̂_C is the
identity, so bold-x̂ = bold-x̂_C) and the observer state.  The controller applies an input
``û_C`` enabled for *every* candidate (the paper's key idea, Sec. 4); the plant receives
the matched u and the observer the matched ǔ.  On a measurement y' the observer moves to
``x̃' = r̃(x̃, ǔ, y')`` and the candidates to the successors ``x̂' ∈ r̂_C(x̂_C, û_C)`` that are
consistent, through bold-R(ε) (eq. def_bf_R(epsilon)), with some plant state: ∃ξ related
to a current candidate at ε1* = (κ + λ·d_max)/(1 − β) and to a current observer candidate
at ε2* = (κ' + λ'·ď_max)/(1 − β') (the band's tops, docs/semantics.md §1.8), whose
successor x' satisfies H(x') = y', (x̂', x') ∈ R_X(ε1*) and (x', x̌') ∈ Ř_X(ε2*) for some
x̌' ∈ x̃'.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction

from ..smt import query as smt
from ..model.errors import LimitExceeded
from .observer import Observer, band_top, max_d, smt_output_is
from ..encode.plant import successor
from .relations import RelationModel


@dataclass
class OFController:
    """The output-feedback controller bar-S_C (Def. 4 applied to bold-S_C and S̃, Thm. 4),
    built reachable-only: each state is (candidates bold-x̂_C, observer state x̃), with the
    input chosen by the belief game and one successor per measurement (docs/semantics.md
    §1.7, §4)."""

    c: RelationModel
    o: RelationModel
    sc: object                  # synthesis.ControllerAutomaton (Ŝ_C)
    observer: Observer
    eps1: Fraction
    eps2: Fraction
    cap: int
    states: list = field(default_factory=list)      # id -> (frozenset of Ŝ_C indices, observer id)
    index: dict = field(default_factory=dict)
    initial: list = field(default_factory=list)
    initial_by_y: dict = field(default_factory=dict)  # y0 -> initial id (the controller only sees y0)
    choice: dict = field(default_factory=dict)      # id -> Ŝ_C input index or None (blocking)
    trans: dict = field(default_factory=dict)       # id -> {y: id}
    parent: dict = field(default_factory=dict)      # id -> (id, input, y) of its first discovery
    queries: int = 0
    seconds: float = 0.0

    def __post_init__(self):
        self.q = smt.Scratch("controller-update", timeout_ms=60_000, expect=smt.SAT)
        sysc = self.sc.system()
        self._enabled = sysc.enabled_matrix()
        self._sysc = sysc
        self._by_sid = {s: i for i, s in enumerate(self.sc.states)}
        self._lp_cache: dict = {}
        self._lp_memo: dict = {}       # rows shared by the LPs of one (map, input, mode, measurement)
        self._balls: dict = {}

    @property
    def cgrid(self):
        """The c-abstraction Ŝ."""
        return self.c.grid

    def intern(self, key) -> int:
        """The id of the controller state ``key`` (a new id when first seen; more than the cap
        is a :class:`LimitExceeded`)."""
        if key not in self.index:
            if len(self.states) >= self.cap:
                raise LimitExceeded(f"controller state cap exceeded: more than {self.cap} reachable controller states "
                                    f"(controller.observer_cap = {self.cap})")
            self.index[key] = len(self.states)
            self.states.append(key)
        return self.index[key]

    def matched_inputs(self, v: int, cands):
        """(Ŝ input index, plant input u, o-input index) for controller input v: the u
        matched to û in every candidate's mode, and the ǔ matched to u in every mode
        (eqs. assum_R(epsilon), assum_Rcheck(epsilon) make them exist); None if none."""
        base = {self.sc.base_input(i, v) for i in cands}
        if len(base) != 1:
            return None
        j = base.pop()
        uhat = self.cgrid.inputs[j]
        plant = self.c.plant
        modes = sorted({self.cgrid.state_of(self.sc.states[i])[0] for i in cands}) or list(plant.modes)
        common = None
        for m in modes:
            us = set(map(tuple, self.c.candidates(m, uhat, plant.inputs.values if plant.inputs.kind == "finite" else None)))
            common = us if common is None else common & us
        if not common:
            return None
        u = min(common)
        ocommon = None
        for m in plant.modes:
            os_ = set(map(tuple, self.o.candidates(m, u, self.o.grid.inputs)))
            ocommon = os_ if ocommon is None else ocommon & os_
        if not ocommon:
            return None
        return j, u, self.o.grid.inputs.index(min(ocommon))

    def enabled_common(self, cands) -> list[int]:
        """∩_{x̂_C ∈ bold-x̂_C} Û_C(x̂_C), keeping the inputs with a matched plant and o-input."""
        ok = None
        for i in cands:
            en = set(map(int, self._enabled[i].nonzero()[0]))
            ok = en if ok is None else ok & en
        return [v for v in sorted(ok or ()) if self.matched_inputs(v, cands) is not None]

    def build(self):
        """Solve the belief safety game "never reach a blocking belief" on the fly
        (:class:`relcheck.systems.belief_game.BeliefGame`, docs/semantics.md §4.3), choose in
        each winning state the first input that stays winning, and keep the part reachable
        under these choices.  The explored game stays in :attr:`game` (:attr:`game_of` maps
        controller ids to game ids).  When an initial belief loses, the losing beliefs play
        their fastest-losing input, so that the blocking beliefs are reachable (and
        :attr:`game_won` is False)."""
        from .belief_game import BeliefGame
        t0 = time.perf_counter()
        plant = self.c.plant
        obs_init = self.observer.initial_beliefs()
        # the controller only sees y0: its initial candidates are the x̂_C0 related (at κ)
        # to some plant initial point with that measurement (output-determined, docs/semantics.md §1.7)
        from .observer import initial_related
        by_y: dict = {y0: set() for y0 in obs_init}
        for s in plant.initial:
            for y0, sids in initial_related(self.c, s, self.q).items():
                by_y.setdefault(y0, set()).update(i for i in self.sc.initial if self.sc.states[i] in sids)
        game = BeliefGame(self.expand_belief, lambda key: self.enabled_common(key[0]) if key[0] else [], self.cap)
        init = []
        for y0, cands in sorted(by_y.items()):
            if y0 not in obs_init:
                continue     # no o-abstract state for this first measurement: thm4's initial condition fails
            gid = game.intern((frozenset(cands), obs_init[y0]))
            game.init_by_y[y0] = gid
            if gid not in init:
                init.append(gid)
        self.game, self.game_init = game, init
        self.game_won = game.solve(init)
        self.losing_explored = sorted(game.losing)
        order, parent = game.reachable(init, play_losing=not self.game_won)
        choice = {g: game.choice(g, play_losing=not self.game_won) for g in order}
        # the reachable part under the choices, renumbered in BFS order
        new = {g: i for i, g in enumerate(order)}
        self.game_of = list(order)
        self.states = [game.keys[g] for g in order]
        self.index = {st: i for i, st in enumerate(self.states)}
        self.initial = [new[g] for g in init]
        self.initial_by_y = {y: new[g] for y, g in game.init_by_y.items()}
        self.choice = {new[g]: choice[g] for g in order}
        self.trans = {new[g]: ({y: new[t] for y, t in game.graph[g][choice[g]].items()} if choice[g] is not None else {})
                      for g in order}
        self.parent = {new[t]: (new[p], v, y) for t, (p, v, y) in parent.items()}
        self.graph_sizes = {"explored_states": len(game.options), "expanded_pairs": sum(map(len, game.graph.values())),
                            "losing_states": len(game.losing)}
        self.seconds = time.perf_counter() - t0
        return self

    def expand_belief(self, key, v) -> dict:
        """δ(q, v, y') for every measurement y' (§4.1, §4.2): ``{y': (candidates', observer id')}``;
        measurements that no plant state consistent with both components gives are left out."""
        cands, b = key
        j, u, jo = self.matched_inputs(v, cands)
        near = self._measurable(cands, v)
        succ = {}
        for y, b2 in self.observer.successors(b, jo).items():
            if y not in near:
                continue   # no successor candidate's ball measures y': _update would be empty
            c2 = self._update(cands, b, v, j, u, y, b2)
            if not c2:
                continue   # no plant state consistent with both components measures y'
            b2 = self._refine(cands, b, u, y, b2, c2)
            succ[y] = (frozenset(c2), b2)
        return succ

    def _measurable(self, cands, v) -> set:
        """The measurements y' that some x' in the ρ_c(ε1*)-ball of an Ŝ_C successor of a
        candidate can give (an over-approximation by the balls' bounding boxes,
        :func:`relcheck.systems.observer.output_range`).  :meth:`_update` keeps a successor
        only for an x' in that ball measuring y', so every other y' gives no candidate; the
        filter spares one exact test per candidate for each of them (an uninformative
        observer, whose ε2* is large, offers many)."""
        from .observer import output_range
        grid, plant = self.cgrid, self.c.plant
        axes = [self.c.radius(self.eps1) * e for e in self.c.norm.extent]
        out: set = set()
        for i in cands:
            for t in self._sysc.post(i, v):
                m2, k2 = grid.state_of(self.sc.states[int(t)])
                out.update(output_range(plant, m2, grid.lattice.point(k2), axes))
        return out

    def _update(self, cands, b, v, j, u, y, b2) -> set:
        plant, grid = self.c.plant, self.cgrid
        out = set()
        for i in sorted(cands):
            sid = self.sc.states[i]
            mode = grid.state_of(sid)[0]
            nexts = {self.sc.states[int(t)]: int(t) for t in self._sysc.post(i, v)}
            for e in plant.edges_from(mode, u):
                # every Ŝ_C successor in e's target mode (with several edges into one mode the
                # plant's successor along e may lie near another edge's abstract successor)
                for dst, t in nexts.items():
                    if t in out or grid.state_of(dst)[0] != e.target:
                        continue
                    if self._consistent(sid, e, dst, u, y, b, b2):
                        out.add(t)
        return out

    def _refine(self, cands, b, u, y, b2, c2) -> int:
        """The observer component of the composed state: the candidates of x̃' = r̃(x̃, ǔ, y')
        that some plant state consistent with *both* current components reaches within the
        bands of a successor candidate (Def. 4: the composition keeps only related pairs).
        Sound: the o-state the plant is related to always survives.  Def. 5 admits every
        such non-empty subset as a successor of S̃."""
        c, o, plant, q = self.c, self.o, self.c.plant, self.q
        grid, ogrid = self.cgrid, self.o.grid
        keep = set()
        for s2 in sorted(self.observer.beliefs[b2]):
            m2, k2 = ogrid.state_of(s2)
            tgt = [self.sc.states[i] for i in c2 if grid.state_of(self.sc.states[i])[0] == m2]
            if not tgt:
                continue
            ok = False
            for i in sorted(cands):
                sid = self.sc.states[i]
                mode, k = grid.state_of(sid)
                for e in plant.edges_from(mode, u):
                    if e.target != m2:
                        continue
                    now = [s for s in sorted(self.observer.beliefs[b]) if ogrid.state_of(s)[0] == mode]
                    if not now:
                        continue
                    if self._lp_ok():
                        res = self._consistent_lp(e, u, y, [[("c", sid)], [("o", s) for s in now]],
                                                  [[("o", s2)], [("c", t) for t in tgt]], m2)
                        if res is not None:
                            if res:
                                ok = True
                                break
                            continue
                    tag = f"r{self.queries}"
                    self.queries += 1
                    xi = [q.real(f"{tag}_xi{t}") for t in range(plant.n)]
                    succ = successor(q, plant.maps[e.map], xi, list(u), tag)
                    xp = succ.terms
                    cpt = lambda pt: [q.const(x) for x in pt]
                    r = q.feasible(*succ.bounds,
                        c.smt_within(q, cpt(grid.lattice.point(k)), xi, q.const(c.radius(self.eps1))),
                        q.Or(*[o.smt_within(q, xi, cpt(ogrid.lattice.point(ogrid.state_of(s)[1])), q.const(o.radius(self.eps2)))
                               for s in now]),
                        o.smt_within(q, xp, cpt(ogrid.lattice.point(k2)), q.const(o.radius(self.eps2))),
                        q.Or(*[c.smt_within(q, cpt(grid.lattice.point(grid.state_of(t)[1])), xp, q.const(c.radius(self.eps1)))
                               for t in tgt]),
                        smt_output_is(q, plant, m2, xp, y, tag))
                    if r == smt.UNKNOWN:
                        raise LimitExceeded(f"controller refinement query undecided: {q.reason}")
                    if r == smt.SAT:
                        ok = True
                        break
                if ok:
                    break
            if ok:
                keep.add(s2)
        if not keep:
            return b2      # nothing consistent: keep the observer's own successor (thm4 will tell)
        return self.observer.intern(frozenset(keep))

    def _lp_ok(self) -> bool:
        c, o = self.c.rel, self.o.rel
        return c.norm == "inf" and o.norm == "inf"

    def _ball(self, ref):
        """The ∞-norm ball of R_X at the band's top for ``("c", Ŝ id)`` or ``("o", Š id)``:
        ``(weights, centre, radius)``."""
        b = self._balls.get(ref)
        if b is None:
            rm, eps = (self.c, self.eps1) if ref[0] == "c" else (self.o, self.eps2)
            b = (rm.norm, rm.grid.lattice.point(rm.grid.state_of(ref[1])[1]), rm.radius(eps))
            self._balls[ref] = b
        return b

    def _consistent_lp(self, e, u, y, xi_ball_sets, xp_ball_sets, m2):
        """∃ choice of one ball per set (balls named by :meth:`_ball` references): the LP
        route (None: fall back to SMT)."""
        import itertools
        from .consistency import consistent_inf
        plant = self.c.plant
        cache = self._lp_cache
        for xb in itertools.product(*xi_ball_sets):
            for pb in itertools.product(*xp_ball_sets):
                key = (e.map, u, xb, pb, m2, y)     # the same LPs recur across controller states
                if key not in cache:
                    self.queries += 1
                    cache[key] = consistent_inf(plant, plant.maps[e.map], u, [self._ball(r) for r in xb],
                                                [self._ball(r) for r in pb], m2, y, memo=self._lp_memo)
                r = cache[key]
                if r is None:
                    return None
                if r:
                    return True
        return False

    def _consistent(self, sid, e, dst, u, y, b, b2) -> bool:
        c, o, plant, q = self.c, self.o, self.c.plant, self.q
        grid, ogrid = self.cgrid, self.o.grid
        mode, k = grid.state_of(sid)
        m2, k2 = grid.state_of(dst)
        if self._lp_ok():
            now = [("o", s) for s in sorted(self.observer.beliefs[b]) if ogrid.state_of(s)[0] == mode]
            nxt = [("o", s) for s in sorted(self.observer.beliefs[b2]) if ogrid.state_of(s)[0] == m2]
            res = self._consistent_lp(e, u, y, [[("c", sid)], now], [[("c", dst)], nxt], m2)
            if res is not None:
                return res
        tag = f"c{self.queries}"
        self.queries += 1
        xi = [q.real(f"{tag}_xi{i}") for i in range(plant.n)]
        succ = successor(q, plant.maps[e.map], xi, list(u), tag)
        xp = succ.terms
        c1 = lambda pt, terms, eps: c.smt_within(q, [q.const(x) for x in pt], terms, q.const(c.radius(eps)))
        o1 = lambda terms, pt, eps: o.smt_within(q, terms, [q.const(x) for x in pt], q.const(o.radius(eps)))
        now = [o1(xi, ogrid.lattice.point(ogrid.state_of(s)[1]), self.eps2) for s in sorted(self.observer.beliefs[b])
               if ogrid.state_of(s)[0] == mode]
        nxt = [o1(xp, ogrid.lattice.point(ogrid.state_of(s)[1]), self.eps2) for s in sorted(self.observer.beliefs[b2])
               if ogrid.state_of(s)[0] == m2]
        r = q.feasible(*succ.bounds, c1(grid.lattice.point(k), xi, self.eps1), q.Or(*now),
                       c1(grid.lattice.point(k2), xp, self.eps1), q.Or(*nxt), smt_output_is(q, plant, m2, xp, y, tag))
        if r == smt.UNKNOWN:
            raise LimitExceeded(f"controller update query undecided: {q.reason}")
        return r == smt.SAT

    # ------------------------------------------------------------------ reporting
    def trace(self, qid) -> list:
        """The inputs and measurements leading from an initial state to ``qid``."""
        steps = []
        while qid in self.parent:
            p, v, y = self.parent[qid]
            steps.append({"from": p, "input": [str(x) for x in self.sc.inputs[v]], "measurement": [str(x) for x in y], "to": qid})
            qid = p
        return list(reversed(steps))

    def candidates_of(self, qid) -> list:
        """The candidates of controller state ``qid`` for a report (mode, index, point)."""
        return [self.cgrid.describe_state(self.sc.states[i]) for i in sorted(self.states[qid][0])]

    def to_json(self) -> dict:
        """The final controller: states, initial, transitions on (input, measurement), the
        input chosen in each state (deterministic order)."""
        from ..model.numbers import to_json_number
        out = {"format": 1, "kind": "relcheck.output-feedback-controller",
               "eps_band": {"c": to_json_number(self.eps1), "o": to_json_number(self.eps2)},
               "inputs": [[to_json_number(x) for x in u] for u in self.sc.inputs],
               "initial": list(self.initial),
               "initial_by_measurement": [{"measurement": [to_json_number(x) for x in y], "state": q}
                                          for y, q in sorted(self.initial_by_y.items())],
               "states": []}
        for qid, (cands, b) in enumerate(self.states):
            v = self.choice.get(qid)
            out["states"].append({
                "id": qid,
                "candidates": [{"mode": d["mode"], "point": d["point"]} for d in self.candidates_of(qid)],
                "observer": b,
                "observer_candidates": [{"mode": d["mode"], "point": d["point"]} for d in self.observer.describe(b)],
                "input": None if v is None else v,
                "transitions": [{"measurement": [to_json_number(x) for x in y], "to": t}
                                for y, t in sorted(self.trans.get(qid, {}).items())],
            })
        return out


@dataclass
class ControllerTable:
    """The exported output-feedback controller, loaded back from its JSON: for each state
    the candidates, the observer's candidates, the chosen input and the transitions on
    measurements.  Exact: every number a Fraction."""

    inputs: list
    initial: list
    states: list          # dicts: candidates, observer_candidates, input, transitions {y tuple: id}
    eps_band: dict
    initial_by_y: dict = field(default_factory=dict)   # y0 tuple -> initial id

    @staticmethod
    def from_json(data, path: str = "controller") -> "ControllerTable":
        """The controller.json of :meth:`OFController.to_json`, validated with the core of
        :mod:`relcheck.io.validate` (a DesignError names the key path, e.g.
        ``controller.states[2].transitions[0].to: not a state id``).  Unknown keys are
        ignored, as a reader of relcheck's own files does (docs/report-schema.md)."""
        from ..io.validate import JSON, Table, index, vector
        t = Table(data, path, dialect=JSON)
        kind = t.get("kind", required=True)
        if kind != "relcheck.output-feedback-controller":
            raise t.err("kind", "not an output-feedback controller", value=kind)
        vec = lambda v, p: vector(v, p, None, None, JSON)      # noqa: E731
        inputs = [vec(u, f"{t.sub('inputs')}[{i}]") for i, u in enumerate(t.list("inputs", required=True))]
        n = len(t.list("states", required=True))

        def cands(st, key):
            return [(c.string("mode", required=True), vec(c.get("point", required=True), c.sub("point")))
                    for c in st.tables(key, required=True)]
        states = []
        for i, st in enumerate(t.tables("states", required=True)):
            if st.integer("id", required=True) != i:
                raise st.err("id", "states must be listed in id order", value=st.get("id"), expected=str(i))
            v = st.get("input")
            if v is not None:
                index(v, st.sub("input"), len(inputs), what="an input index")
            trans = {}
            for tr in st.tables("transitions", required=True):
                y = vec(tr.get("measurement", required=True), tr.sub("measurement"))
                trans[y] = index(tr.get("to", required=True), tr.sub("to"), n, what="a state id")
            states.append({"candidates": cands(st, "candidates"), "observer_candidates": cands(st, "observer_candidates"),
                           "observer": st.get("observer"), "input": v, "transitions": trans})
        initial = t.list("initial", required=True)
        if not all(isinstance(i, int) and not isinstance(i, bool) and 0 <= i < n for i in initial):
            raise t.err("initial", "not state ids", value=initial)
        band_t = t.table("eps_band", required=True)
        band = {k: band_t.number(k) for k in band_t.data}
        by_y = {}
        for e in t.tables("initial_by_measurement", []):
            y = vec(e.get("measurement", required=True), e.sub("measurement"))
            q = e.integer("state", required=True)
            if q not in initial:
                raise e.err("state", "not an initial state id", value=q)
            by_y[y] = q
        return ControllerTable(inputs, list(initial), states, band, by_y)

    def to_json(self) -> dict:
        """controller.json again (the form :meth:`from_json` reads)."""
        from ..model.numbers import to_json_number as j
        return {"format": 1, "kind": "relcheck.output-feedback-controller",
                "eps_band": {k: j(v) for k, v in self.eps_band.items()},
                "inputs": [[j(x) for x in u] for u in self.inputs], "initial": list(self.initial),
                "initial_by_measurement": [{"measurement": [j(x) for x in y], "state": q}
                                           for y, q in sorted(self.initial_by_y.items())],
                "states": [{"id": i,
                            "candidates": [{"mode": m, "point": [j(x) for x in p]} for m, p in st["candidates"]],
                            "observer": st["observer"],
                            "observer_candidates": [{"mode": m, "point": [j(x) for x in p]} for m, p in st["observer_candidates"]],
                            "input": st["input"],
                            "transitions": [{"measurement": [j(x) for x in y], "to": t} for y, t in sorted(st["transitions"].items())]}
                           for i, st in enumerate(self.states)]}


def _num(v, p, parse, err):
    try:
        return parse(v)
    except ValueError as e:
        raise err(p, f"not an exact number: {e}", value=v) from None


def _bands(ctx):
    """The band tops (ε1*, ε2*) of R and Ř (docs/semantics.md §1.8)."""
    c, o = ctx.relation("c"), ctx.relation("o")
    plant = ctx.design.plant
    finite = plant.inputs.values if plant.inputs.kind == "finite" else None
    eps2 = band_top(o, max_d(o, finite, o.grid.inputs))
    eps1 = band_top(c, max_d(c, c.grid.inputs, finite) if finite is not None else c.rel.d.offset)
    return eps1, eps2


def make_observer(ctx, cap=None) -> Observer:
    """The symbolic observer S̃ of the design (Def. 5), nothing built yet."""
    return Observer(ctx.relation("o"), _bands(ctx)[1], cap or ctx.design.controller.observer_cap)


def build_controller(ctx, sc, cap=None, observer: Observer | None = None) -> OFController:
    """bar-S_C on ``sc`` (reachable part), with a new observer or the given one."""
    c, o = ctx.relation("c"), ctx.relation("o")
    cap = cap or ctx.design.controller.observer_cap
    eps1, eps2 = _bands(ctx)
    obs = observer if observer is not None else Observer(o, eps2, cap)
    return OFController(c, o, sc, obs, eps1, eps2, cap).build()
