"""SMT encodings of the plant: successors of the affine maps (one home for every
obligation that speaks about the continuous plant: the relation checks, the observer's
and the controller's consistency tests, thm2 and thm4).

The successor along an edge with map ``(A, B, c, E, W)`` under input ``u`` is

    x' = A ξ + B u + c + E w,   w ∈ W                                  (§1.12)

with fresh disturbance variables ``w``; for an enclosed map (a sampled continuous-time
map, §1.13) plus a fresh enclosure term ``d`` with

    |d_i| ≤ Σ_j rA_ij |ξ_j| + Σ_p rB_ip |u_p| + rc_i + Σ_q rE_iq |w_q|,

which makes r(x, u) the set of successors of every map within the radii of the centre
(a sound over-approximation of the true sampled map, for every ξ).  The bounds (w ∈ W,
the bound on d) are returned, not asserted: a caller that puts several edges into one
query keeps each edge's bounds inside that edge's disjunct, so that ∃ distributes over the
disjunction (§5.2).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from fractions import Fraction

from ..smt.text import Term, abs_, and_, lin


@dataclass
class PlantSucc:
    """A plant successor x' = A ξ + B u + c + E w (+ d) as terms, with its disturbance
    and enclosure variables and their bounds (to be asserted by the caller)."""

    terms: list          # x'_i as terms
    w: list              # the disturbance variables (empty without E)
    bounds: list         # formulas w ∈ W and the bound on d
    d: list = field(default_factory=list)   # the enclosure term's variables (enclosed maps only)


def successor(q, amap, xi, u, tag: str, xi_abs=None) -> PlantSucc:
    """``x' = A ξ + B u + c + E w (+ d)`` (``u``: constants or terms; ``ξ``: terms).

    ``xi_abs``: for an enclosed map, terms bounding |ξ_j| from above (linear, e.g. the
    domain's largest |x̂_j| plus the relation ball's extent, or a band's box): then d's
    bound is linear — a superset of the exact enclosure term, so "holds" stays sound, and a
    model is replayed with the exact bound (docs/semantics.md §1.13).  Without it |ξ_j| is
    an ``ite`` term (exact)."""
    w = []
    bounds = []
    if amap.E is not None:
        w = [q.real(f"{tag}_w{p}") for p in range(len(amap.E[0]))]
        for p, wv in enumerate(w):
            bounds += [wv >= amap.W.lo[p], wv <= amap.W.hi[p]]
    const_u = all(not isinstance(x, Term) for x in u)
    terms = []
    for i, row in enumerate(amap.A):
        if const_u:
            k = amap.c[i] + sum((amap.B[i][p] * Fraction(u[p]) for p in range(len(u))), Fraction(0))
            t = lin(row, xi, k)
        else:
            t = lin(row, xi, amap.c[i]) + lin(amap.B[i], u)
        if w:
            t = t + lin(amap.E[i], w)
        terms.append(t)
    d = []
    if amap.radius is not None:
        r = amap.radius
        d = [q.real(f"{tag}_d{i}") for i in range(len(terms))]
        mag = list(xi_abs) if xi_abs is not None else [abs_(x) for x in xi]
        for i, di in enumerate(d):
            b = sum((m * a for a, m in zip(r.A[i], mag) if a), Term.const(r.c[i]))
            b = b + sum((abs_(x) * a if isinstance(x, Term) else Term.const(a * abs(Fraction(x)))
                         for a, x in zip(r.B[i], u) if a), Term.const(0))
            if w and r.E is not None:
                b = b + sum((abs_(x) * a for a, x in zip(r.E[i], w) if a), Term.const(0))
            bounds += [di <= b, -di <= b]
            terms[i] = terms[i] + di
    return PlantSucc(terms, w, bounds, d)


def sym_plant_succ(q, plant, amap, xi, u_terms, tag: str):
    """:func:`successor` with the bounds ``w ∈ W`` asserted at the top of ``q``:
    ``(terms, w)``."""
    s = successor(q, amap, xi, u_terms, tag)
    q.add(*s.bounds)
    return s.terms, s.w


def input_box(q, box, tag: str):
    """Plant input variables ``u`` ranging over the box ``U`` (a box input set):
    ``(u, constraints)``."""
    u = [q.real(f"{tag}{p}") for p in range(len(box.lo))]
    return u, [f for p, x in enumerate(u) for f in (x >= box.lo[p], x <= box.hi[p])]


def input_matched(rm, u, uc, inputs) -> str:
    """``uc`` is the abstract input matched to the symbolic plant input ``u`` by the
    relation ``rm`` (identity, or the nearest-input cell with ties to the larger input)."""
    kind = rm.rel.matching.kind
    if kind == "identity":
        return and_(*[x == c for x, c in zip(u, uc)])
    if kind != "nearest":
        raise ValueError("pairs matching needs a finite plant input set")
    vals = sorted(v[0] for v in inputs)          # scalar inputs: the rounding cell of uc
    i = vals.index(uc[0])
    cons = []
    if i > 0:
        cons.append(u[0] >= (vals[i - 1] + vals[i]) / 2)
    if i + 1 < len(vals):
        cons.append(u[0] < (vals[i] + vals[i + 1]) / 2)
    return and_(*cons)
