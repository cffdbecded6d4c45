"""``relcheck simulate``: the certified closed loop with random channel losses."""
from __future__ import annotations

import sys

from ..model.errors import UsageError
from ..io.outdir import OutputDir, atomic_write, pause_point
from ..io.loader import load_design
from ..pipeline.simulate import MAX_SEED, MAX_STEPS, MonitorViolation, simulate, write_outputs
from ..model.numbers import approx_text
from ..io.safe_text import one_line
from .budget import require, tables_for
from ..pipeline import certify as certification

DEFAULT_OUT = "simulation"


def run(args) -> int:
    """``relcheck simulate``: certify, then run the closed loop with random losses and the
    runtime monitor (:func:`relcheck.pipeline.simulate.simulate`); write the trace and plots."""
    design = load_design(args.design)
    steps, seed = getattr(args, "steps", 60), getattr(args, "seed", 0)
    if isinstance(steps, bool) or not isinstance(steps, int) or not 0 <= steps <= MAX_STEPS:
        raise UsageError(f"--steps must be an integer in [0, {MAX_STEPS}] (got {steps!r})")
    if isinstance(seed, bool) or not isinstance(seed, int) or not 0 <= seed <= MAX_SEED:
        raise UsageError(f"--seed must be an integer in [0, 2^64 − 1] (got {seed!r})")
    p = getattr(args, "dropout_rate", 0.2)
    if not 0.0 <= p <= 1.0:
        raise UsageError(f"--dropout-rate must lie in [0, 1] (got {p})")
    require(design, tables_for("simulate", design), getattr(args, "max_memory", None),
            "Coarsen η of that abstraction (halving η on one axis halves its cells).")
    given = getattr(args, "out", None)
    out = given or DEFAULT_OUT
    if not given:
        print(f"relcheck simulate: no --out given: writing to ./{DEFAULT_OUT}/ (choose another with --out DIR)",
              file=sys.stderr)
    # --out is locked and staged before the work starts (relcheck.io.outdir, docs/output.md)
    with OutputDir(out, force=getattr(args, "force", False), command="simulate", protect=[args.design]) as od:
        cert = certification.certify(design, progress=None, tightest=False)
        if cert.verdict != "certified" or cert.controller is None:
            print(f"relcheck simulate: the design is not certified ({cert.verdict}: {one_line(cert.basis)}); "
                  f"run `relcheck certify` for the report; not simulating ({out} is unchanged)")
            return 1
        try:
            ctrl = _controller(cert, getattr(args, "permissive", False))
            trace = simulate(design, ctrl, steps=steps, seed=seed, dropout_rate=p)
        except MonitorViolation as exc:
            if exc.trace is not None and exc.trace.records:
                atomic_write(od.staging / "trace.csv", exc.trace.to_csv())
                pause_point("trace-written")
                od.commit(status="monitor-violation")
                print(f"relcheck simulate: the runtime monitor fired; the steps before it are in {one_line(out)}/trace.csv")
            raise
        paths = write_outputs(trace, design, cert, od.staging)
        od.commit()
    last = trace.records[-1]
    drops = ", ".join(f"{lab}: {n}" for lab, n in zip(trace.channels, trace.dropouts()))
    print("controller: " + (f"deployed ({ctrl.D.n_states} states; docs/deployment.md)" if ctrl is not cert.controller
                            else f"permissive ({len(ctrl.states)} states)"))
    print(f"simulated {steps} steps (seed {trace.seed}, dropout rate {p}); monitor: the plant stayed in the certified relation")
    print(f"losses: {drops}")
    if last.y_c is not None:
        print(f"final y_c ≈ {approx_text(last.y_c)} (exact value in trace.csv when short); final state {last.mode} "
              f"({', '.join(approx_text(x) for x in last.xi)})")
    print(f"max candidates: observer {max(r.n_observer for r in trace.records)}, "
          f"controller {max(r.n_controller for r in trace.records)}")
    print(f"wrote {one_line(out)}/: " + ", ".join(p.name for p in paths))
    return 0


def _controller(cert, permissive: bool):
    """The deployed controller (docs/deployment.md), or with --permissive the permissive one."""
    K = cert.controller
    if permissive or getattr(K, "deployed", None) is None:
        return K
    from ..systems.deployed import DeployedRun
    return DeployedRun(K.det, K.deployed)
