"""Violated cases of the pipeline obligations that the relation table cannot reach:
thm3.bold-rc on a construction where the refined observer keeps a candidate the
controller's candidates do not cover, and ctrl.nonblocking when the target band is too
tight for output feedback (a belief has no input enabled for all its candidates)."""
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

from relcheck.pipeline.certify import certify
from relcheck.io.loader import load_design, parse_design
from relcheck.systems.spec import band_region

THM3 = (Path(__file__).parent / "designs" / "pipeline" / "thm3-construction.toml").read_text("utf-8")


def _v(cert):
    return {r.id: r for r in cert.results}


def test_thm3_violated_is_reported_and_named_in_the_basis():
    cert = certify(parse_design(THM3), tightest=False)
    r = _v(cert)["thm3.bold-rc"]
    assert r.verdict == "violated" and r.counterexample.replayed
    ce = r.counterexample.data
    assert ce["D_successor"] is None or F(ce["D_successor"]) > F(ce["bound"])
    if cert.verdict == "certified":      # thm4 is checked directly; the basis must say thm3 failed
        assert "thm3.bold-rc (violated)" in cert.basis


def test_nonblocking_violated_for_a_tight_band_on_the_paper():
    d = load_design()
    a = (F("2.7042"), F("2.2535"))
    spec = replace(d.controller.specification, target=band_region(a, 1, F(1, 5)))
    cert = certify(replace(d, controller=replace(d.controller, specification=spec)), tightest=False)
    nb = _v(cert)["ctrl.nonblocking"]
    assert nb.verdict == "violated" and nb.counterexample.replayed
    assert cert.verdict == "violated"
    assert _v(cert)["thm1.state-feedback"].verdict == "holds"    # state feedback is fine at δ = 0.2


def test_thm1_is_violated_on_S_C_when_the_c_claim_is_too_tight(small_loop_design):
    """With c.acasr.step violated, thm1 is decided directly on S_C's reachable pairs: the
    too-small κ fails on one of them."""
    d = small_loop_design
    d2 = replace(d, relations={**d.relations, "c": replace(d.relations["c"], kappa=F(4, 1000))})
    cert = certify(d2, tightest=False)
    v = _v(cert)
    assert v["c.acasr.step"].verdict == "violated"
    t1 = v["thm1.state-feedback"]
    assert t1.verdict == "violated" and "directly on S_C" in t1.route
    assert t1.counterexample.replayed and t1.counterexample.data["in_S_C"]
