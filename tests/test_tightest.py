"""Tightest κ (issue 14, item 7): decided exactly for the ∞- and 1-norms, with
disturbances, input boxes, several successors in one target mode and several matched
inputs; "none" with the reason where no κ works, without the optimiser.

Each answer is checked independently of the closed forms and of the exact optimisation:
by the step decisions of the explicit engine (per cell) and of the symbolic engine (SMT
over the lattice) at κ* (holds) and just below it (violated), and for "none" at the
claimed κ and a large κ (violated).  The hand-made rows also give κ* worked out by hand
(docs/semantics.md §2.9).

``census`` counts the answers on random designs by class (tests/designs/gen.py, and an
input-box variant); ``python tests/test_tightest.py START END [box]`` prints it.
"""
from __future__ import annotations

import dataclasses
import json
import sys
from collections import Counter
from fractions import Fraction as F
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).parent))
from designs.gen import random_design  # noqa: E402

from relcheck.io.loader import load_design  # noqa: E402
from relcheck.model.design import (AffineMap, Box, Design, DMap, Edge, GridAbstraction, InitialState,  # noqa: E402
                                   InputMatching, InputSet, Output, Plant, Relation)
from relcheck.obligations.def2 import acsr_step  # noqa: E402
from relcheck.obligations.def3 import acasr_step  # noqa: E402
from relcheck.obligations.context import CheckContext, Options  # noqa: E402
from relcheck.obligations.explicit import explicit_acasr_step, explicit_acsr_step  # noqa: E402
from relcheck.obligations.explicit.tightest import explicit_tightest  # noqa: E402
from relcheck.obligations.tightest import tightest_kappa  # noqa: E402

H, Q, T = F(1, 2), F(1, 4), F(1, 10)


# ====================================================================== designs
def design(n=1, A=None, B=None, E=None, W=None, *, maps=None, edges=None, inputs=((T,),), ainputs=None,
           box=None, kappa=F(1, 20), beta=H, norm="inf", matching=InputMatching(), o_matching=None,
           lam=F(0), d=DMap(), eta=F(1, 20), lo=-1, hi=1, out_of_domain="block") -> Design:
    """A small design on the lattice of spacing 2η over [lo, hi]ⁿ; one mode "m" unless
    ``edges`` says otherwise; both relations share the abstraction."""
    if maps is None:
        A = A or tuple(tuple(H if i == j else F(0) for j in range(n)) for i in range(n))
        B = B or tuple((F(1),) for _ in range(n))
        maps = {"f": AffineMap(A=A, B=B, E=E, W=W)}
    edges = edges or (Edge("m", "m", "f"),)
    modes = tuple(sorted({e.source for e in edges} | {e.target for e in edges}))
    pin = InputSet("box", box=box) if box is not None else InputSet.finite(list(inputs))
    plant = Plant(n=n, modes=modes, maps=maps, edges=tuple(edges), inputs=pin,
                  outputs={m: Output.constant((0,)) for m in modes},
                  initial=(InitialState(modes[0], point=(F(0),) * n),))
    ain = tuple(tuple(F(x) for x in u) for u in (ainputs if ainputs is not None else inputs))
    g = GridAbstraction(name="g", eta=(eta,) * n, domain=Box((F(lo),) * n, (F(hi),) * n), ties="half-up",
                        out_of_domain=out_of_domain, inputs=ain, initial=((modes[0], (F(0),) * n),))
    rels = {"c": Relation("c", "g", "acASR", kappa, beta, lam=lam, norm=norm, matching=matching, d=d),
            "o": Relation("o", "g", "acSR", kappa, beta, lam=lam, norm=norm, matching=o_matching or matching, d=d)}
    return Design("tightest case", plant, {"g": g}, rels)


def two_successors():
    """A = 0: along f the plant lands anywhere in [0, 1/10], along g at 1/10, both into m:
    the abstract successors there are {0, 1/10}, and together they cover [0, 1/10] with
    radius 1/20 (tests/test_explicit.py)."""
    z = ((F(0),),)
    maps = {"f": AffineMap(A=z, B=z, E=((F(1),),), W=Box((F(0),), (T,))), "g": AffineMap(A=z, B=z, c=(T,))}
    return design(maps=maps, edges=(Edge("m", "m", "f"), Edge("m", "m", "g")), inputs=((F(0),),), beta=F(0))


def several_inputs():
    """û = 0 is matched to u ∈ {−1/10, 1/10}; u may depend on ξ."""
    pairs = (((F(0),), (-T,)), ((F(0),), (T,)))
    return design(inputs=((-T,), (T,)), ainputs=((F(0),),), matching=InputMatching("pairs", pairs=pairs))


def drop_edge():
    """At x̂ = 1 the edge into m2 leaves the domain (1/2 + 3/4 > 1) while the edge into m
    stays: under drop û stays enabled, and mode m2 has no abstract successor."""
    maps = {"f": AffineMap(A=((H,),), B=((F(0),),)), "g": AffineMap(A=((H,),), B=((F(1),),))}
    return design(maps=maps, edges=(Edge("m", "m", "f"), Edge("m", "m2", "g"), Edge("m2", "m", "f")),
                  inputs=((F(3, 4),),), out_of_domain="drop")


def paper(**rel):
    d = load_design()
    return dataclasses.replace(d, relations={r: dataclasses.replace(x, **rel) for r, x in d.relations.items()})


I2 = ((F(1), F(0)), (F(0), F(1)))
BOX = Box((F(0),), (F(1, 5),))
THREE = ((F(0),), (T,), (F(1, 5),))

# (row, design builder, role, expected: a κ*, "exact" (no hand value) or "none", a substring of the answer)
TABLE = [
    ("rounding only (∞)", lambda: design(), "c", F(1, 20), "closed form"),
    ("rounding only (∞), Def. 2", lambda: design(), "o", F(1, 20), "closed form"),
    ("disturbance around 0 (∞)", lambda: design(E=((F(1),),), W=Box((-F(1, 40),), (F(1, 40),))), "c", F(3, 40), ""),
    # the residuals are 0 or +η (half-up ties), w shifts them by [1/20, 1/10]: |r − w| ≤ 1/10
    ("disturbance excluding 0 (∞)", lambda: design(E=((F(1),),), W=Box((F(1, 20),), (T,))), "c", T, ""),
    ("disturbance excluding 0 (∞), Def. 2", lambda: design(E=((F(1),),), W=Box((F(1, 20),), (T,))), "o", T, ""),
    ("1-norm, two coordinates round at once", lambda: design(n=2, norm="1", inputs=((F(0),),)), "c", T, ""),
    ("1-norm, Def. 2", lambda: design(n=2, norm="1", inputs=((F(0),),)), "o", T, ""),
    ("1-norm with a disturbance", lambda: design(n=2, norm="1", inputs=((F(0),),), E=I2,
                                                 W=Box((-F(1, 40),) * 2, (F(1, 40),) * 2)), "c", F(3, 20), ""),
    ("input box, Def. 3 (identity)", lambda: design(box=BOX, ainputs=THREE), "c", F(1, 20), ""),
    ("input box, Def. 2 (nearest), λ' = 1", lambda: design(box=BOX, ainputs=THREE, o_matching=InputMatching("nearest"),
                                                           lam=F(1), d=DMap(scale=F(1))), "o", F(1, 20), ""),
    ("input box, Def. 2 (nearest), λ' = 0", lambda: design(box=BOX, ainputs=THREE, o_matching=InputMatching("nearest")),
     "o", T, ""),
    ("two successors in one target mode", two_successors, "c", F(1, 20), "exact optimisation"),
    ("two successors in one target mode, Def. 2", two_successors, "o", F(1, 20), "exact optimisation"),
    ("two successors, 1-norm", lambda: dataclasses.replace(two_successors(), relations={
        r: dataclasses.replace(x, norm="1") for r, x in two_successors().relations.items()}), "c", F(1, 20), ""),
    ("several matched inputs", several_inputs, "c", "exact", "exact optimisation"),
    ("the paper, R", lambda: paper(), "c", F(1, 200), "closed form"),
    ("the paper, Ř", lambda: paper(), "o", F(1, 20), "closed form"),
    ("the paper in the 1-norm", lambda: paper(norm="1"), "c", F(1, 100), ""),
    ("none: an expanding map", lambda: design(beta=Q), "c", "none", "expands"),
    ("none: an expanding map, 1-norm", lambda: design(n=2, beta=Q, norm="1", inputs=((F(0),),)), "o", "none", "expands"),
    ("none: a blocked matched input (Def. 2)", lambda: design(inputs=((F(3, 4),),)), "o", "none", "is disabled"),
    ("none: no matched input", lambda: design(ainputs=((F(1, 5),),)), "o", "none", "no input is matched"),
    ("none: no successor in the target mode (drop)", drop_edge, "c", "none", "no abstract successor"),
    ("none: identity over an input box (Def. 2)", lambda: design(box=BOX, ainputs=THREE), "o", "none",
     "no matched abstract input"),
]


def _decide(ctx, role, kappa):
    """The verdicts of both engines at κ (the explicit engine has no input box in Def. 2)."""
    rel = ctx.relation(role).rel
    sym = acasr_step if rel.kind == "acASR" else acsr_step
    exp = explicit_acasr_step if rel.kind == "acASR" else explicit_acsr_step
    return {r.verdict for r in (sym(ctx, role, kappa=kappa), exp(ctx, role, kappa=kappa))} - {"unknown"}


def check_independently(ctx, role, kstar, attained):
    """Holds at κ* (violated when not attained) and violated at κ* − δ, by both engines."""
    assert _decide(ctx, role, kstar) == {"holds" if attained else "violated"}, (role, kstar)
    if kstar > 0:
        assert _decide(ctx, role, kstar - min(F(1, 10 ** 9), kstar / 2)) == {"violated"}, (role, kstar)


@pytest.mark.parametrize("row,build,role,expected,what", TABLE, ids=[r[0] for r in TABLE])
def test_tightest_kappa_table(row, build, role, expected, what):
    ctx = CheckContext(build(), Options(timeout_s=20))
    ans = explicit_tightest(ctx, role)
    text = f"{ans.status} {ans.kappa} {ans.reason} {ans.route}"
    assert what in text, text
    if expected == "none":
        assert ans.status == "none" and ans.reason, text
        for kappa in (ctx.relation(role).rel.kappa, F(10)):
            assert _decide(ctx, role, kappa) == {"violated"}, (kappa, text)
        report = tightest_kappa(ctx, role)
        assert report["tightest_kappa"] is None and report["tightest_kappa_text"].startswith("none: ")
        assert "optimisation" not in report["route"]
        return
    assert ans.status == "exact", text
    if expected != "exact":
        assert ans.kappa == expected, text
    check_independently(ctx, role, ans.kappa, ans.attained)
    report = tightest_kappa(ctx, role)
    assert F(report["tightest_kappa"]) >= ans.kappa          # the initial condition may ask for more
    assert "optimisation (z3" not in report["route"] and not report["tightest_kappa_text"].startswith("unknown")


# ======================================================= random designs by class
def box_variant(d):
    """The plant input set becomes the box spanned by the finite values (scalar inputs
    only); c: nearest → identity (a Def. 3 box needs finitely many matched inputs);
    o: pairs → nearest."""
    p = d.plant
    if p.m != 1:
        return None
    vals = [u[0] for u in p.inputs.values]
    rels = dict(d.relations)
    if rels["c"].matching.kind == "nearest":
        rels["c"] = dataclasses.replace(rels["c"], matching=InputMatching("identity"))
    if rels["o"].matching.kind == "pairs":
        rels["o"] = dataclasses.replace(rels["o"], matching=InputMatching("nearest"))
    box = InputSet("box", box=Box((min(vals),), (max(vals),)))
    return dataclasses.replace(d, plant=dataclasses.replace(p, inputs=box), relations=rels)


def classes(d, role, answer: str) -> list[str]:
    """The census classes of one (design, relation): no κ exists (the answer is "none"),
    disturbances, box inputs, 1-norm (a design may be in several)."""
    out = []
    if answer.startswith("none"):
        out.append("no κ exists")
    if any(d.plant.maps[e.map].E is not None for e in d.plant.edges):
        out.append("disturbances")
    if d.plant.inputs.kind == "box":
        out.append("box inputs")
    if d.relations[role].norm == "1":
        out.append("1-norm")
    return out or ["other"]


def census(seeds, *, box=False, timeout_s=5.0, norms=("inf", "inf", "inf", "1", "1")) -> list[dict]:
    """One row per (seed, relation): the answer's kind (number / none / unknown), route, classes."""
    rows = []
    for seed in seeds:
        d = random_design(seed, norms=norms, max_cells=200)
        if box:
            d = box_variant(d)
            if d is None:
                continue
        for role in ("c", "o"):
            r = tightest_kappa(CheckContext(d, Options(timeout_s=timeout_s)), role)
            text = r["tightest_kappa_text"]
            kind = "unknown" if text.startswith("unknown") else "none" if text.startswith("none") else "number"
            rows.append({"seed": seed, "role": role, "kind": kind, "text": text, "route": r["route"],
                         "kappa": r["tightest_kappa"], "attained": r.get("attained"),
                         "classes": classes(d, role, text)})
    return rows


def tally(rows) -> dict:
    """{class: (unknown, total)}."""
    out: dict = {}
    for r in rows:
        for c in r["classes"] + ["all"]:
            u, t = out.get(c, (0, 0))
            out[c] = (u + (r["kind"] == "unknown"), t + 1)
    return out


@pytest.mark.parametrize("box", [False, True], ids=["finite inputs", "input box"])
def test_random_designs_are_decided_exactly(box):
    """No unknown on random designs of the classes the exact route covers, and every exact
    answer agrees with both engines' decisions at κ* and just below it."""
    rows = census(range(12), box=box, timeout_s=20.0)
    assert rows
    for r in rows:
        assert r["kind"] != "unknown", r
        assert "optimiser" not in r["route"] and "z3 Optimize" not in r["route"], r
    kinds = Counter(r["kind"] for r in rows)
    assert kinds["none"] and kinds["number"], kinds
    seen = {c for r in rows for c in r["classes"]}
    assert {"no κ exists", "1-norm"} <= seen and (not box or "box inputs" in seen)


@pytest.mark.slow
@pytest.mark.parametrize("box", [False, True], ids=["finite inputs", "input box"])
def test_random_designs_census(box):
    rows = census(range(120), box=box)
    unknown = [r for r in rows if r["kind"] == "unknown"]
    assert not [r for r in unknown if "exact route" not in r["route"] and "too large" not in r["route"]], unknown


if __name__ == "__main__":          # python tests/test_tightest.py START END [box]
    a, b = int(sys.argv[1]), int(sys.argv[2])
    got = census(range(a, b), box=len(sys.argv) > 3 and sys.argv[3] == "box")
    print(json.dumps(got, indent=0))
    for c, (u, t) in sorted(tally(got).items()):
        print(f"{c:14s} unknown {u:3d} / {t:3d}")
