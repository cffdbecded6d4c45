"""Continuous-time maps in designs (issue 13, docs/semantics.md §1.13): the loader's
validated enclosure, the relation check over the enclosure term d, its counterexample, the
exact centres and radii of `relcheck show --json`, and the loader's refusals.

tests/test_sampled.py checks relcheck.model.sampled.discretise itself; here the designs of
tests/designs/sampled/ go through the loader, the checks and the command line, and every
number is compared with an independent closed form computed by mpmath at 50 digits:
ẋ = −x + u sampled over τ = 1/2 has Φ = e^{−1/2} and Γ = 1 − e^{−1/2}, and since β > Φ the
acASR step's worst ε is κ, so c.acasr.step holds exactly when the worst rounding error e*
of the lattice satisfies e* ≤ κ (1 + β − Φ) (the plant state at distance ε from x̂ adds Φε).
"""
from __future__ import annotations

import functools
import json
import math
from fractions import Fraction as F
from pathlib import Path

import mpmath
import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.catalogue import BY_ID
from relcheck.obligations.context import CheckContext, Options

from test_cli import assert_bad_input, run

SAMPLED = Path(__file__).parent / "designs" / "sampled"
DPS = 50
SLACK = F(1, 10 ** 45)            # the mpmath values are accurate to far better than this
TAU, BETA, ETA, U = F(1, 2), F(7, 10), F(1, 40), (F(1, 4), F(3, 4))


def mp_frac(x) -> F:
    """The exact rational value of an mpmath number (mpf is man · 2^exp)."""
    assert mpmath.isfinite(x)
    sign, man, exp, _ = x._mpf_
    return (-1) ** sign * F(man) * F(2) ** exp


def mp_of(x: F):
    return mpmath.mpf(x.numerator) / x.denominator


def _contains(centre: F, radius: F, value) -> bool:
    return abs(mp_frac(value) - centre) <= radius + SLACK


def _run(design, oid="c.acasr.step", engine="auto"):
    return BY_ID[oid].run(CheckContext(design, Options(engine=engine)))


def _round(x: F, eta: F) -> F:
    """The lattice point 2ηk nearest to x, ties upwards (half-up, the designs' rule)."""
    return 2 * eta * math.floor(x / (2 * eta) + F(1, 2))


def _phi():
    with mpmath.workdps(DPS):
        return mpmath.exp(-mp_of(TAU))


def _errors(design) -> dict:
    """e(x̂, u) = |x̂' − (e^{−τ} x̂ + (1 − e^{−τ}) u)| for every cell and input, where x̂' is
    the lattice rounding of the centre map's image (the abstraction is built from the
    centre, §1.13) and the second term the true sampled map's (mpmath, 50 digits)."""
    m = design.plant.maps["f"]
    [[a]], [[b]] = m.A, m.B
    out = {}
    with mpmath.workdps(DPS):
        phi = mpmath.exp(-mp_of(TAU))
        for k in range(21):
            xh = 2 * ETA * k
            for u in U:
                out[(xh, u)] = abs(mp_of(_round(a * xh + b * u, ETA)) - (phi * mp_of(xh) + (1 - phi) * mp_of(u)))
    return out


# ------------------------------------------------------------------ the enclosure
def test_the_loaded_map_encloses_the_closed_form():
    m = load_design(SAMPLED / "holds.toml").plant.maps["f"]
    assert m.radius is not None and m.source is not None and m.source.tau == TAU
    [[a]], [[b]], [c] = m.A, m.B, m.c
    [[ra]], [[rb]], [rc] = m.radius.A, m.radius.B, m.radius.c
    with mpmath.workdps(DPS):
        phi = mpmath.exp(-mp_of(TAU))
        assert _contains(a, ra, phi) and _contains(b, rb, 1 - phi)
    assert c == 0 and rc == 0                                          # no c: an exact zero
    assert 0 < ra <= F(1, 2 ** 60) and 0 < rb <= F(1, 2 ** 60)          # the default tolerance
    assert not abs(mp_frac(phi) - a) <= ra / 4                          # the radius is needed (not vacuous)


# ------------------------------------------------------------------ the step, against κ*
STEP_CASES = [("holds", F(1, 40)), ("tight", F(226, 10000)), ("kappa-small", F(224, 10000))]


@pytest.mark.parametrize("name,kappa", STEP_CASES, ids=[c[0] for c in STEP_CASES])
def test_step_verdict_matches_the_closed_form(name, kappa):
    design = load_design(SAMPLED / f"{name}.toml")
    rel = design.relations["c"]
    assert (rel.kappa, rel.beta) == (kappa, BETA) and design.abstractions["c"].eta == (ETA,)
    worst = max(_errors(design).values())
    with mpmath.workdps(DPS):
        margin = mp_of(kappa) * (1 + mp_of(BETA) - _phi()) - worst
    assert abs(margin) > mpmath.mpf(10) ** -6          # far from the edge: d (~2⁻⁷⁰) cannot tip it
    expected = "holds" if margin > 0 else "violated"
    for engine in ("symbolic", "explicit", "auto"):        # auto: the explicit engine first for enclosed maps
        r = _run(design, engine=engine)
        assert r.verdict == expected, (engine, r.verdict, r.reason)


def test_kappa_threshold_lies_between_tight_and_kappa_small():
    worst = max(_errors(load_design(SAMPLED / "tight.toml")).values())
    with mpmath.workdps(DPS):
        kstar = worst / (1 + mp_of(BETA) - _phi())
    assert mp_of(F(224, 10000)) < kstar < mp_of(F(226, 10000))
    assert float(kstar) == pytest.approx(0.0224711, abs=1e-7)


def test_explicit_engine_decides_enclosed_maps_like_the_symbolic_one():
    """The explicit engine's closed form with the enclosure term (docs/semantics.md §1.13)
    and the symbolic engine agree on the violated design, each counterexample replayed."""
    design = load_design(SAMPLED / "kappa-small.toml")
    for engine in ("explicit", "symbolic"):
        r = _run(design, engine=engine)
        assert r.verdict == "violated" and r.counterexample.replayed, engine
        data = r.counterexample.data
        [branch] = data["branches"]
        xi, u = [F(x) for x in data["plant_state"]], [F(x) for x in branch["plant_input"]]
        d = [F(x) for x in branch["d"]]
        assert design.plant.maps["f"].admits(xi, u, None, d)          # d within the exact bound
        assert [F(x) for x in branch["plant_successor"]] == list(design.plant.maps["f"].apply(xi, u, None, d))


def test_violated_counterexample_replays_with_d_within_the_bound():
    """kappa-small's counterexample: its enclosure term d lies within the map's radius
    bound at (ξ, u) (AffineMap.admits and MapRadius.bound), the plant successor is the
    centre map's image plus d, every abstract successor is farther than κ + βε, and the
    true sampled map's successor (mpmath) is too: it is a counterexample of the real plant."""
    design = load_design(SAMPLED / "kappa-small.toml")
    m = design.plant.maps["f"]
    kappa = design.relations["c"].kappa
    r = _run(design, engine="symbolic")
    assert r.verdict == "violated"
    ce = r.counterexample
    assert ce.replayed
    d = ce.data
    [xh], [uh], [xi], eps = (F(x) for x in d["cell"]["point"]), (F(x) for x in d["abstract_input"]), \
        (F(x) for x in d["plant_state"]), F(d["epsilon"])
    assert eps >= kappa and abs(xh - xi) <= eps
    with mpmath.workdps(DPS):     # only where e(x̂, u) > κ (1 + β − Φ) can the step fail (up to |d|)
        assert _errors(design)[(xh, uh)] > mp_of(kappa) * (1 + mp_of(BETA) - _phi()) - mpmath.mpf(10) ** -20
    [b] = d["branches"]
    [u] = (F(x) for x in b["plant_input"])
    assert u == uh
    dd = tuple(F(x) for x in b.get("d", ["0"]))
    assert m.admits((xi,), (u,), None, dd)
    assert all(abs(x) <= bd for x, bd in zip(dd, m.radius.bound((xi,), (u,))))
    [succ] = (F(x) for x in b["plant_successor"])
    assert (succ,) == m.apply((xi,), (u,), None, dd)
    radius = kappa + BETA * eps
    assert F(b["radius"]) == radius
    [s] = b["abstract_successors"]
    x_next = F(s["point"][0])
    assert x_next == _round(m.A[0][0] * xh + m.B[0][0] * uh, ETA)
    assert abs(x_next - succ) > radius
    with mpmath.workdps(DPS):
        phi = mpmath.exp(-mp_of(TAU))
        assert abs(mp_of(x_next) - (phi * mp_of(xi) + (1 - phi) * mp_of(u))) > mp_of(radius)


# ------------------------------------------------------------------ relcheck show --json
def _mp_zoh(A, B, c, E, tau):
    """(Φ, Γ_B, γ_c, Γ_E) from mpmath.expm of [[A, B, c, E], 0]·τ at 50 digits."""
    n, m, q = len(A), len(B[0]), len(E[0]) if E else 0
    size = n + m + 1 + q
    with mpmath.workdps(DPS):
        M = mpmath.zeros(size, size)
        for i in range(n):
            for j, x in enumerate(list(A[i]) + list(B[i]) + [c[i]] + (list(E[i]) if E else [])):
                M[i, j] = mp_of(F(x) * tau)
        X = mpmath.expm(M)
        rows = [[X[i, j] for j in range(size)] for i in range(n)]
    return {"Phi": [r[:n] for r in rows], "Gamma_B": [r[n:n + m] for r in rows],
            "gamma_c": [r[n + m:n + m + 1] for r in rows], **({"Gamma_E": [r[n + m + 1:] for r in rows]} if E else {})}


SHOW_CASES = [
    # (design, A, B, c, E, τ, tolerance)
    ("holds", [[-1]], [[1]], [0], None, F(1, 2), F(1, 2 ** 60)),
    ("plane", [[-1, 1], [0, -2]], [[0], [1]], [F(1, 2), 0], [[1], [0]], F(1, 4), F(1, 10 ** 30)),
]


@pytest.mark.parametrize("name,A,B,c,E,tau,tol", SHOW_CASES, ids=[c[0] for c in SHOW_CASES])
def test_show_json_enclosures_contain_mpmath_expm(name, A, B, c, E, tau, tol):
    rc, out, err = run("show", SAMPLED / f"{name}.toml", "--json")
    assert rc == 0, err
    [(map_name, sm)] = json.loads(out)["sampled_maps"].items()
    assert map_name == "f" and F(sm["tau"]) == tau
    expected = _mp_zoh(A, B, c, E, tau)
    assert set(sm) == {"tau", "precision_bits", "width", *expected}
    widest = F(0)
    for part, values in expected.items():
        centre, radius = sm[part]["centre"], sm[part]["radius"]
        assert [len(r) for r in centre] == [len(r) for r in values] == [len(r) for r in radius]
        for i, row in enumerate(values):
            for j, v in enumerate(row):
                cc, rr = F(centre[i][j]), F(radius[i][j])
                assert _contains(cc, rr, v), (part, i, j)
                assert 0 <= rr <= tol * max(1, abs(cc)), (part, i, j)
                widest = max(widest, rr)
    assert F(sm["width"]) == widest
    if name == "plane":                    # the structural zeros of the triangular A stay exact
        assert sm["Phi"]["centre"][1][0] == "0" and sm["Phi"]["radius"][1][0] == "0"
        assert F(sm["Phi"]["centre"][0][1]) != 0


# ------------------------------------------------------------------ loader errors
HOLDS_TEXT = (SAMPLED / "holds.toml").read_text("utf-8")
CONTINUOUS = 'time = "continuous"\ntau = 0.5\n'
LOADER_ERRORS = [
    # (what, replacement of CONTINUOUS, fragments of the one-line message)
    ("tau on a discrete map", "tau = 0.5\n", ("plant.maps.f.tau", "continuous-time maps", 'time = "continuous"')),
    ("tolerance on a discrete map", 'time = "discrete"\ntolerance = 1e-20\n', ("plant.maps.f.tolerance", "continuous-time")),
    ("missing tau", 'time = "continuous"\n', ("plant.maps.f.tau", "missing required key")),
    ("tau zero", 'time = "continuous"\ntau = 0\n', ("plant.maps.f.tau", "must be positive", "0")),
    ("tau negative", 'time = "continuous"\ntau = -0.5\n', ("plant.maps.f.tau", "must be positive", "-0.5")),
    ("tolerance zero", CONTINUOUS + "tolerance = 0\n", ("plant.maps.f.tolerance", "must be positive")),
    ("tolerance negative", CONTINUOUS + "tolerance = -1e-20\n", ("plant.maps.f.tolerance", "must be positive")),
    ("an unknown time", 'time = "hybrid"\ntau = 0.5\n', ("plant.maps.f.time", "hybrid")),
    ("e^(A tau) beyond 2^65536", 'time = "continuous"\ntau = 1\n', ("plant.maps.f", "validated discretisation failed",
                                                                    "Phi[0][0]")),
]


@pytest.mark.parametrize("what,new,fragments", LOADER_ERRORS, ids=[c[0] for c in LOADER_ERRORS])
def test_loader_refuses_with_the_key_path(what, new, fragments, tmp_path):
    assert HOLDS_TEXT.count(CONTINUOUS) == 1
    text = HOLDS_TEXT.replace(CONTINUOUS, new)
    if what.startswith("e^"):
        text = text.replace("A = [[-1]]", "A = [[100000]]")
    p = tmp_path / "design.toml"
    p.write_text(text, encoding="utf-8")
    assert_bad_input(*run("check", p, "--quiet"), *fragments)
    assert sorted(x.name for x in tmp_path.iterdir()) == ["design.toml"]


def test_unreachable_tolerance_is_bad_input(tmp_path, monkeypatch, capsys):
    """A tolerance the validated arithmetic cannot reach within its precision cap is a
    design error naming the map and the entry (exit 2).  The cap is lowered to 64 bits so
    that 10⁻³⁰ (about 2⁻¹⁰⁰) is out of reach; the loader's own discretise call is the one
    patched, everything else is the command line's path."""
    from relcheck.cli.main import main
    from relcheck.model import sampled
    monkeypatch.setattr(sampled, "discretise", functools.partial(sampled.discretise, max_bits=64))
    p = tmp_path / "design.toml"
    p.write_text(HOLDS_TEXT.replace(CONTINUOUS, CONTINUOUS + "tolerance = 1e-30\n"), encoding="utf-8")
    rc = main(["check", str(p), "--quiet"])
    cap = capsys.readouterr()
    assert_bad_input(rc, cap.out, cap.err, "plant.maps.f", "validated discretisation failed", "Phi[0][0]",
                     "at 64 bits", "looser tolerance")
