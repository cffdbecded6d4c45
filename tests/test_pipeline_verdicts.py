"""Violated cases of the pipeline obligations that the relation table cannot reach:
thm3.bold-rc on a construction where the refined observer keeps a candidate the
controller's candidates do not cover, and ctrl.nonblocking when the target band is too
tight for output feedback (a belief has no input enabled for all its candidates)."""
from dataclasses import replace
from fractions import Fraction as F

from relcheck.certify import certify
from relcheck.loader import load_design, parse_design
from relcheck.spec import band_region

THM3 = """
format = 1
title = "thm3 fails on the construction"
[plant]
dimension = 1
modes = ["ok", "lost"]
[plant.maps.f]
A = [[0.5]]
B = [[1]]
[plant.maps.g]
A = [[0.5]]
B = [[0]]
[[plant.edges]]
from = "ok"
to = ["ok"]
map = "f"
[[plant.edges]]
from = "ok"
to = ["lost"]
map = "f"
[[plant.edges]]
from = "lost"
to = ["ok"]
map = "g"
[plant.inputs]
values = [0.1, 0.2]
[[plant.outputs]]
kind = "quantized"
C = [[1]]
step = 0.1
[[plant.initial]]
mode = "ok"
point = [0]
[abstractions.c]
eta = [0.01]
lo = [0]
hi = [0.5]
[abstractions.o]
eta = [0.05]
lo = [0]
hi = [0.5]
[relations.c]
abstraction = "c"
kappa = 0.01
beta = 0.5
[relations.o]
abstraction = "o"
kappa = 0.05
beta = 0.5
[controller.specification]
kind = "recurrence"
target = { constraints = [{ a = [1], lo = 0.15, hi = 0.25 }] }
"""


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


def test_thm1_is_never_holds_when_the_c_claim_is_too_tight(small_loop_design):
    """With c.acasr.step violated, thm1 is violated when the counterexample lies on a
    reachable (state, input) pair of S_C and unknown otherwise — never holds.  (A check of
    the step restricted to S_C's pairs is not implemented yet: see the closing note.)"""
    d = small_loop_design
    d2 = replace(d, relations={**d.relations, "c": replace(d.relations["c"], kappa=F(4, 1000))})
    cert = certify(d2, tightest=False)
    v = _v(cert)
    assert v["c.acasr.step"].verdict == "violated"
    t1 = v["thm1.state-feedback"]
    assert t1.verdict in ("violated", "unknown")
    if t1.verdict == "violated":
        assert t1.counterexample.replayed and t1.counterexample.data["in_S_C"]
    else:
        assert "hypothesis" in t1.reason
