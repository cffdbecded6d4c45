"""proofs/ cannot go stale: regenerate the certificates and compare verdicts and sizes
with what is committed (regenerate with `python -m relcheck.proofs`)."""
import json
from pathlib import Path

import pytest

from relcheck.proofs import summary
from relcheck.io.report import certification_json, write_certification

PROOFS = Path(__file__).resolve().parents[1] / "proofs"


def _committed(name):
    p = PROOFS / name / "report.json"
    if not p.exists():
        pytest.fail(f"{p} is missing: run `python -m relcheck.proofs`")
    return json.loads(p.read_text(encoding="utf-8"))


def test_paper_certificate_is_current(paper_cert, tmp_path):
    write_certification(paper_cert, tmp_path)
    fresh = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    assert summary(fresh) == summary(_committed("mizoguchi-ushio-2016"))
    assert fresh["parameters"]["tightest"] == _committed("mizoguchi-ushio-2016")["parameters"]["tightest"]
    for f in ("report.md", "controller.json", "sc.json"):
        assert (tmp_path / f).stat().st_size > 0


def test_paper_certificate_content():
    rep = _committed("mizoguchi-ushio-2016")
    v = {o["id"]: o["verdict"] for o in rep["obligations"]}
    assert rep["verdict"] == "certified"
    assert v["o.output-consistency"] == "violated"     # docs/semantics.md §1.6
    advice = {o["id"] for o in rep["obligations"] if o["details"].get("part_of_verdict") is False}
    assert advice == {"spec.plant"}                  # the lattice guarantee: advice, not claimed
    assert all(v[i] == "holds" for i in v if i not in {"o.output-consistency"} | advice)
    assert rep["sizes"]["c_abstraction_states"] == 6724 and rep["sizes"]["o_abstraction_states"] == 100
    assert rep["paper"]["observer_states"] == 10 and rep["paper"]["controller_states"] == 27
    md = (PROOFS / "mizoguchi-ushio-2016" / "report.md").read_text(encoding="utf-8")
    for oid in v:
        assert f"`{oid}`" in md
    smt2 = list((PROOFS / "mizoguchi-ushio-2016" / "smt2").rglob("*.smt2"))
    assert smt2 and all("; expected status:" in p.read_text(encoding="utf-8") for p in smt2[:20])


def test_quantized_certificate_is_current(tmp_path):
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    cert = certify(load_design("quantized-inputs"))
    assert summary(certification_json(cert)) == summary(_committed("quantized-inputs"))


def test_dcdc_boost_certificate_is_current():
    """The boost converter (state feedback, plant-level safety): the committed certificate is
    what certify gives now, and it claims the written safe set for the real plant."""
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    fresh = certification_json(certify(load_design("dcdc-boost")))
    rep = _committed("dcdc-boost")
    assert summary(fresh) == summary(rep)
    v = {o["id"]: o for o in rep["obligations"]}
    assert rep["verdict"] == "certified"
    assert v["thm1.state-feedback"]["verdict"] == "holds" and v["spec.plant"]["verdict"] == "holds"
    assert v["spec.plant"]["details"].get("part_of_verdict") is not False    # guarantee = "plant"
    assert "thm4.closed-loop" not in v and "o.acsr.step" not in v            # no o-relation
    assert rep["sizes"]["c_abstraction_states"] == 801 * 801
