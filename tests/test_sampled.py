"""Validated ZOH discretisation (relcheck.model.sampled) against exact and high-precision values."""
from __future__ import annotations

import random
from fractions import Fraction as F

import flint
import mpmath
import pytest
from hypothesis import given, settings, strategies as st

from relcheck.model.sampled import Enclosure, SampledMap, _ball, _simplify, discretise

TOL = F(1, 2**60)


def mp_frac(x) -> F:
    """Exact rational value of an mpmath number (mpf is man · 2^exp), never re-rounded."""
    if not isinstance(x, mpmath.mpf):
        return F(x)  # an exact int from a closed form
    assert mpmath.isfinite(x)
    sign, man, exp, _ = x._mpf_  # note: mpf.man_exp drops the sign
    return (-1) ** sign * F(man) * F(2) ** exp


def mp_of(x: F):
    """mpmath number for an exact rational, at the current mpmath precision."""
    return mpmath.mpf(x.numerator) / x.denominator


def assert_inside(enc: Enclosure, values, slack: F) -> None:
    """Every value (mpmath numbers, themselves accurate to ``slack``) lies in ``enc``."""
    rows = [[mp_frac(v) for v in row] for row in values]
    assert len(rows) == len(enc.centre)
    for i, (row, cs, rs) in enumerate(zip(rows, enc.centre, enc.radius)):
        assert len(row) == len(cs)
        for j, (v, c, r) in enumerate(zip(row, cs, rs)):
            assert abs(v - c) <= r + slack, f"entry [{i}][{j}] off by {float(abs(v - c) - r)}"


def mp_rows(M, rows: int, cols: int):
    """List of lists of an mpmath matrix."""
    return [[M[i, j] for j in range(cols)] for i in range(rows)]


def mp_zoh(A, B, c, tau, dps):
    """(Φ, Γ_B, γ_c) by mpmath.expm of the augmented matrix at ``dps`` digits."""
    n, m = len(A), len(B[0])
    size = n + m + 1
    with mpmath.workdps(dps):
        M = mpmath.zeros(size, size)
        for i in range(n):
            for j, x in enumerate(list(A[i]) + list(B[i]) + [c[i]]):
                M[i, j] = mp_of(F(x) * tau)
        X = mpmath.expm(M)
        rows = mp_rows(X, n, size)
    return [r[:n] for r in rows], [r[n:n + m] for r in rows], [r[n + m:] for r in rows]


def bits_of(enc: Enclosure) -> int:
    """Largest numerator or denominator bit length in the enclosure."""
    return max(max(abs(x.numerator).bit_length(), x.denominator.bit_length())
               for part in (enc.centre, enc.radius) for row in part for x in row)


def test_zero_A_gives_identity_and_tau_B():
    tau = F(1, 3)
    B = [[F(1), F(-2, 7)], [F(3, 5), F(4)]]
    c = [F(1, 10), F(-3)]
    E = [[F(2, 9)], [F(0)]]
    S = discretise([[0, 0], [0, 0]], B, c, E, tau=tau)
    assert isinstance(S, SampledMap) and S.tau == tau
    assert S.Phi.contains([[1, 0], [0, 1]]) and S.Phi.width() == 0
    assert S.Gamma_B.contains([[tau * x for x in row] for row in B])
    assert S.gamma_c.contains([[tau * x] for x in c])
    assert S.Gamma_E.contains([[tau * x for x in row] for row in E])
    assert 0 < S.width() <= TOL  # τ = 1/3 is not dyadic: arb holds it as a ball
    assert not S.Gamma_B.contains([[tau * x + F(1, 2**50) for x in row] for row in B])


def test_diagonal_A_matches_mpmath():
    a = [F(-1, 2), F(3, 10), F(2)]
    tau = F(7, 10)
    B = [[F(1)], [F(-1, 3)], [F(5, 2)]]
    c = [F(0), F(1), F(-1, 7)]
    S = discretise([[a[i] if i == j else 0 for j in range(3)] for i in range(3)], B, c, tau=tau)
    assert S.Gamma_E is None and S.precision_bits == 128
    with mpmath.workdps(200):
        e = [mpmath.exp(mp_of(x * tau)) for x in a]
        g = [(e[i] - 1) / mp_of(a[i]) for i in range(3)]
        phi = [[e[i] if i == j else 0 for j in range(3)] for i in range(3)]
        gB = [[g[i] * mp_of(B[i][0])] for i in range(3)]
        gc = [[g[i] * mp_of(c[i])] for i in range(3)]
    slack = F(1, 10**190)
    assert_inside(S.Phi, phi, slack)
    assert_inside(S.Gamma_B, gB, slack)
    assert_inside(S.gamma_c, gc, slack)
    assert S.width() < TOL
    assert S.Phi.radius[0][1] == 0 and S.Phi.centre[0][1] == 0  # structural zeros stay exact


def test_nilpotent_A_exact():
    tau = F(1, 3)
    S = discretise([[0, 1], [0, 0]], [[0], [1]], [1, 0], tau=tau)
    assert S.Phi.contains([[1, tau], [0, 1]])
    assert S.Gamma_B.contains([[tau**2 / 2], [tau]])
    assert S.gamma_c.contains([[tau], [0]])
    assert S.width() < F(1, 2**70)
    assert not S.Gamma_B.contains([[tau**2 / 2 + F(1, 2**64)], [tau]])


def test_rotation():
    w, tau = F(3, 2), F(1, 5)
    S = discretise([[0, -w], [w, 0]], [[1], [0]], tau=tau)
    with mpmath.workdps(200):
        co, si = mpmath.cos(mp_of(w * tau)), mpmath.sin(mp_of(w * tau))
        phi = [[co, -si], [si, co]]
        # ∫₀^τ e^{As} ds · [1, 0]ᵀ = [sin ωτ / ω, (1 − cos ωτ) / ω]ᵀ
        gB = [[si / mp_of(w)], [(1 - co) / mp_of(w)]]
    assert_inside(S.Phi, phi, F(1, 10**190))
    assert_inside(S.Gamma_B, gB, F(1, 10**190))
    assert S.gamma_c.contains([[0], [0]]) and S.gamma_c.width() == 0  # c = None: exact zero
    assert S.width() < TOL


def test_stiff_system():
    # A = P diag(-10⁴, -1) P⁻¹ with P = [[1, 1], [1, 2]], τ = 1.
    P, Pinv = [[1, 1], [1, 2]], [[2, -1], [-1, 1]]
    lam = [F(-10**4), F(-1)]
    A = [[sum(P[i][k] * lam[k] * Pinv[k][j] for k in range(2)) for j in range(2)] for i in range(2)]
    B = [[F(1)], [F(-1, 2)]]
    S = discretise(A, B, [1, 1], tau=1)
    with mpmath.workdps(200):
        d = [mpmath.exp(mp_of(x)) for x in lam]
        g = [(d[k] - 1) / mp_of(lam[k]) for k in range(2)]
        phi = [[sum(P[i][k] * d[k] * Pinv[k][j] for k in range(2)) for j in range(2)] for i in range(2)]
        G = [[sum(P[i][k] * g[k] * Pinv[k][j] for k in range(2)) for j in range(2)] for i in range(2)]
        gB = [[sum(G[i][j] * mp_of(B[j][0]) for j in range(2))] for i in range(2)]
        gc = [[G[i][0] + G[i][1]] for i in range(2)]
    for enc, vals in ((S.Phi, phi), (S.Gamma_B, gB), (S.gamma_c, gc)):
        assert_inside(enc, vals, F(1, 10**190))
        assert bits_of(enc) < 4096
    assert S.width() < TOL
    # Diagonal form: the e^{-10⁴} ≈ 10^-4343 entry itself must be enclosed, and stay short.
    D = discretise([[-10**4, 0], [0, -1]], [[1], [1]], tau=1)
    with mpmath.workdps(200):
        tiny = mpmath.exp(-10**4)
        assert_inside(D.Phi, [[tiny, 0], [0, mpmath.exp(-1)]], F(0))
        assert_inside(D.Gamma_B, [[(1 - tiny) / 10**4], [1 - mpmath.exp(-1)]], F(1, 10**190))
    assert bits_of(D.Phi) < 4096 and 0 < D.Phi.radius[0][0] < TOL


@pytest.mark.parametrize("n", [2, 3])
def test_random_systems_against_mpmath_expm(n):
    rng = random.Random(20240611 + n)
    for _ in range(4):
        def q():
            return F(rng.randint(-20, 20), rng.randint(1, 10))
        A = [[q() for _ in range(n)] for _ in range(n)]
        B = [[q() for _ in range(2)] for _ in range(n)]
        c = [q() for _ in range(n)]
        tau = rng.choice([F(1, 10), F(1, 2), F(1), F(3, 7)])
        S = discretise(A, B, c, tau=tau)
        phi, gB, gc = mp_zoh(A, B, c, tau, 120)
        for enc, vals in ((S.Phi, phi), (S.Gamma_B, gB), (S.gamma_c, gc)):
            big = max(abs(mp_frac(v)) for row in vals for v in row)
            assert_inside(enc, vals, F(1, 10**100) * max(1, big))
        assert all(r <= TOL * max(1, abs(x)) for enc in (S.Phi, S.Gamma_B, S.gamma_c)
                   for cs, rs in zip(enc.centre, enc.radius) for x, r in zip(cs, rs))


DCDC = dict(xc=F(70), xl=F(3), rc=F("0.005"), rl=F("0.05"), ro=F(1), vs=F(1))


def dcdc_modes():
    xc, xl, rc, rl, ro, vs = (DCDC[k] for k in ("xc", "xl", "rc", "rl", "ro", "vs"))
    A1 = [[-rl / xl, F(0)], [F(0), -1 / (xc * (ro + rc))]]
    A2 = [[-(rl + ro * rc / (ro + rc)) / xl, -(ro / (5 * (ro + rc))) / xl],
          [5 * ro / ((ro + rc) * xc), -1 / (xc * (ro + rc))]]
    return [A1, A2], [vs / xl, F(0)]


@pytest.mark.parametrize("mode", [0, 1])
def test_scots_dcdc_boost(mode):
    As, c = dcdc_modes()
    tau = F(1, 2)
    S = discretise(As[mode], ((),) * 2, c, tau=tau)
    assert S.Gamma_B.centre == ((), ()) and S.Gamma_B.width() == 0
    phi, _, gc = mp_zoh(As[mode], [[], []], c, tau, 120)
    assert_inside(S.Phi, phi, F(1, 10**100))
    assert_inside(S.gamma_c, gc, F(1, 10**100))
    assert S.Phi.width() < TOL and S.gamma_c.width() < TOL
    assert bits_of(S.Phi) < 200 and bits_of(S.gamma_c) < 200
    if mode == 0:
        assert S.Phi.centre[0][1] == 0 and S.Phi.radius[0][1] == 0


def test_ball_conversion_contains_one_third():
    with flint.ctx.workprec(64):
        x = flint.arb("1/3")
    m, r = _ball(x)
    assert m.denominator & (m.denominator - 1) == 0  # dyadic midpoint, exact
    assert m != F(1, 3) and abs(F(1, 3) - m) <= r and r < F(1, 2**60)
    c, r2 = _simplify(m, r, 20)
    assert abs(F(1, 3) - c) <= r2 and c.denominator <= 2**20
    assert not abs(F(1, 3) - m) <= r / 4  # the radius is not vacuous: it is needed


@settings(max_examples=200, deadline=None)
@given(st.fractions(), st.integers(min_value=-3000, max_value=3000),
       st.sampled_from([24, 53, 64, 128]), st.integers(min_value=0, max_value=100),
       st.integers(min_value=-3100, max_value=-10))
def test_ball_conversion_is_sound(v, shift, prec, keep, tiny_exp):
    v = v * F(2) ** shift
    with flint.ctx.workprec(prec):
        x = flint.arb(flint.fmpq(v.numerator, v.denominator))
    m, r = _ball(x, tiny_exp)
    assert abs(v - m) <= r
    c, r2 = _simplify(m, r, keep)
    assert abs(v - c) <= r2 and r2 >= r


def test_tiny_ball_becomes_short_zero_centred_interval():
    v = F(1, 3 * 2**20000)
    with flint.ctx.workprec(128):
        x = flint.arb(flint.fmpq(v.numerator, v.denominator))
    assert _ball(x, -300) == (0, F(1, 2**300))
    m, r = _ball(x, -30000)  # below the threshold: converted as is
    assert abs(v - m) <= r and m.denominator.bit_length() > 20000


def test_overflowing_entry_is_a_value_error_naming_it():
    before = flint.ctx.prec
    with pytest.raises(ValueError, match=r"Phi\[0\]\[0\]: magnitude above"):
        discretise([[10**5]], [[]], tau=1)   # e^{10⁵} > 2^65536: refused, not expanded
    assert flint.ctx.prec == before


def test_unreachable_tolerance_names_entry():
    before = flint.ctx.prec
    with pytest.raises(ValueError, match=r"Phi\[0\]\[0\] has radius .* at 64 bits"):
        discretise([[F(-1, 3)]], [[]], tau=F(1, 7), tol=F(1, 2**200), max_bits=64)
    assert flint.ctx.prec == before


def test_precision_doubles_for_tight_tol_and_context_restored():
    before = flint.ctx.prec
    S = discretise([[F(-1, 3), F(1)], [F(0), F(-2)]], [[1], [0]], tau=F(1, 3), tol=F(1, 2**150))
    assert S.precision_bits == 256 and S.width() < F(1, 2**150)
    assert flint.ctx.prec == before


def test_disturbance_block_and_width():
    S = discretise([[F(-1), F(2)], [F(0), F(-3)]], [[1], [0]], [0, 1], [[F(1, 2), 0], [0, 1]], tau=F(1, 4))
    assert len(S.Gamma_E.centre) == 2 and all(len(r) == 2 for r in S.Gamma_E.centre)
    assert S.width() == max(e.width() for e in (S.Phi, S.Gamma_B, S.gamma_c, S.Gamma_E))
    with mpmath.workdps(60):
        X = mpmath.expm(mpmath.matrix([[-1, 2], [0, -3]]) / 4)
        A_inv = mpmath.inverse(mpmath.matrix([[-1, 2], [0, -3]]))
        G = A_inv * (X - mpmath.eye(2)) * mpmath.matrix([[mpmath.mpf(1) / 2, 0], [0, 1]])
        assert_inside(S.Gamma_E, mp_rows(G, 2, 2), F(1, 10**50))


def test_rejects_floats_and_bad_shapes():
    with pytest.raises(TypeError):
        discretise([[-0.5]], [[]], tau=1)
    with pytest.raises(ValueError):
        discretise([[1, 0]], [[]], tau=1)
    with pytest.raises(ValueError):
        discretise([[1]], [[]], tau=0)
    with pytest.raises(TypeError):
        discretise([[1]], [[]], tau=1, tol=1e-20)
    with pytest.raises(ValueError):
        Enclosure(((F(0),),), ((F(-1),),))
    flat = discretise([[F(-1)]], None, [F(2)], tau=F(1, 2))
    column = discretise([[F(-1)]], [[]], [[F(2)]], tau=F(1, 2))
    assert flat == column and flat.Gamma_B.centre == ((),)
