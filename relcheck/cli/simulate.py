"""``relcheck simulate``: the certified closed loop with random channel losses."""
from __future__ import annotations

from ..model.errors import UsageError
from ..io.outdir import prepare_out
from ..io.loader import load_design
from ..pipeline.simulate import MonitorViolation, simulate, write_outputs
from ..pipeline import certify as certification


def run(args) -> int:
    design = load_design(args.design)
    steps = getattr(args, "steps", 60)
    if steps < 0:
        raise UsageError(f"--steps must be ≥ 0 (got {steps})")
    p = getattr(args, "dropout_rate", 0.2)
    if not 0.0 <= p <= 1.0:
        raise UsageError(f"--dropout-rate must lie in [0, 1] (got {p})")
    out = prepare_out(getattr(args, "out", None) or "simulation", getattr(args, "force", False))
    cert = certification.certify(design, progress=None, tightest=False)
    if cert.verdict != "certified" or cert.controller is None:
        print(f"relcheck simulate: the design is not certified ({cert.verdict}: {cert.basis}); "
              "run `relcheck certify` for the report; not simulating")
        return 1
    try:
        ctrl = _controller(cert, getattr(args, "permissive", False))
        trace = simulate(design, ctrl, steps=steps, seed=getattr(args, "seed", 0), dropout_rate=p)
    except MonitorViolation as exc:
        if exc.trace is not None and exc.trace.records:
            from ..io.report import atomic_write
            atomic_write(out / "trace.csv", exc.trace.to_csv())
            print(f"relcheck simulate: the runtime monitor fired; the steps before it are in {out}/trace.csv")
        raise
    paths = write_outputs(trace, design, cert, out)
    last = trace.records[-1]
    drops = ", ".join(f"{lab}: {n}" for lab, n in zip(trace.channels, trace.dropouts()))
    print("controller: " + (f"deployed ({ctrl.D.n_states} states; docs/deployment.md)" if ctrl is not cert.controller
                            else f"permissive ({len(ctrl.states)} states)"))
    print(f"simulated {steps} steps (seed {trace.seed}, dropout rate {p}); monitor: the plant stayed in the certified relation")
    print(f"losses: {drops}")
    if last.y_c is not None:
        print(f"final y_c ≈ {float(last.y_c):.6g} (exact value in trace.csv); final state {last.mode} "
              f"({', '.join(f'{float(x):.6g}' for x in last.xi)})")
    print(f"max candidates: observer {max(r.n_observer for r in trace.records)}, "
          f"controller {max(r.n_controller for r in trace.records)}")
    print(f"wrote {out}/: " + ", ".join(p.name for p in paths))
    return 0


def _controller(cert, permissive: bool):
    """The deployed controller (docs/deployment.md), or with --permissive the permissive one."""
    K = cert.controller
    if permissive or getattr(K, "deployed", None) is None:
        return K
    from ..systems.deployed import DeployedRun
    return DeployedRun(K.det, K.deployed)
