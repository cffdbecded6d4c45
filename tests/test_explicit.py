"""The explicit engine (relcheck.obligations.explicit) on the paper's example and on small
hand-made designs whose shapes need its other routes."""
from __future__ import annotations

import dataclasses
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.model.design import (AffineMap, Box, Design, Edge, GridAbstraction, InitialState, InputMatching,
                             InputSet, Output, Plant, Relation)
from relcheck.io.loader import load_design
from relcheck.obligations import explicit as ex
from relcheck.obligations.explicit import tables as ex_tables
from relcheck.obligations.def2 import acsr_step
from relcheck.obligations.def3 import acasr_step
from relcheck.obligations.context import CheckContext

ETA = F(5, 1000)


@pytest.fixture(scope="module")
def paper():
    return load_design()


@pytest.fixture(scope="module")
def ctx(paper):
    return CheckContext(paper)


def _with_relation(design, role, **kw):
    return dataclasses.replace(design, relations={**design.relations,
                                                  role: dataclasses.replace(design.relations[role], **kw)})


def _check_far(ce, norm="inf"):
    """Every branch: each abstract successor's distance exceeds the radius (re-read)."""
    assert ce.replayed
    for b in ce.data["branches"]:
        if "reason" in b:
            continue
        for s in b["abstract_successors"]:
            dist = s["distance"]
            if norm == "2":
                assert dist.startswith("sqrt(")
                val = F(dist[5:].split(" ")[0].rstrip(")"))
                assert val > F(b["radius"]) ** 2
            else:
                assert F(dist.split(" ")[0]) > F(b["radius"])


# ------------------------------------------------------------------- the paper
def test_paper_c_holds_at_eta(ctx):
    r = ex.explicit_acasr_step(ctx)
    assert r.verdict == "holds", r.reason
    assert r.engine == "explicit" and r.queries == 0 and r.route == ex.ROUTE_INF


@pytest.mark.parametrize("kappa", [F(4, 1000), F(99, 100) * ETA])
def test_paper_c_violated_below_eta(ctx, kappa):
    r = ex.explicit_acasr_step(ctx, kappa=kappa)
    assert r.verdict == "violated"
    ce = r.counterexample
    assert F(ce.data["epsilon"]) >= kappa
    _check_far(ce)


def test_paper_o_holds(ctx):
    r = ex.explicit_acsr_step(ctx)
    assert r.verdict == "holds", r.reason
    assert r.queries == 0


def test_paper_o_violated_below(ctx):
    r = ex.explicit_acsr_step(ctx, kappa=F(49, 1000))
    assert r.verdict == "violated"
    _check_far(r.counterexample)


def test_paper_tightest_kappa(ctx):
    assert ex.explicit_tightest_kappa(ctx, "c") == (F(1, 200), True, F(1, 2))
    assert ex.explicit_tightest_kappa(ctx, "o") == (F(1, 20), True, F(1, 2))


def test_paper_drop_semantics_violated_at_the_domain_edge(paper):
    d = dataclasses.replace(paper, abstractions={
        **paper.abstractions, "c": dataclasses.replace(paper.abstractions["c"], out_of_domain="drop")})
    c2 = CheckContext(d)
    r = ex.explicit_acasr_step(c2)
    assert r.verdict == "violated"
    ce = r.counterexample.data
    b = ce["branches"][0]
    assert b["abstract_successors"] == []            # removed by the drop semantics
    # the nominal abstract successor along that edge leaves the domain
    lat = c2.grids["c"].lattice
    mapname = b["edge"].split("(")[1].rstrip(")")
    nominal = d.plant.maps[mapname].apply([F(x) for x in ce["cell"]["point"]], [F(x) for x in ce["abstract_input"]])
    assert not lat.contains_k(lat.round_point(nominal))
    assert acasr_step(c2).verdict == "violated"


def test_paper_two_norm_violated_at_eta(paper):
    c2 = CheckContext(_with_relation(paper, "c", norm="2"))
    r = ex.explicit_acasr_step(c2)
    assert r.verdict == "violated"
    assert r.route == ex.ROUTE_NRA
    _check_far(r.counterexample, norm="2")


def test_paper_two_norm_holds_above_root_two_eta(paper):
    # ‖r‖₂ ≤ η√2 and ‖A‖₂ = β: κ = η√2 (rounded up) suffices in the 2-norm
    c2 = CheckContext(_with_relation(paper, "c", norm="2"))
    r = ex.explicit_acasr_step(c2, kappa=F(708, 100000))
    assert r.verdict == "holds", r.reason


def test_paper_one_norm_agrees_with_symbolic(paper):
    c1 = CheckContext(_with_relation(paper, "c", norm="1"))
    for kappa in (F(1, 100), F(1, 200)):
        e = ex.explicit_acasr_step(c1, kappa=kappa)
        s = acasr_step(c1, kappa=kappa)
        assert e.verdict == s.verdict
    assert ex.explicit_acasr_step(c1, kappa=F(1, 100)).verdict == "holds"
    r = ex.explicit_acasr_step(c1, kappa=F(1, 200))
    assert r.verdict == "violated"
    _check_far(r.counterexample, norm="1")


def test_bounded_epsilon_range(paper):
    # β = 0 < ‖A‖∞ = 1/2: the excess grows with ε, so every ε ≥ κ fails eventually, but on
    # [κ, ε_max] = [0.01, 0.01] the worst case is |r| + ε/2 = 0.005 + 0.005 = κ: holds.
    c0 = CheckContext(_with_relation(paper, "c", beta=F(0)))
    big = ex.explicit_acasr_step(c0, kappa=F(1, 100))
    assert big.verdict == "violated"
    assert F(big.counterexample.data["epsilon"]) > F(1, 100)
    assert acasr_step(c0, kappa=F(1, 100)).verdict == "violated"
    assert ex.explicit_acasr_step(c0, kappa=F(1, 100), eps_max=F(1, 100)).verdict == "holds"
    assert acasr_step(c0, kappa=F(1, 100), eps_max=F(1, 100)).verdict == "holds"
    r = ex.explicit_acasr_step(c0, kappa=F(1, 100), eps_max=F(101, 10000))
    assert r.verdict == "violated"
    assert acasr_step(c0, kappa=F(1, 100), eps_max=F(101, 10000)).verdict == "violated"
    assert ex.explicit_tightest_kappa(c0, "c")[0] is None


def test_big_integer_fallback_gives_the_same_answers(paper, monkeypatch):
    monkeypatch.setattr(ex_tables, "INT64_SAFE", 1)       # every residual through Python integers
    c = CheckContext(paper)
    assert ex.explicit_acasr_step(c).verdict == "holds"
    r = ex.explicit_acasr_step(c, kappa=F(4, 1000))
    assert r.verdict == "violated" and r.counterexample.replayed
    assert ex.explicit_tightest_kappa(c, "c") == (F(1, 200), True, F(1, 2))
    assert ex.explicit_acsr_step(c).verdict == "holds"


def test_explicit_package_does_not_import_z3():
    files = sorted(Path(ex.__file__).parent.glob("*.py"))
    assert len(files) > 5
    for f in files:
        src = f.read_text("utf-8")
        assert "import z3" not in src and "from z3" not in src, f.name


# ------------------------------------------------------------- hand-made shapes
def _design_1d(maps, edges, inputs, *, kappa, beta, ainputs=None, matching=InputMatching(), eta=F(1, 20),
               lo=F(-1), hi=F(1), out_of_domain="block", norm="inf"):
    modes = tuple(sorted({e.source for e in edges} | {e.target for e in edges}))
    plant = Plant(n=1, modes=modes, maps=maps, edges=tuple(edges), inputs=InputSet.finite(inputs),
                  outputs={m: Output.constant((0,)) for m in modes},
                  initial=(InitialState(modes[0], point=(F(0),)),))
    ain = tuple(tuple(F(x) for x in u) for u in (ainputs if ainputs is not None else inputs))
    g = GridAbstraction(name="g", eta=(eta,), domain=Box((lo,), (hi,)), ties="half-up",
                        out_of_domain=out_of_domain, inputs=ain, initial=((modes[0], (F(0),)),))
    rels = {"c": Relation("c", "g", "acASR", kappa, beta, norm=norm, matching=matching),
            "o": Relation("o", "g", "acSR", kappa, beta, norm=norm, matching=matching)}
    return Design("hand-made", plant, {"g": g}, rels)


def _agree(design, kappas, role, fn_e, fn_s):
    out = []
    for k in kappas:
        c = CheckContext(design)
        e, s = fn_e(c, role, kappa=k), fn_s(c, role, kappa=k)
        assert e.verdict == s.verdict, (k, e.verdict, s.verdict, e.reason, s.reason)
        for res in (e, s):
            if res.verdict == "violated":
                assert res.counterexample.replayed
        out.append(e)
    return out


def test_two_maps_into_one_mode_use_the_joint_route():
    # A = 0: along f the plant lands anywhere in [0, 1/10] (disturbance), along g exactly at
    # 1/10; both edges enter mode m, so the abstract successors there are {0, 1/10}.  Either
    # successor alone covers [0, 1/10] only with radius ≥ 1/10, the two together with ≥ 1/20.
    zero = ((F(0),),)
    maps = {"f": AffineMap(A=zero, B=zero, E=((F(1),),), W=Box((F(0),), (F(1, 10),))),
            "g": AffineMap(A=zero, B=zero, c=(F(1, 10),))}
    d = _design_1d(maps, [Edge("m", "m", "f"), Edge("m", "m", "g")], [(F(0),)], kappa=F(1, 20), beta=F(0))
    res = _agree(d, [F(1, 25), F(49, 1000), F(1, 20), F(3, 40), F(1, 10)], "c", ex.explicit_acasr_step, acasr_step)
    assert [r.verdict for r in res] == ["violated", "violated", "holds", "holds", "holds"]
    assert all(r.queries > 0 and r.route == ex.ROUTE_LRA for r in res[:4])
    res = _agree(d, [F(49, 1000), F(1, 20)], "o", ex.explicit_acsr_step, acsr_step)
    assert [r.verdict for r in res] == ["violated", "holds"]
    with pytest.raises(ex.ExplicitUnsupported):
        ex.explicit_tightest_kappa(CheckContext(d), "c")


def test_several_matched_inputs_share_the_plant_state():
    # û = 0 is matched to u ∈ {−1/10, 1/10}: u may depend on ξ (∀ξ ∃u), so the condition can
    # hold although neither u works for every ξ
    maps = {"f": AffineMap(A=((F(1, 2),),), B=((F(1),),))}
    pairs = (((F(0),), (F(-1, 10),)), ((F(0),), (F(1, 10),)))
    d = _design_1d(maps, [Edge("m", "m", "f")], [(F(-1, 10),), (F(1, 10),)], ainputs=[(F(0),)],
                   kappa=F(1, 20), beta=F(1, 2), matching=InputMatching("pairs", pairs=pairs))
    res = _agree(d, [F(1, 40), F(1, 20), F(1, 10), F(3, 20), F(1, 5)], "c", ex.explicit_acasr_step, acasr_step)
    assert {r.verdict for r in res} == {"holds", "violated"}
    with pytest.raises(ex.ExplicitUnsupported):
        ex.explicit_tightest_kappa(CheckContext(d), "c")


def test_disabled_abstract_input_violates_def2():
    # the successor of the right edge leaves the domain: û is blocked there, and Def. 2
    # needs an enabled ǔ for every plant state
    maps = {"f": AffineMap(A=((F(1, 2),),), B=((F(1),),))}
    d = _design_1d(maps, [Edge("m", "m", "f")], [(F(3, 4),)], kappa=F(1, 10), beta=F(1, 2))
    c = CheckContext(d)
    r = ex.explicit_acsr_step(c, "o")
    assert r.verdict == "violated"
    assert r.counterexample.data["branches"][0]["reason"] == "disabled at the cell"
    assert acsr_step(c, "o").verdict == "violated"
    assert ex.explicit_tightest_kappa(c, "o")[0] is None
    # Def. 3 only quantifies over enabled inputs: it holds
    assert ex.explicit_acasr_step(c, "c").verdict == acasr_step(c, "c").verdict == "holds"


def test_disturbance_is_absorbed_by_kappa():
    W = Box((F(-1, 40),), (F(1, 40),))
    maps = {"f": AffineMap(A=((F(1, 4),),), B=((F(1, 10),),), E=((F(1),),), W=W)}
    d = _design_1d(maps, [Edge("m", "m", "f")], [(F(1, 10),)], kappa=F(1, 10), beta=F(1, 4))
    c = CheckContext(d)
    kstar, attained, sb = ex.explicit_tightest_kappa(c, "c")
    assert attained and sb == F(1, 4)
    # rounding error ≤ η = 1/20 plus the disturbance 1/40: κ* ≤ 3/40
    assert F(1, 20) <= kstar <= F(3, 40)
    assert ex.explicit_acasr_step(c, "c", kappa=kstar).verdict == "holds"
    below = ex.explicit_acasr_step(c, "c", kappa=kstar - F(1, 10 ** 9))
    assert below.verdict == "violated" and below.counterexample.data["branches"][0]["w"] is not None
    assert acasr_step(c, "c", kappa=kstar).verdict == "holds"
    assert acasr_step(c, "c", kappa=kstar - F(1, 10 ** 9)).verdict == "violated"


def test_plant_input_box_is_unknown_for_def2(paper):
    box = InputSet("box", box=Box((F(0),), (F(64, 1000),)))
    d = dataclasses.replace(paper, plant=dataclasses.replace(paper.plant, inputs=box))
    r = ex.explicit_acsr_step(CheckContext(d))
    assert r.verdict == "unknown" and "box" in r.reason
    with pytest.raises(ex.ExplicitUnsupported):
        ex.explicit_tightest_kappa(CheckContext(_with_relation(paper, "c", norm="2")), "c")


def test_big_integer_fallback_matches_int64_on_random_designs(monkeypatch):
    import sys
    sys.path.insert(0, str(Path(__file__).parent))
    from designs.gen import random_design

    def answers():
        out = []
        for seed in range(25):
            c = CheckContext(random_design(seed, norms=("inf", "1")))
            row = [ex.explicit_acasr_step(c).verdict, ex.explicit_acsr_step(c).verdict]
            for role in ("c", "o"):
                try:
                    row.append(ex.explicit_tightest_kappa(c, role))
                except ex.ExplicitUnsupported:
                    row.append("unsupported")
            out.append(row)
        return out
    plain = answers()
    monkeypatch.setattr(ex_tables, "INT64_SAFE", 1)
    assert answers() == plain


def test_huge_denominators_take_the_exact_big_integer_path():
    # B = 1/(10^19 + 1): the integer residuals exceed 2^62
    big = 10 ** 19 + 1
    maps = {"f": AffineMap(A=((F(1, 2),),), B=((F(1, big),),))}
    d = _design_1d(maps, [Edge("m", "m", "f")], [(F(1),)], kappa=F(1, 20), beta=F(1, 2))
    c = CheckContext(d)
    kstar, attained, _ = ex.explicit_tightest_kappa(c, "c")
    assert attained and F(1, 40) < kstar <= F(1, 20)
    assert ex.explicit_acasr_step(c, "c", kappa=kstar).verdict == "holds"
    assert acasr_step(c, "c", kappa=kstar).verdict == "holds"
    tiny = F(1, big * 10)
    r = ex.explicit_acasr_step(c, "c", kappa=kstar - tiny)
    assert r.verdict == "violated" and r.counterexample.replayed
    assert acasr_step(c, "c", kappa=kstar - tiny).verdict == "violated"
