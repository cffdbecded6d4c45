"""relcheck simulate: the certified closed loop of the paper's example with random
dropouts, the runtime monitor, the trace CSV and the figures."""
from __future__ import annotations

import copy
import csv
import io
from argparse import Namespace
from fractions import Fraction

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.replay import plant_output
from relcheck.cli.simulate import run as run_simulation
from relcheck.pipeline.simulate import (MonitorViolation, channel_labels, edge_weights, monitor, simulate,
                               write_outputs)

STEPS, SEED, RATE = 40, 7, 0.2
PNG = b"\x89PNG\r\n\x1a\n"


@pytest.fixture(scope="module")
def design():
    return load_design()


@pytest.fixture(scope="module")
def cert(design):
    from relcheck.pipeline.certify import certify
    c = certify(design, tightest=False)
    assert c.verdict == "certified", c.basis
    return c


@pytest.fixture(scope="module")
def trace(design, cert):
    return simulate(design, cert.controller, steps=STEPS, seed=SEED, dropout_rate=RATE)


# ------------------------------------------------------------------ channel model
def test_channel_weights_paper(design):
    plant = design.plant
    w = dict(zip((e.target for e in plant.edges_from("00")), edge_weights(plant, plant.edges_from("00"), 0.2)))
    assert w == pytest.approx({"00": 0.64, "01": 0.16, "10": 0.16, "11": 0.04})
    # from 01 the sensor packet cannot be lost again: the actuator loss keeps probability p
    w = dict(zip((e.target for e in plant.edges_from("01")), edge_weights(plant, plant.edges_from("01"), 0.2)))
    assert w == pytest.approx({"00": 0.8, "10": 0.2})
    assert edge_weights(plant, plant.edges_from("11"), 0.9) == [1.0]
    assert channel_labels(plant) == ["controller→plant (mode char 1)", "plant→controller (mode char 2)"]


# ------------------------------------------------------------------ the closed loop
def test_closed_loop_monitor_holds(design, cert, trace):
    K = cert.controller
    assert len(trace.records) == STEPS + 1 and [r.time for r in trace.records] == list(range(STEPS + 1))
    assert trace.records[0].xi == (0, 0) and trace.records[0].mode == "00"
    for r in trace.records:     # the monitor ran inside simulate; re-check it independently
        assert monitor(K, r.q, r.mode, r.xi) is None
        assert isinstance(r.xi[0], Fraction)
    # some losses on both channels, never two in a row on one channel
    assert all(n > 0 for n in trace.dropouts())
    for c in range(2):
        seq = [r.losses[c] for r in trace.records]
        assert not any(a and b for a, b in zip(seq, seq[1:]))


def test_plant_is_exact(design, trace):
    """Each recorded state is the exact successor of the previous one along the
    recorded edge, and y is H of it."""
    plant = design.plant
    for prev, r in zip(trace.records, trace.steps):
        assert r.xi == plant.maps[r.edge_map].apply(prev.xi, r.u)
        assert r.y == plant_output(plant, r.mode, r.xi)
        assert r.y_c == Fraction(27042, 10000) * r.xi[0] + Fraction(22535, 10000) * r.xi[1]


def test_response_without_losses(design, cert):
    """No dropouts: the controller applies 0.064 once, then 0.032 for ever, and y_c
    converges to the fixed point of u = 0.032, y* = C (I − A)⁻¹ B · 0.032
    = 780851271/781250000 ≈ 0.99949."""
    t = simulate(design, cert.controller, steps=STEPS, seed=0, dropout_rate=0.0)
    assert [r.u for r in t.steps] == [(Fraction(8, 125),)] + [(Fraction(4, 125),)] * (STEPS - 1)
    y_star = Fraction(780851271, 781250000)
    assert abs(t.records[-1].y_c - y_star) < Fraction(1, 10 ** 9)
    assert abs(float(t.records[-1].y_c) - 1) < 6e-4


def test_response_with_losses(trace):
    """20 % dropouts (seed 7): an actuator loss gives u = 0 at the plant and y_c drops
    below 0.5; y_c climbs back and is within [0.9, 1.1] once three inputs in a row have
    been delivered, and within the design's target band [0.7, 1.3] at every step whose
    input was delivered.  The run ends right after an actuator loss at step 39, so the
    final y_c is ≈ 0.773, on its way back from ≈ 0.406; before that loss it was ≈ 0.9992."""
    recs = trace.records
    for k in range(1, len(recs)):
        y = float(recs[k].y_c)
        if recs[k].losses[0]:
            assert y < 0.5, (k, y)
        else:
            assert 0.7 <= y <= 1.3, (k, y)
        if k >= 4 and not any(recs[j].losses[0] for j in range(k - 2, k + 1)):
            assert 0.9 <= y <= 1.1, (k, y)
    assert recs[39].losses[0] and not recs[40].losses[0]
    assert float(recs[38].y_c) == pytest.approx(0.9992, abs=1e-4)
    assert float(recs[39].y_c) == pytest.approx(0.4057, abs=1e-4)
    assert float(recs[40].y_c) == pytest.approx(0.7730, abs=1e-4)


def test_deterministic(design, cert, trace):
    again = simulate(design, cert.controller, steps=STEPS, seed=SEED, dropout_rate=RATE)
    assert again.to_csv() == trace.to_csv()
    other = simulate(design, cert.controller, steps=STEPS, seed=SEED + 1, dropout_rate=RATE)
    assert [r.losses for r in other.records] != [r.losses for r in trace.records]


def test_no_dropouts(design, cert):
    t = simulate(design, cert.controller, steps=15, seed=0, dropout_rate=0.0)
    assert t.dropouts() == [0, 0] and all(r.mode == "00" for r in t.records)


# ------------------------------------------------------------------ outputs
def _check_outputs(out, steps):
    rows = list(csv.DictReader(io.StringIO((out / "trace.csv").read_text(encoding="utf-8"))))
    assert len(rows) == steps
    assert [int(r["time"]) for r in rows] == list(range(1, steps + 1))
    for r in rows:
        assert float(Fraction(r["xi1"])) == pytest.approx(float(r["xi1_float"]))
        assert float(Fraction(r["y_c"])) == pytest.approx(float(r["y_c_float"]))
    for name in ("dropouts.png", "response.png", "candidates.png", "belief_sizes.png", "sc_states.png"):
        data = (out / name).read_bytes()
        assert len(data) > 1000 and data[:8] == PNG, name
    return rows


def test_write_outputs(design, cert, trace, tmp_path):
    write_outputs(trace, design, cert, tmp_path)
    rows = _check_outputs(tmp_path, STEPS)
    assert rows[-1]["y_c"] == str(trace.records[-1].y_c)
    assert (tmp_path / "trace.csv").read_text(encoding="utf-8") == trace.to_csv()


def _args(tmp_path, **kw):
    base = dict(design=None, steps=STEPS, seed=SEED, dropout_rate=RATE, out=str(tmp_path / "sim"), force=False)
    base.update(kw)
    return Namespace(**base)


def test_run_simulation(cert, tmp_path, monkeypatch, capsys):
    import relcheck.pipeline.certify as certify
    monkeypatch.setattr(certify, "certify", lambda *a, **k: cert)     # certified once, in the fixture
    assert run_simulation(_args(tmp_path)) == 0
    _check_outputs(tmp_path / "sim", STEPS)
    out = capsys.readouterr().out
    assert f"simulated {STEPS} steps" in out and "final y_c" in out and "max candidates" in out
    assert run_simulation(_args(tmp_path)) == 0          # its own directory: rewritten without --force


def test_run_simulation_refuses(cert, tmp_path, monkeypatch, capsys):
    import relcheck.pipeline.certify as certify
    from relcheck.model.errors import UsageError
    (tmp_path / "busy").mkdir()
    (tmp_path / "busy" / "mine.txt").write_text("x")
    monkeypatch.setattr(certify, "certify", lambda *a, **k: cert)
    with pytest.raises(UsageError, match="not empty"):
        run_simulation(_args(tmp_path, out=str(tmp_path / "busy")))
    bad = copy.copy(cert)
    bad.verdict, bad.basis = "violated", "thm4.closed-loop is violated"
    monkeypatch.setattr(certify, "certify", lambda *a, **k: bad)
    assert run_simulation(_args(tmp_path)) == 1
    assert "not certified" in capsys.readouterr().out
    assert not (tmp_path / "sim" / "trace.csv").exists()


# ------------------------------------------------------------------ broken controllers
def _broken(K):
    B = copy.copy(K)
    B.trans = {q: dict(d) for q, d in K.trans.items()}
    B.choice = dict(K.choice)
    return B


def test_monitor_catches_wrong_jump(design, cert):
    """Every transition sent back to the initial controller state (candidates at the
    origin): the plant has moved on, the monitor fires."""
    K = cert.controller
    B = _broken(K)
    q0 = K.initial[0]
    B.trans = {q: {y: q0 for y in d} for q, d in K.trans.items()}
    with pytest.raises(MonitorViolation, match=r"step [12]: .*outside the certified relation") as ei:
        simulate(design, B, steps=STEPS, seed=SEED, dropout_rate=RATE)
    assert ei.value.exit_code == 1
    assert "plant state" in str(ei.value) and f"controller state {q0}" in str(ei.value)
    last = ei.value.trace.records[-1]           # the partial trace ends with the violating step
    assert last.q == q0 and last.time >= 1 and monitor(K, q0, last.mode, last.xi) is not None


def test_run_simulation_monitor_fires(cert, tmp_path, monkeypatch, capsys):
    """The command with a broken (permissive) controller: exit code 1 through the CLI's
    error path, and the steps before the violation in trace.csv."""
    import relcheck.pipeline.certify as certify
    from relcheck.cli.main import main
    K = cert.controller
    bad = copy.copy(cert)
    bad.controller = _broken(K)
    bad.controller.trans = {q: {y: K.initial[0] for y in d} for q, d in K.trans.items()}
    monkeypatch.setattr(certify, "certify", lambda *a, **k: bad)
    assert main(["simulate", "--permissive", "--steps", str(STEPS), "--seed", str(SEED), "--out", str(tmp_path / "sim")]) == 1
    err = capsys.readouterr()
    assert "relcheck: error: step" in err.err and "outside the certified relation" in err.err
    assert "monitor fired" in err.out
    rows = list(csv.DictReader(io.StringIO((tmp_path / "sim" / "trace.csv").read_text(encoding="utf-8"))))
    assert 1 <= len(rows) <= 2 and rows[-1]["controller_state"] == str(K.initial[0])


def test_monitor_catches_wrong_input(design, cert):
    """Every state's choice replaced by the other input: the transitions were built for
    the original input, so the plant and the controller's candidates drift apart."""
    K = cert.controller
    assert len(K.sc.inputs) == 2
    B = _broken(K)
    B.choice = {q: None if v is None else 1 - v for q, v in K.choice.items()}
    with pytest.raises(MonitorViolation, match=r"step \d+: "):
        simulate(design, B, steps=STEPS, seed=SEED, dropout_rate=RATE)


def test_monitor_catches_missing_transition(design, cert):
    K = cert.controller
    B = _broken(K)
    for q in B.trans:
        B.trans[q] = {}
    with pytest.raises(MonitorViolation, match=r"step 1: the controller has no transition on the measurement"):
        simulate(design, B, steps=5, seed=SEED, dropout_rate=RATE)


# ------------------------------------------------------------------ plots
def test_plot_grid_cells_and_errors(cert, tmp_path, monkeypatch):
    import sys
    import numpy as np
    from relcheck.io import plots
    from relcheck.model.errors import UsageError
    g = cert.controller.c.grid
    cells = np.zeros(g.ncells, dtype=bool)
    cells[:50] = True
    p = plots.plot_grid(g, cells, tmp_path / "cells.png", "one mode", points=[("00", (Fraction(1, 10), Fraction(1, 5)))])
    assert p.read_bytes()[:8] == PNG
    with pytest.raises(UsageError, match="mask has 3 entries"):
        plots.plot_grid(g, [True, False, True], tmp_path / "bad.png")
    monkeypatch.setitem(sys.modules, "matplotlib.figure", None)     # matplotlib missing
    with pytest.raises(UsageError, match=r"relcheck\[plots\]"):
        plots.plot_grid(g, cells, tmp_path / "none.png")
