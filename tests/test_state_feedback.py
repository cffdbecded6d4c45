"""State-feedback designs (issue 13, docs/semantics.md §1.16): without relations.o the
controller sees the state, certify decides by thm1.state-feedback on S_C = Ŝ_C ×_R̂C Ŝ
(§5.1), and nothing of the observer exists — no o-obligation, no observer size, no observer
row in report.md.

The designs are tests/designs/statefb/ (ξ' = 0.5 ξ + u, U = {0.1, 0.2}); both are certified
through the command line (`relcheck certify --out DIR`).  The violated one's counterexample
is re-derived from the plant's map in exact fractions, and the written Ŝ_C (sc.json) is
checked against the lattice rounding of that map, so that "reachable in S_C" is checked
without relcheck's composition.
"""
from __future__ import annotations

import json
import math
from fractions import Fraction as F
from pathlib import Path

import jsonschema
import pytest

from test_cli import run

HERE = Path(__file__).parent
STATEFB = HERE / "designs" / "statefb"
SCHEMA = json.loads((HERE.parent / "relcheck" / "schemas" / "report.schema.json").read_text("utf-8"))
A, B, ETA, BETA = F(1, 2), F(1), F(1, 40), F(1, 2)          # the designs' plant and lattice
SF_SIZES = {"c_abstraction_states", "c_abstraction_transitions", "spec_states", "spec_transitions",
            "composed_states", "winning_states"}
OBSERVER_IDS = ("o.", "thm2", "thm3", "thm4", "ctrl.", "side.d-bar", "side.uniform-input-rcheck")
OBSERVER_ROWS = ("o-abstraction", "observer", "output-feedback controller", "deployed controller", "Š")


def _round(x: F) -> F:
    """The 2η lattice point nearest to x, ties upwards (half-up)."""
    return 2 * ETA * math.floor(x / (2 * ETA) + F(1, 2))


@pytest.fixture(scope="module")
def certified(tmp_path_factory):
    """(exit code, report.json, report.md, output directory) of each design's certify."""
    out = {}
    for name in ("holds", "kappa-small"):
        d = tmp_path_factory.mktemp("statefb") / name
        rc, stdout, err = run("certify", STATEFB / f"{name}.toml", "--out", d, "--quiet")
        assert "Traceback" not in err, err
        out[name] = (rc, json.loads((d / "report.json").read_text("utf-8")),
                     (d / "report.md").read_text("utf-8"), d)
    return out


def _by_id(doc) -> dict:
    return {o["id"]: o for o in doc["obligations"]}


@pytest.mark.parametrize("name", ["holds", "kappa-small"])
def test_no_observer_anywhere(certified, name):
    rc, doc, md, d = certified[name]
    jsonschema.Draft202012Validator(SCHEMA).validate(doc)
    assert set(doc["sizes"]) == SF_SIZES
    assert not [i for i in _by_id(doc) if i.startswith(OBSERVER_IDS)]
    assert {"c.acasr.step", "spec.asr", "thm1.state-feedback"} <= set(_by_id(doc))
    assert set(doc["parameters"]["claimed"]) == {"c"}
    sizes = md.split("## Sizes", 1)[1].split("\n## ", 1)[0]
    rows = [ln for ln in sizes.splitlines() if ln.startswith("| ") and not ln.startswith("| object")]
    assert len(rows) == 4, rows                          # Ŝ, Ŝ_C, S_C and the winning domain
    assert not [r for r in rows if any(w in r for w in OBSERVER_ROWS)], rows
    assert not any(f"`{p}" in md for p in ("thm2", "thm4", "o.acsr", "ctrl.nonblocking"))
    assert not (d / "controller.json").exists() and not (d / "deployed").exists()   # no output-feedback controller
    assert (d / "sc.json").is_file()


def test_certified_by_thm1(certified):
    rc, doc, md, _ = certified["holds"]
    assert rc == 0
    assert doc["verdict"] == "certified" and doc["failed_stage"] is None
    assert "thm1.state-feedback holds" in doc["basis"] and "no o-relation" in doc["basis"]
    t1 = _by_id(doc)["thm1.state-feedback"]
    assert t1["verdict"] == "holds" and t1["engine"] == "theorem" and t1["counterexample"] is None
    for oid in ("c.acasr.monotone", "c.acasr.init", "c.acasr.step", "spec.asr"):
        assert _by_id(doc)[oid]["verdict"] == "holds"     # Thm. 1's hypotheses
    assert "**Verdict:** **certified**" in md


def _reachable(sc) -> set[int]:
    seen, todo = set(sc["initial"]), list(sc["initial"])
    while todo:
        s = todo.pop()
        for src, _, dst in sc["transitions"]:
            if src == s and dst not in seen:
                seen.add(dst)
                todo.append(dst)
    return seen


def test_kappa_small_is_violated_on_a_reachable_pair_of_S_C(certified):
    rc, doc, md, d = certified["kappa-small"]
    assert rc == 1
    assert doc["verdict"] == "violated" and doc["failed_stage"] == "obligation"
    assert "thm1.state-feedback" in doc["basis"] and "violated" in doc["basis"]
    ob = _by_id(doc)
    assert ob["c.acasr.step"]["verdict"] == "violated" and ob["spec.asr"]["verdict"] == "holds"
    t1 = ob["thm1.state-feedback"]
    assert t1["verdict"] == "violated" and "directly on S_C" in t1["route"]
    ce = t1["counterexample"]
    assert ce["replayed"] is True and ce["in_S_C"] is True
    kappa = F(doc["parameters"]["claimed"]["c"]["kappa"])
    assert kappa == F(1, 50)
    # Def. 3, cond. 2 fails at the counterexample (recomputed from ξ' = 0.5 ξ + u)
    [xh], [uh], [xi] = ([F(x) for x in v] for v in (ce["cell"]["point"], ce["abstract_input"], ce["plant_state"]))
    eps = F(ce["epsilon"])
    assert eps >= kappa and abs(xh - xi) <= eps
    [b] = ce["branches"]
    assert [F(x) for x in b["plant_input"]] == [uh]
    assert [F(x) for x in b["plant_successor"]] == [A * xi + B * uh]
    [s] = b["abstract_successors"]
    assert F(s["point"][0]) == _round(A * xh + B * uh)
    assert abs(F(s["point"][0]) - (A * xi + B * uh)) > kappa + BETA * eps == F(b["radius"])
    # the pair (x̂, û) is reachable in S_C: sc.json's transitions are Ŝ's roundings, and
    # the counterexample's cell, with û, is a pair of a state reachable from the initial one
    sc = json.loads((d / "sc.json").read_text("utf-8"))
    points = [F(s["point"][0]) for s in sc["states"]]
    inputs = [F(u[0]) for u in sc["inputs"]]
    assert points[sc["initial"][0]] == 0                        # the design's initial state
    for src, j, dst in sc["transitions"]:
        assert points[dst] == _round(A * points[src] + B * inputs[j])
    reach = _reachable(sc)
    assert len(reach) == doc["sizes"]["composed_states"]
    assert any(points[src] == xh and inputs[j] == uh for src, j, _ in sc["transitions"] if src in reach)
    assert "**Verdict:** **violated**" in md and "thm1.state-feedback" in md
