"""The output condition of Sec. 3 on the o-relation (docs/semantics.md §1.6):

    ∀ε ≥ κ' ∀x1, x2 ∈ X ∀x̌ ∈ X̌: (x1, x̌) ∈ Ř_X(ε) ∧ (x2, x̌) ∈ Ř_X(ε) ⇒ H(x1) = H(x2).

Negated per (mode, output row): two plant states near one cell whose quantized outputs
differ (integer levels y1 < y2).  Asked first at ε = κ' (the tightest witness), then for
ε ≥ κ'.
"""
from __future__ import annotations

from ..encode.lattice import sym_cell
from ..encode.output import levels
from .context import CheckContext
from .replay import replay_output_consistency
from .result import Result, Timer
from .strategy import Family, Piece, Run, decide


def _family(rm, mode, row, fixed: bool) -> Family:
    plant = rm.plant
    out = plant.outputs[mode]
    one_row = type(out)(out.kind, C=(out.C[row],), step=out.step, ties=out.ties)

    def open_(q):
        cell = sym_cell(q, rm.grid, "c")
        x1 = [q.real(f"xa{i}") for i in range(plant.n)]
        x2 = [q.real(f"xb{i}") for i in range(plant.n)]
        eps = q.real("eps")
        q.add(eps == rm.rel.kappa if fixed else eps >= rm.rel.kappa)
        rho = eps * rm.rel.scale + rm.rel.offset
        q.add(rm.norm.smt_within(x1, cell.point, rho), rm.norm.smt_within(x2, cell.point, rho))
        (y1,), c1 = levels(q, one_row, x1, "a")
        (y2,), c2 = levels(q, one_row, x2, "b")
        q.add(*c1, *c2)

        def replay(q):
            return replay_output_consistency(rm, mode, [int(v) for v in q.values(cell.k)], q.values(x1),
                                             q.values(x2), q.value(eps))
        return [Piece("all", lambda q: y1 < y2, replay)]
    return Family(f"{mode}:y{row}:{'eps=kappa' if fixed else 'eps>=kappa'}", f"mode {mode}, output row {row}", open_)


def output_consistency(ctx: CheckContext, role: str = "o", oid: str = "o.output-consistency") -> Result:
    """Sec. 3, the output condition (module docstring)."""
    rm = ctx.relation(role)
    plant = rm.plant
    run = Run(oid, ctx.options.timeout_ms, ctx.options.keep_smt2)
    families = [_family(rm, mode, row, fixed) for fixed in (True, False) for mode in plant.modes
                if plant.outputs[mode].kind == "quantized" for row in range(len(plant.outputs[mode].C))]
    with Timer() as tm:
        cex = decide(run, families, short_first=False)
    return run.result(oid, "Sec. 3, output condition", cex, tm.seconds, route="SMT per (mode, output row)")
