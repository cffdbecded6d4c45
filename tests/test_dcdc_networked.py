"""The boost converter in the paper's setting (tests/designs/dcdc-networked-draft.toml, not
shipped: docs/design-format.md, "The boost converter").  What relcheck decides on it today:
the relations hold, the output condition fails (so thm4 must be checked directly), and the
output-feedback controller is built; with an observer whose error bound ε2* exceeds the
domain, each controller state keeps exactly one candidate, so the controller is an
open-loop schedule along the abstract closed loop."""
from fractions import Fraction
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext
from relcheck.obligations.plant_guarantee import effective_spec
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
from relcheck.systems.controller import build_controller

DRAFT = Path(__file__).parent / "designs" / "dcdc-networked-draft.toml"
RELATIONS = ("c.acasr.monotone", "c.acasr.init", "c.acasr.step", "o.acsr.monotone", "o.acsr.init", "o.acsr.step")


@pytest.fixture(scope="module")
def ctx():
    return CheckContext(load_design(str(DRAFT)))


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
