"""The exact grid abstractions of the paper (Sec. 6), transition by transition.

Every expected successor below is computed by hand from the paper's data:
A = diag(0.5, 0.25), B = (3.6056, 3.9051)ᵀ, U = {0.032, 0.064}; the c-lattice is 0.01
(η = 0.005) and the o-lattice 0.1 (η = 0.05) on [0, 0.4]².
"""
from __future__ import annotations

import itertools
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from relcheck.io import loader
from relcheck.systems.abstraction import build_abstraction
from relcheck.model.design import TIE_RULES
from relcheck.model.lattice import Lattice
from relcheck.io.loader import load_design, parse_design

PAPER_TEXT = (Path(loader.__file__).parent.parent / "designs" / "mizoguchi-ushio-2016.toml").read_text("utf-8")
U1, U2 = F(32, 1000), F(64, 1000)          # 0.032, 0.064


def D(s: str) -> F:
    return F(s)


def pt(*xs: str):
    return tuple(F(x) for x in xs)


def with_c(**changes) -> str:
    """The paper design with keys of [abstractions.c] changed."""
    head, _, rest = PAPER_TEXT.partition("[abstractions.c]\n")
    block, sep, tail = rest.partition("\n# o-abstraction")
    for key, value in changes.items():
        lines = block.split("\n")
        idx = [i for i, ln in enumerate(lines) if ln.startswith(f"{key} = ")]
        assert len(idx) == 1, key
        lines[idx[0]] = f"{key} = {value}"
        block = "\n".join(lines)
    return head + "[abstractions.c]\n" + block + sep + tail


@pytest.fixture(scope="module")
def paper():
    return load_design()


@pytest.fixture(scope="module")
def c_sys(paper):
    return build_abstraction(paper, "c")


@pytest.fixture(scope="module")
def o_sys(paper):
    return build_abstraction(paper, "o")


@pytest.fixture(scope="module")
def c_drop():
    return build_abstraction(parse_design(with_c(out_of_domain='"drop"')), "c")


def sid(gs, mode, point):
    k = tuple(int(x / (2 * e)) for x, e in zip(point, gs.lattice.eta))
    assert gs.lattice.point(k) == tuple(point)
    return gs.state_id(mode, k)


def uid(gs, u):
    return gs.inputs.index((u,))


def successors(gs, mode, point, u):
    """r̂((x̂, mode), û) as a set of (mode, lattice point)."""
    out = set()
    for s in gs.system.post(sid(gs, mode, point), uid(gs, u)):
        m, k = gs.state_of(int(s))
        out.add((m, gs.lattice.point(k)))
    return out


def enabled(gs, mode, point):
    return [gs.inputs[j][0] for j in gs.system.enabled(sid(gs, mode, point))]


# --------------------------------------------------------------------------- sizes
def test_state_counts(c_sys, o_sys):
    assert c_sys.lattice.shape == (41, 41) and c_sys.ncells == 1681
    assert c_sys.system.n_states == 6724
    assert o_sys.lattice.shape == (5, 5) and o_sys.ncells == 25
    assert o_sys.system.n_states == 100
    assert c_sys.system.n_inputs == o_sys.system.n_inputs == 2
    assert c_sys.inputs == o_sys.inputs == ((U1,), (U2,))


def test_lattice_points_are_exact(c_sys, o_sys):
    assert c_sys.lattice.point((40, 40)) == (D("0.4"), D("0.4"))
    assert c_sys.lattice.point((12, 1)) == (D("0.12"), D("0.01"))
    assert o_sys.lattice.point((3, 0)) == (D("0.3"), F(0))


def test_initial_states(c_sys, o_sys):
    assert list(c_sys.system.initial) == [sid(c_sys, "00", pt("0", "0"))]
    assert list(o_sys.system.initial) == [sid(o_sys, "00", pt("0", "0"))]
    assert c_sys.describe_state(int(c_sys.system.initial[0])) == {"mode": "00", "index": [0, 0], "point": ["0", "0"]}


def test_transition_counts(c_sys, o_sys):
    # o: no pair leaves the domain; per cell and input: 4 edges in 00, 2 in 01 and 10, 1 in 11
    assert o_sys.system.n_transitions == 25 * 2 * (4 + 2 + 2 + 1) == 450
    assert o_sys.blocked_pairs == 0
    # c: û = 0.064 leaves the domain for x̂1 ≥ 0.35 (6 columns × 41 rows) in every mode
    blocked_cells = 6 * 41
    assert c_sys.blocked_pairs == 4 * blocked_cells == 984
    assert c_sys.dead_pairs_drop == 2 * blocked_cells == 492      # modes 10 and 11 only deliver
    assert c_sys.system.n_transitions == 1681 * 2 * 9 - blocked_cells * 9 == 28044


# -------------------------------------------------------- hand-computed c-successors
def test_c_successors_from_origin_u_0_032(c_sys):
    # A·0 + B·0.032 = (0.1153792, 0.1249632) → rd_2 → (0.12, 0.12); the lost map gives 0
    assert successors(c_sys, "00", pt("0", "0"), U1) == {
        ("00", pt("0.12", "0.12")), ("01", pt("0.12", "0.12")),
        ("10", pt("0", "0")), ("11", pt("0", "0"))}
    assert successors(c_sys, "01", pt("0", "0"), U1) == {("00", pt("0.12", "0.12")), ("10", pt("0", "0"))}
    assert successors(c_sys, "10", pt("0", "0"), U1) == {("00", pt("0.12", "0.12")), ("01", pt("0.12", "0.12"))}
    assert successors(c_sys, "11", pt("0", "0"), U1) == {("00", pt("0.12", "0.12"))}


def test_c_successors_from_origin_u_0_064(c_sys):
    # B·0.064 = (0.2307584, 0.2499264) → (0.23, 0.25)
    assert successors(c_sys, "00", pt("0", "0"), U2) == {
        ("00", pt("0.23", "0.25")), ("01", pt("0.23", "0.25")),
        ("10", pt("0", "0")), ("11", pt("0", "0"))}


def test_c_successor_interior(c_sys):
    # (0.12, 0.12), û = 0.032: (0.06 + 0.1153792, 0.03 + 0.1249632) = (0.1753792, 0.1549632)
    # → (0.18, 0.15); lost: (0.06, 0.03)
    assert successors(c_sys, "00", pt("0.12", "0.12"), U1) == {
        ("00", pt("0.18", "0.15")), ("01", pt("0.18", "0.15")),
        ("10", pt("0.06", "0.03")), ("11", pt("0.06", "0.03"))}


# -------------------------------------------------------------------- exact ties
@pytest.mark.parametrize("ties, x1", [
    ("half-up", "0.01"), ("half-down", "0"), ("half-even", "0"), ("half-away", "0.01"),
    ("half-toward-zero", "0"),
])
def test_exact_tie_on_the_lost_edge(ties, x1):
    """Mode 00, lost edge, from x̂1 = 0.01: 0.5 · 0.01 = 0.005 exactly, halfway between
    0 and 0.01 (t = 1/2): the declared tie rule decides."""
    design = parse_design(with_c(ties=f'"{ties}"'))
    gs = build_abstraction(design, "c")
    assert gs.spec.ties == ties
    succ = successors(gs, "00", pt("0.01", "0"), U1)
    lost = {(m, p) for m, p in succ if m in ("10", "11")}      # the lost edges lead to 10 and 11
    assert lost == {("10", pt(x1, "0")), ("11", pt(x1, "0"))}
    # the delivered edges are no tie: (0.005 + 0.1153792, 0.1249632) → (0.12, 0.12)
    assert succ - lost == {("00", pt("0.12", "0.12")), ("01", pt("0.12", "0.12"))}


@pytest.mark.parametrize("ties, x2", [("half-up", "0.02"), ("half-down", "0.01"), ("half-even", "0.02")])
def test_exact_tie_on_the_second_axis(ties, x2):
    """0.25 · 0.06 = 0.015 = 1.5 lattice steps: half-up 0.02, half-down 0.01, half-even 0.02."""
    gs = build_abstraction(parse_design(with_c(ties=f'"{ties}"')), "c")
    assert ("10", pt("0", x2)) in successors(gs, "01", pt("0", "0.06"), U1)


def test_paper_design_declares_half_up_and_the_tie_goes_up(c_sys):
    assert c_sys.spec.ties == "half-up"
    assert ("10", pt("0.01", "0")) in successors(c_sys, "00", pt("0.01", "0"), U1)


# ------------------------------------------------------------------- domain exit
def test_domain_exit_is_blocked(c_sys):
    """x̂1 = 0.4, û = 0.064: 0.5 · 0.4 + 3.6056 · 0.064 = 0.4307584 → 0.43 > 0.4."""
    for mode in ("00", "01", "10", "11"):
        assert enabled(c_sys, mode, pt("0.4", "0")) == [U1]
        assert successors(c_sys, mode, pt("0.4", "0"), U2) == set()
    assert len(successors(c_sys, "00", pt("0.4", "0"), U1)) == 4   # 0.3153792 → 0.32 stays
    # the boundary: x̂1 = 0.34 gives 0.4007584 → 0.40 (in); 0.35 gives 0.4057584 → 0.41 (out)
    assert enabled(c_sys, "00", pt("0.34", "0.4")) == [U1, U2]
    assert ("00", pt("0.4", "0.35")) in successors(c_sys, "00", pt("0.34", "0.4"), U2)
    assert enabled(c_sys, "00", pt("0.35", "0.4")) == [U1]


def test_domain_exit_is_dropped_under_drop(c_drop):
    assert c_drop.spec.out_of_domain == "drop"
    x = pt("0.4", "0")
    # mode 00: the delivered successors (0.43, 0.25) leave, the lost ones (0.2, 0) stay
    assert enabled(c_drop, "00", x) == [U1, U2]
    assert successors(c_drop, "00", x, U2) == {("10", pt("0.2", "0")), ("11", pt("0.2", "0"))}
    # mode 01: delivered → 00 leaves, lost → 10 stays
    assert successors(c_drop, "01", x, U2) == {("10", pt("0.2", "0"))}
    # modes 10 and 11 only deliver: every successor leaves, û is disabled under drop too
    for mode in ("10", "11"):
        assert enabled(c_drop, mode, x) == [U1]
        assert successors(c_drop, mode, x, U2) == set()


def test_block_and_drop_counts(c_sys, c_drop):
    blocked_cells = 6 * 41
    assert (c_drop.blocked_pairs, c_drop.dead_pairs_drop) == (c_sys.blocked_pairs, c_sys.dead_pairs_drop)
    # drop keeps 2 successors per leaving pair in 00 and 1 in 01
    assert c_drop.system.n_transitions == c_sys.system.n_transitions + blocked_cells * (2 + 1)
    en_block = c_sys.system.enabled_matrix()
    en_drop = c_drop.system.enabled_matrix()
    assert int((~en_block).sum()) == c_sys.blocked_pairs
    assert int((~en_drop).sum()) == c_drop.dead_pairs_drop


# ----------------------------------------------------------- hand-computed o-successors
def test_o_successors(o_sys):
    # (0.1153792, 0.1249632) → rd_1 → (0.1, 0.1); (0.2307584, 0.2499264) → (0.2, 0.2)
    assert successors(o_sys, "00", pt("0", "0"), U1) == {
        ("00", pt("0.1", "0.1")), ("01", pt("0.1", "0.1")), ("10", pt("0", "0")), ("11", pt("0", "0"))}
    assert successors(o_sys, "00", pt("0", "0"), U2) == {
        ("00", pt("0.2", "0.2")), ("01", pt("0.2", "0.2")), ("10", pt("0", "0")), ("11", pt("0", "0"))}
    # corner: delivered (0.4307584, 0.3499264) → (0.4, 0.3) stays inside; lost (0.2, 0.1)
    assert successors(o_sys, "00", pt("0.4", "0.4"), U2) == {
        ("00", pt("0.4", "0.3")), ("01", pt("0.4", "0.3")), ("10", pt("0.2", "0.1")), ("11", pt("0.2", "0.1"))}
    # (0.3, 0.3), û = 0.032: (0.2653792, 0.1999632) → (0.3, 0.2)
    assert successors(o_sys, "11", pt("0.3", "0.3"), U1) == {("00", pt("0.3", "0.2"))}
    assert enabled(o_sys, "00", pt("0.4", "0.4")) == [U1, U2]


def test_o_exact_tie(o_sys):
    """Lost edge from (0.1, 0.2): (0.05, 0.05), both exact ties on the 0.1 lattice; half-up."""
    assert successors(o_sys, "01", pt("0.1", "0.2"), U2) == {("00", pt("0.3", "0.3")), ("10", pt("0.1", "0.1"))}


# ----------------------------------------------------- vectorised vs Fraction cross-check
def reference_successors(design, name):
    """r̂ computed cell by cell with Fractions: Lattice.round_point(AffineMap.apply(...))."""
    spec = design.abstractions[name]
    plant = design.plant
    lat = Lattice.of(spec)
    out = {}
    cells = list(itertools.product(*(range(lo, hi + 1) for lo, hi in zip(lat.k_lo, lat.k_hi))))
    for j, u in enumerate(spec.inputs):
        for k in cells:
            x = lat.point(k)
            per_map = {mp: lat.round_point(plant.maps[mp].apply(x, u)) for mp in plant.maps}
            for mode in plant.modes:
                succ = [(e.target, per_map[e.map]) for e in plant.edges_from(mode)]
                inside = [(m, kk) for m, kk in succ if lat.contains_k(kk)]
                if spec.out_of_domain == "block" and len(inside) < len(succ):
                    inside = []
                out[(mode, k, j)] = set(inside)
    return lat, out


def builder_successors(gs):
    out = {}
    for x in range(gs.system.n_states):
        mode, k = gs.state_of(x)
        for j in range(gs.system.n_inputs):
            out[(mode, k, j)] = {gs.state_of(int(s)) for s in gs.system.post(x, j)}
    return out


@pytest.mark.parametrize("name", ["c", "o"])
def test_builder_matches_fraction_arithmetic_on_every_cell(paper, name):
    gs = build_abstraction(paper, name)
    lat, ref = reference_successors(paper, name)
    assert lat == gs.lattice
    assert builder_successors(gs) == ref


def test_builder_matches_fraction_arithmetic_under_drop(c_drop):
    _, ref = reference_successors(parse_design(with_c(out_of_domain='"drop"')), "c")
    assert builder_successors(c_drop) == ref


def test_disturbance_is_not_part_of_the_abstraction():
    """Abstractions use the nominal map w = 0: adding E, W changes no transition."""
    with_w = PAPER_TEXT.replace("B = [[3.6056], [3.9051]]\n",
                                "B = [[3.6056], [3.9051]]\nE = [[1], [1]]\nW = { lo = [-0.01], hi = [0.01] }\n", 1)
    d = parse_design(with_w)
    assert d.plant.maps["delivered"].W.hi == (D("0.01"),)
    a, b = build_abstraction(d, "o"), build_abstraction(load_design(), "o")
    assert builder_successors(a) == builder_successors(b)


# Random 2-D affine plants with signed rational data, offsets, two modes, every tie rule
# and both semantics: the vectorised builder agrees with Fraction arithmetic.
_q = st.fractions(min_value=-2, max_value=2, max_denominator=12)


@st.composite
def random_designs(draw):
    def mat(rows, cols):
        return "[" + ", ".join("[" + ", ".join(f'"{draw(_q)}"' for _ in range(cols)) + "]"
                               for _ in range(rows)) + "]"
    eta = [draw(st.sampled_from(["1/8", "1/10", "1/6", "0.05", "1/4"])) for _ in range(2)]
    lo = [draw(st.integers(-3, 0)) for _ in range(2)]
    hi = [draw(st.integers(1, 3)) for _ in range(2)]
    ties = draw(st.sampled_from(TIE_RULES))
    ood = draw(st.sampled_from(["block", "drop"]))
    return f"""
format = 1
[plant]
dimension = 2
modes = ["a", "b"]
[plant.maps.f]
A = {mat(2, 2)}
B = {mat(2, 1)}
c = ["{draw(_q)}", "{draw(_q)}"]
[plant.maps.g]
A = {mat(2, 2)}
B = {mat(2, 1)}
[[plant.edges]]
from = "a"
to = ["a", "b"]
map = "f"
[[plant.edges]]
from = "b"
to = "a"
map = "g"
[plant.inputs]
values = ["{draw(_q)}", "{draw(_q)}"]
[plant.outputs]
kind = "quantized"
C = [[1, 0]]
[[plant.initial]]
mode = "a"
point = [0, 0]
[abstractions.c]
eta = ["{eta[0]}", "{eta[1]}"]
lo = {lo}
hi = {hi}
ties = "{ties}"
out_of_domain = "{ood}"
[abstractions.o]
eta = 0.5
lo = [-1, -1]
hi = [1, 1]
[relations.c]
abstraction = "c"
kappa = 0.1
beta = 0.5
[relations.o]
abstraction = "o"
kappa = 0.5
beta = 0.5
"""


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(random_designs())
def test_builder_matches_fraction_arithmetic_on_random_plants(text):
    try:
        design = parse_design(text)
    except loader.DesignError:                        # e.g. repeated random inputs
        return
    gs = build_abstraction(design, "c")
    _, ref = reference_successors(design, "c")
    assert builder_successors(gs) == ref
    blocked = sum(1 for (mode, k, j), s in ref.items() if not s)
    assert int((~gs.system.enabled_matrix()).sum()) == blocked


# --------------------------------------------- exactness beyond 64-bit integers (bugs)
_MINIMAL = """format = 1
[plant]
dimension = DIM
[plant.maps.f]
A = AMAT
B = BMAT
[plant.inputs]
values = [0, 0.1]
[plant.outputs]
kind = "quantized"
C = CMAT
[[plant.initial]]
point = ZERO
[abstractions.c]
eta = 0.05
lo = ZERO
hi = HI
[abstractions.o]
eta = 0.05
lo = ZERO
hi = HI
[relations.c]
abstraction = "c"
kappa = 0.05
beta = 0.5
[relations.o]
abstraction = "o"
kappa = 0.05
beta = 0.5
"""


def _minimal(dim, A, B, C, hi):
    return (_MINIMAL.replace("DIM", str(dim)).replace("AMAT", A).replace("BMAT", B)
            .replace("CMAT", C).replace("ZERO", "[" + ", ".join(["0"] * dim) + "]").replace("HI", hi))


def test_big_denominators_take_the_exact_object_path():
    design = parse_design(_minimal(1, '[["1/12157665459056928801"]]', "[[1]]", "[[1]]", "[1]"))  # 3⁴⁰
    gs = build_abstraction(design, "c")
    _, ref = reference_successors(design, "c")
    assert builder_successors(gs) == ref


def test_huge_coefficient_on_a_one_point_axis():
    design = parse_design(_minimal(2, "[[0.5, 100000000000000000000], [0, 0.5]]", "[[1], [0]]", "[[1, 0]]",
                                   "[1, 0]"))
    gs = build_abstraction(design, "c")
    _, ref = reference_successors(design, "c")
    assert builder_successors(gs) == ref
