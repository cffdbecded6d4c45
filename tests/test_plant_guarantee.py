"""What the specification promises the real plant (relcheck.obligations.plant_guarantee,
docs/specifications.md): the regions inflated by the certified bound, synthesis on the
shrunk regions with ``guarantee = "plant"``, and spec.plant — holds by an exact check over
Ŝ_C, violated with a real trajectory that is re-derived here from the plant's own data."""
from __future__ import annotations

import json
from fractions import Fraction as F
from pathlib import Path

import jsonschema
import pytest

from relcheck.encode.norms import Norm
from relcheck.io.loader import load_design
from relcheck.io.report import certification_json
from relcheck.pipeline.certify import certify

PLANT = Path(__file__).parent / "designs" / "plant"
SCHEMA = json.loads((Path(__file__).parent.parent / "relcheck" / "schemas" / "report.schema.json").read_text("utf-8"))


@pytest.fixture(scope="module")
def lattice_only():
    return certify(load_design(PLANT / "lattice-only.toml"), tightest=False, jobs=1)


@pytest.fixture(scope="module")
def plant_level():
    return certify(load_design(PLANT / "plant.toml"), tightest=False, jobs=1)


def test_lattice_guarantee_holds_but_the_real_plant_leaves_the_safe_set(lattice_only):
    """Safety holds on the lattice (certified, lattice guarantee), and the real closed loop
    leaves the written safe set: the counterexample is a trajectory of the plant itself."""
    c = lattice_only
    assert c.verdict == "certified"
    r = c.result("spec.plant")
    assert r.verdict == "violated" and r.counterexample.replayed
    data = r.counterexample.data
    xs = [F(p["x"][0]) for p in data["trajectory"]]
    assert xs[0] == 1                                   # the design's initial point
    for a, b in zip(xs, xs[1:]):                        # x' = x/2 + u with u ∈ U: the plant's own map
        assert b - a / 2 in (F(0), F(13, 25)), (a, b)
    assert not F(19, 20) <= xs[-1] <= 1                 # outside the written safe set [0.95, 1]
    assert all(F(19, 20) <= x <= 1 for x in xs[:-1])
    assert data["step"] == len(xs) - 1


def test_plant_guarantee_synthesises_on_the_shrunk_regions_and_holds(plant_level):
    c = plant_level
    assert c.verdict == "certified" and c.result("spec.plant").verdict == "holds"
    pg = c.extra["plant_guarantee"]
    assert pg["guarantee"] == "plant" and F(pg["radius"]) == F(1, 10)        # ρ(κ/(1−β)) = 0.05/0.5
    [safe] = pg["regions"]["safe"]
    assert [F(x) for x in safe["written"]] == [0, 1]
    assert [F(x) for x in safe["lattice"]] == [F(1, 10), F(9, 10)]           # shrunk by 0.1
    assert [F(x) for x in safe["plant"]] == [0, 1]                           # inflated back: the written set
    g = c.ctx.relation("c").grid
    for sid in c.sc.states:                                                  # every Ŝ_C state in the shrunk set
        x = g.lattice.point(g.state_of(sid)[1])[0]
        assert F(1, 10) <= x <= F(9, 10)


def test_the_paper_states_what_its_band_means_for_the_real_plant(paper_cert):
    """The paper's target band |y_c − 1| ≤ 0.274373 holds for lattice points; for the real
    plant the report gives the band inflated by ρ_c(ε1*)·(|2.7042| + |2.2535|) = 0.0495770."""
    pg = paper_cert.extra["plant_guarantee"]
    [band] = pg["regions"]["target"]
    lo, hi = (F(x) for x in band["plant"])
    m = F(1, 100) * (F("2.7042") + F("2.2535"))
    assert lo == F("0.725627") - m and hi == F("1.274373") + m
    assert paper_cert.result("spec.plant").verdict in ("unknown", "violated")     # never a plant-level holds
    assert paper_cert.verdict == "certified"                                       # the paper's lattice-level claim


@pytest.mark.parametrize("norm, a, expected", [
    (Norm.of("inf", 2, [1, 2]), (3, -4), F(3) + F(4, 2)),
    (Norm.of("1", 2, [1, 2]), (3, -4), F(3)),
    (Norm("inf", ((F(1), F(0)), (F(0), F(1)), (F(1), F(1))), False), (1, 1), F(1)),   # the vertex (1/2, 1/2)… max a·v
])
def test_support_is_the_largest_change_over_a_unit_ball(norm, a, expected):
    assert norm.support(a) == expected
    if norm.p == "inf" and not norm.diagonal:
        assert max(sum(F(x) * y for x, y in zip(a, v)) for v in norm.vertices) == expected


def test_two_norm_support_is_a_rational_upper_bound():
    n = Norm.of("2", 2, [1, 1])
    s = n.support((3, 4))
    assert 5 <= s <= 5 + F(1, 2 ** 60)


def test_state_feedback_reports_match_the_schema(lattice_only, plant_level):
    for c in (lattice_only, plant_level):
        doc = certification_json(c)
        jsonschema.Draft202012Validator(SCHEMA).validate(doc)
        assert "o_abstraction_states" not in doc["sizes"] and "observer_states" not in doc["sizes"]
        assert not any(r["id"].startswith(("o.", "thm2", "thm4", "side.d-bar")) for r in doc["obligations"])
