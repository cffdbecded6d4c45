"""Sufficient exact tests for the sites of thm4.closed-loop and thm2.observer
(docs/semantics.md §5.2, §5.4): the triangle inequality of Def. 3's proof, applied to the
composed controller and to the observer, and exact probes beyond the band.

thm4 (:class:`SiteBound`).
For a site (controller state q, mode, edge e, plant input u) with the radii ρ(ε) = ε of
both relations, take a related ξ: ‖ξ − x̂‖_c ≤ ε1 for a candidate x̂ and ‖ξ − x̌‖_o ≤ ε2 for
an observer candidate x̌, and x' = A ξ + B u + c + d (d the enclosure term of a sampled
map, |d| ≤ its bound over the band).  For successor candidates x̂', x̌' of q' = δ(q, y'):

    ‖x' − x̂'‖_c ≤ ‖A‖_c ε1 + ‖A x̂ + B u + c − x̂'‖_c + ‖d‖_c =: U_c(ε1)
    ‖x' − x̌'‖_o ≤ ‖A‖_o ε2 + ‖A x̌ + B u + c − x̌'‖_o + ‖d‖_o =: U_o(ε2)

(‖A‖ the induced norm, exact).  thm4's step holds at the site when, for every measurement
y' the successor can give, q' = δ(q, y') exists and some pair (x̂', x̌') of its candidates
has U_c(ε1) ≤ ε1*, U_o(ε2) ≤ ε2* and max(κ, U_c) + max(κ', U_o) ≤ κ+κ' + β_max (ε1 + ε2) +
λ_max d̄ for all ε1 ∈ [κ, ε1*], ε2 ∈ [κ', ε2*]: the left side minus the right is convex in
(ε1, ε2), so the four corners decide it.  The measurements are an exact superset: the
levels the bounding box of x' reaches; a level with no successor must be proved
impossible by the exact consistency LP (relcheck.systems.consistency), else the test
gives up.  The test ignores the measurement's constraint on ξ (a superset again), so it
only ever answers "holds at this site"; every other site is asked as before (SMT), and a
violation is always the SMT query's replayed model.

thm2 (:class:`ObserverBound`), per (observer state x̃, o-input ǔ, plant input u, mode):
‖x' − x̌'‖_o ≤ ‖A‖_o ε + ‖A x̌ + B u + c − x̌'‖_o + ‖d‖_o must be at most κ' + β' ε +
λ' ď(u, ǔ) for ε ∈ {κ', ε2*} (both sides affine in ε), for some candidate x̌' of r̃(x̃, ǔ, y')
and every measurement y' as above.

Beyond the band (:func:`probe_thm4`, :func:`probe_thm2`), where certify reports whether
thm2 and thm4 hold for every ε, a few plant states far out along the axes are replayed
exactly first: a far state measures a level no successor has, and its replay is the
counterexample; when none is one, the SMT queries run as before.
"""
from __future__ import annotations

import math
from fractions import Fraction
from itertools import product


def usable(K, band: bool) -> bool:
    """The test applies: the band, ∞- or 1-type norms, unit radii for both relations."""
    c, o = K.c.rel, K.o.rel
    return band and c.norm in ("inf", "1") and o.norm in ("inf", "1") and \
        (c.scale, c.offset, o.scale, o.offset) == (1, 0, 1, 0)


def usable_observer(obs, band: bool) -> bool:
    """:class:`ObserverBound` applies: the band, an ∞- or 1-type norm, unit radii."""
    rel = obs.rm.rel
    return band and rel.norm in ("inf", "1") and (rel.scale, rel.offset) == (1, 0)


class SiteBound:
    """The test of one controller's sites, with what sites share cached."""

    def __init__(self, K, bmax):
        self.K, self.bmax = K, bmax
        self.c, self.o, self.plant = K.c, K.o, K.c.plant
        self._induced: dict = {}
        self._memo: dict = {}
        self.proved = 0

    def induced(self, rm, amap) -> Fraction:
        """‖A‖ in rm's norm, exact (:meth:`relcheck.encode.norms.Norm.induced`; cached)."""
        key = (id(rm), id(amap))
        if key not in self._induced:
            self._induced[key] = (rm.norm.induced(amap.A), amap)
        return self._induced[key][0]

    def holds(self, qid, mode, xh, xc, u, dterm, e) -> bool:
        """True when thm4's step provably holds at (q, mode, edge e) for every related ξ."""
        K, plant = self.K, self.plant
        amap = plant.maps[e.map]
        if amap.E is not None:
            return False
        pts_c = [self.c.grid.lattice.point(self.c.grid.state_of(s)[1]) for s in xh]
        pts_o = [self.o.grid.lattice.point(self.o.grid.state_of(s)[1]) for s in xc]
        eps1, eps2 = K.eps1, K.eps2
        dmax = self._d_bound(amap, u, pts_c, eps1)
        succ = self._successors(qid, e, amap, u, pts_c, pts_o, eps1, eps2, dmax)
        if succ is None:
            return False
        for xh0, xc0 in product(pts_c, pts_o):
            a_c, a_o = self._affine(self.c, amap, u, xh0, dmax), self._affine(self.o, amap, u, xc0, dmax)
            for hs, os_ in succ:
                if not any(self._pair_ok(a_c, a_o, h, o_, dterm) for h in hs for o_ in os_):
                    return False
        self.proved += 1
        return True

    # ------------------------------------------------------------------ pieces
    def _image(self, amap, u, x0) -> tuple:
        """``A x0 + B u + c``, exact (cached)."""
        key = ("img", id(amap), u, tuple(x0))
        got = self._memo.get(key)
        if got is None:
            got = self._memo[key] = tuple(amap.apply(x0, u))
            self._memo[("map", id(amap))] = amap          # kept alive with its id
        return got

    def _affine(self, rm, amap, u, x0, dmax):
        """``(‖A‖, A x0 + B u + c, ‖d‖ bound, norm)`` of U(ε) = ‖A‖ ε + ‖that − x'‖ + ‖d‖."""
        n = self.plant.n
        dn = Fraction(0) if dmax is None else max(
            (sum((abs(t) * dm for t, dm in zip(row, dmax)), Fraction(0)) for row in rm.norm.rows), default=Fraction(0)) \
            if rm.norm.p == "inf" else sum((rm.norm.value([dm if k == j else 0 for k in range(n)]) for j, dm in enumerate(dmax)),
                                           Fraction(0))
        return self.induced(rm, amap), self._image(amap, u, x0), dn, rm

    def _dist(self, rm, a, b) -> Fraction:
        """``‖a − b‖`` in rm's norm (cached)."""
        key = ("dist", id(rm), a, tuple(b))
        got = self._memo.get(key)
        if got is None:
            got = self._memo[key] = rm.norm.value([x - y for x, y in zip(a, b)])
        return got

    def _pair_ok(self, a_c, a_o, xh2, xc2, dterm) -> bool:
        """U_c, U_o within the band and max over the corners of max(κ, U_c) + max(κ', U_o)
        − β_max (ε1 + ε2) at most κ+κ'+λ_max d̄; the sum separates, so each part's largest
        corner value is taken on its own."""
        vc = self._part(a_c, xh2, self.K.eps1)
        if vc is None:
            return False
        vo = self._part(a_o, xc2, self.K.eps2)
        return vo is not None and vc + vo <= a_c[3].rel.kappa + a_o[3].rel.kappa + dterm

    def _part(self, a, x2, top):
        """max over ε ∈ {κ, top} of max(κ, U(ε)) − β_max ε, or None when U(top) > top."""
        g, img, dn, rm = a
        key = ("part", id(rm), g, img, tuple(x2), dn)     # g: two maps may share an image
        if key in self._memo:
            return self._memo[key]
        k = rm.rel.kappa
        u0 = self._dist(rm, img, x2) + dn                      # U(ε) = g ε + u0
        out = None if g * top + u0 > top else max(max(k, g * e + u0) - self.bmax * e for e in (k, top))
        self._memo[key] = out
        return out

    def _d_bound(self, amap, u, pts_c, eps1, ext=None):
        """``|d_i|`` bounded over the balls of radius ``eps1`` around ``pts_c`` (extent
        ``ext``, default the c-norm's; None: an exact map)."""
        if amap.radius is None:
            return None
        ext = self.c.norm.extent if ext is None else ext
        big = [max(abs(Fraction(p[j])) for p in pts_c) + eps1 * ext[j] for j in range(self.plant.n)]
        return amap.radius.bound(big, u)

    def _successors(self, qid, e, amap, u, pts_c, pts_o, eps1, eps2, dmax):
        """``[(successor c-points, successor o-points)]`` for each measurement y' the edge
        can give (a superset), or None when some y' has no successor or no candidate in
        e's target mode and cannot be excluded exactly."""
        from ..systems.consistency import consistent_inf
        K, plant = self.K, self.plant
        out = []
        for y in self._levels_of(e, amap, u, pts_c, eps1, dmax, self.c.norm.extent):
            q2 = K.trans[qid].get(y)
            hs = os_ = None
            if q2 is not None:
                c2, b2 = K.states[q2]
                hs = [self.c.grid.lattice.point(self.c.grid.state_of(K.sc.states[i])[1]) for i in sorted(c2)
                      if self.c.grid.state_of(K.sc.states[i])[0] == e.target]
                os_ = [self.o.grid.lattice.point(self.o.grid.state_of(x)[1]) for x in sorted(K.observer.beliefs[b2])
                       if self.o.grid.state_of(x)[0] == e.target]
            if hs and os_:
                out.append((hs, os_))
                continue
            # no successor here: the measurement must be impossible for every related ξ
            for pc, po in product(pts_c, pts_o):
                balls = [(self.c.norm, pc, eps1), (self.o.norm, po, eps2)]
                if consistent_inf(plant, amap, tuple(u), balls, [], e.target, y, memo=self._memo) is not False:
                    return None
        return out

    def _levels_of(self, e, amap, u, pts_c, eps1, dmax, ext):
        """The measurements of the successors of the balls of radius ``eps1`` (extent
        ``ext``) around ``pts_c``: the levels of their bounding box (a superset)."""
        out_map = self.plant.outputs[e.target]
        if out_map.kind == "constant":
            return [tuple(out_map.value)]
        n = self.plant.n
        lo = [None] * n
        hi = [None] * n
        for p in pts_c:
            img = self._image(amap, u, p)
            for i in range(n):
                ctr = img[i]
                r = sum((abs(Fraction(amap.A[i][j])) * eps1 * ext[j] for j in range(n)), Fraction(0)) \
                    + (dmax[i] if dmax is not None else 0)
                lo[i] = ctr - r if lo[i] is None else min(lo[i], ctr - r)
                hi[i] = ctr + r if hi[i] is None else max(hi[i], ctr + r)
        axes = []
        for row in out_map.C:
            a = sum((Fraction(x) * (lo[j] if x >= 0 else hi[j]) for j, x in enumerate(row)), Fraction(0))
            b = sum((Fraction(x) * (hi[j] if x >= 0 else lo[j]) for j, x in enumerate(row)), Fraction(0))
            step = Fraction(out_map.step)
            axes.append([step * k for k in range(math.floor(a / step), math.ceil(b / step) + 1)])
        return [tuple(y) for y in product(*axes)]


class ObserverBound(SiteBound):
    """thm2's sites: the observer's own relation Ř with unit radii."""

    def __init__(self, obs):
        self.obs, self.rm, self.plant = obs, obs.rm, obs.rm.plant
        self._induced: dict = {}
        self._memo: dict = {}
        self.proved = 0

    def holds_site(self, b, j, u, mode, xs, succ) -> bool:
        """True when thm2's step provably holds at (x̃ = b, ǔ_j, u, mode) along every edge."""
        rm, plant, grid, top = self.rm, self.plant, self.obs.grid, self.obs.eps_star
        if u is None:
            return False
        u = tuple(u)
        pts = [grid.lattice.point(grid.state_of(s)[1]) for s in xs]
        rel = rm.rel
        extra = rel.kappa + rel.lam * rm.d(u, grid.inputs[j])
        for e in plant.edges_from(mode, u):
            amap = plant.maps[e.map]
            if amap.E is not None:
                return False
            dmax = self._d_bound(amap, u, pts, top, rm.norm.extent)
            g = self.induced(rm, amap)
            dn = self._affine(rm, amap, u, pts[0], dmax)[2]
            for y in self._levels_of(e, amap, u, pts, top, dmax, rm.norm.extent):
                b2 = succ.get(y)
                tgt = [grid.lattice.point(grid.state_of(x)[1]) for x in sorted(self.obs.beliefs[b2])
                       if grid.state_of(x)[0] == e.target] if b2 is not None else []
                if not tgt:
                    if not self._impossible(amap, u, pts, top, e.target, y):
                        return False
                    continue
                for p in pts:
                    img = self._image(amap, u, p)
                    if not any(all(g * eps + self._dist(rm, img, x2) + dn <= extra + rel.beta * eps
                                   for eps in (rel.kappa, top)) for x2 in tgt):
                        return False
        self.proved += 1
        return True

    def _impossible(self, amap, u, pts, top, target, y) -> bool:
        from ..systems.consistency import consistent_inf
        return all(consistent_inf(self.plant, amap, u, [(self.rm.norm, p, top)], [], target, y, memo=self._memo) is False
                   for p in pts)


def _far_points(centre, n, scales):
    """Plant states far out along the axes from ``centre`` (exact)."""
    for s in scales:
        for i in range(n):
            for sign in (1, -1):
                yield [Fraction(c) + (sign * s if k == i else 0) for k, c in enumerate(centre)]


def probe_thm4(K, sites, replay, limit: int = 8):
    """A replayed counterexample of thm4 beyond the band at one of the first ``limit``
    sites, or None.  ``sites``: thm4's (site, edges, T0) in state order; ``replay``:
    thm4's exact replay (band off)."""
    c, o = K.c, K.o
    if "2" in (c.rel.norm, o.rel.norm):
        return None
    scale = max(Fraction(1), K.eps1, K.eps2)
    for n_site, (site, todo, _) in enumerate(sites):
        if n_site >= limit:
            return None
        qid, mode, xh, xc, u, dterm = site
        x0 = c.grid.lattice.point(c.grid.state_of(xh[0])[1])
        xo = o.grid.lattice.point(o.grid.state_of(xc[0])[1])
        for xi in _far_points(x0, c.plant.n, (1000 * scale, 10 ** 6 * scale)):
            e1 = max(c.rel.kappa, c.norm.level(x0, xi, c.rel.scale, c.rel.offset))
            e2 = max(o.rel.kappa, o.norm.level(xi, xo, o.rel.scale, o.rel.offset))
            for _, e in todo:
                cex = replay(K, qid, mode, e, xh, xc, u, dterm, False, xi, e1, e2, None)
                if cex is not None:
                    return cex
    return None


def probe_thm2(obs, sites, replay, limit: int = 8):
    """thm2's counterpart of :func:`probe_thm4` (``sites``: (b, j, u, mode, xs, succ))."""
    rm, grid = obs.rm, obs.grid
    if rm.rel.norm == "2":
        return None
    scale = max(Fraction(1), obs.eps_star)
    for n_site, (b, j, u, mode, xs, _) in enumerate(sites):
        if n_site >= limit:
            return None
        if u is None:
            continue
        x0 = grid.lattice.point(grid.state_of(xs[0])[1])
        for xi in _far_points(x0, rm.plant.n, (1000 * scale, 10 ** 6 * scale)):
            eps = max(rm.rel.kappa, rm.norm.level(xi, x0, rm.rel.scale, rm.rel.offset))
            for e in rm.plant.edges_from(mode, u):
                cex = replay(obs, b, j, mode, e, xs, xi, eps, tuple(u), None, False, None)
                if cex is not None:
                    return cex
    return None
