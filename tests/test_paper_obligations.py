"""The paper's example: verdicts of the relation obligations (issue: SMT obligations)."""
from fractions import Fraction as F

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext
from relcheck.obligations.def3 import acasr_step


@pytest.fixture(scope="module")
def ctx():
    return CheckContext(load_design())


@pytest.fixture(scope="module")
def results(ctx):
    return {r.id: r for r in run_obligations(ctx)}


EXPECTED = {
    "c.acasr.monotone": "holds", "c.acasr.init": "holds", "c.acasr.step": "holds",
    "o.acsr.monotone": "holds", "o.acsr.init": "holds", "o.acsr.step": "holds",
    "o.output-consistency": "violated",
    "side.d-bar": "holds", "side.uniform-input-r": "holds", "side.uniform-input-rcheck": "holds",
}


@pytest.mark.parametrize("oid,verdict", sorted(EXPECTED.items()))
def test_paper_verdicts(results, oid, verdict):
    assert results[oid].verdict == verdict, results[oid].reason


def test_output_condition_counterexample_replays(results):
    ce = results["o.output-consistency"].counterexample
    assert ce.replayed
    assert ce.data["H_x1"] != ce.data["H_x2"]
    assert ce.data["mode"] in ("00", "10")   # ξ4 = 0: the output is measured


def test_kappa_too_small_is_violated_with_replayed_counterexample(ctx):
    r = acasr_step(ctx, kappa=F(4, 1000))
    assert r.verdict == "violated"
    ce = r.counterexample
    assert ce.replayed
    b = ce.data["branches"][0]
    assert all(F(s["distance"]) > F(b["bound"]) for s in b["abstract_successors"])


def test_kappa_099_eta_violated(ctx):
    r = acasr_step(ctx, kappa=F(99, 100) * F(5, 1000))
    assert r.verdict == "violated" and r.counterexample.replayed


def test_drop_semantics_violates_the_step_at_the_domain_edge():
    from dataclasses import replace
    d = load_design()
    d2 = replace(d, abstractions={**d.abstractions, "c": replace(d.abstractions["c"], out_of_domain="drop")})
    r = acasr_step(CheckContext(d2))
    assert r.verdict == "violated" and r.counterexample.replayed
    ce = r.counterexample.data
    # near the upper edge x̂1 ≤ 0.4 the successor under û = 0.064 leaves the domain and the
    # drop semantics removes the abstract successor of that mode (which cell the solver
    # picks may vary: any such cell is a counterexample)
    br = ce["branches"][0]
    assert br["abstract_successors"] == []
    # the abstract successor was dropped: the cell's nominal successor A x̂ + B û (before
    # rounding, half a cell of slack) lies outside the c-domain [0, 0.4]²
    edge = next(e for e in d2.plant.edges_from(ce["mode"]) if br["edge"].startswith(f"{e.source}→{e.target}"))
    nominal = d2.plant.maps[edge.map].apply(tuple(F(x) for x in ce["cell"]["point"]),
                                            tuple(F(x) for x in ce["abstract_input"]))
    assert any(x >= F(2, 5) + F(1, 200) or x < -F(1, 200) for x in nominal), nominal


def test_two_norm_claim_is_violated_and_tightest_is_bracketed():
    from dataclasses import replace
    from relcheck.obligations.tightest import tightest_kappa
    d = load_design()
    d2 = replace(d, relations={**d.relations, "c": replace(d.relations["c"], norm="2")})
    ctx2 = CheckContext(d2)
    r = {x.id: x for x in run_obligations(ctx2, only=["c.acasr.step"])}["c.acasr.step"]
    assert r.verdict == "violated" and r.counterexample.replayed
    t = tightest_kappa(ctx2, "c")
    lo, hi = (F(x) for x in t["bracket"])
    assert F(1, 200) < lo < hi < F(1, 200) * F(1414214, 1000000)   # between η and η√2
    from relcheck.obligations.explicit import explicit_acasr_step
    assert explicit_acasr_step(CheckContext(d2), kappa=hi).verdict == "holds"
    assert explicit_acasr_step(CheckContext(d2), kappa=lo).verdict == "violated"


def test_tightest_kappa_is_exact(ctx):
    from relcheck.obligations.tightest import tightest_parameters
    p = tightest_parameters(ctx)
    assert p["c"]["tightest_kappa"] == "1/200" and p["c"]["attained"]
    assert p["o"]["tightest_kappa"] == "1/20" and p["o"]["attained"]
    assert p["c"]["smallest_beta"] == "1/2"
