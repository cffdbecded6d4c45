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
and the ranks that justify them; :func:`build_sc` turns it into Ŝ_C
(:class:`relcheck.synthesis.automaton.ControllerAutomaton`).  The game data and the
attractor/core primitives are in :mod:`relcheck.synthesis.game`.
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field
from fractions import Fraction
from typing import Callable, Sequence

import numpy as np

from ..model.errors import DesignError
from .automaton import ControllerAutomaton, GridLabels, load_controller  # noqa: F401  (re-exported: the API of Ŝ_C)
from .game import Attractor, Game, cpre, cpre_inputs, nu_core, row_any, row_argmin  # noqa: F401  (re-exported)
from .game import _TWO  # the tables of two-bool rows (the safety strategy with |U| = 2)

KINDS = ("safety", "reach", "reach-avoid", "reach-stay", "recurrence")

# Roles of winning states for the permissive controller (see _finish).
_RESET, _STAY, _PROGRESS = 0, 1, 2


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
        """The number of winning states."""
        return int(np.count_nonzero(self.winning))

    @property
    def n_permitted(self) -> int:
        """The number of (state, input) pairs the permissive controller allows."""
        return int(np.count_nonzero(self.permissive))

    def summary(self) -> dict:
        """The result in a few numbers (JSON-friendly) for ``relcheck synthesize --json``."""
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
    strategy = np.where(row_any(permissive), row_argmin(np.where(permissive, rho, big + 1)), -1)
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
    W, bad = nu_core(g, safe, np.zeros(g.n, dtype=bool))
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
    A = Attractor(g, _all(g, safe))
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
    A = Attractor(g, safe)
    stay = np.zeros(g.n, dtype=bool)
    r, it = 0, 0
    while True:
        it += 1
        core = nu_core(g, safe & target & ~A.inY, A.inY)[0] & ~A.inY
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
        A = Attractor(g, safe)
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
    if has_labels:      # (mode, point) of the states kept, computed on access
        sc.labels = GridLabels(grid, sc.states)
    return sc
