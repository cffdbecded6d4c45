"""Finite transition systems (Def. 1) on which synthesis, observers and compositions work.

A :class:`FiniteSystem` ``S = (X, X0, U, r)`` has states ``0..n_states-1`` and inputs
``0..n_inputs-1``; ``r`` is stored as flat arrays ``(src, inp, dst)`` sorted by
``(src, inp)`` with an offset table, so that ``r(x, u)`` is a slice.  ``U(x) = {u :
r(x, u) ≠ ∅}`` is :meth:`enabled`.  Labels map ids back to the design's terms.
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field
from typing import Callable, Sequence

import numpy as np


@dataclass
class FiniteSystem:
    """A finite system S = (X, X0, U, r) (Def. 1) on states 0..n−1 and inputs 0..m−1:
    the transitions ``x' ∈ r(x, u)`` as three int64 arrays sorted by (x, u), with
    ``offsets`` giving each pair's slice, so U(x) = {u : r(x, u) ≠ ∅}."""

    n_states: int
    n_inputs: int
    initial: np.ndarray            # state ids
    src: np.ndarray                # int64, sorted by (src, inp)
    inp: np.ndarray
    dst: np.ndarray
    state_label: Callable[[int], object] = field(default=lambda i: i, repr=False)
    input_label: Callable[[int], object] = field(default=lambda j: j, repr=False)
    name: str = ""

    def __post_init__(self):
        key = self.src * self.n_inputs + self.inp
        if len(key) > 1 and np.any(np.diff(key) < 0):
            order = np.lexsort((self.dst, self.inp, self.src))
            self.src, self.inp, self.dst = self.src[order], self.inp[order], self.dst[order]
            key = key[order]
        # offsets[x*U + u] .. offsets[x*U+u+1] is r(x, u)
        self.offsets = _offsets(key, self.n_states * self.n_inputs)

    @staticmethod
    def from_transitions(n_states: int, n_inputs: int, initial: Sequence[int],
                         transitions, **kw) -> "FiniteSystem":
        """Build from an iterable of ``(x, u, x')`` triples (duplicates removed)."""
        arr = np.array(sorted(set(map(tuple, transitions))), dtype=np.int64).reshape(-1, 3)
        return FiniteSystem(n_states, n_inputs, np.array(sorted(set(initial)), dtype=np.int64),
                            arr[:, 0].copy(), arr[:, 1].copy(), arr[:, 2].copy(), **kw)

    @property
    def n_transitions(self) -> int:
        """The number of transitions."""
        return int(len(self.src))

    def post(self, x: int, u: int) -> np.ndarray:
        """r(x, u)."""
        k = x * self.n_inputs + u
        return self.dst[self.offsets[k]:self.offsets[k + 1]]

    def enabled_matrix(self) -> np.ndarray:
        """Boolean (n_states × n_inputs): ``u ∈ U(x)``."""
        counts = np.diff(self.offsets)
        return (counts > 0).reshape(self.n_states, self.n_inputs)

    def enabled(self, x: int) -> list[int]:
        """U(x) = {u : r(x, u) ≠ ∅} (Def. 1)."""
        return [u for u in range(self.n_inputs) if self.offsets[x * self.n_inputs + u + 1] > self.offsets[x * self.n_inputs + u]]

    def reachable(self) -> np.ndarray:
        """Boolean mask of the states reachable from X0."""
        return reachable_mask(self.n_states, self.src, self.dst, self.initial)


def reachable_mask(n: int, src, dst, initial) -> np.ndarray:
    """Boolean mask of the states of the graph ``src[t] → dst[t]`` (states 0..n−1)
    reachable from ``initial``: one breadth-first search from a virtual root joined to
    the initial states (scipy.sparse.csgraph, linear in the edges)."""
    initial = np.unique(np.asarray(initial, dtype=np.int64))
    seen = np.zeros(n, dtype=bool)
    if not len(initial):
        return seen
    src, dst = np.asarray(src, dtype=np.int64), np.asarray(dst, dtype=np.int64)
    if len(src) < _SCIPY_SEARCH_FROM and "scipy.sparse" not in sys.modules:
        return _search(n, src, dst, initial, seen)      # small: no scipy import (≈ 0.2 s)
    from scipy.sparse import csr_matrix
    from scipy.sparse.csgraph import breadth_first_order
    rows = np.concatenate([np.asarray(src, dtype=np.int64), np.full(len(initial), n, dtype=np.int64)])
    cols = np.concatenate([np.asarray(dst, dtype=np.int64), initial])
    g = csr_matrix((np.ones(len(rows), dtype=np.int8), (rows, cols)), shape=(n + 1, n + 1))
    order = breadth_first_order(g, n, directed=True, return_predecessors=False)
    seen[order[order < n]] = True
    return seen


_SCIPY_SEARCH_FROM = 100_000


def _search(n, src, dst, initial, seen) -> np.ndarray:
    """Depth-first search over the successor lists (CSR by ``src``), in Python."""
    order = np.argsort(src, kind="stable")
    succ = dst[order].tolist()
    start = np.concatenate([[0], np.cumsum(np.bincount(src, minlength=n))]).tolist()
    stack = initial.tolist()
    seen[stack] = True
    while stack:
        x = stack.pop()
        for y in succ[start[x]:start[x + 1]]:
            if not seen[y]:
                seen[y] = True
                stack.append(y)
    return seen


def _offsets(key: np.ndarray, npairs: int) -> np.ndarray:
    """``offsets[k]`` = the number of entries of the sorted ``key`` below ``k``, for
    k = 0..npairs: a count per pair and its running sum, O(m + p).  A key outside
    [0, npairs) takes the binary search (it clamps such keys to the ends)."""
    if key.dtype.kind not in "iu" or (len(key) and not (key[0] >= 0 and key[-1] < npairs)):
        return np.searchsorted(key, np.arange(npairs + 1))
    offsets = np.zeros(npairs + 1, dtype=np.intp)
    np.cumsum(np.bincount(key.astype(np.intp, copy=False), minlength=npairs), out=offsets[1:])
    return offsets

