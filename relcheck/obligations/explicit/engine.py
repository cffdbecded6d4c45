"""The per-group checker of the explicit engine: is there a cell of a (mode, input) group,
a plant state ξ and an ε at which every matched input fails?

The quantifier order is the one of the definitions (see the package docstring); one group
is one (mode m, abstract input û) of Def. 3 or one (mode m, plant input u) of Def. 2, and
its candidates are the matched inputs (∃u resp. ∃ǔ).  :meth:`Engine.check_group` decides,
in this order:

1. **expanding maps**: when ε is unbounded and ‖W A_e W⁻¹‖ > β for an edge of the mode,
   every cell fails for a large ε along an exact expanding direction
   (:mod:`.expanding`);
2. **failures that do not depend on ξ**, read off the tables: a matched abstract input
   disabled at the cell (Def. 2), no matched input, no abstract successor in a target
   mode (drop semantics);
3. **one successor at a time** (:meth:`Engine.pair_status`): the closed form of the
   weighted ∞-norm (:mod:`.closed_inf`), of a polyhedral ∞-norm or an enclosed map
   (:mod:`.closed_poly`), the vertex enumeration of the 1-norm (:mod:`.closed_one`), the
   exact NRA query of the 2-norm (:mod:`.closed_two`), per distinct residual;
4. **several successors in one target mode, several matched inputs**: a cell is cleared
   exactly when one successor (one input) covers alone; the rest is decided per distinct
   residual signature by a real-only query (:mod:`.joint`).
"""
from __future__ import annotations

from fractions import Fraction

import numpy as np

from ...model.errors import InternalError
from ...smt import query as smt
from ..context import CheckContext
from . import closed_inf, closed_one, closed_poly, closed_two, joint
from .expanding import expanding, expanding_poly
from .errors import ExplicitUnsupported
from .records import FAIL, PASS, UNK, Cand, Violation
from .tables import residual_ints, unique_rows, w_any

_NO_PAIRS = (np.zeros(0, np.int64), np.zeros(0, np.int64))
EXACT_TRIES = 3      # cells re-asked with the exact enclosure bound when a relaxed witness fails


class Engine:
    """The state of one explicit check: the relation, the ε range, the caches of the
    decided residuals and signatures, the query count and the unknown reasons."""

    def __init__(self, ctx: CheckContext, role: str, kappa, eps_max, oid: str):
        self.ctx, self.oid = ctx, oid
        self.rm = ctx.relation(role)
        self.grid, self.plant, self.rel = self.rm.grid, self.rm.plant, self.rm.rel
        self.lat = self.grid.lattice
        self.kappa = self.rel.kappa if kappa is None else Fraction(kappa)
        self.eps_max = None if eps_max is None else Fraction(eps_max)
        self.W = self.rm.weights if self.rm.norm.diagonal else None
        self.norm = self.rel.norm
        self.kgrid = self.lat.k_grid()
        self.queries = 0
        self.unknown: list[str] = []
        self.single_cache: dict = {}
        self.joint_cache: dict = {}
        self.slope_cache: dict = {}
        self.row_cache: dict = {}
        # an ∞-type norm that is not weighted, or an enclosed map: the closed form of
        # :mod:`.closed_poly` (weighted norms of exact maps keep :mod:`.closed_inf`)
        self.generic = self.norm == "inf" and (not self.rm.norm.diagonal or any(
            m.radius is not None for m in self.plant.maps.values()))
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
        """The lattice point of cell number ``cell``."""
        return self.lat.point(self.lat.k_of(cell))

    def kp_of(self, cells):
        """The lattice indices of the cell numbers ``cells``, one int64 array per axis."""
        idx = np.unravel_index(np.asarray(cells, dtype=np.int64), self.lat.shape)
        return [ix.astype(np.int64) + lo for ix, lo in zip(idx, self.lat.k_lo)]

    def endpoints(self):
        """The ends of the ε range to check: [lo] when it is a point or unbounded, else [lo, hi]."""
        return [self.lo] if self.hi is None or self.hi == self.lo else [self.lo, self.hi]

    def zero(self):
        """The zero vector of the state dimension."""
        return [Fraction(0)] * self.lat.n

    def check(self, q):
        """Check one real-only query; record its text and an unknown answer's reason."""
        st = q.check()
        if self.ctx.options.keep_smt2:
            self.smt2.append(q.to_smt2())
        if st == smt.UNKNOWN:
            self.unknown.append(f"{q.name}: {q.reason}")
        return st

    # --------------------------------------------------------------- one group
    def edges_of(self, mi: int, cands) -> tuple:
        """The plant's edges from mode ``mi`` under the candidates' plant inputs: one set
        for every candidate (a switched plant whose matched inputs run different dynamics
        in one group is left to the symbolic engine)."""
        mode = self.plant.modes[mi]
        sets = {self.plant.edges_from(mode, c.u) for c in cands} or {self.plant.edges_from(mode)}
        if len(sets) > 1:
            raise ExplicitUnsupported("matched inputs with different guarded dynamics in one group")
        return next(iter(sets))

    def check_group(self, mi: int, cells: np.ndarray, cands: list[Cand]) -> Violation | None:
        """Is there a cell of ``cells`` (bool mask), ξ and ε at which every candidate fails?"""
        if self.empty or not cells.any():
            return None
        if not cands:
            return Violation(int(np.flatnonzero(cells)[0]), self.zero(), self.lo, {})
        edges = self.edges_of(mi, cands)
        tgt = [self.plant.modes.index(e.target) for e in edges]
        # an expanding edge (‖W A W⁻¹‖ > β) and ε unbounded: every cell fails for a large ε
        # along the expanding direction, whatever the matched input and its successors
        if self.hi is None:
            for ei, e in enumerate(edges):
                v = self._expanding(cells, cands, ei, e)
                if v is not None:
                    return v
        trivial, trivial_ws = self.trivial_failures(cells, cands, tgt)
        all_trivial = cells & np.logical_and.reduce(trivial)
        if all_trivial.any():
            cell = int(np.flatnonzero(all_trivial)[0])
            return Violation(cell, self.zero(), self.lo, self._trivial_ws(cands, trivial_ws, edges, cell))
        v, covered = self._covered(cells, cands, trivial, edges, tgt)
        if v is not None:
            return v
        if len(cands) == 1:
            return self._rest_one(mi, cells, cands[0], trivial[0], edges, tgt)
        return self._rest_joint(mi, cells, cands, trivial, trivial_ws, covered, edges, tgt)

    def _expanding(self, cells, cands, ei, e) -> Violation | None:
        """A violation along the expanding direction of edge ``e``'s map (ε unbounded), or
        None.  Under the enclosure's relaxation alone (the exact map does not expand) the
        group is undecided: :class:`ExplicitUnsupported`."""
        amap = self.plant.maps[e.map]
        ws = {(c.idx, ei): w_any(amap) for c in cands}
        cell = int(np.flatnonzero(cells)[0])
        if not self.generic:
            u = expanding(self, e.map, amap)
            return Violation(cell, self.zero(), self.lo, ws, direction=u) if isinstance(u, list) else None
        got = expanding_poly(self, e.map, amap)
        if got == "relaxed":
            raise ExplicitUnsupported(f"the map {e.map} expands only under the enclosure's linear relaxation "
                                      "(its exact growth is ≤ β < the relaxed one): undecided")
        if got is None:
            return None
        direction, sig = got
        dsign = {(c.idx, ei): (sig, e.map, c.u) for c in cands} if amap.radius is not None else {}
        return Violation(cell, self.zero(), self.lo, ws, direction=direction, dsign=dsign)

    def trivial_failures(self, cells, cands, tgt):
        """Failures that do not depend on ξ, per candidate: a bool (N,) mask (a disabled
        candidate, a target mode without successor) and the failing edge (−1: none)."""
        N = self.grid.ncells
        trivial, trivial_ws = [], []
        for c in cands:
            tr = np.zeros(N, dtype=bool) if c.disabled is None else c.disabled.copy()
            tw = np.full(N, -1, dtype=np.int64)
            for ei in range(len(tgt)):
                none = cells & ~tr & (c.succ.count(tgt[ei], N) == 0)
                tw[none] = ei
                tr |= none
            trivial.append(tr)
            trivial_ws.append(tw)
        return trivial, trivial_ws

    def _trivial_ws(self, cands, trivial_ws, edges, cell):
        ws = {}
        for c, tw in zip(cands, trivial_ws):
            if tw[cell] >= 0:
                ws[(c.idx, int(tw[cell]))] = w_any(self.plant.maps[edges[int(tw[cell])].map])
        return ws

    def _covered(self, cells, cands, trivial, edges, tgt):
        """Per (candidate, edge): does some single successor cover the whole reachable set?
        Returns (a violation of a single candidate with one successor, or None; per
        candidate a bool (N,): every edge is covered by one successor)."""
        N = self.grid.ncells
        covered = []
        for c, tr in zip(cands, trivial):
            live = cells & ~tr
            cov = live.copy()
            for ei, e in enumerate(edges):
                t = tgt[ei]
                pc, ps = c.succ.pairs.get(t, _NO_PAIRS)
                keep = live[pc]
                pc, ps = pc[keep], ps[keep]
                cnt = c.succ.count(t, N)[pc]
                status, witness = self.pair_status(c, ei, e, pc, ps, eager=(cnt == 1) if len(cands) == 1 else None)
                if len(cands) == 1:
                    bad = np.flatnonzero((status == FAIL) & (cnt == 1))
                    if len(bad):
                        if not hasattr(witness, "order"):
                            return witness(int(bad[0])), covered
                        order = witness.order(bad)
                        v = witness(order[0])
                        v.more = [witness(p) for p in order[1:]]
                        if v.relaxed:        # then the exact enclosure bound at a few cells
                            v.more += [self._exact_pair(c, ei, e, int(pc[p]), int(ps[p])) for p in order[:EXACT_TRIES]]
                        return v, covered
                ok = np.zeros(N, dtype=bool)
                ok[pc[status == PASS]] = True
                cov &= ok
            covered.append(cov)
        return None, covered

    def _exact_pair(self, c, ei, e, cell, succ):
        """A deferred query for one (cell, successor) pair of an enclosed map with the
        enclosure term's exact bound at the cell (:func:`.joint.at_cell`)."""
        amap = self.plant.maps[e.map]
        r = tuple(s - x for s, x in zip(self.point(succ), amap.apply(self.point(cell), c.u)))
        clauses = ((c.idx, self.kappa + c.lamd, (self.opt(ei, e, (r,), c),)),)
        return lambda: joint.at_cell(self, clauses, cell, {})

    def _rest_one(self, mi, cells, c, trivial, edges, tgt):
        """One candidate: the edges with several successors in the target mode, none
        covering alone, per distinct residual set."""
        N = self.grid.ncells
        live = cells & ~trivial
        for ei, e in enumerate(edges):
            t = tgt[ei]
            cnt = c.succ.count(t, N)
            several = live & (cnt >= 2)
            if not several.any():
                continue
            todo = np.flatnonzero(several & ~self._edge_covered(c, ei, e, t, live))
            if len(todo) == 0:
                continue
            groups: dict = {}
            for cell in todo:
                res = self.residual_set(mi, int(cell), c, e, t)
                groups.setdefault(res, int(cell))
            for res, cell in groups.items():
                v = joint.joint(self, ((c.idx, self.kappa + c.lamd, (self.opt(ei, e, res, c),)),), cell, {})
                if v is not None:
                    return v
        return None

    def _rest_joint(self, mi, cells, cands, trivial, trivial_ws, covered, edges, tgt):
        """Several candidates (ξ is shared by all of them: ∃ξ ∀u fail_u(ξ)): the cells that
        no candidate covers alone, per distinct residual signature."""
        todo = np.flatnonzero(cells & ~np.logical_or.reduce(covered))
        groups = {}
        for cell in todo:
            cell = int(cell)
            clauses, ws0 = [], {}
            for c, tr, tw in zip(cands, trivial, trivial_ws):
                if tr[cell]:
                    if tw[cell] >= 0:
                        ws0[(c.idx, int(tw[cell]))] = w_any(self.plant.maps[edges[int(tw[cell])].map])
                    continue
                opts = tuple(self.opt(ei, e, self.residual_set(mi, cell, c, e, tgt[ei]), c) for ei, e in enumerate(edges))
                clauses.append((c.idx, self.kappa + c.lamd, opts))
            groups.setdefault(tuple(clauses), (cell, ws0))
        for key, (cell, ws0) in groups.items():
            v = joint.joint(self, key, cell, ws0)
            if v is not None:
                return v
        return None

    def _edge_covered(self, c, ei, e, t, live):
        N = self.grid.ncells
        pc, ps = c.succ.pairs.get(t, _NO_PAIRS)
        keep = live[pc]
        status, _ = self.pair_status(c, ei, e, pc[keep], ps[keep])
        ok = np.zeros(N, dtype=bool)
        ok[pc[keep][status == PASS]] = True
        return ok

    def opt(self, ei, e, res, c) -> tuple:
        """One edge of a signature's clause: (edge index, map name, residuals, the plant
        input for an enclosed map's term d, else None: exact maps keep sharing signatures
        across inputs)."""
        return ei, e.map, res, (c.u if self.plant.maps[e.map].radius is not None else None)

    def residual_set(self, mi, cell, c, e, t):
        """The exact residuals of the abstract successors of ``cell`` in target mode ``t``."""
        amap = self.plant.maps[e.map]
        N = self.grid.ncells
        xh = self.point(cell)
        xp = amap.apply(xh, c.u)
        succ = sorted(int(x) % N for x in self.grid.system.post(mi * N + cell, c.j) if int(x) // N == t)
        return tuple(sorted(tuple(s - x for s, x in zip(self.point(sc), xp)) for sc in succ))

    # ----------------------------------------------- one successor at a time
    def pair_status(self, c: Cand, ei, e, pc, ps, eager=None):
        """For each transition pair (cell, s): can the plant successor along ``e`` leave the
        ball of s alone (∃ε ∃ξ ∃w)?  Status array (PASS/FAIL/UNK) and a witness maker.
        ``eager`` (bool per pair): stop at the first failing pair among these (the rest is
        left UNK), because that failure is already a violation."""
        amap = self.plant.maps[e.map]
        if len(pc) == 0:
            return np.zeros(0, dtype=np.int64), None
        k = [kg[pc] for kg in self.kgrid]
        kp = self.kp_of(ps)
        if self.generic:
            return closed_poly.pairs_poly(self, c, ei, e.map, amap, pc, k, kp)
        if self.norm == "inf":
            return closed_inf.pairs_inf(self, c, ei, amap, pc, k, kp)
        cols = [residual_ints(self.lat, amap, c.u, k, kp, i) for i in range(self.lat.n)]
        Ds = [D for _, D in cols]
        rows, inv = unique_rows([R for R, _ in cols])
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
                self.single_cache[key] = self.single(e.map, amap, bc, r)
            results[rr] = self.single_cache[key]
            if stop_rows is not None and stop_rows[rr] and results[rr] not in (None, "unknown"):
                break
        st_rows = np.array([UNK if x == "unknown" else PASS if x is None else FAIL for x in results],
                           dtype=np.int64)
        status = st_rows[inv]

        def witness(pos):
            delta, eps, w, exact = results[int(inv[pos])]
            return Violation(int(pc[pos]), delta, eps, {(c.idx, ei): w}, exact)
        return status, witness

    def single(self, mname, amap, bc, r):
        """1- and 2-norm, one successor with residual r: None (never leaves the ball),
        "unknown", or a witness (δ, ε, w, exact).  The sup over (δ, w) is convex in ε (a sup
        of norms of affine functions of ρ(ε)), so ∀ε reduces to the end points of the ε
        range and, when it is unbounded, the sign of the asymptotic slope
        ``scale·‖W A W⁻¹‖ − β``."""
        if self.hi is None and expanding(self, mname, amap) is not None:
            # (check_group reports expanding maps first; here only when the solver could not
            # tell the slope)  ε free: the query decides the single-successor problem exactly
            if self.norm == "1":
                return closed_one.one_norm_far(self, amap, bc, r)
            got = joint.query(self, ((0, bc, ((0, mname, (r,), None),)),))
            if got is None or got == "unknown":
                return got
            return got.delta, got.eps, got.ws[(0, 0)], got.exact
        for eps in self.endpoints():
            if self.norm == "1":
                got = closed_one.one_norm_at(self, amap, bc, r, eps)
            else:
                got = closed_two.two_norm_at(self, amap, bc, r, eps)
            if got is not None:
                return got
        return None

    # ------------------------------------------------------------- witnesses
    def _ds(self, v: Violation, xi, clamp):
        """The enclosure terms of the witness at ξ: the model's values, and d_k = σ_k·(the
        exact bound at ξ, u, w) for the closed forms' sign vectors."""
        ds = {key: list(d) for key, d in v.ds.items()}
        ws = clamp(v.ws)
        for key, (sig, mname, u) in v.dsign.items():
            b = self.plant.maps[mname].radius.bound(xi, u, ws.get(key) or None)
            ds[key] = [s * x for s, x in zip(sig, b)]
        return ds

    def witness(self, v: Violation, replay, clamp=lambda ws: ws, quiet=False):
        """Replay the violation exactly; algebraic models are moved to nearby rationals
        (δ scaled inward, ε clamped to its range, w clamped to W by ``clamp``).  A witness
        of the enclosure's relaxation that does not replay is undecided (an unknown
        reason), never an internal error."""
        xh = self.point(v.cell)
        if v.direction is not None:
            eps = max(self.lo, Fraction(1))
            for _ in range(400):
                xi = tuple(a + self.rho(eps) * b for a, b in zip(xh, v.direction))
                ce = replay(self.lat.k_of(v.cell), xi, eps, {key: list(w) for key, w in v.ws.items()},
                            self._ds(v, xi, clamp))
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
            ce = replay(self.lat.k_of(v.cell), xi, eps, {key: list(w) for key, w in v.ws.items()},
                        self._ds(v, xi, clamp))
            if ce is not None:
                return ce
        for alt in v.more:
            if callable(alt):           # a query at one cell with the exact enclosure bound
                alt = alt()
                if alt is None:
                    continue
            ce = self.witness(alt, replay, clamp, quiet=True)
            if ce is not None:
                return ce
        if v.relaxed:
            if quiet:
                return None
            self.unknown.append(f"{self.oid}: cell {self.lat.k_of(v.cell)} fails only within the enclosure's linear "
                                "relaxation (|ξ_j| ≤ M_j + e_j ρ(ε)), not for the exact sampled plant "
                                "(docs/semantics.md §1.13): undecided")
            return None
        if v.exact:
            raise InternalError(f"{self.oid}: explicit witness does not replay exactly: cell {self.lat.k_of(v.cell)} "
                                f"δ={[str(x) for x in v.delta]} ε={v.eps} ws={v.ws}")
        self.unknown.append(f"{self.oid}: a violation was found with an algebraic model that no nearby rational "
                            "point replays")
        return None
