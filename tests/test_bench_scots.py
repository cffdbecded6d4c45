"""The side by side with SCOTS (bench/scots.py, ``python -m bench --scots``): parsing of
SCOTS' output (a recorded sample), the skip paths (no sources, no compiler, a failed
build), and the layout of results.json — with a stand-in for SCOTS' binary that prints the
recorded sample, so no compiler is needed and nothing here depends on timing."""
from __future__ import annotations

import json
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from bench import run as bench_run  # noqa: E402
from bench import scots  # noqa: E402

# SCOTS v0.2's dcdc binary, as it printed on this project's machine (345,482 "out of
# domain" lines cut to three)
SAMPLE = """Uniform grid details:
Distance of grid points (eta): 0.0005 0.0005 
Lower-left grid point: 1.1505 5.4505 
Upper-right grid point: 1.55 5.8495 
Number of grid points in each dimension: 800 799 
Number of grid points: 639200
Distance of grid points (eta): 1 
Lower-left grid point: 1 
Upper-right grid point: 2 
Number of grid points in each dimension: 2 
Number of grid points: 2
Computing the transition function:
out of domain 
out of domain 
out of domain 
Elapsed time is 0.492427 seconds.
Number of transitions: 3782927
Memory per transition: 0.0130502

Synthesis: 
Elapsed time is 0.00557742 seconds.
Winning domain size: 593089

Write controller to controller.scs 
Done. 
"""


def test_parse_the_recorded_output():
    out = scots.parse_scots_output(SAMPLE)
    assert out["grid"] == {"shape": [800, 799], "cells": 639200, "eta": [0.0005, 0.0005],
                           "lower_left": [1.1505, 5.4505], "upper_right": [1.55, 5.8495]}
    assert out["abstraction_s"] == 0.492427 and out["synthesis_s"] == 0.00557742
    assert out["transitions"] == 3782927 and out["winning"] == 593089
    assert out["out_of_domain_lines"] == 3
    assert out["reported_maxrss_kib"] == round(0.0130502 * 3782927)


@pytest.mark.parametrize("cut,missing", [
    ("Winning domain size: 593089\n", "winning-domain size"),
    ("Number of transitions: 3782927\n", "number of transitions"),
    ("Synthesis: \n", "synthesis section"),
])
def test_parse_names_what_is_missing(cut, missing):
    with pytest.raises(ValueError, match=missing):
        scots.parse_scots_output(SAMPLE.replace(cut, ""))


def test_parse_rejects_other_output():
    with pytest.raises(ValueError):
        scots.parse_scots_output("Segmentation fault\n")


# --------------------------------------------------------------------------- skips
def _fake_sources(tmp_path: Path, build_body: str) -> Path:
    d = tmp_path / "scots-src"
    d.mkdir()
    (d / "build.sh").write_text("#!/usr/bin/env bash\nset -e\n" + build_body)
    (d / "build.sh").chmod(0o755)
    return d


def test_skip_without_sources(tmp_path):
    binary, why = scots.build_scots(None, tmp_path)
    assert binary is None and "no SCOTS sources" in why and "--scots DIR" in why
    binary, why = scots.build_scots(tmp_path / "nowhere", tmp_path)
    assert binary is None and "does not exist" in why
    binary, why = scots.build_scots(tmp_path, tmp_path)
    assert binary is None and "has no build.sh" in why


def test_skip_without_a_compiler(tmp_path, monkeypatch):
    d = _fake_sources(tmp_path, 'echo "$1/dcdc"\n')
    monkeypatch.delenv("CXX", raising=False)
    monkeypatch.setattr(scots.shutil, "which", lambda name: None)
    binary, why = scots.build_scots(d, tmp_path / "out")
    assert binary is None and "no C++11 compiler" in why


def test_skip_when_the_build_fails(tmp_path, monkeypatch):
    d = _fake_sources(tmp_path, 'echo "dcdc.cc:1: error: no such header" >&2\nexit 3\n')
    monkeypatch.setattr(scots, "find_compiler", lambda: "/usr/bin/c++")
    binary, why = scots.build_scots(d, tmp_path / "out")
    assert binary is None and "build.sh failed (exit 3)" in why and "no such header" in why


def test_compiler_from_cxx(monkeypatch):
    monkeypatch.setenv("CXX", sys.executable)
    assert scots.find_compiler() == sys.executable


# ----------------------------------------------------------------- results.json
@pytest.fixture(scope="module")
def small_design(tmp_path_factory):
    """bench/dcdc_scots.toml on a 41 × 41 lattice (2η = 1/100): a quick relcheck side."""
    text = (ROOT / "bench" / "dcdc_scots.toml").read_text()
    assert 'eta = "1/4000"' in text
    p = tmp_path_factory.mktemp("design") / "dcdc-small.toml"
    p.write_text(text.replace('eta = "1/4000"', 'eta = "1/200"'))
    return p


def _stand_in(tmp_path: Path) -> Path:
    """Sources whose build.sh 'builds' a script that prints SAMPLE and writes controller.scs."""
    sample = tmp_path / "sample.txt"
    sample.write_text(SAMPLE)
    body = (f'cat > "$1/dcdc" <<EOF\n#!/bin/sh\ncat {sample}\necho controller > controller.scs\nexit 1\nEOF\n'
            'chmod +x "$1/dcdc"\necho "$1/dcdc"\n')
    return _fake_sources(tmp_path, body)


def _run(argv, monkeypatch):
    monkeypatch.setattr(scots, "find_compiler", lambda: "/usr/bin/c++")
    assert bench_run.main(argv) == 0


def test_results_layout_side_by_side(tmp_path, monkeypatch, small_design, capsys):
    out = tmp_path / "out"
    out.mkdir()
    # an earlier full run: a partial run keeps its other groups
    (out / "results.json").write_text(json.dumps({"mode": "full", "started": "earlier", "synthesis": {"kept": 1}}))
    _run(["--quick", "--scots", str(_stand_in(tmp_path)), "--scots-design", str(small_design), "--out", str(out)],
         monkeypatch)
    R = json.loads((out / "results.json").read_text())
    assert R["synthesis"] == {"kept": 1} and R["started"] == "earlier"
    assert R["partial_runs"][-1]["groups"] == ["scots"] and "--scots" in R["partial_runs"][-1]["command"]
    S = R["scots"]
    assert S["status"] == "ok" and S["design"] == str(small_design)
    assert {"start", "after_relcheck", "end"} <= set(S["load_average"])
    sc = S["scots"]
    assert sc["n"] == 3 and sc["transitions"] == 3782927 and sc["winning"] == 593089
    assert sc["abstraction_s"] == 0.492427 and sc["synthesis_s"] == 0.00557742 and sc["same_answers"]
    assert all(r["controller_written"] and r["exit_code"] == 1 for r in sc["runs"])
    rel = S["relcheck"]
    assert rel["status"] == "ok" and rel["shape"] == [41, 41] and rel["states"] == 1681
    for k in ("abstraction", "game", "synthesis", "synthesis_cold", "masks", "safety"):
        assert rel[k]["n"] >= 1 and rel[k]["median_s"] > 0, k
    assert rel["abstraction"]["tracemalloc_peak_mib"] > 0 and 0 < rel["winning"] <= rel["states"]
    sb = S["side_by_side"]
    assert set(sb) == set(scots.LABELS)
    for k, row in sb.items():
        if row["relcheck"] is None:         # a lattice-guarantee design has no plant-level domain
            assert k == "winning_plant_level" and row["ratio"] is None
            continue
        assert row["ratio"] == pytest.approx(row["relcheck"] / row["scots"]), k
    assert sb["winning"]["scots"] == 593089 and sb["winning"]["relcheck"] == rel["winning"]
    assert sb["abstraction_s"]["relcheck"] == rel["abstraction"]["median_s"]
    assert sb["synthesis_s"]["relcheck"] == rel["synthesis"]["median_s"]
    ids = {t["id"]: t for t in R["targets"]}
    assert isinstance(ids["scots.synthesis"]["met"], bool) and isinstance(ids["scots.abstraction"]["met"], bool)
    printed = capsys.readouterr().out
    assert "Side by side with SCOTS v0.2" in printed and "winning domain" in printed


def test_results_say_why_the_comparison_was_skipped(tmp_path, monkeypatch, small_design, capsys):
    out = tmp_path / "out"
    _run(["--quick", "--scots", str(tmp_path / "no-scots-here"), "--scots-design", str(small_design),
          "--out", str(out)], monkeypatch)
    R = json.loads((out / "results.json").read_text())
    S = R["scots"]
    assert S["status"] == "skipped" and "does not exist" in S["why"]
    assert S["relcheck"]["status"] == "ok" and "side_by_side" not in S and "scots" not in S
    ids = {t["id"]: t for t in R["targets"]}
    assert ids["scots.synthesis"]["met"] is None and "does not exist" in ids["scots.synthesis"]["figure"]
    assert "skipped" in capsys.readouterr().out


def test_default_sources_are_found_from_the_repository():
    d = scots.default_scots_dir()
    assert d is None or (d / "build.sh").is_file()
    assert scots.default_design() in ("dcdc-boost", str(scots.DRAFT))
