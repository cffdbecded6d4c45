"""What the specification guarantees for the real plant (docs/specifications.md, "Lattice
and plant"; docs/semantics.md §1.14).

Synthesis decides the specification on the abstraction: its regions are met by *lattice
points*.  The certified relation keeps the real state within the ball of radius
ρ_c(ε1*) of the abstract state the controller follows (ε1* the top of the reachable band,
§1.8; the same for state feedback, Thm. 1, and output feedback, Thm. 4).  A region
constraint ``lo ≤ a·x ≤ hi`` met by the lattice point therefore holds for the real state
inflated by

    δ_a = ρ_c(ε1*) · max{a·v : ‖v‖ ≤ 1}       (relcheck.encode.norms.Norm.support).

With ``guarantee = "plant"`` synthesis runs on the regions shrunk by δ_a, so that the
written regions hold for the real plant; with ``"lattice"`` (the paper's reading) they
hold for the lattice points and the report gives the inflated regions.  The obligation
``spec.plant`` states the plant-level promise and decides it:

* holds: every state of Ŝ_C in a region's mask has its whole ρ_c(ε1*)-ball inside the
  written region (an exact finite check over Ŝ_C);
* violated: a real closed-loop run, simulated exactly from a plant initial state, leaves
  a written region (the trajectory is the counterexample, recomputed from the plant);
* unknown: some ball pokes out of a region but no simulated run was seen to leave it.
"""
from __future__ import annotations

import dataclasses
import random
from fractions import Fraction

from ..model.design import LinearConstraint, Region
from ..model.numbers import fmt
from ..systems.observer import band_top, max_d
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result, Timer

OID = "spec.plant"
REF = "the specification's regions on the real plant"


def certified_radius(ctx) -> Fraction:
    """ρ_c(ε1*): the certified distance between the real and the abstract state."""
    rm = ctx.relation("c")
    plant = ctx.design.plant
    finite = plant.inputs.values if plant.inputs.kind == "finite" else None
    dmax = max_d(rm, rm.grid.inputs, finite) if finite is not None else rm.rel.d.offset
    return rm.radius(band_top(rm, dmax))


def margins(ctx, region: Region) -> list[Fraction]:
    """δ_a for every constraint of ``region``."""
    r, norm = certified_radius(ctx), ctx.relation("c").norm
    return [r * norm.support(c.a) for c in region.constraints]


def moved(ctx, region: Region | None, sign: int) -> Region | None:
    """``region`` inflated (sign +1) or shrunk (−1) by the certified bound."""
    if region is None:
        return None
    cons = []
    for c, m in zip(region.constraints, margins(ctx, region)):
        cons.append(LinearConstraint(c.a, None if c.lo is None else c.lo - sign * m,
                                     None if c.hi is None else c.hi + sign * m))
    return Region(tuple(cons), region.modes)


def effective_spec(ctx, spec):
    """The specification synthesis is run on: the written one (``guarantee = "lattice"``),
    or its regions shrunk by the certified bound (``"plant"``)."""
    if spec is None or spec.guarantee != "plant":
        return spec
    return dataclasses.replace(spec, safe=moved(ctx, spec.safe, -1), target=moved(ctx, spec.target, -1))


def plant_regions(ctx, spec) -> dict:
    """report.json's ``extra.plant_guarantee``: per region, the written constraints and what
    is guaranteed for the real plant (the synthesised regions inflated by the bound)."""
    used = effective_spec(ctx, spec)
    out = {"guarantee": spec.guarantee, "radius": str(certified_radius(ctx)), "regions": {}}
    for name in ("safe", "target"):
        written = getattr(spec, name)
        if written is None:
            continue
        real = moved(ctx, getattr(used, name), +1)
        out["regions"][name] = [{"a": [str(x) for x in c.a], "written": [_b(c.lo), _b(c.hi)],
                                 "plant": [_b(r.lo), _b(r.hi)], "lattice": [_b(s.lo), _b(s.hi)]}
                                for c, r, s in zip(written.constraints, real.constraints, getattr(used, name).constraints)]
    return out


def _b(x):
    return None if x is None else str(x)


# ------------------------------------------------------------------ the obligation
def check_plant_guarantee(ctx, cert, closed_loop_run=None, runs: int = 24, steps: int = 200) -> Result:
    """spec.plant (module docstring), over the synthesised Ŝ_C of ``cert``.

    ``closed_loop_run(seed, steps)`` returns one exact run of the output-feedback closed loop
    as ``[(mode, x), ...]`` (or None when the run was cut short); the pipeline passes its
    simulator (relcheck.pipeline.simulate).  Without it, a state-feedback design is run with
    :func:`state_feedback_run`."""
    spec = ctx.design.controller.specification
    run = closed_loop_run or (lambda seed, n: state_feedback_run(ctx, cert, n, seed))
    with Timer() as tm:
        bad = _ball_outside(ctx, cert, spec)
        cex = _leaving_run(ctx.design.plant, spec, run, runs, steps) if bad is not None else None
    if bad is None:
        return _result(HOLDS, tm, "exact, over the states of Ŝ_C", reason=(
            "every state of Ŝ_C lies in the regions with its whole certified ball "
            f"(radius {fmt(certified_radius(ctx))})"))
    if cex is not None:
        return _result(VIOLATED, tm, "an exact simulation of the real closed loop", cex)
    return _result(UNKNOWN, tm, "exact, over the states of Ŝ_C; simulated runs", reason=(
        f"the certified ball (radius {fmt(certified_radius(ctx))}) around Ŝ_C state {bad['state']} "
        f"({bad['mode']} {bad['point']}) leaves the written {bad['region']} region; no simulated run left it"))


def _result(verdict, tm, route, cex=None, reason="") -> Result:
    return Result(OID, REF, "", verdict, tm.seconds, 0, "exact", route, cex, reason)


def _ball_outside(ctx, cert, spec) -> dict | None:
    """The first Ŝ_C state in a region's synthesis mask whose ball pokes out of the
    written region (exact), or None."""
    g = ctx.relation("c").grid
    r, norm = certified_radius(ctx), ctx.relation("c").norm
    used = effective_spec(ctx, spec)
    for name in ("safe", "target"):
        written, mask = getattr(spec, name), getattr(used, name)
        if written is None:
            continue
        for i, sid in enumerate(cert.sc.states):
            mode, k = g.state_of(sid)
            x = g.lattice.point(k)
            if not mask.contains(mode, x):
                continue
            for c in written.constraints:
                v = sum((a * xi for a, xi in zip(c.a, x)), Fraction(0))
                m = r * norm.support(c.a)
                if (c.lo is not None and v - m < c.lo) or (c.hi is not None and v + m > c.hi):
                    return {"state": i, "mode": mode, "point": [str(t) for t in x], "region": name}
    return None


def _leaving_run(plant, spec, run, runs, steps):
    """An exact closed-loop run (``run(seed, steps)``) that leaves a written safe region,
    as a counterexample, or None.  With sampled maps the run follows the enclosures'
    centres; it counts only when it leaves the region by more than the drift bound of the
    true sampled plant (:func:`_drift`), so the counterexample holds for the real plant."""
    regions = [(n, getattr(spec, n)) for n in ("safe",) if getattr(spec, n) is not None]
    if not regions:
        return None
    for seed in range(runs):
        path = run(seed, steps)
        if not path:
            continue
        drift = _drift(plant, path)
        for t, (mode, x) in enumerate(path):
            for name, reg in regions:
                if _outside(reg, mode, x, drift[t]):
                    return Counterexample(
                        {"seed": seed, "step": t, "region": name, "trajectory": [{"mode": m, "x": [str(v) for v in xv]}
                                                                                  for m, xv in path[:t + 1]]},
                        f"a real closed-loop run (exact simulation, seed {seed}) leaves the written {name} region at "
                        f"step {t}: x = ({', '.join(fmt(v) for v in x)}) in mode {mode}", replayed=True)
    return None


def _drift(plant, path) -> list[Fraction]:
    """Exact bounds e_t ≥ ‖x_t − x̃_t‖_∞ between the run's states x̃_t (the centres' map)
    and the true sampled plant's under the same modes, inputs and disturbances:
    e_0 = 0, e_{t+1} = L·e_t + max_i (Σ_j rA_ij (|x̃_t,j| + e_t) + Σ_p rB_ip ū_p + rc_i +
    Σ_q rE_iq w̄_q), with L the largest row sum of |A| + rA over the maps and ū, w̄ the
    largest |u_p|, |w_q| (docs/semantics.md §1.13).  All zero without sampled maps."""
    radii = [(m, m.radius) for m in plant.maps.values() if m.radius is not None]
    if not radii:
        return [Fraction(0)] * len(path)
    L = max(max(sum((abs(a) + (r.A[i][j] if r is not None else 0) for j, a in enumerate(row)), Fraction(0))
                for i, row in enumerate(m.A))
            for m, r in [(m, m.radius) for m in plant.maps.values()])
    ubar = _largest_abs(plant.inputs)
    out = [Fraction(0)]
    for _, x in path[:-1]:
        e = out[-1]
        step = Fraction(0)
        for m, r in radii:
            wbar = [max(abs(lo), abs(hi)) for lo, hi in zip(m.W.lo, m.W.hi)] if m.W is not None else []
            for i in range(len(x)):
                b = sum((r.A[i][j] * (abs(Fraction(xj)) + e) for j, xj in enumerate(x)), Fraction(0))
                b += sum((rb * ub for rb, ub in zip(r.B[i], ubar)), Fraction(0)) + r.c[i]
                if r.E is not None:
                    b += sum((re * wb for re, wb in zip(r.E[i], wbar)), Fraction(0))
                step = max(step, b)
        out.append(L * e + step)
    return out


def _largest_abs(inputs) -> list[Fraction]:
    if inputs.kind == "finite":
        return [max(abs(Fraction(u[p])) for u in inputs.values) for p in range(len(inputs.values[0]))]
    return [max(abs(lo), abs(hi)) for lo, hi in zip(inputs.box.lo, inputs.box.hi)]


def _outside(reg: Region, mode, x, e: Fraction) -> bool:
    """Whether every state within ∞-distance ``e`` of ``x`` (in ``mode``) is outside ``reg``."""
    if reg.modes is not None and mode not in reg.modes:
        return True
    for c in reg.constraints:
        v = sum((Fraction(a) * Fraction(xi) for a, xi in zip(c.a, x)), Fraction(0))
        m = e * sum((abs(Fraction(a)) for a in c.a), Fraction(0))
        if (c.lo is not None and v + m < c.lo) or (c.hi is not None and v - m > c.hi):
            return True
    return False


def state_feedback_run(ctx, cert, steps, seed):
    """The state-feedback closed loop (Thm. 1), exactly: the controller follows the abstract
    state x̂ (initial: the abstract initial state of x0), applies an input Ŝ_C permits and,
    seeing the real successor, moves to the abstract successor in its mode nearest to it."""
    rng = random.Random(seed)
    rm = ctx.relation("c")
    g, plant, sc = rm.grid, ctx.design.plant, cert.sc
    s0 = next((s for s in plant.initial if s.point is not None), None)
    if s0 is None or not sc.initial:
        return []
    x, mode, i = tuple(s0.point), s0.mode, sc.initial[0]
    path = [(mode, x)]
    sysc = sc.system()
    for _ in range(steps):
        allowed = sorted({int(v) for v in sysc.inp[sysc.src == i]})
        if not allowed:
            break
        v = rng.choice(allowed)
        u = tuple(sc.inputs[v])
        edges = plant.edges_from(mode, u)
        e = rng.choice(edges)
        x = plant.maps[e.map].apply(x, u)
        mode = e.target
        nexts = [int(t) for t in sysc.dst[(sysc.src == i) & (sysc.inp == v)]]
        near = [t for t in nexts if g.state_of(sc.states[t])[0] == mode]
        if not near:
            break
        i = min(near, key=lambda t: rm.norm_value([a - b for a, b in zip(g.lattice.point(g.state_of(sc.states[t])[1]), x)]))
        path.append((mode, x))
    return path
