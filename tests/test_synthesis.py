"""Synthesis (relcheck.synthesis.fixpoints), specification sets (relcheck.systems.spec) and the finite
obligations spec.asr / side.restrictive-rc (relcheck.obligations.finite).

Winning sets are checked as truth tables on small hand-made games and against a naive
set-based evaluation of the fixed-point formulas on random games; the permissive
controller and the strategy are checked *exactly* on the closed loop (every play, every
adversarial choice) by graph arguments; the paper's c-abstraction gives the δ results
reported in docs/specifications.md.
"""
from __future__ import annotations

import json
import random
from fractions import Fraction as F

import numpy as np
import pytest

from relcheck.systems.abstraction import build_abstraction
from relcheck.model.design import LinearConstraint, Region
from relcheck.model.errors import DesignError
from relcheck.io.loader import load_design
from relcheck.model.numbers import to_json_number
from relcheck.obligations.finite import check_restrictive_rc, check_spec_asr
from relcheck.obligations.result import HOLDS, VIOLATED
from relcheck.systems.spec import band_candidates, band_region, region_mask
from relcheck.synthesis.fixpoints import (KINDS, ControllerAutomaton, Game, build_sc, cpre, cpre_inputs,
                                load_controller, reach_avoid, reach_stay, reachability, recurrence,
                                safety, synthesize, synthesize_spec, tightest_band)
from relcheck.systems.finite import FiniteSystem


def fs(n, U, edges, initial=(0,)):
    """A FiniteSystem from {(x, u): [successors]}."""
    return FiniteSystem.from_transitions(n, U, initial, [(x, u, y) for (x, u), ys in edges.items() for y in ys])


def mask(n, states):
    m = np.zeros(n, dtype=bool)
    m[list(states)] = True
    return m


def ids(m):
    return set(np.flatnonzero(m).tolist())


# ----------------------------------------------------------------- naive reference
def posts(S):
    return [[set(map(int, S.post(x, u))) for u in range(S.n_inputs)] for x in range(S.n_states)]


def naive_cpre(P, Z):
    # {x : ∃u ∈ U(x) ∀x' ∈ r(x,u): x' ∈ Z}
    return {x for x in range(len(P)) if any(s and s <= Z for s in P[x])}


def lfp(f):
    Z = set()
    while (N := f(Z)) != Z:
        Z = N
    return Z


def gfp(f, top):
    Z = set(top)
    while (N := f(Z)) != Z:
        Z = N
    return Z


def naive(P, kind, safe, target):
    top = set(range(len(P)))
    safe = top if safe is None else safe
    c = lambda Z: naive_cpre(P, Z)  # noqa: E731
    if kind == "safety":
        return gfp(lambda Z: safe & c(Z), top)
    if kind == "reach":
        return lfp(lambda Z: target | c(Z))
    if kind == "reach-avoid":
        return lfp(lambda Z: target | (safe & c(Z)))
    if kind == "reach-stay":
        return lfp(lambda Y: gfp(lambda Z: safe & ((target & c(Z)) | c(Y)), top))
    return gfp(lambda Z: lfp(lambda Y: safe & ((target & c(Z)) | c(Y))), top)


# --------------------------------------------------- exact closed-loop verification
def closed_loop_ok(S, kind, allowed, W, safe, target):
    """Every play of Ŝ under *any* choice among the allowed inputs and any adversarial
    successor, from any winning state, satisfies the objective (exact graph argument)."""
    P = posts(S)
    n = S.n_states
    safe = set(range(n)) if safe is None else safe
    target = set() if target is None else target
    act = {x: [u for u in range(S.n_inputs) if allowed[x, u]] for x in range(n)}
    for x in range(n):
        for u in act[x]:
            if not P[x][u] or not P[x][u] <= W:
                return False, f"({x},{u}) leaves W or is disabled"
    live = (lambda x: x not in target) if kind in ("reach", "reach-avoid") else (lambda x: True)
    succ = {x: set().union(*(P[x][u] for u in act[x])) if act[x] else set() for x in range(n)}
    # states that matter: reachable from W through live states
    seen, stack = set(W), list(W)
    while stack:
        x = stack.pop()
        if not live(x):
            continue
        for y in succ[x]:
            if y not in seen:
                seen.add(y)
                stack.append(y)
    for x in seen:
        if live(x) and not act[x]:
            return False, f"dead end at {x}"
        if kind != "reach" and live(x) and x not in safe:
            return False, f"unsafe {x}"
    if kind == "safety":
        return True, ""
    # a cycle through a 'bad' state would give a losing play
    bad = {"reach": lambda x: x not in target, "reach-avoid": lambda x: x not in target,
           "recurrence": lambda x: x not in target, "reach-stay": lambda x: x not in target}[kind]
    nodes = [x for x in seen if live(x)]
    if kind in ("reach", "reach-avoid", "recurrence"):
        # no cycle inside the non-target part
        sub = {x: {y for y in succ[x] if y in seen and bad(y)} for x in nodes if bad(x)}
        if _has_cycle(sub):
            return False, "cycle avoiding the target"
        return True, ""
    # reach-stay: no cycle through a state outside the target
    for x in nodes:
        if bad(x) and _reaches(succ, x, x):
            return False, f"cycle through {x} outside the target"
    return True, ""


def _has_cycle(g):
    color = {}
    for s0 in g:
        if s0 in color:
            continue
        stack = [(s0, iter(g[s0]))]
        color[s0] = 1
        while stack:
            x, it = stack[-1]
            y = next(it, None)
            if y is None:
                color[x] = 2
                stack.pop()
            elif y in g:
                if color.get(y) == 1:
                    return True
                if y not in color:
                    color[y] = 1
                    stack.append((y, iter(g[y])))
    return False


def _reaches(succ, a, b):
    seen, stack = set(), [a]
    while stack:
        x = stack.pop()
        for y in succ[x]:
            if y == b:
                return True
            if y not in seen:
                seen.add(y)
                stack.append(y)
    return False


def check_controllers(S, res, safe, target):
    W = ids(res.winning)
    ok, why = closed_loop_ok(S, res.kind, res.permissive, W, safe, target)
    assert ok, f"permissive: {why}"
    strat = np.zeros_like(res.permissive)
    w = np.flatnonzero(res.strategy >= 0)
    strat[w, res.strategy[w]] = True
    assert np.all(res.permissive[w, res.strategy[w]])
    ok, why = closed_loop_ok(S, res.kind, strat, W, safe, target)
    assert ok, f"strategy: {why}"
    # the strategy is the permitted input of smallest index among those of least rank
    assert np.all((res.strategy >= 0) == res.permissive.any(axis=1))


# ------------------------------------------------------------ truth tables, by kind
def test_cpre_truth_table():
    S = fs(4, 2, {(0, 0): [1, 2], (0, 1): [3], (1, 0): [1], (2, 0): [3], (3, 1): [0]})
    Z = mask(4, {1, 2})
    assert ids(cpre(S, Z)) == {0, 1}            # 0 via u0, 1 via u0; 2 → 3 ∉ Z; 3 → 0 ∉ Z
    ci = cpre_inputs(S, Z)
    assert ci.tolist() == [[True, False], [True, False], [False, False], [False, False]]
    assert ids(cpre(S, mask(4, set()))) == set()  # ∀ over a non-empty r(x,u): never vacuous


SAFETY = dict(n=4, U=2, edges={(0, 0): [0, 1], (0, 1): [2], (1, 0): [0], (2, 0): [3], (3, 0): [3]},
              safe={0, 1, 2})


@pytest.mark.parametrize("initial,realisable", [((0,), True), ((2,), False)])
def test_safety_truth_table(initial, realisable):
    S = fs(SAFETY["n"], SAFETY["U"], SAFETY["edges"], initial)
    r = safety(S, mask(4, SAFETY["safe"]))
    assert r.winning.tolist() == [True, True, False, False]
    assert r.permissive.tolist() == [[True, False], [True, False], [False, False], [False, False]]
    assert r.strategy.tolist() == [0, 0, -1, -1]
    assert r.realisable is realisable
    assert r.losing_initial.tolist() == ([] if realisable else [2])
    check_controllers(S, r, SAFETY["safe"], None)


REACH = dict(n=5, U=2, edges={(0, 0): [1, 2], (0, 1): [3], (1, 0): [4], (2, 0): [2, 4],
                              (3, 0): [3], (4, 0): [4], (3, 1): [1]}, target={4})


def test_reach_truth_table_realisable():
    S = fs(REACH["n"], REACH["U"], REACH["edges"], initial=(0,))
    r = reachability(S, mask(5, REACH["target"]))
    # 4 target; 1 → 4; 3 →(u1) 1; 2 ↦ {2, 4}: the adversary may loop; 0: u0 may hit 2, u1 → 3
    assert ids(r.winning) == {0, 1, 3, 4}
    assert r.rank.tolist() == [3, 1, -1, 2, 0]
    assert r.permissive.tolist() == [[False, True], [True, False], [False, False],
                                     [False, True],            # u0 self-loops: no progress
                                     [True, False]]            # on the target: stays in W
    assert r.strategy.tolist() == [1, 0, -1, 1, 0]
    assert r.realisable and r.losing_initial.tolist() == []
    check_controllers(S, r, None, REACH["target"])


def test_reach_truth_table_unrealisable():
    edges = {k: v for k, v in REACH["edges"].items() if k != (3, 1)}
    S = fs(5, 2, edges, initial=(0,))
    r = reachability(S, mask(5, REACH["target"]))
    assert ids(r.winning) == {1, 4}
    assert not r.realisable and r.losing_initial.tolist() == [0]
    check_controllers(S, r, None, REACH["target"])


REACH_AVOID = dict(n=5, U=2, edges={(0, 0): [1], (0, 1): [3], (1, 0): [2], (3, 0): [2],
                                    (2, 0): [2], (4, 0): [3]}, safe={0, 1, 2, 4}, target={2})


@pytest.mark.parametrize("initial,realisable", [((0,), True), ((4,), False)])
def test_reach_avoid_truth_table(initial, realisable):
    S = fs(REACH_AVOID["n"], REACH_AVOID["U"], REACH_AVOID["edges"], initial)
    r = reach_avoid(S, mask(5, REACH_AVOID["safe"]), mask(5, REACH_AVOID["target"]))
    # 3 is unsafe (it would reach the target): 4 only goes through 3
    assert ids(r.winning) == {0, 1, 2}
    assert r.permissive[0].tolist() == [True, False]
    assert r.realisable is realisable
    check_controllers(S, r, REACH_AVOID["safe"], REACH_AVOID["target"])
    # plain reach ignores safety: 3 and 4 win
    assert ids(reachability(S, mask(5, REACH_AVOID["target"])).winning) == {0, 1, 2, 3, 4}


# 0 ∈ T ↦ {0, 1}, 1 ∉ T ↦ {2}, 2 ∈ T ↦ {2}: ◇□T holds from 0 (stay at 0 or pass 1 once),
# although 0 is not in the attractor of the safe core {2} of T.  3 ∈ T ↦ {3, 4}, 4 ∉ T ↦ {3}:
# the adversary can alternate for ever (a "dropout" every other step): □◇T, not ◇□T.
# 5 ∉ T: u0 ↦ {6} (a sink outside T), u1 ↦ {3}.
LIVE = dict(n=7, U=2, edges={(0, 0): [0, 1], (1, 0): [2], (2, 0): [2], (3, 0): [3, 4], (4, 0): [3],
                             (5, 0): [6], (5, 1): [3], (6, 0): [6]}, target={0, 2, 3})


@pytest.mark.parametrize("initial,realisable", [((0,), True), ((3,), False)])
def test_reach_stay_truth_table(initial, realisable):
    S = fs(LIVE["n"], LIVE["U"], LIVE["edges"], initial)
    T = mask(7, LIVE["target"])
    r = reach_stay(S, None, T)
    assert ids(r.winning) == {0, 1, 2}
    assert r.realisable is realisable
    check_controllers(S, r, None, LIVE["target"])
    # the nested fixed point is needed: reach-the-safe-core misses state 0
    core = safety(S, T)
    assert ids(core.winning) == {2}
    assert ids(reachability(S, core.winning).winning) == {1, 2}


@pytest.mark.parametrize("initial,realisable", [((5,), True), ((6,), False)])
def test_recurrence_truth_table(initial, realisable):
    S = fs(LIVE["n"], LIVE["U"], LIVE["edges"], initial)
    T = mask(7, LIVE["target"])
    r = recurrence(S, None, T)
    assert ids(r.winning) == {0, 1, 2, 3, 4, 5}
    assert r.permissive[5].tolist() == [False, True]
    assert r.realisable is realisable
    check_controllers(S, r, None, LIVE["target"])
    # with safety: making 4 unsafe kills the alternation 3 ↔ 4 (and 5 with it)
    safe = set(range(7)) - {4}
    r2 = recurrence(S, mask(7, safe), T)
    assert ids(r2.winning) == {0, 1, 2}
    check_controllers(S, r2, safe, LIVE["target"])


def test_unrealisable_gives_losing_initial_states():
    S = fs(LIVE["n"], LIVE["U"], LIVE["edges"], initial=(0, 3, 6))
    r = reach_stay(S, None, mask(7, LIVE["target"]))
    assert not r.realisable and r.losing_initial.tolist() == [3, 6]


# ----------------------------------------------------------------- random games
def random_system(rng, n, U):
    edges = {}
    for x in range(n):
        for u in range(U):
            if rng.random() < 0.75:
                edges[(x, u)] = rng.sample(range(n), rng.randint(1, min(3, n)))
    return fs(n, U, edges, initial=(0,))


@pytest.mark.parametrize("seed", range(120))
def test_random_games_match_the_formulas(seed):
    rng = random.Random(seed)
    n, U = rng.randint(2, 9), rng.randint(1, 3)
    S = random_system(rng, n, U)
    P = posts(S)
    safe = {x for x in range(n) if rng.random() < 0.8}
    target = {x for x in range(n) if rng.random() < 0.35}
    for kind in KINDS:
        res = synthesize(S, kind, mask(n, safe), mask(n, target))
        want = naive(P, "reach" if kind == "reach" else kind, safe, target) if kind != "reach" \
            else naive(P, "reach-avoid", safe, target)
        assert ids(res.winning) == want, (kind, seed)
        check_controllers(S, res, safe, target if kind != "safety" else None)
    r = reachability(S, mask(n, target))
    assert ids(r.winning) == naive(P, "reach", None, target)
    check_controllers(S, r, None, target)
    # a sparse safe set (fewer than a third of the states): the removal starts from the
    # transitions of the safe states only
    sparse_safe = {x for x in range(n) if rng.random() < 0.25}
    for kind in ("safety", "reach-stay", "recurrence"):
        res = synthesize(S, kind, mask(n, sparse_safe), mask(n, target))
        assert ids(res.winning) == naive(P, kind, sparse_safe, target), (kind, seed, "sparse")
        check_controllers(S, res, sparse_safe, target if kind != "safety" else None)


def test_deep_chains_use_both_layer_paths():
    # a long chain (thin layers: the scalar path) and a wide fan (a layer with > 128
    # predecessor entries: the numpy path): 0..299 →(u1) {400..460}, x →(u0) x + 1
    n = 800
    edges = {(x, 0): [x + 1] for x in range(n - 1)}
    edges[(n - 1, 0)] = [n - 1]
    for x in range(300):
        edges[(x, 1)] = list(range(400, 461))
    S = fs(n, 2, edges)
    r = reachability(S, mask(n, {n - 1}))
    assert r.winning.all()
    want = [min(n - 1 - x, (n - 1 - 400) + 1) if x < 300 else n - 1 - x for x in range(n)]
    assert r.rank.tolist() == want
    assert r.strategy[:300].tolist() == [1] * 300 and r.strategy[300:-1].tolist() == [0] * (n - 301)
    check_controllers(S, r, None, {n - 1})
    safe = set(range(n)) - {600}
    s = safety(S, mask(n, safe))
    assert ids(s.winning) == set(range(601, n))
    check_controllers(S, s, safe, None)
    rec = recurrence(S, mask(n, safe), mask(n, {700}))
    assert not rec.winning.any()                 # 700 is visited once, never again


# ------------------------------------------------------------- regions, exactly
@pytest.fixture(scope="module")
def paper():
    design = load_design()                  # the embedded paper design
    return design, build_abstraction(design, "c")


def test_region_mask_is_exact(paper):
    design, g = paper
    spec = design.controller.specification
    m = region_mask(g, spec.target)
    for sid in range(g.system.n_states):
        mode, k = g.state_of(sid)
        assert m[sid] == spec.target.contains(mode, g.lattice.point(k))
    # a bound met with equality on a lattice point is inside; one just below is not
    edge = Region((LinearConstraint((F(1), F(0)), hi=F(1, 100)),), modes=("10",))
    m = region_mask(g, edge)
    inside = {g.state_of(s) for s in np.flatnonzero(m)}
    assert ("10", (1, 0)) in inside and ("10", (2, 0)) not in inside and ("00", (0, 0)) not in inside
    tight = Region((LinearConstraint((F(1), F(0)), hi=F(1, 100) - F(1, 10 ** 30)),))
    assert not any(g.state_of(s)[1][0] == 1 for s in np.flatnonzero(region_mask(g, tight)))
    assert region_mask(g, None).all()
    with pytest.raises(DesignError, match="unknown mode"):
        region_mask(g, Region((), modes=("zz",)))


def test_band_candidates_are_the_exact_distances(paper):
    design, g = paper
    a = design.controller.specification.target.constraints[0].a
    got = band_candidates(g, a, 1)
    want = sorted({abs(sum(ai * xi for ai, xi in zip(a, g.lattice.point(g.lattice.k_of(c)))) - 1)
                   for c in range(g.ncells)})
    assert got == want


# ------------------------------------------------------------------- Ŝ_C, JSON
def test_build_sc_and_spec_asr_on_hand_made_system():
    S = fs(LIVE["n"], LIVE["U"], LIVE["edges"], initial=(5,))
    r = recurrence(S, None, mask(7, LIVE["target"]))
    sc = build_sc(S, r)
    assert set(sc.states) <= ids(r.winning) and [sc.states[i] for i in sc.initial] == [5]
    assert sc.states == [3, 4, 5]          # the reachable part from 5 under u1
    assert check_spec_asr(sc, S).verdict == HOLDS
    assert check_restrictive_rc(sc, S).verdict == HOLDS
    full = build_sc(S, r, reachable=False)
    assert full.states == sorted(ids(r.winning))
    # drop 3 ↦ 4 from Ŝ_C
    i3, i4 = sc.states.index(3), sc.states.index(4)
    t = [row for row in sc.transitions.tolist() if row != [i3, 0, i4]]
    bad = ControllerAutomaton(sc.states, sc.initial, sc.inputs, np.array(t))
    res = check_spec_asr(bad, S)
    assert res.verdict == VIOLATED and res.counterexample.replayed
    assert res.counterexample.data["missing_successor"]["id"] == 4
    assert res.counterexample.data["state"]["id"] == 3


@pytest.fixture(scope="module")
def paper_sc(paper):
    design, g = paper
    res = synthesize_spec(g, design.controller.specification)
    band = tightest_band(g, lambda d: band_region(design.controller.specification.target.constraints[0].a, 1, d),
                         band_candidates(g, design.controller.specification.target.constraints[0].a, 1))
    return res, band, build_sc(g, band.result)


def test_spec_asr_on_the_synthesised_controller(paper, paper_sc):
    design, g = paper
    _, band, sc = paper_sc
    res = check_spec_asr(sc, g)
    assert res.verdict == HOLDS and res.engine == "finite" and res.queries == 0
    assert res.route == "exact enumeration" and res.id == "spec.asr"
    assert "∀x̂' ∈ r̂(x̂, û) ∃x̂'_C ∈ r̂_C" in res.statement
    for use in ("permissive", "strategy"):
        for reach in (True, False):
            assert check_spec_asr(build_sc(g, band.result, use=use, reachable=reach), g).verdict == HOLDS


def test_spec_asr_violated_when_a_successor_is_removed(paper, paper_sc):
    design, g = paper
    _, _, sc = paper_sc
    t = sc.transitions
    pair_size = {}
    for i, v, _ in t.tolist():
        pair_size[(i, v)] = pair_size.get((i, v), 0) + 1
    # remove a successor of a pair that keeps another one (else û_C just becomes disabled)
    k = next(k for k in range(len(t) // 2, len(t)) if pair_size[(t[k, 0], t[k, 1])] > 1)
    removed = t[k]
    bad = ControllerAutomaton(sc.states, sc.initial, sc.inputs, np.delete(t, k, axis=0),
                              labels=sc.labels)
    res = check_spec_asr(bad, g)
    assert res.verdict == VIOLATED
    cex = res.counterexample
    assert cex.replayed
    x, x2 = sc.states[removed[0]], sc.states[removed[2]]
    assert cex.data["state"] == {"mode": g.describe_state(x)["mode"], "point": g.describe_state(x)["point"], "id": x}
    assert cex.data["missing_successor"]["id"] == x2
    assert cex.data["missing_successor"]["mode"] == g.describe_state(x2)["mode"]
    assert cex.data["missing_successor"]["point"] == g.describe_state(x2)["point"]
    assert cex.data["controller_input"] == [to_json_number(q) for q in sc.inputs[removed[1]]]
    assert res.details["missing_successors"] == 1
    assert "Ŝ can move to" in cex.summary


def test_spec_asr_other_violations(paper):
    design, g = paper
    # condition 1: an initial controller state that is not initial in Ŝ
    sc = ControllerAutomaton([g.state_id("00", (1, 1))], [0], list(g.inputs), np.zeros((0, 3)),
                             labels=[("00", g.lattice.point((1, 1)))])
    res = check_spec_asr(sc, g)
    assert res.verdict == VIOLATED and res.counterexample.data["condition"] == 1
    # an input enabled in Ŝ_C but blocked in Ŝ: at (0.4, 0.4) û = 0.064 leaves the domain
    s = g.state_id("00", (40, 40))
    assert g.system.post(s, 1).size == 0
    sc = ControllerAutomaton([s], [], list(g.inputs), np.array([[0, 1, 0]]),
                             labels=[("00", g.lattice.point((40, 40)))])
    res = check_spec_asr(sc, g)
    assert res.verdict == VIOLATED and res.counterexample.data["reason"] == "û ∉ Û(x̂)"
    assert res.counterexample.replayed


def test_restrictive_rc(paper, paper_sc):
    design, g = paper
    _, _, sc = paper_sc
    res = check_restrictive_rc(sc, g)
    assert res.verdict == HOLDS and res.id == "side.restrictive-rc"
    assert res.reference == "eq. restrictive_R_Chat" and res.engine == "finite"
    # a state-dependent input map: û_C = 0.032 is realised by û = 0.064 at one state
    enabled0 = sorted({int(i) for i, v, _ in sc.transitions.tolist() if v == 0})
    i2 = enabled0[1]
    sc2 = ControllerAutomaton(sc.states, sc.initial, sc.inputs, sc.transitions,
                              input_map={(i2, 0): 1}, labels=sc.labels)
    res = check_restrictive_rc(sc2, g)
    assert res.verdict == VIOLATED and res.counterexample.replayed
    data = res.counterexample.data
    assert data["controller_input"] == ["4/125"]
    assert {s["id"] for s in data["states"]} == {sc.states[enabled0[0]], sc.states[i2]}
    assert data["abstract_inputs"] == [["4/125"], ["8/125"]]
    # ... and spec.asr now fails too (the map sends 0.032's successors elsewhere)
    assert check_spec_asr(sc2, g).verdict == VIOLATED


def test_json_round_trip(paper, paper_sc, tmp_path):
    design, g = paper
    _, _, sc = paper_sc
    js = sc.to_json()
    text = json.dumps(js, sort_keys=False)
    assert json.dumps(sc.to_json()) == text                    # deterministic
    assert js["states"][0] == {"mode": "00", "point": ["0", "0"]}
    assert js["inputs"] == [["4/125"], ["8/125"]]
    back = ControllerAutomaton.from_json(json.loads(text), g)
    assert back.states == sc.states and back.initial == sc.initial
    assert np.array_equal(back.transitions, sc.transitions)
    assert json.dumps(back.to_json()) == text
    # a file with decimals (as a user writes Fig. 2)
    user = dict(js, inputs=[["0.032"], ["0.064"]])
    p = tmp_path / "sc.json"
    p.write_text(json.dumps(user).replace('"0.032"', "0.032").replace('"0.064"', "0.064"))
    loaded = load_controller(p, g)
    assert loaded.inputs == sc.inputs and check_spec_asr(loaded, g).verdict == HOLDS
    # with a state-dependent input map
    sc2 = ControllerAutomaton(sc.states, sc.initial, sc.inputs, sc.transitions,
                              input_map={(1, 0): 1}, labels=sc.labels)
    back2 = ControllerAutomaton.from_json(json.loads(json.dumps(sc2.to_json())), g)
    assert back2.input_map == {(1, 0): 1}


@pytest.mark.parametrize("patch,path", [
    (lambda d: d["states"][0].update(mode="zz"), "controller.states[0].mode"),
    (lambda d: d["states"][0].update(point=["0.005", "0"]), "controller.states[0].point[0]"),
    (lambda d: d["states"][0].update(point=["0.5", "0"]), "controller.states[0].point"),
    (lambda d: d["states"][0].update(point=[0.01, "0"]), "controller.states[0].point[0]"),
    (lambda d: d["transitions"][0].__setitem__(2, 10 ** 6), "controller.transitions[0][2]"),
    (lambda d: d["transitions"][0].__setitem__(1, True), "controller.transitions[0][1]"),
    (lambda d: d["inputs"].__setitem__(0, ["0.5"]), "controller.inputs[0]"),
    (lambda d: d["initial"].append(-1), "controller.initial[1]"),
    (lambda d: d.update(extra=1), "controller.extra"),
    (lambda d: d["states"].append(dict(d["states"][0])), "controller.states["),
])
def test_json_validation_errors(paper, paper_sc, patch, path):
    design, g = paper
    _, _, sc = paper_sc
    data = json.loads(json.dumps(sc.to_json()))
    patch(data)
    with pytest.raises(DesignError) as e:
        ControllerAutomaton.from_json(data, g)
    assert e.value.path.startswith(path)


# ------------------------------------------------------------- the paper's example
def test_paper_embedded_specification(paper, paper_sc):
    design, g = paper
    spec = design.controller.specification
    res, band, sc = paper_sc
    assert spec.kind == "recurrence" and spec.safe is None
    S = g.system
    assert (S.n_states, S.n_transitions) == (6724, 28044)
    print(f"\nembedded spec ({spec.note}): winning {res.n_winning}/{S.n_states}, "
          f"realisable {res.realisable}, {res.seconds * 1e3:.2f} ms")
    print(f"tightest recurrence band δ = {band.delta} ({float(band.delta)}), "
          f"Ŝ_C (reachable, permissive): {sc.n_states} states, {sc.n_transitions} transitions")
    assert res.kind == "recurrence"


def test_tightest_bands_on_the_paper(paper):
    design, g = paper
    a = design.controller.specification.target.constraints[0].a
    cands = band_candidates(g, a, 1)
    make = lambda d: band_region(a, 1, d)  # noqa: E731
    rec = tightest_band(g, make, cands, kind="recurrence")
    stay = tightest_band(g, make, cands, kind="reach-stay")
    assert rec.delta == F(14367, 100000)       # |y_c − 1| ≤ 0.14367
    assert stay.delta == F(146339, 250000)     # |y_c − 1| ≤ 0.585356
    for band, kind in ((rec, "recurrence"), (stay, "reach-stay")):
        i = cands.index(band.delta)
        below = synthesize(g.system, kind, None, region_mask(g, make(cands[i - 1])))
        assert band.result.realisable and not below.realisable
        assert len(band.probes) <= 12               # bisection over 421 candidates
    # the claim of docs/specifications.md: with dropouts, reach-and-stay in the band that
    # recurrence achieves is impossible, and so is any band narrower than ±0.585
    assert not synthesize(g.system, "reach-stay", None, region_mask(g, make(rec.delta))).realisable
    assert not synthesize(g.system, "reach-stay", None, region_mask(g, make(F(1, 2)))).realisable
    # the whole domain is safe (an input keeping every successor inside exists everywhere)
    assert safety(g.system).winning.all()


def test_game_is_cached_per_system(paper):
    _, g = paper
    assert Game.of(g.system) is Game.of(g.system)


def test_predecessor_lists_agree_between_numpy_and_scipy(monkeypatch):
    """Game's predecessor lists: the numpy stable sort (small games) and scipy's CSR → CSC
    counting sort (large ones) give the same arrays."""
    import sys as _sys
    import relcheck.synthesis.game as syn
    rng = random.Random(5)
    S = random_system(rng, 40, 3)
    monkeypatch.setattr(syn, "_SCIPY_FROM", 10 ** 12)
    monkeypatch.delitem(_sys.modules, "scipy.sparse", raising=False)
    a = syn.Game(S)
    monkeypatch.setattr(syn, "_SCIPY_FROM", 0)
    b = syn.Game(S)
    assert np.array_equal(a.pred_ptr, b.pred_ptr) and np.array_equal(a.pred_pair, b.pred_pair)
    assert a.pred_pair.dtype == b.pred_pair.dtype
