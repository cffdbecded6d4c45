"""The explicit engine's step checks: Def. 3, cond. 2 (:func:`explicit_acasr_step`) and
Def. 2, cond. 2 (:func:`explicit_acsr_step`), with the same semantics and arguments as the
symbolic engine's :func:`..def3.acasr_step` / :func:`..def2.acsr_step`.

The groups are visited in the symbolic engine's order: per mode and abstract input û
(Def. 3), per mode and plant input u (Def. 2).  Every violation is replayed by
:func:`..replay.replay_acasr_step` / :func:`..replay.replay_acsr_step`; a closed-form or
rational witness that does not replay is an :class:`~relcheck.model.errors.InternalError`.

Norms: weighted ∞-, 1- and 2-norms, and polyhedral ∞-norms (max_i |t_i·v|).  Enclosed
(sampled) maps are decided for the ∞-type norms, under the enclosure's linear relaxation
that the symbolic engine uses (:mod:`.closed_poly`); a witness of the relaxation alone is
undecided, never a verdict.

Not supported (verdict unknown with the reason): plant input boxes for Def. 2, nearest
matching against a plant input box for Def. 3, enclosed maps with the 1- and 2-norms.
"""
from __future__ import annotations

import numpy as np

from ..context import CheckContext
from ..replay import replay_acasr_step, replay_acsr_step
from ..result import HOLDS, UNKNOWN, VIOLATED, Result, Timer
from .engine import Engine
from .errors import ExplicitUnsupported
from .records import Cand
from .tables import succ_table

ROUTE_INF = "explicit per-cell, exact integer arithmetic"
ROUTE_ONE = ROUTE_INF + " (1-norm: exact vertex enumeration per distinct residual)"
ROUTE_LRA = ROUTE_INF + " + real-only SMT (LRA) per distinct residual signature"
ROUTE_NRA = "explicit lattice enumeration + exact nonlinear real arithmetic per distinct residual"
ROUTE_POLY = ROUTE_INF + " (∞-type norm: one comparison per norm row; enclosed maps under the linear relaxation)"


def clamp_ws(plant, mode, ws, u_of):
    """The disturbances of a witness clamped to their boxes (a model moved to nearby
    rationals may leave W by a rounding step); ``u_of(ci)``: candidate ci's plant input
    (which selects the edges of a switched plant)."""
    out = {}
    for (ci, ei), w in ws.items():
        amap = plant.maps[plant.edges_from(mode, u_of(ci))[ei].map]
        if amap.E is None or not w:
            out[(ci, ei)] = list(w)
        else:
            out[(ci, ei)] = [min(max(x, lo), hi) for x, lo, hi in zip(w, amap.W.lo, amap.W.hi)]
    return out


def unsupported(eng: Engine) -> str | None:
    """Why the explicit engine cannot decide this relation (None when it can): enclosed
    (sampled) maps are decided for ∞-type norms only (weighted or polyhedral,
    :mod:`.closed_poly`); with the 1- and 2-norms their term d is the symbolic engine's."""
    enclosed = sorted(name for name, amap in eng.plant.maps.items() if amap.radius is not None)
    if enclosed and eng.norm != "inf":
        return (f"the explicit engine decides enclosed (sampled) maps ({', '.join(enclosed)}) for ∞-type norms only; "
                f"with the {eng.norm}-norm the symbolic engine decides them")
    return None


def _unsupported(eng: Engine, oid, ref, why) -> Result:
    return Result(oid, ref, "", UNKNOWN, 0.0, 0, "explicit", "", None, why)


def _route(eng: Engine) -> str:
    if eng.norm == "2":
        return ROUTE_NRA
    if eng.queries:
        return ROUTE_LRA
    if eng.generic:
        return ROUTE_POLY
    return ROUTE_ONE if eng.norm == "1" else ROUTE_INF


def _result(eng: Engine, oid, ref, cex, seconds, groups) -> Result:
    verdict = VIOLATED if cex else (UNKNOWN if eng.unknown else HOLDS)
    return Result(oid, ref, "", verdict, seconds, eng.queries, "explicit", _route(eng), cex,
                  "; ".join(eng.unknown[:3]),
                  details={"cells": eng.grid.ncells, "groups": groups,
                           "distinct_signatures": len(eng.single_cache) + len(eng.joint_cache),
                           "epsilon_range": [str(eng.lo), None if eng.hi is None else str(eng.hi)]},
                  smt2=eng.smt2)


# =================================================================== Def. 3 step
def acasr_groups(eng: Engine):
    """(mode index, abstract input index, cells, candidates) of Def. 3, in the symbolic
    engine's order; ``None`` candidates when the shape is unsupported."""
    rm, grid, plant, rel = eng.rm, eng.grid, eng.plant, eng.rel
    plant_inputs = eng.ctx.plant_inputs()
    for mi, mode in enumerate(plant.modes):
        for j, uhat in enumerate(grid.inputs):
            if plant_inputs is None:
                if rel.matching.kind == "identity":
                    cu = [tuple(uhat)] if plant.inputs.box.contains(uhat) else []
                elif rel.matching.kind == "pairs":
                    cu = rm.candidates(mode, uhat, None)
                else:
                    yield mi, j, None, None
                    continue
            else:
                cu = rm.candidates(mode, uhat, plant_inputs)
            succ = succ_table(grid, mi, j)
            cands = [Cand(ui, j, tuple(u), rel.lam * rm.d(uhat, u), succ, None) for ui, u in enumerate(cu)]
            yield mi, j, succ.enabled, cands


def explicit_acasr_step(ctx: CheckContext, role: str = "c", *, kappa=None, eps_max=None,
                        oid: str = "c.acasr.step", pairs=None, modes=None, executor=None) -> Result:
    """Def. 3, cond. 2 for R(ε) from Ŝ to S, decided per cell (see the package docstring);
    the same semantics and arguments as :func:`..def3.acasr_step`.

    ``pairs`` restricts the condition to some (state, input) pairs of Ŝ: a dict
    ``{(mode index, input index): bool mask over the cells}`` (absent keys: no cell).  This
    is Thm. 1's condition on the composed system S_C (:mod:`..thm1`).  ``modes``: only
    these mode indices (one shard).  ``executor``: on one whose tasks leave this process
    (Dask), the modes are decided as shards there (:mod:`.shards`)."""
    if pairs is None and modes is None:
        from .shards import sharded_step
        got = sharded_step(ctx, "acASR", executor, role=role, kappa=kappa, eps_max=eps_max, oid=oid)
        if got is not None:
            return got
    eng = Engine(ctx, role, kappa, eps_max, oid)
    why = unsupported(eng)
    if why:
        return _unsupported(eng, oid, "Def. 3, cond. 2", why)
    cex = None
    groups = 0
    with Timer() as tm:
        for mi, j, cells, cands in acasr_groups(eng):
            mode = eng.plant.modes[mi]
            if modes is not None and mi not in modes:
                continue
            if pairs is not None:
                if (mi, j) not in pairs:
                    continue
                if cells is not None:
                    cells = cells & pairs[(mi, j)]
                    if not cells.any():
                        continue
            if cands is None:
                eng.unknown.append(f"{mode}:u{j}: nearest matching against a plant input box is not supported "
                                   "by the explicit engine")
                continue
            groups += 1
            try:
                v = eng.check_group(mi, cells, cands)
            except ExplicitUnsupported as exc:
                eng.unknown.append(f"{mode}:u{j}: {exc}")
                continue
            if v is None:
                continue
            cu = [c.u for c in cands]

            def clamp(ws, _mode=mode, _cu=cu):
                return clamp_ws(eng.plant, _mode, ws, _cu.__getitem__)

            def replay(k, xi, eps, ws, ds, _mode=mode, _j=j, _cu=cu, _clamp=clamp):
                return replay_acasr_step(eng.rm, _mode, _j, list(k), list(xi), eps, _clamp(ws), _cu, eng.kappa, ds)
            cex = eng.witness(v, replay, clamp)
            if cex is not None:
                break
    return _result(eng, oid, "Def. 3, cond. 2", cex, tm.seconds, groups)


# =================================================================== Def. 2 step
def explicit_acsr_step(ctx: CheckContext, role: str = "o", *, kappa=None, eps_max=None,
                       oid: str = "o.acsr.step", modes=None, executor=None) -> Result:
    """Def. 2, cond. 2 for Ř(ε) from S to Š, decided per cell (see the package docstring);
    the same semantics and arguments as :func:`..def2.acsr_step`; ``modes`` and
    ``executor`` as for :func:`explicit_acasr_step`."""
    if modes is None:
        from .shards import sharded_step
        got = sharded_step(ctx, "acSR", executor, role=role, kappa=kappa, eps_max=eps_max, oid=oid)
        if got is not None:
            return got
    eng = Engine(ctx, role, kappa, eps_max, oid)
    why = unsupported(eng)
    if why:
        return _unsupported(eng, oid, "Def. 2, cond. 2", why)
    cex = None
    groups = 0
    with Timer() as tm:
        for mi, ui, cells, cands, u in acsr_groups(eng):
            if modes is not None and mi not in modes:
                continue
            mode = eng.plant.modes[mi]
            if cands is None:
                eng.unknown.append("a plant input box is not supported by the explicit engine (Def. 2)")
                break
            groups += 1
            try:
                v = eng.check_group(mi, cells, cands)
            except ExplicitUnsupported as exc:
                eng.unknown.append(f"{mode}:u{ui}: {exc}")
                continue
            if v is None:
                continue

            def clamp(ws, _mode=mode, _u=u):
                return clamp_ws(eng.plant, _mode, ws, lambda _ci: _u)

            def replay(k, xi, eps, ws, ds, _mode=mode, _u=u, _clamp=clamp):
                return replay_acsr_step(eng.rm, _mode, _u, list(k), list(xi), eps, _clamp(ws), eng.kappa, ds)
            cex = eng.witness(v, replay, clamp)
            if cex is not None:
                break
    return _result(eng, oid, "Def. 2, cond. 2", cex, tm.seconds, groups)


def acsr_groups(eng: Engine):
    """(mode index, plant input index, cells, candidates, u) of Def. 2, in the symbolic
    engine's order; one ``None`` group when the plant input set is a box."""
    rm, grid, plant, rel = eng.rm, eng.grid, eng.plant, eng.rel
    plant_inputs = eng.ctx.plant_inputs()
    N = grid.ncells
    if plant_inputs is None:
        yield 0, None, None, None, None
        return
    tables: dict = {}
    for mi, mode in enumerate(plant.modes):
        for ui, u in enumerate(plant_inputs):
            cands = []
            for ci, uc in enumerate(rm.candidates(mode, u, grid.inputs)):
                j = grid.inputs.index(tuple(uc))
                if (mi, j) not in tables:
                    tables[(mi, j)] = succ_table(grid, mi, j)
                succ = tables[(mi, j)]
                cands.append(Cand(ci, j, tuple(u), rel.lam * rm.d(u, uc), succ, ~succ.enabled))
            yield mi, ui, np.ones(N, dtype=bool), cands, tuple(u)
