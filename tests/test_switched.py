"""Switched plants (issue 13): edges guarded by plant input values (``when``), where the
input selects the dynamics (docs/semantics.md §1.12, docs/design-format.md).

The designs are tests/designs/switched/.  Every counterexample is re-derived here from the
test's own copy of the plant (the map each input selects, in exact fractions), never from
relcheck's model: its edge must be the one the guard of its plant input selects, its plant
successor that map's image of ξ, and its abstract successors the rounding of that map's
image of the cell.  The loader's refusals go through the command line (exit 2, one line
naming the key path).
"""
from __future__ import annotations

import csv
import json
import math
from fractions import Fraction as F
from pathlib import Path

import jsonschema
import pytest

from relcheck.io.loader import load_design, parse_design
from relcheck.obligations.catalogue import BY_ID
from relcheck.obligations.context import CheckContext, Options

from test_cli import assert_bad_input, run

HERE = Path(__file__).parent
SWITCHED = HERE / "designs" / "switched"
SCHEMA = json.loads((HERE.parent / "relcheck" / "schemas" / "report.schema.json").read_text("utf-8"))
ENGINES = ("symbolic", "explicit")

# The test's own copy of the plants: plant input u → (map name, A, B) of x' = A x + B u.
HOLDS_MAPS = {F(1): ("slow", F(1, 2), F(1, 10)), F(2): ("fast", F(1, 4), F(1, 4))}
GROW_MAPS = {F(1): ("slow", F(1, 2), F(1, 10)), F(2): ("grow", F(2), F(0))}


def _design(name: str):
    return load_design(SWITCHED / f"{name}.toml")


def _run(design, oid: str, engine: str):
    return BY_ID[oid].run(CheckContext(design, Options(engine=engine)))


def _round(x: F, eta: F) -> F:
    """The lattice point 2ηk nearest to x, ties upwards (the designs' tie rule, half-up)."""
    return 2 * eta * math.floor(x / (2 * eta) + F(1, 2))


def _fr(values) -> list[F]:
    return [F(v) for v in values]


def _edge_name(text: str) -> str:
    """The map of an edge label ``run→run (slow)``."""
    assert text.endswith(")") and " (" in text, text
    return text[text.rindex(" (") + 2:-1]


def _check_acasr_ce(ce, maps, eta, kappa, beta):
    """Def. 3, cond. 2 fails at the counterexample, recomputed from ``maps`` (the guard's
    choice per plant input): ξ is related to x̂ at ε ≥ κ, and along the edge the plant
    input selects, the plant successor is farther than κ + βε from the abstract successor."""
    assert ce.replayed
    d = ce.data
    [xh], [uh], [xi], eps = _fr(d["cell"]["point"]), _fr(d["abstract_input"]), _fr(d["plant_state"]), F(d["epsilon"])
    assert eps >= kappa and abs(xh - xi) <= eps
    assert d["branches"], d
    for b in d["branches"]:
        [u] = _fr(b["plant_input"])
        assert u == uh                                           # identity input matching
        name, A, B = maps[u]
        assert _edge_name(b["edge"]) == name, (b["edge"], u)     # the edge the guard selects
        assert _fr(b["plant_successor"]) == [A * xi + B * u]
        assert "d" not in b                                      # exact maps: no enclosure term
        radius = kappa + beta * eps
        assert F(b["radius"]) == radius
        assert [_fr(s["point"]) for s in b["abstract_successors"]] == [[_round(A * xh + B * uh, eta)]]
        for s in b["abstract_successors"]:
            assert abs(F(s["point"][0]) - (A * xi + B * u)) > radius


def _check_acsr_ce(ce, maps, eta, kappa, beta):
    """Def. 2, cond. 2 fails at the counterexample: for the plant input u, along the edge
    its guard selects, the plant successor is farther than κ' + β'ε from the abstract
    successor of every matched abstract input (the identity: ǔ = u)."""
    assert ce.replayed
    d = ce.data
    [xc], [u], [xi], eps = _fr(d["cell"]["point"]), _fr(d["plant_input"]), _fr(d["plant_state"]), F(d["epsilon"])
    assert eps >= kappa and abs(xc - xi) <= eps
    name, A, B = maps[u]
    [b] = d["branches"]
    assert _fr(b["abstract_input"]) == [u]
    assert _edge_name(b["edge"]) == name, (b["edge"], u)
    assert _fr(b["plant_successor"]) == [A * xi + B * u]
    radius = kappa + beta * eps
    assert F(b["radius"]) == radius
    assert [_fr(s["point"]) for s in b["abstract_successors"]] == [[_round(A * xc + B * u, eta)]]
    for s in b["abstract_successors"]:
        assert abs(F(s["point"][0]) - (A * xi + B * u)) > radius


# ------------------------------------------------------------------ both engines
STEP_CASES = [
    # (design, obligation, verdict, maps, η, κ, β)
    ("holds", "c.acasr.step", "holds", HOLDS_MAPS, F(1, 40), F(1, 40), F(1, 2)),
    ("holds", "o.acsr.step", "holds", HOLDS_MAPS, F(1, 20), F(1, 20), F(1, 2)),
    ("kappa-small", "c.acasr.step", "violated", HOLDS_MAPS, F(1, 40), F(1, 50), F(1, 2)),
    ("kappa-small", "o.acsr.step", "violated", HOLDS_MAPS, F(1, 20), F(1, 25), F(1, 2)),
    ("guard-keeps-out", "c.acasr.step", "holds", GROW_MAPS, F(1, 40), F(1, 40), F(1, 2)),
    ("guard-lets-in", "c.acasr.step", "violated", GROW_MAPS, F(1, 40), F(1, 40), F(1, 2)),
]


@pytest.mark.parametrize("engine", ENGINES)
@pytest.mark.parametrize("name,oid,verdict,maps,eta,kappa,beta", STEP_CASES,
                         ids=[f"{c[0]}-{c[1]}" for c in STEP_CASES])
def test_step_on_both_engines_honours_the_guards(name, oid, verdict, maps, eta, kappa, beta, engine):
    design = _design(name)
    assert design.plant.switched
    r = _run(design, oid, engine)
    assert r.engine == engine and r.verdict == verdict, (r.verdict, r.reason)
    if verdict == "violated":
        (_check_acasr_ce if oid.startswith("c.") else _check_acsr_ce)(r.counterexample, maps, eta, kappa, beta)


def test_guard_lets_in_fails_along_the_expanding_map_only():
    """guard-lets-in fails only under û = 2, whose plant input runs "grow": a
    counterexample along "slow" would be a wrong edge (κ = η holds for "slow")."""
    for engine in ENGINES:
        ce = _run(_design("guard-lets-in"), "c.acasr.step", engine).counterexample
        assert ce.data["abstract_input"] == ["2"]
        assert [_edge_name(b["edge"]) for b in ce.data["branches"]] == ["grow"]


@pytest.mark.parametrize("engine", ENGINES)
def test_without_the_guards_the_same_plant_is_violated(engine):
    """guard-keeps-out holds *because of* its guards: with `when` removed both maps run
    under every input, and the expanding one breaks R's step from û = 1."""
    text = (SWITCHED / "guard-keeps-out.toml").read_text("utf-8")
    lines = [ln for ln in text.splitlines() if not ln.startswith("when = ")]
    assert len(lines) == len(text.splitlines()) - 2
    design = parse_design("\n".join(lines) + "\n", "unguarded")
    assert not design.plant.switched
    r = _run(design, "c.acasr.step", engine)
    assert r.verdict == "violated"
    d = r.counterexample.data
    assert d["abstract_input"] == ["1"] and _edge_name(d["branches"][0]["edge"]) == "grow"


def test_edges_from_selects_by_input():
    plant = _design("holds").plant
    for u, (name, _, _) in HOLDS_MAPS.items():
        assert [e.map for e in plant.edges_from("run", (u,))] == [name]
    assert [e.map for e in plant.edges_from("run")] == ["slow", "fast"]     # a listing: every edge


# ------------------------------------------------------------------ loader errors
HOLDS_TEXT = (SWITCHED / "holds.toml").read_text("utf-8")
KEEPS_OUT_TEXT = (SWITCHED / "guard-keeps-out.toml").read_text("utf-8")
BOX_INPUTS = '[plant.inputs]\nkind = "box"\nlo = [1]\nhi = [2]\n'
LOADER_ERRORS = [
    # (what, base text, old, new, fragments of the one-line message)
    ("guard names an input not in U", HOLDS_TEXT, 'when = [2]', 'when = [3]',
     ("plant.edges[1].when", "not in plant.inputs", "[3]")),
    ("an input without dynamics in a mode", HOLDS_TEXT, 'when = [2]', 'when = [1]',
     ("plant.edges", "[2]", "no dynamics in mode 'run'")),
    ("a guard on a box input set", HOLDS_TEXT, '[plant.inputs]\nkind = "finite"\nvalues = [1, 2]\n', BOX_INPUTS,
     ("plant.edges[0].when", "finite plant input set")),
    ("an empty guard", HOLDS_TEXT, 'when = [2]', 'when = []', ("plant.edges[1].when", "non-empty")),
    ("an abstract input without dynamics", KEEPS_OUT_TEXT, 'inputs = { values = [1] }', 'inputs = { values = [1, 3] }',
     ("abstractions.c.inputs", "[3]", "no dynamics in mode 'run'")),
]


@pytest.mark.parametrize("what,base,old,new,fragments", LOADER_ERRORS, ids=[c[0] for c in LOADER_ERRORS])
def test_loader_refuses_with_the_key_path(what, base, old, new, fragments, tmp_path):
    assert base.count(old) == 1, what
    p = tmp_path / "design.toml"
    p.write_text(base.replace(old, new), encoding="utf-8")
    assert_bad_input(*run("check", p, "--quiet"), *fragments)
    assert sorted(x.name for x in tmp_path.iterdir()) == ["design.toml"]       # nothing written


# ------------------------------------------------------------------ certify and simulate
# lossy.toml: modes ok/lost; from ok, u = 1 runs "slow" to ok or lost (the packet may be
# lost), u = 2 runs "fast" to ok only; from lost both return to ok.
LOSSY_EDGES = {("ok", F(1)): ("slow", {"ok", "lost"}), ("ok", F(2)): ("fast", {"ok"}),
               ("lost", F(1)): ("slow", {"ok"}), ("lost", F(2)): ("fast", {"ok"})}


@pytest.fixture(scope="module")
def lossy_certified(tmp_path_factory):
    out = tmp_path_factory.mktemp("switched") / "cert"
    rc, stdout, err = run("certify", SWITCHED / "lossy.toml", "--out", out, "--quiet")
    assert rc == 0, (stdout, err)
    return out


def test_certify_switched_end_to_end(lossy_certified):
    doc = json.loads((lossy_certified / "report.json").read_text("utf-8"))
    jsonschema.Draft202012Validator(SCHEMA).validate(doc)
    assert doc["verdict"] == "certified", doc["basis"]
    verdicts = {o["id"]: o["verdict"] for o in doc["obligations"]}
    for oid in ("c.acasr.step", "o.acsr.step", "thm2.observer", "thm4.closed-loop", "ctrl.nonblocking"):
        assert verdicts[oid] == "holds", (oid, verdicts[oid])


def test_simulate_follows_the_guarded_maps(tmp_path):
    """The trajectory of `relcheck simulate` (trace.csv, exact columns): every step takes
    the map the applied input selects, from the mode it was in, to a target that edge
    allows, and ξ is that map's exact image of the previous ξ.  With dropout rate 0.5 the
    packet is lost, and only ever under u = 1.  (Regression: the edge probabilities were
    cached per mode, which crashed as soon as a mode's two inputs enabled different edge
    sets.)"""
    out = tmp_path / "sim"
    rc, stdout, err = run("simulate", SWITCHED / "lossy.toml", "--out", out, "--steps", 40, "--seed", 0,
                          "--dropout-rate", 0.5)
    assert rc == 0, (stdout, err)
    with (out / "trace.csv").open(encoding="utf-8") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 40
    mode, xi = "ok", F(0)                                  # the design's initial state
    used = set()
    for r in rows:
        u = F(r["u1"])
        name, targets = LOSSY_EDGES[(mode, u)]
        _, A, B = HOLDS_MAPS[u]
        assert r["edge_map"] == name and r["mode"] in targets, (r, mode)
        xi_next = A * xi + B * u
        assert F(r["xi1"]) == xi_next
        used.add((mode, name, r["mode"]))
        mode, xi = r["mode"], xi_next
    assert {n for _, n, _ in used} == {"slow", "fast"}                   # both dynamics ran
    assert any(t == "lost" for _, _, t in used)                           # and a packet was lost
