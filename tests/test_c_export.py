"""The C99 export of the deployed controller (issue 16; docs/deployment.md §4): compiled
with the system C compiler (``cc -std=c99 -Wall -Wextra -Werror -pedantic``) and run against
the Python deployed controller on the measurement sequences of simulated closed-loop runs
with dropouts, step by step; unknown measurements; multi-dimensional measurements and
machines with more than 255 states; hostile free text in the header comment; the
``export-c`` command."""
from __future__ import annotations

import json
import random
import shutil
import subprocess
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.cli.main import main
from relcheck.io.c_export import comment_text, footprint, levels, write_deployed
from relcheck.io.loader import load_design
from relcheck.pipeline.certify import certify
from relcheck.pipeline.simulate import simulate
from relcheck.systems.deployed import DeployedController, DeployedRun

CC = shutil.which("cc")
needs_cc = pytest.mark.skipif(CC is None, reason="no C compiler: `cc` is not on PATH (the C export is still written)")
FLAGS = ["-std=c99", "-Wall", "-Wextra", "-Werror", "-pedantic"]

# reads lines "init k1 .. kd" / "step k1 .. kd" and prints "<returned value> <state>" per line
DRIVER = r"""
#include <stdio.h>
#include <string.h>
#include "controller.h"
int main(void)
{
    char cmd[16];
    relcheck_state_t s;
    s.q = 0;
    while (scanf("%15s", cmd) == 1) {
        relcheck_level_t y[RELCHECK_MEAS_DIM];
        long long v;
        int i, r;
        for (i = 0; i < RELCHECK_MEAS_DIM; i++) {
            if (scanf("%lld", &v) != 1) return 2;
            y[i] = (relcheck_level_t)v;
        }
        r = strcmp(cmd, "init") == 0 ? relcheck_init(&s, y) : relcheck_step(&s, y);
        printf("%d %d\n", r, (int)s.q);
    }
    return 0;
}
"""


def _build(D, tmp: Path) -> Path:
    write_deployed(D, tmp)
    (tmp / "driver.c").write_text(DRIVER)
    exe = tmp / "driver"
    r = subprocess.run([CC, *FLAGS, "-o", str(exe), str(tmp / "driver.c"), str(tmp / "controller.c")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    return exe


def _run_c(exe, lines) -> list[tuple[int, int]]:
    r = subprocess.run([str(exe)], input="\n".join(lines) + "\n", capture_output=True, text=True, timeout=60)
    assert r.returncode == 0, r.stderr
    return [tuple(map(int, ln.split())) for ln in r.stdout.splitlines()]


def _python(D, seq):
    """(returned input index or -1, state) per measurement, as the C functions define them."""
    out, s = [], 0
    for k, y in enumerate(seq):
        if k == 0:
            t, u = D.init(y)
            s = t if t is not None else s
        else:
            s, u = D.step(s, y)
        out.append((-1 if u is None else D.out[s], s))
    return out


def _lines(D, seq):
    lv = levels(D)["levels"]
    delta = F(D.measurement.get("delta", 1))

    def level(y):
        return lv[y] if y in lv else tuple(int(F(x) / delta) for x in y)
    return [("init " if k == 0 else "step ") + " ".join(map(str, level(y))) for k, y in enumerate(seq)]


@pytest.fixture(scope="module")
def paper():
    return certify(load_design(), tightest=False)


@pytest.fixture(scope="module")
def quantized():
    return certify(load_design("quantized-inputs"), tightest=False)


@needs_cc
@pytest.mark.parametrize("which", ["paper", "quantized"])
def test_c_matches_python_on_simulated_runs(which, request, tmp_path):
    cert = request.getfixturevalue(which)
    K = cert.controller
    D = K.deployed
    exe = _build(D, tmp_path)
    run = DeployedRun(K.det, D)
    for seed, rate in ((0, 0.2), (1, 0.5), (2, 0.9), (3, 0.0)):
        tr = simulate(cert.design, run, steps=40, seed=seed, dropout_rate=rate)
        seq = [r.y for r in tr.records]
        got, want = _run_c(exe, _lines(D, seq)), _python(D, seq)
        assert got == want, (seed, rate)
        # and both are what the simulated closed loop applied
        assert [i for i, _ in got[:-1]] == [r.input_index for r in tr.steps]
        assert [s for _, s in got] == [r.q for r in tr.records]
        assert all(i >= 0 for i, _ in got)


@needs_cc
def test_unknown_measurement_returns_the_sentinel_and_keeps_the_state(paper, tmp_path):
    D = paper.controller.deployed
    exe = _build(D, tmp_path)
    y0 = sorted(D.initial_by_y)[0]
    s0 = D.initial_by_y[y0]
    known = set(D.trans[s0])
    bad = next((F(k),) for k in range(-5, 50) if (F(k),) not in known)
    seq = [y0, bad, sorted(known)[0]]
    got = _run_c(exe, _lines(D, seq))
    assert got[1] == (-1, s0) and got == _python(D, seq)
    assert _run_c(exe, ["init 12345"]) == [(-1, 0)]              # no initial state for y0 = 12345


def _random_deployed(rng, n, dim, n_inputs=3):
    levels_ = [tuple(F(rng.randint(-3, 3)) for _ in range(dim)) for _ in range(6)]
    trans = [{y: rng.randrange(n) for y in rng.sample(levels_, rng.randint(0, len(levels_)))} for _ in range(n)]
    return DeployedController([(F(rng.randint(-9, 9), rng.randint(1, 9)),) for _ in range(n_inputs)],
                              [rng.randrange(n_inputs) for _ in range(n)], trans, {levels_[0]: 0, levels_[1]: n - 1},
                              design={"title": "random", "sha256": "0" * 64}, verdict="not certified",
                              measurement={"delta": F(1), "dimension": dim}), levels_


@needs_cc
@pytest.mark.parametrize("n,dim", [(1, 1), (5, 2), (300, 1), (66000, 1)])
def test_random_machines_match(n, dim, tmp_path):
    """Sizes that need uint8/uint16/uint32 state types, 2-D measurements, states without
    transitions: C and Python agree on random sequences (unknown measurements included)."""
    rng = random.Random(n * 10 + dim)
    D, lv = _random_deployed(rng, n, dim)
    exe = _build(D, tmp_path)
    for _ in range(3):
        seq = [rng.choice(lv) for _ in range(60)]
        assert _run_c(exe, _lines(D, seq)) == _python(D, seq)
    fp = footprint(D)
    assert fp["state_type"] == ("uint8_t" if n < 256 else "uint16_t" if n < 65536 else "uint32_t")


def test_measurement_levels_use_the_designs_step(quantized):
    D = quantized.controller.deployed
    delta = F(D.measurement["delta"])
    for y, k in levels(D)["levels"].items():
        assert tuple(delta * v for v in k) == y
    consts = D.measurement["constant_outputs"]
    assert all(F(x) / delta == int(F(x) / delta) for c in consts for x in c["value"])


def test_comment_text_cannot_end_the_comment():
    hostile = "a */ b\n#define X 1 /* ??/\n\x1b[31m é"
    safe = comment_text(hostile)
    assert "*/" not in safe and "\n" not in safe and "??" not in safe and "\\" not in safe and "\x1b" not in safe
    assert all(" " <= ch <= "~" for ch in safe)


@needs_cc
def test_hostile_title_compiles_and_stays_in_the_comment(paper, tmp_path):
    import copy
    D = copy.deepcopy(paper.controller.deployed)
    D.design["title"] = "evil */ int x = 1; /* ??/\n#error injected"
    D.measurement["constant_outputs"] = [{"modes": ["m*/1"], "value": [F(0)]}]
    exe = _build(D, tmp_path)
    for name in ("controller.h", "controller.c"):
        text = (tmp_path / name).read_text()
        comment = text[:text.index("*/") + 2]
        assert comment.startswith("/*") and comment.count("/*") == 1       # the header comment is closed once, at its end
        assert "evil U+002A/ int x" in comment
        assert not any(line.lstrip().startswith("#error") for line in text.splitlines())
    assert _run_c(exe, ["init 0"])[0][0] >= 0


@needs_cc
def test_footprint_of_the_papers_controller(paper, tmp_path):
    """The table sizes in the header are the const arrays' bytes (flash) and the state (RAM)."""
    D = paper.controller.deployed
    fp = footprint(D)
    write_deployed(D, tmp_path)
    head = (tmp_path / "controller.h").read_text()
    assert f"tables {fp['flash_table_bytes']} bytes (const), state {fp['ram_bytes']} byte(s)" in head
    r = subprocess.run([CC, *FLAGS, "-c", "-o", str(tmp_path / "c.o"), str(tmp_path / "controller.c")],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert fp["ram_bytes"] == 1 and fp["states"] == D.n_states


def test_certify_out_writes_deployed_and_export_c_reproduces_it(paper, tmp_path, capsys):
    from relcheck.io.report import write_certification
    out = tmp_path / "out"
    out.mkdir()
    write_certification(paper, out)
    dep = out / "deployed"
    data = json.loads((dep / "controller.json").read_text())
    assert data["verdict"] == "certified" and data["obligations"] == {"thm4.deployed": "holds",
                                                                       "ctrl.nonblocking.deployed": "holds"}
    head = (dep / "controller.h").read_text()
    assert data["design"]["sha256"] in head and "Verdict: certified" in head and "#define RELCHECK_CERTIFIED 1" in head
    assert main(["export-c", str(dep / "controller.json"), "--out", str(tmp_path / "again")]) == 0
    for name in ("controller.c", "controller.h"):
        assert (tmp_path / "again" / name).read_text() == (dep / name).read_text()


@pytest.mark.parametrize("content,needle", [
    ("{", "not JSON"),
    ('{"kind": "relcheck.report/1"}', "controller.kind"),
    ("[1, 2]", "not a JSON object"),
    ("[" * 100000 + "]" * 100000, "controller.json"),
])
def test_export_c_bad_input_exits_2_with_one_line(content, needle, tmp_path, capsys):
    p = tmp_path / "controller.json"
    p.write_text(content)
    assert main(["export-c", str(p), "--out", str(tmp_path / "o")]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and needle in err[0] and "Traceback" not in err[0]
    assert not (tmp_path / "o").exists()


def test_export_c_missing_file_exits_2(tmp_path, capsys):
    assert main(["export-c", str(tmp_path / "nope.json"), "--out", str(tmp_path / "o")]) == 2
    assert "not a file" in capsys.readouterr().err
