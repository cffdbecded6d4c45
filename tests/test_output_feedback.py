"""relcheck.output_feedback: the overlapped run (thm2 in a child while the controller is
built, thm4 in workers) decides exactly what the plain one-process run decides, with the
same first counterexample; thm2's merged per-mode queries retry edge by edge when the
merged query is undecided."""
from __future__ import annotations

from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.smt import query as smt
from relcheck.systems.controller import build_controller
from relcheck.io.loader import load_design
from relcheck.obligations import deployed, nonblocking, thm2, thm3, thm4
from relcheck.systems.deployed import deploy
from relcheck.obligations.context import CheckContext, Options
from relcheck.pipeline.output_feedback import ORDER, output_feedback
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec

HERE = Path(__file__).parent / "designs"
needs_fork = pytest.mark.skipif(not hasattr(__import__("os"), "fork"), reason="needs fork")


def _small():
    return load_design(HERE / "small_loop.toml")


def _o(d, **kw):
    return replace(d, relations={**d.relations, "o": replace(d.relations["o"], **kw)})


DESIGNS = {
    "small-loop": _small,                                   # everything holds
    "o-kappa-tight": lambda: _o(_small(), kappa=F(1, 100)),  # thm2 and thm4 violated
    "two-edges": lambda: load_design(HERE / "pipeline" / "two-edges.toml"),
    "thm3-construction": lambda: load_design(HERE / "pipeline" / "thm3-construction.toml"),
    "paper": lambda: load_design(None),                    # the controller adds observer states
}


def _sc(ctx):
    g = ctx.relation("c").grid
    return build_sc(g, synthesize_spec(g, ctx.design.controller.specification))


def _run(d, jobs):
    ctx = CheckContext(d, Options(timeout_s=60))
    return output_feedback(ctx, _sc(ctx), jobs=jobs)


def _plain(d):
    """The obligations one after the other, without relcheck.pipeline.output_feedback."""
    ctx = CheckContext(d, Options(timeout_s=60))
    K = build_controller(ctx, _sc(ctx))
    M = D = None
    if K.game_won:       # the deployed controller (its expansions may add observer states)
        M, _, _ = D = deploy(K, d)
        D = D[1]
    out = {"ctrl.nonblocking": nonblocking.ctrl_nonblocking(ctx, K), "thm2.observer": thm2.thm2_observer(ctx, K.observer),
           "thm3.bold-rc": thm3.thm3_bold_rc(ctx, K), "thm4.closed-loop": thm4.thm4_closed_loop(ctx, K)}
    if D is not None:
        out["thm4.deployed"] = deployed.thm4_deployed(ctx, K, M, D, out["thm4.closed-loop"])
        out["ctrl.nonblocking.deployed"] = deployed.ctrl_nonblocking_deployed(ctx, M, D)
    return K, out


def _summary(res):
    return {k: (r.verdict, r.counterexample.summary if r.counterexample else None) for k, r in res.items()}


@needs_fork
@pytest.mark.parametrize("name", sorted(DESIGNS))
def test_overlapped_run_decides_as_the_plain_run(name):
    d = DESIGNS[name]()
    K1, one = _run(d, 1)
    K2, two = _run(d, 2)
    assert list(one) == list(two) == [k for k in ORDER if k in one]
    assert _summary(one) == _summary(two)
    assert len(K1.states) == len(K2.states) and len(K1.observer.beliefs) == len(K2.observer.beliefs)
    for r in list(one.values()) + list(two.values()):
        if r.verdict == "violated":
            assert r.counterexample.replayed
    # the same verdicts as the obligations run one by one on a controller built the usual way
    # (observer ids differ: there the controller interns the observer states as it reaches them)
    Kp, plain = _plain(d)
    assert {k: r.verdict for k, r in plain.items()} == {k: r.verdict for k, r in one.items()}
    assert {b for b in Kp.observer.beliefs} == {b for b in K2.observer.beliefs}
    if one["thm2.observer"].verdict == "holds":
        # every observer state checked exactly once, the child's and the parent's together
        # (the query count is per (state, o-input, plant input, mode))
        assert one["thm2.observer"].queries == two["thm2.observer"].queries == plain["thm2.observer"].queries


def test_the_paper_has_observer_states_that_only_the_controller_adds():
    """So that the test above covers the part of thm2 run after the controller is built."""
    from relcheck.systems.controller import make_observer
    d = load_design(None)
    ctx = CheckContext(d, Options(timeout_s=60))
    obs = make_observer(ctx)
    obs.initial_beliefs()
    first = obs.close()
    K, _ = _run(d, 2)
    assert len(K.observer.beliefs) > first


def test_the_violated_case_is_violated():
    """The table above compares runs; this pins that it compares a violation too."""
    _, res = _run(DESIGNS["o-kappa-tight"](), 1)
    assert res["thm2.observer"].verdict == "violated"
    assert res["thm4.closed-loop"].verdict == "violated"


def test_merged_thm2_query_undecided_is_retried_edge_by_edge(monkeypatch):
    """An unknown on a mode's merged query is asked again per edge: the verdict rests on
    the per-edge answers, and an undecided edge is named in the reason."""
    d = load_design(None)                           # the paper: modes with two and four edges
    ctx = CheckContext(d, Options(timeout_s=60))
    K = build_controller(ctx, _sc(ctx))
    ref = thm2.thm2_observer(ctx, K.observer)
    real = smt.Query.check
    asked = []

    def check(self):
        asked.append(self.name)
        if "+" in self.name.rsplit(":", 1)[-1]:     # a merged query (e0+e1...)
            self.reason = "forced for the test"
            return smt.UNKNOWN
        return real(self)
    monkeypatch.setattr(smt.Query, "check", check)
    res = thm2.thm2_observer(ctx, K.observer)
    assert res.verdict == ref.verdict == "holds"
    merged = [n for n in asked if "+" in n.rsplit(":", 1)[-1]]
    assert merged, "the paper has modes with several edges"
    assert res.queries > ref.queries                # the merged queries and their retries

    # an edge that stays undecided makes the verdict unknown, and is named
    def check2(self):
        if "+" in self.name.rsplit(":", 1)[-1] or self.name.endswith(":e1"):
            self.reason = "forced for the test"
            return smt.UNKNOWN
        return real(self)
    monkeypatch.setattr(smt.Query, "check", check2)
    res2 = thm2.thm2_observer(ctx, K.observer)
    assert res2.verdict == "unknown"
    assert ":e1: forced for the test" in res2.reason
