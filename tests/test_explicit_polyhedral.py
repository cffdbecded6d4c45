"""The explicit engine on polyhedral ∞-norms (‖v‖ = max_i |t_i·v|) and enclosed maps (the
term d of a sampled map, bounded under the engines' relaxation |ξ_j| ≤ M_j + e_j ρ(ε)):
the two engines agree on random designs, every violation replays and is checked here by an
independent oracle (its own rounding, norm and enclosure bound), the tightest κ is
confirmed at κ* and just below it, and the DC-DC draft (tests/designs/dcdc-poly-draft.toml:
24 directions, two sampled switched maps) is decided at a coarser lattice in the default
run and at its own 641,601 cells with ``-m slow``.
"""
from __future__ import annotations

import dataclasses
import sys
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parent))
from designs.gen import random_design  # noqa: E402
from test_counterexamples import affine, dmap, in_box, matched, on_lattice, plant_inputs, rnd, vec  # noqa: E402

from relcheck.io.loader import load_design  # noqa: E402
from relcheck.model.design import (AffineMap, Box, Design, Edge, GridAbstraction, InitialState, InputSet,  # noqa: E402
                                   MapRadius, Output, Plant, Relation)
from relcheck.obligations import def2, def3  # noqa: E402
from relcheck.obligations import explicit as ex  # noqa: E402
from relcheck.obligations.context import CheckContext, Options  # noqa: E402
from relcheck.obligations.explicit import engine as ex_engine  # noqa: E402
from relcheck.obligations.explicit import tables as ex_tables  # noqa: E402
from relcheck.obligations.explicit.tightest import explicit_tightest  # noqa: E402
from relcheck.obligations.tightest import smallest_beta  # noqa: E402

ENGINES = {"c": (def3.acasr_step, ex.explicit_acasr_step), "o": (def2.acsr_step, ex.explicit_acsr_step)}
DCDC = Path(__file__).parent / "designs" / "dcdc-poly-draft.toml"
TINY = F(1, 10 ** 9)


# ===================================================================== the oracle
def norm_value(rel, v) -> F:
    """max_i |t_i·v| (the directions, or diag(weights)), written here from the design."""
    n = len(v)
    rows = rel.directions or [[(rel.weights or (F(1),) * n)[i] if j == i else F(0) for j in range(n)]
                              for i in range(n)]
    return max(abs(sum((F(t) * F(x) for t, x in zip(row, v)), F(0))) for row in rows)


def abstract_post(d, absname, mode, x, u):
    """[(target mode, lattice point)] of (x, u) along the edges u enables (guards), from
    the centre maps; [] when u is disabled at x (block)."""
    a = d.abstractions[absname]
    out, outside = [], False
    for e in d.plant.edges:
        if e.source != mode or (e.when is not None and tuple(u) not in e.when):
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


def d_bound(amap, xi, u, w):
    """|d_k| ≤ Σ_j rA_kj |ξ_j| + Σ_p rB_kp |u_p| + rc_k + Σ_q rE_kq |w_q| (the exact bound)."""
    r = amap.radius
    out = []
    for k in range(len(xi)):
        b = sum((a * abs(x) for a, x in zip(r.A[k], xi)), F(0)) + sum((a * abs(x) for a, x in zip(r.B[k], u)), F(0))
        b += r.c[k]
        if r.E is not None and w is not None:
            b += sum((a * abs(x) for a, x in zip(r.E[k], w)), F(0))
        out.append(b)
    return out


def successor(amap, xi, u, w, d):
    out = []
    for i in range(len(xi)):
        v = sum((a * x for a, x in zip(amap.A[i], xi)), F(0)) + sum((b * x for b, x in zip(amap.B[i], u)), F(0))
        v += amap.c[i] + (sum((e * x for e, x in zip(amap.E[i], w)), F(0)) if w is not None else 0)
        out.append(v + (d[i] if d is not None else 0))
    return tuple(out)


def check_branch(d, rel, kappa, mode, xi, x_abs, u, u_abs, eps, br, abstract_first):
    """The branch's plant successor (with its w ∈ W and d within the exact bound) is farther
    than ρ(κ + βε + λd) from every abstract successor in its mode."""
    head, _, mp = br["edge"].partition(" (")
    src, dst = head.split("→")
    assert src == mode
    amap = d.plant.maps[mp.rstrip(")")]
    w = vec(br["w"]) if br["w"] is not None else None
    assert (w is None) == (amap.E is None) and (w is None or in_box(amap.W, w))
    dd = vec(br["d"]) if "d" in br else None
    if dd is not None:
        assert amap.radius is not None and all(abs(x) <= b for x, b in zip(dd, d_bound(amap, xi, u, w)))
    xp = successor(amap, xi, u, w, dd)
    assert xp == vec(br["plant_successor"])
    lam_d = rel.lam * (dmap(rel.d, u_abs, u) if abstract_first else dmap(rel.d, u, u_abs))
    bound = kappa + rel.beta * eps + lam_d
    rad = rel.scale * bound + rel.offset
    assert F(br["radius"]) == rad
    succ = [p for m, p in abstract_post(d, rel.abstraction, mode, x_abs, u_abs) if m == dst]
    assert sorted(vec(s["point"]) for s in br["abstract_successors"]) == sorted(succ)
    for p in succ:
        assert norm_value(rel, [a - b for a, b in zip(p, xp)]) > rad, (p, xp, rad)


def check_step(d, role, ce, kappa):
    """A step counterexample of Def. 3 (role c) or Def. 2 (role o), from the design alone."""
    rel, kappa = d.relations[role], F(kappa)
    a = d.abstractions[rel.abstraction]
    data = ce.data
    mode, xc, xi, eps = data["mode"], vec(data["cell"]["point"]), vec(data["plant_state"]), F(data["epsilon"])
    assert on_lattice(a, xc) and eps >= kappa
    assert norm_value(rel, [x - y for x, y in zip(xi, xc)]) <= rel.scale * eps + rel.offset
    vals, box = plant_inputs(d)
    if role == "c":
        uh = vec(data["abstract_input"])
        assert abstract_post(d, rel.abstraction, mode, xc, uh)
        assert sorted(vec(b["plant_input"]) for b in data["branches"]) == sorted(matched(rel, mode, uh, vals, box))
        for br in data["branches"]:
            check_branch(d, rel, kappa, mode, xi, xc, vec(br["plant_input"]), uh, eps, br, True)
        return
    u = vec(data["plant_input"])
    assert sorted(vec(b["abstract_input"]) for b in data["branches"]) == sorted(matched(rel, mode, u, list(a.inputs)))
    for br in data["branches"]:
        uc = vec(br["abstract_input"])
        if br.get("reason"):
            assert abstract_post(d, rel.abstraction, mode, xc, uc) == []
        else:
            check_branch(d, rel, kappa, mode, xi, xc, u, uc, eps, br, False)


def _checked(d, role, res, kappa):
    if res.verdict == "violated":
        assert res.counterexample is not None and res.counterexample.replayed, res.id
        check_step(d, role, res.counterexample, kappa)


def compare(design, *, timeout_s=3.0, split=None):
    """Both engines on every role; agreement where both decide; every violation checked."""
    ctx = CheckContext(design, Options(timeout_s=timeout_s, **({"decompose": split} if split is not None else {})))
    out = {}
    for role, (sym, exp) in ENGINES.items():
        kappa = design.relations[role].kappa
        e, s = exp(ctx, role), sym(ctx, role)
        _checked(design, role, e, kappa)
        _checked(design, role, s, kappa)
        if "unknown" not in (e.verdict, s.verdict):
            assert e.verdict == s.verdict, (role, s.verdict, e.verdict, s.counterexample and s.counterexample.summary,
                                            e.counterexample and e.counterexample.summary)
        out[role] = (s.verdict, e.verdict)
    return out


def _inf(seed, **kw):
    return random_design(seed, norms=("inf",), **kw)


# ============================================================ random designs
@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
@example(seed=2)          # pairs matching (several candidates): the joint route with the norm's rows
@example(seed=11)         # two maps into one target mode, disturbance
def test_engines_agree_on_polyhedral_norms(seed):
    compare(_inf(seed, directions=True))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
@example(seed=72)         # relaxed models in every group: the exact bound at one cell finds a real one
def test_engines_agree_on_enclosed_maps(seed):
    compare(_inf(seed, directions=seed % 2 == 0, radius=True))


# a table of seeds whose verdicts both engines decide: each option has holds and violated
HV = {"c": "holds", "o": "holds"}
VV = {"c": "violated", "o": "violated"}
DECIDED = {("d", 5): HV, ("d", 7): VV, ("r", 6): HV, ("r", 9): VV, ("dr", 6): HV, ("dr", 10): VV}


@pytest.mark.parametrize("opt,seed", sorted(DECIDED))
def test_table_of_decided_designs(opt, seed):
    out = compare(_inf(seed, directions="d" in opt, radius="r" in opt))
    for role, want in DECIDED[(opt, seed)].items():
        assert out[role] == (want, want), (role, out[role])


def test_the_options_change_only_what_they_name():
    plain = random_design(5)
    assert random_design(5, directions=False, radius=False) == plain
    d = random_design(5, norms=("inf",), directions=True, radius=True)
    assert all(m.radius is not None for m in d.plant.maps.values())
    assert all(3 <= len(r.directions) <= 8 for r in d.relations.values())


# ================================================= rows beyond the first n
def _design_2d(maps, *, directions, kappa, beta, eta=F(1, 2), lo=F(-2), hi=F(2)):
    plant = Plant(n=2, modes=("m",), maps=maps, edges=(Edge("m", "m", "f"),), inputs=InputSet.finite([(F(0),)]),
                  outputs={"m": Output.constant((0,))}, initial=(InitialState("m", point=(F(0), F(0))),))
    g = GridAbstraction(name="g", eta=(eta, eta), domain=Box((lo, lo), (hi, hi)), ties="half-up",
                        out_of_domain="block", inputs=((F(0),),), initial=(("m", (F(0), F(0))),))
    rels = {r: Relation(r, "g", kind, kappa, beta, directions=directions)
            for r, kind in (("c", "acASR"), ("o", "acSR"))}
    return Design("rows beyond n", plant, {"g": g}, rels)


def test_a_violation_on_a_row_beyond_the_first_n():
    # x' = A ξ + (2/5, 2/5) with A = diag(1/4, 1/4): at the cell 0 the successor's residual is
    # (−2/5, −2/5): the axes see 2/5 + ρ/4, the diagonal (1, 1) sees 4/5 + ρ/4 (the ball's
    # vertices (±1, 0), (0, ±1), ±(1, −1)); with κ = 1/2 and β = 1/2 only the third row fails
    # (the symbolic decomposition once asked the first 2n atoms only)
    A = ((F(1, 4), F(0)), (F(0), F(1, 4)))
    maps = {"f": AffineMap(A=A, B=((F(0),), (F(0),)), c=(F(2, 5), F(2, 5)))}
    rows = ((F(1), F(0)), (F(0), F(1)), (F(1), F(1)))
    d = _design_2d(maps, directions=rows, kappa=F(1, 2), beta=F(1, 2))
    for split in (True, False, "auto"):
        out = compare(d, split=split)
        assert out["c"] == ("violated", "violated") and out["o"] == ("violated", "violated")
    r = ex.explicit_acasr_step(CheckContext(d), "c")
    br = r.counterexample.data["branches"][0]
    xp = vec(br["plant_successor"])
    for s in br["abstract_successors"]:
        diff = [a - b for a, b in zip(vec(s["point"]), xp)]
        assert max(abs(x) for x in diff) <= F(br["radius"]) < abs(diff[0] + diff[1])    # only the diagonal row
    # the tightest κ: the diagonal row at ε = κ, 4/5 + κ/4 ≤ κ + κ/2, so κ* = 16/25
    ctx = CheckContext(d)
    kstar, attained, beta = ex.explicit_tightest_kappa(ctx, "c")
    assert (kstar, attained, beta) == (F(16, 25), True, F(1, 4))
    assert explicit_tightest(ctx, "c").kappa == kstar and smallest_beta(ctx, "c") == F(1, 4)
    assert ex.explicit_acasr_step(ctx, "c", kappa=kstar).verdict == def3.acasr_step(ctx, "c", kappa=kstar).verdict == "holds"
    below = kstar - TINY
    for fn in ENGINES["c"]:
        res = fn(ctx, "c", kappa=below)
        assert res.verdict == "violated"
        check_step(d, "c", res.counterexample, below)


# =========================================== the relaxation: undecided, never a verdict
def test_a_failure_of_the_relaxation_alone_is_undecided():
    # 1-D, x' = ξ/2 + d with |d| ≤ |ξ|/100 on the lattice k ∈ [−4, 4] (spacing 1): the odd
    # cells have residual 1/2 (ties half-up), the even ones 0.  β = 1/2 + 1/100 makes every
    # slope zero: exactly the worst cell needs κ ≥ 1/2 + 3/100 (k = −3, δ = −ε outward), the
    # relaxation |ξ| ≤ 4 + ρ asks 1/2 + 4/100.  Between the two the step holds but neither engine can
    # tell: unknown, never violated (and never an internal error).
    rad = MapRadius(A=((F(1, 100),),), B=((F(0),),), c=(F(0),))
    maps = {"f": AffineMap(A=((F(1, 2),),), B=((F(0),),), radius=rad)}
    plant = Plant(n=1, modes=("m",), maps=maps, edges=(Edge("m", "m", "f"),), inputs=InputSet.finite([(F(0),)]),
                  outputs={"m": Output.constant((0,))}, initial=(InitialState("m", point=(F(0),)),))
    g = GridAbstraction(name="g", eta=(F(1, 2),), domain=Box((F(-4),), (F(4),)), ties="half-up",
                        out_of_domain="block", inputs=((F(0),),), initial=(("m", (F(0),)),))
    beta = F(1, 2) + F(1, 100)
    rels = {r: Relation(r, "g", kind, F(1), beta) for r, kind in (("c", "acASR"), ("o", "acSR"))}
    d = Design("relaxed", plant, {"g": g}, rels)
    ctx = CheckContext(d)
    sym, exp = ENGINES["c"]
    seen = {}
    for kappa in (F(52, 100), F(53, 100), F(535, 1000), F(54, 100)):
        for name, fn in (("symbolic", sym), ("explicit", exp)):
            res = fn(ctx, "c", kappa=kappa)
            _checked(d, "c", res, kappa)
            seen[(kappa, name)] = res.verdict
            if res.verdict == "unknown":
                assert "relaxation" in res.reason
    # below the exact κ* = 53/100 the explicit engine finds a cell that fails exactly (the
    # symbolic engine's first model may be one of the relaxation only: undecided)
    assert seen[(F(52, 100), "explicit")] == "violated" and seen[(F(52, 100), "symbolic")] in ("violated", "unknown")
    assert [seen[(k, e)] for k in (F(53, 100), F(535, 1000)) for e in ("symbolic", "explicit")] == ["unknown"] * 4
    assert seen[(F(54, 100), "symbolic")] == seen[(F(54, 100), "explicit")] == "holds"
    # the tightest κ is the relaxation's: it holds there, the exact κ* lies below
    kstar = explicit_tightest(ctx, "c").kappa
    assert kstar == F(54, 100)


def test_exact_growth_beyond_beta_means_no_kappa_works():
    rad = MapRadius(A=((F(1, 10),),), B=((F(0),),), c=(F(0),))
    maps = {"f": AffineMap(A=((F(1, 2),),), B=((F(0),),), radius=rad)}
    plant = Plant(n=1, modes=("m",), maps=maps, edges=(Edge("m", "m", "f"),), inputs=InputSet.finite([(F(0),)]),
                  outputs={"m": Output.constant((0,))}, initial=(InitialState("m", point=(F(0),)),))
    g = GridAbstraction(name="g", eta=(F(1, 2),), domain=Box((F(-4),), (F(4),)), ties="half-up",
                        out_of_domain="block", inputs=((F(0),),), initial=(("m", (F(0),)),))
    rels = {r: Relation(r, "g", kind, F(1), F(11, 20)) for r, kind in (("c", "acASR"), ("o", "acSR"))}
    d = Design("expands", plant, {"g": g}, rels)     # growth 1/2 + 1/10 > β = 11/20 > 1/2
    ctx = CheckContext(d)
    assert smallest_beta(ctx, "c") == F(3, 5)
    ans = explicit_tightest(ctx, "c")
    assert ans.status == "none" and "expands" in ans.reason
    for role, (sym, exp) in ENGINES.items():
        res = exp(ctx, role)
        assert res.verdict == "violated"
        check_step(d, role, res.counterexample, F(1))


# ================================================================ tightest κ
@pytest.mark.parametrize("seed", [0, 1, 6, 15, 31, 39])     # 1, 15, 31, 39: exact LPs (sup_kappa)
@pytest.mark.parametrize("opt", ["d", "dr"])
def test_tightest_kappa_is_confirmed_by_both_engines(seed, opt):
    d = _inf(seed, directions=True, radius="r" in opt)
    ctx = CheckContext(d, Options(timeout_s=3.0))
    for role, (sym, exp) in ENGINES.items():
        ans = explicit_tightest(ctx, role)
        assert ans.status in ("exact", "none"), ans.reason
        if ans.status == "none":
            res = exp(ctx, role)
            assert res.verdict == "violated"
            check_step(d, role, res.counterexample, d.relations[role].kappa)
            continue
        at = "holds" if ans.attained else "violated"
        assert exp(ctx, role, kappa=ans.kappa).verdict == at
        assert sym(ctx, role, kappa=ans.kappa).verdict in (at, "unknown")
        if ans.kappa > 0:
            below = ans.kappa - min(TINY, ans.kappa / 2)
            for fn in (sym, exp):
                res = fn(ctx, role, kappa=below)
                _checked(d, role, res, below)
                # an enclosed map's κ* is the relaxation's: just below it, undecided at worst
                assert res.verdict in (("violated", "unknown") if "r" in opt else ("violated",)), (fn, res.reason)


# ====================================================== equivalences of the paths
def _answers(designs, roles=("c", "o"), data=True):
    """Verdicts (with the counterexamples' data) and closed-form tightest κ of the explicit
    engine; every counterexample checked by the oracle."""
    out = []
    for d in designs:
        c = CheckContext(d)
        for role in roles:
            r = ENGINES[role][1](c, role)
            _checked(d, role, r, d.relations[role].kappa)
            out.append((r.verdict, r.counterexample and r.counterexample.data if data else None))
            try:
                out.append(ex.explicit_tightest_kappa(c, role))
            except ex.ExplicitUnsupported as exc:
                out.append(str(exc))
    return out


def test_the_generic_form_reduces_to_the_weighted_one(monkeypatch):
    # the closed form of closed_poly on weighted norms of exact maps (forced) gives the same
    # verdicts, counterexamples and tightest κ as closed_inf
    designs = [random_design(s, norms=("inf",)) for s in range(20)]
    plain = _answers(designs)
    init = ex_engine.Engine.__init__

    def forced(self, *a, **kw):
        init(self, *a, **kw)
        self.generic = self.norm == "inf"
    monkeypatch.setattr(ex_engine.Engine, "__init__", forced)
    assert _answers(designs) == plain


@pytest.mark.parametrize("path", ["object", "int64-off"])
def test_the_int64_approximation_matches_python_integers(monkeypatch, path):
    # huge denominators (the sampled maps' dyadic centres) take the approximation with its
    # exact error bound; Python integers everywhere give the same answers (the witnesses may
    # differ: they are ranked by the approximate margins)
    designs = [_dcdc(F(1, 100), F(14, 1000)), _dcdc(F(1, 100), F(13, 1000)), _inf(7, directions=True, radius=True)]
    plain = _answers(designs, roles=("c",), data=False)
    assert {v for v, _ in plain[::2]} == {"holds", "violated"}
    if path == "object":
        monkeypatch.setattr(ex_tables, "APPROX_SPARE_BITS", 10 ** 6)     # never approximate
    else:
        monkeypatch.setattr(ex_tables, "INT64_SAFE", 1)                 # no int64 at all
    assert _answers(designs, roles=("c",), data=False) == plain


def test_row_ints_decides_ties_exactly():
    class Lat:
        k_lo, k_hi = (-10 ** 6,), (10 ** 6,)
    import numpy as np
    big = F(1, 3 * 2 ** 80)
    k = [np.array([-3, 0, 3, 10 ** 6], dtype=np.int64)]
    X = ex_tables.RowInts(Lat, [big], [F(0)], F(1, 7), k, k)       # X = k·big + 1/7
    assert X.kind == "approx"
    for p, kk in enumerate([-3, 0, 3, 10 ** 6]):
        assert X.value(p) == kk * big + F(1, 7)
    assert list(X.gt(F(1, 7))) == [False, False, True, True]      # the ties at 1/7 ± 3·big decided exactly
    assert list(X.gt(F(1, 7) - 3 * big)) == [False, True, True, True]
    assert X.max_abs() == 10 ** 6 * big + F(1, 7)


# ================================================================== the DC-DC
def _dcdc(eta=None, kappa=None):
    d = load_design(DCDC)
    if eta is None:
        return d
    a = dataclasses.replace(d.abstractions["c"], eta=(eta, eta))
    rel = dataclasses.replace(d.relations["c"], kappa=kappa if kappa is not None else d.relations["c"].kappa)
    return dataclasses.replace(d, abstractions={**d.abstractions, "c": a}, relations={**d.relations, "c": rel})


def test_dcdc_on_a_coarse_lattice():
    # 100 × 100 cells (η = 1/500 instead of 1/4000), the draft's 24 directions and sampled maps
    d = _dcdc(F(1, 500), F(353, 125000))
    ctx = CheckContext(d)
    assert ctx.relation("c").grid.ncells == 10 ** 4
    assert ex.explicit_acasr_step(ctx, "c").verdict == "holds"
    ans = explicit_tightest(ctx, "c")
    assert ans.status == "exact" and ans.attained and F(27, 10000) < ans.kappa < F(353, 125000)
    assert ex.explicit_tightest_kappa(ctx, "c")[0] == ans.kappa
    assert ex.explicit_acasr_step(ctx, "c", kappa=ans.kappa).verdict == "holds"
    below = ans.kappa - F(1, 10 ** 12)
    res = ex.explicit_acasr_step(ctx, "c", kappa=below)
    assert res.verdict == "violated"
    check_step(d, "c", res.counterexample, below)
    assert "d" in res.counterexample.data["branches"][0]        # the enclosure term is part of it
    assert smallest_beta(ctx, "c") < d.relations["c"].beta


@pytest.mark.slow
def test_dcdc_coarse_lattice_symbolic_agrees():
    d = _dcdc(F(1, 500), F(353, 125000))
    ctx = CheckContext(d, Options(timeout_s=600))
    kstar = explicit_tightest(ctx, "c").kappa
    assert def3.acasr_step(ctx, "c").verdict == "holds"
    res = def3.acasr_step(ctx, "c", kappa=kstar - F(1, 10 ** 12))
    assert res.verdict == "violated"
    check_step(d, "c", res.counterexample, kstar - F(1, 10 ** 12))


@pytest.mark.slow
def test_dcdc_draft():
    # 641,601 cells: holds at the claimed κ = 0.000353, violated (replayed) at 0.00034,
    # κ* ≈ 0.00035258 (attained) and violated just below it
    d = _dcdc()
    ctx = CheckContext(d, Options(timeout_s=600))
    assert ex.explicit_acasr_step(ctx, "c").verdict == "holds"
    res = ex.explicit_acasr_step(ctx, "c", kappa=F(34, 100000))
    assert res.verdict == "violated"
    check_step(d, "c", res.counterexample, F(34, 100000))
    ans = explicit_tightest(ctx, "c")
    assert ans.status == "exact" and ans.attained and F(352, 10 ** 6) < ans.kappa < F(353, 10 ** 6)
    assert ex.explicit_acasr_step(ctx, "c", kappa=ans.kappa).verdict == "holds"
    assert ex.explicit_acasr_step(ctx, "c", kappa=ans.kappa - F(1, 10 ** 12)).verdict == "violated"
