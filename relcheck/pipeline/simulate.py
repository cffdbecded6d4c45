"""``relcheck simulate``: the certified closed loop with random channel losses.

The plant is computed exactly (:class:`fractions.Fraction`) from its initial point.  At
each step the output-feedback controller in state ``q`` applies its chosen input
``choice[q]``; :meth:`OFController.matched_inputs` gives the plant input ``u``.  The
channel then picks the next mode among the plant edges from the current mode (a seeded
:class:`numpy.random.Generator`), the plant moves along the chosen edge's affine map,
the sensor gives ``y = H(ξ', m')`` and the controller moves to ``trans[q][y]``.

Channel model.  When every mode name is a string of ``0``/``1`` of one length and the
first mode is all zeros (the paper: ``"00"``..``"11"``), character ``c`` of a mode is
channel ``c``, ``1`` meaning the packet of that step was lost.  Each edge ``m → m'`` is
weighted by ``∏_c p^{m'_c} (1 − p)^{1 − m'_c}`` (independent losses of probability
``p = dropout_rate``) and the weights are renormalised over the edges the design allows,
so a loss happens with probability ``p`` whenever the design allows it, and never when
it does not (the paper's edges forbid two losses in a row on one channel).  Otherwise
the "nominal" edges (those into ``plant.modes[0]``) share ``1 − p`` and the others ``p``.

Runtime monitor.  After every step (and at time 0) the plant state must lie in the
certified relation with the controller state: some candidate ``x̂`` of the controller
state in the same mode with ``‖x̂ − ξ‖ ≤ ρ(ε1*)`` and some observer candidate ``x̌`` in the
same mode with ``‖ξ − x̌‖ ≤ ρ(ε2*)``, checked exactly.  A violation, a missing
transition on the measured output or a blocking controller raise
:class:`MonitorViolation` (exit code 1).
"""
from __future__ import annotations

import csv
import functools
import io
from dataclasses import dataclass, field
from fractions import Fraction

from ..model.errors import RelcheckError, UsageError
from ..model.numbers import int_text
from ..obligations.replay import plant_output

MAX_STEPS = 10_000          # --steps (docs: the exact state grows with every step)
MAX_SEED = 2 ** 64 - 1
EXACT_CELL_CHARS = 200      # trace.csv: exact p/q only up to this length (else left empty)


class MonitorViolation(RelcheckError):
    """The closed loop left the certified relation (or the controller could not move).

    ``trace`` holds the steps simulated before the violation."""

    exit_code = 1
    trace = None


# ------------------------------------------------------------------------ records
@dataclass
class StepRecord:
    """The closed loop at time ``time``; for ``time ≥ 1`` also the step from ``time − 1``."""

    time: int
    mode: str
    xi: tuple                    # exact plant state
    y: tuple                     # measurement H(ξ, m) (exact)
    y_c: Fraction | None         # continuous output C ξ of the first quantized output rule
    q: int                       # controller state after the measurement
    n_observer: int              # observer candidates of q
    n_controller: int            # Ŝ_C candidates of q
    losses: tuple = ()           # per channel: was the packet of this step lost
    q_from: int | None = None    # controller state that chose the input
    input_index: int | None = None
    u: tuple | None = None       # plant input sent by the controller
    edge_map: str | None = None  # map name of the mode edge taken


@dataclass
class Trace:
    """A simulation: ``records[0]`` is time 0 (the initial state), ``records[k]`` step ``k``."""

    design: str
    seed: int
    dropout_rate: float
    channels: list               # channel labels (one per loss column)
    records: list = field(default_factory=list)

    @property
    def steps(self) -> list:
        """The records after time 0."""
        return self.records[1:]

    def dropouts(self) -> list:
        """Number of losses per channel."""
        return [sum(1 for r in self.steps if r.losses[c]) for c in range(len(self.channels))]

    def csv_header(self) -> list:
        """The column names of trace.csv."""
        n = len(self.records[0].xi)
        m = len(self.records[1].u) if len(self.records) > 1 else 0
        ny = len(self.records[0].y)
        return (["time", "controller_state_before", "input_index"]
                + [f"u{i + 1}" for i in range(m)] + [f"u{i + 1}_float" for i in range(m)]
                + ["edge_map", "mode"] + [f"loss_{c + 1}" for c in range(len(self.channels))]
                + [f"xi{i + 1}" for i in range(n)] + [f"xi{i + 1}_float" for i in range(n)]
                + ["y_c", "y_c_float"] + [f"y{i + 1}" for i in range(ny)]
                + ["controller_state", "observer_candidates", "controller_candidates"])

    @staticmethod
    def csv_row(r) -> list:
        """One record as a row of trace.csv (exact values as ``p/q``, floats beside them)."""
        return ([r.time, r.q_from, r.input_index]
                + [exact_cell(x) for x in r.u] + [float_cell(x) for x in r.u]
                + [r.edge_map, r.mode] + [int(b) for b in r.losses]
                + [exact_cell(x) for x in r.xi] + [float_cell(x) for x in r.xi]
                + ([exact_cell(r.y_c), float_cell(r.y_c)] if r.y_c is not None else ["", ""])
                + [exact_cell(x) for x in r.y]
                + [r.q, r.n_observer, r.n_controller])

    def write_csv(self, f) -> None:
        """Stream the CSV to the text file ``f``, one row per step (time 1..N): exact
        values (fractions as ``p/q``, left empty beyond 200 characters: the exact state
        grows with every step) and float columns; deterministic.  Linear in the steps."""
        w = csv.writer(f, lineterminator="\n")
        w.writerow(self.csv_header())
        for r in self.steps:
            w.writerow(self.csv_row(r))

    def to_csv(self) -> str:
        """:meth:`write_csv` into a string."""
        buf = io.StringIO()
        self.write_csv(buf)
        return buf.getvalue()


def exact_cell(x) -> str:
    """``p/q`` (or ``p``) of an exact value when at most 200 characters long, else ``""``
    (never a 4,300-digit ``int → str``: the length is known from the bit lengths first)."""
    x = Fraction(x)
    if (x.numerator.bit_length() + x.denominator.bit_length()) * 0.30103 > EXACT_CELL_CHARS + 2:
        return ""
    text = int_text(x.numerator) if x.denominator == 1 else f"{int_text(x.numerator)}/{int_text(x.denominator)}"
    return text if len(text) <= EXACT_CELL_CHARS else ""


def float_cell(x) -> str:
    """The nearest double of an exact value (``inf`` beyond the double range)."""
    try:
        return repr(float(x))
    except OverflowError:
        return "inf" if x > 0 else "-inf"


# ------------------------------------------------------------------------ channel
def _bit_modes(plant) -> bool:
    return _bit_mode_names(tuple(plant.modes))


@functools.lru_cache(maxsize=16)
def _bit_mode_names(ms: tuple) -> bool:
    return (len({len(m) for m in ms}) == 1 and all(set(m) <= {"0", "1"} for m in ms)
            and set(ms[0]) <= {"0"} and len(ms[0]) > 0)


def channel_labels(plant) -> list:
    """Loss-column labels.  For bit-string modes one per character: ``plant→controller``
    when every mode with the bit set has a constant output (the sensor packet was lost),
    ``controller→plant`` when every edge into such a mode uses a map with ``B = 0`` (the
    input was lost), else ``channel c``.  Otherwise one column: left the nominal mode."""
    if not _bit_modes(plant):
        return [f"not {plant.modes[0]}"]
    out = []
    for c in range(len(plant.modes[0])):
        set_modes = [m for m in plant.modes if m[c] == "1"]
        in_set = set(set_modes)
        into = [e for e in plant.edges if e.target in in_set]
        sensor = bool(set_modes) and all(plant.outputs[m].kind == "constant" for m in set_modes)
        actuator = bool(into) and all(all(b == 0 for row in plant.maps[e.map].B for b in row) for e in into)
        name = "plant→controller" if sensor and not actuator else "controller→plant" if actuator and not sensor \
            else f"channel {c + 1}"
        out.append(f"{name} (mode char {c + 1})")
    return out


def losses_of(plant, mode) -> tuple:
    """Per channel, whether mode ``mode`` means a lost packet (the paper's modes are bit strings)."""
    if _bit_modes(plant):
        return tuple(ch == "1" for ch in mode)
    return (mode != plant.modes[0],)


def edge_weights(plant, edges, p: float) -> list:
    """Probabilities of the allowed ``edges`` (see the module docstring)."""
    if _bit_modes(plant):
        ws = []
        for e in edges:
            w = 1.0
            for ch in e.target:
                w *= p if ch == "1" else 1.0 - p
            ws.append(w)
        tot = sum(ws)
        if tot > 0:
            return [w / tot for w in ws]
        # p = 1 and no edge loses on every channel: the edges with the most losses.
        most = max(e.target.count("1") for e in edges)
        ws = [1.0 if e.target.count("1") == most else 0.0 for e in edges]
        return [w / sum(ws) for w in ws]
    nominal = [e.target == plant.modes[0] for e in edges]
    nn, no = sum(nominal), len(edges) - sum(nominal)
    if nn == 0 or no == 0:
        return [1.0 / len(edges)] * len(edges)
    return [(1.0 - p) / nn if nom else p / no for nom in nominal]


# ------------------------------------------------------------------------ the loop
def _output_row(plant):
    """The first row of the first quantized output rule (y_c = C[0]·ξ), or None."""
    for m in plant.modes:
        out = plant.outputs[m]
        if out.kind == "quantized":
            return out.C[0]
    return None


def _fmt_vec(v) -> str:
    """Exact when short, else ≈ 10 significant digits (the exact values are in trace.csv)."""
    from ..model.numbers import approx_text, fmt
    out = []
    for x in v:
        t = fmt(Fraction(x))
        out.append(t if len(t) <= 24 else f"≈{approx_text(x, 10)}")
    return "(" + ", ".join(out) + ")"


def _describe_q(K, qid) -> str:
    cands, b = K.states[qid]
    cs = [f"{d['mode']} ({', '.join(d['point'])})" for d in K.candidates_of(qid)]
    shown = ", ".join(cs[:6]) + (f", … ({len(cs)} in all)" if len(cs) > 6 else "")
    return f"controller state {qid} (Ŝ_C candidates: {shown or 'none'}; observer state {b} with {len(K.observer.beliefs[b])} candidates)"


def monitor(K, qid, mode, xi) -> str | None:
    """None when ``(ξ, mode)`` lies in the certified relation with controller state
    ``qid``; otherwise what fails."""
    cands, b = K.states[qid]
    cg, og = K.c.grid, K.o.grid
    r1, r2 = K.c.radius(K.eps1), K.o.radius(K.eps2)
    ok_c = False
    for i in cands:
        m, k = cg.state_of(K.sc.states[i])
        if m == mode and K.c.within(cg.lattice.point(k), xi, r1):
            ok_c = True
            break
    ok_o = False
    for s in K.observer.beliefs[b]:
        m, k = og.state_of(s)
        if m == mode and K.o.within(xi, og.lattice.point(k), r2):
            ok_o = True
            break
    if ok_c and ok_o:
        return None
    from ..model.numbers import fmt
    why = []
    if not ok_c:
        why.append(f"no Ŝ_C candidate in mode {mode} within ρ(ε1*) = {fmt(r1)}")
    if not ok_o:
        why.append(f"no observer candidate in mode {mode} within ρ(ε2*) = {fmt(r2)}")
    return " and ".join(why)


def _initial_state(K, plant, mode, x0) -> int:
    """The controller's initial state for the plant's initial state x0: the one of its
    first measurement y0 (:meth:`OFController.build`; the controller only sees y0)."""
    y0 = plant_output(plant, mode, x0)
    qid = K.initial_by_y.get(y0)
    if qid is None:
        raise MonitorViolation(f"step 0: the controller has no initial state for the plant's initial state "
                               f"{mode} {_fmt_vec(x0)} (measurement y0 = {_fmt_vec(y0)})")
    return qid


def _draw_initial(rng, s0) -> tuple:
    """ξ0 of the entry ``s0``: its point, or a seeded point of its box on a grid of 10⁶
    steps per axis (exact rationals)."""
    if s0.point is not None:
        return tuple(Fraction(x) for x in s0.point)
    return tuple(lo + (hi - lo) * Fraction(int(rng.integers(0, 10 ** 6 + 1)), 10 ** 6)
                 for lo, hi in zip(s0.box.lo, s0.box.hi))


def _draw_w(rng, amap):
    if amap.E is None or amap.W is None:
        return None
    return tuple(Fraction(float(rng.uniform(float(lo), float(hi)))) if lo != hi else Fraction(lo)
                 for lo, hi in zip(amap.W.lo, amap.W.hi))


def simulate(design, controller, steps: int = 60, seed: int = 0, dropout_rate: float = 0.2) -> Trace:
    """Run the closed loop for ``steps`` steps; raise :class:`MonitorViolation` when the
    plant leaves the certified relation (its ``trace`` ends with the violating step).
    ``controller``: the permissive controller (an OFController) or the deployed one
    (:class:`relcheck.systems.deployed.DeployedRun`: the records then name deployed states,
    and the monitor checks the member the plant is related to)."""
    import numpy as np
    if isinstance(steps, bool) or not isinstance(steps, int) or not 0 <= steps <= MAX_STEPS:
        raise UsageError(f"--steps must be an integer in [0, {MAX_STEPS}] (got {steps!r})")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        raise UsageError(f"--seed must be an integer in [0, 2^64) (got {seed!r})")
    if not 0.0 <= dropout_rate <= 1.0:
        raise UsageError(f"--dropout-rate must lie in [0, 1] (got {dropout_rate})")
    K, plant = controller, design.plant
    rng = np.random.default_rng(seed)
    inits = list(plant.initial)
    s0 = inits[int(rng.integers(len(inits)))] if len(inits) > 1 else inits[0]
    mode, xi = s0.mode, _draw_initial(rng, s0)
    q = _initial_state(K, plant, mode, xi)

    label = getattr(K, "label", lambda q_: q_)     # the deployed state of a DeployedRun's member
    yc_row = _output_row(plant)
    weights = {}                 # per edge set (mode, and u when guarded): the edge probabilities, computed once

    def record(t, **kw):
        cands, b = K.states[q]
        if kw.get("q_from") is not None:
            kw["q_from"] = label(kw["q_from"])
        y_c = sum((c * x for c, x in zip(yc_row, xi)), Fraction(0)) if yc_row is not None else None
        return StepRecord(time=t, mode=mode, xi=xi, y=plant_output(plant, mode, xi), y_c=y_c,
                          q=label(q), n_observer=len(K.observer.beliefs[b]), n_controller=len(cands), **kw)

    trace = Trace(design.title, seed, dropout_rate, channel_labels(plant))

    def fail(t, what):
        exc = MonitorViolation(f"step {t}: {what}; plant state {mode} {_fmt_vec(xi)}; {_describe_q(K, q)}")
        exc.trace = trace
        raise exc

    trace.records.append(record(0, losses=tuple(False for _ in trace.channels)))
    why = monitor(K, q, mode, xi)
    if why:
        fail(0, f"the plant is outside the certified relation: {why}")
    for t in range(1, steps + 1):
        q_from = q
        v = K.choice.get(q)
        if v is None:
            fail(t, "the controller blocks (no input is enabled for every candidate)")
        cands, _ = K.states[q]
        mi = K.matched_inputs(v, cands)
        if mi is None:
            fail(t, f"controller input {v} has no matched plant input")
        _, u, _ = mi
        edges = plant.edges_from(mode, u)
        if not edges:
            fail(t, f"the plant has no edge from mode {mode}")
        key = (mode, tuple(u)) if plant.switched else mode   # a switched plant's edges depend on u
        ws = weights.get(key)
        if ws is None:
            ws = weights[key] = edge_weights(plant, edges, dropout_rate)
        e = edges[int(rng.choice(len(edges), p=ws))]
        amap = plant.maps[e.map]
        xi = amap.apply(xi, u, _draw_w(rng, amap))
        mode = e.target
        y = plant_output(plant, mode, xi)
        nxt = K.trans.get(q, {}).get(y)
        if nxt is None:
            fail(t, f"the controller has no transition on the measurement y = {_fmt_vec(y)} "
                    f"(after input {_fmt_vec(u)} along {e.source}→{e.target} ({e.map}))")
        q = nxt
        trace.records.append(record(t, losses=losses_of(plant, mode), q_from=q_from, input_index=v,
                                    u=tuple(u), edge_map=e.map))
        why = monitor(K, q, mode, xi)
        if why:
            fail(t, f"the plant is outside the certified relation: {why}")
    return trace


# ------------------------------------------------------------------------ command
def target_band(design):
    """(lo, hi) of the specification target when it is a band on the coefficients of the
    first quantized output row; else None."""
    spec = design.controller.specification
    plant = design.plant
    row = next((plant.outputs[m].C[0] for m in plant.modes if plant.outputs[m].kind == "quantized"), None)
    if spec is None or spec.target is None or row is None:
        return None
    cs = spec.target.constraints
    if len(cs) != 1 or tuple(cs[0].a) != tuple(row):
        return None
    return cs[0].lo, cs[0].hi


def write_outputs(trace, design, cert, out) -> list:
    """trace.csv and the figures in ``out`` (the command passes the staging directory of
    :class:`relcheck.io.outdir.OutputDir`; every file is written atomically, never through
    a link); returns the written paths."""
    from pathlib import Path
    from ..io import plots
    from ..io.outdir import atomic_write, pause_point
    out = Path(out)
    paths = [out / "trace.csv"]
    atomic_write(paths[0], trace.to_csv())
    pause_point("trace-written")
    K = cert.controller
    figs = [("dropouts.png", lambda p: plots.plot_dropouts(trace, p)),
            ("response.png", lambda p: plots.plot_response(trace, p, band=target_band(design))),
            ("candidates.png", lambda p: plots.plot_candidates(trace, p)),
            ("belief_sizes.png", lambda p: plots.plot_belief_sizes(K, p))]
    g = K.c.grid
    if g.lattice.n == 2:
        import numpy as np
        mask = np.zeros(g.system.n_states, dtype=bool)
        mask[np.asarray(K.sc.states, dtype=np.int64)] = True
        pts = [(r.mode, r.xi) for r in trace.records]
        figs.append(("sc_states.png", lambda p: plots.plot_grid(
            g, mask, p, f"States of Ŝ_C ({K.sc.n_states}) and the simulated plant", points=pts, label="Ŝ_C states")))
    for name, f in figs:
        f(out / name)
        paths.append(out / name)
    return paths
