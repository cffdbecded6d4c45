"""Validated zero-order-hold discretisation of an affine continuous-time system.

The system ``ẋ = A x + B u + c + E w`` with ``u`` and ``w`` held constant over a
sampling period ``τ > 0`` has the exact discrete map

    x⁺ = Φ x + Γ_B u + γ_c + Γ_E w,   Φ = e^{Aτ},   [Γ_B γ_c Γ_E] = (∫₀^τ e^{As} ds)·[B c E],

read off the augmented exponential ``exp(M τ) = [[Φ, Γ_B, γ_c, Γ_E], [0, I]]`` with
``M = [[A, B, c, E], [0, 0, 0, 0]]``.  The exponential is evaluated in arb ball
arithmetic (python-flint), whose error bounds are rigorous, and every ball is turned
into an exact rational centre and an exact rational radius by integer arithmetic
only: no binary float lies on any path that produces an enclosure.
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction
from math import ceil

import flint

Matrix = tuple[tuple[Fraction, ...], ...]

_START_BITS = 128
_DEFAULT_TOL = Fraction(1, 2**60)
_GUARD_BITS = 16      # centres keep this many bits beyond the tolerance
_RADIUS_BITS = 8      # radii are rounded up to a quantum this much finer than the centre's
_HUGE_EXP = 2**16     # entries of magnitude beyond 2^this are refused (memory guard)


@dataclass(frozen=True)
class Enclosure:
    """Entrywise rational interval matrix: true value in [centre - radius, centre + radius]."""

    centre: Matrix
    radius: Matrix

    def __post_init__(self) -> None:
        """Check that centre and radius have one shape and that every radius is ``≥ 0``."""
        if len(self.centre) != len(self.radius) or any(
                len(c) != len(r) for c, r in zip(self.centre, self.radius)):
            raise ValueError("centre and radius differ in shape")
        if any(r < 0 for row in self.radius for r in row):
            raise ValueError("a radius is negative")

    def width(self) -> Fraction:
        """Return ``max_ij radius_ij`` (0 for an exact or empty matrix)."""
        return max((r for row in self.radius for r in row), default=Fraction(0))

    def contains(self, M) -> bool:
        """Exact test ``|M_ij - centre_ij| ≤ radius_ij`` for all i, j (M of rationals)."""
        rows = [[Fraction(x) for x in row] for row in M]
        if len(rows) != len(self.centre) or any(len(a) != len(c) for a, c in zip(rows, self.centre)):
            raise ValueError("matrix shape differs from the enclosure's")
        return all(abs(x - c) <= r for a, cs, rs in zip(rows, self.centre, self.radius)
                   for x, c, r in zip(a, cs, rs))


@dataclass(frozen=True)
class SampledMap:
    """ZOH discretisation of ẋ = A x + B u + c (+ E w) over τ, as validated enclosures."""

    tau: Fraction
    Phi: Enclosure              # n×n, e^{Aτ}
    Gamma_B: Enclosure          # n×m, (∫₀^τ e^{As} ds) B
    gamma_c: Enclosure          # n×1, (∫₀^τ e^{As} ds) c
    Gamma_E: Enclosure | None   # n×q, (∫₀^τ e^{As} ds) E, None when E is None
    precision_bits: int         # the arb precision that was used

    def width(self) -> Fraction:
        """Return the widest radius over Φ, Γ_B, γ_c and Γ_E."""
        parts = [self.Phi, self.Gamma_B, self.gamma_c] + ([self.Gamma_E] if self.Gamma_E else [])
        return max(p.width() for p in parts)


def _exact(x: flint.arb) -> Fraction:
    """Return the exact rational value ``man · 2^exp`` of an exact, finite arb (a dyadic)."""
    man, exp = x.man_exp()
    man, exp = int(man), int(exp)
    return Fraction(man * 2**exp) if exp >= 0 else Fraction(man, 2**-exp)


def _top(x: flint.arb) -> int | None:
    """Return ``t`` with ``|x| < 2^t`` for an exact arb (``man · 2^exp``), None for 0."""
    man, exp = x.man_exp()
    return int(exp) + int(man).bit_length() if man != 0 else None


def _ball(x: flint.arb, tiny_exp: int = -4096) -> tuple[Fraction, Fraction] | None:
    """Return ``(m, r)`` with ``x ⊆ [m - r, m + r]`` exactly, or None for a non-finite ball.

    ``m`` is the arb midpoint (a dyadic, exact); ``r`` is the arb radius, converted
    exactly, or an exact dyadic upper bound of it should it ever not be exact.  A ball
    certainly inside ``[-2^tiny_exp, 2^tiny_exp]`` becomes ``(0, 2^tiny_exp)`` (since
    ``|x| ≤ |mid| + rad < 2^(t+1)``), so that e.g. e^{-10⁴} is never expanded into a
    ten-thousand-bit rational.  Raises ``OverflowError`` past ``2^_HUGE_EXP``.
    """
    if not x.is_finite():
        return None
    mid, rad = x.mid(), x.rad()
    if not rad.is_exact():
        rad = rad.upper()
    tops = [t for t in (_top(mid), _top(rad)) if t is not None]
    if not tops:
        return Fraction(0), Fraction(0)
    if max(tops) > _HUGE_EXP:
        raise OverflowError(f"magnitude above 2^{_HUGE_EXP}")
    if max(tops) + 1 <= tiny_exp:
        return Fraction(0), Fraction(1, 2**-tiny_exp)
    return _exact(mid), _exact(rad)


def _simplify(m: Fraction, r: Fraction, keep: int) -> tuple[Fraction, Fraction]:
    """Shorten a ball soundly: ``[m - r, m + r] ⊆ [c - r', c + r']``.

    ``c`` is ``m`` rounded to the nearest multiple of ``q = 2^(max(e, 0) - keep)``,
    where ``2^e`` is about ``|m|`` (so tiny entries, e.g. e^{-10⁴}, get ``c = 0``);
    ``r' = ⌈(r + |m - c|) / q'⌉ · q'`` with ``q' = q / 2^_RADIUS_BITS``.  Soundness does
    not depend on the choice of ``q``: the rounding error is added to the radius exactly
    and the radius is only ever rounded up.
    """
    e = max(abs(m.numerator).bit_length() - m.denominator.bit_length() + 1, 0)
    q = Fraction(2) ** (e - keep)
    c = round(m / q) * q
    qr = q / 2**_RADIUS_BITS
    return c, ceil((r + abs(m - c)) / qr) * qr


def _rationals(M, rows: int | None, name: str) -> list[list[Fraction]]:
    """Return ``M`` as a list of rows of Fractions, checking the row count (ints allowed)."""
    out = []
    for row in M:
        vals = []
        for x in row:
            if isinstance(x, bool) or not isinstance(x, (int, Fraction)):
                raise TypeError(f"{name}: entries must be Fraction or int, not {type(x).__name__}")
            vals.append(Fraction(x))
        out.append(vals)
    if rows is not None and len(out) != rows:
        raise ValueError(f"{name} has {len(out)} rows, expected {rows}")
    if len({len(r) for r in out}) > 1:
        raise ValueError(f"{name} is ragged")
    return out


def _log2_text(x: Fraction) -> str:
    """Return ``'~2^k'`` with ``k ≈ log2 x`` (integer arithmetic; for messages only)."""
    if x == 0:
        return "0"
    return f"~2^{x.numerator.bit_length() - x.denominator.bit_length()}"


def discretise(A, B, c=None, E=None, *, tau, tol=None, max_bits=4096) -> SampledMap:
    """Return validated enclosures of the ZOH map of ``ẋ = A x + B u + c + E w`` over ``τ``.

    Computes ``exp(M τ)`` for ``M = [[A, B, c, E], [0, 0, 0, 0]]`` with arb's rigorous
    matrix exponential and reads ``Φ = e^{Aτ}`` and ``[Γ_B γ_c Γ_E] =
    (∫₀^τ e^{As} ds)·[B c E]`` from its top block row.  An entry passes when its radius
    is at most ``tol · max(1, |centre|)`` (``tol`` defaults to 2^-60); the precision
    starts at 128 bits (or ``max_bits`` if lower) and doubles up to ``max_bits``.
    Raises ``ValueError`` naming the widest entry if the tolerance is never reached.
    """
    tau = Fraction(tau) if isinstance(tau, (int, Fraction)) and not isinstance(tau, bool) else None
    if tau is None or tau <= 0:
        raise ValueError("tau must be a positive rational")
    if tol is not None and (isinstance(tol, bool) or not isinstance(tol, (int, Fraction))):
        raise TypeError("tol must be a Fraction")
    tol = _DEFAULT_TOL if tol is None else Fraction(tol)
    if tol <= 0 or max_bits < 16:
        raise ValueError("tol must be positive and max_bits at least 16")
    A = _rationals(A, None, "A")
    n = len(A)
    if n == 0 or any(len(r) != n for r in A):
        raise ValueError("A must be a non-empty square matrix")
    B = _rationals(B if B is not None else [[]] * n, n, "B")
    m = len(B[0])
    C = _rationals([x if isinstance(x, (list, tuple)) else [x] for x in c] if c is not None
                   else [[0]] * n, n, "c")   # c flat or n×1
    if len(C[0]) != 1:
        raise ValueError("c must be a vector")
    Ew = _rationals(E, n, "E") if E is not None else [[] for _ in range(n)]
    q = len(Ew[0])
    size = n + m + 1 + q
    top = [A[i] + B[i] + C[i] + Ew[i] for i in range(n)]
    Mtau = [[x * tau for x in row] for row in top] + [[Fraction(0)] * size] * (size - n)
    keep = _GUARD_BITS + max(0, (tol.denominator - 1).bit_length() - tol.numerator.bit_length() + 1)
    bits = min(_START_BITS, max_bits)
    while True:
        with flint.ctx.workprec(bits):
            Mb = flint.arb_mat([[flint.arb(flint.fmpq(x.numerator, x.denominator)) for x in row]
                                for row in Mtau])
            X = Mb.exp()
            balls = [[None] * size for _ in range(n)]
            for i in range(n):
                for j in range(size):
                    try:   # below the radius quantum of _simplify, a ball may as well be 0
                        balls[i][j] = _ball(X[i, j], -(keep + _RADIUS_BITS + 1))
                    except OverflowError as exc:
                        part, col = _part_of(j, n, m)
                        raise ValueError(f"sampled map entry {part}[{i}][{col}]: {exc}") from None
        worst, cen, rad = None, [], []
        for i, row in enumerate(balls):
            pairs = [_simplify(*b, keep) if b is not None else (Fraction(0), None) for b in row]
            cen.append([p[0] for p in pairs])
            rad.append([p[1] for p in pairs])
            for j, (cc, rr) in enumerate(pairs):
                excess = None if rr is None else rr / max(1, abs(cc))   # None: infinite
                if excess is None or excess > tol:
                    if worst is None or (worst[0] is not None and (excess is None or excess > worst[0])):
                        worst = (excess, i, j, rr)
        if worst is None:
            break
        if bits >= max_bits:
            _, i, j, rr = worst
            part, col = _part_of(j, n, m)
            width = "infinite" if rr is None else f"{rr.numerator}/{rr.denominator} ({_log2_text(rr)})"
            raise ValueError(f"sampled map entry {part}[{i}][{col}] has radius {width}, wider than "
                             f"tol {_log2_text(tol)} (relative to max(1, |centre|)) at {bits} bits")
        bits = min(2 * bits, max_bits)

    def block(lo: int, hi: int) -> Enclosure:
        """Return the enclosure of columns ``lo:hi`` of the top block row of exp(Mτ)."""
        return Enclosure(tuple(tuple(r[lo:hi]) for r in cen), tuple(tuple(r[lo:hi]) for r in rad))

    return SampledMap(tau=tau, Phi=block(0, n), Gamma_B=block(n, n + m),
                      gamma_c=block(n + m, n + m + 1),
                      Gamma_E=block(n + m + 1, size) if E is not None else None,
                      precision_bits=bits)


def _part_of(j: int, n: int, m: int) -> tuple[str, int]:
    """Return the block name (Phi, Gamma_B, gamma_c, Gamma_E) and local column of column j."""
    if j < n:
        return "Phi", j
    if j < n + m:
        return "Gamma_B", j - n
    if j == n + m:
        return "gamma_c", 0
    return "Gamma_E", j - n - m - 1
