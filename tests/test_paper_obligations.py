"""The paper's example: verdicts of the relation obligations (issue: SMT obligations)."""
from fractions import Fraction as F

import pytest

from relcheck.loader import load_design
from relcheck.obligations.catalogue import BY_ID, run_obligations
from relcheck.obligations.context import CheckContext
from relcheck.obligations import relation_checks as rc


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
    r = rc.acasr_step(ctx, kappa=F(4, 1000))
    assert r.verdict == "violated"
    ce = r.counterexample
    assert ce.replayed
    b = ce.data["branches"][0]
    assert all(F(s["distance"]) > F(b["bound"]) for s in b["abstract_successors"])


def test_kappa_099_eta_violated(ctx):
    r = rc.acasr_step(ctx, kappa=F(99, 100) * F(5, 1000))
    assert r.verdict == "violated" and r.counterexample.replayed
