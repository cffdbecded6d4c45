"""Several successors in one target mode, several matched inputs: one real-only query per
distinct residual signature.

A point of the plant's reachable set must avoid a union of balls (several successors), and
ξ is shared by all matched inputs (∃ξ ∀u fail_u(ξ), not a min over u of sups).  The query
asks, with δ = ξ − x̂, ε and w as real variables (no lattice, no rounding)::

    ∃ε ∈ [κ, ε_max] ∃δ: ‖Wδ‖ ≤ ρ(ε) ∧ ∧_{clause u} ∨_{edge e} ∃w ∈ W:
        ∧_{successor residual r} ‖W(r − A_e δ − E_e w)‖ > ρ(κ + λd_u + βε)

through :class:`relcheck.smt.query.Query`: linear real arithmetic for the ∞- and 1-norms,
nonlinear for the 2-norm.  With one successor, w is not a variable: the sup over the box W
of a convex function is at a vertex, and the vertex is read back from the model.

A polyhedral norm is written through its rows (relcheck.encode.norms.Norm.smt_within /
smt_beyond).  An enclosed map adds its term d to the plant successor, with the symbolic
engine's linear bound |d_k| ≤ D_k + G_k ρ(ε) + Σ_q rE_kq |w_q|
(:func:`.closed_poly.enclosure_parts`): a model of that relaxation is replayed with the
exact bound and is undecided when it does not replay.
"""
from __future__ import annotations

from fractions import Fraction

from ...smt import query as smt
from .closed_poly import enclosure_parts
from .records import Violation
from .tables import Ew, w_vertices


def joint(eng, clauses, cell, ws0) -> Violation | None:
    """The (cached) answer for one signature at ``cell``; ``ws0``: the disturbances of the
    candidates that fail trivially at the cell."""
    key = tuple(clauses)
    if key not in eng.joint_cache:
        eng.joint_cache[key] = query(eng, key)
    got = eng.joint_cache[key]
    if got is None or got == "unknown":
        return None
    v = Violation(cell, got.delta, got.eps, {**ws0, **got.ws}, got.exact, ds=got.ds, relaxed=got.relaxed)
    if v.relaxed:
        v.more = [lambda: at_cell(eng, key, cell, ws0)]
    return v


def at_cell(eng, clauses, cell, ws0) -> Violation | None:
    """The signature's query at one cell with the enclosure terms' exact bound there (when
    a model of the relaxation does not replay): a model is a witness that must replay."""
    got = query(eng, tuple(clauses), xhat=eng.point(cell))
    if got is None or got == "unknown":
        return None
    return Violation(cell, got.delta, got.eps, {**ws0, **got.ws}, got.exact, ds=got.ds)


def query(eng, clauses, xhat=None):
    """∃ε ∃δ ∃w: every clause (candidate) fails: for some edge, every successor's
    residual r gives ‖W(r − A_e δ − E_e w)‖ > κ + λd + βε.  Real-only SMT (LRA for the
    ∞- and 1-norms, NRA for the 2-norm).  None (unsat), "unknown" or a Violation (cell −1).
    ``xhat``: the enclosure terms' exact bound at that cell instead of the relaxation."""
    n, norm = eng.lat.n, eng.norm
    eng.queries += 1
    q = smt.Query(f"{eng.oid}:explicit:{eng.queries}", timeout_ms=eng.ctx.options.timeout_ms,
                  expect=smt.UNSAT, logic="QF_NRA" if norm == "2" else None)
    q.comments.append("explicit engine: one distinct residual signature (δ = ξ − x̂)")
    d = [q.real(f"d{i}") for i in range(n)]
    eps = q.real("eps")
    q.add(eps >= q.const(eng.lo))
    if eng.hi is not None:
        q.add(eps <= q.const(eng.hi))
    rho = q.const(eng.rel.scale) * eps + q.const(eng.rel.offset)
    q.add(within(eng, q, d, rho))
    wv, wvert, dv_ = {}, {}, {}
    for cidx, bc, opts in clauses:
        # the radius of R_X(κ + βε + λd): ρ(·) = scale·(·) + offset
        b = q.const(eng.rel.scale) * (q.const(bc) + q.const(eng.rel.beta) * eps) + q.const(eng.rel.offset)
        q.add(q.Or(*[_edge_fails(eng, q, d, b, cidx, ei, eng.plant.maps[mname], res, bc, wv, wvert,
                                 _Encl(q, eng, cidx, ei, eng.plant.maps[mname], u, rho, dv_, d, xhat))
                     for ei, mname, res, u in opts]))
    st = eng.check(q)
    if st == smt.UNSAT:
        return None
    if st == smt.UNKNOWN:
        return "unknown"
    allv = d + [eps] + [x for ws in wv.values() for x in ws] + [x for dd in dv_.values() for x in dd]
    exact = all(q.value_is_exact(x) for x in allv)
    dv, ev = q.values(d), q.value(eps)
    wsv = {key: q.values(ws) for key, ws in wv.items()}
    dsv = {key: q.values(dd) for key, dd in dv_.items()}
    for key, (amap, r, bc, encl) in wvert.items():
        # the vertex farthest from the ball (exact on the model's values, d included)
        dk = dsv.get(key, [Fraction(0)] * n)
        rho_v = eng.rho(ev)
        wsv[key] = list(max(w_vertices(amap), key=lambda wx: _vertex_excess(eng, amap, r, dv, dk, wx, encl, rho_v)))
    return Violation(-1, dv, ev, wsv, exact, ds=dsv, relaxed=bool(dsv) and xhat is None)


def _vertex_excess(eng, amap, r, dv, dk, wx, encl, rho):
    """(the model's d lies within its relaxed bound at vertex ``wx``, how far the plant
    successor at ``wx`` is from the successor with residual r), for the model's δ and d:
    the largest is the vertex to replay (for an exact map the bound always holds)."""
    n = eng.lat.n
    far = dist(eng, [r[i] - sum((a * x for a, x in zip(amap.A[i], dv)), Fraction(0)) - Ew(amap, wx, i) - dk[i]
                     for i in range(n)])
    return encl.admits(dk, wx, rho, dv), far


class _Encl:
    """The enclosure term d of one (clause, edge) of an enclosed map: variables and their
    bounds (nothing for an exact map).  The bound is the symbolic engine's relaxation
    D_k + G_k ρ(ε) (+ Σ_q rE_kq |w_q|), or, at one cell x̂ (``xhat``), the exact bound
    Σ_j rA_kj |x̂_j + δ_j| + Σ_p rB_kp |u_p| + rc_k (+ Σ_q rE_kq |w_q|)."""

    def __init__(self, q, eng, cidx, ei, amap, u, rho, registry, delta, xhat=None):
        self.q, self.on = q, amap.radius is not None
        if not self.on:
            self.d = []
            return
        r = amap.radius
        self.rE, self.xhat, self.r = r.E, xhat, r
        self.D, self.G = enclosure_parts(eng, amap, u)
        self.Du = [sum((b * abs(Fraction(x)) for b, x in zip(r.B[k], u)), Fraction(0)) + r.c[k]
                   for k in range(eng.lat.n)]
        if xhat is None:
            self.base = [q.const(Dk) + q.const(Gk) * rho for Dk, Gk in zip(self.D, self.G)]
        else:
            self.base = []
            for k in range(eng.lat.n):
                b = q.const(self.Du[k])
                for a, x, dj in zip(r.A[k], xhat, delta):
                    if a:
                        b = b + q.const(a) * q.abs(dj + q.const(x))
                self.base.append(b)
        self.d = [q.real(f"dd_{cidx}_{ei}_{k}") for k in range(eng.lat.n)]
        registry[(cidx, ei)] = self.d

    def admits(self, dk, w, rho, dv) -> bool:
        """Exactly: the values ``dk`` lie within the bound at the disturbance ``w`` (and the
        model's δ = ``dv``)."""
        if not self.on:
            return True
        for k, x in enumerate(dk):
            if self.xhat is None:
                b = self.D[k] + self.G[k] * rho
            else:
                b = self.Du[k] + sum((a * abs(xj + dj) for a, xj, dj in zip(self.r.A[k], self.xhat, dv)), Fraction(0))
            if self.rE is not None:
                b += sum((c * abs(Fraction(y)) for c, y in zip(self.rE[k], w)), Fraction(0))
            if abs(x) > b:
                return False
        return True

    def also(self, w, f):
        """``f`` and, for an enclosed map, d's bounds at ``w``."""
        return self.q.And(self.bounds(w), f) if self.on else f

    def bounds(self, w):
        """|d_k| ≤ D_k + G_k ρ(ε) + Σ_q rE_kq |w_q| (w: constants or variables)."""
        if not self.on:
            return self.q.true()
        out = []
        for k, (dk, bk) in enumerate(zip(self.d, self.base)):
            if self.rE is not None and w:
                for c, x in zip(self.rE[k], w):
                    if c:
                        bk = bk + self.q.const(c) * (self.q.abs(x) if not isinstance(x, Fraction) else
                                                     self.q.const(abs(x)))
            out += [dk <= bk, -dk <= bk]
        return self.q.And(*out)


def _edge_fails(eng, q, d, b, cidx, ei, amap, res, bc, wv, wvert, encl):
    """Formula: along edge ``ei`` every successor residual in ``res`` is beyond ``b``
    (registers the edge's w variables in ``wv``, or its vertex choice in ``wvert``; the
    enclosure term's variables ``encl.d`` enter every successor of the edge alike)."""
    n = eng.lat.n
    dd = encl.d
    if amap.E is not None and len(res) == 1:
        # one successor: the sup over the box W of a convex function is at a
        # vertex, so w is not a variable (the vertex is read back by the caller)
        r = res[0]
        wvert[(cidx, ei)] = (amap, r, bc, encl)
        return q.Or(*[encl.also([Fraction(x) for x in wx], beyond(eng, q, [
            q.lin([-a for a in amap.A[i]] + ([-1] if dd else []), d + dd[i:i + 1], r[i] - Ew(amap, wx, i))
            for i in range(n)], b)) for wx in w_vertices(amap)])
    ws = []
    if amap.E is not None:
        ws = [q.real(f"w_{cidx}_{ei}_{p}") for p in range(len(amap.E[0]))]
        for p, wvar in enumerate(ws):
            q.add(wvar >= q.const(amap.W.lo[p]), wvar <= q.const(amap.W.hi[p]))
    wv[(cidx, ei)] = ws
    far = [encl.bounds(ws)] if encl.on else []
    for r in res:
        v = []
        for i in range(n):
            coef = [-a for a in amap.A[i]] + ([-x for x in amap.E[i]] if ws else []) + ([-1] if dd else [])
            v.append(q.lin(coef, d + ws + dd[i:i + 1], r[i]))
        far.append(beyond(eng, q, v, b))
    return q.And(*far)


def dist(eng, v):
    """‖W v‖ (squared for the 2-norm), exact."""
    if not eng.rm.norm.diagonal:
        return eng.rm.norm.value(v)
    W = eng.W
    if eng.norm == "inf":
        return max(abs(W[i] * v[i]) for i in range(len(v)))
    if eng.norm == "1":
        return sum((abs(W[i] * v[i]) for i in range(len(v))), Fraction(0))
    return sum(((W[i] * v[i]) ** 2 for i in range(len(v))), Fraction(0))


def within(eng, q, d, rho):
    """Formula ‖W d‖ ≤ ρ (for the 2-norm: ρ ≥ 0 and squares compared)."""
    if not eng.rm.norm.diagonal:
        return eng.rm.norm.smt_within(d, [0] * len(d), rho)
    W = eng.W
    terms = [q.const(W[i]) * d[i] for i in range(len(d))]
    if eng.norm == "inf":
        return q.And(*[q.And(t <= rho, -t <= rho) for t in terms])
    if eng.norm == "1":
        tot = q.abs(terms[0])
        for t in terms[1:]:
            tot = tot + q.abs(t)
        return tot <= rho
    sq = terms[0] * terms[0]
    for t in terms[1:]:
        sq = sq + t * t
    return q.And(rho >= 0, sq <= rho * rho)


def beyond(eng, q, v, b):
    """Formula ‖W v‖ > b (for the 2-norm: b < 0 or squares compared)."""
    if not eng.rm.norm.diagonal:
        return eng.rm.norm.smt_beyond(v, [0] * len(v), b)
    W = eng.W
    terms = [q.const(W[i]) * v[i] for i in range(len(v))]
    if eng.norm == "inf":
        return q.Or(*[q.Or(t > b, -t > b) for t in terms])
    if eng.norm == "1":
        tot = q.abs(terms[0])
        for t in terms[1:]:
            tot = tot + q.abs(t)
        return tot > b
    sq = terms[0] * terms[0]
    for t in terms[1:]:
        sq = sq + t * t
    return q.Or(b < 0, sq > b * b)
