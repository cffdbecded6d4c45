"""Random small affine designs, built directly as :mod:`relcheck.model.design` dataclasses.

Used by the differential tests (tests/test_differential.py: symbolic vs explicit engine)
and usable by benchmarks::

    import sys; sys.path.insert(0, "tests")
    from designs.gen import random_design
    design = random_design(1234)                 # reproducible from the seed
    design = random_design(1234, simple=True)    # shapes the explicit closed form covers

A design has dimension 1–3, 1–3 modes (every mode has an outgoing edge), 1–3 affine maps
with small rational entries (row sums of |A| bounded, so contraction is plausible),
optional box disturbances, a finite input set, two grid abstractions ("c" and "o") with at
most ``max_cells`` cells per mode, random tie rules and block/drop semantics, and the two
relations (c: acASR, o: acSR) with random κ, β, λ, norm, weights, radius scale/offset and
input matching (identity, nearest or explicit pairs, some with several candidates).

Two options are drawn from a second random stream, so that without them a seed gives the
same design as before: ``directions`` gives the ∞-norm relations a polyhedral norm (3–8
rational directions, the axes among them), ``radius`` makes the maps enclosures (small
rational :class:`~relcheck.model.design.MapRadius` values, as a sampled map's).
"""
from __future__ import annotations

import dataclasses
import random
from fractions import Fraction as F

from relcheck.model.design import (TIE_RULES, AffineMap, Box, Design, DMap, Edge, GridAbstraction,
                             InitialState, InputMatching, InputSet, MapRadius, Output, Plant, Relation)

DENS = (2, 4, 5, 8, 10)


def _small(rng: random.Random, num: int, dens=DENS) -> F:
    return F(rng.randint(-num, num), rng.choice(dens))


def _matrix_A(rng: random.Random, n: int, bound: F) -> tuple:
    rows = []
    for i in range(n):
        row = []
        for j in range(n):
            if i == j or rng.random() < 0.4:
                row.append(_small(rng, 4))
            else:
                row.append(F(0))
        if bound == 0:
            row = [F(0)] * n
        while sum(abs(x) for x in row) > bound:
            row = [x / 2 for x in row]
        rows.append(tuple(row))
    return tuple(rows)


def random_design(seed: int, *, max_cells: int = 400, norms=None, simple: bool = False,
                  disturbance: bool = True, dims=(1, 1, 2, 2, 2, 3), directions: bool = False,
                  radius: bool = False) -> Design:
    """A random design, reproducible from ``seed``.

    ``norms``: the norms to draw from (default mostly ∞, sometimes 1 and 2);
    ``simple``: only shapes with one matched input and distinct target modes per mode
    (the explicit engine's closed form, so that tightest κ exists in closed form);
    ``disturbance``: allow ``E w`` terms; ``dims``: the state dimensions to draw from;
    ``directions``: polyhedral norms for the ∞-norm relations; ``radius``: enclosed maps."""
    rng = random.Random(seed)
    if norms is None:
        norms = ("inf",) * 8 + ("1", "2")
    n = rng.choice(tuple(dims))
    m = rng.choice((1, 1, 1, 2))
    nmodes = rng.randint(1, 3)
    modes = tuple(f"m{i}" for i in range(nmodes))

    # lattice geometry (shared scale for both abstractions' domains)
    per_axis = {1: max_cells, 2: int(max_cells ** 0.5), 3: int(round(max_cells ** (1 / 3)))}[n]
    per_axis = max(per_axis, 2)

    def lattice(name: str, coarse: int) -> GridAbstraction:
        eta = tuple(rng.choice((F(1, 20), F(1, 10), F(1, 8), F(1, 4))) * coarse for _ in range(n))
        count = [rng.randint(2, per_axis) for _ in range(n)]
        if rng.random() < 0.6:     # symmetric around 0
            k_hi = [(c - 1) // 2 for c in count]
            k_lo = [-h for h in k_hi]
        else:
            k_lo = [-rng.randint(0, c - 1) for c in count]
            k_hi = [lo + c - 1 for lo, c in zip(k_lo, count)]
        lo = tuple(2 * e * k for e, k in zip(eta, k_lo))
        hi = tuple(2 * e * k for e, k in zip(eta, k_hi))
        if rng.random() < 0.3:   # domain bounds off the lattice
            lo = tuple(x - e / 2 for x, e in zip(lo, eta))
            hi = tuple(x + e / 3 for x, e in zip(hi, eta))
        return GridAbstraction(name=name, eta=eta, domain=Box(lo, hi), ties=rng.choice(TIE_RULES),
                               out_of_domain="block" if rng.random() < 0.7 else "drop",
                               inputs=(), initial=((modes[0], tuple(F(0) for _ in range(n))),))

    abs_c = lattice("c", 1)
    abs_o = lattice("o", rng.choice((1, 2)))
    size = min(h - l for l, h in zip(abs_c.domain.lo, abs_c.domain.hi))
    size = max(size, F(1, 10))

    # contraction: row sums of |A| at most beta0 (most of the time), β of the relations ≥ beta0
    beta0 = rng.choice((F(0), F(1, 4), F(1, 2), F(1, 2), F(3, 4)))
    maps = {}
    for p in range(rng.randint(1, 3)):
        bound = beta0 if rng.random() < 0.75 else rng.choice((F(1, 4), F(1, 2), F(3, 4), F(1)))
        A = _matrix_A(rng, n, bound)
        bscale = size / rng.choice((4, 16, 16, 64))
        B = tuple(tuple(_small(rng, 3) * bscale for _ in range(m)) for _ in range(n))
        c = tuple((_small(rng, 2) * size / 16 if rng.random() < 0.3 else F(0)) for _ in range(n))
        E = W = None
        if disturbance and rng.random() < 0.25:
            pdim = rng.choice((1, n))
            E = tuple(tuple(F(rng.randint(-2, 2), 2) for _ in range(pdim)) for _ in range(n))
            wmag = min(abs_c.eta) / rng.choice((2, 4, 8))
            wlo = tuple(-wmag if rng.random() < 0.7 else F(0) for _ in range(pdim))
            W = Box(wlo, tuple(wmag for _ in range(pdim)))
        maps[f"f{p}"] = AffineMap(A=A, B=B, c=c, E=E, W=W)
    names = sorted(maps)

    edges = []
    for src in modes:
        targets = set()
        for _ in range(rng.randint(1, 2)):
            tgt = rng.choice(modes)
            if simple and tgt in targets:
                continue
            mp = rng.choice(names)
            if Edge(src, tgt, mp) not in edges:
                edges.append(Edge(src, tgt, mp))
                targets.add(tgt)
        if not simple and rng.random() < 0.15 and len(names) > 1:   # two maps into one target mode
            tgt = rng.choice(modes)
            for mp in rng.sample(names, 2):
                if Edge(src, tgt, mp) not in edges:
                    edges.append(Edge(src, tgt, mp))

    nu = rng.randint(1, 3)
    uvals = []
    while len(uvals) < nu:
        u = tuple(F(rng.randint(-3, 3), rng.choice((2, 4))) for _ in range(m))
        if u not in uvals:
            uvals.append(u)
    inputs = InputSet.finite(uvals)
    plant = Plant(n=n, modes=modes, maps=maps, edges=tuple(edges), inputs=inputs,
                  outputs={md: Output.constant((0,)) for md in modes},
                  initial=(InitialState(modes[0], point=tuple(F(0) for _ in range(n))),))

    def relation(name: str, kind: str, grid: GridAbstraction):
        eta_ref = max(grid.eta)
        norm = rng.choice(norms)
        weights = None
        if rng.random() < 0.25:
            weights = tuple(rng.choice((F(1, 2), F(1), F(2))) for _ in range(n))
        scale, offset = F(1), F(0)
        r = rng.random()
        if r < 0.15:
            scale = rng.choice((F(1, 2), F(2)))
        elif r < 0.25:
            offset = eta_ref / rng.choice((2, 4))
        lam, d = F(0), DMap()
        if rng.random() < 0.2:
            lam = F(1, rng.choice((1, 2, 4)))
            d = DMap(scale=F(1, rng.choice((1, 2))), offset=rng.choice((F(0), eta_ref / 8)),
                     norm=rng.choice(("inf", "1")))
        # inputs of the abstraction and the matching
        kind_m = rng.choice(("identity",) * 6 + ("nearest", "pairs", "pairs"))
        if simple and kind_m == "pairs":
            kind_m = "identity"
        if kind_m == "identity":
            ainputs = tuple(uvals) if rng.random() < 0.85 else tuple(uvals[:max(1, len(uvals) - 1)])
            matching = InputMatching("identity")
        elif kind_m == "nearest":
            step = F(1, rng.choice((2, 4)))
            ainputs = tuple(sorted({tuple(step * round(x / step) + step * rng.randint(-1, 1) for x in u)
                                    for u in uvals}))
            matching = InputMatching("nearest")
        else:
            ainputs = tuple(sorted(set(uvals) | {tuple(F(rng.randint(-3, 3), 4) for _ in range(m))}))
            pairs = []
            if kind == "acASR":          # (abstract, plant)
                for a in ainputs:
                    for u in rng.sample(uvals, rng.randint(1, min(2, len(uvals)))):
                        pairs.append((a, u))
            else:                        # (plant, abstract)
                for u in uvals:
                    for a in rng.sample(ainputs, rng.randint(0 if rng.random() < 0.1 else 1, min(2, len(ainputs)))):
                        pairs.append((u, a))
            matching = InputMatching("pairs", pairs=tuple(pairs))
        if rng.random() < 0.8:
            beta = rng.choice([b for b in (F(0), F(1, 4), F(1, 2), F(3, 4)) if b >= beta0])
        else:
            beta = rng.choice((F(0), F(1, 4), F(1, 2), F(3, 4)))
        kappa = eta_ref * F(rng.randint(1, 16), 8)
        rel = Relation(name=name, abstraction=grid.name, kind=kind, kappa=kappa, beta=beta, lam=lam,
                       norm=norm, weights=weights, scale=scale, offset=offset, matching=matching, d=d)
        return rel, ainputs

    rel_c, in_c = relation("c", "acASR", abs_c)
    rel_o, in_o = relation("o", "acSR", abs_o)
    abs_c = dataclasses.replace(abs_c, inputs=in_c)
    abs_o = dataclasses.replace(abs_o, inputs=in_o)
    extra = random.Random(f"extra:{seed}")
    if directions:
        rel_c, rel_o = (with_directions(extra, r, n) for r in (rel_c, rel_o))
    if radius:
        plant = dataclasses.replace(plant, maps={k: with_radius(extra, v) for k, v in maps.items()})
    return Design(title=f"random design {seed}", plant=plant, abstractions={"c": abs_c, "o": abs_o},
                  relations={"c": rel_c, "o": rel_o}, reference="tests/designs/gen.py", source=f"gen:{seed}")


def with_directions(rng: random.Random, rel: Relation, n: int) -> Relation:
    """An ∞-norm relation with a polyhedral norm: the axes (possibly scaled) and more
    rational directions, 3–8 distinct rows in all (other norms unchanged)."""
    if rel.norm != "inf":
        return rel
    rows = [tuple(rng.choice((F(1), F(1), F(1, 2), F(2))) if j == i else F(0) for j in range(n)) for i in range(n)]
    total = rng.randint(max(3, n), 8)
    while len(rows) < total:
        row = tuple(F(rng.randint(-4, 4), rng.choice((2, 3, 4, 5))) for _ in range(n))
        if any(row) and row not in rows:
            rows.append(row)
    rng.shuffle(rows)
    return dataclasses.replace(rel, weights=None, directions=tuple(rows))


def with_radius(rng: random.Random, amap: AffineMap) -> AffineMap:
    """The map as an enclosure: entrywise radii of A, B, c (and E) that are tiny (as a
    sampled map's) or small enough to change verdicts, some of them zero."""
    scale = rng.choice((F(1, 10 ** 9), F(1, 1000), F(1, 100), F(1, 40)))

    def mat(rows, cols):
        return tuple(tuple(F(rng.randint(0, 3)) * scale if rng.random() < 0.6 else F(0) for _ in range(cols))
                     for _ in range(rows))
    n, m = len(amap.A), len(amap.B[0])
    rE = mat(n, len(amap.E[0])) if amap.E is not None and rng.random() < 0.5 else None
    r = MapRadius(A=mat(n, n), B=mat(n, m), c=tuple(F(rng.randint(0, 2)) * scale for _ in range(n)), E=rE)
    return dataclasses.replace(amap, radius=r)
