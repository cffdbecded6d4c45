"""Exact replay of counterexamples, outside the solver.

Each function re-derives the violation from the design with :class:`fractions.Fraction`
arithmetic and the *built* finite abstraction (its transition table, not the SMT
encoding of rounding), and returns a :class:`Counterexample` only if the violation is
real; ``None`` means the model does not replay (an internal error for the caller).
"""
from __future__ import annotations

from fractions import Fraction

from ..systems.outputs import plant_output  # noqa: F401 (re-exported for the obligations)
from ..model.numbers import fmt
from ..systems.relations import RelationModel
from .result import Counterexample


def _s(v):
    return [str(Fraction(x)) for x in v]


def _pt(v):
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


def _succ_in_mode(grid, sid, j, mode):
    # exact, one cell (Fraction arithmetic; independent of the vectorised builder and of
    # the SMT encoding)
    return [grid.state_of(x)[1] for x in grid.cell_successors(sid, j) if grid.state_of(x)[0] == mode]


def _in_U(plant, u) -> bool:
    """u ∈ U: a value of the finite input set, or a point of the input box."""
    u = tuple(Fraction(x) for x in u)
    if plant.inputs.kind == "box":
        return len(u) == plant.m and plant.inputs.box.contains(u)
    return u in plant.inputs.values


def _disturbances(amap, given):
    """The disturbances w ∈ W to replay an edge with: ``[None]`` for a map without E (w
    plays no part); otherwise the given ones that lie in W (exactly, with the right
    dimension).  Never w = 0 unless 0 was given and lies in W: an edge with a disturbance
    and no valid w is not replayed at all."""
    if amap.E is None:
        return [None]
    p = len(amap.E[0])
    out = []
    for w in given:
        if w is None or len(w) != p:
            continue
        w = tuple(Fraction(x) for x in w)
        if amap.W.contains(w) and w not in out:
            out.append(w)
    return out


def _matched_plant_inputs(rm, mode, uhat):
    """The plant inputs matched to û (Def. 3), rebuilt from the design: the identity over
    an input box is u = û when û ∈ U."""
    plant, rel = rm.plant, rm.rel
    if plant.inputs.kind == "box" and rel.matching.kind == "identity":
        return [tuple(uhat)] if plant.inputs.box.contains(uhat) else []
    return [tuple(Fraction(x) for x in u)
            for u in rm.candidates(mode, uhat, None if plant.inputs.kind == "box" else plant.inputs.values)]


def _far_branch(rm, grid, sid, j, e, xi, u, w, bound, plant_first, d=None):
    """The branch of edge ``e`` with disturbance ``w`` (and, for an enclosed map, the
    enclosure term ``d``, which must lie within the map's radius bound at (ξ, u, w)) when
    every abstract successor in the target mode is farther than ρ(bound) from the plant
    successor, else None."""
    lat = grid.lattice
    amap = rm.plant.maps[e.map]
    if d is not None and amap.radius is not None:      # a model of the linear relaxation: the exact bound
        b = amap.radius.bound(xi, u, w)
        d = [max(-bi, min(bi, Fraction(x))) for x, bi in zip(d, b)]
    if not e.enabled(u) or not amap.admits(xi, u, w, d):
        return None
    xp = amap.apply(xi, u, w, d)
    succ = _succ_in_mode(grid, sid, j, e.target)
    pair = (lambda kk: (xp, lat.point(kk))) if plant_first else (lambda kk: (lat.point(kk), xp))
    if any(rm.within(*pair(kk), rm.radius(bound)) for kk in succ):
        return None
    return {"edge": f"{e.source}→{e.target} ({e.map})", "plant_successor": _s(xp), "w": _s(w) if w else None,
            **({"d": _s(d)} if d is not None and any(d) else {}),
            "abstract_successors": [{"index": list(kk), "point": _s(lat.point(kk)),
                                     "distance": rm.distance_text(*pair(kk))} for kk in succ],
            "bound": str(bound), "radius": str(rm.radius(bound))}


def replay_acasr_step(rm: RelationModel, mode, j, k, xi, eps, ws, cands, kappa, ds=None):
    """Def. 3, cond. 2: rebuild the counterexample at cell ``k``, plant state ``xi`` and
    ``eps`` from the plant's own data.  ``cands`` must be the plant inputs matched to û
    (each in U); ``ws[(candidate, edge)]`` the disturbance used along that edge (it must
    lie in W) and ``ds`` the enclosure terms of enclosed maps (edges are those the
    candidate's input enables).  Every matched input needs an edge whose plant successor is farther than
    ρ(κ + βε + λd) from every abstract successor in the target mode.  None when it does
    not replay."""
    grid, plant, rel = rm.grid, rm.plant, rm.rel
    lat = grid.lattice
    if not lat.contains_k(k) or eps < kappa:
        return None
    xhat = lat.point(k)
    if not rm.within(xhat, xi, rm.radius(eps)):
        return None
    sid = grid.state_id(mode, k)
    if j not in grid.cell_enabled(sid):
        return None
    uhat = grid.inputs[j]
    cands = [tuple(Fraction(x) for x in u) for u in cands]
    if not all(_in_U(plant, u) for u in cands) or sorted(cands) != sorted(_matched_plant_inputs(rm, mode, uhat)):
        return None
    branches = []
    for ui, u in enumerate(cands):
        bound = kappa + rel.beta * eps + rel.lam * rm.d(uhat, u)
        found = None
        for ei, e in enumerate(plant.edges_from(mode, u)):
            if (ui, ei) not in ws:
                continue
            for w in _disturbances(plant.maps[e.map], [ws[(ui, ei)]]):
                found = _far_branch(rm, grid, sid, j, e, xi, u, w, bound, False, (ds or {}).get((ui, ei)))
                if found:
                    found = {"plant_input": _s(u), **found}
                    break
            if found:
                break
        if found is None:
            return None
        branches.append(found)
    b = branches[0] if branches else {}
    summary = (f"cell {_pt(xhat)} (index {list(k)}) in mode {mode}, input û = {_pt(uhat)}, plant state ξ = {_pt(xi)}"
               f" at ε = {fmt(eps)}: " + (
                   f"along {b['edge']} the plant reaches {_pt(b['plant_successor'])}" + _w_text(b) +
                   ", but no abstract successor lies "
                   f"within ρ(κ + βε + λd) = {fmt(Fraction(b['radius']))} (" + (
                       "distances: " + ", ".join(s["distance"] for s in b["abstract_successors"])
                       if b["abstract_successors"] else "no abstract successor in that mode: removed by the drop semantics"
                   ) + ")" if b else
                   "no plant input is matched to û"))
    return Counterexample({"mode": mode, "cell": {"index": list(k), "point": _s(xhat)}, "abstract_input": _s(uhat),
                           "plant_state": _s(xi), "epsilon": str(eps), "branches": branches}, summary, replayed=True)


_ACSR_KEYS = ("edge", "plant_successor", "w", "d", "bound", "radius", "abstract_successors")


def _w_text(b) -> str:
    return f" with w = {_pt([Fraction(x) for x in b['w']])}" if b.get("w") else ""


def replay_acsr_step(rm: RelationModel, mode, u, k, xi, eps, ws, kappa, ds=None):
    """Def. 2, cond. 2: rebuild the counterexample at cell ``k``, plant state ``xi``, plant
    input ``u`` (in U) and ``eps`` from the plant's own data.  Every abstract input matched
    to u (rebuilt from the relation) must be disabled at the cell or have an edge whose
    plant successor, under a disturbance of ``ws`` for that edge that lies in W, is
    farther than ρ(κ' + β'ε + λ'ď) from every abstract successor in the target mode.
    None when it does not replay."""
    grid, plant, rel = rm.grid, rm.plant, rm.rel
    lat = grid.lattice
    if not lat.contains_k(k) or eps < kappa:
        return None
    if not _in_U(plant, u):
        return None
    xc = lat.point(k)
    if not rm.within(xi, xc, rm.radius(eps)):
        return None
    sid = grid.state_id(mode, k)
    cands = rm.candidates(mode, u, grid.inputs)
    branches = []
    for uc in cands:
        j = grid.inputs.index(tuple(uc))
        if j not in grid.cell_enabled(sid):
            branches.append({"abstract_input": _s(uc), "reason": "disabled at the cell"})
            continue
        bound = kappa + rel.beta * eps + rel.lam * rm.d(u, uc)
        found = None
        for ei, e in enumerate(plant.edges_from(mode, u)):
            d_opts = [ds[key] for key in (ds or {}) if key[1] == ei] or [None]
            for w in _disturbances(plant.maps[e.map], [ws[key] for key in ws if key[1] == ei]):
                found = next((b for d in d_opts for b in [_far_branch(rm, grid, sid, j, e, xi, u, w, bound, True, d)] if b),
                             None)
                if found:     # the key order of the report (abstract successors last)
                    found = {"abstract_input": _s(uc), **{key: found[key] for key in _ACSR_KEYS if key in found}}
                    break
            if found:
                break
        if found is None:
            return None
        branches.append(found)
    b = branches[0] if branches else None
    if b is None:
        what = "no abstract input is matched to u"
    elif "reason" in b:
        what = f"the matched abstract input {b['abstract_input']} is disabled at the cell"
    else:
        what = (f"along {b['edge']} the plant reaches {_pt(b['plant_successor'])}" + _w_text(b) +
                ", but no abstract successor lies within "
                f"ρ(κ' + β'ε + λ'ď) = {fmt(Fraction(b['radius']))} (" + (
                    "distances: " + ", ".join(s["distance"] for s in b["abstract_successors"])
                    if b["abstract_successors"] else "no abstract successor in that mode") + ")")
    summary = f"plant state ξ = {_pt(xi)} in mode {mode} with input u = {_pt(u)}, related at ε = {fmt(eps)} to cell {_pt(xc)}: {what}"
    return Counterexample({"mode": mode, "cell": {"index": list(k), "point": _s(xc)}, "plant_input": _s(u),
                           "plant_state": _s(xi), "epsilon": str(eps), "branches": branches}, summary, replayed=True)


def _dist_to_initial(rm, s, pt):
    """Exact nearest point of a plant initial entry to ``pt`` (clamping is exact for the
    weighted ∞, 1 and 2 norms on a box)."""
    if s.point is not None:
        return s.point
    return tuple(min(max(Fraction(c), lo), hi) for c, lo, hi in zip(pt, s.box.lo, s.box.hi))


def replay_init_acasr(rm: RelationModel, mode, pt, kappa):
    """Replay a c.acasr.init model (Def. 3, cond. 1): the abstract initial state ``pt`` of
    ``mode`` has no plant initial state within ρ(κ).  None when it does (not a counterexample)."""
    for s in rm.plant.initial:
        if s.mode == mode and rm.within(pt, _dist_to_initial(rm, s, pt), rm.radius(kappa)):
            return None
    return Counterexample({"mode": mode, "abstract_initial": _s(pt), "kappa": str(kappa)},
                          f"abstract initial state {_pt(pt)} in mode {mode} has no plant initial state within "
                          f"ρ(κ) = {fmt(rm.radius(kappa))}", replayed=True)


def replay_init_acsr(rm: RelationModel, mode, x0, kappa):
    """Replay an o.acsr.init model (Def. 2, cond. 1): the plant initial state ``x0`` has no
    abstract initial state within ρ(κ).  None when it does or ``x0`` is not initial."""
    ok_entry = any(s.mode == mode and (s.point == tuple(x0) if s.point is not None else s.box.contains(x0))
                   for s in rm.plant.initial)
    if not ok_entry:
        return None
    for m, pt in rm.grid.spec.initial:
        if m == mode and rm.within(x0, pt, rm.radius(kappa)):
            return None
    return Counterexample({"mode": mode, "plant_initial": _s(x0), "kappa": str(kappa)},
                          f"plant initial state {_pt(x0)} in mode {mode} has no abstract initial state within "
                          f"ρ(κ) = {fmt(rm.radius(kappa))}", replayed=True)


def replay_monotone(rm: RelationModel, k, xi, e1, e2):
    """Replay a monotonicity model: (cell, ξ) ∈ R(e1) but ∉ R(e2) with κ ≤ e1 ≤ e2.
    None when that is not so."""
    if not (rm.rel.kappa <= e1 <= e2):
        return None
    pt = rm.grid.lattice.point(k)
    if rm.within(pt, xi, rm.radius(e1)) and not rm.within(pt, xi, rm.radius(e2)):
        return Counterexample({"cell": {"index": list(k), "point": _s(pt)}, "plant_state": _s(xi),
                               "epsilon": str(e1), "epsilon_prime": str(e2)},
                              f"(cell {_pt(pt)}, ξ = {_pt(xi)}) is in R({fmt(e1)}) but not in R({fmt(e2)})", replayed=True)
    return None


def replay_output_consistency(rm: RelationModel, mode, k, x1, x2, eps):
    """Replay an output-condition model (Sec. 3): x1 and x2 both within ρ(ε) of the cell,
    with H(x1) ≠ H(x2).  None when that is not so."""
    pt = rm.grid.lattice.point(k)
    rho = rm.radius(eps)
    if eps < rm.rel.kappa or not rm.within(x1, pt, rho) or not rm.within(x2, pt, rho):
        return None
    h1, h2 = plant_output(rm.plant, mode, x1), plant_output(rm.plant, mode, x2)
    if h1 == h2:
        return None
    return Counterexample({"mode": mode, "cell": {"index": list(k), "point": _s(pt)}, "epsilon": str(eps),
                           "x1": _s(x1), "x2": _s(x2), "H_x1": _s(h1), "H_x2": _s(h2)},
                          f"cell {_pt(pt)} in mode {mode}: ξ1 = {_pt(x1)} and ξ2 = {_pt(x2)} are both within "
                          f"{fmt(rho)} of it but H(ξ1) = {_pt(h1)} ≠ H(ξ2) = {_pt(h2)}", replayed=True)
