"""cvc5 re-checks relcheck's SMT-LIB2 queries (issue 7: every holds verdict of the shipped
designs re-checked by a second solver; skipped only when cvc5 cannot be imported)."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import pytest

from relcheck.pipeline import crosscheck
from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import run_obligations
from relcheck.obligations.context import CheckContext, Options
from relcheck.obligations.result import Result

needs_cvc5 = pytest.mark.skipif(not crosscheck.available(), reason="cvc5 is not installed (pip install cvc5)")
CASES = Path(__file__).parent / "designs" / "cases"


@pytest.fixture(scope="module", params=["mizoguchi-ushio-2016", "quantized-inputs"])
def shipped(request):
    ctx = CheckContext(load_design(request.param), Options(keep_smt2=True))
    results = run_obligations(ctx)
    return request.param, results, crosscheck.cross_check(results)


@needs_cvc5
def test_every_holds_verdict_of_the_shipped_designs_is_confirmed(shipped):
    name, results, cc = shipped
    assert cc["available"] and cc["solver"].startswith("cvc5")
    holds = [r for r in results if r.verdict == "holds" and r.smt2]
    assert holds, name
    for r in holds:
        o = cc["obligations"][r.id]
        assert o["agrees"] is True, (r.id, o)
        assert o["queries"] == len(r.smt2) and o["cvc5"]["unknown"] == o["cvc5"]["error"] == 0
    assert not cc["disagreements"], cc["disagreements"]


@needs_cvc5
def test_each_holds_piece_is_unsat_or_its_expected_witness(shipped):
    """Per query: cvc5 answers the expected status written in the file (unsat for a
    negated obligation's piece, sat for an initial-state witness).  The base of a
    pushed query alone is satisfiable, so an unsat answer also shows that the written
    script holds the piece's assertions on top of the common part."""
    name, results, _ = shipped
    for r in results:
        if r.verdict != "holds":
            continue
        for text in r.smt2:
            exp = crosscheck.expected_status(text)
            assert exp in ("sat", "unsat")
            if r.id.endswith(("step", "monotone", "output-consistency")) or r.id == "o.acsr.init":
                assert exp == "unsat", (r.id, crosscheck.query_name(text))
            status, note = crosscheck.solve_cvc5(text)
            assert status == exp, (r.id, crosscheck.query_name(text), status, note)


@needs_cvc5
def test_overall_agreement_including_the_violated_output_condition(shipped):
    name, results, cc = shipped
    assert cc["agree"] is True
    oc = cc["obligations"]["o.output-consistency"]
    assert oc["verdict"] == "violated" and oc["agrees"] is True and oc["cvc5"]["sat"] >= 1
    assert cc["queries"] == sum(len(r.smt2) for r in results)


@needs_cvc5
def test_a_false_holds_would_be_caught():
    """Not vacuous: a query whose answer is sat, filed under a holds verdict, is a
    disagreement and the overall agreement is False."""
    ctx = CheckContext(load_design(CASES / "kappa-small.toml"), Options(keep_smt2=True))
    [r] = run_obligations(ctx, only=["c.acasr.step"])
    assert r.verdict == "violated"
    fake = Result("c.acasr.step", "Def. 3, cond. 2", "", "holds", smt2=list(r.smt2))
    cc = crosscheck.cross_check([fake])
    assert cc["agree"] is False
    assert any("holds was reported" in d["why"] for d in cc["disagreements"])
    genuine = crosscheck.cross_check([r])
    assert genuine["agree"] is True and genuine["obligations"]["c.acasr.step"]["agrees"] is True


@needs_cvc5
def test_unreadable_script_is_undecided_not_agreement():
    fake = Result("c.acasr.monotone", "Def. 3", "", "holds",
                  smt2=["; relcheck query x\n; expected status: unsat\n(assert (> y 0))\n(check-sat)\n"])
    cc = crosscheck.cross_check([fake], z3=False)
    assert cc["agree"] is False and cc["undecided_count"] == 1
    assert cc["undecided"][0]["cvc5"] == "error"


@needs_cvc5
def test_certification_without_kept_queries_is_regenerated():
    from relcheck.pipeline.certify import certify
    cert = certify(load_design(CASES / "certify-small.toml"), Options(), tightest=False)
    assert not any(r.smt2 for r in cert.results)
    cc = crosscheck.cross_check(cert)
    assert "re-run" in cc["source"] and "differ" not in cc["source"]
    assert cc["agree"] is True and cc["queries"] > 0


@needs_cvc5
def test_cli_certify_cross_check(tmp_path):
    out = tmp_path / "out"
    p = subprocess.run([sys.executable, "-m", "relcheck.cli", "certify", str(CASES / "certify-small.toml"),
                        "--cross-check", "cvc5", "--out", str(out), "--quiet"], capture_output=True, text=True, timeout=300)
    assert p.returncode == 0, p.stderr
    doc = json.loads((out / "report.json").read_text(encoding="utf-8"))
    cc = doc["extra"]["cross_check"]
    assert cc["available"] and cc["agree"] is True and cc["queries"] > 0
    assert "queries kept" in cc["source"]


def test_without_cvc5_nothing_is_claimed(monkeypatch):
    monkeypatch.setattr(crosscheck, "available", lambda: False)
    cc = crosscheck.cross_check([])
    assert cc["available"] is False and cc["agree"] is None and "pip install cvc5" in cc["reason"]


def test_expected_status_parsing():
    assert crosscheck.expected_status("; relcheck query a\n; expected status: unsat\n(check-sat)") == "unsat"
    assert crosscheck.expected_status("; expected status: sat\n") == "sat"
    assert crosscheck.expected_status("(check-sat)") == "unknown"
