"""Exact rational linear algebra (``Fraction`` Gaussian elimination): the small systems of
the polyhedral norms (docs/semantics.md §1.14) and of the loader's checks."""
from __future__ import annotations

from fractions import Fraction


def solve(M, b) -> list[Fraction] | None:
    """The exact solution of the square system ``M v = b`` (None when M is singular)."""
    n = len(M)
    a = [[Fraction(x) for x in row] + [Fraction(y)] for row, y in zip(M, b)]
    for col in range(n):
        piv = next((r for r in range(col, n) if a[r][col] != 0), None)
        if piv is None:
            return None
        a[col], a[piv] = a[piv], a[col]
        for r in range(n):
            if r != col and a[r][col] != 0:
                f = a[r][col] / a[col][col]
                a[r] = [x - f * y for x, y in zip(a[r], a[col])]
    return [a[i][n] / a[i][i] for i in range(n)]


def rank(rows) -> int:
    """The rank of the k × n matrix ``rows``, exactly."""
    a = [[Fraction(x) for x in row] for row in rows]
    r = 0
    for col in range(len(a[0]) if a else 0):
        piv = next((i for i in range(r, len(a)) if a[i][col] != 0), None)
        if piv is None:
            continue
        a[r], a[piv] = a[piv], a[r]
        for i in range(r + 1, len(a)):
            if a[i][col] != 0:
                f = a[i][col] / a[r][col]
                a[i] = [x - f * y for x, y in zip(a[i], a[r])]
        r += 1
    return r


def full_column_rank(rows) -> bool:
    """Whether the k × n matrix ``rows`` has rank n (so ``max_i |t_i · v|`` is a norm)."""
    return bool(rows) and rank(rows) == len(rows[0])
