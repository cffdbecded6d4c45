"""Polyhedral ∞-norms ‖v‖ = max_i |t_i · v| (docs/semantics.md §1.14): the exact
ingredients against brute force, the loader's checks, and the relation obligations on a
contracting rotation where the octagon's diagonal rows bind (tests/designs/polyhedral)."""
from __future__ import annotations

import dataclasses
import itertools
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.encode.norms import Norm
from relcheck.io.loader import load_design, parse_design
from relcheck.model.errors import DesignError
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext, Options

HERE = Path(__file__).parent / "designs" / "polyhedral"
OCTAGON = ((F(1), F(0)), (F(0), F(1)), (F(7, 10), F(7, 10)), (F(7, 10), F(-7, 10)))


def _dot(t, v):
    return sum((a * b for a, b in zip(t, v)), F(0))


def test_octagon_vertices_are_exactly_the_corners():
    n = Norm("inf", OCTAGON, False)
    vs = set(n.vertices)
    assert len(vs) == 8
    for v in vs:                                  # on the boundary, in the ball
        assert n.value(v) == 1
        assert sum(abs(_dot(t, v)) == 1 for t in OCTAGON) == 2   # two facets meet
    assert (F(1), F(3, 7)) in vs and (F(-3, 7), F(-1)) in vs
    assert n.extent == (F(1), F(1))


def test_support_and_induced_match_a_brute_force_over_the_vertices():
    n = Norm("inf", OCTAGON, False)
    for a in [(1, 0), (0, 1), (1, 1), (3, -2), (F(1, 3), 5)]:
        assert n.support(a) == max(_dot(a, v) for v in n.vertices)
    A = [[F("0.78"), F("-0.45")], [F("0.45"), F("0.78")]]
    brute = max(n.value([_dot(r, v) for r in A]) for v in n.vertices)
    assert n.induced(A) == brute == F(681, 700)
    # every weighted ∞-norm is worse on this rotation: the reason for the polygon
    for w in [(1, 1), (1, 2), (2, 1), (F(3, 2), 1)]:
        assert Norm.of("inf", 2, w).induced(A) > F(681, 700)


def test_weighted_norm_is_the_diagonal_case():
    d = Norm.of("inf", 2, (2, 3))
    p = Norm("inf", ((F(2), F(0)), (F(0), F(3))), False)
    for v in itertools.product((F(-1), F(1, 2), F(3)), repeat=2):
        assert d.value(v) == p.value(v)
    assert d.extent == p.extent
    A = [[F(1, 2), F(1, 3)], [F(-1, 4), F(2, 3)]]
    assert d.induced(A) == p.induced(A)


_BASE = (HERE / "octagon.toml").read_text(encoding="utf-8")


@pytest.mark.parametrize("replace, path, words", [
    ('directions = [[1, 0], [0, 1], [0.7, 0.7], [0.7, -0.7]]', "relations.c.directions", "do not span"),
    ('norm = "inf"', "relations.c.directions", "polyhedral ∞-norm"),
    ('norm = "inf"', "relations.c.directions", "not both"),
    ('directions = [[1, 0], [0, 1], [0.7, 0.7], [0.7, -0.7]]', "relations.c.directions", "at most 64"),
])
def test_loader_refuses_bad_directions(replace, path, words):
    if words == "do not span":
        text = _BASE.replace(replace, "directions = [[1, 1], [2, 2], [-1, -1]]")
    elif words == "polyhedral ∞-norm":
        text = _BASE.replace(replace, 'norm = "1"')
    elif words == "not both":
        text = _BASE.replace(replace, 'norm = "inf"\nweights = [1, 2]')
    else:
        rows = ", ".join(f"[1, {i}]" for i in range(65))
        text = _BASE.replace(replace, f"directions = [{rows}]")
    with pytest.raises(DesignError) as e:
        parse_design(text, source="octagon.toml")
    assert e.value.path == path and words in str(e.value)


def test_loader_caps_the_vertex_enumeration():
    """40 directions in ℝ⁴ would need C(40, 4)·2⁴ ≈ 1.5·10⁶ solves: refused up front."""
    rows = [[1 if j == i % 4 else F(i, 97) for j in range(4)] for i in range(40)]
    from relcheck.io import loader
    assert loader.MAX_VERTEX_SUBSETS < 2 ** 4 * 91390    # C(40, 4) = 91390
    t = loader._Table({"directions": [[str(x) for x in r] for r in rows]}, "relations.c", "x.toml")
    with pytest.raises(DesignError) as e:
        loader._directions(t, "inf", None, 4)
    assert "candidate solves" in str(e.value)


@pytest.fixture(scope="module")
def octagon():
    return load_design(HERE / "octagon.toml")


def _step(design, kappa):
    rel = dataclasses.replace(design.relations["c"], kappa=F(kappa))
    ctx = CheckContext(design, Options(), overrides={"c": rel})
    return {r.id: r for r in run_obligations(ctx, only=["c.acasr.init", "c.acasr.step"])}


def test_the_claimed_relation_holds(octagon):
    got = _step(octagon, "7/100")             # the rounding error on a diagonal row: 0.7·2η = 0.07
    assert got["c.acasr.init"].verdict == "holds" and got["c.acasr.step"].verdict == "holds"


def test_a_violation_that_only_a_diagonal_row_sees(octagon):
    """With κ = 0.06 the axis rows cannot fail (|(ξ' − x̂')_i| ≤ 0.973ε + η ≤ κ + βε), so every
    counterexample lives on a row beyond the first n: the decomposition must ask them."""
    r = _step(octagon, "6/100")["c.acasr.step"]
    assert r.verdict == "violated" and r.counterexample.replayed
    data = r.counterexample.data
    eps, xi = F(data["epsilon"]), [F(x) for x in data["plant_state"]]
    x_hat = [F(x) for x in data["cell"]["point"]]
    assert eps >= F(6, 100) and max(abs(_dot(t, [a - b for a, b in zip(xi, x_hat)])) for t in OCTAGON) <= eps
    [branch] = data["branches"]
    bound = F(data["branches"][0]["bound"])
    assert bound == F(6, 100) + F("0.973") * eps
    xp = [F(x) for x in branch["plant_successor"]]
    A = octagon.plant.maps["f"].A
    assert xp == [_dot(row, xi) for row in A]                   # recomputed from the plant
    for s in branch["abstract_successors"]:
        diff = [F(a) - b for a, b in zip(s["point"], xp)]
        per_row = [abs(_dot(t, diff)) for t in OCTAGON]
        assert max(per_row[:2]) <= bound < max(per_row[2:])    # only a diagonal row is over
