"""The symbolic observer S̃ (Def. 5, Thm. 2), implementable form (docs/semantics.md §1.6–1.8).

States are non-empty sets of o-abstract states.  The initial state comes from the first
measurement y0.  On o-input ǔ and measurement y', a candidate x̌' ∈ ř(x̌, ǔ) of some
x̌ ∈ x̃ is kept only if some plant state ξ with (ξ, x̌) ∈ Ř_X(ε*) has, under a plant input
matched to ǔ, a successor x' with (x', x̌') ∈ Ř_X(κ' + β'ε* + λ'ď) and H(x') = y' — as in
the proof of Thm. 2.  ε* = (κ' + λ' ď_max)/(1 − β') is the top of the band the error
bound can reach from ε0 = κ' (§1.8); each test is an exact LRA query.  No output
condition is needed.  Built on the fly, reachable part only, with a state cap.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from fractions import Fraction

from ..encode.output import level_terms, measures
from ..encode.plant import input_box, input_matched, successor
from ..model.errors import LimitExceeded
from ..smt import query as smt
from .outputs import plant_output
from .relations import RelationModel


def max_d(rm: RelationModel, first_inputs, second_inputs) -> Fraction:
    """Largest d(u1, u2) over matched pairs (for the band)."""
    if rm.rel.d.scale == 0:
        return rm.rel.d.offset
    best = Fraction(0)
    if first_inputs is None:   # box plant inputs with the nearest matching: half the largest gap
        vals = sorted(v[0] for v in second_inputs)
        box = rm.plant.inputs.box
        gaps = [(b - a) / 2 for a, b in zip(vals, vals[1:])] + [vals[0] - box.lo[0], box.hi[0] - vals[-1]]
        return rm.rel.d.scale * max(gaps + [Fraction(0)]) + rm.rel.d.offset
    for u in first_inputs:
        for v in rm.candidates(rm.plant.modes[0], u, second_inputs):
            best = max(best, rm.d(u, v))
    return best


def band_top(rm: RelationModel, dmax: Fraction) -> Fraction:
    """The top of the ε band, (κ + λ·d_max)/(1 − β) for the largest d over matched inputs
    ``dmax`` (docs/semantics.md §1.8)."""
    return (rm.rel.kappa + rm.rel.lam * dmax) / (1 - rm.rel.beta)


def output_range(plant, mode, centre, radius_per_axis):
    """All outputs H can take on the box ``centre ± radius`` (an over-approximation)."""
    out = plant.outputs[mode]
    if out.kind == "constant":
        return [tuple(out.value)]
    ranges = []
    for row in out.C:
        c = sum((a * x for a, x in zip(row, centre)), Fraction(0))
        r = sum((abs(a) * rr for a, rr in zip(row, radius_per_axis)), Fraction(0))
        lo = math.floor((c - r) / out.step) - 1
        hi = math.ceil((c + r) / out.step) + 1
        ranges.append([out.step * k for k in range(lo, hi + 1)])
    import itertools
    return [tuple(p) for p in itertools.product(*ranges)]


def smt_output_is(q, plant, mode, x_terms, y, tag=None):
    """Formula ``H_mode(x) = y`` (the interval form, relcheck.encode.output.measures)."""
    out = plant.outputs[mode]
    return measures(out, level_terms(out, x_terms) if out.kind == "quantized" else [], y)


def initial_related(rm: RelationModel, s, q) -> dict:
    """For the plant initial entry ``s`` (a point or a box): ``{y0: Ŝ/Š state ids}``, the
    abstract initial states of ``rm``'s grid related at level κ to some x0 ∈ s with
    H(x0) = y0 (Thm. 2's proof, item 1, for Ř; the same for R and the controller's
    candidates).  A box is decided exactly by one small query per (abstract initial
    state, measurement the ball can give)."""
    plant, grid = rm.plant, rm.grid
    r = rm.radius(rm.rel.kappa)
    out: dict = {}
    xs = None
    for mode, pt in grid.spec.initial:
        if mode != s.mode:
            continue
        sid = grid.state_id(mode, grid.lattice.round_point(pt))
        if s.point is not None:
            if rm.within(s.point, pt, r):
                out.setdefault(plant_output(plant, mode, s.point), set()).add(sid)
            continue
        if xs is None:
            xs = [q.real(f"ini_x{i}") for i in range(plant.n)]
            box = [q.And(x >= q.const(lo), x <= q.const(hi)) for x, lo, hi in zip(xs, s.box.lo, s.box.hi)]
        near = rm.smt_within(q, xs, [q.const(c) for c in pt], q.const(r))
        for y in output_range(plant, mode, pt, [r * e for e in rm.norm.extent]):
            res = q.feasible(*box, near, smt_output_is(q, plant, mode, xs, y, "ini"))
            if res == smt.UNKNOWN:
                raise LimitExceeded(f"initial-state query undecided: {q.reason}")
            if res == smt.SAT:
                out.setdefault(y, set()).add(sid)
    return out


@dataclass
class Observer:
    """The reachable implementable observer."""

    rm: RelationModel
    eps_star: Fraction
    cap: int
    beliefs: list = field(default_factory=list)        # id -> frozenset of o-state ids
    index: dict = field(default_factory=dict)
    initial: dict = field(default_factory=dict)        # y0 -> id
    trans: dict = field(default_factory=dict)          # (id, o-input j) -> {y': id}
    queries: int = 0
    seconds: float = 0.0

    def __post_init__(self):
        self.q = smt.Scratch("observer-filter", timeout_ms=60_000, expect=smt.SAT)
        self._cache = {}
        self._lp_memo: dict = {}       # rows shared by the LPs of one (map, input, mode, measurement)
        self._inputs_for: dict = {}

    @property
    def grid(self):
        """The o-abstraction Š."""
        return self.rm.grid

    def intern(self, belief: frozenset) -> int:
        """The id of the observer state ``belief`` (a new id when first seen; more than the cap
        is a :class:`LimitExceeded`)."""
        if belief not in self.index:
            if len(self.beliefs) >= self.cap:
                raise LimitExceeded(f"observer state cap exceeded: more than {self.cap} reachable observer states "
                                    f"(controller.observer_cap = {self.cap}); raise the cap in the design or coarsen the o-abstraction")
            self.index[belief] = len(self.beliefs)
            self.beliefs.append(belief)
        return self.index[belief]

    # -- Def. 5 / proof of Thm. 2, item 1: x̃0 = {x̌0 : ∃x0 ∈ X0: H(x0) = y0 ∧ (x0, x̌0) ∈ Ř_X(κ')}
    def initial_beliefs(self) -> dict:
        """``{y0: observer id}``: x̃0(y0) for each first measurement y0, the o-states related
        at κ' to a plant initial state that measures y0 (Def. 5; proof of Thm. 2, item 1)."""
        if self.initial:
            return self.initial
        rm, plant = self.rm, self.rm.plant
        by_y: dict = {}
        for s in plant.initial:
            for y0, sids in initial_related(rm, s, self.q).items():
                by_y.setdefault(y0, set()).update(sids)
        for y0, b in sorted(by_y.items()):
            self.initial[y0] = self.intern(frozenset(b))
        return self.initial

    def plant_inputs_for(self, j):
        """Plant inputs matched to the o-input j (finite list, or None for a box cell)."""
        got = self._inputs_for.get(j, False)
        if got is False:
            plant = self.rm.plant
            uc = self.grid.inputs[j]
            got = self._inputs_for[j] = [u for u in plant.inputs.values if tuple(uc) in
                                         map(tuple, self.rm.candidates(plant.modes[0], u, self.grid.inputs))] \
                if plant.inputs.kind == "finite" else None
        return got

    def _u_terms(self, q, j, tag):
        """Symbolic plant input matched to o-input j (box case) or None."""
        uv, cons = input_box(q, self.rm.plant.inputs.box, f"{tag}_u")
        cons.append(input_matched(self.rm, uv, self.grid.inputs[j], self.grid.inputs))
        return uv, q.And(*cons)

    def consistent(self, src_sid, edge, dst_sid, j, y) -> bool:
        """∃ξ, u, w: (ξ, x̌) ∈ Ř_X(ε*), x' = A_e ξ + B_e u + c + E w, (x', x̌') ∈ Ř_X(κ'+β'ε*+λ'ď), H(x') = y."""
        key = (src_sid, edge, dst_sid, j, y)
        if key in self._cache:
            return self._cache[key]
        rm, plant, grid, q = self.rm, self.rm.plant, self.grid, self.q
        m, k = grid.state_of(src_sid)
        m2, k2 = grid.state_of(dst_sid)
        xc, xc2 = grid.lattice.point(k), grid.lattice.point(k2)
        uc = grid.inputs[j]
        ok = False
        us = self.plant_inputs_for(j)
        if rm.rel.norm == "inf" and (us is not None or len(uc) == 1):
            # exact LP route (relcheck.smt.lp); the successor radius uses the largest ď of the
            # matched inputs (a superset filter, sound for Thm. 2, which is checked)
            from .consistency import consistent_inf, nearest_cell
            w = rm.norm
            r_now = rm.radius(self.eps_star)
            cells = [(tuple(u), None) for u in us if edge.enabled(u)] if us is not None else \
                [(None, nearest_cell(rm, uc, grid.inputs, plant.inputs.box) if rm.rel.matching.kind == "nearest"
                  else [(uc[0], uc[0], False)])]
            decided = True
            for u, cell in cells:
                dmax = rm.d(u, uc) if u is not None else max_d(rm, None, grid.inputs)
                r_next = rm.radius(rm.rel.kappa + rm.rel.beta * self.eps_star + rm.rel.lam * dmax)
                self.queries += 1
                res = consistent_inf(plant, plant.maps[edge.map], u, [(w, xc, r_now)], [(w, xc2, r_next)], m2, y, cell,
                                     memo=self._lp_memo)
                if res is None:        # elimination too large: decide by SMT below
                    decided = False
                    break
                if res:
                    ok = True
                    break
            if decided:
                self._cache[key] = ok
                return ok
        options = [(list(u), None) for u in us if edge.enabled(u)] if us is not None else [None]
        for opt in options:
            tag = f"f{self.queries}"
            xi = [q.real(f"{tag}_xi{i}") for i in range(plant.n)]
            if opt is None:
                u_terms, ucons = self._u_terms(q, j, tag)
            else:
                u_terms, ucons = opt[0], q.true()
            succ = successor(q, plant.maps[edge.map], xi, u_terms, tag)
            xp = succ.terms
            bound = q.const(rm.rel.kappa) + q.const(rm.rel.beta * self.eps_star) + q.const(rm.rel.lam) * rm.smt_d(q, u_terms, uc)
            self.queries += 1
            r = q.feasible(*succ.bounds, ucons, rm.smt_within(q, xi, [q.const(c) for c in xc], q.const(rm.radius(self.eps_star))),
                           rm.smt_within(q, xp, [q.const(c) for c in xc2], q.const(rm.rel.scale) * bound + q.const(rm.rel.offset)),
                           smt_output_is(q, plant, m2, xp, y, tag))
            if r == smt.UNKNOWN:
                raise LimitExceeded(f"observer filter query undecided: {q.reason}")
            if r == smt.SAT:
                ok = True
                break
        self._cache[key] = ok
        return ok

    def successors(self, bid: int, j: int) -> dict:
        """r̃(x̃, ǔ) split by measurement: {y': x̃'} (only non-empty x̃')."""
        if (bid, j) in self.trans:
            return self.trans[(bid, j)]
        import time
        t0 = time.perf_counter()
        rm, plant, grid = self.rm, self.rm.plant, self.grid
        lat = grid.lattice
        by_y: dict = {}
        r_next = rm.radius(rm.rel.kappa + rm.rel.beta * self.eps_star + rm.rel.lam * max_d(rm, plant.inputs.values if plant.inputs.kind == "finite" else None, grid.inputs))
        for sid in sorted(self.beliefs[bid]):
            if j not in grid.system.enabled(sid):
                continue
            m, k = grid.state_of(sid)
            posts = sorted(map(int, grid.system.post(sid, j)))
            radius_axes = [r_next * e for e in rm.norm.extent]
            for e in plant.edges_from(m):
                # every abstract successor in e's target mode, not only e's own rounding:
                # with several edges into one mode, the plant's successor along e may lie
                # near the abstract successor of another edge
                for dst in posts:
                    m2, k2 = grid.state_of(dst)
                    if m2 != e.target:
                        continue
                    for y in output_range(plant, e.target, lat.point(k2), radius_axes):
                        if dst in by_y.get(y, ()):
                            continue
                        if self.consistent(sid, e, dst, j, y):
                            by_y.setdefault(y, set()).add(dst)
        res = {y: self.intern(frozenset(s)) for y, s in sorted(by_y.items())}
        self.trans[(bid, j)] = res
        self.seconds += time.perf_counter() - t0
        return res

    def explore(self, inputs=None):
        """The reachable observer under all o-inputs (or the given ones)."""
        js = list(range(len(self.grid.inputs))) if inputs is None else inputs
        todo = list(self.initial_beliefs().values())
        seen = set(todo)
        while todo:
            b = todo.pop()
            for j in js:
                for y, b2 in self.successors(b, j).items():
                    if b2 not in seen:
                        seen.add(b2)
                        todo.append(b2)
        return seen

    def close(self, inputs=None):
        """Close the set of observer states under every o-input (from every state known,
        including the refinements made by the controller)."""
        js = list(range(len(self.grid.inputs))) if inputs is None else inputs
        todo = list(range(len(self.beliefs)))
        done = set()
        while todo:
            b = todo.pop()
            if b in done:
                continue
            done.add(b)
            for j in js:
                for b2 in self.successors(b, j).values():
                    if b2 not in done:
                        todo.append(b2)
        return len(self.beliefs)

    def describe(self, bid: int) -> list:
        """The candidates of observer state ``bid`` for a report (mode, index, point)."""
        return [self.grid.describe_state(s) for s in sorted(self.beliefs[bid])]
