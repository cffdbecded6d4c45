"""Controller synthesis on a finite abstraction, played against an adversarial channel.

The game is a :class:`~relcheck.systems.finite.FiniteSystem` ``Ŝ = (X̂, X̂0, Û, r̂)``: the
controller picks ``û ∈ Û(x̂)``, the environment (dropouts, rounding) picks any
``x̂' ∈ r̂(x̂, û)``.  Everything rests on the controllable predecessor

    cpre(Z) = {x : ∃u ∈ U(x) ∀x' ∈ r(x, u): x' ∈ Z}

and the fixed points (docs/specifications.md)

    safety       □ safe              νZ. safe ∩ cpre(Z)
    reach        ◇ target            μZ. target ∪ cpre(Z)
    reach-avoid  safe U target       μZ. target ∪ (safe ∩ cpre(Z))
    reach-stay   □ safe ∧ ◇□ target  μY. νZ. safe ∩ ((target ∩ cpre(Z)) ∪ cpre(Y))
    recurrence   □ safe ∧ □◇ target  νZ. μY. safe ∩ ((target ∩ cpre(Z)) ∪ cpre(Y))

Algorithms (m transitions, n states, p = n·|Û| state-input pairs):

* attractors (μ) count, for every pair ``(x, u)``, the successors not yet in the set and
  walk the predecessor lists (CSR, built once) of each newly added layer: O(m + p);
* safety-type greatest fixed points (ν) mark a pair bad at its first successor leaving
  the set and count, per state, the inputs still good: O(m + p);
* the largest successor rank of every pair (for the permissive controller) is recorded
  when the pair completes, so no extra sweep is needed;
* the layers are processed whole with numpy (a few vectorised calls per layer), so the
  Python overhead is per layer, not per transition.
* recurrence: one attractor per outer ν-iteration, O(k·(m + p)) for k outer iterations
  (k ≤ n; the classical Büchi-game bound O(n·m));
* reach-stay: one incremental attractor for the whole run (O(m + p) in total) and one
  safety-type core per outer μ-iteration, O(k·(m + p)) for k iterations (k ≤ n).

Each result carries the winning domain, a permissive controller, a deterministic strategy
and the ranks that justify them; :func:`build_sc` turns it into Ŝ_C.
"""
from __future__ import annotations

import sys
import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Sequence

import numpy as np

from ..model.errors import DesignError
from ..systems.finite import FiniteSystem

KINDS = ("safety", "reach", "reach-avoid", "reach-stay", "recurrence")

# Games with at least this many transitions build their predecessor lists with scipy's
# counting sort (CSR → CSC, about 4× faster per transition); smaller ones with a numpy
# stable sort unless scipy is imported already (importing it costs about 0.2 s, the numpy
# sort of 10⁶ transitions about 45 ms).
_SCIPY_FROM = 1_000_000

# Roles of winning states for the permissive controller (see _finish).
_RESET, _STAY, _PROGRESS = 0, 1, 2


# --------------------------------------------------------------------------- game data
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


def _row_any(M: np.ndarray) -> np.ndarray:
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


def _row_argmin(V: np.ndarray) -> np.ndarray:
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
    return _row_any(cpre_inputs(system, Z))


# A layer with at most this many predecessor entries is processed with scalar Python on
# memoryviews (a few µs) instead of a dozen numpy calls (~50 µs): deep, thin attractors
# (long chains) would otherwise pay the numpy call overhead once per layer.
_SMALL = 128
_SMALL_NU = 32         # the same for the removal layers of _nu_core (measured: a scalar entry
                       # costs about 1.5 µs, a numpy layer about 40 µs)


def _views(*arrays):
    """Writable views for scalar access (the arrays are contiguous: writes go through)."""
    for a in arrays:
        assert a.flags.c_contiguous
    return [memoryview(a) for a in arrays]


class _Attractor:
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


def _nu_core(g: Game, cand: np.ndarray, anchor: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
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
    """The removal layers of :func:`_nu_core` (``layer`` has just left Z)."""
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
    """Removal layers of :func:`_nu_core`, scalar, while they stay small."""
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


# ----------------------------------------------------------------------------- results
@dataclass(eq=False)
class SynthesisResult:
    """The outcome of one game.

    ``winning[x]``: the specification can be enforced from x.  ``permissive[x, u]``: u is
    allowed at x by the permissive controller (docs/specifications.md, "permissive").
    ``strategy[x]``: one input per winning state (−1 where none is needed or none exists),
    the permitted input with the smallest maximal successor rank, ties by lowest index.
    ``rank[x]``: the rank justifying the controller (−1 outside the winning domain).
    ``losing_initial``: the initial states (ids) outside the winning domain;
    ``realisable``: every initial state is winning."""

    kind: str
    winning: np.ndarray
    permissive: np.ndarray
    strategy: np.ndarray
    losing_initial: np.ndarray
    realisable: bool
    seconds: float
    rank: np.ndarray = field(default=None, repr=False)
    role: np.ndarray = field(default=None, repr=False)
    iterations: int = 0

    @property
    def n_winning(self) -> int:
        return int(np.count_nonzero(self.winning))

    @property
    def n_permitted(self) -> int:
        return int(np.count_nonzero(self.permissive))

    def summary(self) -> dict:
        return {"kind": self.kind, "winning": self.n_winning,
                "permitted_pairs": self.n_permitted, "realisable": self.realisable,
                "losing_initial": [int(x) for x in self.losing_initial],
                "iterations": self.iterations, "seconds": round(self.seconds, 6)}


def _finish(g: Game, kind: str, W: np.ndarray, rank: np.ndarray, role: np.ndarray,
            rho: np.ndarray, t0: float, iterations: int) -> SynthesisResult:
    """Permissive controller and strategy from the ranks.

    ``rho[x·|U|+u]`` is the largest rank of the successors r(x, u) (> n if one is
    losing): reset states permit every u with r(x,u) ⊆ W; stay states every u with
    rho ≤ rank(x); progress states every u with rho < rank(x)."""
    big = np.int64(g.n + 2)
    rank = np.where(W, rank, -1)
    rho = np.where(g.enabled, rho, big)
    thresh = np.where(role == _RESET, big - 1, np.where(role == _STAY, rank, rank - 1))
    thresh = np.where(W, thresh, -1)
    rho = rho.reshape(g.n, g.U)
    permissive = rho <= thresh[:, None]
    strategy = np.where(_row_any(permissive), _row_argmin(np.where(permissive, rho, big + 1)), -1)
    initial = np.asarray(g.system.initial, dtype=np.int64)
    losing = initial[~W[initial]]
    return SynthesisResult(kind, W, permissive, strategy.astype(np.int64), losing,
                           bool(losing.size == 0), time.perf_counter() - t0,
                           rank=rank, role=np.where(W, role, -1), iterations=iterations)


def _all(g: Game, mask) -> np.ndarray:
    return np.ones(g.n, dtype=bool) if mask is None else np.asarray(mask, dtype=bool)


# ------------------------------------------------------------------------- fixed points
def safety(system, safe=None) -> SynthesisResult:
    """□ safe:  νZ. safe ∩ cpre(Z)  — ∃u ∈ U(x) ∀x' ∈ r(x,u): x' ∈ Z, for ever.

    Permissive: every u with r(x, u) ⊆ W (the maximally permissive safety controller)."""
    t0 = time.perf_counter()
    g = Game.of(system)
    safe = _all(g, safe)
    W, bad = _nu_core(g, safe, np.zeros(g.n, dtype=bool))
    return _finish_safety(g, W, bad, t0, every_state_safe=bool(safe.all()))


def _finish_safety(g: Game, W: np.ndarray, bad: np.ndarray, t0: float,
                   every_state_safe: bool = False) -> SynthesisResult:
    """:func:`_finish` for safety (rank 0 and role *reset* on W, ρ = 0 exactly on the
    enabled pairs that stay in W), computed directly: permissive[x, u] = x ∈ W ∧ u ∈ U(x)
    ∧ r(x, u) ⊆ W; the strategy is the lowest permitted input.  A state removed from Z has
    every enabled pair bad, so the restriction to W only matters for the states that were
    never safe (none when ``every_state_safe``)."""
    perm = g.enabled & ~bad
    if g.U == 2:
        # a row of two bools read as one uint16 (numpy is slow on an inner axis of length 2)
        rows = perm.view(np.uint16)
        if not every_state_safe:
            rows &= W.view(np.uint8).astype(np.uint16) * np.uint16(0x0101)
        strategy = _TWO["lowest"][rows]
    else:
        if not every_state_safe:
            perm &= np.repeat(W, g.U)
        strategy = _lowest_permitted(perm.reshape(g.n, g.U))
    permissive = perm.reshape(g.n, g.U)
    initial = np.asarray(g.system.initial, dtype=np.int64)
    losing = initial[~W[initial]]
    rank = np.subtract(W, 1, dtype=np.int64)           # 0 on W, -1 off it
    role = rank.copy() if _RESET == 0 else np.where(W, np.int64(_RESET), np.int64(-1))
    return SynthesisResult("safety", W, permissive, strategy, losing, bool(losing.size == 0),
                           time.perf_counter() - t0, rank=rank, role=role, iterations=1)


def _lowest_permitted(permissive: np.ndarray) -> np.ndarray:
    """Per row, the lowest column that is True (-1: none), as int64."""
    n, U = permissive.shape
    if U > 12:
        return np.where(permissive.any(axis=1), permissive.argmax(axis=1), -1).astype(np.int64)
    code = np.zeros(n, dtype=np.uint16)                # the row's bits, and a table
    for j in range(U):
        code |= permissive[:, j].view(np.uint8).astype(np.uint16) << j
    lowest = np.full(1 << U, -1, dtype=np.int64)
    for c in range(1, 1 << U):
        lowest[c] = (c & -c).bit_length() - 1
    return lowest[code]


def _reach(system, kind, safe, target) -> SynthesisResult:
    t0 = time.perf_counter()
    g = Game.of(system)
    A = _Attractor(g, _all(g, safe))
    A.add(np.flatnonzero(_all(g, target)), 0)
    role = np.where(A.rank == 0, _RESET, _PROGRESS)
    return _finish(g, kind, A.inY, A.rank, role, A.rho, t0, A.layers)


def reachability(system, target) -> SynthesisResult:
    """◇ target:  μZ. target ∪ cpre(Z)  — ∃u ∈ U(x) ∀x' ∈ r(x,u): x' ∈ Z.

    rank = attractor layer (0 on the target).  Permissive: off the target, every u whose
    successors all have a smaller rank (so every play consistent with it reaches the target
    within rank(x) steps); on the target, every u with r(x, u) ⊆ W (none may exist: the
    objective is met there)."""
    return _reach(system, "reach", None, target)


def reach_avoid(system, safe, target) -> SynthesisResult:
    """safe U target:  μZ. target ∪ (safe ∩ cpre(Z)).  Permissive as for reach."""
    return _reach(system, "reach-avoid", safe, target)


def reach_stay(system, safe, target) -> SynthesisResult:
    """□ safe ∧ ◇□ target:  μY. νZ. safe ∩ ((target ∩ cpre(Z)) ∪ cpre(Y)).

    Computed as an increasing chain that alternates (a) the attractor closure
    Y := μX. Y ∪ (safe ∩ cpre(X)) and (b) the new core
    C := νZ. (safe ∩ target ∖ Y) ∩ cpre(Z ∪ Y)   [∃u ∀x' ∈ r(x,u): x' ∈ Z ∪ Y],
    Y := Y ∪ C, until C = ∅; then Y is the fixed point (docs/specifications.md).

    Ranks increase along the chain; core states are *stay* states: they permit every u
    whose successors have rank ≤ rank(x) (states of equal rank form one core inside the
    target); attractor states permit u only if every successor has a smaller rank.  On any
    play consistent with the controller the rank never increases, so it is eventually
    constant, and from then on the play stays in one core ⊆ target."""
    t0 = time.perf_counter()
    g = Game.of(system)
    safe, target = _all(g, safe), _all(g, target)
    A = _Attractor(g, safe)
    stay = np.zeros(g.n, dtype=bool)
    r, it = 0, 0
    while True:
        it += 1
        core = _nu_core(g, safe & target & ~A.inY, A.inY)[0] & ~A.inY
        if not core.any():
            break
        ids = np.flatnonzero(core)
        stay[ids] = True
        r = A.add(ids, r)
    role = np.where(stay, _STAY, _PROGRESS)
    return _finish(g, "reach-stay", A.inY, A.rank, role, A.rho, t0, it)


def recurrence(system, safe, target) -> SynthesisResult:
    """□ safe ∧ □◇ target (Büchi):  νZ. μY. safe ∩ ((target ∩ cpre(Z)) ∪ cpre(Y)).

    Outer ν-iteration from Z = X̂: B := safe ∩ target ∩ cpre(Z), Z := μY. B ∪ (safe ∩
    cpre(Y)) (one attractor), until Z is stable.  rank = attractor layer of the last
    iteration (0 on B).  Permissive: on B every u with r(x, u) ⊆ W; elsewhere every u whose
    successors all have a smaller rank — so every consistent play stays in W ⊆ safe and
    visits B ⊆ target at least once every (max rank + 1) steps."""
    t0 = time.perf_counter()
    g = Game.of(system)
    safe, target = _all(g, safe), _all(g, target)
    Z = np.ones(g.n, dtype=bool)
    it = 0
    while True:
        it += 1
        B = safe & target & cpre(g, Z)         # ∃u ∈ U(x) ∀x' ∈ r(x,u): x' ∈ Z
        A = _Attractor(g, safe)
        A.add(np.flatnonzero(B), 0)
        if np.array_equal(A.inY, Z):
            break
        Z = A.inY
    role = np.where(A.rank == 0, _RESET, _PROGRESS)
    return _finish(g, "recurrence", Z, A.rank, role, A.rho, t0, it)


def synthesize(system, kind: str, safe=None, target=None) -> SynthesisResult:
    """Solve the game of ``kind`` (one of :data:`KINDS`) on ``system``."""
    if kind == "safety":
        return safety(system, safe)
    if target is None:
        raise DesignError("controller.specification.target", f"a {kind} specification needs a target")
    if kind == "reach":
        if safe is not None and not np.all(safe):
            return reach_avoid(system, safe, target)
        return reachability(system, target)
    if kind == "reach-avoid":
        return reach_avoid(system, safe, target)
    if kind == "reach-stay":
        return reach_stay(system, safe, target)
    if kind == "recurrence":
        return recurrence(system, safe, target)
    raise DesignError("controller.specification.kind", "unknown specification kind", value=kind,
                      expected="one of " + ", ".join(KINDS))


def synthesize_spec(grid, spec) -> SynthesisResult:
    """Synthesise the design's :class:`~relcheck.model.design.Specification` on a grid system."""
    from ..systems.spec import spec_masks
    safe, target = spec_masks(grid, spec)
    return synthesize(grid.system, spec.kind, safe, target)


# --------------------------------------------------------------------- tightest target
@dataclass
class Band:
    """The outcome of :func:`tightest_band`: the smallest realisable δ (``None`` if even
    the largest candidate is unrealisable), its synthesis result and every probe made."""

    delta: Fraction | None
    result: SynthesisResult | None
    probes: list[tuple[Fraction, bool]]
    seconds: float


def tightest_band(grid, make_region: Callable[[Fraction], object], candidates: Sequence,
                  kind: str = "recurrence", safe=None) -> Band:
    """Smallest δ among ``candidates`` for which ``kind`` with target ``make_region(δ)``
    (and safe region ``safe``) is realisable from the initial states.

    Realisability is monotone in δ when the regions grow with δ (every fixed point above is
    monotone in the target), so bisection over the sorted candidates is exact: with the
    distinct values |C x̂ − c| of the cells (:func:`relcheck.systems.spec.band_candidates`) as
    candidates, the answer is the smallest realisable real δ."""
    from ..systems.spec import region_mask
    t0 = time.perf_counter()
    cands = sorted({Fraction(c) for c in candidates})
    safe_mask = region_mask(grid, safe) if safe is not None and not isinstance(safe, np.ndarray) else safe
    probes: list[tuple[Fraction, bool]] = []
    results: dict[int, SynthesisResult] = {}

    def ok(i: int) -> bool:
        res = synthesize(grid.system, kind, safe_mask, region_mask(grid, make_region(cands[i])))
        results[i] = res
        probes.append((cands[i], res.realisable))
        return res.realisable

    if not cands or not ok(len(cands) - 1):
        return Band(None, None, probes, time.perf_counter() - t0)
    lo, hi = -1, len(cands) - 1          # invariant: cands[hi] realisable, lo unrealisable
    while hi - lo > 1:
        mid = (lo + hi) // 2
        if ok(mid):
            hi = mid
        else:
            lo = mid
    return Band(cands[hi], results[hi], probes, time.perf_counter() - t0)


# ------------------------------------------------------------------------------ Ŝ_C
@dataclass(eq=False)
class ControllerAutomaton:
    """A finite controller Ŝ_C = (X̂_C, X̂_C0, Û_C, r̂_C) over the states of a grid
    abstraction Ŝ, with R̂_C = {(x̂_C, x̂, û_C, û) : x̂ = states[x̂_C] ∧ û = base(x̂_C, û_C)}.

    ``states[i]`` is the Ŝ state id of controller state ``i`` (so R̂_CX is the identity
    x̂_C = x̂); ``initial`` are controller state indices; ``inputs`` the labels of Û_C;
    ``transitions`` an int64 array of rows ``(i, v, j)`` meaning ``j ∈ r̂_C(i, v)``, sorted
    and unique.  ``input_index[v]`` is the Ŝ input index of controller input ``v`` (the
    identity û = û_C; ``None`` means index v itself) and ``input_map`` optionally overrides
    it per state: ``{(i, v): Ŝ input index}``.  ``labels`` are the (mode, point) of each
    state, kept for :meth:`to_json`.

    The JSON form (:meth:`to_json`, :meth:`from_json`) is also how a user gives an explicit
    Ŝ_C (the paper's Fig. 2); docs/specifications.md describes it."""

    states: list[int]
    initial: list[int]
    inputs: list[tuple]
    transitions: np.ndarray
    input_index: list[int] | None = None
    input_map: dict[tuple[int, int], int] | None = None
    labels: list[tuple[str, tuple[Fraction, ...]]] | None = None
    abstraction: str = ""
    note: str = ""

    def __post_init__(self):
        t = np.asarray(self.transitions, dtype=np.int64).reshape(-1, 3)
        if len(t):
            t = np.unique(t, axis=0)          # lexicographic (i, v, j), duplicates removed
        self.transitions = t
        self.states = [int(s) for s in self.states]
        self.initial = sorted({int(i) for i in self.initial})

    @property
    def n_states(self) -> int:
        return len(self.states)

    @property
    def n_inputs(self) -> int:
        return len(self.inputs)

    @property
    def n_transitions(self) -> int:
        return int(len(self.transitions))

    def base_input(self, i: int, v: int) -> int:
        """The Ŝ input û with (x̂_C, x̂, û_C, û) ∈ R̂_C for controller state i, input v."""
        if self.input_map is not None and (i, v) in self.input_map:
            return int(self.input_map[(i, v)])
        return int(v if self.input_index is None else self.input_index[v])

    def base_inputs(self, i: np.ndarray, v: np.ndarray) -> np.ndarray:
        """Vectorised :meth:`base_input`."""
        idx = np.arange(self.n_inputs) if self.input_index is None else np.asarray(self.input_index)
        out = idx[v].astype(np.int64) if len(v) else np.zeros(0, dtype=np.int64)
        if self.input_map:
            for k, (a, b) in enumerate(zip(i.tolist(), v.tolist())):
                if (a, b) in self.input_map:
                    out[k] = self.input_map[(a, b)]
        return out

    def system(self) -> FiniteSystem:
        """Ŝ_C as a :class:`FiniteSystem` over the controller state indices."""
        t = self.transitions
        return FiniteSystem(self.n_states, self.n_inputs, np.asarray(self.initial, dtype=np.int64),
                            t[:, 0].copy(), t[:, 1].copy(), t[:, 2].copy(),
                            state_label=lambda i: self.labels[i] if self.labels else self.states[i],
                            input_label=lambda v: self.inputs[v], name="Ŝ_C")

    def reachable_part(self) -> "ControllerAutomaton":
        """The restriction of Ŝ_C to the states reachable from X̂_C0."""
        keep = np.flatnonzero(self.system().reachable())
        loc = np.full(self.n_states, -1, dtype=np.int64)
        loc[keep] = np.arange(len(keep))
        t = self.transitions
        t = t[loc[t[:, 0]] >= 0] if len(t) else t
        t = np.stack([loc[t[:, 0]], t[:, 1], loc[t[:, 2]]], axis=1) if len(t) else t
        imap = None
        if self.input_map is not None:
            imap = {(int(loc[i]), v): u for (i, v), u in self.input_map.items() if loc[i] >= 0}
        return ControllerAutomaton([self.states[k] for k in keep], [int(loc[i]) for i in self.initial],
                                   list(self.inputs), t, self.input_index, imap,
                                   [self.labels[k] for k in keep] if self.labels else None,
                                   self.abstraction, self.note)

    # ----------------------------------------------------------------------- JSON
    def to_json(self) -> dict:
        """Deterministic JSON form; numbers are exact strings (``"4/125"``)."""
        from ..model.numbers import to_json_number
        if self.labels is None:
            raise ValueError("to_json needs the state labels (build the automaton from a grid)")
        out = {
            "format": 1,
            "kind": "relcheck.controller",
            "abstraction": self.abstraction,
            "note": self.note,
            "inputs": [[to_json_number(x) for x in u] for u in self.inputs],
            "states": [{"mode": m, "point": [to_json_number(x) for x in p]} for m, p in self.labels],
            "initial": list(self.initial),
            "transitions": self.transitions.tolist(),
        }
        if self.input_map:
            out["input_map"] = [[i, v, u] for (i, v), u in sorted(self.input_map.items())]
        if self.input_index is not None and list(self.input_index) != list(range(self.n_inputs)):
            out["input_index"] = list(self.input_index)
        return out

    @staticmethod
    def from_json(data, grid, path: str = "controller") -> "ControllerAutomaton":
        """Load and validate the JSON form against the grid abstraction Ŝ; errors are
        :class:`~relcheck.model.errors.DesignError` naming the key path."""
        return _controller_from_json(data, grid, path)


def build_sc(grid, result: SynthesisResult, *, use: str = "permissive",
             reachable: bool = True) -> ControllerAutomaton:
    """Ŝ_C from a synthesis result on Ŝ = ``grid.system``.

    X̂_C = the winning states of Ŝ; X̂_C0 = X̂0 ∩ winning; Û_C = Û;
    r̂_C(x, u) = r̂(x, u) if u is permitted at x (by the permissive controller, or by the
    strategy with ``use="strategy"``), else ∅; R̂_C the identity.  With ``reachable``
    only the part reachable from X̂_C0 is kept."""
    system = grid.system if hasattr(grid, "system") else grid
    g = Game.of(system)
    if use == "permissive":
        allowed = result.permissive
    elif use == "strategy":
        allowed = np.zeros((g.n, g.U), dtype=bool)
        w = np.flatnonzero(result.strategy >= 0)
        allowed[w, result.strategy[w]] = True
    else:
        raise ValueError("use is 'permissive' or 'strategy'")
    W = np.asarray(result.winning, dtype=bool)
    keep_t = np.repeat(allowed.reshape(-1), g.count)   # per transition: its pair is permitted
    states = np.flatnonzero(W)
    loc = np.full(g.n, -1, dtype=np.int64)
    loc[states] = np.arange(len(states))
    src, inp, dst = system.src[keep_t], system.inp[keep_t], system.dst[keep_t]
    if np.any(loc[dst] < 0):
        raise AssertionError("a permitted input leads outside the winning domain")
    init = [int(loc[x]) for x in system.initial if W[x]]
    has_labels = hasattr(grid, "state_of")
    inputs = [tuple(u) for u in grid.inputs] if has_labels else [system.input_label(j) for j in range(system.n_inputs)]
    sc = ControllerAutomaton(states.tolist(), init, inputs,
                             np.stack([loc[src], inp, loc[dst]], axis=1),
                             abstraction=getattr(system, "name", ""),
                             note=f"synthesised: {result.kind} ({use})")
    if reachable:
        sc = sc.reachable_part()
    if has_labels:      # (mode, point) of the states kept only: exact points cost Fraction arithmetic
        sc.labels = [(m, grid.lattice.point(k)) for m, k in (grid.state_of(int(x)) for x in sc.states)]
    return sc


def _controller_from_json(data, grid, path: str) -> ControllerAutomaton:
    from ..model.numbers import parse_number

    def err(p, msg, **kw):
        return DesignError(p, msg, **kw)

    def integer(v, p, lo, hi):
        if isinstance(v, bool) or not isinstance(v, int):
            raise err(p, "must be an integer", value=v)
        if not lo <= v < hi:
            raise err(p, "index out of range", value=v, expected=f"an integer in [{lo}, {hi})")
        return v

    def number(v, p):
        if isinstance(v, float):
            raise err(p, "binary floats are not accepted", value=v,
                      hint='write the number as a string, e.g. "0.032" or "4/125"')
        try:
            return parse_number(v)
        except ValueError as e:
            raise err(p, str(e), value=v) from None

    def vector(v, p, n):
        if isinstance(v, (str, int)) and not isinstance(v, bool) and n == 1:
            v = [v]
        if not isinstance(v, list) or len(v) != n:
            raise err(p, f"must be a list of {n} numbers", value=v)
        return tuple(number(x, f"{p}[{i}]") for i, x in enumerate(v))

    if not isinstance(data, dict):
        raise err(path, "must be a JSON object", value=type(data).__name__)
    known = {"format", "kind", "run_id", "abstraction", "note", "inputs", "states", "initial",
             "transitions", "input_map", "input_index"}
    unknown = sorted(set(data) - known)
    if unknown:
        raise err(f"{path}.{unknown[0]}", "unknown key", expected="one of " + ", ".join(sorted(known)))
    if data.get("format", 1) != 1:
        raise err(f"{path}.format", "unsupported format", value=data.get("format"), expected="1")
    if data.get("kind", "relcheck.controller") != "relcheck.controller":
        raise err(f"{path}.kind", "not a relcheck controller", value=data.get("kind"),
                  expected='"relcheck.controller"')
    plant, lat = grid.plant, grid.lattice
    base_inputs = [tuple(u) for u in grid.inputs]
    for key in ("inputs", "states", "transitions"):
        if key not in data:
            raise err(f"{path}.{key}", "missing required key")
    # inputs
    raw = data["inputs"]
    if not isinstance(raw, list) or not raw:
        raise err(f"{path}.inputs", "must be a non-empty list of input vectors", value=raw)
    inputs = [vector(u, f"{path}.inputs[{i}]", plant.m) for i, u in enumerate(raw)]
    if len(set(inputs)) != len(inputs):
        raise err(f"{path}.inputs", "inputs must be distinct")
    # states
    raw = data["states"]
    if not isinstance(raw, list):
        raise err(f"{path}.states", "must be a list of {mode, point}", value=raw)
    states, labels, seen = [], [], {}
    for i, s in enumerate(raw):
        p = f"{path}.states[{i}]"
        if not isinstance(s, dict) or set(s) - {"mode", "point"} or "mode" not in s or "point" not in s:
            raise err(p, "must be an object {mode, point}", value=s)
        mode = s["mode"]
        if not plant.has_mode(mode):
            raise err(f"{p}.mode", "names an unknown mode", value=mode,
                      expected="one of " + ", ".join(plant.modes[:12]) + (", …" if len(plant.modes) > 12 else ""))
        pt = vector(s["point"], f"{p}.point", lat.n)
        k = []
        for ax, (x, e) in enumerate(zip(pt, lat.eta)):
            q = x / (2 * e)
            if q.denominator != 1:
                raise err(f"{p}.point[{ax}]", "not a lattice point of the abstraction", value=str(x),
                          hint=f"points are multiples of 2η = {2 * e}")
            k.append(int(q))
        if not lat.contains_k(k):
            raise err(f"{p}.point", "outside the abstraction's domain", value=[str(x) for x in pt])
        sid = grid.state_id(mode, k)
        if sid in seen:
            raise err(p, f"repeats state {seen[sid]} (R̂_C is the identity on states)")
        seen[sid] = i
        states.append(sid)
        labels.append((mode, lat.point(k)))
    n = len(states)
    # initial
    raw = data.get("initial", [])
    if not isinstance(raw, list):
        raise err(f"{path}.initial", "must be a list of state indices", value=raw)
    initial = [integer(v, f"{path}.initial[{i}]", 0, n) for i, v in enumerate(raw)]
    # transitions
    raw = data["transitions"]
    if not isinstance(raw, list):
        raise err(f"{path}.transitions", "must be a list of [state, input, state]", value=raw)
    trans = []
    for i, t in enumerate(raw):
        p = f"{path}.transitions[{i}]"
        if not isinstance(t, list) or len(t) != 3:
            raise err(p, "must be [state, input, state] (indices)", value=t)
        trans.append((integer(t[0], f"{p}[0]", 0, n), integer(t[1], f"{p}[1]", 0, len(inputs)),
                      integer(t[2], f"{p}[2]", 0, n)))
    # input relation
    input_map = None
    if "input_map" in data:
        raw = data["input_map"]
        if not isinstance(raw, list):
            raise err(f"{path}.input_map", "must be a list of [state, input, abstract input index]", value=raw)
        input_map = {}
        for i, t in enumerate(raw):
            p = f"{path}.input_map[{i}]"
            if not isinstance(t, list) or len(t) != 3:
                raise err(p, "must be [state, input, abstract input index]", value=t)
            key = (integer(t[0], f"{p}[0]", 0, n), integer(t[1], f"{p}[1]", 0, len(inputs)))
            if key in input_map:
                raise err(p, "repeats a (state, input) pair", value=t)
            input_map[key] = integer(t[2], f"{p}[2]", 0, len(base_inputs))
    if "input_index" in data:
        raw = data["input_index"]
        if not isinstance(raw, list) or len(raw) != len(inputs):
            raise err(f"{path}.input_index", "must list one abstract input index per input", value=raw)
        input_index = [integer(v, f"{path}.input_index[{i}]", 0, len(base_inputs)) for i, v in enumerate(raw)]
    else:
        input_index = []
        for i, u in enumerate(inputs):
            if u in base_inputs:
                input_index.append(base_inputs.index(u))
            elif input_map is not None and all((s, i) in input_map for s in range(n)):
                input_index.append(0)    # never used: input_map covers every state
            else:
                raise err(f"{path}.inputs[{i}]", "is not an input of the abstraction",
                          value=[str(x) for x in u],
                          expected="one of " + ", ".join(str([str(x) for x in b]) for b in base_inputs),
                          hint="R̂_C relates û_C to the equal û; give input_map otherwise")
    if input_index == list(range(len(inputs))):
        input_index = None
    note = data.get("note", "")
    if not isinstance(note, str):
        raise err(f"{path}.note", "must be a string", value=note)
    return ControllerAutomaton(states, initial, inputs, np.array(trans, dtype=np.int64).reshape(-1, 3),
                               input_index, input_map, labels,
                               str(data.get("abstraction", "")), note)


MAX_AUTOMATON_BYTES = 256 * 2 ** 20


def load_controller(path, grid) -> ControllerAutomaton:
    """Read an explicit Ŝ_C from a JSON file (decimals kept exact).  The file is read as
    untrusted input: a regular file of at most 256 MiB, JSON within the caps of
    :func:`relcheck.io.inputfile.load_json` (nesting depth, value count, number length)."""
    from ..io.inputfile import load_json
    data = load_json(path, MAX_AUTOMATON_BYTES, "controller automaton (JSON)")
    return ControllerAutomaton.from_json(data, grid, "controller")
