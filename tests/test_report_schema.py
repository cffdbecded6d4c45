"""report.json against its JSON Schema (relcheck/schemas/report.schema.json, documented in
docs/report-schema.md), and report.md against the obligation list.

A tiny design (1-D plant, one mode, 16 c-cells, 4 o-cells, a recurrence specification)
is certified end to end in a few seconds, with the tightest-κ search, so that every part of
the report is present; a second variant with an unrealisable specification exercises the
early stop (empty sizes).  The committed certificates under proofs/ are validated too.
"""
import copy
import json
from pathlib import Path

import pytest

jsonschema = pytest.importorskip("jsonschema")

from relcheck.pipeline.certify import certify  # noqa: E402
from relcheck.io.loader import load_design  # noqa: E402
from relcheck.obligations.context import Options  # noqa: E402
from relcheck.io.report import SCHEMA, write_certification  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]
SCHEMA_PATH = ROOT / "relcheck" / "schemas" / "report.schema.json"
PROOFS = ROOT / "proofs"

TINY = """
format = 1
title = "tiny: 1-D contraction, quantized sensor (report schema test)"
reference = "tests/test_report_schema.py"

[plant]
dimension = 1
modes = ["ok"]

[plant.maps.f]
A = [[0.5]]
B = [[1]]

[[plant.edges]]
from = "ok"
to = ["ok"]
map = "f"

[plant.inputs]
kind = "finite"
values = [0.05, 0.1]

[[plant.outputs]]
kind = "quantized"
C = [[1]]
step = 0.1
ties = "half-up"

[[plant.initial]]
mode = "ok"
point = [0]

[abstractions.c]
eta = [0.01]
lo = [0]
hi = [0.3]
ties = "half-up"
out_of_domain = "block"
inputs = "plant"
initial = [{ mode = "ok", point = [0] }]

[abstractions.o]
eta = [0.05]
lo = [0]
hi = [0.3]
ties = "half-up"
out_of_domain = "block"
inputs = "plant"
initial = [{ mode = "ok", point = [0] }]

[relations.c]
abstraction = "c"
kind = "acASR"
kappa = 0.01
beta = 0.5
norm = "inf"
inputs = "identity"

[relations.o]
abstraction = "o"
kind = "acSR"
kappa = 0.05
beta = 0.5
norm = "inf"
inputs = "identity"

[controller.specification]
kind = "recurrence"
target = { constraints = [{ a = [1], lo = TARGET_LO, hi = TARGET_HI }] }
"""


def _design(tmp_path_factory, name, lo, hi):
    p = tmp_path_factory.mktemp("designs") / f"{name}.toml"
    p.write_text(TINY.replace("TARGET_LO", lo).replace("TARGET_HI", hi), encoding="utf-8")
    return load_design(str(p))


@pytest.fixture(scope="module")
def validator():
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


@pytest.fixture(scope="module")
def tiny_out(tmp_path_factory):
    """The tiny design certified (with the tightest κ) and written to a directory."""
    cert = certify(_design(tmp_path_factory, "tiny", "0.05", "0.15"), Options(keep_smt2=True), tightest=True)
    out = tmp_path_factory.mktemp("tiny-report")
    write_certification(cert, out)
    return cert, out


@pytest.fixture(scope="module")
def unrealisable_out(tmp_path_factory):
    """Target outside the domain: certify stops after synthesis (verdict unknown)."""
    cert = certify(_design(tmp_path_factory, "unrealisable", "5", "6"), tightest=False)
    out = tmp_path_factory.mktemp("unrealisable-report")
    write_certification(cert, out)
    return cert, out


def _load(out):
    return json.loads((Path(out) / "report.json").read_text(encoding="utf-8"))


def _errors(validator, doc):
    return [f"{'/'.join(map(str, e.absolute_path))}: {e.message}" for e in validator.iter_errors(doc)]


def test_schema_is_valid_draft_2020_12():
    schema = json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))
    jsonschema.Draft202012Validator.check_schema(schema)
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    assert schema["properties"]["schema"]["const"] == SCHEMA


def test_tiny_report_validates(validator, tiny_out):
    cert, out = tiny_out
    doc = _load(out)
    assert _errors(validator, doc) == []
    assert doc["schema"] == SCHEMA
    # the report holds what certify computed
    assert doc["verdict"] == cert.verdict
    assert [o["id"] for o in doc["obligations"]] == [r.id for r in cert.results]
    assert set(doc["parameters"]["tightest"]) == {"c", "o"}
    assert doc["sizes"]["controller_states"] == len(cert.controller.states)


def test_tiny_report_md_names_every_obligation(tiny_out):
    cert, out = tiny_out
    md = (Path(out) / "report.md").read_text(encoding="utf-8")
    doc = _load(out)
    ids = [o["id"] for o in doc["obligations"]]
    assert len(ids) == len(set(ids)) and ids
    for oid in ids:
        assert f"`{oid}`" in md, oid


def test_tiny_report_covers_the_pipeline(tiny_out):
    """Every catalogue and pipeline obligation is in the report (a test of the schema's
    reach, not of the verdicts)."""
    ids = {o["id"] for o in _load(tiny_out[1])["obligations"]}
    expected = {"c.acasr.monotone", "c.acasr.init", "c.acasr.step", "o.acsr.monotone", "o.acsr.init", "o.acsr.step",
                "o.output-consistency", "side.d-bar", "side.uniform-input-r", "side.uniform-input-rcheck",
                "spec.asr", "side.restrictive-rc", "thm1.state-feedback", "ctrl.nonblocking",
                "thm2.observer", "thm3.bold-rc", "thm4.closed-loop"}
    assert expected <= ids


def test_smt2_paths_exist(tiny_out):
    """The queries were kept (Options(keep_smt2=True)): every listed path is a written file
    that states its obligation id and expected status."""
    out = Path(tiny_out[1])
    paths = [(o["id"], p) for o in _load(out)["obligations"] for p in o["smt2"]]
    assert paths
    for oid, p in paths:
        text = (out / p).read_text(encoding="utf-8")
        assert text.startswith(f"; relcheck query {oid}"), p
        assert "; expected status: " in text


def test_unrealisable_report_validates(validator, unrealisable_out):
    cert, out = unrealisable_out
    doc = _load(out)
    assert _errors(validator, doc) == []
    assert doc["verdict"] == "unknown"
    assert doc["sizes"] == {}
    assert doc["parameters"]["tightest"] == {}
    md = (Path(out) / "report.md").read_text(encoding="utf-8")
    for o in doc["obligations"]:
        assert f"`{o['id']}`" in md


def _mutations(doc):
    """(description, mutated copy) pairs that the schema must reject."""
    out = []

    def mut(desc, f):
        d = copy.deepcopy(doc)
        f(d)
        out.append((desc, d))

    mut("wrong schema version", lambda d: d.__setitem__("schema", "relcheck.report/0"))
    mut("overall verdict 'holds'", lambda d: d.__setitem__("verdict", "holds"))
    mut("missing sizes", lambda d: d.pop("sizes"))
    mut("obligation verdict 'ok'", lambda d: d["obligations"][0].__setitem__("verdict", "ok"))
    mut("obligation without smt2", lambda d: d["obligations"][0].pop("smt2"))
    mut("negative queries", lambda d: d["obligations"][0].__setitem__("queries", -1))
    mut("float κ", lambda d: d["parameters"]["claimed"]["c"].__setitem__("kappa", "0.005"))
    mut("holds with a counterexample",
        lambda d: d["obligations"][0].update(verdict="holds", counterexample={"summary": "x", "replayed": True}))
    mut("violated without a counterexample", lambda d: d["obligations"][0].update(verdict="violated", counterexample=None))
    mut("violated with an unreplayed counterexample",
        lambda d: d["obligations"][0].update(verdict="violated", counterexample={"summary": "x", "replayed": False}))
    mut("sizes missing a key", lambda d: d["sizes"].pop("observer_states"))
    mut("bad smt2 path", lambda d: d["obligations"][0].__setitem__("smt2", ["/abs/q.smt2"]))
    return out


def test_schema_rejects_malformed_reports(validator, tiny_out):
    doc = _load(tiny_out[1])
    for desc, bad in _mutations(doc):
        assert _errors(validator, bad), f"the schema accepts a report with {desc}"


@pytest.mark.parametrize("name", ["mizoguchi-ushio-2016", "quantized-inputs"])
def test_committed_proof_report_validates(validator, name):
    p = PROOFS / name / "report.json"
    if not p.exists():
        pytest.skip(f"{p} not present (regenerate with `python -m relcheck.proofs`)")
    doc = json.loads(p.read_text(encoding="utf-8"))
    assert _errors(validator, doc) == []
    md = p.with_name("report.md")
    if md.exists():
        text = md.read_text(encoding="utf-8")
        for o in doc["obligations"]:
            assert f"`{o['id']}`" in text, o["id"]
