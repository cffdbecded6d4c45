"""The deployable controller (issue 16; docs/deployment.md): Hopcroft minimisation against
known minimal machines and a brute-force equivalence, the compatible merges, the
determinisation (non-blocking and winning), thm4.deployed and ctrl.nonblocking.deployed
with satisfied and violated cases (a wrong choice refuted with a replayed counterexample),
the JSON form, and the lost belief game reported as a construction failure (issue 14,
item 8)."""
from __future__ import annotations

import copy
import json
import random
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.model.errors import DesignError
from relcheck.obligations import deployed as dep
from relcheck.obligations.replay import plant_output
from relcheck.pipeline.certify import certify
from relcheck.systems.deployed import DeployedController, DeployedRun, class_of, merge_compatible, quotient
from relcheck.systems.moore import coarsest_partition, is_bisimulation, minimise

H, V, U = "holds", "violated", "unknown"
PIPELINE = Path(__file__).parent / "designs" / "pipeline"


# ------------------------------------------------------------------ Hopcroft
def _letters(trans):
    return sorted({a for t in trans for a in t}, key=repr)


def _equivalent_pairs(out, trans):
    """Brute force, independent of the partition code: p ~ q iff no pair reachable from
    (p, q) in the product (a missing transition goes to a sink) has different outputs."""
    n = len(out)
    sink = n
    letters = _letters(trans)
    o = list(out)
    t = [dict(x) for x in trans] + [{}]
    step = lambda s, a: t[s].get(a, sink) if s != sink else sink
    eq = {}
    for p in range(n):
        for q in range(n):
            seen, todo, ok = {(p, q)}, [(p, q)], True
            while todo:
                a, b = todo.pop()
                if (a == sink or b == sink) and a != b or (a != sink and b != sink and o[a] != o[b]):
                    ok = False
                    break
                for c in letters:
                    nxt = (step(a, c), step(b, c))
                    if nxt not in seen:
                        seen.add(nxt)
                        todo.append(nxt)
            eq[(p, q)] = ok
    return eq


def _random_machine(rng, n, letters, outputs, density):
    out = [rng.choice(outputs) for _ in range(n)]
    trans = [{a: rng.randrange(n) for a in letters if rng.random() < density} for _ in range(n)]
    return out, trans


# the textbook DFA of Hopcroft, Motwani & Ullman (Fig. 4.8): A..H over {0, 1}, accepting C;
# its minimal DFA has the classes {A,E}, {B,H}, {C}, {D,F}, {G} (D is unreachable from A)
HMU = {"A": ("B", "F"), "B": ("G", "C"), "C": ("A", "C"), "D": ("C", "G"), "E": ("H", "F"), "F": ("C", "G"),
       "G": ("G", "E"), "H": ("G", "C")}


def test_hopcroft_textbook_dfa():
    names = sorted(HMU)
    idx = {s: i for i, s in enumerate(names)}
    out = [s == "C" for s in names]
    trans = [{0: idx[HMU[s][0]], 1: idx[HMU[s][1]]} for s in names]
    raw = coarsest_partition(out, trans)
    classes = {frozenset(s for s in names if raw[idx[s]] == b) for b in set(raw)}
    assert classes == {frozenset("AE"), frozenset("BH"), frozenset("C"), frozenset("DF"), frozenset("G")}
    block_of, cls, out2, trans2 = minimise(out, trans, [idx["A"]])
    assert len(cls) == 5 and block_of[idx["A"]] == 0
    assert is_bisimulation(block_of, out, trans, out2, trans2) is None


def test_hopcroft_moore_counter():
    """A mod-6 counter whose output is the count mod 3 is a mod-3 counter (3 states); with
    the output mod 2 as well (mod 6) nothing merges."""
    trans = [{"tick": (i + 1) % 6} for i in range(6)]
    assert len(minimise([i % 3 for i in range(6)], trans, [0])[1]) == 3
    assert len(minimise([i for i in range(6)], trans, [0])[1]) == 6
    assert len(minimise([0] * 6, trans, [0])[1]) == 1


def test_hopcroft_missing_transition_separates_and_unreachable_is_dropped():
    out = ["u", "u", "u", "v"]
    trans = [{"a": 1}, {"a": 1, "b": 1}, {"a": 2}, {}]
    block_of, cls, _, _ = minimise(out, trans, [0])
    assert block_of[0] != block_of[1]            # 1 has a transition on b, 0 has none
    assert block_of[3] is None                   # unreachable from 0
    assert block_of[2] is None                   # unreachable, and not equivalent to 0 (after a, b is missing)
    assert cls == [[0], [1]]


@pytest.mark.parametrize("seed", range(120))
def test_hopcroft_matches_brute_force_equivalence(seed):
    rng = random.Random(seed)
    n = rng.randint(1, 11)
    letters = list(range(rng.randint(1, 3)))
    out, trans = _random_machine(rng, n, letters, ["a", "b", "c"][:rng.randint(1, 3)], rng.choice([0.5, 0.8, 1.0]))
    raw = coarsest_partition(out, trans)
    eq = _equivalent_pairs(out, trans)
    for p in range(n):
        for q in range(n):
            assert (raw[p] == raw[q]) == eq[(p, q)], (seed, p, q)
    init = [rng.randrange(n)]
    block_of, cls, out2, trans2 = minimise(out, trans, init)
    assert is_bisimulation(block_of, out, trans, out2, trans2) is None
    # minimal: the new states are pairwise inequivalent
    eq2 = _equivalent_pairs(out2, trans2)
    assert all(not eq2[(a, b)] for a in range(len(out2)) for b in range(len(out2)) if a != b)


def test_bisimulation_check_rejects_a_wrong_quotient():
    out, trans = ["u", "u"], [{"a": 1}, {"a": 0, "b": 0}]
    assert is_bisimulation([0, 0], out, trans, ["u"], [{"a": 0}]) is not None
    assert is_bisimulation([0, 1], out, trans, ["u", "v"], [{"a": 1}, {"a": 0, "b": 0}]) is not None


# ------------------------------------------------------------------ compatible merges
def _compatible(cls, out, trans):
    """Each class has one output and, per letter, the defined successors of its members lie
    in one class (independent of merge_compatible)."""
    for c in set(cls):
        members = [s for s in range(len(out)) if cls[s] == c]
        if len({out[s] for s in members}) != 1:
            return False
        for a in _letters(trans):
            if len({cls[trans[s][a]] for s in members if a in trans[s]}) > 1:
                return False
    return True


def test_compatible_merge_uses_missing_measurements():
    # 0 --a--> 1, 1 --b--> 1, both output u: Hopcroft keeps 2 states, the merge 1
    out, trans = ["u", "u"], [{"a": 1}, {"b": 1}]
    assert len(minimise(out, trans, [0])[1]) == 2
    assert merge_compatible(out, trans, [0]) == [0, 0]
    # a forced merge that would join different outputs is refused
    out, trans = ["u", "u", "v", "w"], [{"a": 2}, {"a": 3}, {}, {}]
    cls = merge_compatible(out, trans, [0, 1])
    assert cls[0] != cls[1] and _compatible(cls, out, trans)


@pytest.mark.parametrize("seed", range(60))
def test_compatible_merge_after_hopcroft_is_compatible_on_the_original(seed):
    rng = random.Random(1000 + seed)
    n = rng.randint(1, 12)
    out, trans = _random_machine(rng, n, [0, 1, 2], ["a", "b"], rng.choice([0.3, 0.6, 0.9]))
    init = [0]
    block_of, _, out2, trans2 = minimise(out, trans, init)
    cls2 = merge_compatible(out2, trans2, [block_of[s] for s in init])
    assert _compatible(cls2, out2, trans2) and len(set(cls2)) <= len(out2)
    reach = [s for s in range(n) if block_of[s] is not None]
    cls = {s: cls2[block_of[s]] for s in reach}
    for s in reach:                        # composed with Hopcroft: compatible on the original machine
        for a, t in trans[s].items():
            assert t in cls
            for r in reach:
                if cls[r] == cls[s]:
                    assert out[r] == out[s]
                    if a in trans[r]:
                        assert cls[trans[r][a]] == cls[t]


# ------------------------------------------------------------------ the shipped designs
@pytest.fixture(scope="module")
def paper():
    return certify(load_design(), tightest=False)


@pytest.fixture(scope="module")
def quantized():
    return certify(load_design("quantized-inputs"), tightest=False)


def _v(cert):
    return {r.id: r for r in cert.results}


@pytest.mark.parametrize("which", ["paper", "quantized"])
def test_deployed_controller_is_certified_and_small(which, request):
    cert = request.getfixturevalue(which)
    K = cert.controller
    M, D = K.det, K.deployed
    assert cert.verdict == "certified" and cert.failed_stage is None
    assert _v(cert)["thm4.deployed"].verdict == H and _v(cert)["ctrl.nonblocking.deployed"].verdict == H
    assert cert.sizes["deployed_controller_states"] == D.n_states <= min(27, len(K.states))
    assert dep.quotient_failure(M, D) is None
    # M_det plays allowed inputs only: every reachable pair is expanded and winning
    win = K.game.winning()
    for m, g in enumerate(M.game_of):
        assert M.choice[m] in win[g]


@pytest.mark.parametrize("which", ["paper", "quantized"])
def test_deployed_and_determinised_agree_on_random_measurements(which, request):
    """Lockstep runs of M_det and D on random measurement sequences (from the measurements
    M_det accepts): the same input at every step, independently of the quotient check."""
    cert = request.getfixturevalue(which)
    M, D = cert.controller.det, cert.controller.deployed
    rng = random.Random(7)
    for _ in range(50):
        y0 = rng.choice(sorted(M.initial_by_y))
        m = M.initial_by_y[y0]
        s, u = D.init(y0)
        assert u == M.plant_input(m)
        for _ in range(30):
            y = rng.choice(sorted(M.trans[m]))
            m = M.trans[m][y]
            s, u = D.step(s, y)
            assert u == M.plant_input(m)


def test_paper_reuses_every_thm4_decision(paper):
    r = _v(paper)["thm4.deployed"]
    d = r.details
    assert d["reused_states"] + d["checked_states"] == d["determinised_states"]
    if d["checked_states"] == 0:
        assert r.queries == 0


def test_quantized_inputs_checks_the_new_states(quantized):
    r = _v(quantized)["thm4.deployed"]
    # M_det differs from K: its states are decided anew (by the triangle bound here, no SMT left)
    assert r.details["checked_states"] > 0 and r.verdict == "holds" and "triangle" in r.route


def _patched(cert, m, v):
    """M_det with the input of state m replaced by v, its transitions unchanged (a wrong
    deterministic choice), and the deployed machine rebuilt from it."""
    M = copy.copy(cert.controller.det)
    M.choice = dict(M.choice)
    M.choice[m] = v
    M.same_as_K = {k: x for k, x in M.same_as_K.items() if k != m}
    return M, quotient(M, cert.design)


def _find_wrong(cert, enabled: bool):
    """A state of M_det and another input that is (or is not) enabled for all its candidates."""
    M, K = cert.controller.det, cert.controller
    for m in range(len(M.states)):
        cands = M.states[m][0]
        for v in range(len(K.sc.inputs)):
            if v == M.choice[m]:
                continue
            ok = all(K._enabled[i, v] for i in cands)
            if ok == enabled and (not enabled or M.matched_inputs(v, cands) is not None):
                return m, v
    return None


def test_thm4_deployed_refutes_a_wrong_choice_with_a_replayed_counterexample(paper):
    found = _find_wrong(paper, enabled=True)
    assert found is not None
    m, v = found
    M, D = _patched(paper, m, v)
    ctx = paper.ctx
    r = dep.thm4_deployed(ctx, paper.controller, M, D, _v(paper)["thm4.closed-loop"])
    assert r.verdict == V and r.counterexample.replayed
    ce = r.counterexample.data
    assert ce["member"] in D.members[ce["deployed_state"]]
    assert r.counterexample.summary.startswith(f"deployed state {ce['deployed_state']} (member {ce['member']}")
    # independent replay of the plant step from the counterexample's own data
    plant = ctx.design.plant
    e = next(e for e in plant.edges if f"{e.source}→{e.target} ({e.map})" == ce["edge"])
    xi = tuple(F(x) for x in ce["plant_state"])
    u = tuple(F(x) for x in ce["plant_input"])
    xp = plant.maps[e.map].apply(xi, u, None)
    assert [str(x) for x in xp] == ce["plant_successor"]
    assert [str(x) for x in plant_output(plant, e.target, xp)] == ce["measurement"]
    assert u == M.plant_input(ce["member"])


def test_ctrl_nonblocking_deployed_refutes_a_disabled_input(paper):
    found = _find_wrong(paper, enabled=False)
    assert found is not None
    m, v = found
    M, D = _patched(paper, m, v)
    r = dep.ctrl_nonblocking_deployed(paper.ctx, M, D)
    assert r.verdict == V and r.counterexample.replayed
    ce = r.counterexample.data
    assert ce["member"] == m and m in D.members[ce["deployed_state"]]
    # independently: the input is not enabled at some candidate in Ŝ_C's own table
    sysc = paper.sc.system()
    assert any(v not in set(map(int, sysc.enabled(int(i)))) for i in ce["enabled_inputs_per_candidate"])


def test_a_wrong_merge_is_never_certified(paper):
    """A deployed machine that is not a quotient of M_det: thm4.deployed is unknown, with
    the reason, never holds."""
    M, D = paper.controller.det, copy.deepcopy(paper.controller.deployed)
    D.members = [list(range(len(M.states)))]          # everything in one class
    D.out, D.trans = [D.out[0]], [{y: 0 for t in D.trans for y in t}]
    D.initial_by_y = {y: 0 for y in D.initial_by_y}
    r = dep.thm4_deployed(paper.ctx, paper.controller, M, D, _v(paper)["thm4.closed-loop"])
    assert r.verdict == U and "not a quotient" in r.reason


def test_deployed_run_simulates_the_deployed_machine(paper):
    from relcheck.pipeline.simulate import simulate
    K = paper.controller
    run = DeployedRun(K.det, K.deployed)
    for seed in (0, 3):
        tr = simulate(paper.design, run, steps=30, seed=seed, dropout_rate=0.4)
        s, u = K.deployed.init(tr.records[0].y)
        assert tr.records[0].q == s
        for r in tr.steps:            # a record: the input the state before chose, then the new state
            assert r.q_from == s and tuple(r.u) == u and K.deployed.inputs[r.input_index] == u
            s, u = K.deployed.step(s, r.y)
            assert r.q == s


# ------------------------------------------------------------------ JSON
def test_json_round_trip(paper):
    D = paper.controller.deployed
    data = json.loads(json.dumps(D.to_json()))
    D2 = DeployedController.from_json(data)
    assert (D2.inputs, D2.out, D2.trans, D2.initial_by_y) == (D.inputs, D.out, D.trans, D.initial_by_y)
    assert D2.design["sha256"] == D.design["sha256"] and len(D.design["sha256"]) == 64


def _bad(mutate):
    def f(data):
        mutate(data)
        return data
    return f


BAD_JSON = [
    ("kind", _bad(lambda d: d.update(kind="relcheck.output-feedback-controller")), "controller.kind"),
    ("format", _bad(lambda d: d.update(format=2)), "controller.format"),
    ("input index", _bad(lambda d: d["states"][0].update(input=99)), "controller.states[0].input"),
    ("target", _bad(lambda d: d["states"][0]["transitions"][0].update(to=-1)), "controller.states[0].transitions[0].to"),
    ("float", _bad(lambda d: d["inputs"][0].__setitem__(0, 0.032)), "controller.inputs[0][0]"),
    ("dimension", _bad(lambda d: d["states"][0]["transitions"][0].update(measurement=["0", "1"])),
     "controller.states[0].transitions[0].measurement"),
    ("duplicate", _bad(lambda d: d["states"][0]["transitions"].append(dict(d["states"][0]["transitions"][0]))),
     "controller.states[0].transitions"),
    ("no initial", _bad(lambda d: d.update(initial_by_measurement=[])), "controller.initial_by_measurement"),
    ("id order", _bad(lambda d: d["states"][0].update(id=5)), "controller.states[0].id"),
]


@pytest.mark.parametrize("what,mutate,path", BAD_JSON, ids=[b[0] for b in BAD_JSON])
def test_malformed_deployed_json_names_the_key(paper, what, mutate, path):
    data = mutate(json.loads(json.dumps(paper.controller.deployed.to_json())))
    with pytest.raises(DesignError) as ei:
        DeployedController.from_json(data)
    assert ei.value.path.startswith(path), (what, ei.value.path)


# ------------------------------------------------------------------ a lost belief game
@pytest.fixture(scope="module")
def coarse():
    return certify(load_design(PIPELINE / "coarse-sensor.toml"), tightest=False)


def test_lost_game_is_a_construction_failure_with_a_witness(coarse):
    cert = coarse
    assert cert.verdict == V and cert.failed_stage == "construction"
    assert cert.basis.startswith("no output-feedback controller in this construction: the belief game is lost at")
    w = cert.extra["belief_game"]
    K = cert.controller
    assert not K.game_won and K.deployed is None and cert.sizes["deployed_controller_states"] is None
    sysc = cert.sc.system()
    for lost in w["lost_at"]:
        b = lost["blocking"]
        # the blocking belief really blocks, in Ŝ_C's own table (its candidates are Ŝ_C states)
        enabled = [set(map(int, sysc.enabled(int(i)))) for i in b["enabled_inputs_per_candidate"]]
        assert len(enabled) == len(b["candidates"])
        assert not enabled or not set.intersection(*enabled)
        # the path follows the game: each step's successor lost before the step's belief
        for st in lost["path"]:
            assert K.game.losing[st["to"]] < K.game.losing[st["belief"]]
    # the refutation covers every commonly enabled input of every belief it lists
    for entry in w["refutation"]:
        assert sorted(v for v in K.game.opts(entry["belief"])) == sorted(
            v for v, u in enumerate(K.sc.inputs) if [str(x) for x in u] in [i["input"] for i in entry["inputs"]])
        for i in entry["inputs"]:
            assert K.game.losing[i["to"]] < K.game.losing[entry["belief"]]


def test_ctrl_nonblocking_says_what_its_statement_says(coarse, paper):
    """Its counterexample names a state where, by its own data, no input is enabled for all
    candidates; on the paper (game won) it holds."""
    r = _v(coarse)["ctrl.nonblocking"]
    assert r.verdict == V
    per = r.counterexample.data["enabled_inputs_per_candidate"]
    assert per and not set.intersection(*(set(v) for v in per.values()))
    assert "no input is enabled for all" in r.counterexample.summary
    assert _v(paper)["ctrl.nonblocking"].verdict == H


def test_lost_game_report_validates(coarse, tmp_path):
    jsonschema = pytest.importorskip("jsonschema")
    from relcheck.io.report import write_certification
    schema = json.loads((Path(__file__).resolve().parents[1] / "relcheck" / "schemas" / "report.schema.json").read_text())
    write_certification(coarse, tmp_path)
    doc = json.loads((tmp_path / "report.json").read_text())
    jsonschema.Draft202012Validator(schema).validate(doc)
    assert doc["failed_stage"] == "construction" and doc["extra"]["belief_game"]["lost_at"]
    assert not (tmp_path / "deployed").exists()


def test_class_of_inverts_members(paper):
    M, D = paper.controller.det, paper.controller.deployed
    cls = class_of(D, len(M.states))
    assert all(m in D.members[cls[m]] for m in range(len(M.states)))
