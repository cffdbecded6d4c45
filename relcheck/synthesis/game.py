"""The game data of a finite system and the primitives of the fixed points
(:mod:`relcheck.synthesis.fixpoints`): predecessor lists, the controllable predecessor

    cpre(Z) = {x : ∃u ∈ U(x) ∀x' ∈ r(x, u): x' ∈ Z},

the incremental attractor (μ) and the removal core (ν), each O(m + p) for m transitions
and p state-input pairs (docs/specifications.md, *Speed*).
"""
from __future__ import annotations

import sys

import numpy as np

from ..systems.finite import FiniteSystem

# Games with at least this many transitions build their predecessor lists with scipy's
# counting sort (CSR → CSC, about 4× faster per transition); smaller ones with a numpy
# stable sort unless scipy is imported already (importing it costs about 0.2 s, the numpy
# sort of 10⁶ transitions about 45 ms).
_SCIPY_FROM = 1_000_000


class Game:
    """The arrays of a finite system needed by the fixed points, built once.

    ``pair = x·|U| + u``; ``count[pair] = |r(x, u)|``; the predecessor CSR lists, for each
    state ``y``, the pairs ``(x, u)`` with ``y ∈ r(x, u)`` (with multiplicity)."""

    def __init__(self, system: FiniteSystem):
        self.system = system
        n, U = system.n_states, system.n_inputs
        self.n, self.U, self.npairs = n, U, n * U
        self.offsets = np.asarray(system.offsets, dtype=np.int64)
        self.count = np.diff(self.offsets)
        self.enabled = self.count > 0
        m = len(system.dst)
        # the sweeps gather with dst: keep it intp (numpy casts other index types on every
        # gather); the predecessor lists are stored compactly (int32 when every id fits)
        it = np.int32 if max(m, self.npairs, n) < 2 ** 31 - 1 else np.int64
        self.dst = np.asarray(system.dst).astype(np.intp, copy=False)
        self.starts = self.offsets[:-1][self.enabled]    # first transition of each enabled pair
        if m >= _SCIPY_FROM or (m and "scipy.sparse" in sys.modules):
            import scipy.sparse as sparse   # imported only for large games (≈ 0.2 s to import)
            succ = sparse.csr_matrix((np.ones(m, dtype=np.int8), self.dst.astype(it),
                                      self.offsets.astype(it)), shape=(self.npairs, n))
            pred = succ.tocsc()  # counting sort by destination: O(m + n)
            self.pred_ptr = pred.indptr.astype(np.int64)
            self.pred_pair = pred.indices.astype(it, copy=False)
        elif m:
            # the same lists by a stable sort on the destination (pairs ascending within a state)
            if m == self.starts.size:         # at most one successor per pair (functional)
                pair_of = np.flatnonzero(self.enabled)
            else:
                pair_of = np.repeat(np.arange(self.npairs, dtype=np.int64), self.count)
            order = np.argsort(self.dst, kind="stable")
            self.pred_ptr = np.concatenate(([0], np.cumsum(np.bincount(self.dst, minlength=n)))).astype(np.int64)
            self.pred_pair = pair_of[order].astype(it, copy=False)
        else:
            self.pred_ptr = np.zeros(n + 1, dtype=np.int64)
            self.pred_pair = np.zeros(0, dtype=it)
        self._scratch = np.zeros(max(n, self.npairs, 1), dtype=np.int64)
        self._n_enabled = None
        # at most one successor per pair: a pair occurs once in all predecessor lists
        self.functional = m == self.starts.size

    @property
    def n_enabled(self) -> np.ndarray:
        """|U(x)| per state (int64, computed once)."""
        if self._n_enabled is None:
            self._n_enabled = _row_count(self.enabled.reshape(self.n, self.U))
        return self._n_enabled

    @staticmethod
    def of(system: "FiniteSystem | Game") -> "Game":
        """The (cached) game of ``system``."""
        if isinstance(system, Game):
            return system
        key = (id(system.src), id(system.inp), id(system.dst), id(system.offsets))
        cached = getattr(system, "_relcheck_game", None)
        if cached is not None and cached[0] == key:
            return cached[1]
        g = Game(system)
        system._relcheck_game = (key, g)
        return g

    def preds(self, states: np.ndarray) -> np.ndarray:
        """The pairs with a successor in ``states`` (with repetitions)."""
        return _gather(self.pred_ptr, self.pred_pair, states).astype(np.intp, copy=False)

    def dedupe(self, a: np.ndarray) -> np.ndarray:
        """``a`` without repeated entries, in O(len(a)) (keeps the last occurrence)."""
        if a.size <= 1:
            return a
        pos = np.arange(a.size)
        self._scratch[a] = pos
        return a[self._scratch[a] == pos]


def _pairs_leaving(g: Game, Z: np.ndarray, among: np.ndarray | None = None) -> np.ndarray:
    """Bool per pair: ∃x' ∈ r(x, u): x' ∉ Z (one sweep over the transitions).  With
    ``among`` (a state mask) covering under a third of the states, only the pairs of those
    states are computed (the others are left False): a sweep over their transitions only.
    Callers use the result only on the pairs of ``among``."""
    out = np.zeros(g.npairs, dtype=bool)
    if among is not None and len(g.dst):
        states = np.flatnonzero(among)
        if states.size * 3 < g.n:
            sp = g.offsets[::g.U]                      # first transition of each state
            starts = sp[states]
            lens = sp[states + 1] - starts
            total = int(lens.sum())
            if total:
                ends = np.cumsum(lens)
                tr = np.repeat(starts - (ends - lens), lens) + np.arange(total)
                t = tr[~Z[g.dst[tr]]]
                out[np.searchsorted(g.offsets, t, side="right") - 1] = True
            return out
    if len(g.dst):
        leave = ~Z[g.dst]
        if g.functional:               # one transition per enabled pair, in pair order
            out[g.enabled] = leave
            return out
        t = np.flatnonzero(leave)
        if t.size * 8 < leave.size:    # few: locate their pairs by binary search
            out[np.searchsorted(g.offsets, t, side="right") - 1] = True
        else:
            out[g.enabled] = np.logical_or.reduceat(leave, g.starts)
    return out


# Row reductions of (n × |U|) matrices: column loops are much faster than axis=1
# reductions when |U| is small (the inner dimension defeats numpy's vectorisation).  With
# two inputs a contiguous bool row is read as one uint16 and looked up in a table.
def _two_bool_tables() -> dict[str, np.ndarray]:
    """Tables indexed by the uint16 holding a row of two bools (native byte order: the
    indices are built from the bytes themselves): the count of Trues and the lowest True
    column (-1: none)."""
    count, lowest = np.zeros(1 << 16, dtype=np.int64), np.full(1 << 16, -1, dtype=np.int64)
    for first, second in ((0, 1), (1, 0), (1, 1)):
        v = np.array([first, second], dtype=np.uint8).view(np.uint16)[0]
        count[v], lowest[v] = first + second, 0 if first else 1
    return {"count": count, "lowest": lowest}


_TWO = _two_bool_tables()


def _rows_of_two(M: np.ndarray) -> np.ndarray | None:
    """The rows of a contiguous bool (n × 2) matrix as uint16 (a view), else None."""
    if M.ndim == 2 and M.shape[1] == 2 and M.dtype == np.bool_ and M.flags.c_contiguous:
        return M.reshape(-1).view(np.uint16)
    return None


def row_any(M: np.ndarray) -> np.ndarray:
    """Per row of a bool matrix: whether any entry is set (column loops for few columns)."""
    rows = _rows_of_two(M)
    if rows is not None:
        return rows != 0
    if M.shape[1] > 16 or M.shape[1] == 0:
        return M.any(axis=1)
    acc = M[:, 0].copy()
    for j in range(1, M.shape[1]):
        acc |= M[:, j]
    return acc


def _row_count(M: np.ndarray) -> np.ndarray:
    rows = _rows_of_two(M)
    if rows is not None:
        return _TWO["count"][rows]
    if M.shape[1] > 16:
        return M.sum(axis=1)
    acc = np.zeros(M.shape[0], dtype=np.int64)
    for j in range(M.shape[1]):
        acc += M[:, j]
    return acc


def row_argmin(V: np.ndarray) -> np.ndarray:
    """First index of the row minimum (ties: lowest index)."""
    if V.shape[1] > 16 or V.shape[1] == 0:
        return np.argmin(V, axis=1)
    best, idx = V[:, 0].copy(), np.zeros(V.shape[0], dtype=np.int64)
    for j in range(1, V.shape[1]):
        better = V[:, j] < best
        best[better] = V[better, j]
        idx[better] = j
    return idx


def _gather(ptr: np.ndarray, data: np.ndarray, rows: np.ndarray) -> np.ndarray:
    """Concatenation of ``data[ptr[r]:ptr[r+1]]`` for ``r`` in ``rows`` (vectorised)."""
    starts = ptr[rows]
    lens = ptr[rows + 1] - starts
    total = int(lens.sum())
    if total == 0:
        return np.zeros(0, dtype=data.dtype)
    ends = np.cumsum(lens)
    return data[np.repeat(starts - (ends - lens), lens) + np.arange(total)]


# --------------------------------------------------------------- controllable predecessor
def cpre_inputs(system: "FiniteSystem | Game", Z: np.ndarray) -> np.ndarray:
    """The permissive input sets of cpre: ``{(x, u) : u ∈ U(x) ∧ ∀x' ∈ r(x, u): x' ∈ Z}``
    as a bool matrix (n_states × n_inputs).  One sweep over the transitions: O(m + p)."""
    g = Game.of(system)
    leaves = _pairs_leaving(g, np.asarray(Z, dtype=bool))    # ∃x' ∈ r(x,u): x' ∉ Z
    return (g.enabled & ~leaves).reshape(g.n, g.U)


def cpre(system: "FiniteSystem | Game", Z: np.ndarray) -> np.ndarray:
    """cpre(Z) = {x : ∃u ∈ U(x) ∀x' ∈ r(x, u): x' ∈ Z}."""
    return row_any(cpre_inputs(system, Z))


# A layer with at most this many predecessor entries is processed with scalar Python on
# memoryviews (a few µs) instead of a dozen numpy calls (~50 µs): deep, thin attractors
# (long chains) would otherwise pay the numpy call overhead once per layer.
_SMALL = 128
_SMALL_NU = 32         # the same for the removal layers of nu_core (measured: a scalar entry
                       # costs about 1.5 µs, a numpy layer about 40 µs)


def _views(*arrays):
    """Writable views for scalar access (the arrays are contiguous: writes go through)."""
    for a in arrays:
        assert a.flags.c_contiguous
    return [memoryview(a) for a in arrays]


class Attractor:
    """μY. base ∪ (allowed ∩ cpre(Y)), built incrementally layer by layer.

    ``missing[x·|U|+u]`` counts the successors of ``(x, u)`` not yet in Y; a pair whose
    count drops to 0 puts ``x`` (if allowed) into the next layer.  Every transition is
    looked at once over the whole life of the object: O(m + p) in total."""

    def __init__(self, g: Game, allowed: np.ndarray):
        self.g, self.allowed = g, np.ascontiguousarray(allowed, dtype=bool)
        self.missing = g.count.copy()
        # rho[pair]: rank of the layer that completed the pair = max rank of its successors
        self.rho = np.full(g.npairs, g.n + 2, dtype=np.int64)
        self.inY = np.zeros(g.n, dtype=bool)
        self.rank = np.full(g.n, -1, dtype=np.int64)
        self.layers = 0

    def add(self, states: np.ndarray, rank: int) -> int:
        """Add ``states`` (not in Y) with ``rank`` and close under ``allowed ∩ cpre``;
        the layer added at step i gets rank ``rank + i``.  Returns the next free rank."""
        g, ptr = self.g, self.g.pred_ptr
        layer = g.dedupe(np.asarray(states, dtype=np.int64))
        layer = layer[~self.inY[layer]]
        while layer.size:
            if layer.size <= _SMALL and int((ptr[layer + 1] - ptr[layer]).sum()) <= _SMALL:
                layer, rank = self._add_scalar(layer.tolist(), rank)
                continue
            self.inY[layer] = True
            self.rank[layer] = rank
            rank += 1
            self.layers += 1
            P = g.preds(layer)
            np.subtract.at(self.missing, P, 1)
            done = P[self.missing[P] == 0]        # ∀x' ∈ r(x,u): x' ∈ Y, just now
            self.rho[done] = rank - 1
            xs = done // g.U
            xs = xs[self.allowed[xs] & ~self.inY[xs]]
            layer = g.dedupe(xs)
        return rank

    def _add_scalar(self, layer: list, rank: int):
        """The same layers, scalar; hands back the first layer that is large again."""
        g = self.g
        missing, rho, inY, rk, allowed, ptr, pred = _views(
            self.missing, self.rho, self.inY, self.rank, self.allowed, g.pred_ptr, g.pred_pair)
        U = g.U
        for x in layer:
            inY[x] = True
            rk[x] = rank
        while layer:
            if sum(ptr[x + 1] - ptr[x] for x in layer) > _SMALL:
                return np.array(layer, dtype=np.int64), rank
            nxt = []
            for x in layer:
                for p in pred[ptr[x]:ptr[x + 1]]:
                    c = missing[p] - 1
                    missing[p] = c
                    if c == 0:                    # ∀x' ∈ r(x,u): x' ∈ Y, just now
                        rho[p] = rank
                        y = p // U
                        if allowed[y] and not inY[y]:
                            inY[y] = True
                            rk[y] = rank + 1
                            nxt.append(y)
            self.layers += 1
            rank += 1
            layer = nxt
        return np.zeros(0, dtype=np.int64), rank


def nu_core(g: Game, cand: np.ndarray, anchor: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """νZ. anchor ∪ (cand ∩ cpre(Z)) by removal: a pair turns bad at its first successor
    outside Z, a candidate leaves Z when its last good input turns bad.  O(m + p).
    Returns (Z, bad) with ``bad`` exact on the pairs of the states of cand ∪ anchor."""
    inZ = np.ascontiguousarray(cand | anchor)
    anchor = np.ascontiguousarray(anchor, dtype=bool)
    if (g.n - np.count_nonzero(inZ)) * 8 < g.n:
        # few states outside Z: the pairs leaving Z are their predecessors (exact everywhere)
        bad = np.zeros(g.npairs, dtype=bool)
        P = g.preds(np.flatnonzero(~inZ))
        if not g.functional:
            P = g.dedupe(P)
        bad[P] = True
        good = g.n_enabled.copy()
        np.subtract.at(good, P // g.U, 1)
    else:
        # ∃x' ∈ r(x,u): x' ∉ Z — only the pairs of states in Z matter (exact there)
        bad = _pairs_leaving(g, inZ, among=inZ)
        good = _row_count((g.enabled & ~bad).reshape(g.n, g.U))
    # good[x] = |{u ∈ U(x) : r(x, u) ⊆ Z}| on the candidates; states that can never leave
    # Z (anchor) or were never in it get a count that no decrement brings to 0
    if not inZ.all() or anchor.any():
        good[~inZ | anchor] = g.U + 1 + g.npairs
    layer = np.flatnonzero(good == 0)
    inZ[layer] = False
    _nu_layers(g, layer, inZ, bad, good)
    return inZ, bad


def _nu_layers(g: Game, layer: np.ndarray, inZ, bad, good):
    """The removal layers of :func:`nu_core` (``layer`` has just left Z)."""
    ptr, U, functional = g.pred_ptr, g.U, g.functional
    while layer.size:
        if layer.size <= _SMALL_NU and int((ptr[layer + 1] - ptr[layer]).sum()) <= _SMALL_NU:
            layer = _nu_scalar(g, layer.tolist(), inZ, bad, good)
            continue
        P = g.preds(layer)
        P = P[~bad[P]]
        if not functional:         # a pair with two successors in the layer: once
            P = g.dedupe(P)
        bad[P] = True              # (x, u) loses its last guarantee
        xs = P // U
        np.subtract.at(good, xs, 1)
        layer = g.dedupe(xs[good[xs] == 0])
        inZ[layer] = False


def _nu_scalar(g: Game, layer: list, inZ, bad, good) -> np.ndarray:
    """Removal layers of :func:`nu_core`, scalar, while they stay small."""
    vZ, vbad, vgood, ptr, pred = _views(inZ, bad, good, g.pred_ptr, g.pred_pair)
    U = g.U
    while layer:
        n_pred = 0
        for x in layer:
            n_pred += ptr[x + 1] - ptr[x]
        if n_pred > _SMALL_NU:
            return np.array(layer, dtype=np.int64)
        nxt = []
        for x in layer:
            for p in pred[ptr[x]:ptr[x + 1]]:
                if not vbad[p]:                   # (y, u) loses its last guarantee
                    vbad[p] = True
                    y = p // U
                    c = vgood[y] - 1
                    vgood[y] = c
                    if c == 0:
                        vZ[y] = False
                        nxt.append(y)
        layer = nxt
    return np.zeros(0, dtype=np.int64)
