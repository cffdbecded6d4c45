"""The pipeline obligations' verdict table: spec.asr, side.restrictive-rc, thm1, ctrl.nonblocking,
thm2, thm3 and thm4, each with at least two satisfied and two violated cases, decided by
`relcheck.pipeline.certify.certify` on small designs (tests/designs/pipeline/ and variants of
tests/designs/small_loop.toml).  The relation obligations have their own table
(tests/test_verdict_table.py).

Every violated verdict must carry a replayed counterexample; several are also re-checked
here without the checker's code (the missing successor of spec.asr against Ŝ's transition
table, thm1's counterexample pair against Ŝ_C, the blocking belief's inputs against Ŝ)."""
from __future__ import annotations

import json
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.pipeline.certify import certify
from relcheck.io.loader import load_design
from relcheck.obligations.context import CheckContext
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec

H, V, U = "holds", "violated", "unknown"
HERE = Path(__file__).parent / "designs"
PIPELINE = ("spec.asr", "side.restrictive-rc", "thm1.state-feedback", "ctrl.nonblocking",
            "thm2.observer", "thm3.bold-rc", "thm4.closed-loop")


def _small():
    return load_design(HERE / "small_loop.toml")


def _rel(d, role, **kw):
    return replace(d, relations={**d.relations, role: replace(d.relations[role], **kw)})


def _sc_json(d):
    g = CheckContext(d).relation("c").grid
    return build_sc(g, synthesize_spec(g, d.controller.specification)).to_json()


def _automaton(mutate):
    """small_loop with its synthesised Ŝ_C given back as an explicit automaton, mutated."""
    def build(tmp: Path):
        d = _small()
        data = _sc_json(d)
        mutate(data)
        p = tmp / f"sc-{mutate.__name__}.json"
        p.write_text(json.dumps(data))
        return replace(d, controller=replace(d.controller, automaton=str(p)))
    return build


def unchanged(data):
    pass


def drop_a_successor(data):
    """Remove one successor of a (state, input) pair that keeps another one."""
    t = data["transitions"]
    count = {}
    for i, v, _ in t:
        count[(i, v)] = count.get((i, v), 0) + 1
    k = next(k for k, (i, v, _) in enumerate(t) if count[(i, v)] > 1)
    t.pop(k)


def foreign_initial(data):
    """Declare initial a controller state whose Ŝ state is not initial (Def. 3 of the ASR, cond. 1)."""
    data["initial"] = sorted(set(data["initial"]) | {len(data["states"]) - 1})


def _state_dependent(v_from, v_to, nth):
    def mutate(data):
        """Realise controller input v_from by the Ŝ input v_to at one state (R̂_C depends on the state)."""
        states = sorted({i for i, v, _ in data["transitions"] if v == v_from})
        data["input_map"] = [[states[nth], v_from, v_to]]
    mutate.__name__ = f"state_dependent_{v_from}_{v_to}_{nth}"
    return mutate


CASES = {
    # name: (builder(tmp) -> design, what it is)
    "small-loop": (lambda tmp: _small(), "tests/designs/small_loop.toml: certifies directly"),
    "spare-mode": (lambda tmp: load_design(HERE / "pipeline" / "spare-mode.toml"),
                   "c.acasr.step fails only in a mode S_C never reaches"),
    "c-kappa-tight": (lambda tmp: _rel(_small(), "c", kappa=F(4, 1000)), "κ = 0.004 < η = 0.005"),
    "c-beta-small": (lambda tmp: _rel(_small(), "c", beta=F(2, 5)), "β = 0.4 < ‖A‖ = 0.5"),
    "o-kappa-tight": (lambda tmp: _rel(_small(), "o", kappa=F(1, 100)), "κ' = 0.01 < η' = 0.025"),
    "o-beta-small": (lambda tmp: _rel(_small(), "o", beta=F(2, 5)), "β' = 0.4 < ‖A‖ = 0.5"),
    "thm3-construction": (lambda tmp: load_design(HERE / "pipeline" / "thm3-construction.toml"),
                          "the observer keeps a candidate the controller's candidates do not cover"),
    "thm3-construction-b": (lambda tmp: load_design(HERE / "pipeline" / "thm3-construction-b.toml"),
                            "the same with the target [0.2, 0.3]"),
    "coarse-sensor": (lambda tmp: load_design(HERE / "pipeline" / "coarse-sensor.toml"),
                      "the thm3 construction with a sensor step 0.15: a belief blocks"),
    "blocking-belief": (lambda tmp: load_design(HERE / "pipeline" / "blocking-belief.toml"),
                        "two initial points with one measurement and no common input"),
    "initial-box": (lambda tmp: load_design(HERE / "pipeline" / "initial-box.toml"), "ξ0 ∈ [0, 0.02]"),
    "initial-box-uncovered": (lambda tmp: load_design(HERE / "pipeline" / "initial-box-uncovered.toml"),
                              "ξ0 ∈ [0, 0.02], c-initial states 0 and 0.01 only"),
    "two-edges": (lambda tmp: load_design(HERE / "pipeline" / "two-edges.toml"), "two edges from ok into ok"),
    "o-radius-decreasing": (lambda tmp: load_design(HERE / "pipeline" / "o-radius-decreasing.toml"),
                            "Ř's radius ρ(ε) = 0.02 − 0.5ε shrinks with ε: largest at κ', not at the band's top"),
    "o-radius-scaled": (lambda tmp: _rel(_small(), "o", scale=F(2)), "Ř's radius ρ(ε) = 2ε"),
    "automaton-unchanged": (_automaton(unchanged), "the synthesised Ŝ_C given back as a file"),
    "automaton-missing-successor": (_automaton(drop_a_successor), "Ŝ_C misses a successor of Ŝ"),
    "automaton-foreign-initial": (_automaton(foreign_initial), "an initial state of Ŝ_C that Ŝ does not start from"),
    "automaton-input-map": (_automaton(_state_dependent(0, 1, 1)), "û_C = 0.1 realised by û = 0.2 at one state"),
    "automaton-input-map-b": (_automaton(_state_dependent(1, 0, 0)), "û_C = 0.2 realised by û = 0.1 at one state"),
}

TABLE = [
    ("small-loop", "spec.asr", H, "synthesised Ŝ_C"),
    ("spare-mode", "spec.asr", H, "synthesised Ŝ_C"),
    ("automaton-unchanged", "spec.asr", H, "the same Ŝ_C read from a file"),
    ("automaton-missing-successor", "spec.asr", V, "cond. 2: a successor of Ŝ has no counterpart"),
    ("automaton-foreign-initial", "spec.asr", V, "cond. 1: an initial state not related to an initial state of Ŝ"),
    ("automaton-input-map", "spec.asr", V, "the map sends û_C's successors elsewhere"),

    ("small-loop", "side.restrictive-rc", H, "R̂_C the identity"),
    ("automaton-unchanged", "side.restrictive-rc", H, "R̂_C the identity"),
    ("automaton-input-map", "side.restrictive-rc", V, "û_C = 0.1 ↦ û ∈ {0.1, 0.2} depending on the state"),
    ("automaton-input-map-b", "side.restrictive-rc", V, "û_C = 0.2 ↦ û ∈ {0.1, 0.2} depending on the state"),

    ("small-loop", "thm1.state-feedback", H, "by Thm. 1"),
    ("spare-mode", "thm1.state-feedback", H, "directly on S_C: the failing cells are never reached"),
    ("c-kappa-tight", "thm1.state-feedback", V, "the too-small κ fails on a reachable pair of S_C"),
    ("c-beta-small", "thm1.state-feedback", V, "the too-small β fails on a reachable pair of S_C"),

    ("small-loop", "ctrl.nonblocking", H, "every belief has a common input"),
    ("thm3-construction", "ctrl.nonblocking", H, "every belief has a common input"),
    ("coarse-sensor", "ctrl.nonblocking", V, "a reachable belief blocks, the belief game loses"),
    ("blocking-belief", "ctrl.nonblocking", V, "the initial belief has no common input"),

    ("small-loop", "thm2.observer", H, "o-relation holds"),
    ("spare-mode", "thm2.observer", H, "o.acsr.step fails only in the unreachable mode"),
    ("o-kappa-tight", "thm2.observer", V, "κ' too small"),
    ("o-beta-small", "thm2.observer", V, "β' too small"),
    ("blocking-belief", "thm2.observer", V, "o.acsr.step fails at the domain edge"),

    ("small-loop", "thm3.bold-rc", H, "the candidates cover the observer's"),
    ("blocking-belief", "thm3.bold-rc", H, "the candidates cover the observer's"),
    ("thm3-construction", "thm3.bold-rc", V, "a refined observer candidate not covered"),
    ("thm3-construction-b", "thm3.bold-rc", V, "a refined observer candidate not covered"),

    ("small-loop", "thm4.closed-loop", H, "directly (the output condition fails)"),
    ("spare-mode", "thm4.closed-loop", H, "directly (c- and o-steps fail off the closed loop)"),
    ("thm3-construction", "thm4.closed-loop", H, "directly, although thm3 fails"),
    ("o-kappa-tight", "thm4.closed-loop", V, "the plant escapes the observer's candidates"),
    ("c-beta-small", "thm4.closed-loop", V, "the plant escapes the controller's candidates"),
    ("initial-box", "thm4.closed-loop", H, "every ξ0 of the box is related to the initial state of y0"),
    ("initial-box", "ctrl.nonblocking", H, "the initial belief's three candidates share an input"),
    ("initial-box-uncovered", "thm4.closed-loop", V, "ξ0 ∈ (0.015, 0.02] is related to no initial candidate"),
    ("two-edges", "thm2.observer", H, "every edge paired with every abstract successor of its target mode"),
    ("two-edges", "thm4.closed-loop", H, "the same for the controller"),
    # the band's bounding box of ξ must use the largest radius of the band, wherever it is
    ("o-radius-decreasing", "thm2.observer", V, "the plant leaves the observer's candidates at ε = κ'"),
    ("o-radius-decreasing", "thm4.closed-loop", V, "the same in the closed loop"),
    ("o-radius-scaled", "thm2.observer", H, "a non-unit radius"),
    ("o-radius-scaled", "thm4.closed-loop", H, "a non-unit radius"),
    ("o-radius-scaled", "thm3.bold-rc", U, "thm3 is decided for unit radii only: unknown, with the reason"),
]


@pytest.fixture(scope="module")
def certs(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("pipeline-table")
    cache = {}

    def get(name):
        if name not in cache:
            cache[name] = certify(CASES[name][0](tmp), tightest=False)
        return cache[name]
    return get


def test_every_pipeline_obligation_has_two_satisfied_and_two_violated_cases():
    for oid in PIPELINE:
        got = [e for _, o, e, _ in TABLE if o == oid]
        assert got.count(H) >= 2 and got.count(V) >= 2, (oid, got)
    assert {n for n, *_ in TABLE} == set(CASES)


def test_pipeline_case_files_are_all_used():
    files = {p.stem for p in (HERE / "pipeline").glob("*.toml")}
    assert files <= set(CASES), files - set(CASES)


@pytest.mark.parametrize("name,oid,expected,what", TABLE, ids=[f"{n}:{o}" for n, o, *_ in TABLE])
def test_pipeline_verdict(certs, name, oid, expected, what):
    cert = certs(name)
    r = cert.result(oid)
    assert r is not None, f"{name}: {oid} was not run ({cert.basis})"
    assert r.verdict == expected, f"{name} ({CASES[name][1]}): {oid} is {r.verdict}, want {expected}: {r.reason}"
    if expected == V:
        assert r.counterexample is not None and r.counterexample.replayed
        assert r.counterexample.summary


# ------------------------------------------------- checks that do not use the checker
def test_spec_asr_counterexample_is_a_real_missing_successor(certs):
    cert = certs("automaton-missing-successor")
    ce = cert.result("spec.asr").counterexample.data
    g = cert.ctx.relation("c").grid
    sc = cert.sc
    x, x2 = ce["state"]["id"], ce["missing_successor"]["id"]
    i = sc.states.index(x)
    v = next(v for v, u in enumerate(sc.inputs) if [str(c) for c in u] == [str(F(c)) for c in ce["controller_input"]])
    assert x2 in g.system.post(x, sc.base_input(i, v)).tolist()             # Ŝ moves there
    assert x2 not in [sc.states[j] for j in sc.system().post(i, v).tolist()]  # Ŝ_C does not


def test_thm1_counterexample_lies_on_a_pair_of_sc(certs):
    for name in ("c-kappa-tight", "c-beta-small"):
        cert = certs(name)
        ce = cert.result("thm1.state-feedback").counterexample.data
        g = cert.ctx.relation("c").grid
        sid = g.state_id(ce["mode"], tuple(ce["cell"]["index"]))
        j = [tuple(str(c) for c in u) for u in g.inputs].index(tuple(str(F(c)) for c in ce["abstract_input"]))
        sc = cert.sc
        assert ce["in_S_C"] and sid in sc.states
        i = sc.states.index(sid)
        assert any(sc.base_input(i, v) == j for v in sc.system().enabled(i))


def test_thm1_direct_route_is_named(certs):
    r = certs("spare-mode").result("thm1.state-feedback")
    assert r.verdict == H and "directly on S_C" in r.route
    assert certs("spare-mode").result("c.acasr.step").verdict == V
    assert r.details["S_C_pairs"] > 0


def test_blocking_belief_has_no_common_input(certs):
    cert = certs("blocking-belief")
    ce = cert.result("ctrl.nonblocking").counterexample.data
    g = cert.ctx.relation("c").grid
    enabled = [set(g.system.enabled(g.state_id(c["mode"], g.lattice.round_point([F(p) for p in c["point"]]))))
               for c in ce["candidates"]]
    assert len(enabled) >= 2 and not set.intersection(*enabled)
    assert cert.verdict == V and "ctrl.nonblocking" in cert.basis


def test_initial_state_is_chosen_from_the_measurement_only(certs):
    """Both plant initial points measure y0 = 0: the controller has one initial state whose
    candidates cover both (it never needs the plant's initial point)."""
    K = certs("blocking-belief").controller
    assert list(K.initial_by_y) == [(F(0),)] and len(K.initial) == 1
    cands, _ = K.states[K.initial[0]]
    assert len(cands) == 2


def test_spec_states_and_composed_states_agree_when_spec_asr_holds(certs):
    for name in ("small-loop", "spare-mode", "automaton-unchanged"):
        s = certs(name).sizes
        assert s["composed_states"] == s["spec_states"] > 0
        assert type(s["composed_states"]) is int


def test_initial_box_gives_exact_initial_beliefs(certs):
    """ξ0 ∈ [0, 0.02] all measure y0 = 0: one initial controller state with the c-cells
    0, 0.01, 0.02 as candidates and the o-cell 0 as the observer's belief."""
    cert = certs("initial-box")
    K = cert.controller
    assert list(K.initial_by_y) == [(F(0),)]
    cands, b = K.states[K.initial_by_y[(F(0),)]]
    g, og = cert.ctx.relation("c").grid, cert.ctx.relation("o").grid
    assert sorted(g.lattice.point(g.state_of(K.sc.states[i])[1])[0] for i in cands) == [0, F(1, 100), F(1, 50)]
    assert [og.lattice.point(og.state_of(x)[1])[0] for x in K.observer.beliefs[b]] == [0]


def test_initial_box_counterexample_is_uncovered(certs):
    cert = certs("initial-box-uncovered")
    assert cert.result("c.acasr.init").verdict == H        # Def. 3 only asks each x̂0 for some ξ0
    ce = cert.result("thm4.closed-loop").counterexample.data
    x0 = F(ce["plant_initial"][0])
    assert 0 <= x0 <= F(1, 50) and min(abs(x0), abs(x0 - F(1, 100))) > F(1, 200)


def test_simulate_from_an_initial_box(certs):
    from relcheck.pipeline.simulate import simulate
    cert = certs("initial-box")
    for seed in range(3):
        tr = simulate(cert.design, cert.controller, steps=20, seed=seed)
        x0 = tr.records[0].xi[0]
        assert 0 <= x0 <= F(1, 50)
        assert len(tr.records) == 21


def test_observer_pairs_each_edge_with_every_successor_of_its_target_mode(certs):
    """With two edges into one mode, an abstract successor is kept for y' when the plant's
    successor along *any* edge into its mode can be near it and measure y'."""
    from relcheck.systems.observer import output_range
    cert = certs("two-edges")
    obs = cert.controller.observer
    rm, grid, plant = obs.rm, obs.grid, obs.rm.plant
    r_next = rm.radius(rm.rel.kappa + rm.rel.beta * obs.eps_star)
    cross = 0
    for b in range(min(len(obs.beliefs), 12)):
        for j in range(len(grid.inputs)):
            succ = obs.successors(b, j)
            for sid in obs.beliefs[b]:
                if j not in grid.system.enabled(sid):
                    continue
                m = grid.state_of(sid)[0]
                for e in plant.edges_from(m):
                    for dst in map(int, grid.system.post(sid, j)):
                        m2, k2 = grid.state_of(dst)
                        if m2 != e.target:
                            continue
                        for y in output_range(plant, m2, grid.lattice.point(k2), [r_next / w for w in rm.weights]):
                            if obs.consistent(sid, e, dst, j, y):
                                assert y in succ and dst in obs.beliefs[succ[y]], (b, j, sid, e.map, dst, y)
                                nominal = grid.lattice.round_point(plant.maps[e.map].apply(grid.lattice.point(grid.state_of(sid)[1]), grid.inputs[j]))
                                cross += tuple(nominal) != tuple(k2)
    assert cross > 0      # some kept successor is another edge's rounding: the case the pairing is for
