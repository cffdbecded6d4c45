"""The boost converter in the paper's setting, the embedded ``dcdc-boost-networked``
(docs/design-format.md, "The boost converter"): the relations hold, the output condition
fails (so thm4 is checked directly), the observer's error bound ε2* exceeds the domain, so
each controller state keeps exactly one candidate (an open-loop schedule along the abstract
closed loop), and the closed loop is certified; with the observer's κ' claimed below its
rounding error the o-relation is refuted with a replayed counterexample."""
from fractions import Fraction
from dataclasses import replace
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext
from relcheck.obligations.plant_guarantee import effective_spec
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
from relcheck.systems.controller import build_controller

NAME = "dcdc-boost-networked"
RELATIONS = ("c.acasr.monotone", "c.acasr.init", "c.acasr.step", "o.acsr.monotone", "o.acsr.init", "o.acsr.step")


@pytest.fixture(scope="module")
def ctx():
    return CheckContext(load_design(NAME))


def test_relations_hold_and_the_output_condition_fails(ctx):
    res = {r.id: r for r in run_obligations(ctx, only=RELATIONS + ("o.output-consistency",))}
    assert {i: res[i].verdict for i in RELATIONS} == {i: "holds" for i in RELATIONS}
    out = res["o.output-consistency"]
    assert out.verdict == "violated" and out.counterexample is not None and out.counterexample.replayed


def test_the_observer_bound_covers_the_domain(ctx):
    """ε2* = κ'/(1 − β') with β' < 1 only just: the o-ball at ε2* holds the whole c-domain."""
    o = ctx.design.relations["o"]
    eps2 = o.kappa / (1 - o.beta)
    dom = ctx.design.abstractions["c"].domain
    assert eps2 > 100 * o.kappa
    assert eps2 > max(h - l for l, h in zip(dom.lo, dom.hi)) * 100


def test_the_controller_is_built_with_one_candidate_per_state(ctx):
    cg = ctx.relation("c").grid
    spec = ctx.design.controller.specification
    sc = build_sc(cg, synthesize_spec(cg, effective_spec(ctx, spec)))
    K = build_controller(ctx, sc)
    assert K.game_won
    assert all(len(cands) == 1 for cands, _ in K.states)
    assert all(K.trans[q] for q in range(len(K.states)))          # every state moves on
    (c0,), _ = K.states[K.initial[0]]                            # the initial point's lattice point
    mode, k = cg.state_of(K.sc.states[c0])
    assert (mode, tuple(cg.lattice.point(k))) == ("00", (Fraction("1.363"), Fraction("5.7105")))


def test_certified_with_the_plant_level_promise(tmp_path):
    """certify: thm2, thm3 and thm4 hold directly, spec.plant holds, the deployed controller
    is certified; the committed certificate (proofs/) is what certify gives now."""
    import json
    from relcheck.io.report import certification_json
    from relcheck.pipeline.certify import certify
    from relcheck.proofs import summary
    cert = certify(load_design(NAME), tightest=False)
    v = {r.id: r.verdict for r in cert.results}
    assert cert.verdict == "certified"
    for oid in ("thm2.observer", "thm3.bold-rc", "thm4.closed-loop", "thm4.deployed", "spec.plant", "ctrl.nonblocking"):
        assert v[oid] == "holds", oid
    committed = json.loads((Path(__file__).resolve().parents[1] / "proofs" / NAME / "report.json").read_text("utf-8"))
    fresh = summary(certification_json(cert))
    assert fresh["verdict"] == committed["verdict"] and fresh["sizes"] == committed["sizes"]
    assert fresh["obligations"] == {k: x for k, x in summary(committed)["obligations"].items() if k in fresh["obligations"]}


def test_an_o_kappa_below_the_rounding_error_is_refuted():
    d = load_design(NAME)
    rel = dict(d.relations)
    rel["o"] = replace(rel["o"], kappa=Fraction(1, 10))        # one o-cell of radius η' = 1/5 needs κ' ≥ 1.41 η'
    ctx = CheckContext(replace(d, relations=rel))
    r = {x.id: x for x in run_obligations(ctx, only=("o.acsr.init", "o.acsr.step"))}
    bad = [x for x in r.values() if x.verdict == "violated"]
    assert bad and all(x.counterexample is not None and x.counterexample.replayed for x in bad)


def test_a_lost_command_read_as_open_switch_is_unrealisable():
    """tests/designs/dcdc-command-lost.toml: a lost command leaves the switch open (p = 1),
    never twice in a row.  Even with the state measured and at the lattice level, the
    safety game is lost from the initial state: no controller exists to certify."""
    d = load_design(str(Path(__file__).parent / "designs" / "dcdc-command-lost.toml"))
    ctx = CheckContext(d)
    cg = ctx.relation("c").grid
    res = synthesize_spec(cg, effective_spec(ctx, d.controller.specification))
    assert not res.realisable
