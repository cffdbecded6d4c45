"""Observer, output-feedback controller and the theorem instances (issue: observer and
composed controller).  Satisfied and violated cases; counterexamples replayed exactly."""
from dataclasses import replace
from fractions import Fraction as F
import json

import pytest

from relcheck.pipeline.certify import certify
from relcheck.systems.controller import ControllerTable, build_controller
from relcheck.model.errors import LimitExceeded
from relcheck.obligations.context import CheckContext
from relcheck.obligations.replay import plant_output
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec


def _verdicts(cert):
    return {r.id: r.verdict for r in cert.results}


def test_small_loop_certifies(small_loop_cert):
    v = _verdicts(small_loop_cert)
    assert small_loop_cert.verdict == "certified"
    for oid in ("ctrl.nonblocking", "thm2.observer", "thm3.bold-rc", "thm4.closed-loop", "spec.asr", "thm1.state-feedback"):
        assert v[oid] == "holds", oid
    # the output condition fails here too: certification is direct, and says so
    assert v["o.output-consistency"] == "violated"
    assert small_loop_cert.basis.startswith("directly")


def test_controller_invariants(small_loop_cert):
    """Every reachable state chooses an input enabled for all its candidates, and the
    candidates of a successor are Ŝ_C successors of the candidates (Defs. 6, 7)."""
    K = small_loop_cert.controller
    sysc = K.sc.system()
    for q, (cands, b) in enumerate(K.states):
        v = K.choice[q]
        assert v is not None and cands
        assert all(v in sysc.enabled(i) for i in cands)
        for y, q2 in K.trans[q].items():
            succ = {int(t) for i in cands for t in sysc.post(i, v)}
            assert K.states[q2][0] <= succ


def test_closed_loop_traces_stay_related(small_loop_cert):
    """Exact replay of every 3-step adversarial trace from the initial state: the plant
    state stays within the bands of some candidate of the controller and of the observer."""
    K = small_loop_cert.controller
    plant = K.c.plant
    lat_c, lat_o = K.c.grid.lattice, K.o.grid.lattice

    def related(q, mode, xi):
        cands, b = K.states[q]
        ok_c = any(K.c.grid.state_of(K.sc.states[i])[0] == mode and
                   K.c.within(lat_c.point(K.c.grid.state_of(K.sc.states[i])[1]), xi, K.c.radius(K.eps1)) for i in cands)
        ok_o = any(K.o.grid.state_of(s)[0] == mode and
                   K.o.within(xi, lat_o.point(K.o.grid.state_of(s)[1]), K.o.radius(K.eps2)) for s in K.observer.beliefs[b])
        return ok_c and ok_o

    frontier = [(K.initial[0], plant.initial[0].mode, plant.initial[0].point)]
    for _ in range(3):
        nxt = []
        for q, mode, xi in frontier:
            assert related(q, mode, xi)
            _, u, _ = K.matched_inputs(K.choice[q], K.states[q][0])
            for e in plant.edges_from(mode):
                x2 = plant.maps[e.map].apply(xi, u)
                y = plant_output(plant, e.target, x2)
                assert y in K.trans[q], "a measurement the plant produces has no controller successor"
                nxt.append((K.trans[q][y], e.target, x2))
        frontier = nxt
    assert frontier


def test_controller_json_round_trip(small_loop_cert):
    data = small_loop_cert.controller.to_json()
    text = json.dumps(data, sort_keys=False)
    table = ControllerTable.from_json(json.loads(text))
    assert table.to_json() == data
    assert len(table.states) == len(small_loop_cert.controller.states)
    assert json.dumps(small_loop_cert.controller.to_json()) == text     # deterministic


def test_tight_o_claim_gives_replayed_trace(small_loop_design):
    d = small_loop_design
    d2 = replace(d, relations={**d.relations, "o": replace(d.relations["o"], kappa=F(1, 100))})
    cert = certify(d2, tightest=False)
    v = _verdicts(cert)
    assert cert.verdict == "violated"
    assert v["o.acsr.step"] == "violated"
    t2 = next(r for r in cert.results if r.id == "thm2.observer")
    assert t2.verdict == "violated" and t2.counterexample.replayed
    t4 = next(r for r in cert.results if r.id == "thm4.closed-loop")
    assert t4.verdict == "violated"
    ce = t4.counterexample
    assert ce.replayed and "trace" in ce.data and ce.data["trace"]
    # replay the escape exactly: the plant successor and its measurement
    K = cert.controller
    plant = K.c.plant
    xi = tuple(F(x) for x in ce.data["plant_state"])
    u = tuple(F(x) for x in ce.data["plant_input"])
    src, tgt = ce.data["edge"].split(" ")[0].split("→")
    e = next(e for e in plant.edges_from(src) if e.target == tgt)
    x2 = plant.maps[e.map].apply(xi, u)
    assert [str(x) for x in x2] == ce.data["plant_successor"]
    assert [str(x) for x in plant_output(plant, tgt, x2)] == ce.data["measurement"]


def test_observer_cap_is_a_clear_error(small_loop_design):
    d = replace(small_loop_design, controller=replace(small_loop_design.controller, observer_cap=2))
    ctx = CheckContext(d)
    g = ctx.relation("c").grid
    sc = build_sc(g, synthesize_spec(g, d.controller.specification))
    with pytest.raises(LimitExceeded, match="cap"):
        build_controller(ctx, sc)


def test_full_state_measurement_gives_small_beliefs(small_loop_design):
    """A sensor that measures ξ finely (step 1/1000, finer than the o-grid): every belief
    holds at most two adjacent o-cells (two only when the measured region touches a
    midpoint of the closed relation balls) and most are singletons."""
    from relcheck.model.design import Output
    d = small_loop_design
    fine = Output.quantized(((F(1),),), step=F(1, 1000))
    plant = replace(d.plant, outputs={"ok": fine, "lost": d.plant.outputs["lost"]})
    d2 = replace(d, plant=plant)
    cert = certify(d2, tightest=False)
    K = cert.controller
    sizes = [len(K.observer.beliefs[b]) for _, b in K.states]
    assert max(sizes) <= 2
    assert sum(s == 1 for s in sizes) >= len(sizes) / 2
    for _, b in K.states:
        pts = [K.o.grid.lattice.point(K.o.grid.state_of(s)[1])[0] for s in K.observer.beliefs[b]]
        assert max(pts) - min(pts) <= 2 * K.o.grid.lattice.eta[0]     # adjacent cells
