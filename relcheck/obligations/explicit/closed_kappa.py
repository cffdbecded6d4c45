"""The pieces of the tightest κ: closed forms of one successor (∞- and 1-norm), the
signatures left to the exact optimisation (:mod:`.sup_kappa`), and the cases in which no
κ works.

Write ρ(x) = scale·x + offset (scale > 0), ε0 = −offset/scale (ρ(ε) ≥ 0 iff ε ≥ ε0), and
for one (cell, edge, successor) piece let h(ε) = sup_{δ, w} ‖W(r − Aδ − Ew)‖ − scale·(λd + βε)
− offset, the sup over ‖Wδ‖ ≤ ρ(ε) and w ∈ W.  h is convex in ε (a sup of norms of affine
functions of ρ(ε)); when no map of the mode expands (‖W A W⁻¹‖ ≤ β, else no κ works) its
slopes are ≤ 0, so sup_{ε ≥ max(κ, ε0)} h(ε) = h(max(κ, ε0)) and

    the piece fails at κ  ⟺  F(κ) = h(max(κ, ε0)) − scale·κ > 0,

with F strictly decreasing: the piece's threshold κ_p is the root of F, the piece holds at
κ_p itself, and κ* = max(0, max_p κ_p).

- ∞-norm: h is affine in ε per coordinate i (:mod:`.closed_inf`), and per (mode, input,
  edge, coordinate) only the cell maximising |r_i − m_i| matters (the formula is in
  :func:`.tightest.explicit_tightest_kappa`).  A polyhedral norm or an enclosed map: the
  same per row t_i of the norm, with |t_i·r − m_i| + H_i + A'_i ρ(ε) (:mod:`.closed_poly`;
  the enclosure under the engines' relaxation, so κ* is the smallest κ that the relaxed
  condition admits: an upper bound of the exact one, by at most the relaxation's slack).
- 1-norm: the sup is attained at a vertex δ = ±ρ/W_j e_j, w ∈ vert W (:mod:`.closed_one`);
  for each vertex h is piecewise linear in ε with breakpoints where a coordinate of
  r − Ew ∓ ρ(ε)A e_j/W_j changes sign, and the root is found on the segment where F
  changes sign, exactly.  One evaluation per distinct residual.

**No κ works** (the answer is "none", with the reason) when a map of a mode with a
related cell expands, when a group has no matched input, when every matched input fails
at some cell whatever ξ is (a disabled matched input of Def. 2, no abstract successor in
a target mode under drop), and, for Def. 2 with an input box and the identity matching,
when some u ∈ U equals no abstract input.

Several successors in one target mode and several matched inputs have no closed form:
their cells are grouped by residual signature and handed to :mod:`.sup_kappa`.  A plant
input box of Def. 2 (scalar inputs, nearest matching) is reduced per abstract input ǔ to
its rounding cell I: for one successor the excess is convex in u on each side of ǔ (the
norm of an affine function of u minus λ'·d_scale·|u − ǔ|), so the end points of I and ǔ
decide; the signatures keep u as a variable over I.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ...model.numbers import fmt
from .errors import ExplicitUnsupported
from .closed_poly import row_ints, rows_of
from .expanding import expanding, expanding_poly, slopes_poly
from .records import Cand
from .sup_kappa import SupProblem, USpec
from .tables import Ew, residual_ints, succ_table, unique_rows, w_mid_half, w_vertices

_NO_PAIRS = (np.zeros(0, np.int64), np.zeros(0, np.int64))


def _pt(v) -> str:
    return "(" + ", ".join(fmt(Fraction(x)) for x in v) + ")"


@dataclass
class Group:
    """One (mode, input) group of the tightest-κ problem; ``uspec`` the input cell of a
    plant input box (Def. 2); ``joint`` False for the extra end points of a box cell,
    whose signatures the cell's first group already covers."""

    mi: int
    cells: np.ndarray
    cands: list
    what: str
    uspec: USpec | None = None
    joint: bool = True


def tightest_groups(eng):
    """The groups of the role's step condition; ``(groups, reason)`` with a reason when no
    κ works whatever the cells (identity over a plant input box in Def. 2)."""
    from .api import acasr_groups, acsr_groups
    grid = eng.grid
    if eng.rel.kind == "acASR":
        out = []
        for mi, j, cells, cands in acasr_groups(eng):
            if cands is None:
                raise ExplicitUnsupported("nearest matching against a plant input box (Def. 3)")
            out.append(Group(mi, cells, cands, f"abstract input û = {_pt(grid.inputs[j])}"))
        return out, None
    if eng.ctx.plant_inputs() is None:
        return _box_groups(eng)
    return [Group(mi, cells, cands, f"plant input u = {_pt(u)}") for mi, _, cells, cands, u in acsr_groups(eng)], None


def _box_groups(eng):
    """Def. 2 with a plant input box U = [a, b] (scalar): per abstract input ǔ its rounding
    cell I = {u ∈ U: ǔ is nearest to u} (ties to the larger input), with the end points
    of I and ǔ as the closed forms' inputs."""
    plant, grid, rel, rm = eng.plant, eng.grid, eng.rel, eng.rm
    box = plant.inputs.box
    if any(m.radius is not None for m in plant.maps.values()):
        raise ExplicitUnsupported("enclosed maps with a plant input box (Def. 2)")
    if plant.m != 1:
        raise ExplicitUnsupported("a plant input box with more than one input (Def. 2)")
    a, b = box.lo[0], box.hi[0]
    if rel.matching.kind == "identity":
        vals = {u[0] for u in grid.inputs if len(u) == 1}
        off = next((u for u in [a, b] + [a + (b - a) / k for k in range(2, len(vals) + 3)] if u not in vals), None)
        if off is not None:
            return [], f"u = {fmt(off)} ∈ U has no matched abstract input (identity matching over the input box)"
        j = grid.inputs.index((a,))          # U = {a} ⊆ Ǔ: one plant input
        out = []
        for mi in range(len(plant.modes)):
            succ = succ_table(grid, mi, j)
            cand = Cand(0, j, (a,), rel.lam * rm.d((a,), (a,)), succ, ~succ.enabled)
            out.append(Group(mi, np.ones(grid.ncells, dtype=bool), [cand], f"plant input u = {fmt(a)}"))
        return out, None
    if rel.matching.kind != "nearest":
        raise ExplicitUnsupported("pairs matching over a plant input box (Def. 2)")
    vals = sorted(u[0] for u in grid.inputs)
    out = []
    for i, v in enumerate(vals):
        lo = max(a, (vals[i - 1] + v) / 2) if i > 0 else a
        hi_cut = (v + vals[i + 1]) / 2 if i + 1 < len(vals) else None
        hi, hi_closed = (b, True) if hi_cut is None or hi_cut > b else (hi_cut, False)
        if lo > hi or (lo == hi and not hi_closed):
            continue
        j = grid.inputs.index((v,))
        pts = [lo, hi] + ([v] if lo <= v <= hi else [])
        spec = USpec(lo, True, hi, hi_closed, v, lo, rel.d.scale, rel.d.offset)
        for mi in range(len(plant.modes)):
            succ = succ_table(grid, mi, j)
            for k, p in enumerate(dict.fromkeys(pts)):
                cand = Cand(0, j, (p,), rel.lam * rm.d((p,), (v,)), succ, ~succ.enabled)
                out.append(Group(mi, np.ones(grid.ncells, dtype=bool), [cand],
                                 f"plant input u = {fmt(p)} (matched to ǔ = {fmt(v)})",
                                 spec if k == 0 else None, joint=k == 0))
    return out, None


# ----------------------------------------------------------------- no κ works
def none_reason(eng, g: Group) -> str | None:
    """Why the step fails for every κ in this group, or None."""
    if not g.cells.any():
        return None
    mode = eng.plant.modes[g.mi]
    if not g.cands:
        return f"mode {mode}, {g.what}: no input is matched"
    edges = eng.edges_of(g.mi, g.cands)
    for e in edges:
        amap = eng.plant.maps[e.map]
        if eng.generic:
            why = poly_expands(eng, e.map, amap)
            if why:
                return f"the map {e.map} of mode {mode} expands: {why}, so every cell fails for a large ε"
        elif isinstance(expanding(eng, e.map, amap), list):
            return (f"the map {e.map} of mode {mode} expands: ‖W A W⁻¹‖ = {fmt(_induced(eng, amap))} > β, "
                    "so every cell fails for a large ε")
    tgt = [eng.plant.modes.index(e.target) for e in edges]
    trivial, trivial_ws = eng.trivial_failures(g.cells, g.cands, tgt)
    both = g.cells & np.logical_and.reduce(trivial)
    if not both.any():
        return None
    cell = int(np.flatnonzero(both)[0])
    whys = []
    for c, tw in zip(g.cands, trivial_ws):
        if tw[cell] >= 0:
            whys.append(f"no abstract successor in mode {edges[int(tw[cell])].target} (drop)")
        else:
            whys.append(f"the matched abstract input {_pt(eng.grid.inputs[c.j])} is disabled")
    return f"mode {mode}, {g.what}, cell {_pt(eng.point(cell))}: " + "; ".join(dict.fromkeys(whys))


def poly_expands(eng, mname, amap) -> str | None:
    """The expanding case of a polyhedral norm or an enclosed map (:func:`.expanding.slopes_poly`):
    a reason when the exact growth exceeds β; :class:`ExplicitUnsupported` when only the
    enclosure's relaxation does (its closed forms would not be the exact ones)."""
    got = expanding_poly(eng, mname, amap)
    exact, relaxed, _, _ = slopes_poly(eng, mname, amap)
    if got == "relaxed":
        raise ExplicitUnsupported(f"the map {mname} expands only under the enclosure's linear relaxation "
                                  f"(exact growth {fmt(exact)} ≤ β < {fmt(relaxed)})")
    if got is None:
        return None
    what = "max over the unit ball of ‖A v‖" + (" plus the enclosure's growth" if amap.radius is not None else "")
    return f"{what} = {fmt(exact)} > β"


def _induced(eng, amap) -> Fraction:
    W, n = eng.W, eng.lat.n
    M = [[abs(W[i] * amap.A[i][j] / W[j]) for j in range(n)] for i in range(n)]
    if eng.norm == "inf":
        return max(sum(row, Fraction(0)) for row in M)
    return max(sum((M[i][j] for i in range(n)), Fraction(0)) for j in range(n))


# ------------------------------------------------------------- the pieces
def group_pieces(eng, g: Group):
    """``(κ threshold of the closed-form pieces or None, [SupProblem])`` of one group
    (none_reason(g) is None)."""
    N = eng.grid.ncells
    edges = eng.edges_of(g.mi, g.cands)
    tgt = [eng.plant.modes.index(e.target) for e in edges]
    trivial, _ = eng.trivial_failures(g.cells, g.cands, tgt)
    if len(g.cands) > 1:
        return None, (_joint_problems(eng, g, trivial, edges, tgt) if g.joint else [])
    c = g.cands[0]
    live = g.cells & ~trivial[0]
    best, probs = None, []
    for ei, e in enumerate(edges):
        cnt = c.succ.count(tgt[ei], N)
        pc, ps = c.succ.pairs.get(tgt[ei], _NO_PAIRS)
        keep = live[pc] & (cnt[pc] == 1)
        t = _single_threshold(eng, c, e, pc[keep], ps[keep])
        if t is not None:
            best = t if best is None else max(best, t)
        if g.joint:
            sigs = {eng.residual_set(g.mi, int(cell), c, e, tgt[ei]) for cell in np.flatnonzero(live & (cnt >= 2))}
            probs += [_problem(eng, ((c.idx, None if g.uspec else c.lamd, (eng.opt(ei, e, res, c),)),), g.uspec)
                      for res in sorted(sigs)]
    return best, probs


def _problem(eng, clauses, uspec=None) -> SupProblem:
    """The problem of one signature, with ``ub``: an upper bound of its violating κ.  A
    clause fails only if, along some edge, every successor fails alone, so κ* of the
    signature is below min_clause max_edge min_successor κ_single (None for an input box,
    whose residuals move with u)."""
    prob = SupProblem(eng, clauses, uspec)
    if uspec is None:
        prob.ub = min(max(min(single_kappa(eng, m, lamd, r, u) for r in res) for _, m, res, u in opts)
                      for _, lamd, opts in clauses)
    return prob


def single_kappa(eng, mname, lamd, r, u=None) -> Fraction:
    """The threshold of one successor with residual r along map ``mname`` (∞- or 1-norm;
    ``u``: the plant input, for an enclosed map's term d)."""
    amap = eng.plant.maps[mname]
    if eng.norm == "1":
        return one_norm_threshold(eng, amap, lamd, r)
    rel = eng.rel
    if eng.generic:     # (an exact map's rows do not depend on u here: no enclosure term)
        rows = rows_of(eng, mname, amap, u if u is not None else (Fraction(0),) * eng.plant.m)
        return max(_inf_piece(1, abs(sum((t * x for t, x in zip(row.t, r)), Fraction(0)) - row.m), row.H, row.Ap,
                              lamd, rel.scale, rel.offset, rel.beta) for row in rows)
    W, n, rel = eng.W, eng.lat.n, eng.rel
    sc, off, beta = rel.scale, rel.offset, rel.beta
    best = None
    for i in range(n):
        a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
        m_i, h_i = w_mid_half(amap, i)
        t = _inf_piece(W[i], abs(r[i] - m_i), h_i, a_i, lamd, sc, off, beta)
        best = t if best is None else max(best, t)
    return best


def _inf_piece(w_i, rabs, h_i, a_i, lamd, sc, off, beta) -> Fraction:
    """The threshold of one (coordinate, residual) piece of the ∞-norm: κ < A_p/(1 + β − G)
    above ε0, κ < A_p − (β − G)ε0 below it (G = W_i a_i)."""
    eps0 = -off / sc
    G = w_i * a_i
    A_p = (w_i * (rabs + h_i + a_i * off) - off) / sc - lamd
    c2 = A_p / (1 + beta - G)
    return c2 if c2 >= eps0 else A_p - (beta - G) * eps0


def _joint_problems(eng, g, trivial, edges, tgt):
    """Several matched inputs: one problem per distinct signature of the cells (the inputs
    that fail at a cell whatever ξ is drop out of its clauses)."""
    sigs = {}
    for cell in np.flatnonzero(g.cells):
        cell = int(cell)
        clauses = tuple((c.idx, c.lamd, tuple(eng.opt(ei, e, eng.residual_set(g.mi, cell, c, e, tgt[ei]), c)
                                              for ei, e in enumerate(edges)))
                        for c, tr in zip(g.cands, trivial) if not tr[cell])
        sigs.setdefault(clauses, cell)
    return [_problem(eng, clauses) for clauses in sigs]


def _single_threshold(eng, c, e, pc, ps):
    """The largest threshold κ_p over the pairs (cell pc, single successor ps) along e."""
    if len(pc) == 0:
        return None
    amap = eng.plant.maps[e.map]
    k = [kg[pc] for kg in eng.kgrid]
    kp = eng.kp_of(ps)
    if eng.generic:
        return poly_threshold(eng, e.map, amap, c, k, kp)
    if eng.norm == "inf":
        return inf_threshold(eng, amap, c, k, kp)
    cols = [residual_ints(eng.lat, amap, c.u, k, kp, i) for i in range(eng.lat.n)]
    rows, _ = unique_rows([R for R, _ in cols])
    Ds = [D for _, D in cols]
    return max(one_norm_threshold(eng, amap, c.lamd, tuple(Fraction(x, D) for x, D in zip(row, Ds)))
               for row in rows)


def inf_threshold(eng, amap, c, k, kp) -> Fraction:
    """∞-norm: the largest threshold over the coordinates, from the largest |r_i − m_i|."""
    W, n, rel = eng.W, eng.lat.n, eng.rel
    best = None
    for i in range(n):
        a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
        m_i, h_i = w_mid_half(amap, i)
        R, D = residual_ints(eng.lat, amap, c.u, k, kp, i, shift=m_i)
        rmax = Fraction(int(np.max(np.abs(R))), D)
        t = _inf_piece(W[i], rmax, h_i, a_i, c.lamd, rel.scale, rel.offset, rel.beta)
        best = t if best is None else max(best, t)
    return best


def poly_threshold(eng, mname, amap, c, k, kp) -> Fraction:
    """A polyhedral norm or an enclosed map: the largest threshold over the norm's rows,
    from the largest |t_i·r − m_i| (exact, :class:`.tables.RowInts`)."""
    rel = eng.rel
    return max(_inf_piece(1, row_ints(eng, row, k, kp).max_abs(), row.H, row.Ap, c.lamd, rel.scale, rel.offset,
                          rel.beta) for row in rows_of(eng, mname, amap, c.u))


def one_norm_threshold(eng, amap, lamd, r) -> Fraction:
    """1-norm, one successor with residual r: the root of F (module docstring), the
    largest over the vertices δ = ±ρ/W_j e_j, w ∈ vert W."""
    W, n, rel = eng.W, eng.lat.n, eng.rel
    sc, off, beta = rel.scale, rel.offset, rel.beta
    eps0 = -off / sc
    best = None
    for wv in w_vertices(amap):
        c = [r[i] - Ew(amap, wv, i) for i in range(n)]
        for j in range(n):
            for s in (1, -1):
                coef = [s * amap.A[i][j] / W[j] for i in range(n)]      # the vertex's direction
                t = _pl_root(lambda eps: _h(W, c, coef, sc * eps + off) - sc * (lamd + beta * eps) - off,
                             [(c[i] / coef[i] - off) / sc for i in range(n) if coef[i]], eps0, sc)
                best = t if best is None else max(best, t)
    return best


def _h(W, c, coef, rho):
    """Σ_i W_i |c_i − ρ·coef_i|."""
    return sum((W[i] * abs(c[i] - rho * coef[i]) for i in range(len(c))), Fraction(0))


def _pl_root(h, breaks, eps0, sc) -> Fraction:
    """The root κ of F(κ) = h(max(κ, ε0)) − sc·κ for a convex piecewise-linear,
    non-increasing h with the given breakpoints (F strictly decreasing)."""
    F0 = h(eps0) - sc * eps0
    if F0 <= 0:
        return h(eps0) / sc                     # the root lies at or below ε0, where F = h(ε0) − sc·κ
    pts = sorted({b for b in breaks if b > eps0})
    prev, Fprev = eps0, F0
    for p in pts:
        Fp = h(p) - sc * p
        if Fp <= 0:
            return prev + Fprev * (p - prev) / (Fprev - Fp)
        prev, Fprev = p, Fp
    # beyond the last breakpoint F is affine: its slope from one more point
    nxt = prev + 1
    slope = (h(nxt) - sc * nxt) - Fprev
    if slope >= 0:
        raise ExplicitUnsupported("tightest κ: a non-decreasing excess (an expanding map was not detected)")
    return prev - Fprev / slope

