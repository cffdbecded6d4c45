"""The deployable controller (docs/deployment.md): determinise the certified output-feedback
controller for a small machine, minimise it, and keep it as exact data.

1. **Determinise.** :func:`determinise` chooses one input per belief among the inputs the
   solved belief game allows (:meth:`relcheck.systems.belief_game.BeliefGame.winning`).  The
   result M_det (:class:`DetController`) is again a controller of the construction, read
   by the same obligations as :class:`relcheck.systems.controller.OFController`.
2. **Minimise.** M_det as a Moore machine (output: the plant input u of the chosen input,
   letters: the measurements) is minimised by Hopcroft's algorithm
   (:func:`relcheck.systems.moore.minimise`), then states that differ only on measurements
   one of them never receives are merged (:func:`merge_compatible`).
3. The deployed machine D (:class:`DeployedController`) keeps, per state, the M_det states
   merged into it (``members``): thm4.deployed certifies D through them
   (:mod:`relcheck.obligations.deployed`).
"""
from __future__ import annotations

import hashlib
import time
from dataclasses import dataclass, field
from fractions import Fraction

from ..io.validate import JSON, Table, index, json_header, vector
from .moore import minimise

DEPLOYED_KIND = "relcheck.deployed-controller"

# ============================================================ the determinised controller


class DetController:
    """M_det: one allowed input per belief, reachable part, renumbered breadth-first.  It has
    the attributes of :class:`relcheck.systems.controller.OFController` that the obligations,
    the runtime monitor and the reports read (states, choice, trans, initial, initial_by_y,
    parent, observer, sc, c, o, eps1, eps2, q, matched_inputs, enabled_common, candidates_of,
    trace, _enabled); ``game_of[m]`` is the game id of state m."""

    def __init__(self, K, choice: dict, labels: dict | None = None):
        game = K.game
        self.K = K
        self._u = dict(labels or {})      # (game id, input) -> plant input
        self.c, self.o, self.sc, self.observer = K.c, K.o, K.sc, K.observer
        self.eps1, self.eps2, self.q, self._enabled = K.eps1, K.eps2, K.q, K._enabled
        order, parent = _reachable(game, K.game_init, choice)
        new = {g: i for i, g in enumerate(order)}
        self.game_of = order
        self.game_choice = {g: choice[g] for g in order}
        self.states = [game.keys[g] for g in order]
        self.initial = [new[g] for g in K.game_init]
        self.initial_by_y = {y: new[g] for y, g in game.init_by_y.items()}
        self.choice = {new[g]: choice[g] for g in order}
        self.trans = {new[g]: {y: new[t] for y, t in game.graph[g][choice[g]].items()} for g in order}
        self.parent = {new[t]: (new[p], v, y) for t, (p, v, y) in parent.items()}
        k_of = {g: i for i, g in enumerate(K.game_of)}
        # the states whose thm4 query is K's own: same belief, same input (so the same successors)
        self.same_as_K = {m: k_of[g] for m, g in enumerate(order) if g in k_of and K.choice.get(k_of[g]) == choice[g]}

    @property
    def cgrid(self):
        """The c-abstraction Ŝ."""
        return self.c.grid

    def matched_inputs(self, v, cands):
        """(Ŝ input, plant input u, o-input) of controller input ``v`` (as in
        :meth:`relcheck.systems.controller.OFController.matched_inputs`)."""
        return self.K.matched_inputs(v, cands)

    def enabled_common(self, cands):
        """The inputs enabled for every candidate (as in
        :meth:`relcheck.systems.controller.OFController.enabled_common`)."""
        return self.K.enabled_common(cands)

    def plant_input(self, m) -> tuple:
        """The plant input u that state m applies (the Moore output)."""
        key = (self.game_of[m], self.choice[m])
        u = self._u.get(key)
        if u is None:
            u = self._u[key] = tuple(self.matched_inputs(self.choice[m], self.states[m][0])[1])
        return u

    trace = None          # bound below (the OFController methods read only the attributes above)
    candidates_of = None


def _bind():
    from .controller import OFController
    DetController.trace = OFController.trace
    DetController.candidates_of = OFController.candidates_of


_bind()


def _reachable(game, init, choice):
    order, parent, mark, todo = [], {}, set(init), list(dict.fromkeys(init))
    while todo:
        g = todo.pop(0)
        order.append(g)
        for y, t in sorted(game.graph[g][choice[g]].items()):
            if t not in mark:
                mark.add(t)
                parent[t] = (g, choice[g], y)
                todo.append(t)
    return order, parent


# ============================================================ determinise


def _machine(game, init, choice, label):
    """The Moore machine of ``choice`` from ``init``: (order, out, trans, initial ids)."""
    order, _ = _reachable(game, init, choice)
    idx = {g: i for i, g in enumerate(order)}
    out = [label(g, choice[g]) for g in order]
    trans = [{y: idx[t] for y, t in game.graph[g][choice[g]].items()} for g in order]
    return order, out, trans, [idx[g] for g in dict.fromkeys(init)]


def deployed_size(out, trans, initial) -> int:
    """States of the deployed machine for a chosen machine: Hopcroft, then the compatible merges."""
    block_of, _, out2, trans2 = minimise(out, trans, initial)
    return len(set(merge_compatible(out2, trans2, [block_of[s] for s in initial])))


RESOLVE_BUDGET = 128      # new (belief, input) expansions the re-solve may make, at most
CLIMB_WORK = 100_000      # local search: trials × machine states (the paper's 222 states keep all 200 trials)


def determinise(K, *, budget: int | None = None, climb: int = 200) -> tuple["DetController", dict]:
    """M_det for a won belief game (docs/deployment.md §1).  The heuristic:

    1. *candidate choices*: K's own (the game's first allowed input per belief), and the
       game re-solved with the inputs ordered by how many of K's states enable them (most
       first: a machine that plays one input wherever it may has few distinct outputs);
       the re-solve may expand new (belief, input) pairs, at most ``budget`` of them
       (default: twice as many as K has states plus 32, at most :data:`RESOLVE_BUDGET`),
       else it is dropped;
    2. keep the candidate with the smallest deployed machine (ties: K's, whose thm4
       decisions are reused);
    3. *local search*: at each belief with several allowed inputs (expanded pairs of the
       game's winning region, no new expansion), try each other input and keep a change
       that makes the deployed machine smaller, preferring K's input; at most ``climb``
       trials, and fewer on a large machine (each trial rebuilds it: at most
       :data:`CLIMB_WORK` machine states in all, at least 8 trials).

    Any allowed choice is non-blocking and winning: every allowed pair's successors are in
    the winning region.  Returns (M_det, statistics)."""
    t0 = time.perf_counter()
    game = K.game
    stats = {"expansions_before": game.expansions}
    init = K.game_init
    labels: dict = {}

    def label(g, v):
        if (g, v) not in labels:
            labels[(g, v)] = tuple(K.matched_inputs(v, game.keys[g][0])[1])
        return labels[(g, v)]

    def size(choice):
        return deployed_size(*_machine(game, init, choice, label)[1:])

    base = {g: K.choice[k] for k, g in enumerate(K.game_of)}
    cands = [("first allowed (the permissive controller's choices)", base)]
    count: dict = {}
    for k in range(len(K.states)):
        if K.choice.get(k) is not None:
            count[K.choice[k]] = count.get(K.choice[k], 0) + 1
    prefer = sorted(count, key=lambda v: (-count[v], v))
    if prefer and prefer[0] != min(count):
        alt = game.solve_preferring(init, prefer, budget if budget is not None
                                       else min(2 * len(K.states) + 32, RESOLVE_BUDGET))
        stats["resolve_expansions"] = game.expansions - stats["expansions_before"]
        if alt is not None:
            cands.append(("the input K chooses most often first", alt))
    sizes = [size(c) for _, c in cands]
    best = min(range(len(cands)), key=lambda i: (sizes[i], i))
    stats.update(candidates={name: s for (name, _), s in zip(cands, sizes)}, chosen=cands[best][0])
    win = game.winning()
    # every belief of the winning region gets an allowed input: a change may reach new ones
    choice = {g: vs[0] for g, vs in win.items()}
    choice.update(cands[best][1])
    current, trials = sizes[best], 0
    order = _machine(game, init, choice, label)[0]
    climb = min(climb, max(8, CLIMB_WORK // max(1, len(order))))
    for g in order:
        alts = [v for v in win.get(g, ()) if v != choice[g]]
        for v in alts:
            if trials >= climb:
                break
            trials += 1
            old, choice[g] = choice[g], v
            s = size(choice)
            if s < current:
                current = s
                break
            choice[g] = old
    stats.update(local_search_trials=trials, size=current, expansions=game.expansions - stats["expansions_before"],
                 seconds=time.perf_counter() - t0)
    return DetController(K, {g: choice[g] for g in _reachable(game, init, choice)[0]}, labels), stats


# ============================================================ compatible merges


def merge_compatible(out, trans, initial) -> list[int]:
    """Merge states that no measurement tells apart *on the measurements both receive*
    (docs/deployment.md §2): a class of the result has one output, and for each measurement
    the successors of its members that have one lie in one class.  Sound for deployment
    because thm4 on M_det says that from a plant state related to a member, the plant only
    produces measurements the member has a transition for.  Greedy, breadth-first: each
    state joins the first earlier class it can merge with (with the merges it forces).
    Returns the class of each state, numbered breadth-first from ``initial``."""
    n = len(out)
    parent = list(range(n))
    tmap = [dict(t) for t in trans]        # per root: the class's transitions (representatives)

    def find(x, par):
        while par[x] != x:
            par[x] = par[par[x]]
            x = par[x]
        return x

    def try_merge(a, b):
        par, tm = list(parent), {}
        todo = [(a, b)]
        while todo:
            x, y = todo.pop()
            x, y = find(x, par), find(y, par)
            if x == y:
                continue
            if out[x] != out[y]:
                return None
            mx, my = tm.get(x, tmap[x]), tm.get(y, tmap[y])
            merged = dict(mx)
            for letter, t in my.items():
                if letter in merged:
                    todo.append((merged[letter], t))
                else:
                    merged[letter] = t
            par[y] = x
            tm[x] = merged
        return par, tm

    order = _bfs(trans, initial)
    roots: list = []
    for s in order:
        r = find(s, parent)
        for r0 in roots:
            r0 = find(r0, parent)
            if r0 == r or out[r0] != out[r]:
                continue
            got = try_merge(r0, r)
            if got is not None:
                parent[:], upd = got[0], got[1]
                for k, v in upd.items():
                    tmap[k] = v
                break
        if find(s, parent) == s and s not in roots:
            roots.append(s)
        roots = list(dict.fromkeys(find(x, parent) for x in roots))
    num: dict = {}
    for s in order:
        num.setdefault(find(s, parent), len(num))
    return [num.get(find(s, parent)) for s in range(n)]


def _bfs(trans, initial):
    order, mark = list(dict.fromkeys(initial)), set(initial)
    k = 0
    while k < len(order):
        s = order[k]
        k += 1
        for letter in sorted(trans[s], key=repr):
            t = trans[s][letter]
            if t not in mark:
                mark.add(t)
                order.append(t)
    return order


# ============================================================ the deployed machine


@dataclass
class DeployedController:
    """The deployed Moore machine D: state s applies the plant input ``inputs[out[s]]``;
    on measurement y it moves to ``trans[s][y]``; it starts in ``initial_by_y[y0]``.
    Every number is exact.  ``members[s]``: the M_det states merged into s (empty for a
    machine loaded from JSON)."""

    inputs: list                     # plant inputs (tuples of Fractions), the Moore outputs
    out: list                        # state -> index into inputs
    trans: list                      # state -> {y tuple: state}
    initial_by_y: dict               # y0 tuple -> state
    members: list = field(default_factory=list)
    design: dict = field(default_factory=dict)      # title, reference, source, sha256
    verdict: str = ""
    measurement: dict = field(default_factory=dict)  # how y is read in C (see measurement_step)
    obligations: dict = field(default_factory=dict)   # obligation id -> verdict (thm4.deployed, ...)
    hopcroft_states: int | None = None                # states after Hopcroft, before the compatible merges

    @property
    def n_states(self) -> int:
        """The number of states of D."""
        return len(self.out)

    def init(self, y0):
        """(state, plant input) for the first measurement y0, or (None, None) when unknown."""
        s = self.initial_by_y.get(tuple(y0))
        return (None, None) if s is None else (s, self.inputs[self.out[s]])

    def step(self, s, y):
        """(state', plant input) after measurement y in state s; (s, None) when the machine
        has no transition on y (the C export's sentinel: the state is kept)."""
        t = self.trans[s].get(tuple(y))
        return (s, None) if t is None else (t, self.inputs[self.out[t]])

    def to_json(self) -> dict:
        """D as exact JSON (``kind: relcheck.deployed-controller``, docs/deployment.md §4):
        read back by :meth:`from_json`."""
        from ..model.numbers import to_json_number as j
        return {"format": 1, "kind": "relcheck.deployed-controller",
                "design": dict(self.design), "verdict": self.verdict, "obligations": dict(self.obligations),
                "measurement": _measurement_json(self.measurement),
                "inputs": [[j(x) for x in u] for u in self.inputs],
                "initial_by_measurement": [{"measurement": [j(x) for x in y], "state": s}
                                           for y, s in sorted(self.initial_by_y.items())],
                "states": [{"id": s, "input": self.out[s],
                            "transitions": [{"measurement": [j(x) for x in y], "to": t}
                                            for y, t in sorted(self.trans[s].items())]}
                           for s in range(self.n_states)]}

    @staticmethod
    def from_json(data, path: str = "controller") -> "DeployedController":
        """The machine of :meth:`to_json`, validated (:func:`deployed_from_json`: a
        DesignError names the key path)."""
        return deployed_from_json(data, path)


def measurement_step(plant) -> dict:
    """How a measurement y is passed to the C step function: as integer levels k with
    y = Δ·k, Δ the largest rational of which every quantized output's step and every
    constant output's value is a multiple (the paper: Δ = 1, and a lost packet's y = 0 is
    k = 0).  ``{"delta": Δ, "dimension": len(y)}``."""
    from math import gcd
    vals = []
    dims = set()
    for m in plant.modes:
        o = plant.outputs[m]
        if o.kind == "constant":
            vals += [Fraction(x) for x in o.value]
            dims.add(len(o.value))
        else:
            vals.append(Fraction(o.step))
            dims.add(len(o.C))
    vals = [abs(v) for v in vals if v != 0]
    if not vals:
        delta = Fraction(1)
    else:
        num, den = 0, 1
        for v in vals:
            num = gcd(num, v.numerator)
            den = den * v.denominator // gcd(den, v.denominator)
        delta = Fraction(num, den)
    consts: dict = {}
    for m in plant.modes:
        o = plant.outputs[m]
        if o.kind == "constant":
            consts.setdefault(tuple(Fraction(x) for x in o.value), []).append(m)
    return {"delta": delta, "dimension": max(dims) if dims else 1,
            "constant_outputs": [{"modes": ms, "value": v} for v, ms in consts.items()]}


def sha256_of(design) -> tuple[str, str]:
    """(SHA-256, of what): of the design file's bytes (``file``), of the embedded design's
    text (``embedded``), or, for a design built in code, of its canonical ``repr``
    (``repr``)."""
    from pathlib import Path
    from ..io import loader
    src = str(getattr(design, "source", "") or "")
    if src in loader.EMBEDDED:
        return hashlib.sha256(loader._embedded_text(src).encode("utf-8")).hexdigest(), "embedded"
    if src and Path(src).is_file():
        return hashlib.sha256(Path(src).read_bytes()).hexdigest(), "file"
    return hashlib.sha256(repr(design).encode("utf-8")).hexdigest(), "repr"


def deploy(K, design=None, **kw) -> tuple[DetController, DeployedController, dict]:
    """Determinise K, minimise, merge: (M_det, D, statistics)."""
    t0 = time.perf_counter()
    M, stats = determinise(K, **kw)
    D = quotient(M, design)
    stats.update(det_states=len(M.states), hopcroft_states=D.hopcroft_states, deployed_states=D.n_states,
                 seconds=time.perf_counter() - t0)
    return M, D, stats


def quotient(M, design=None) -> DeployedController:
    """The deployed machine of a determinised controller: Hopcroft's minimisation of M as a
    Moore machine (output: the plant input), then :func:`merge_compatible`; each deployed
    state keeps its members."""
    n = len(M.states)
    out_labels = [M.plant_input(m) for m in range(n)]
    trans = [M.trans[m] for m in range(n)]
    block_of, _, out2, trans2 = minimise(out_labels, trans, M.initial)
    cls = merge_compatible(out2, trans2, [block_of[m] for m in M.initial])
    k = max(cls) + 1 if cls else 0
    inputs = sorted(set(out_labels))
    out = [None] * k
    dtrans = [dict() for _ in range(k)]
    members = [[] for _ in range(k)]
    for m in range(n):
        s = cls[block_of[m]]
        members[s].append(m)
        out[s] = inputs.index(out_labels[m])
        for y, t in M.trans[m].items():
            dtrans[s][y] = cls[block_of[t]]
    D = DeployedController(inputs, out, dtrans, {y: cls[block_of[m]] for y, m in M.initial_by_y.items()}, members)
    D.hopcroft_states = len(out2)
    if design is not None:
        digest, of = sha256_of(design)
        D.design = {"title": design.title, "reference": design.reference, "source": str(design.source or ""),
                    "sha256": digest, "sha256_of": of}
        D.measurement = measurement_step(design.plant)
    return D

def _measurement_json(meas: dict) -> dict:
    from ..model.numbers import to_json_number as j
    out = {}
    if "delta" in meas:
        out["delta"] = j(meas["delta"])
    if "dimension" in meas:
        out["dimension"] = meas["dimension"]
    if "constant_outputs" in meas:
        out["constant_outputs"] = [{"modes": list(c["modes"]), "value": [j(x) for x in c["value"]]}
                                   for c in meas["constant_outputs"]]
    return out


def deployed_from_json(data, path: str = "controller") -> DeployedController:
    """The machine of :meth:`DeployedController.to_json`, validated with the core of
    :mod:`relcheck.io.validate`: a :class:`~relcheck.model.errors.DesignError` names the key
    path (``controller.states[0].input: not an input index``).  Unknown keys are ignored
    (a reader of relcheck's own files ignores keys it does not know: docs/report-schema.md)."""
    t = Table(data, path, dialect=JSON)
    json_header(t, DEPLOYED_KIND, "a deployed controller",
                expected_kind=f"{DEPLOYED_KIND} (DIR/deployed/controller.json of relcheck certify --out DIR)")
    raw_in = t.list("inputs", required=True)
    dim_u = len(raw_in[0]) if raw_in and isinstance(raw_in[0], list) else None
    inputs = [vector(u, f"{t.sub('inputs')}[{i}]", None, dim_u, JSON, nonempty=True) for i, u in enumerate(raw_in)]
    measurement = _measurement_from_json(t.table("measurement", required=True))
    dim = measurement["dimension"]
    n = len(t.list("states", required=True))
    out, trans = [], []
    for i, st in enumerate(t.tables("states", required=True)):
        if st.integer("id", required=True) != i:
            raise st.err("id", "states must be listed in id order", value=st.get("id"), expected=str(i))
        out.append(index(st.get("input", required=True), st.sub("input"), len(inputs), what="an input index"))
        moves = {}
        for tr in st.tables("transitions", required=True):
            y = vector(tr.get("measurement", required=True), tr.sub("measurement"), None, dim, JSON, nonempty=True)
            to = index(tr.get("to", required=True), tr.sub("to"), n, what="a state id")
            if y in moves:
                raise tr.err("measurement", "a second transition on the same measurement", value=list(map(str, y)))
            moves[y] = to
        trans.append(moves)
    by_y = {}
    for e in t.tables("initial_by_measurement", required=True):
        y = vector(e.get("measurement", required=True), e.sub("measurement"), None, dim, JSON, nonempty=True)
        by_y[y] = index(e.get("state", required=True), e.sub("state"), n, what="a state id")
    if not by_y:
        raise t.err("initial_by_measurement", "no initial state")
    design = t.table("design", required=True)
    for key in ("title", "sha256"):
        design.string(key, required=True)
    obligations = t.get("obligations", {})
    if not isinstance(obligations, dict) or not all(isinstance(v, str) for v in obligations.values()):
        raise t.err("obligations", "not an object of verdicts", value=obligations)
    return DeployedController(inputs, out, trans, by_y, [], {k: str(v) for k, v in design.data.items()},
                              t.string("verdict", required=True), measurement, dict(obligations))


def _measurement_from_json(m: Table) -> dict:
    """How the measurement is passed to C (:func:`measurement_step`): the dimension (≥ 1),
    the level Δ (> 0) and the modes with a constant output."""
    dim, delta = m.integer("dimension", required=True), m.number("delta", required=True)
    if dim < 1 or delta <= 0:
        raise m.err(None, "dimension must be ≥ 1 and delta > 0", value=m.data)
    consts = [{"modes": [str(x) for x in c.list("modes", required=True)],
               "value": vector(c.get("value", required=True), c.sub("value"), None, dim, JSON, nonempty=True)}
              for c in m.tables("constant_outputs", [])]
    return {"delta": delta, "dimension": dim, "constant_outputs": consts}


def class_of(D, n_det: int) -> list:
    """The deployed state of each M_det state (None when it is in no class)."""
    cls = [None] * n_det
    for s, ms in enumerate(D.members):
        for m in ms:
            cls[m] = s
    return cls


class DeployedRun:
    """The deployed controller D run in lockstep with a member, with the attributes of
    :class:`relcheck.systems.controller.OFController` that :func:`relcheck.pipeline.simulate.simulate`
    reads.  D decides: the input of state m is D's input of m's class, and a transition is
    taken only where D and M_det agree (the quotient check makes them agree everywhere).
    The member m, the M_det state the plant is related to by thm4.deployed, is what the
    runtime monitor checks; :meth:`label` gives the deployed state."""

    def __init__(self, M, D):
        self.M, self.D = M, D
        self.cls = class_of(D, len(M.states))
        self.states, self.observer, self.c, self.o, self.sc = M.states, M.observer, M.c, M.o, M.sc
        self.eps1, self.eps2 = M.eps1, M.eps2
        cls = self.cls
        self.choice = {m: D.out[cls[m]] for m in range(len(M.states))}
        self.trans = {m: {y: t for y, t in M.trans[m].items() if D.trans[cls[m]].get(y) == cls[t]}
                      for m in range(len(M.states))}
        self.initial_by_y = {y: m for y, m in M.initial_by_y.items() if D.initial_by_y.get(y) == cls[m]}

    def matched_inputs(self, v, cands):
        """(deployed input index, plant input u, None): the deployed controller's own input."""
        return v, self.D.inputs[v], None

    def label(self, m) -> int:
        """The deployed state of the M_det state ``m``."""
        return self.cls[m]

    def candidates_of(self, m):
        """The candidates of the M_det state ``m``."""
        return self.M.candidates_of(m)
