"""Every counterexample is true of its own data (issue 14, item 8).

For every obligation and every shipped design and test design (relcheck/designs/*,
tests/designs/cases/*, tests/designs/pipeline/*, a few variants), each *violated*
counterexample is re-derived here from its JSON data, independently of the checker: the
plant successor is recomputed from plant_state, plant_input, w and the map; the abstract
successors from the plant's maps with a tie-rule rounding written in this file; the
distances, radii and bounds from the relation's numbers; w ∈ W, u ∈ U and ε ≥ κ are
checked.  The summary must state what the data shows (the same edge, successor, radius,
distances, ε).  Nothing of relcheck's replay, rounding, relation or norm code is used;
relcheck's ``fmt`` is used only to render numbers the way the summary does.

The pipeline obligations are checked as far as their data allows: spec.asr,
side.restrictive-rc, thm1 (a c.acasr counterexample on S_C), thm2 and thm4 (premise,
plant successor, measurement and, against the built observer / controller, the claim).
thm3's data (the covering distances D) needs the controller's internal candidate
distances and is checked for its arithmetic only; ctrl.nonblocking is another helper's.
"""
from __future__ import annotations

import dataclasses
import itertools
import json
import math
from fractions import Fraction as F
from functools import lru_cache
from pathlib import Path

import numpy as np
import pytest

from relcheck.io.loader import load_design
from relcheck.model.design import (AffineMap, Box, Design, Edge, GridAbstraction, InitialState, InputSet, Output,
                                   Plant, Relation)
from relcheck.model.numbers import fmt
from relcheck.obligations.catalogue import CATALOGUE, run_obligations
from relcheck.obligations.context import CheckContext, Options

ROOT = Path(__file__).parent.parent
CASES = sorted((ROOT / "tests" / "designs" / "cases").glob("*.toml"))
PIPELINE = sorted((ROOT / "tests" / "designs" / "pipeline").glob("*.toml"))
SHIPPED = sorted((ROOT / "relcheck" / "designs").glob("*.toml"))
STEP_IDS = ("c.acasr.step", "o.acsr.step")
RELATION_IDS = tuple(o.id for o in CATALOGUE)


# ============================================================== an independent oracle
def vec(xs):
    return tuple(F(x) for x in xs)


def pt(v) -> str:
    return "(" + ", ".join(fmt(F(x)) for x in v) + ")"


def rnd(t: F, ties: str) -> int:
    """Nearest integer to t with the tie rule."""
    fl = math.floor(t)
    fr = t - fl
    if fr != F(1, 2):
        return fl if fr < F(1, 2) else fl + 1
    return {"half-up": fl + 1, "half-down": fl, "half-even": fl if fl % 2 == 0 else fl + 1,
            "half-away": fl + 1 if t > 0 else fl, "half-toward-zero": fl if t > 0 else fl + 1}[ties]


def radius(rel, e) -> F:
    return rel.scale * F(e) + rel.offset


def norm_of(rel, diff) -> F:
    """‖W diff‖ (squared for the 2-norm)."""
    w = rel.weights or (F(1),) * len(diff)
    v = [wi * F(x) for wi, x in zip(w, diff)]
    if rel.norm == "inf":
        return max(abs(t) for t in v)
    if rel.norm == "1":
        return sum((abs(t) for t in v), F(0))
    return sum((t * t for t in v), F(0))


def within(rel, a, b, r) -> bool:
    if r < 0:
        return False
    d = norm_of(rel, [F(x) - F(y) for x, y in zip(a, b)])
    return d <= (r * r if rel.norm == "2" else r)


def distance_value(rel, text: str) -> F:
    """The number in a counterexample's distance text (``0.1125``, ``167/600 (≈…)``,
    ``sqrt(…)``): the norm, squared for the 2-norm."""
    if rel.norm == "2":
        assert text.startswith("sqrt(")
        text = text[5:].rsplit(")", 1)[0]
    return F(text.split(" ")[0])


def affine(amap, x, u, w=None):
    out = []
    for i in range(len(x)):
        v = sum((a * xi for a, xi in zip(amap.A[i], x)), F(0)) + sum((b * ui for b, ui in zip(amap.B[i], u)), F(0))
        v += amap.c[i]
        if w is not None:
            v += sum((e * wi for e, wi in zip(amap.E[i], w)), F(0))
        out.append(v)
    return tuple(out)


def in_box(box, x) -> bool:
    return len(x) == len(box.lo) and all(lo <= v <= hi for lo, v, hi in zip(box.lo, x, box.hi))


def on_lattice(a, p) -> bool:
    return all((x / (2 * eta)).denominator == 1 for x, eta in zip(p, a.eta)) and in_box(a.domain, p)


def abstract_post(d, absname, mode, x, u):
    """[(target mode, lattice point)] of (x, u); [] when u is disabled at x."""
    a = d.abstractions[absname]
    out, outside = [], False
    for e in d.plant.edges:
        if e.source != mode:
            continue
        y = affine(d.plant.maps[e.map], x, u)
        p = tuple(2 * eta * rnd(yi / (2 * eta), a.ties) for yi, eta in zip(y, a.eta))
        if in_box(a.domain, p):
            out.append((e.target, p))
        else:
            outside = True
    if outside and a.out_of_domain == "block":
        return []
    return sorted(set(out))


def dmap(dm, a, b) -> F:
    if dm.scale == 0:
        return dm.offset
    diff = [abs(F(x) - F(y)) for x, y in zip(a, b)]
    return dm.scale * (max(diff) if dm.norm == "inf" else sum(diff)) + dm.offset


def in_U(d, u) -> bool:
    p = d.plant.inputs
    return in_box(p.box, u) if p.kind == "box" else tuple(u) in {vec(v) for v in p.values}


def matched(rel, mode, first, seconds, box=None):
    """The inputs related to ``first``; ``seconds`` a finite list, or None with a box."""
    first = vec(first)
    m = rel.matching
    if m.kind == "identity":
        return ([first] if in_box(box, first) else []) if seconds is None else \
            ([first] if first in {vec(s) for s in seconds} else [])
    if m.kind == "nearest":
        best = None
        for v in map(vec, seconds):
            dv = max(abs(x - y) for x, y in zip(first, v))
            if best is None or dv < best[0] or (dv == best[0] and v > best[1]):
                best = (dv, v)
        return [best[1]] if best else []
    pairs = m.by_mode.get(mode, m.pairs)
    return [vec(b) for a, b in pairs if vec(a) == first and
            (in_box(box, vec(b)) if seconds is None else vec(b) in {vec(s) for s in seconds})]


def plant_inputs(d):
    p = d.plant.inputs
    return ([vec(v) for v in p.values], None) if p.kind == "finite" else (None, p.box)


def parse_edge(d, text, mode):
    """The plant edge of 'src→dst (map)' (or 'src→dst': every map on such an edge)."""
    head, _, mp = text.partition(" (")
    src, dst = head.split("→")
    assert src == mode, text
    maps = [e.map for e in d.plant.edges if (e.source, e.target) == (src, dst) and (not mp or e.map == mp.rstrip(")"))]
    assert maps, f"not a plant edge: {text}"
    return dst, [d.plant.maps[m] for m in maps]


# ====================================================== the relation obligations
def check_branch(d, rel, mode, xi, x_abs, u, u_abs, eps, br, abstract_first):
    """One branch of a step counterexample: a plant edge whose successor under the given
    w ∈ W is farther than ρ(κ + βε + λd) from every abstract successor in its mode."""
    dst, [amap] = parse_edge(d, br["edge"], mode)
    if amap.E is None:
        assert br["w"] is None, "w given for a map without disturbance"
        w = None
    else:
        assert br["w"] is not None, "a map with a disturbance needs the w that was used"
        w = vec(br["w"])
        assert in_box(amap.W, w), f"w = {w} is not in W"
    xp = affine(amap, xi, u, w)
    assert xp == vec(br["plant_successor"]), (xp, br["plant_successor"])
    dd = dmap(rel.d, u_abs, u) if abstract_first else dmap(rel.d, u, u_abs)
    bound = rel.kappa + rel.beta * eps + rel.lam * dd
    assert F(br["bound"]) == bound and F(br["radius"]) == radius(rel, bound)
    succ = [p for m, p in abstract_post(d, rel.abstraction, mode, x_abs, u_abs) if m == dst]
    assert sorted(vec(s["point"]) for s in br["abstract_successors"]) == sorted(succ)
    for s in br["abstract_successors"]:
        p = vec(s["point"])
        dist = norm_of(rel, [a - b for a, b in zip(p, xp)])
        assert distance_value(rel, s["distance"]) == dist
        assert not within(rel, p, xp, radius(rel, bound)), f"not too far: {p} vs {xp}, bound {bound}"
    return xp


def _branch_summary(summary, br):
    assert br["edge"] in summary and pt(br["plant_successor"]) in summary, summary
    assert fmt(F(br["radius"])) in summary, summary
    if br["w"] is not None:
        assert f"w = {pt(br['w'])}" in summary, summary
    for s in br["abstract_successors"]:
        assert s["distance"] in summary, summary


def check_c_step(d, ce, summary, rel=None):
    rel = rel or d.relations["c"]
    a = d.abstractions[rel.abstraction]
    mode, xh, uh = ce["mode"], vec(ce["cell"]["point"]), vec(ce["abstract_input"])
    xi, eps = vec(ce["plant_state"]), F(ce["epsilon"])
    assert on_lattice(a, xh) and eps >= rel.kappa and within(rel, xh, xi, radius(rel, eps))
    assert abstract_post(d, rel.abstraction, mode, xh, uh), "û must be enabled at x̂"
    vals, box = plant_inputs(d)
    cands = matched(rel, mode, uh, vals, box)
    assert sorted(vec(b["plant_input"]) for b in ce["branches"]) == sorted(cands)
    for br in ce["branches"]:
        u = vec(br["plant_input"])
        assert in_U(d, u)
        check_branch(d, rel, mode, xi, xh, u, uh, eps, br, True)
    for text in (f"cell {pt(xh)}", f"mode {mode}", f"û = {pt(uh)}", f"ξ = {pt(xi)}", f"ε = {fmt(eps)}"):
        assert text in summary, (text, summary)
    if ce["branches"]:
        _branch_summary(summary, ce["branches"][0])
    else:
        assert "no plant input is matched" in summary


def check_o_step(d, ce, summary):
    rel = d.relations["o"]
    a = d.abstractions[rel.abstraction]
    mode, xc, u = ce["mode"], vec(ce["cell"]["point"]), vec(ce["plant_input"])
    xi, eps = vec(ce["plant_state"]), F(ce["epsilon"])
    assert on_lattice(a, xc) and eps >= rel.kappa and within(rel, xi, xc, radius(rel, eps))
    assert in_U(d, u), f"u = {u} is not in U"
    cands = matched(rel, mode, u, list(a.inputs))
    assert sorted(vec(b["abstract_input"]) for b in ce["branches"]) == sorted(cands)
    for br in ce["branches"]:
        uc = vec(br["abstract_input"])
        if br.get("reason"):
            assert abstract_post(d, rel.abstraction, mode, xc, uc) == [], "ǔ claimed disabled"
        else:
            assert abstract_post(d, rel.abstraction, mode, xc, uc)
            check_branch(d, rel, mode, xi, xc, u, uc, eps, br, False)
    for text in (f"ξ = {pt(xi)}", f"mode {mode}", f"u = {pt(u)}", f"ε = {fmt(eps)}", f"cell {pt(xc)}"):
        assert text in summary, (text, summary)
    if not ce["branches"]:
        assert "no abstract input is matched" in summary
    elif ce["branches"][0].get("reason"):
        assert "disabled" in summary
    else:
        _branch_summary(summary, ce["branches"][0])


def check_monotone(role):
    def f(d, ce, summary):
        rel = d.relations[role]
        e1, e2 = F(ce["epsilon"]), F(ce["epsilon_prime"])
        p, xi = vec(ce["cell"]["point"]), vec(ce["plant_state"])
        assert on_lattice(d.abstractions[rel.abstraction], p)
        assert rel.kappa <= e1 <= e2
        assert within(rel, p, xi, radius(rel, e1)) and not within(rel, p, xi, radius(rel, e2))
        assert f"R({fmt(e1)})" in summary and f"R({fmt(e2)})" in summary and pt(xi) in summary
    return f


def _nearest_in(s, p):
    return vec(s.point) if s.point is not None else tuple(min(max(c, lo), hi) for c, lo, hi in zip(p, s.box.lo, s.box.hi))


def check_c_init(d, ce, summary, rel=None):
    rel = rel or d.relations["c"]
    mode, p, k = ce["mode"], vec(ce["abstract_initial"]), F(ce["kappa"])
    assert k == rel.kappa and (mode, p) in [(m, vec(x)) for m, x in d.abstractions[rel.abstraction].initial]
    for s in d.plant.initial:
        if s.mode == mode:       # the nearest point of a box is its clamp (∞, 1, 2 norms, diagonal W)
            assert not within(rel, p, _nearest_in(s, p), radius(rel, k))
    assert pt(p) in summary and fmt(radius(rel, k)) in summary


def check_o_init(d, ce, summary):
    rel = d.relations["o"]
    mode, x0, k = ce["mode"], vec(ce["plant_initial"]), F(ce["kappa"])
    assert k == rel.kappa
    assert any(s.mode == mode and (vec(s.point) == x0 if s.point is not None else in_box(s.box, x0))
               for s in d.plant.initial)
    for m, p in d.abstractions[rel.abstraction].initial:
        if m == mode:
            assert not within(rel, x0, vec(p), radius(rel, k))
    assert pt(x0) in summary and fmt(radius(rel, k)) in summary


def check_output(d, ce, summary):
    rel = d.relations["o"]
    mode, p, eps = ce["mode"], vec(ce["cell"]["point"]), F(ce["epsilon"])
    x1, x2 = vec(ce["x1"]), vec(ce["x2"])
    assert eps >= rel.kappa and on_lattice(d.abstractions[rel.abstraction], p)
    assert within(rel, x1, p, radius(rel, eps)) and within(rel, x2, p, radius(rel, eps))
    h1, h2 = output(d, mode, x1), output(d, mode, x2)
    assert h1 == vec(ce["H_x1"]) and h2 == vec(ce["H_x2"]) and h1 != h2
    for text in (pt(x1), pt(x2), pt(h1), pt(h2), fmt(radius(rel, eps))):
        assert text in summary


def output(d, mode, x):
    out = d.plant.outputs[mode]
    if out.kind == "constant":
        return vec(out.value)
    return tuple(out.step * rnd(sum((c * xi for c, xi in zip(row, x)), F(0)) / out.step, out.ties) for row in out.C)


def check_dbar(d, ce, summary):
    uh, u, uc = vec(ce["abstract_input_c"]), vec(ce["plant_input"]), vec(ce["abstract_input_o"])
    assert in_U(d, u)
    assert uh in {vec(x) for x in d.abstractions[d.relations["c"].abstraction].inputs}
    assert uc in {vec(x) for x in d.abstractions[d.relations["o"].abstraction].inputs}
    lhs = dmap(d.controller.dbar, uh, uc)
    rhs = dmap(d.relations["c"].d, uh, u) + dmap(d.relations["o"].d, u, uc)
    assert lhs < rhs and lhs == F(ce["dbar"]) and rhs == F(ce["d_plus_dcheck"])
    assert fmt(lhs) in summary and fmt(rhs) in summary


def _lattice_points(a):
    axes = []
    for lo, hi, eta in zip(a.domain.lo, a.domain.hi, a.eta):
        axes.append([2 * eta * k for k in range(math.ceil(lo / (2 * eta)), math.floor(hi / (2 * eta)) + 1)])
    return list(itertools.product(*axes))


def check_uniform_r(d, ce, summary):
    rel = d.relations["c"]
    a = d.abstractions[rel.abstraction]
    uh = vec(ce["abstract_input"])
    vals, box = plant_inputs(d)
    sets = []
    for mode, listed in ce["matched_by_mode"].items():
        assert any(abstract_post(d, rel.abstraction, mode, x, uh) for x in _lattice_points(a)), "û enabled somewhere"
        mine = set(matched(rel, mode, uh, vals, box))
        assert mine == {vec(v) for v in listed}
        sets.append(mine)
        assert f"mode {mode}" in summary
    assert set.intersection(*sets) == set() and pt(uh) in summary


def check_uniform_rcheck(d, ce, summary):
    rel = d.relations["o"]
    a = d.abstractions[rel.abstraction]
    u = vec(ce["plant_input"])
    assert in_U(d, u) and set(ce["matched_by_mode"]) == set(d.plant.modes)
    sets = [set(matched(rel, mode, u, list(a.inputs))) for mode in ce["matched_by_mode"]]
    assert sets == [{vec(v) for v in listed} for listed in ce["matched_by_mode"].values()]
    assert set.intersection(*sets) == set() and pt(u) in summary


CHECK = {
    "c.acasr.monotone": check_monotone("c"), "o.acsr.monotone": check_monotone("o"),
    "c.acasr.init": check_c_init, "o.acsr.init": check_o_init,
    "c.acasr.step": check_c_step, "o.acsr.step": check_o_step,
    "o.output-consistency": check_output, "side.d-bar": check_dbar,
    "side.uniform-input-r": check_uniform_r, "side.uniform-input-rcheck": check_uniform_rcheck,
}


# ================================================================= the corpus
def _map_w(d, mapname, E, lo, hi):
    m = dataclasses.replace(d.plant.maps[mapname], E=E, W=Box(tuple(lo), tuple(hi)))
    return dataclasses.replace(d, plant=dataclasses.replace(d.plant, maps={**d.plant.maps, mapname: m}))


def _kappas(d, **kappas):
    rels = {r: dataclasses.replace(d.relations[r], kappa=k) for r, k in kappas.items()}
    return dataclasses.replace(d, relations={**d.relations, **rels})


def w_excludes_zero_2d() -> Design:
    """The reported case: W = [1/20, 1/10]² excludes 0, and the engines' witness lies on
    an edge after the disturbed one, whose nominal successor (w = 0 ∉ W) is also far."""
    h, q = F(1, 2), F(1, 4)
    A, B = ((h, F(0)), (F(0), q)), ((F(1),), (F(1),))
    W = Box((F(1, 20), F(1, 20)), (F(1, 10), F(1, 10)))
    maps = {"f": AffineMap(A=A, B=B, E=((F(1), F(0)), (F(0), F(1))), W=W),
            "g": AffineMap(A=A, B=B, c=(F(1, 3), F(1, 3))), "h": AffineMap(A=A, B=B)}
    edges = (Edge("a", "a", "f"), Edge("a", "a", "g"), Edge("a", "b", "h"), Edge("b", "a", "h"))
    plant = Plant(n=2, modes=("a", "b"), maps=maps, edges=edges, inputs=InputSet.finite([(F(1, 10),)]),
                  outputs={m: Output.constant((0,)) for m in ("a", "b")},
                  initial=(InitialState("a", point=(F(0), F(0))),))
    g = GridAbstraction(name="g", eta=(F(1, 20), F(1, 20)), domain=Box((F(-1), F(-1)), (F(1), F(1))),
                        ties="half-up", out_of_domain="block", inputs=((F(1, 10),),), initial=(("a", (F(0), F(0))),))
    rels = {"c": Relation("c", "g", "acASR", F(1, 40), F(1, 2)), "o": Relation("o", "g", "acSR", F(1, 40), F(1, 2))}
    return Design("w excludes 0 (2-D)", plant, {"g": g}, rels)


def _variants():
    cases = {p.stem: p for p in CASES}
    paper = load_design(SHIPPED[0]) if SHIPPED[0].stem == "mizoguchi-ushio-2016" else load_design()
    quant = load_design(ROOT / "relcheck" / "designs" / "quantized-inputs.toml")
    return {
        "w-excludes-0-1d": lambda: _map_w(load_design(cases["disturbance-missed"]), "g", ((F(1),),),
                                          [F(1, 20)], [F(1, 10)]),
        "w-excludes-0-2d": w_excludes_zero_2d,
        "paper-kappa-small": lambda: _kappas(paper, c=F(4, 1000), o=F(49, 1000)),
        "paper-w-excludes-0": lambda: _map_w(paper, "lost", ((F(1), F(0)), (F(0), F(1))),
                                             [F(1, 20)] * 2, [F(1, 10)] * 2),
        "quantized-inputs-kappa-small": lambda: _kappas(quant, c=F(4, 1000), o=F(1, 100)),
    }


VARIANTS = _variants()
NAMES = [p.stem for p in CASES] + [f"pipeline/{p.stem}" for p in PIPELINE] + [f"shipped/{p.stem}" for p in SHIPPED] \
    + sorted(VARIANTS)


@lru_cache(maxsize=None)
def design(name: str) -> Design:
    if name in VARIANTS:
        return VARIANTS[name]()
    if name.startswith("pipeline/"):
        return load_design(ROOT / "tests" / "designs" / "pipeline" / f"{name[9:]}.toml")
    if name.startswith("shipped/"):
        return load_design(ROOT / "relcheck" / "designs" / f"{name[8:]}.toml")
    return load_design(ROOT / "tests" / "designs" / "cases" / f"{name}.toml")


@lru_cache(maxsize=None)
def relation_results(name: str, engine: str) -> dict:
    """The catalogue's results on one design; the explicit run only repeats the step rows."""
    only = STEP_IDS if engine == "explicit" else None
    ctx = CheckContext(design(name), Options(timeout_s=20.0, engine=engine))
    return {r.id: r for r in run_obligations(ctx, only=only)}


@pytest.mark.parametrize("engine", ["symbolic", "explicit"])
@pytest.mark.parametrize("name", NAMES)
def test_relation_counterexamples_follow_from_their_data(name, engine):
    for oid, r in relation_results(name, engine).items():
        if r.verdict != "violated":
            continue
        ce = r.counterexample
        assert ce is not None and ce.replayed, (name, oid)
        json.dumps(ce.data)                                   # the data is plain JSON
        CHECK[oid](design(name), ce.data, ce.summary)


def test_the_corpus_violates_every_relation_obligation_on_both_engines():
    """The check above is not vacuous: every row of the catalogue has violated
    counterexamples in the corpus, the step rows on both engines and with a disturbance."""
    seen = {(oid, eng) for name in NAMES for eng in ("symbolic", "explicit")
            for oid, r in relation_results(name, eng).items() if r.verdict == "violated"}
    assert {oid for oid, _ in seen} == set(RELATION_IDS)
    for oid in STEP_IDS:
        assert (oid, "explicit") in seen and (oid, "symbolic") in seen
        disturbed = [b for name in NAMES for eng in ("symbolic", "explicit")
                     for r in [relation_results(name, eng).get(oid)] if r is not None and r.verdict == "violated"
                     for b in r.counterexample.data["branches"] if b.get("w")]
        assert disturbed, oid


@pytest.mark.parametrize("engine", ["symbolic", "explicit"])
@pytest.mark.parametrize("name", ["w-excludes-0-1d", "w-excludes-0-2d", "paper-w-excludes-0"])
def test_disturbance_that_excludes_zero_gives_a_real_w(name, engine):
    """Issue 14's case: W excludes 0 and the step is violated; every branch along a map
    with a disturbance carries the w it used, in W, and the successor it gives."""
    d = design(name)
    for oid in STEP_IDS:
        r = relation_results(name, engine)[oid]
        assert r.verdict == "violated", (name, engine, oid, r.reason)
        for b in r.counterexample.data["branches"]:
            if "edge" not in b:
                continue
            _, [amap] = parse_edge(d, b["edge"], r.counterexample.data["mode"])
            if amap.E is not None:
                assert b["w"] is not None and in_box(amap.W, vec(b["w"]))


def test_the_check_rejects_a_nominal_successor_for_a_disturbed_map():
    """A branch with w = null (the nominal successor, w = 0 ∉ W) is refused by the check."""
    name = "w-excludes-0-1d"
    r = relation_results(name, "symbolic")["o.acsr.step"]
    ce = json.loads(json.dumps(r.counterexample.data))
    CHECK["o.acsr.step"](design(name), ce, r.counterexample.summary)
    b = ce["branches"][0]
    _, [amap] = parse_edge(design(name), b["edge"], ce["mode"])
    b["w"] = None
    b["plant_successor"] = [str(x) for x in affine(amap, vec(ce["plant_state"]), vec(ce["plant_input"]))]
    with pytest.raises(AssertionError, match="needs the w"):
        CHECK["o.acsr.step"](design(name), ce, r.counterexample.summary)


# ==================================================== the pipeline obligations
SMALL = ROOT / "tests" / "designs" / "small_loop.toml"


def _rel(d, role, **kw):
    return dataclasses.replace(d, relations={**d.relations, role: dataclasses.replace(d.relations[role], **kw)})


def _drop_a_successor(data):
    count: dict = {}
    for i, v, _ in data["transitions"]:
        count[(i, v)] = count.get((i, v), 0) + 1
    data["transitions"].pop(next(k for k, (i, v, _) in enumerate(data["transitions"]) if count[(i, v)] > 1))


def _foreign_initial(data):
    data["initial"] = sorted(set(data["initial"]) | {len(data["states"]) - 1})


def _input_map(data):
    states = sorted({i for i, v, _ in data["transitions"] if v == 0})
    data["input_map"] = [[states[1], 0, 1]]


def _automaton(mutate, tmp: Path) -> Design:
    from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
    d = load_design(SMALL)
    g = CheckContext(d).relation("c").grid
    data = build_sc(g, synthesize_spec(g, d.controller.specification)).to_json()
    mutate(data)
    p = tmp / f"sc-{mutate.__name__}.json"
    p.write_text(json.dumps(data))
    return dataclasses.replace(d, controller=dataclasses.replace(d.controller, automaton=str(p)))


PIPE_CASES = {
    **{f"pipeline/{p.stem}": (lambda tmp, p=p: load_design(p)) for p in PIPELINE},
    "small-loop": lambda tmp: load_design(SMALL),
    "c-kappa-tight": lambda tmp: _rel(load_design(SMALL), "c", kappa=F(4, 1000)),
    "c-beta-small": lambda tmp: _rel(load_design(SMALL), "c", beta=F(2, 5)),
    "o-kappa-tight": lambda tmp: _rel(load_design(SMALL), "o", kappa=F(1, 100)),
    "o-beta-small": lambda tmp: _rel(load_design(SMALL), "o", beta=F(2, 5)),
    "automaton-missing-successor": lambda tmp: _automaton(_drop_a_successor, tmp),
    "automaton-foreign-initial": lambda tmp: _automaton(_foreign_initial, tmp),
    "automaton-input-map": lambda tmp: _automaton(_input_map, tmp),
}


@pytest.fixture(scope="module")
def certs(tmp_path_factory):
    from relcheck.pipeline.certify import certify
    tmp = tmp_path_factory.mktemp("counterexamples")
    cache: dict = {}

    def get(name):
        if name not in cache:
            cache[name] = certify(PIPE_CASES[name](tmp), tightest=False)
        return cache[name]
    return get


def state_id(d, absname, mode, point) -> int:
    """Ŝ's state id of (mode, lattice point): mode index · cells + the row-major cell index."""
    a = d.abstractions[absname]
    lo = [math.ceil(x / (2 * eta)) for x, eta in zip(a.domain.lo, a.eta)]
    hi = [math.floor(x / (2 * eta)) for x, eta in zip(a.domain.hi, a.eta)]
    idx = 0
    for x, eta, l, h in zip(point, a.eta, lo, hi):
        k = F(x) / (2 * eta)
        assert k.denominator == 1 and l <= k <= h
        idx = idx * (h - l + 1) + int(k) - l
    return d.plant.modes.index(mode) * math.prod(h - l + 1 for l, h in zip(lo, hi)) + idx


def sc_rows(sc):
    return [tuple(int(x) for x in row) for row in np.asarray(sc.transitions).reshape(-1, 3)]


def sc_label(sc, v):
    lab = sc.inputs[v]
    return [str(F(x)) for x in lab] if isinstance(lab, tuple) else lab


def check_spec_asr(cert, ce, summary):
    d, sc = cert.design, cert.sc
    a = d.relations["c"].abstraction
    s = ce["state"]
    sid = state_id(d, a, s["mode"], vec(s["point"]))
    assert s["id"] == sid and sc.states[ce["controller_state"]] == sid
    i = ce["controller_state"]
    if ce["condition"] == 1:            # an initial controller state whose Ŝ state is not initial
        assert i in sc.initial
        assert (s["mode"], vec(s["point"])) not in [(m, vec(p)) for m, p in d.abstractions[a].initial]
        return
    v = next(v for v in range(sc.n_inputs) if [str(F(x)) for x in sc_label(sc, v)] ==
             [str(F(x)) for x in ce["controller_input"]])
    assert any(r[:2] == (i, v) for r in sc_rows(sc)), "û_C is enabled at x̂_C"
    uh = vec(ce["abstract_input"])
    assert uh == vec(d.abstractions[a].inputs[sc.base_input(i, v)])
    post = abstract_post(d, a, s["mode"], vec(s["point"]), uh)
    if ce["missing_successor"] is None:
        assert post == [] and "û ∉ Û(x̂)" in ce["reason"]
        return
    miss = ce["missing_successor"]
    assert (miss["mode"], vec(miss["point"])) in post and miss["id"] == state_id(d, a, miss["mode"], vec(miss["point"]))
    succ_c = sorted(sc.states[j] for (i2, v2, j) in sc_rows(sc) if (i2, v2) == (i, v))
    assert sorted(x["id"] for x in ce["controller_successors"]) == succ_c and miss["id"] not in succ_c
    assert f"({', '.join(miss['point'])})" in summary, summary


def check_restrictive_rc(cert, ce, summary):
    d, sc = cert.design, cert.sc
    a = d.relations["c"].abstraction
    lab = [str(F(x)) for x in ce["controller_input"]]
    v = next(v for v in range(sc.n_inputs) if [str(F(x)) for x in sc_label(sc, v)] == lab)
    (s1, s2), (u1, u2) = ce["states"], ce["abstract_inputs"]
    assert vec(u1) != vec(u2)
    for s, u in ((s1, u1), (s2, u2)):
        i = sc.states.index(state_id(d, a, s["mode"], vec(s["point"])))
        assert any(r[:2] == (i, v) for r in sc_rows(sc))
        assert vec(d.abstractions[a].inputs[sc.base_input(i, v)]) == vec(u)


def check_thm1(cert, ce, summary):
    """A c.acasr counterexample (step, init or monotone) at a state of S_C."""
    d, sc = cert.design, cert.sc
    assert ce["in_S_C"]
    a = d.relations["c"].abstraction
    if "branches" in ce:
        check_c_step(d, ce, summary)
        i = sc.states.index(state_id(d, a, ce["mode"], vec(ce["cell"]["point"])))
        j = [vec(u) for u in d.abstractions[a].inputs].index(vec(ce["abstract_input"]))
        assert any(sc.base_input(i, v) == j for (i2, v, _) in sc_rows(sc) if i2 == i)
    elif "abstract_initial" in ce:
        check_c_init(d, ce, summary)
    else:
        check_monotone("c")(d, ce, summary)


def _related_to(rel, listed, mode, x, eps, plant_first):
    pts = [vec(c["point"]) for c in listed if c["mode"] == mode]
    return any(within(rel, *((x, p) if plant_first else (p, x)), radius(rel, eps)) for p in pts)


def _successor(d, ce):
    """The plant successor of the data: recomputed from the edge's map without w (the
    closed-loop counterexamples carry no w; a disturbed map cannot be re-derived)."""
    dst, maps = parse_edge(d, ce["edge"], ce["mode"])
    xi, u = vec(ce["plant_state"]), vec(ce["plant_input"])
    assert in_U(d, u)
    if any(m.E is not None for m in maps):
        return None     # the closed-loop counterexamples record no w: not re-derivable (see the docstring)
    xp = vec(ce["plant_successor"])
    assert xp in [affine(m, xi, u) for m in maps]
    assert output(d, dst, xp) == vec(ce["measurement"])
    return dst, xi, u, xp


def check_thm2(cert, ce, summary):
    d, obs = cert.design, cert.controller.observer
    rel = d.relations["o"]
    eps = F(ce["epsilon"])
    assert rel.kappa <= eps <= obs.eps_star
    assert _related_to(rel, ce["observer_candidates"], ce["mode"], vec(ce["plant_state"]), eps, True)
    assert ce["observer_candidates"] == obs.describe(ce["observer_state"])
    got = _successor(d, ce)
    if got is None:
        return
    dst, xi, u, xp = got
    uc = vec(ce["o_input"])
    assert uc in matched(rel, ce["mode"], u, list(d.abstractions[rel.abstraction].inputs))
    j = [vec(x) for x in d.abstractions[rel.abstraction].inputs].index(uc)
    succ = obs.successors(ce["observer_state"], j)
    y = vec(ce["measurement"])
    if y not in succ:
        assert "no successor for the measurement" in summary
        return
    bound = rel.kappa + rel.beta * eps + rel.lam * dmap(rel.d, u, uc)
    nxt = [obs.grid.describe_state(s) for s in sorted(obs.beliefs[succ[y]])]
    assert not _related_to(rel, nxt, dst, xp, bound, True), "a candidate of the observer's successor is near"
    assert fmt(radius(rel, bound)) in summary and pt(xp) in summary


def check_thm4(cert, ce, summary):
    d, K = cert.design, cert.controller
    c, o = d.relations["c"], d.relations["o"]
    if "plant_initial" in ce:
        x0, mode = vec(ce["plant_initial"]), ce["mode"]
        assert any(s.mode == mode and (vec(s.point) == x0 if s.point is not None else in_box(s.box, x0))
                   for s in d.plant.initial)
        qid = K.initial_by_y.get(output(d, mode, x0))
        if qid is None:
            assert "no initial state for the measurement" in summary
            return
        assert not (_related_to(c, K.candidates_of(qid), mode, x0, c.kappa, False) and
                    _related_to(o, K.observer.describe(K.states[qid][1]), mode, x0, o.kappa, True))
        return
    e1, e2 = F(ce["epsilon1"]), F(ce["epsilon2"])
    assert c.kappa <= e1 <= K.eps1 and o.kappa <= e2 <= K.eps2
    q = ce["state"]
    assert ce["candidates"] == K.candidates_of(q)
    assert _related_to(c, ce["candidates"], ce["mode"], vec(ce["plant_state"]), e1, False)
    assert _related_to(o, ce["observer_candidates"], ce["mode"], vec(ce["plant_state"]), e2, True)
    got = _successor(d, ce)
    if got is None:
        return
    dst, xi, u, xp = got
    B = F(ce["bound"])
    assert B >= c.kappa + o.kappa + max(c.beta, o.beta) * (e1 + e2)
    y = vec(ce["measurement"])
    if y not in K.trans.get(q, {}):
        assert "no successor for the measurement" in summary
        return
    q2 = K.trans[q][y]
    if (c.scale, c.offset, o.scale, o.offset) != (1, 0, 1, 0):
        pytest.skip("the pair test below is written for unit radii")
    for hc in K.candidates_of(q2):
        for ho in K.observer.describe(K.states[q2][1]):
            if hc["mode"] != dst or ho["mode"] != dst:
                continue
            d1 = norm_of(c, [a - b for a, b in zip(vec(hc["point"]), xp)])
            d2 = norm_of(o, [a - b for a, b in zip(xp, vec(ho["point"]))])
            assert not (max(c.kappa, d1) + max(o.kappa, d2) <= B and d1 <= K.eps1 and d2 <= K.eps2), (hc, ho)


def check_thm3(cert, ce, summary):
    """Only the arithmetic of the data: the covering distance of the successor exceeds the
    bound, along a trace that ends at the reported successor."""
    assert F(ce["D_successor"]) > F(ce["bound"])
    tr = ce["trace"]
    assert tr and tr[-1]["to"] == ce["successor"] and tr[-1]["from"] == ce["state"]
    assert all(a["to"] == b["from"] for a, b in zip(tr, tr[1:]))
    assert fmt(F(ce["D_successor"])) in summary and fmt(F(ce["bound"])) in summary


PIPE_CHECK = {"spec.asr": check_spec_asr, "side.restrictive-rc": check_restrictive_rc,
              "thm1.state-feedback": check_thm1, "thm2.observer": check_thm2, "thm3.bold-rc": check_thm3,
              "thm4.closed-loop": check_thm4}


@pytest.mark.parametrize("name", sorted(PIPE_CASES))
def test_pipeline_counterexamples_follow_from_their_data(certs, name):
    cert = certs(name)
    for r in cert.results:
        if r.verdict != "violated":
            continue
        ce = r.counterexample
        assert ce is not None and ce.replayed and ce.summary, (name, r.id)
        json.dumps(ce.data)
        if r.id in CHECK:
            CHECK[r.id](cert.design, ce.data, ce.summary)
        elif r.id in PIPE_CHECK:
            PIPE_CHECK[r.id](cert, ce.data, ce.summary)


def test_pipeline_corpus_violates_the_checked_obligations(certs):
    seen = {r.id for name in PIPE_CASES for r in certs(name).results if r.verdict == "violated"}
    assert set(PIPE_CHECK) <= seen, set(PIPE_CHECK) - seen


@pytest.mark.parametrize("name,oid", [("o-kappa-tight", "thm2.observer"), ("c-beta-small", "thm4.closed-loop")])
def test_the_pipeline_check_rejects_a_tampered_measurement(certs, name, oid):
    cert = certs(name)
    ce = json.loads(json.dumps(cert.result(oid).counterexample.data))
    PIPE_CHECK[oid](cert, ce, cert.result(oid).counterexample.summary)
    ce["plant_successor"] = [str(F(x) + 1) for x in ce["plant_successor"]]
    with pytest.raises(AssertionError):
        PIPE_CHECK[oid](cert, ce, cert.result(oid).counterexample.summary)
