"""The verdict table (issue 7): small designs in tests/designs/cases/, each obligation of the
catalogue with at least two satisfied and two violated cases.

Every violated case is caught by the obligation it targets, its counterexample was replayed
by relcheck (``replayed``) and is re-derived here a second time, independently: the
abstract successors are recomputed from the design's maps with Fractions and a tie-rule
rounding written in this file, the matched inputs are recomputed from the matching, and
the distances are compared with the relation's radius ρ(·) = scale·(·) + offset.  Nothing
of relcheck's replay, rounding or relation code is used for that.

What "a missing channel edge" means here: a plant edge without an abstract counterpart
cannot be written in a design, because the grid abstractions are built from the plant's
own edges.  The meaningful forms are (a) a successor removed at the domain edge under
``drop`` semantics (drop-edge: the abstraction has no successor in the mode the plant
moves to), (b) a mode whose dynamics the abstraction does not model (disturbance-missed:
the edge noisy → quiet carries a disturbance the nominal abstraction leaves out) and
(c) a channel mode in which the plant starts but the abstractions do not (init-mode).
tests/test_mutations.py also injects an abstraction built without one of the plant's
edges.
"""
from __future__ import annotations

import dataclasses
import math
from fractions import Fraction
from fractions import Fraction as F
from functools import lru_cache
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import CATALOGUE, run_obligations
from relcheck.obligations.context import CheckContext

CASES = Path(__file__).parent / "designs" / "cases"
H, V = "holds", "violated"
ALL_IDS = [o.id for o in CATALOGUE]

# (design, obligation, expected verdict, what the case is about)
TABLE = [
    *[("base-1d", i, H, "satisfied baseline (1-D)") for i in ALL_IDS],
    *[("base-2d", i, V if i == "o.output-consistency" else H,
       "sensor quantized, radius unbounded in ε" if i == "o.output-consistency" else "satisfied baseline (2-D, lossy channel)")
      for i in ALL_IDS],
    ("kappa-small", "c.acasr.step", V, "κ = 0.02 < η = 0.025"),
    ("kappa-small", "o.acsr.step", V, "κ' = 0.04 < η' = 0.05"),
    ("beta-small", "c.acasr.step", V, "β = 0.4 < ‖A‖∞ = 0.5"),
    ("beta-small", "o.acsr.step", V, "β' = 0.4 < ‖A‖∞ = 0.5"),
    ("tie-half-up-edge", "o.acsr.step", H, "tie at the lower o-domain edge rounds into the domain (half-up)"),
    ("tie-half-down-edge", "o.acsr.step", V, "the same tie rounds out of the domain (half-down): ǔ blocked"),
    ("tie-half-down-edge", "c.acasr.step", H, "an acASR only quantifies over enabled inputs"),
    ("block-edge", "c.acasr.step", H, "block at the c-domain edge"),
    ("drop-edge", "c.acasr.step", V, "drop at the c-domain edge: the abstract successor in the plant's mode is missing"),
    ("disturbance-absorbed", "c.acasr.step", H, "κ = η + |w|max"),
    ("disturbance-absorbed", "o.acsr.step", H, "κ' = η' + |w|max"),
    ("disturbance-missed", "c.acasr.step", V, "a mode's disturbance the abstraction misses"),
    ("disturbance-missed", "o.acsr.step", V, "a mode's disturbance the abstraction misses"),
    ("box-inputs", "c.acasr.step", H, "U a box, Û a grid, λ = 1"),
    ("box-inputs", "o.acsr.step", H, "U a box, nearest ǔ, λ' = 1"),
    ("scale-negative", "c.acasr.monotone", V, "ρ(ε) = 1 − ε"),
    ("scale-negative", "o.acsr.monotone", V, "ρ(ε) = 1 − ε"),
    ("scale-negative-2d", "c.acasr.monotone", V, "ρ(ε) = 0.5 − 0.5ε"),
    ("scale-negative-2d", "o.acsr.monotone", V, "ρ(ε) = 0.5 − 0.5ε"),
    ("init-mismatch", "c.acasr.init", V, "x̂0 = 0.1, ξ0 = 0, κ = 0.025"),
    ("init-mismatch", "o.acsr.init", V, "x̌0 = 0.2, ξ0 = 0, κ' = 0.05"),
    ("init-box", "c.acasr.init", H, "each x̂0 ∈ {0, 0.1, 0.2} has some ξ0 ∈ [0, 0.2]"),
    ("init-box", "o.acsr.init", V, "ξ0 = 0.2 is far from x̌0 = 0"),
    ("init-mode", "c.acasr.init", V, "the plant starts in another channel mode"),
    ("init-mode", "o.acsr.init", V, "the plant starts in another channel mode"),
    ("output-tie-down", "o.output-consistency", H, "the sensor's ties fall on the same side as the cell"),
    ("output-tie-up", "o.output-consistency", V, "the sensor's tie at the cell's reach rounds up"),
    ("output-aligned", "o.output-consistency", H, "sensor levels change outside every cell's reach"),
    ("output-finer", "o.output-consistency", V, "the sensor is finer than the o-cells"),
    ("dbar-enough", "side.d-bar", H, "d̄ ≡ 0.2 = max d + ď"),
    ("dbar-small", "side.d-bar", V, "d̄ ≡ 0"),
    ("dbar-triangle", "side.d-bar", V, "d̄ = |û − ǔ| (triangle inequality the wrong way)"),
    ("box-inputs", "side.d-bar", H, "d̄ ≡ 0.2 over the input box (SMT)"),
    ("dbar-box-small", "side.d-bar", V, "d̄ ≡ 0.15 < 0.2 over the input box (SMT)"),
    ("pairs-uniform", "side.uniform-input-r", H, "the same explicit pairs in every mode"),
    ("pairs-uniform", "side.uniform-input-rcheck", H, "the same explicit pairs in every mode"),
    ("box-inputs", "side.uniform-input-rcheck", H, "nearest matching over a box"),
    ("pairs-by-mode", "side.uniform-input-r", V, "û = 0.1 ↦ u = 0.1 in a, 0.2 in b"),
    ("pairs-by-mode", "side.uniform-input-rcheck", V, "u = 0.1 ↦ ǔ = 0.1 in a, 0.2 in b"),
    ("pairs-missing", "side.uniform-input-r", V, "û = 0.2 has no plant input in mode b"),
    ("pairs-missing", "side.uniform-input-rcheck", V, "u = 0.2 has no o-input in mode b"),
    ("output-aligned", "o.acsr.step", V, "fixed radius ρ ≡ 0.4 < 0.5·0.4 + η' (the conclusion's radius is ρ(·))"),
    ("output-tie-down", "o.acsr.step", H, "fixed radius ρ ≡ 0.25 = 0.5·0.25 + η'"),
    ("scale-negative", "c.acasr.step", H, "ρ(ε) = 1 − ε still contracts: 0.5(1 − ε) + η ≤ 1 − κ − 0.5ε"),
    ("certify-small", "c.acasr.step", H, "base-2d with a specification (the CLI's certifying design)"),
    ("certify-small", "o.output-consistency", V, "as base-2d"),
]


@lru_cache(maxsize=None)
def design(name: str):
    return load_design(CASES / f"{name}.toml")


@lru_cache(maxsize=None)
def results(name: str) -> dict:
    ids = {oid for d, oid, _, _ in TABLE if d == name}
    return {r.id: r for r in run_obligations(CheckContext(design(name)), only=ids)}


# ------------------------------------------------------------------ coverage of the table
def test_every_obligation_has_two_satisfied_and_two_violated_cases():
    for oid in ALL_IDS:
        hold = {d for d, i, v, _ in TABLE if i == oid and v == H}
        viol = {d for d, i, v, _ in TABLE if i == oid and v == V}
        assert len(hold) >= 2, (oid, hold)
        assert len(viol) >= 2, (oid, viol)


def test_every_case_file_is_in_the_table_and_loads():
    files = {p.stem for p in CASES.glob("*.toml")}
    used = {d for d, _, _, _ in TABLE}
    assert files == used
    for name in files:
        design(name)
    assert len({(d, i) for d, i, _, _ in TABLE}) == len(TABLE), "duplicate rows"


def test_designs_are_small():
    for name in {d for d, _, _, _ in TABLE}:
        ctx = CheckContext(design(name))
        for g in ctx.grids.values():
            assert g.system.n_states <= 400, (name, g.spec.name, g.system.n_states)


# ------------------------------------------------------------------------ the table
@pytest.mark.parametrize("name,oid,expected,what", TABLE, ids=[f"{d}:{i}" for d, i, _, _ in TABLE])
def test_verdict(name, oid, expected, what):
    r = results(name)[oid]
    assert r.verdict == expected, f"{name} {oid}: {r.verdict} ({what}); {r.reason or ''}"
    if expected == H:
        assert r.counterexample is None
        assert not r.reason
    else:
        ce = r.counterexample
        assert ce is not None and ce.replayed
        REDERIVE[oid](design(name), ce.data)


# ======================================================= independent re-derivation
def rnd(t: Fraction, ties: str) -> int:
    """Nearest integer to t with the tie rule (written independently of relcheck.model.lattice)."""
    fl = math.floor(t)
    fr = t - fl
    if fr != Fraction(1, 2):
        return fl if fr < Fraction(1, 2) else fl + 1
    return {"half-up": fl + 1, "half-down": fl, "half-even": fl if fl % 2 == 0 else fl + 1,
            "half-away": fl + 1 if t > 0 else fl, "half-toward-zero": fl if t > 0 else fl + 1}[ties]


def vec(xs):
    return tuple(Fraction(x) for x in xs)


def radius(rel, e) -> Fraction:
    return rel.scale * Fraction(e) + rel.offset


def within(rel, a, b, r) -> bool:
    w = rel.weights or (Fraction(1),) * len(a)
    diff = [wi * (Fraction(x) - Fraction(y)) for wi, x, y in zip(w, a, b)]
    if r < 0:
        return False
    if rel.norm == "inf":
        return max(abs(t) for t in diff) <= r
    if rel.norm == "1":
        return sum(abs(t) for t in diff) <= r
    return sum(t * t for t in diff) <= r * r


def affine(amap, x, u, w=None):
    out = []
    for i in range(len(x)):
        v = sum(a * xi for a, xi in zip(amap.A[i], x)) + sum(b * ui for b, ui in zip(amap.B[i], u)) + amap.c[i]
        if w is not None:
            v += sum(e * wi for e, wi in zip(amap.E[i], w))
        out.append(v)
    return tuple(out)


def abstract_post(d, absname, mode, x, u):
    """[(target mode, lattice point)] of (x, u) in the grid abstraction; [] when u is disabled."""
    a = d.abstractions[absname]
    out, outside = [], False
    for e in d.plant.edges:
        if e.source != mode:
            continue
        y = affine(d.plant.maps[e.map], x, u)
        p = tuple(2 * eta * rnd(yi / (2 * eta), a.ties) for yi, eta in zip(y, a.eta))
        if all(lo <= pi <= hi for pi, lo, hi in zip(p, a.domain.lo, a.domain.hi)):
            out.append((e.target, p))
        else:
            outside = True
    if outside and a.out_of_domain == "block":
        return []
    return out


def lattice_points(a):
    axes = []
    for lo, hi, eta in zip(a.domain.lo, a.domain.hi, a.eta):
        k0, k1 = math.ceil(lo / (2 * eta)), math.floor(hi / (2 * eta))
        axes.append([2 * eta * k for k in range(k0, k1 + 1)])
    import itertools
    return list(itertools.product(*axes))


def dmap(dm, a, b) -> Fraction:
    if dm.scale == 0:
        return dm.offset
    diff = [abs(Fraction(x) - Fraction(y)) for x, y in zip(a, b)]
    return dm.scale * (max(diff) if dm.norm == "inf" else sum(diff)) + dm.offset


def matched(rel, mode, first, seconds, box=None):
    """The inputs related to ``first`` (seconds: a finite list, or None with a box)."""
    first = vec(first)
    m = rel.matching
    if m.kind == "identity":
        if seconds is None:
            return [first] if box.contains(first) else []
        return [first] if first in seconds else []
    if m.kind == "nearest":
        best = None
        for v in seconds:
            dv = max(abs(x - y) for x, y in zip(first, v))
            if best is None or dv < best[0] or (dv == best[0] and v > best[1]):
                best = (dv, v)
        return [best[1]]
    pairs = m.by_mode.get(mode, m.pairs)
    return [vec(b) for a, b in pairs if vec(a) == first and (seconds is None and box.contains(b) or seconds is not None and vec(b) in seconds)]


def plant_inputs(d):
    p = d.plant.inputs
    return (list(p.values), None) if p.kind == "finite" else (None, p.box)


def parse_edge(d, text):
    """'src→dst (map)' of a counterexample branch, checked to be a plant edge."""
    head, mp = text.split(" (")
    src, dst = head.split("→")
    mp = mp.rstrip(")")
    assert any((e.source, e.target, e.map) == (src, dst, mp) for e in d.plant.edges), text
    return src, dst, d.plant.maps[mp]


def check_branch(d, rel, absname, mode, xi, x_abs, u, u_abs, eps, br, first_is_abstract):
    src, dst, amap = parse_edge(d, br["edge"])
    assert src == mode
    w = vec(br["w"]) if br.get("w") else None
    if amap.E is not None:
        assert w is not None and amap.W.contains(w)
    xp = affine(amap, xi, u, w)
    assert xp == vec(br["plant_successor"])
    dd = dmap(rel.d, u_abs, u) if first_is_abstract else dmap(rel.d, u, u_abs)
    bound = rel.kappa + rel.beta * eps + rel.lam * dd
    succ = [p for m, p in abstract_post(d, absname, mode, x_abs, u_abs) if m == dst]
    assert {tuple(vec(s["point"])) for s in br["abstract_successors"]} == set(succ)
    for p in succ:   # every abstract successor in the plant's target mode is too far
        assert not within(rel, p, xp, radius(rel, bound)), f"not too far: {p} vs {xp}, bound {bound}"


def rederive_c_step(d, ce):
    rel = d.relations["c"]
    mode, xh, uh = ce["mode"], vec(ce["cell"]["point"]), vec(ce["abstract_input"])
    xi, eps = vec(ce["plant_state"]), Fraction(ce["epsilon"])
    assert eps >= rel.kappa and within(rel, xh, xi, radius(rel, eps))
    assert abstract_post(d, rel.abstraction, mode, xh, uh), "û must be enabled at x̂"
    vals, box = plant_inputs(d)
    cands = matched(rel, mode, uh, vals, box)
    assert sorted(vec(b["plant_input"]) for b in ce["branches"]) == sorted(cands)
    for br in ce["branches"]:
        check_branch(d, rel, rel.abstraction, mode, xi, xh, vec(br["plant_input"]), uh, eps, br, True)


def rederive_o_step(d, ce):
    rel = d.relations["o"]
    a = d.abstractions[rel.abstraction]
    mode, xc, u = ce["mode"], vec(ce["cell"]["point"]), vec(ce["plant_input"])
    xi, eps = vec(ce["plant_state"]), Fraction(ce["epsilon"])
    assert eps >= rel.kappa and within(rel, xi, xc, radius(rel, eps))
    vals, box = plant_inputs(d)
    assert u in vals if vals is not None else box.contains(u)
    cands = matched(rel, mode, u, list(a.inputs))
    assert sorted(vec(b["abstract_input"]) for b in ce["branches"]) == sorted(cands)
    for br in ce["branches"]:
        uc = vec(br["abstract_input"])
        if br.get("reason"):
            assert abstract_post(d, rel.abstraction, mode, xc, uc) == [], "ǔ claimed disabled"
        else:
            assert abstract_post(d, rel.abstraction, mode, xc, uc)
            check_branch(d, rel, rel.abstraction, mode, xi, xc, u, uc, eps, br, False)


def rederive_monotone(role):
    def f(d, ce):
        rel = d.relations[role]
        e1, e2 = Fraction(ce["epsilon"]), Fraction(ce["epsilon_prime"])
        pt, xi = vec(ce["cell"]["point"]), vec(ce["plant_state"])
        assert rel.kappa <= e1 <= e2
        assert within(rel, pt, xi, radius(rel, e1)) and not within(rel, pt, xi, radius(rel, e2))
    return f


def nearest_in_box(pt, s):
    if s.point is not None:
        return s.point
    return tuple(min(max(c, lo), hi) for c, lo, hi in zip(pt, s.box.lo, s.box.hi))


def rederive_c_init(d, ce):
    rel = d.relations["c"]
    mode, pt, k = ce["mode"], vec(ce["abstract_initial"]), Fraction(ce["kappa"])
    assert k == rel.kappa and (mode, pt) in d.abstractions[rel.abstraction].initial
    for s in d.plant.initial:
        if s.mode == mode:
            assert not within(rel, pt, nearest_in_box(pt, s), radius(rel, k))


def rederive_o_init(d, ce):
    rel = d.relations["o"]
    mode, x0, k = ce["mode"], vec(ce["plant_initial"]), Fraction(ce["kappa"])
    assert k == rel.kappa
    assert any(s.mode == mode and (s.point == x0 if s.point is not None else s.box.contains(x0)) for s in d.plant.initial)
    for m, pt in d.abstractions[rel.abstraction].initial:
        if m == mode:
            assert not within(rel, x0, pt, radius(rel, k))


def rederive_output(d, ce):
    rel = d.relations["o"]
    mode, pt, eps = ce["mode"], vec(ce["cell"]["point"]), Fraction(ce["epsilon"])
    x1, x2 = vec(ce["x1"]), vec(ce["x2"])
    assert eps >= rel.kappa
    assert within(rel, x1, pt, radius(rel, eps)) and within(rel, x2, pt, radius(rel, eps))
    out = d.plant.outputs[mode]
    assert out.kind == "quantized"
    H = lambda x: tuple(out.step * rnd(sum(c * xi for c, xi in zip(row, x)) / out.step, out.ties) for row in out.C)
    assert H(x1) == vec(ce["H_x1"]) and H(x2) == vec(ce["H_x2"]) and H(x1) != H(x2)


def rederive_dbar(d, ce):
    uh, u, uc = vec(ce["abstract_input_c"]), vec(ce["plant_input"]), vec(ce["abstract_input_o"])
    vals, box = plant_inputs(d)
    assert u in vals if vals is not None else box.contains(u)
    assert uh in d.abstractions[d.relations["c"].abstraction].inputs
    assert uc in d.abstractions[d.relations["o"].abstraction].inputs
    lhs = dmap(d.controller.dbar, uh, uc)
    rhs = dmap(d.relations["c"].d, uh, u) + dmap(d.relations["o"].d, u, uc)
    assert lhs < rhs and lhs == Fraction(ce["dbar"]) and rhs == Fraction(ce["d_plus_dcheck"])


def rederive_uniform_r(d, ce):
    rel = d.relations["c"]
    a = d.abstractions[rel.abstraction]
    uh = vec(ce["abstract_input"])
    vals, box = plant_inputs(d)
    common = None
    for mode, listed in ce["matched_by_mode"].items():
        assert any(abstract_post(d, rel.abstraction, mode, x, uh) for x in lattice_points(a)), "û enabled somewhere"
        mine = set(matched(rel, mode, uh, vals, box))
        assert mine == {vec(v) for v in listed}
        common = mine if common is None else common & mine
    assert common == set()


def rederive_uniform_rcheck(d, ce):
    rel = d.relations["o"]
    a = d.abstractions[rel.abstraction]
    u = vec(ce["plant_input"])
    common = None
    assert set(ce["matched_by_mode"]) == set(d.plant.modes)
    for mode, listed in ce["matched_by_mode"].items():
        mine = set(matched(rel, mode, u, list(a.inputs)))
        assert mine == {vec(v) for v in listed}
        common = mine if common is None else common & mine
    assert common == set()


REDERIVE = {
    "c.acasr.monotone": rederive_monotone("c"), "o.acsr.monotone": rederive_monotone("o"),
    "c.acasr.init": rederive_c_init, "o.acsr.init": rederive_o_init,
    "c.acasr.step": rederive_c_step, "o.acsr.step": rederive_o_step,
    "o.output-consistency": rederive_output, "side.d-bar": rederive_dbar,
    "side.uniform-input-r": rederive_uniform_r, "side.uniform-input-rcheck": rederive_uniform_rcheck,
}


def test_rederivation_covers_the_catalogue():
    assert set(REDERIVE) == set(ALL_IDS)


def test_rederivation_rejects_a_tampered_step_counterexample():
    """The independent check is not vacuous: the same counterexample at a much larger ε
    (the plant state is still in the ε-ball) has an abstract successor within the bound."""
    ce = results("kappa-small")["c.acasr.step"].counterexample.data
    rederive_c_step(design("kappa-small"), ce)
    bad = {**ce, "epsilon": str(100 * Fraction(ce["epsilon"]))}
    with pytest.raises(AssertionError, match="not too far"):
        rederive_c_step(design("kappa-small"), bad)


# ===================================================== variants (dataclasses.replace)
def _rel(role, **kw):
    return lambda d: dataclasses.replace(d, relations={**d.relations, role: dataclasses.replace(d.relations[role], **kw)})


def _ties(role, rule):
    def f(d):
        name = d.relations[role].abstraction
        return dataclasses.replace(d, abstractions={**d.abstractions, name: dataclasses.replace(d.abstractions[name], ties=rule)})
    return f


# (case, variant, mutate, obligation, expected).  The lower-edge tie of tie-half-up-edge
# (t = −0.5 at x̌ = 0, ǔ = −0.05) under every rule: into the domain (0) for half-up,
# half-even and half-toward-zero; out of it (−1, ǔ blocked) for half-down and half-away.
VARIANTS = [
    *[("tie-half-up-edge", f"o ties {rule}", _ties("o", rule), "o.acsr.step", v)
      for rule, v in [("half-up", H), ("half-down", V), ("half-even", H), ("half-away", V), ("half-toward-zero", H)]],
    # 1-norm in 2-D: both coordinates can round by η at once (0.5·x̂1 + u and 0.25·x̂2 + u tie together)
    ("base-2d", "c norm 1, κ = η", _rel("c", norm="1"), "c.acasr.step", V),
    ("base-2d", "c norm 1, κ = 2η", _rel("c", norm="1", kappa=F(1, 20)), "c.acasr.step", H),
    ("base-2d", "o norm 1, κ' = η'", _rel("o", norm="1"), "o.acsr.step", V),
    ("base-2d", "o norm 1, κ' = 2η'", _rel("o", norm="1", kappa=F(1, 10)), "o.acsr.step", H),
    # weights: ‖2(ξ − x̂)‖ — the rounding error η counts twice
    ("base-1d", "c weights (2), κ = 2η", _rel("c", weights=(F(2),), kappa=F(1, 20)), "c.acasr.step", H),
    ("base-1d", "c weights (2), κ = 0.04", _rel("c", weights=(F(2),), kappa=F(1, 25)), "c.acasr.step", V),
    ("base-1d", "o weights (2), κ' = 2η'", _rel("o", weights=(F(2),), kappa=F(1, 10)), "o.acsr.step", H),
    ("base-1d", "o weights (2), κ' = 0.09", _rel("o", weights=(F(2),), kappa=F(9, 100)), "o.acsr.step", V),
    # offset: ρ(ε) = ε + 0.01 enlarges premise and conclusion alike
    ("base-1d", "c offset 0.01", _rel("c", offset=F(1, 100)), "c.acasr.step", H),
    # κ = 0.02 < η, but the offset helps: 0.5·(ε + o) + η ≤ κ + 0.5ε + o iff κ + 0.5·o ≥ η
    ("kappa-small", "c offset 0.01 (0.02 + 0.005 = η)", _rel("c", offset=F(1, 100)), "c.acasr.step", H),
    ("kappa-small", "c offset 0.009 (0.02 + 0.0045 < η)", _rel("c", offset=F(9, 1000)), "c.acasr.step", V),
]


@pytest.mark.parametrize("name,what,mutate,oid,expected", VARIANTS, ids=[f"{n}:{w}:{o}" for n, w, _, o, _ in VARIANTS])
def test_variant(name, what, mutate, oid, expected):
    d = mutate(design(name))
    r = {x.id: x for x in run_obligations(CheckContext(d), only=[oid])}[oid]
    assert r.verdict == expected, f"{name} {what}: {r.verdict} {r.reason}"
    if expected == V:
        assert r.counterexample.replayed
        REDERIVE[oid](d, r.counterexample.data)


# ============================================ regression: the step conclusion uses ρ(·)
@pytest.mark.parametrize("role,oid", [("c", "c.acasr.step"), ("o", "o.acsr.step")])
def test_step_conclusion_uses_the_relation_radius(role, oid):
    # output-aligned: integer lattice (η = 0.5), ξ' = 0.5ξ + 1, a fixed radius ρ ≡ 0.4.
    # At the cell 1 the image 1.5 is a tie and rounds to 2; the related plant state 0.6
    # (|0.6 − 1| = 0.4) moves to 1.3, at distance 0.7 > 0.4 from the only abstract
    # successor: the step fails for both relations.
    d = design("output-aligned")
    rel = dataclasses.replace(d.relations[role], scale=Fraction(0), offset=Fraction(2, 5))
    d = dataclasses.replace(d, relations={**d.relations, role: rel})
    x_abs, xi, u = (Fraction(1),), (Fraction(3, 5),), (Fraction(1),)
    assert within(rel, x_abs, xi, radius(rel, rel.kappa))
    [(m, succ)] = abstract_post(d, rel.abstraction, "run", x_abs, u)
    xp = affine(d.plant.maps["f"], xi, u)
    assert succ == (Fraction(2),) and xp == (Fraction(13, 10),)
    assert not within(rel, succ, xp, radius(rel, rel.kappa + rel.beta * rel.kappa))   # the violation is real
    r = {x.id: x for x in run_obligations(CheckContext(d), only=[oid])}[oid]
    assert r.verdict == "violated"
    assert r.counterexample.replayed
    REDERIVE[oid](d, r.counterexample.data)
