"""The explicit engine: an independent exact per-cell checker of the step conditions of
Defs. 2 and 3 for affine plants and grid abstractions.

It shares no encoding with the symbolic engine (:mod:`.relation_checks`): the abstract
successors are read from the *built* finite system (``grid.system``: the transition table
produced by the numpy rounding of :mod:`relcheck.systems.abstraction`, so block/drop are whatever
the builder did), and the plant side is computed in closed form.  The quantifier order is
the one of the definitions, with ρ(x) = scale·x + offset the radius of R_X(x)::

    Def. 3 (acASR, from Ŝ to S), per mode m and abstract input û:
      ∀ε ∈ [κ, ε_max] ∀x̂ with û ∈ Û(x̂) ∀ξ: ‖W(ξ − x̂)‖ ≤ ρ(ε) ⇒ ∃u matched to û:
        ∀ plant edge e (target t) ∀w ∈ W ∃x̂' ∈ r̂(x̂, û) in mode t:
          ‖W(x̂' − (A_e ξ + B_e u + c_e + E_e w))‖ ≤ ρ(κ + βε + λ d(û, u))
    Def. 2 (acSR, from S to Š), per mode m and plant input u:
      ∀ε ∀x̌ ∀ξ: ‖W(ξ − x̌)‖ ≤ ρ(ε) ⇒ ∃ǔ matched to u with ǔ ∈ Ǔ(x̌):
        ∀e ∀w ∃x̌' ∈ ř(x̌, ǔ) in mode t: ‖W(A_e ξ + B_e u + c_e + E_e w − x̌')‖ ≤ ρ(κ' + β'ε + λ' ď(u, ǔ))

Write ξ = x̂ + δ and, for an abstract successor s reached along edge e, the exact residual
``r = s − (A_e x̂ + B_e u + c_e)``; the distance is ``‖W(r − A_e δ − E_e w)‖``, so the problem
of one cell depends on the cell only through its residuals (cells with equal residuals
are decided once: np.unique on the integer numerators).

**Failures that do not depend on ξ** are read off the tables: a matched abstract input
disabled at the cell (Def. 2), no matched input, no abstract successor in a target mode
(drop semantics).  **Expanding maps**: when ε is unbounded and ‖W A_e W⁻¹‖ > β for an edge
of the mode (the growth rate of the ε-ball exceeds the contraction), every cell fails for
a large ε along an exact expanding direction (found by doubling ε and replaying).

**One successor per target mode, one matched input: closed forms.**  ∞-norm: with
``(E w)_i ∈ [m_i − h_i, m_i + h_i]`` and ``a_i = Σ_j |A_ij| / W_j``::

    sup_{‖Wδ‖∞ ≤ ρ, w ∈ W} W_i |r_i − (Aδ)_i − (Ew)_i| = W_i (|r_i − m_i| + h_i + ρ a_i),

attained (δ_j = −s·sgn(A_ij)·ρ/W_j, w at a vertex, s = sgn(r_i − m_i)).  The excess over
the radius, ``W_i(|r_i − m_i| + h_i + a_i ρ(ε)) − ρ(κ + βε + λd)``, is affine in ε with slope
``scale·(W_i a_i − β)``, so ``∀ε ∈ [κ, ε_max]`` is decided at the end point that the sign of
the slope selects.  Per (edge, coordinate) this is one comparison of an exact integer array
``|D_i (r_i − m_i)|`` with an integer threshold: int64 when the bounds allow it, Python
integers (object arrays) otherwise.  1- and 2-norms: the sup over (δ, w) is convex in ε (a
sup of norms of affine functions of ρ(ε)), so the end points of the ε range decide (the
unbounded case with a positive asymptotic slope is the expanding case above).  1-norm: the
sup of a convex function over the cross-polytope × box is attained at a vertex (2n·2^p
exact evaluations).  2-norm: per distinct residual a real-only query in δ (exact NRA,
squares compared, w at the vertices of W), after exact shortcuts (test points that already
fail; a rational upper bound by the triangle inequality that already passes).

**Several successors in one target mode** (a point of the plant's reachable set must
avoid a union of balls) and **several matched inputs** (ξ is shared by all of them:
∃ξ ∀u fail_u(ξ), not a min over u of sups): a cell is cleared exactly when one successor
(one input) covers alone; the rest is decided per distinct residual signature by a
real-only query through :class:`relcheck.smt.query.Query` (variables δ, ε and w; no lattice, no
rounding): linear real arithmetic for the ∞- and 1-norms, nonlinear for the 2-norm.

A model with algebraic numbers is moved to nearby rationals (δ scaled slightly inward, ε
and w clamped) and only reported once it replays exactly.  Every violation is replayed by
:func:`.replay.replay_acasr_step` / :func:`.replay.replay_acsr_step`; a closed-form or
rational witness that does not replay is an :class:`~relcheck.model.errors.InternalError`.

Not supported (verdict unknown with the reason): plant input boxes for Def. 2, nearest
matching against a plant input box for Def. 3.
"""
from __future__ import annotations

import itertools
import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..smt import query as smt
from ..model.errors import InternalError, RelcheckError
from .context import CheckContext
from .replay import replay_acasr_step, replay_acsr_step
from .result import HOLDS, UNKNOWN, VIOLATED, Result, Timer

_INT64_SAFE = 2 ** 62
ROUTE_INF = "explicit per-cell, exact integer arithmetic"
ROUTE_ONE = ROUTE_INF + " (1-norm: exact vertex enumeration per distinct residual)"
ROUTE_LRA = ROUTE_INF + " + real-only SMT (LRA) per distinct residual signature"
ROUTE_NRA = "explicit lattice enumeration + exact nonlinear real arithmetic per distinct residual"


class ExplicitUnsupported(RelcheckError):
    """The explicit engine has no exact closed form for this design's shape."""


def _sgn(x) -> int:
    return (x > 0) - (x < 0)


# ----------------------------------------------------------------- successor tables
@dataclass
class _Succ:
    """Successors of every cell of one mode under one abstract input, by target mode:
    the transition pairs ``(cell, successor cell)`` read from the built finite system."""

    enabled: np.ndarray                 # bool (N,)
    pairs: dict                         # target mode index -> (cell array, successor cell array)
    counts: dict                        # target mode index -> int (N,)

    def count(self, t: int, n: int) -> np.ndarray:
        c = self.counts.get(t)
        return c if c is not None else np.zeros(n, dtype=np.int64)


def _succ_table(grid, mi: int, j: int) -> _Succ:
    sysm = grid.system
    N = grid.ncells
    nU = sysm.n_inputs
    sids = mi * N + np.arange(N, dtype=np.int64)
    start = sysm.offsets[sids * nU + j]
    end = sysm.offsets[sids * nU + j + 1]
    cnt = (end - start).astype(np.int64)
    pairs, counts = {}, {}
    tot = int(cnt.sum())
    if tot:
        cell_of = np.repeat(np.arange(N, dtype=np.int64), cnt)
        pos = np.arange(tot, dtype=np.int64) + np.repeat(start - (np.cumsum(cnt) - cnt), cnt)
        d = sysm.dst[pos]
        dm, dc = d // N, d % N
        for t in np.unique(dm):
            sel = dm == t
            pairs[int(t)] = (cell_of[sel], dc[sel])
            counts[int(t)] = np.bincount(cell_of[sel], minlength=N).astype(np.int64)
    return _Succ(cnt > 0, pairs, counts)


# ------------------------------------------------------------------- exact residuals
def _residual_ints(lat, amap, u, k, kp, i, shift=Fraction(0)):
    """``(R, D)`` with ``R / D = 2η_i k'_i − (A (2η∘k))_i − (B u)_i − c_i − shift`` exactly,
    ``R`` an integer array (int64 when the bounds allow it, else Python ints)."""
    n = lat.n
    ca = 2 * lat.eta[i]
    cb = [-amap.A[i][j] * 2 * lat.eta[j] for j in range(n)]
    c0 = -(sum((amap.B[i][p] * Fraction(u[p]) for p in range(len(u))), Fraction(0)) + amap.c[i] + shift)
    D = math.lcm(ca.denominator, c0.denominator, *(c.denominator for c in cb))
    ia, i0 = int(ca * D), int(c0 * D)
    ib = [int(c * D) for c in cb]
    kmax = [max(abs(lo), abs(hi)) for lo, hi in zip(lat.k_lo, lat.k_hi)]
    bound = abs(ia) * kmax[i] + sum(abs(b) * km for b, km in zip(ib, kmax)) + abs(i0)
    if bound < _INT64_SAFE:
        R = ia * kp[i].astype(np.int64) + i0
        for b, kj in zip(ib, k):
            if b:
                R = R + b * kj.astype(np.int64)
    else:
        R = np.full(len(k[0]), i0, dtype=object) + ia * kp[i].astype(object)
        for b, kj in zip(ib, k):
            if b:
                R = R + b * kj.astype(object)
    return R, D


def _unique_rows(cols):
    """Distinct rows of integer columns: ``(rows as tuples, inverse index array)``."""
    if all(c.dtype != object for c in cols):
        M = np.stack(cols, axis=1)
        uniq, inv = np.unique(M, axis=0, return_inverse=True)
        return [tuple(int(x) for x in row) for row in uniq], np.asarray(inv).reshape(-1)
    seen: dict = {}
    inv = np.empty(len(cols[0]), dtype=np.int64)
    for p in range(len(cols[0])):
        inv[p] = seen.setdefault(tuple(int(c[p]) for c in cols), len(seen))
    return list(seen), inv


def _w_mid_half(amap, i):
    """``(m_i, h_i)``: ``(E w)_i`` ranges over ``[m_i − h_i, m_i + h_i]`` for ``w ∈ W``."""
    if amap.E is None:
        return Fraction(0), Fraction(0)
    m = sum((e * (lo + hi) / 2 for e, lo, hi in zip(amap.E[i], amap.W.lo, amap.W.hi)), Fraction(0))
    h = sum((abs(e) * (hi - lo) / 2 for e, lo, hi in zip(amap.E[i], amap.W.lo, amap.W.hi)), Fraction(0))
    return m, h


def _w_vertices(amap):
    if amap.E is None:
        return [()]
    return list(itertools.product(*[sorted({lo, hi}) for lo, hi in zip(amap.W.lo, amap.W.hi)]))


def _sqrt_up(x: Fraction, bits: int = 64) -> Fraction:
    """A rational upper bound of √x (x ≥ 0), within 2^-bits of it (relative to 1)."""
    x = Fraction(x)
    if x <= 0:
        return Fraction(0)
    S = 1 << bits
    return Fraction(math.isqrt((x.numerator * S * S) // x.denominator) + 1, S)


def _w_any(amap):
    return [] if amap.E is None else list(amap.W.lo)


def _Ew(amap, w, i):
    if amap.E is None or not w:
        return Fraction(0)
    return sum((e * x for e, x in zip(amap.E[i], w)), Fraction(0))


# --------------------------------------------------------------------- the checker
@dataclass
class _Cand:
    idx: int                    # index in the candidate list (replay's key)
    j: int                      # abstract input index (successor table)
    u: tuple                    # plant input of the plant successor
    lamd: Fraction              # λ d(·, ·)
    succ: _Succ
    disabled: np.ndarray | None  # bool (N,): the abstract input is disabled at the cell (Def. 2)


@dataclass
class _Violation:
    cell: int
    delta: list
    eps: Fraction
    ws: dict
    exact: bool = True
    direction: list | None = None     # δ = ρ(ε)·direction for a large ε (expanding map)


_PASS, _FAIL, _UNK = 0, 1, -1


class _Engine:
    def __init__(self, ctx: CheckContext, role: str, kappa, eps_max, oid: str):
        self.ctx, self.oid = ctx, oid
        self.rm = ctx.relation(role)
        self.grid, self.plant, self.rel = self.rm.grid, self.rm.plant, self.rm.rel
        self.lat = self.grid.lattice
        self.kappa = self.rel.kappa if kappa is None else Fraction(kappa)
        self.eps_max = None if eps_max is None else Fraction(eps_max)
        self.W = self.rm.weights
        self.norm = self.rel.norm
        self.kgrid = self.lat.k_grid()
        self.queries = 0
        self.unknown: list[str] = []
        self.single_cache: dict = {}
        self.joint_cache: dict = {}
        self.slope_cache: dict = {}
        self.smt2: list[str] = []
        self.lo, self.hi, self.empty = self._eps_range()

    # ε ∈ [κ, ε_max] with ρ(ε) ≥ 0 (no state is related when ρ(ε) < 0)
    def _eps_range(self):
        lo, hi = self.kappa, self.eps_max
        sc, off = self.rel.scale, self.rel.offset
        if sc > 0:
            lo = max(lo, -off / sc)
        elif sc == 0:
            if off < 0:
                return lo, hi, True
        else:
            hi = -off / sc if hi is None else min(hi, -off / sc)
        return lo, hi, hi is not None and lo > hi

    def rho(self, eps):
        """ρ(ε) = scale·ε + offset: the radius of R_X(ε)."""
        return self.rel.scale * eps + self.rel.offset

    def succ_radius(self, bc, eps):
        """The radius of R_X(κ + βε + λd) for ``bc = κ + λd``: ρ(bc + βε)."""
        return self.rho(bc + self.rel.beta * eps)

    def point(self, cell):
        return self.lat.point(self.lat.k_of(cell))

    def kp_of(self, cells):
        idx = np.unravel_index(np.asarray(cells, dtype=np.int64), self.lat.shape)
        return [ix.astype(np.int64) + lo for ix, lo in zip(idx, self.lat.k_lo)]

    def endpoints(self):
        return [self.lo] if self.hi is None or self.hi == self.lo else [self.lo, self.hi]

    def _zero(self):
        return [Fraction(0)] * self.lat.n

    # --------------------------------------------------------------- one group
    def check_group(self, mi: int, cells: np.ndarray, cands: list[_Cand]) -> _Violation | None:
        """Is there a cell of ``cells`` (bool mask), ξ and ε at which every candidate fails?"""
        N = self.grid.ncells
        if self.empty or not cells.any():
            return None
        if not cands:
            return _Violation(int(np.flatnonzero(cells)[0]), self._zero(), self.lo, {})
        edges = self.plant.edges_from(self.plant.modes[mi])
        tgt = [self.plant.modes.index(e.target) for e in edges]
        # an expanding edge (‖W A W⁻¹‖ > β) and ε unbounded: every cell fails for a large ε
        # along the expanding direction, whatever the matched input and its successors
        if self.hi is None:
            for ei, e in enumerate(edges):
                u = self._expanding(e.map, self.plant.maps[e.map])
                if isinstance(u, list):
                    ws = {(c.idx, ei): _w_any(self.plant.maps[e.map]) for c in cands}
                    return _Violation(int(np.flatnonzero(cells)[0]), self._zero(), self.lo, ws, direction=u)
        # failures that do not depend on ξ: a disabled candidate, a target mode without successor
        trivial, trivial_ws = [], []
        for c in cands:
            tr = np.zeros(N, dtype=bool) if c.disabled is None else c.disabled.copy()
            tw = np.full(N, -1, dtype=np.int64)
            for ei in range(len(edges)):
                none = cells & ~tr & (c.succ.count(tgt[ei], N) == 0)
                tw[none] = ei
                tr |= none
            trivial.append(tr)
            trivial_ws.append(tw)
        all_trivial = cells & np.logical_and.reduce(trivial)
        if all_trivial.any():
            cell = int(np.flatnonzero(all_trivial)[0])
            ws = {}
            for c, tw in zip(cands, trivial_ws):
                if tw[cell] >= 0:
                    ws[(c.idx, int(tw[cell]))] = _w_any(self.plant.maps[edges[int(tw[cell])].map])
            return _Violation(cell, self._zero(), self.lo, ws)
        # per (candidate, edge): does some single successor cover the whole reachable set?
        covered = []          # per candidate: bool (N,) every edge is covered by one successor
        for c, tr in zip(cands, trivial):
            live = cells & ~tr
            cov = live.copy()
            for ei, e in enumerate(edges):
                t = tgt[ei]
                pc, ps = c.succ.pairs.get(t, (np.zeros(0, np.int64), np.zeros(0, np.int64)))
                keep = live[pc]
                pc, ps = pc[keep], ps[keep]
                cnt = c.succ.count(t, N)[pc]
                status, witness = self._pair_status(c, ei, e, pc, ps, eager=(cnt == 1) if len(cands) == 1 else None)
                if len(cands) == 1:
                    bad = np.flatnonzero((status == _FAIL) & (cnt == 1))
                    if len(bad):
                        return witness(int(bad[0]))
                ok = np.zeros(N, dtype=bool)
                ok[pc[status == _PASS]] = True
                cov &= ok
            covered.append(cov)
        if len(cands) == 1:
            c = cands[0]
            # remaining: edges with several successors in the target mode, none covering alone
            live = cells & ~trivial[0]
            for ei, e in enumerate(edges):
                t = tgt[ei]
                cnt = c.succ.count(t, N)
                todo = np.flatnonzero(live & (cnt >= 2) & ~self._edge_covered(c, ei, e, t, live))
                if len(todo) == 0:
                    continue
                groups: dict = {}
                for cell in todo:
                    res = self._residual_set(mi, int(cell), c, e, t)
                    groups.setdefault(res, int(cell))
                for res, cell in groups.items():
                    v = self._joint(((c.idx, self.kappa + c.lamd, ((ei, e.map, res),)),), cell, {})
                    if v is not None:
                        return v
            return None
        todo = np.flatnonzero(cells & ~np.logical_or.reduce(covered))
        groups = {}
        for cell in todo:
            cell = int(cell)
            clauses, ws0 = [], {}
            for c, tr, tw in zip(cands, trivial, trivial_ws):
                if tr[cell]:
                    if tw[cell] >= 0:
                        ws0[(c.idx, int(tw[cell]))] = _w_any(self.plant.maps[edges[int(tw[cell])].map])
                    continue
                opts = tuple((ei, e.map, self._residual_set(mi, cell, c, e, tgt[ei])) for ei, e in enumerate(edges))
                clauses.append((c.idx, self.kappa + c.lamd, opts))
            groups.setdefault(tuple(clauses), (cell, ws0))
        for key, (cell, ws0) in groups.items():
            v = self._joint(key, cell, ws0)
            if v is not None:
                return v
        return None

    def _edge_covered(self, c, ei, e, t, live):
        N = self.grid.ncells
        pc, ps = c.succ.pairs.get(t, (np.zeros(0, np.int64), np.zeros(0, np.int64)))
        keep = live[pc]
        status, _ = self._pair_status(c, ei, e, pc[keep], ps[keep])
        ok = np.zeros(N, dtype=bool)
        ok[pc[keep][status == _PASS]] = True
        return ok

    def _residual_set(self, mi, cell, c, e, t):
        amap = self.plant.maps[e.map]
        N = self.grid.ncells
        xh = self.point(cell)
        xp = amap.apply(xh, c.u)
        succ = sorted(int(x) % N for x in self.grid.system.post(mi * N + cell, c.j) if int(x) // N == t)
        return tuple(sorted(tuple(s - x for s, x in zip(self.point(sc), xp)) for sc in succ))

    # ----------------------------------------------- one successor at a time
    def _pair_status(self, c: _Cand, ei, e, pc, ps, eager=None):
        """For each transition pair (cell, s): can the plant successor along ``e`` leave the
        ball of s alone (∃ε ∃ξ ∃w)?  Status array (_PASS/_FAIL/_UNK) and a witness maker.
        ``eager`` (bool per pair): stop at the first failing pair among these (the rest is
        left _UNK), because that failure is already a violation."""
        amap = self.plant.maps[e.map]
        if len(pc) == 0:
            return np.zeros(0, dtype=np.int64), None
        k = [kg[pc] for kg in self.kgrid]
        kp = self.kp_of(ps)
        if self.norm == "inf":
            return self._pairs_inf(c, ei, amap, pc, k, kp)
        cols = [_residual_ints(self.lat, amap, c.u, k, kp, i) for i in range(self.lat.n)]
        Ds = [D for _, D in cols]
        rows, inv = _unique_rows([R for R, _ in cols])
        bc = self.kappa + c.lamd
        results = ["unknown"] * len(rows)
        order = range(len(rows))
        stop_rows = None
        if eager is not None:
            stop_rows = np.zeros(len(rows), dtype=bool)
            stop_rows[inv[eager]] = True
            order = sorted(order, key=lambda rr: not stop_rows[rr])     # likely violations first
        for rr in order:
            r = tuple(Fraction(x, D) for x, D in zip(rows[rr], Ds))
            key = (e.map, bc, r)
            if key not in self.single_cache:
                self.single_cache[key] = self._single(e.map, amap, bc, r)
            results[rr] = self.single_cache[key]
            if stop_rows is not None and stop_rows[rr] and results[rr] not in (None, "unknown"):
                break
        st_rows = np.array([_UNK if x == "unknown" else _PASS if x is None else _FAIL for x in results],
                           dtype=np.int64)
        status = st_rows[inv]

        def witness(pos):
            delta, eps, w, exact = results[int(inv[pos])]
            return _Violation(int(pc[pos]), delta, eps, {(c.idx, ei): w}, exact)
        return status, witness

    def _pairs_inf(self, c, ei, amap, pc, k, kp):
        """Closed form for the ∞-norm, vectorised over the pairs (module docstring)."""
        W, n = self.W, self.lat.n
        sc, beta = self.rel.scale, self.rel.beta
        bc = self.kappa + c.lamd
        fail = np.zeros(len(pc), dtype=bool)
        coord = np.full(len(pc), -1, dtype=np.int64)
        info = []
        for i in range(n):
            a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
            m_i, h_i = _w_mid_half(amap, i)
            R, D = _residual_ints(self.lat, amap, c.u, k, kp, i, shift=m_i)
            gamma = sc * (W[i] * a_i - beta)
            info.append((R, D, a_i, m_i, h_i, gamma))
            if gamma > 0 and self.hi is None:
                viol = np.ones(len(pc), dtype=bool)
            else:
                es = self.hi if gamma > 0 else self.lo
                tau = D * (self.succ_radius(bc, es) / W[i] - h_i - a_i * self.rho(es))
                ft = math.floor(tau)
                if ft >= _INT64_SAFE and R.dtype != object:
                    continue            # int64 residuals are below 2^62: none exceeds ft
                viol = np.abs(R) > max(ft, -1)
            coord[viol & ~fail] = i
            fail |= viol

        def witness(pos):
            i = int(coord[pos])
            R, D, a_i, m_i, h_i, gamma = info[i]
            Rv = int(R[pos])
            if gamma > 0 and self.hi is None:
                alpha = W[i] * (Fraction(abs(Rv), D) + h_i + a_i * self.rel.offset) - sc * bc - self.rel.offset
                eps = max(self.lo, Fraction(math.floor(-alpha / gamma) + 1))
            else:
                eps = self.hi if gamma > 0 else self.lo
            s = 1 if Rv >= 0 else -1
            rho = self.rho(eps)
            delta = [-s * _sgn(amap.A[i][j]) * rho / W[j] for j in range(n)]
            if amap.E is None:
                w = []
            else:
                w = [(lo + hi) / 2 - s * _sgn(amap.E[i][p]) * (hi - lo) / 2
                     for p, (lo, hi) in enumerate(zip(amap.W.lo, amap.W.hi))]
            return _Violation(int(pc[pos]), delta, eps, {(c.idx, ei): w})
        return np.where(fail, _FAIL, _PASS).astype(np.int64), witness

    def _single(self, mname, amap, bc, r):
        """1- and 2-norm, one successor with residual r: None (never leaves the ball),
        "unknown", or a witness (δ, ε, w, exact).  The sup over (δ, w) is convex in ε (a sup
        of norms of affine functions of ρ(ε)), so ∀ε reduces to the end points of the ε
        range and, when it is unbounded, the sign of the asymptotic slope
        ``scale·‖W A W⁻¹‖ − β``."""
        if self.hi is None and self._slope_positive(mname, amap):
            # (check_group reports expanding maps first; here only when the solver could not
            # tell the slope)  ε free: the query decides the single-successor problem exactly
            if self.norm == "1":
                return self._one_norm_far(amap, bc, r)
            got = self._query(((0, bc, ((0, mname, (r,)),)),))
            if got is None or got == "unknown":
                return got
            return got.delta, got.eps, got.ws[(0, 0)], got.exact
        for eps in self.endpoints():
            got = self._one_norm_at(amap, bc, r, eps) if self.norm == "1" else self._two_norm_at(amap, bc, r, eps)
            if got is not None:
                return got
        return None

    def _slope_positive(self, mname, amap) -> bool:
        return self._expanding(mname, amap) is not None

    def _expanding(self, mname, amap):
        """The asymptotic slope in ε of sup‖·‖ − ρ(bc + βε) is scale·(‖W A W⁻¹‖ − β).  When it
        is positive, return an exact direction u (δ = ρ(ε)·u) with ‖W u‖ ≤ 1 and
        ‖W A u‖ > β; else None; "unknown" when the solver cannot tell (2-norm)."""
        if mname in self.slope_cache:
            return self.slope_cache[mname]
        W, n, sc, beta = self.W, self.lat.n, self.rel.scale, self.rel.beta
        M = [[W[i] * amap.A[i][j] / W[j] for j in range(n)] for i in range(n)]
        out = None
        if sc <= 0:
            out = None
        elif self.norm == "inf":
            i = max(range(n), key=lambda ii: sum((abs(x) for x in M[ii]), Fraction(0)))
            if sum((abs(x) for x in M[i]), Fraction(0)) > beta:
                out = [_sgn(amap.A[i][j]) / W[j] for j in range(n)]
        elif self.norm == "1":
            j = max(range(n), key=lambda jj: sum((abs(M[ii][jj]) for ii in range(n)), Fraction(0)))
            if sum((abs(M[ii][j]) for ii in range(n)), Fraction(0)) > beta:
                out = [(1 / W[j] if jj == j else Fraction(0)) for jj in range(n)]
        else:
            # ∃v: ‖W A W⁻¹ v‖² > β²‖v‖² (a quadratic form positive somewhere), exact NRA
            self.queries += 1
            q = smt.Query(f"{self.oid}:explicit:slope:{mname}", timeout_ms=self.ctx.options.timeout_ms,
                          expect=smt.SAT, logic="QF_NRA")
            v = [q.real(f"v{i}") for i in range(n)]
            Mv = [q.lin(M[i], v) for i in range(n)]
            lhs = sum((t * t for t in Mv[1:]), Mv[0] * Mv[0])
            rhs = sum((t * t for t in v[1:]), v[0] * v[0])
            q.add(lhs > q.const(beta * beta) * rhs)
            st = self._check(q)
            if st == smt.UNKNOWN:
                out = "unknown"
            elif st == smt.SAT:
                out = "unknown"
                vv = q.values(v)
                for bits in (64, 128, 256):
                    N = _sqrt_up(sum((x * x for x in vv), Fraction(0)), bits)
                    Mvv = [sum((M[i][j] * vv[j] for j in range(n)), Fraction(0)) for i in range(n)]
                    if N > 0 and sum((x * x for x in Mvv), Fraction(0)) > beta * beta * N * N:
                        out = [vv[j] / (N * W[j]) for j in range(n)]
                        break
        self.slope_cache[mname] = out
        return out

    def _one_norm_at(self, amap, bc, r, eps):
        """Exact sup of ‖W(r − Aδ − Ew)‖₁ over the vertices δ = ±ρ/W_j e_j, w ∈ vert W."""
        W, n = self.W, self.lat.n
        rho = self.rho(eps)
        b = self.succ_radius(bc, eps)
        best = None
        for wv in _w_vertices(amap):
            base = [r[i] - _Ew(amap, wv, i) for i in range(n)]
            for j in range(n):
                for s in ((1, -1) if rho > 0 else (1,)):
                    val = sum((W[i] * abs(base[i] - s * rho * amap.A[i][j] / W[j]) for i in range(n)), Fraction(0))
                    if best is None or val > best[0]:
                        best = (val, j, s, wv)
        val, j, s, wv = best
        if val <= b:
            return None
        delta = [s * rho / W[j] if jj == j else Fraction(0) for jj in range(n)]
        return delta, eps, list(wv), True

    def _one_norm_far(self, amap, bc, r):
        """Positive asymptotic slope (1-norm): the column of largest weighted sum; double ε
        until the vertex value exceeds the bound (it grows with that slope)."""
        W, n = self.W, self.lat.n
        j = max(range(n), key=lambda jj: sum((W[i] * abs(amap.A[i][jj]) / W[jj] for i in range(n)), Fraction(0)))
        wv = _w_vertices(amap)[0]
        eps = max(self.lo, Fraction(1))
        for _ in range(4096):
            rho = self.rho(eps)
            b = self.succ_radius(bc, eps)
            for s in (1, -1):
                val = sum((W[i] * abs(r[i] - _Ew(amap, wv, i) - s * rho * amap.A[i][j] / W[j]) for i in range(n)),
                          Fraction(0))
                if val > b:
                    delta = [s * rho / W[j] if jj == j else Fraction(0) for jj in range(n)]
                    return delta, eps, list(wv), True
            eps *= 2
        raise InternalError(f"{self.oid}: no large ε found along a positive slope")

    def _two_norm_at(self, amap, bc, r, eps):
        """2-norm at a fixed ε: ∃δ: ‖Wδ‖₂² ≤ ρ² ∧ ∨_{w vertex} ‖W(r − Aδ − Ew)‖₂² > b² (the sup
        over the box W of a convex function is attained at a vertex).  Exact NRA in n
        variables."""
        W, n = self.W, self.lat.n
        rho = self.rho(eps)
        b = self.succ_radius(bc, eps)
        if b < 0:
            return self._zero(), eps, _w_any(amap), True
        verts = _w_vertices(amap)
        # exact shortcuts before a query: a failing test point (δ = 0 or ±ρ/W_j e_j at a
        # vertex of W) is a witness; a rational upper bound of the sup within b is a pass
        for wv in verts:
            base = [r[i] - _Ew(amap, wv, i) for i in range(n)]
            pts = [self._zero()] + [[(s * rho / W[j] if jj == j else Fraction(0)) for jj in range(n)]
                                    for j in range(n) for s in (1, -1)]
            for delta in pts:
                val = sum(((W[i] * (base[i] - sum((a * x for a, x in zip(amap.A[i], delta)), Fraction(0)))) ** 2
                           for i in range(n)), Fraction(0))
                if val > b * b:
                    return delta, eps, list(wv), True
        mh = [_w_mid_half(amap, i) for i in range(n)]
        ub = (_sqrt_up(sum(((W[i] * (r[i] - mh[i][0])) ** 2 for i in range(n)), Fraction(0)))
              + _sqrt_up(sum(((W[i] * mh[i][1]) ** 2 for i in range(n)), Fraction(0)))
              + rho * self._op2_up(amap))
        if ub <= b:
            return None
        self.queries += 1
        q = smt.Query(f"{self.oid}:explicit:{self.queries}", timeout_ms=self.ctx.options.timeout_ms,
                      expect=smt.UNSAT, logic="QF_NRA")
        q.comments.append(f"explicit engine, 2-norm: residual {[str(x) for x in r]} at ε = {eps}")
        d = [q.real(f"d{i}") for i in range(n)]
        wd = [q.const(W[i]) * d[i] for i in range(n)]
        q.add(sum((t * t for t in wd[1:]), wd[0] * wd[0]) <= q.const(rho * rho))
        alts = []
        for wv in verts:
            terms = [q.const(W[i]) * q.lin([-a for a in amap.A[i]], d, r[i] - _Ew(amap, wv, i)) for i in range(n)]
            alts.append(sum((t * t for t in terms[1:]), terms[0] * terms[0]) > q.const(b * b))
        q.add(q.Or(*alts))
        st = self._check(q)
        if st == smt.UNSAT:
            return None
        if st == smt.UNKNOWN:
            return "unknown"
        delta = q.values(d)
        exact = all(q.value_is_exact(x) for x in d)
        # the vertex that the model uses (exactly; else the first: the witness search re-checks)
        wv = verts[0]
        for cand in verts:
            val = sum(((W[i] * (r[i] - sum((a * x for a, x in zip(amap.A[i], delta)), Fraction(0))
                                - _Ew(amap, cand, i))) ** 2 for i in range(n)), Fraction(0))
            if val > b * b:
                wv = cand
                break
        return delta, eps, list(wv), exact

    def _op2_up(self, amap) -> Fraction:
        """A rational upper bound of ‖W A W⁻¹‖₂: min(Frobenius, √(‖·‖₁‖·‖∞))."""
        key = ("op2", id(amap))
        if key not in self.slope_cache:
            W, n = self.W, self.lat.n
            M = [[W[i] * amap.A[i][j] / W[j] for j in range(n)] for i in range(n)]
            fro = sum((x * x for row in M for x in row), Fraction(0))
            n1 = max(sum((abs(M[i][j]) for i in range(n)), Fraction(0)) for j in range(n))
            ninf = max(sum((abs(x) for x in row), Fraction(0)) for row in M)
            self.slope_cache[key] = _sqrt_up(min(fro, n1 * ninf))
        return self.slope_cache[key]

    def _check(self, q):
        st = q.check()
        if self.ctx.options.keep_smt2:
            self.smt2.append(q.to_smt2())
        if st == smt.UNKNOWN:
            self.unknown.append(f"{q.name}: {q.reason}")
        return st

    # ------------------------------------------------ several successors/inputs
    def _joint(self, clauses, cell, ws0) -> _Violation | None:
        key = tuple(clauses)
        if key not in self.joint_cache:
            self.joint_cache[key] = self._query(key)
        got = self.joint_cache[key]
        if got is None or got == "unknown":
            return None
        return _Violation(cell, got.delta, got.eps, {**ws0, **got.ws}, got.exact)

    def _query(self, clauses):
        """∃ε ∃δ ∃w: every clause (candidate) fails: for some edge, every successor's
        residual r gives ‖W(r − A_e δ − E_e w)‖ > κ + λd + βε.  Real-only SMT (LRA for the
        ∞- and 1-norms, NRA for the 2-norm)."""
        n, norm = self.lat.n, self.norm
        self.queries += 1
        q = smt.Query(f"{self.oid}:explicit:{self.queries}", timeout_ms=self.ctx.options.timeout_ms,
                      expect=smt.UNSAT, logic="QF_NRA" if norm == "2" else None)
        q.comments.append("explicit engine: one distinct residual signature (δ = ξ − x̂)")
        d = [q.real(f"d{i}") for i in range(n)]
        eps = q.real("eps")
        q.add(eps >= q.const(self.lo))
        if self.hi is not None:
            q.add(eps <= q.const(self.hi))
        rho = q.const(self.rel.scale) * eps + q.const(self.rel.offset)
        q.add(self._within(q, d, rho))
        wv, wvert = {}, {}
        for cidx, bc, opts in clauses:
            # the radius of R_X(κ + βε + λd): ρ(·) = scale·(·) + offset
            b = q.const(self.rel.scale) * (q.const(bc) + q.const(self.rel.beta) * eps) + q.const(self.rel.offset)
            alts = []
            for ei, mname, res in opts:
                amap = self.plant.maps[mname]
                ws = []
                if amap.E is not None and len(res) == 1:
                    # one successor: the sup over the box W of a convex function is at a
                    # vertex, so w is not a variable (the vertex is read back below)
                    r = res[0]
                    alts.append(q.Or(*[self._beyond(q, [q.lin([-a for a in amap.A[i]], d, r[i] - _Ew(amap, wx, i))
                                                        for i in range(n)], b)
                                       for wx in _w_vertices(amap)]))
                    wvert[(cidx, ei)] = (amap, r, bc)
                    continue
                if amap.E is not None:
                    ws = [q.real(f"w_{cidx}_{ei}_{p}") for p in range(len(amap.E[0]))]
                    for p, wvar in enumerate(ws):
                        q.add(wvar >= q.const(amap.W.lo[p]), wvar <= q.const(amap.W.hi[p]))
                wv[(cidx, ei)] = ws
                far = []
                for r in res:
                    v = []
                    for i in range(n):
                        coef = [-a for a in amap.A[i]] + ([-x for x in amap.E[i]] if ws else [])
                        v.append(q.lin(coef, d + ws, r[i]))
                    far.append(self._beyond(q, v, b))
                alts.append(q.And(*far))
            q.add(q.Or(*alts))
        st = self._check(q)
        if st == smt.UNSAT:
            return None
        if st == smt.UNKNOWN:
            return "unknown"
        allv = d + [eps] + [x for ws in wv.values() for x in ws]
        exact = all(q.value_is_exact(x) for x in allv)
        dv, ev = q.values(d), q.value(eps)
        wsv = {key: q.values(ws) for key, ws in wv.items()}
        for key, (amap, r, bc) in wvert.items():
            # the vertex farthest from the ball (exact on the model's values)
            wsv[key] = list(max(_w_vertices(amap), key=lambda wx: self._dist(
                [r[i] - sum((a * x for a, x in zip(amap.A[i], dv)), Fraction(0)) - _Ew(amap, wx, i) for i in range(n)])))
        return _Violation(-1, dv, ev, wsv, exact)

    def _dist(self, v):
        """‖W v‖ (squared for the 2-norm), exact."""
        W = self.W
        if self.norm == "inf":
            return max(abs(W[i] * v[i]) for i in range(len(v)))
        if self.norm == "1":
            return sum((abs(W[i] * v[i]) for i in range(len(v))), Fraction(0))
        return sum(((W[i] * v[i]) ** 2 for i in range(len(v))), Fraction(0))

    def _within(self, q, d, rho):
        W = self.W
        terms = [q.const(W[i]) * d[i] for i in range(len(d))]
        if self.norm == "inf":
            return q.And(*[q.And(t <= rho, -t <= rho) for t in terms])
        if self.norm == "1":
            tot = q.abs(terms[0])
            for t in terms[1:]:
                tot = tot + q.abs(t)
            return tot <= rho
        sq = terms[0] * terms[0]
        for t in terms[1:]:
            sq = sq + t * t
        return q.And(rho >= 0, sq <= rho * rho)

    def _beyond(self, q, v, b):
        W = self.W
        terms = [q.const(W[i]) * v[i] for i in range(len(v))]
        if self.norm == "inf":
            return q.Or(*[q.Or(t > b, -t > b) for t in terms])
        if self.norm == "1":
            tot = q.abs(terms[0])
            for t in terms[1:]:
                tot = tot + q.abs(t)
            return tot > b
        sq = terms[0] * terms[0]
        for t in terms[1:]:
            sq = sq + t * t
        return q.Or(b < 0, sq > b * b)

    # ------------------------------------------------------------- witnesses
    def witness(self, v: _Violation, replay):
        """Replay the violation exactly; algebraic models are moved to nearby rationals
        (δ scaled inward, ε clamped to its range, w clamped to W by the caller)."""
        xh = self.point(v.cell)
        if v.direction is not None:
            eps = max(self.lo, Fraction(1))
            for _ in range(400):
                xi = tuple(a + self.rho(eps) * b for a, b in zip(xh, v.direction))
                ce = replay(self.lat.k_of(v.cell), xi, eps, {key: list(w) for key, w in v.ws.items()})
                if ce is not None:
                    return ce
                eps *= 2
            raise InternalError(f"{self.oid}: no large ε found along an expanding direction")
        if v.exact:
            tries = [Fraction(0)]
        else:
            tries = [Fraction(0), Fraction(1, 10 ** 30), Fraction(1, 10 ** 20), Fraction(1, 10 ** 12),
                     Fraction(1, 10 ** 6)]
        eps = v.eps if self.hi is None else min(v.eps, self.hi)
        eps = max(eps, self.lo)
        for t in tries:
            delta = [x * (1 - t) for x in v.delta]
            xi = tuple(a + b for a, b in zip(xh, delta))
            ce = replay(self.lat.k_of(v.cell), xi, eps, {key: list(w) for key, w in v.ws.items()})
            if ce is not None:
                return ce
        if v.exact:
            raise InternalError(f"{self.oid}: explicit witness does not replay exactly: cell {self.lat.k_of(v.cell)} "
                                f"δ={[str(x) for x in v.delta]} ε={v.eps} ws={v.ws}")
        self.unknown.append(f"{self.oid}: a violation was found with an algebraic model that no nearby rational "
                            "point replays")
        return None


def _clamp_ws(plant, mode, ws):
    edges = plant.edges_from(mode)
    out = {}
    for (ci, ei), w in ws.items():
        amap = plant.maps[edges[ei].map]
        if amap.E is None or not w:
            out[(ci, ei)] = list(w)
        else:
            out[(ci, ei)] = [min(max(x, lo), hi) for x, lo, hi in zip(w, amap.W.lo, amap.W.hi)]
    return out


def _route(eng: _Engine) -> str:
    if eng.norm == "2":
        return ROUTE_NRA
    if eng.queries:
        return ROUTE_LRA
    return ROUTE_ONE if eng.norm == "1" else ROUTE_INF


def _result(eng: _Engine, oid, ref, cex, seconds, groups) -> Result:
    verdict = VIOLATED if cex else (UNKNOWN if eng.unknown else HOLDS)
    return Result(oid, ref, "", verdict, seconds, eng.queries, "explicit", _route(eng), cex,
                  "; ".join(eng.unknown[:3]),
                  details={"cells": eng.grid.ncells, "groups": groups, "distinct_signatures": len(eng.single_cache) + len(eng.joint_cache),
                           "epsilon_range": [str(eng.lo), None if eng.hi is None else str(eng.hi)]},
                  smt2=eng.smt2)


# =================================================================== Def. 3 step
def _acasr_groups(eng: _Engine):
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
            succ = _succ_table(grid, mi, j)
            cands = [_Cand(ui, j, tuple(u), rel.lam * rm.d(uhat, u), succ, None) for ui, u in enumerate(cu)]
            yield mi, j, succ.enabled, cands


def explicit_acasr_step(ctx: CheckContext, role: str = "c", *, kappa=None, eps_max=None,
                        oid: str = "c.acasr.step", pairs=None) -> Result:
    """Def. 3, cond. 2 for R(ε) from Ŝ to S, decided per cell (see the module docstring);
    the same semantics and arguments as :func:`.relation_checks.acasr_step`.

    ``pairs`` restricts the condition to some (state, input) pairs of Ŝ: a dict
    ``{(mode index, input index): bool mask over the cells}`` (absent keys: no cell).  This
    is Thm. 1's condition on the composed system S_C (:mod:`.state_feedback`)."""
    eng = _Engine(ctx, role, kappa, eps_max, oid)
    cex = None
    groups = 0
    with Timer() as tm:
        for mi, j, cells, cands in _acasr_groups(eng):
            mode = eng.plant.modes[mi]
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
            v = eng.check_group(mi, cells, cands)
            if v is None:
                continue
            cu = [c.u for c in cands]

            def replay(k, xi, eps, ws, _mode=mode, _j=j, _cu=cu):
                return replay_acasr_step(eng.rm, _mode, _j, list(k), list(xi), eps,
                                         _clamp_ws(eng.plant, _mode, ws), _cu, eng.kappa)
            cex = eng.witness(v, replay)
            if cex is not None:
                break
    return _result(eng, oid, "Def. 3, cond. 2", cex, tm.seconds, groups)


# =================================================================== Def. 2 step
def explicit_acsr_step(ctx: CheckContext, role: str = "o", *, kappa=None, eps_max=None,
                       oid: str = "o.acsr.step") -> Result:
    """Def. 2, cond. 2 for Ř(ε) from S to Š, decided per cell (see the module docstring);
    the same semantics and arguments as :func:`.relation_checks.acsr_step`."""
    eng = _Engine(ctx, role, kappa, eps_max, oid)
    cex = None
    groups = 0
    with Timer() as tm:
        for mi, ui, cells, cands, u in _acsr_groups(eng):
            mode = eng.plant.modes[mi]
            if cands is None:
                eng.unknown.append("a plant input box is not supported by the explicit engine (Def. 2)")
                break
            groups += 1
            v = eng.check_group(mi, cells, cands)
            if v is None:
                continue

            def replay(k, xi, eps, ws, _mode=mode, _u=u):
                return replay_acsr_step(eng.rm, _mode, _u, list(k), list(xi), eps,
                                        _clamp_ws(eng.plant, _mode, ws), eng.kappa)
            cex = eng.witness(v, replay)
            if cex is not None:
                break
    return _result(eng, oid, "Def. 2, cond. 2", cex, tm.seconds, groups)


def _acsr_groups(eng: _Engine):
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
                    tables[(mi, j)] = _succ_table(grid, mi, j)
                succ = tables[(mi, j)]
                cands.append(_Cand(ci, j, tuple(u), rel.lam * rm.d(u, uc), succ, ~succ.enabled))
            yield mi, ui, np.ones(N, dtype=bool), cands, tuple(u)


# ============================================================== tightest κ (∞-norm)
def explicit_tightest_kappa(ctx: CheckContext, role: str) -> tuple[Fraction | None, bool, Fraction]:
    """The smallest κ for which the step condition (Def. 3 for an acASR, Def. 2 for an
    acSR; the initial condition is not part of it) holds for every ε ≥ κ with the claimed
    β, in closed form for the ∞-norm.

    One (cell, edge, coordinate) piece p holds iff, for every ε in the range,
    ``W_i(|r_i − m_i| + h_i + a_i ρ(ε)) ≤ ρ(κ + βε + λd)`` with ρ(x) = scale·x + offset.
    For scale > 0 divide by scale: ``A_p + G_p ε ≤ κ + βε`` with
    ``A_p = (W_i(|r_i − m_i| + h_i + a_i·offset) − offset)/scale − λd`` and ``G_p = W_i a_i``,
    for every ε ≥ ε_lo(κ) = max(κ, ε0) (ε0 = −offset/scale: ρ(ε) ≥ 0).  It fails for every κ
    when ``G_p > β``; otherwise its left end decides: ``κ ≥ A_p / (1 + β − G_p)`` (when that
    is ≥ ε0) or ``κ ≥ A_p − (β − G_p) ε0``.  Per (mode, input, edge, coordinate) only the
    cell maximising ``|r_i − m_i|`` matters.  (For scale = 0 the radius is the constant
    offset: each piece holds for every κ or for none.)

    Returns ``(κ*, attained, smallest β)``: κ* = max(0, max_p threshold_p) (attained: the
    conditions are closed, so κ* itself holds); ``None`` (attained False) when no κ works
    for the claimed β (some G_p > β, or a cell fails for every κ: a disabled matched input,
    no matched input, no successor in a target mode); smallest β = max(0, max_p G_p), the
    smallest β for which the slopes allow some κ.  Raises :class:`ExplicitUnsupported` for
    other norms and shapes (several matched inputs, several successors in a target mode,
    plant input boxes for Def. 2).
    """
    eng = _Engine(ctx, role, Fraction(0), None, "tightest")
    if eng.norm != "inf":
        raise ExplicitUnsupported(f"tightest κ in closed form needs the ∞-norm (relation {role} uses {eng.norm})")
    rel, W, n, N = eng.rel, eng.W, eng.lat.n, eng.grid.ncells
    sc, off, beta = rel.scale, rel.offset, rel.beta
    if sc < 0:
        raise ExplicitUnsupported("tightest κ needs a non-negative radius scale")
    if sc == 0 and off < 0:
        return Fraction(0), True, Fraction(0)       # no state is ever related
    eps0 = -off / sc if sc > 0 else None
    if rel.kind == "acASR":
        groups = [(mi, cells, cands) for mi, j, cells, cands in _acasr_groups(eng)]
    else:
        groups = [(mi, cells, cands) for mi, ui, cells, cands, u in _acsr_groups(eng)]
    always = False
    pieces = []          # (W_i(max|r_i − m_i| + h_i + a_i·offset), W_i a_i, λd)
    for mi, cells, cands in groups:
        if cands is None:
            raise ExplicitUnsupported("plant input boxes are not supported")
        if not cells.any():
            continue
        if not cands:
            always = True
            continue
        if len(cands) > 1:
            raise ExplicitUnsupported("several matched inputs: no closed form")
        c = cands[0]
        live = cells.copy()
        if c.disabled is not None:
            if (cells & c.disabled).any():
                always = True
            live &= ~c.disabled
        for e in eng.plant.edges_from(eng.plant.modes[mi]):
            t = eng.plant.modes.index(e.target)
            cnt = c.succ.count(t, N)
            if (live & (cnt == 0)).any():
                always = True
            if (live & (cnt >= 2)).any():
                raise ExplicitUnsupported("several abstract successors in one target mode: no closed form")
            pc, ps = c.succ.pairs.get(t, (np.zeros(0, np.int64), np.zeros(0, np.int64)))
            keep = live[pc]
            pc, ps = pc[keep], ps[keep]
            if len(pc) == 0:
                continue
            amap = eng.plant.maps[e.map]
            k = [kg[pc] for kg in eng.kgrid]
            kp = eng.kp_of(ps)
            for i in range(n):
                a_i = sum((abs(amap.A[i][j]) / W[j] for j in range(n)), Fraction(0))
                m_i, h_i = _w_mid_half(amap, i)
                R, D = _residual_ints(eng.lat, amap, c.u, k, kp, i, shift=m_i)
                rmax = Fraction(int(np.max(np.abs(R))), D)
                pieces.append((W[i] * (rmax + h_i + a_i * off), W[i] * a_i, c.lamd))
    if sc == 0:        # radius ≡ offset: a piece holds for every κ or for none
        ok = not always and all(lhs <= off for lhs, _, _ in pieces)
        return (Fraction(0), True, Fraction(0)) if ok else (None, False, Fraction(0))
    smallest_beta = max([Fraction(0)] + [g for _, g, _ in pieces])
    if always or any(g > beta for _, g, _ in pieces):
        return None, False, smallest_beta
    kstar = Fraction(0)
    for lhs, G_p, lamd in pieces:
        A_p = (lhs - off) / sc - lamd
        c2 = A_p / (1 + beta - G_p)
        t = c2 if (eps0 is None or c2 >= eps0) else A_p - (beta - G_p) * eps0
        kstar = max(kstar, t)
    return kstar, True, smallest_beta
