"""The fast paths of the abstraction builder and of the safety game give exactly the
results of straightforward references.

* The builder (relcheck.systems.abstraction): its int64 fixed-point filter for the huge
  denominators of sampled maps, with the uncertain cells redone in Python integers,
  against ``Lattice.round_point(AffineMap.apply(...))`` in Fraction arithmetic cell by
  cell — on the DC-DC boost converter (SCOTS' dcdc example) on a coarse lattice, on maps
  built to put exact ties and near-ties on that path, and on negative indices.
* The safety game (relcheck.synthesis.fixpoints): the winning domain against a naive
  set-based greatest fixed point, and the whole result (permissive controller, strategy,
  ranks, roles, dtypes) against the generic result builder ``_finish``, on the DC-DC
  abstraction and on random games large enough for the vectorised removal layers.
* The region masks (relcheck.systems.spec.region_mask): the index intervals of the
  constraints on one axis, broadcast, against Region.contains on every exact lattice point
  of random lattices and regions, and against the every-cell route on the DC-DC lattice.
* The offset table of FiniteSystem (count per pair and running sum) against the binary
  search it replaces, in and out of range, and each pair's slice on random systems.
"""
from __future__ import annotations

import itertools
import random
from fractions import Fraction as F

import numpy as np
import pytest

from relcheck.io.loader import parse_design
from relcheck.model.design import TIE_RULES, AffineMap, LinearConstraint, Region
from relcheck.model.lattice import Lattice, round_ratio
from relcheck.synthesis import fixpoints
from relcheck.synthesis.fixpoints import Game, safety, synthesize_spec
from relcheck.synthesis.game import nu_core
from relcheck.systems import abstraction, finite
from relcheck.systems.abstraction import build_abstraction, successor_indices
from relcheck.systems.finite import FiniteSystem
from relcheck.systems import spec
from relcheck.systems.spec import region_mask

# SCOTS v0.2 examples/dcdc: the switch p ∈ {1, 2} selects the dynamics, τ = 1/2; the
# lattice here is 2η = 1/100 instead of SCOTS' 1/2000 (41 × 41 points)
DCDC = """format = 1
[plant]
dimension = 2
modes = ["on"]
[plant.maps.p1]
time = "continuous"
tau = 0.5
A = [["-1/60", 0], [0, "-20/1407"]]
B = [[0], [0]]
c = ["1/3", 0]
[plant.maps.p2]
time = "continuous"
tau = 0.5
A = [["-221/12060", "-40/603"], ["100/1407", "-20/1407"]]
B = [[0], [0]]
c = ["1/3", 0]
[[plant.edges]]
from = "on"
to = "on"
map = "p1"
when = [1]
[[plant.edges]]
from = "on"
to = "on"
map = "p2"
when = [2]
[plant.inputs]
values = [1, 2]
[plant.outputs]
kind = "quantized"
C = [[0, 1]]
step = 1
[[plant.initial]]
mode = "on"
point = [1.35, 5.65]
[abstractions.c]
eta = "ETA"
lo = [1.15, 5.45]
hi = [1.55, 5.85]
ties = "TIES"
[abstractions.o]
eta = "1/20"
lo = [1.15, 5.45]
hi = [1.55, 5.85]
[relations.c]
abstraction = "c"
kappa = 0.01
beta = 0.999
[relations.o]
abstraction = "o"
kappa = 0.05
beta = 0.5
[controller.specification]
kind = "safety"
safe = { box = { lo = [1.15, 5.45], hi = [1.55, 5.85] } }
"""


def dcdc(eta="1/200", ties="half-up"):
    return parse_design(DCDC.replace("ETA", eta).replace("TIES", ties))


def reference_successors(design, name):
    """r̂ cell by cell with Fractions (maps selected by the input's guards)."""
    spec, plant = design.abstractions[name], design.plant
    lat = Lattice.of(spec)
    out = {}
    for k in itertools.product(*(range(lo, hi + 1) for lo, hi in zip(lat.k_lo, lat.k_hi))):
        x = lat.point(k)
        for mode in plant.modes:
            for j, u in enumerate(spec.inputs):
                succ = [(e.target, lat.round_point(plant.maps[e.map].apply(x, u))) for e in plant.edges_from(mode, u)]
                inside = {(m, kk) for m, kk in succ if lat.contains_k(kk)}
                if spec.out_of_domain == "block" and len(inside) < len(succ):
                    inside = set()
                out[(mode, k, j)] = inside
    return out


def builder_successors(gs):
    out = {}
    for x in range(gs.system.n_states):
        mode, k = gs.state_of(x)
        for j in range(gs.system.n_inputs):
            out[(mode, k, j)] = {gs.state_of(int(s)) for s in gs.system.post(x, j)}
    return out


@pytest.fixture
def filter_calls(monkeypatch):
    """Counts the builder's fixed-point-filter calls and the uncertain cells they redo."""
    seen = {"calls": 0, "redone": 0}
    real = abstraction._round_filtered
    real_round = abstraction.round_int_array

    def spy(a, b, D, kgrid, shape, kb, ties):
        seen["calls"] += 1
        return real(a, b, D, kgrid, shape, kb, ties)

    def spy_round(T, D, ties):
        if np.asarray(T).dtype == object:
            seen["redone"] += np.asarray(T).size
        return real_round(T, D, ties)
    monkeypatch.setattr(abstraction, "_round_filtered", spy)
    monkeypatch.setattr(abstraction, "round_int_array", spy_round)
    return seen


# ------------------------------------------------------------------------- builder
@pytest.mark.parametrize("ties", ["half-up", "half-even"])
def test_dcdc_table_matches_fraction_arithmetic(filter_calls, ties):
    d = dcdc(ties=ties)
    gs = build_abstraction(d, "c")
    assert gs.lattice.shape == (41, 41)
    assert builder_successors(gs) == reference_successors(d, "c")
    assert filter_calls["calls"] == 4            # 2 maps × 2 axes, all on the filter path
    # one edge per input, so every blocked pair is dead; nothing else is disabled
    assert gs.blocked_pairs == gs.dead_pairs_drop == int((~gs.system.enabled_matrix()).sum()) > 0


def _near_tie_design(ties: str, lo: str, hi: str) -> str:
    """1-D-per-axis maps with a huge denominator whose successors lie at, or within
    10/3⁴⁰ of, the rounding boundaries: t = α k + γ with α = ½ + 1/3⁴⁰ and
    γ = ½ − 4/3⁴⁰ is an exact tie at k = 4 and near one at every even k."""
    big = 3 ** 40
    alpha = F(1, 2) + F(1, big)
    gamma = (F(1, 2) - F(4, big)) / 10          # the offset c = γ · 2η, 2η = 1/10
    return f"""format = 1
[plant]
dimension = 2
[plant.maps.f]
A = [["{alpha}", 0], [0, "{alpha}"]]
B = [[0], [1]]
c = ["{gamma}", "{-gamma}"]
[plant.inputs]
values = [0, "1/10"]
[plant.outputs]
kind = "quantized"
C = [[1, 0]]
[[plant.initial]]
point = [{lo}, {lo}]
[abstractions.c]
eta = "1/20"
lo = [{lo}, {lo}]
hi = [{hi}, {hi}]
ties = "{ties}"
out_of_domain = "drop"
[abstractions.o]
eta = "1/20"
lo = [{lo}, {lo}]
hi = [{hi}, {hi}]
[relations.c]
abstraction = "c"
kappa = 0.1
beta = 0.9
[relations.o]
abstraction = "o"
kappa = 0.1
beta = 0.9
"""


@pytest.mark.parametrize("ties", TIE_RULES)
@pytest.mark.parametrize("lo,hi", [("0", "1"), ("-1", "1"), ("-2", "-1")])
def test_exact_ties_on_the_filter_path(filter_calls, ties, lo, hi):
    d = parse_design(_near_tie_design(ties, lo, hi))
    gs = build_abstraction(d, "c")
    assert builder_successors(gs) == reference_successors(d, "c")
    assert filter_calls["calls"] == 4 and filter_calls["redone"] > 0


def test_successor_indices_on_flat_and_broadcast_grids():
    """The same exact indices from flat per-cell arrays (as bench/lazy.py passes them) and
    from one array per axis (as the builder does), with random huge-denominator maps and
    every tie rule, against round_ratio on Fractions."""
    rng = random.Random(11)
    for trial in range(30):
        den = rng.choice([3 ** 41, 7 ** 30 * 2, 10 ** 25 + 1])
        A = tuple(tuple(F(rng.randint(-3 * den, 3 * den), den) for _ in range(2)) for _ in range(2))
        c = tuple(F(rng.randint(-5 * den, 5 * den), 7 * den) for _ in range(2))
        m = AffineMap(A=A, B=((F(0),), (F(0),)), c=c)
        lo = [rng.randint(-30, 5), rng.randint(-5, 30)]
        lat = Lattice((F(1, 8), F(1, 6)), tuple(lo), (lo[0] + rng.randint(0, 12), lo[1] + rng.randint(0, 12)),
                      rng.choice(TIE_RULES))
        axes = [np.arange(a, b + 1, dtype=np.int64) for a, b in zip(lat.k_lo, lat.k_hi)]
        flat = [g.reshape(-1) for g in np.meshgrid(*axes, indexing="ij")]
        got_flat = successor_indices(m, (F(0),), lat, flat, lat.ties)
        got_axes = [g.reshape(-1) for g in successor_indices(m, (F(0),), lat,
                                                             np.meshgrid(*axes, indexing="ij", sparse=True), lat.ties)]
        for cell in range(flat[0].size):
            k = (int(flat[0][cell]), int(flat[1][cell]))
            y = m.apply(lat.point(k), (F(0),))
            want = [min(max(round_ratio(y[i] / (2 * lat.eta[i]), lat.ties), lat.k_lo[i] - 1), lat.k_hi[i] + 1)
                    for i in range(2)]
            assert [int(g[cell]) for g in got_flat] == want, (trial, k)
            assert [int(g[cell]) for g in got_axes] == want, (trial, k)


# --------------------------------------------------------------------- safety game
def naive_safety(S: FiniteSystem, safe: np.ndarray) -> np.ndarray:
    """νZ. safe ∩ cpre(Z) by plain iteration over (x, u) pairs."""
    post = [[S.post(x, u) for u in range(S.n_inputs)] for x in range(S.n_states)]
    Z = safe.copy()
    while True:
        new = np.array([Z[x] and any(len(p) and Z[p].all() for p in post[x]) for x in range(S.n_states)], dtype=bool)
        if np.array_equal(new, Z):
            return Z
        Z = new




def generic_safety_result(S: FiniteSystem, safe: np.ndarray):
    """The safety result through the generic builder _finish (ranks 0, role reset)."""
    g = Game.of(S)
    W, bad = nu_core(g, safe, np.zeros(g.n, dtype=bool))
    rho = np.where(bad, g.n + 2, 0)
    return fixpoints._finish(g, "safety", W, np.zeros(g.n, dtype=np.int64), np.full(g.n, fixpoints._RESET),
                             rho, 0.0, 1)


def assert_same_result(a, b):
    for f in ("winning", "permissive", "strategy", "losing_initial", "rank", "role"):
        x, y = getattr(a, f), getattr(b, f)
        assert x.dtype == y.dtype and x.shape == y.shape and np.array_equal(x, y), f
    assert (a.kind, a.realisable, a.iterations) == (b.kind, b.realisable, b.iterations)


def fresh(S):
    return FiniteSystem(S.n_states, S.n_inputs, S.initial, S.src, S.inp, S.dst)


@pytest.fixture(scope="module")
def dcdc_grid():
    d = dcdc()
    return d, build_abstraction(d, "c")


def test_dcdc_safety_matches_the_naive_fixed_point(dcdc_grid):
    d, gs = dcdc_grid
    res = synthesize_spec(gs, d.controller.specification)
    safe = region_mask(gs, d.controller.specification.safe)
    assert safe.all()                                   # the whole domain is safe
    W = naive_safety(gs.system, safe)
    assert np.array_equal(res.winning, W) and 0 < res.n_winning < gs.system.n_states
    assert_same_result(res, generic_safety_result(fresh(gs.system), safe))
    # a shrunk safe box: most states start outside Z (the other start of the removal)
    box = Region((LinearConstraint((1, 0), F("1.25"), F("1.45")), LinearConstraint((0, 1), F("5.5"), F("5.8"))))
    safe = region_mask(gs, box)
    res = safety(gs.system, safe)
    assert np.array_equal(res.winning, naive_safety(gs.system, safe))
    assert_same_result(res, generic_safety_result(fresh(gs.system), safe))


@pytest.mark.parametrize("seed", range(8))
def test_random_safety_games_on_the_vectorised_layers(seed):
    """Games of 2 000–4 000 states: functional ones (one successor per pair, as a rounding
    abstraction with one edge per input) and ones with up to three successors; 2 or 3
    inputs; dense and sparse safe sets."""
    rng = np.random.default_rng(seed)
    n, U = int(rng.integers(2000, 4000)), int(rng.integers(2, 4))
    functional = seed % 2 == 0
    src, inp, dst = [], [], []
    for x in range(n):
        for u in range(U):
            if rng.random() < 0.8:
                k = 1 if functional else int(rng.integers(1, 4))
                for y in set(int(v) for v in np.clip(x + rng.integers(-40, 60, size=k), 0, n - 1)):
                    src.append(x), inp.append(u), dst.append(y)
    S = FiniteSystem.from_transitions(n, U, [0, n // 2], zip(src, inp, dst))
    assert Game.of(fresh(S)).functional == functional
    for p_safe in (0.97, 0.5):
        safe = rng.random(n) < p_safe
        res = safety(fresh(S), safe)
        assert np.array_equal(res.winning, naive_safety(S, safe)), p_safe
        assert_same_result(res, generic_safety_result(fresh(S), safe))


# --------------------------------------------------------------------- region masks
class _Grid:
    """The parts of a GridSystem that region_mask reads: the lattice and the modes."""

    def __init__(self, lattice: Lattice, modes: tuple[str, ...]):
        self.lattice, self.modes, self.ncells = lattice, modes, lattice.size


def per_point_mask(grid, region: Region) -> np.ndarray:
    """The reference: Region.contains on the exact lattice point of every state."""
    return np.array([region.contains(m, grid.lattice.point(grid.lattice.k_of(c)))
                     for m in grid.modes for c in range(grid.ncells)], dtype=bool)


def _random_constraint(rng: random.Random, lat: Lattice) -> LinearConstraint:
    """A constraint on one axis (most), on several axes or on none, with bounds met with
    equality at a lattice point, just beside one, far outside, or absent."""
    kind = rng.choice(["axis", "axis", "axis", "general", "zero"])
    a = [F(0)] * lat.n
    if kind == "axis":
        a[rng.randrange(lat.n)] = F(rng.choice([-3, -1, 1, 2, 5]), rng.choice([1, 3, 7]))
    elif kind == "general":
        a = [F(rng.randint(-4, 4), rng.choice([1, 2, 3])) for _ in range(lat.n)]
    point = lat.point([rng.randint(lo, hi) for lo, hi in zip(lat.k_lo, lat.k_hi)])
    v = sum((ai * xi for ai, xi in zip(a, point)), F(0))

    def bound(sign: int):
        return rng.choice([None, v, v + sign * F(1, 10 ** 20), v - sign * F(1, 10 ** 20),
                           v + sign * F(rng.randint(0, 9), 4), F(sign * 10 ** 6)])
    return LinearConstraint(tuple(a), bound(-1), bound(1))


@pytest.mark.parametrize("seed", range(6))
def test_region_mask_matches_the_exact_per_point_mask(seed):
    """Random lattices (1–3 axes, negative indices, odd η) and random regions: boxes,
    non-axis and constant constraints, empty intervals, equality ties, mode restrictions."""
    rng = random.Random(seed)
    for _ in range(12):
        n = rng.randint(1, 3)
        eta = tuple(F(rng.randint(1, 9), rng.choice([2, 10, 7, 300])) for _ in range(n))
        k_lo = tuple(rng.randint(-6, 2) for _ in range(n))
        k_hi = tuple(lo + rng.randint(0, 7) for lo in k_lo)
        grid = _Grid(Lattice(eta, k_lo, k_hi, rng.choice(TIE_RULES)), ("a", "b", "c")[:rng.randint(1, 3)])
        for _ in range(6):
            constraints = tuple(_random_constraint(rng, grid.lattice) for _ in range(rng.randint(0, 4)))
            modes = rng.choice([None, tuple(rng.sample(grid.modes, rng.randint(0, len(grid.modes))))])
            region = Region(constraints, modes)
            got, want = region_mask(grid, region), per_point_mask(grid, region)
            assert got.dtype == bool and np.array_equal(got, want), (grid.lattice, region)


def test_region_mask_on_the_dcdc_lattice_matches_every_cell_route(dcdc_grid):
    """Boxes on the 641,601 cells of the DC-DC lattice (and one with a diagonal constraint)
    against the route that evaluates every constraint on every cell."""
    d, gs = dcdc_grid
    rng = random.Random(7)
    lat = gs.lattice
    for _ in range(10):
        constraints = [_random_constraint(rng, lat) for _ in range(rng.randint(1, 4))]
        want = np.ones(gs.ncells, dtype=bool)
        for c in constraints:
            want &= spec._constraint_cells(gs, c)
        got = region_mask(gs, Region(tuple(constraints)))
        assert np.array_equal(got, np.tile(want, len(gs.modes)))


def test_region_mask_with_a_huge_bound_denominator_on_zero_values():
    """The every-cell route with a · x̂ = 0 on every cell and a bound over 10²⁰: it used to
    multiply the int64 zeros by the too-large denominator (OverflowError)."""
    grid = _Grid(Lattice((F(1, 2), F(1, 3)), (-2, -1), (2, 3), "half-up"), ("m",))
    for lo, hi, inside in ((F(1, 10 ** 20), None, False), (None, F(1, 10 ** 20), True),
                           (-F(1, 10 ** 20), F(1, 10 ** 20), True)):
        region = Region((LinearConstraint((F(0), F(0)), lo, hi),))
        got = region_mask(grid, region)
        assert np.array_equal(got, per_point_mask(grid, region)) and bool(got.all()) == inside
        assert got.any() == inside


# --------------------------------------------------------------------- offset table
def _search_offsets(key: np.ndarray, npairs: int) -> np.ndarray:
    """The reference: binary search of every pair in the sorted keys."""
    return np.searchsorted(key, np.arange(npairs + 1))


_KEYS = [([], 0), ([], 5), ([0], 1), ([0, 0, 0], 4), ([3, 3], 4), ([1, 4, 4, 7], 8),
         ([0, 1, 2, 3], 4), ([-1, 0, 2], 4), ([0, 2, 9], 4), ([5, 6], 4), ([-3, -2], 2)]


@pytest.mark.parametrize("keys,npairs,dtype", [
    (k, n, t) for k, n in _KEYS for t in (np.int64, np.int32, np.uint32, np.uint64)
    if min(k, default=0) >= 0 or np.dtype(t).kind == "i"])
def test_offsets_equal_the_binary_search(keys, npairs, dtype):
    """In range (the count and running sum) and out of range (the binary search, which
    clamps): the same values and dtype as np.searchsorted."""
    key = np.array(keys, dtype=dtype)
    got, want = finite._offsets(key, npairs), _search_offsets(key, npairs)
    assert got.dtype == want.dtype and np.array_equal(got, want)


@pytest.mark.parametrize("seed", range(4))
def test_finite_system_offsets_on_random_systems(seed):
    """Random systems, given unsorted (the constructor sorts them): each pair's slice holds
    exactly its transitions."""
    rng = np.random.default_rng(seed)
    n, U, m = int(rng.integers(1, 60)), int(rng.integers(1, 5)), int(rng.integers(0, 400))
    src, inp, dst = (rng.integers(0, n, m), rng.integers(0, U, m), rng.integers(0, n, m))
    S = FiniteSystem(n, U, np.array([0]), src, inp, dst)
    assert np.array_equal(S.offsets, _search_offsets(S.src * U + S.inp, n * U))
    for x, u in itertools.product(range(n), range(U)):
        sel = (src == x) & (inp == u)
        assert sorted(S.post(x, u).tolist()) == sorted(dst[sel].tolist())
