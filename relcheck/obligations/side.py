"""The side assumptions of Thm. 3 (eqs. assum_map, assum_R(epsilon), assum_Rcheck(epsilon)).

The input parts of the grid relations do not depend on ε or on the continuous state,
only on the mode, so the uniform-input conditions reduce to exact finite computations
over modes and inputs; the d̄ condition quantifies over the plant's input set, which is
enumerated when finite and given to Z3 when it is a box.
"""
from __future__ import annotations

from fractions import Fraction

from ..encode.norms import dmap_term
from ..smt import query as smt
from ..model.numbers import fmt
from .context import CheckContext
from .result import HOLDS, UNKNOWN, VIOLATED, Counterexample, Result, Timer


def _pt(v):
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


def d_bar(ctx: CheckContext) -> Result:
    """eq. assum_map: ∀û ∈ Û ∀u ∈ U ∀ǔ ∈ Ǔ: d̄(û, ǔ) ≥ d(û, u) + ď(u, ǔ)."""
    c, o = ctx.relation("c"), ctx.relation("o")
    dbar = ctx.design.controller.dbar
    plant = ctx.design.plant
    queries = 0
    cex = None
    reason = ""
    with Timer() as tm:
        for uh in c.grid.inputs:
            for uc in o.grid.inputs:
                if plant.inputs.kind == "finite":
                    for u in plant.inputs.values:
                        lhs, rhs = dbar(uh, uc), c.d(uh, u) + o.d(u, uc)
                        if lhs < rhs:
                            cex = (uh, u, uc, lhs, rhs)
                            break
                else:
                    queries += 1
                    q = smt.Query("side.d-bar", timeout_ms=ctx.options.timeout_ms)
                    uv = [q.real(f"u{p}") for p in range(plant.m)]
                    box = plant.inputs.box
                    q.add(*[q.And(x >= q.const(lo), x <= q.const(hi)) for x, lo, hi in zip(uv, box.lo, box.hi)])
                    q.add(q.const(dbar(uh, uc)) < dmap_term(c.rel.d, uv, uh) + dmap_term(o.rel.d, uv, uc))
                    r = q.check()
                    if r == smt.SAT:
                        u = tuple(q.values(uv))
                        lhs, rhs = dbar(uh, uc), c.d(uh, u) + o.d(u, uc)
                        if not lhs < rhs:
                            from ..model.errors import InternalError
                            raise InternalError("side.d-bar: model does not replay")
                        cex = (uh, u, uc, lhs, rhs)
                    elif r == smt.UNKNOWN:
                        reason = q.reason
                if cex:
                    break
            if cex:
                break
    ce = None
    if cex:
        uh, u, uc, lhs, rhs = cex
        ce = Counterexample({"abstract_input_c": [str(x) for x in uh], "plant_input": [str(x) for x in u],
                             "abstract_input_o": [str(x) for x in uc], "dbar": str(lhs), "d_plus_dcheck": str(rhs)},
                            f"d̄(û = {_pt(uh)}, ǔ = {_pt(uc)}) = {fmt(lhs)} < d(û, u) + ď(u, ǔ) = {fmt(rhs)} at u = {_pt(u)}",
                            replayed=True)
    verdict = VIOLATED if ce else (UNKNOWN if reason else HOLDS)
    route = "exact enumeration" if plant.inputs.kind == "finite" else "SMT over the plant's input box"
    return Result("side.d-bar", "eq. assum_map", "", verdict, tm.seconds, queries, "exact", route, ce, reason)


def uniform_input_r(ctx: CheckContext) -> Result:
    """eq. assum_R(epsilon): ∀ε ≥ κ ∀û ∈ Û ∃u ∈ U ∀(x̂, x) ∈ R_X(ε): û ∈ Û(x̂) ⇒ (x̂, x, û, u) ∈ R(ε).

    The matched inputs depend on the mode only; so the condition holds iff for every û
    the sets M_m(û) of the modes m where û is enabled somewhere have a common element."""
    rm = ctx.relation("c")
    grid = rm.grid
    plant = rm.plant
    with Timer() as tm:
        en = grid.system.enabled_matrix().reshape(len(plant.modes), grid.ncells, len(grid.inputs)).any(axis=1)
        cex = None
        for j, uh in enumerate(grid.inputs):
            common, seen = None, []
            for mi, mode in enumerate(plant.modes):
                if not en[mi, j]:
                    continue
                cands = rm.candidates(mode, uh, plant.inputs.values if plant.inputs.kind == "finite" else None)
                if plant.inputs.kind == "box" and rm.rel.matching.kind == "identity":
                    cands = [tuple(uh)] if plant.inputs.box.contains(uh) else []
                cs = set(map(tuple, cands))
                seen.append((mode, sorted(cs)))
                common = cs if common is None else common & cs
                if not common:
                    cex = (uh, seen)
                    break
            if cex:
                break
    ce = None
    if cex:
        uh, seen = cex
        ce = Counterexample({"abstract_input": [str(x) for x in uh],
                             "matched_by_mode": {m: [[str(x) for x in u] for u in cs] for m, cs in seen}},
                            f"no single plant input serves û = {_pt(uh)} in every mode where it is enabled: "
                            + "; ".join(f"mode {m}: {{{', '.join(_pt(u) for u in cs)}}}" for m, cs in seen), replayed=True)
    return Result("side.uniform-input-r", "eq. assum_R(epsilon)", "", VIOLATED if ce else HOLDS, tm.seconds, 0,
                  "exact", "finite: input matching per mode", ce)


def uniform_input_rcheck(ctx: CheckContext) -> Result:
    """eq. assum_Rcheck(epsilon): ∀ε ≥ κ' ∀u ∈ U ∃ǔ ∈ Ǔ ∀(x, x̌) ∈ Ř_X(ε): u ∈ U(x) ⇒ (x, x̌, u, ǔ) ∈ Ř(ε).

    Every mode has related pairs and the plant enables every input, so the condition
    holds iff for every u the matched sets of all modes have a common element."""
    rm = ctx.relation("o")
    grid, plant = rm.grid, rm.plant
    cex = None
    with Timer() as tm:
        if plant.inputs.kind == "finite":
            for u in plant.inputs.values:
                common, seen = None, []
                for mode in plant.modes:
                    cs = set(map(tuple, rm.candidates(mode, u, grid.inputs)))
                    seen.append((mode, sorted(cs)))
                    common = cs if common is None else common & cs
                if not common:
                    cex = (u, seen)
                    break
        else:
            kind = rm.rel.matching.kind
            if kind == "identity":
                u = _off_grid_input(plant.inputs.box, grid.inputs)
                if u is not None:
                    cex = (u, [(m, []) for m in plant.modes])
            elif kind != "nearest":
                return Result("side.uniform-input-rcheck", "eq. assum_Rcheck(epsilon)", "", UNKNOWN, tm.seconds, 0,
                              "exact", "", reason="pairs matching over a box input set is not supported")
    ce = None
    if cex:
        u, seen = cex
        ce = Counterexample({"plant_input": [str(x) for x in u],
                             "matched_by_mode": {m: [[str(x) for x in v] for v in cs] for m, cs in seen}},
                            f"no single o-input serves u = {_pt(u)} in every mode: "
                            + "; ".join(f"mode {m}: {{{', '.join(_pt(v) for v in cs)}}}" for m, cs in seen), replayed=True)
    route = "finite: input matching per mode" if plant.inputs.kind == "finite" else \
        "the nearest-input matching is mode independent and total on the box"
    return Result("side.uniform-input-rcheck", "eq. assum_Rcheck(epsilon)", "", VIOLATED if ce else HOLDS,
                  tm.seconds, 0, "exact", route, ce)


def _off_grid_input(box, inputs):
    """A point of the input box that is not an abstract input (exact), or None."""
    pts = set(map(tuple, inputs))
    cand = tuple((lo + hi) / 2 for lo, hi in zip(box.lo, box.hi))
    for t in range(64):
        if cand not in pts:
            return cand
        cand = tuple(lo + (c - lo) / 3 for c, lo in zip(cand, box.lo))
    return None
