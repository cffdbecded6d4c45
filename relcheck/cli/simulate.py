"""``relcheck simulate``: the certified closed loop with random channel losses."""
from __future__ import annotations

from ..model.errors import UsageError
from ..io.outdir import prepare_out
from ..io.loader import load_design
from ..pipeline.simulate import MAX_SEED, MAX_STEPS, MonitorViolation, simulate, write_outputs
from ..model.numbers import approx_text
from ..io.safe_text import one_line
from .budget import require, tables_for
from ..pipeline import certify as certification


def run(args) -> int:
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
    out = prepare_out(getattr(args, "out", None) or "simulation", getattr(args, "force", False))
    cert = certification.certify(design, progress=None, tightest=False)
    if cert.verdict != "certified" or cert.controller is None:
        print(f"relcheck simulate: the design is not certified ({cert.verdict}: {one_line(cert.basis)}); "
              "run `relcheck certify` for the report; not simulating")
        return 1
    try:
        trace = simulate(design, cert.controller, steps=steps, seed=seed, dropout_rate=p)
    except MonitorViolation as exc:
        if exc.trace is not None and exc.trace.records:
            from ..io.report import atomic_write
            atomic_write(out / "trace.csv", exc.trace.to_csv())
            print(f"relcheck simulate: the runtime monitor fired; the steps before it are in {one_line(out)}/trace.csv")
        raise
    paths = write_outputs(trace, design, cert, out)
    last = trace.records[-1]
    drops = ", ".join(f"{lab}: {n}" for lab, n in zip(trace.channels, trace.dropouts()))
    print(f"simulated {steps} steps (seed {trace.seed}, dropout rate {p}); monitor: the plant stayed in the certified relation")
    print(f"losses: {drops}")
    if last.y_c is not None:
        print(f"final y_c ≈ {approx_text(last.y_c)} (exact value in trace.csv when short); final state {last.mode} "
              f"({', '.join(approx_text(x) for x in last.xi)})")
    print(f"max candidates: observer {max(r.n_observer for r in trace.records)}, "
          f"controller {max(r.n_controller for r in trace.records)}")
    print(f"wrote {one_line(out)}/: " + ", ".join(p.name for p in paths))
    return 0
