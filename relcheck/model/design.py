"""The design: what a user describes, in the paper's notation.

A :class:`Design` holds a plant with outputs ``(S, Y, H)`` (Sec. 3), the grid
abstractions (the c-abstraction Ŝ and the o-abstraction Š of Sec. 6), the relations with
their claimed parameters (κ, β, λ) (Defs. 2 and 3), and the specification from which
Ŝ_C is synthesised.  Every number is a :class:`fractions.Fraction`.

The same objects are built by :mod:`relcheck.io.loader` from a TOML design file
(docs/design-format.md) or directly in Python::

    from fractions import Fraction as F
    from relcheck.model.design import AffineMap, Edge, Plant, InputSet, Output, InitialState
    plant = Plant(n=1, modes=("m",), maps={"f": AffineMap(A=((F(1, 2),),), B=((F(1),),))},
                  edges=(Edge("m", "m", "f"),), inputs=InputSet.finite([(F(1, 10),)]),
                  outputs={"m": Output.quantized(C=((F(1),),), step=F(1))},
                  initial=(InitialState("m", point=(F(0),)),))
"""
from __future__ import annotations

import re
from dataclasses import dataclass, field
from fractions import Fraction
from functools import cached_property
from typing import Mapping

from .numbers import parse_number

Vec = tuple[Fraction, ...]
Mat = tuple[Vec, ...]

TIE_RULES = ("half-up", "half-down", "half-even", "half-away", "half-toward-zero")
NORMS = ("inf", "1", "2")
DOMAIN_SEMANTICS = ("block", "drop")
SPEC_KINDS = ("safety", "reach", "reach-avoid", "reach-stay", "recurrence")

#: The grammar of every user-chosen identifier of a design (mode, map, abstraction and
#: relation names; docs/design-format.md, *Names*): a letter or digit, then up to 63
#: letters, digits or ``_ . + -``.  The paper's modes ``"00"``..``"11"`` are names.  No
#: white space, line break, control character, ``;``, ``:``, ``|``, quote, bracket,
#: backtick, ``< > &`` or ``/``: a name is safe as it is in an SMT-LIB comment, a query
#: id (``:`` separates its parts), Markdown, HTML, a CSV cell (it cannot start with
#: ``= + - @``), a terminal and a file name (it cannot be ``.`` or ``..``).
NAME_PATTERN = r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,63}"
_NAME = re.compile(NAME_PATTERN)


def is_name(s) -> bool:
    """Whether ``s`` follows the name grammar :data:`NAME_PATTERN`."""
    return isinstance(s, str) and _NAME.fullmatch(s) is not None


@dataclass(frozen=True)
class Box:
    """Axis-aligned box ``{x : lo ≤ x ≤ hi}``."""

    lo: Vec
    hi: Vec

    def contains(self, x) -> bool:
        """Whether ``lo ≤ x ≤ hi`` (exact)."""
        return all(l <= v <= h for l, v, h in zip(self.lo, x, self.hi))


@dataclass(frozen=True)
class MapRadius:
    """Entrywise radii of an enclosed map (docs/semantics.md §1.13): the true map's
    coefficients lie within these radii of the map's own (its centre), so its successor is
    ``A ξ + B u + c + E w + d`` for some ``d`` with

        |d_i| ≤ Σ_j rA_ij |ξ_j| + Σ_p rB_ip |u_p| + rc_i + Σ_q rE_iq |w_q|.
    """

    A: Mat
    B: Mat
    c: Vec
    E: Mat | None = None

    def bound(self, xi, u, w=None) -> Vec:
        """The exact bound on ``|d_i|`` at (ξ, u, w)."""
        out = []
        for i, row in enumerate(self.A):
            b = sum((r * abs(Fraction(x)) for r, x in zip(row, xi)), Fraction(0))
            b += sum((r * abs(Fraction(x)) for r, x in zip(self.B[i], u)), Fraction(0)) + self.c[i]
            if self.E is not None and w is not None:
                b += sum((r * abs(Fraction(x)) for r, x in zip(self.E[i], w)), Fraction(0))
            out.append(b)
        return tuple(out)

    def width(self) -> Fraction:
        """The widest radius of any coefficient."""
        rows = list(self.A) + list(self.B) + [self.c] + (list(self.E) if self.E is not None else [])
        return max((r for row in rows for r in row), default=Fraction(0))


@dataclass(frozen=True)
class AffineMap:
    """One mode edge's dynamics ``ξ' = A ξ + B u + c + E w`` with ``w ∈ W`` (a box).

    ``radius``: the map is an enclosure (a sampled continuous-time map, §1.13) and these
    coefficients are its centre; ``source`` keeps what it was computed from (for ``relcheck
    show`` and the report)."""

    A: Mat
    B: Mat
    c: Vec | None = None
    E: Mat | None = None
    W: Box | None = None
    radius: MapRadius | None = None
    source: object = field(default=None, compare=False, repr=False)

    def __post_init__(self):
        n = len(self.A)
        if self.c is None:
            object.__setattr__(self, "c", tuple(Fraction(0) for _ in range(n)))

    def apply(self, xi, u, w=None, d=None) -> Vec:
        """Exact successor of ``ξ`` under input ``u`` (and disturbance ``w``, enclosure
        term ``d``)."""
        out = []
        for i, row in enumerate(self.A):
            v = sum((a * x for a, x in zip(row, xi)), Fraction(0))
            v += sum((b * uu for b, uu in zip(self.B[i], u)), Fraction(0))
            v += self.c[i]
            if self.E is not None and w is not None:
                v += sum((e * ww for e, ww in zip(self.E[i], w)), Fraction(0))
            if d is not None:
                v += d[i]
            out.append(v)
        return tuple(out)

    def clamp(self, xi, u, w=None, d=None):
        """``d`` with each entry clamped to its exact bound at (ξ, u, w) (``d`` itself
        without a radius): the nearest enclosure term this map can produce to a model of a
        relaxed query (docs/semantics.md §1.13)."""
        if d is None or self.radius is None:
            return d
        return tuple(max(-b, min(b, Fraction(x))) for x, b in zip(d, self.radius.bound(xi, u, w)))

    def admits(self, xi, u, w=None, d=None) -> bool:
        """Whether ``w`` is a disturbance and ``d`` an enclosure term this map can produce
        at (ξ, u): ``w ∈ W`` (none without E) and ``|d_i|`` within the radius bound (``d``
        zero or absent without a radius)."""
        if self.E is not None:
            if w is None or len(w) != len(self.W.lo) or not self.W.contains(w):
                return False
        elif w:
            return False
        if d is None or not any(d):
            return True
        return self.radius is not None and all(abs(x) <= b for x, b in zip(d, self.radius.bound(xi, u, w)))


@dataclass(frozen=True)
class Edge:
    """A channel/mode transition ``source → target`` labelled by the map ``map``; with
    ``when``, only under those plant input values (a switched plant: the input selects
    the dynamics, docs/design-format.md)."""

    source: str
    target: str
    map: str
    when: tuple[Vec, ...] | None = None

    def enabled(self, u) -> bool:
        """Whether the edge exists under the plant input ``u`` (always, without ``when``)."""
        return self.when is None or tuple(u) in self.when


@dataclass(frozen=True)
class InputSet:
    """The input set U: a finite list of vectors (the paper) or a box."""

    kind: str  # "finite" | "box"
    values: tuple[Vec, ...] = ()
    box: Box | None = None

    @staticmethod
    def finite(values) -> "InputSet":
        """A finite input set of the given vectors (exact)."""
        return InputSet("finite", tuple(tuple(parse_number(x) for x in v) for v in values))

    @property
    def dim(self) -> int:
        """The input dimension m."""
        return len(self.values[0]) if self.kind == "finite" else len(self.box.lo)


@dataclass(frozen=True)
class Output:
    """The output map H on one mode: ``y = q(C ξ)`` quantized to multiples of ``step``
    with a tie rule, or a constant ``value`` (the paper's ξ4 = 1 case)."""

    kind: str  # "quantized" | "constant"
    C: Mat | None = None
    step: Fraction | None = None
    ties: str = "half-up"
    value: Vec | None = None

    @staticmethod
    def quantized(C, step=Fraction(1), ties="half-up") -> "Output":
        """H = step · rd(C ξ / step) with the tie rule ``ties`` (the paper's rd_Z for step 1)."""
        return Output("quantized", C=tuple(tuple(parse_number(x) for x in r) for r in C), step=parse_number(step), ties=ties)

    @staticmethod
    def constant(value) -> "Output":
        """H ≡ ``value`` (the paper's y = 0 when the sensor packet is lost)."""
        return Output("constant", value=tuple(parse_number(v) for v in value))


@dataclass(frozen=True)
class InitialState:
    """An initial state: a mode and a point or a box of continuous states."""

    mode: str
    point: Vec | None = None
    box: Box | None = None


@dataclass(frozen=True)
class Plant:
    """The plant with outputs ``(S, Y, H)``: ``X = ℝⁿ × modes``, ``X0`` given by
    ``initial``, ``U`` by ``inputs``, ``r`` by the mode ``edges`` (each an affine map),
    ``H`` by ``outputs`` (per mode)."""

    n: int
    modes: tuple[str, ...]
    maps: Mapping[str, AffineMap]
    edges: tuple[Edge, ...]
    inputs: InputSet
    outputs: Mapping[str, Output]
    initial: tuple[InitialState, ...]
    domain: Box | None = None

    @property
    def m(self) -> int:
        """The input dimension m."""
        return self.inputs.dim

    def edges_from(self, mode: str, u=None) -> tuple[Edge, ...]:
        """The edges leaving ``mode`` that the input ``u`` enables, in design order (a
        precomputed index); every edge when ``u`` is None (listings only, never a successor)."""
        out = self._edges_by_source.get(mode, ())
        if u is None or not self.switched:
            return out
        u = tuple(u)
        return tuple(e for e in out if e.when is None or u in e.when)

    @cached_property
    def switched(self) -> bool:
        """Whether some edge is guarded by input values."""
        return any(e.when is not None for e in self.edges)
    def has_mode(self, mode) -> bool:
        """Whether ``mode`` is one of ``modes`` (O(1))."""
        return isinstance(mode, str) and mode in self._mode_positions

    def mode_index(self, mode: str) -> int:
        """Position of ``mode`` in ``modes`` (O(1); ``ValueError`` when unknown, like
        ``modes.index``)."""
        try:
            return self._mode_positions[mode]
        except KeyError:
            raise ValueError(f"{mode!r} is not a mode") from None

    @cached_property
    def _edges_by_source(self) -> dict[str, tuple[Edge, ...]]:
        out: dict[str, list[Edge]] = {}
        for e in self.edges:
            out.setdefault(e.source, []).append(e)
        return {k: tuple(v) for k, v in out.items()}

    @cached_property
    def _mode_positions(self) -> dict[str, int]:
        return {m: i for i, m in enumerate(self.modes)}


@dataclass(frozen=True)
class GridAbstraction:
    """A grid abstraction on the lattice ``[A]_η = {x ∈ A : x = 2kη}`` (Sec. 6).

    ``eta`` is η per axis (lattice spacing 2η), the domain is the box ``[lo, hi]``,
    successors are rounded to the nearest lattice point with ``ties``, and a successor
    outside the domain either disables the input (``block``) or is removed (``drop``).
    ``inputs`` is the finite abstract input set; ``initial`` the abstract initial
    states as (mode, lattice point)."""

    name: str
    eta: Vec
    domain: Box
    ties: str = "half-up"
    out_of_domain: str = "block"
    inputs: tuple[Vec, ...] = ()
    initial: tuple[tuple[str, Vec], ...] = ()


@dataclass(frozen=True)
class DMap:
    """A map d: U1 × U2 → ℝ≥0, ``d(a, b) = scale · ‖a − b‖_norm + offset``."""

    scale: Fraction = Fraction(0)
    offset: Fraction = Fraction(0)
    norm: str = "inf"

    def __call__(self, a, b) -> Fraction:
        if self.scale == 0:
            return self.offset
        diff = [Fraction(x) - Fraction(y) for x, y in zip(a, b)]
        if self.norm == "inf":
            v = max((abs(t) for t in diff), default=Fraction(0))
        elif self.norm == "1":
            v = sum((abs(t) for t in diff), Fraction(0))
        else:
            raise ValueError("exact d maps support the inf and 1 norms")
        return self.scale * v + self.offset


@dataclass(frozen=True)
class InputMatching:
    """How inputs are matched in a relation: ``identity`` (u1 = u2), ``nearest``
    (u2 is the lattice-nearest abstract input of u1, for acSR), or explicit ``pairs``
    (optionally per mode)."""

    kind: str = "identity"  # identity | nearest | pairs
    pairs: tuple[tuple[Vec, Vec], ...] = ()
    by_mode: Mapping[str, tuple[tuple[Vec, Vec], ...]] = field(default_factory=dict)


@dataclass(frozen=True)
class Relation:
    """A parametric grid relation R(ε) with its claim (Defs. 2, 3; eqs. R(epsilon)_ex and
    checkR(epsilon)_ex): states related iff the modes are equal and
    ``‖W (ξ − x̂)‖ ≤ scale·ε + offset``; inputs related by ``matching``.

    ``kind`` is ``acASR`` (from the abstraction to the plant: the c-relation R) or
    ``acSR`` (from the plant to the abstraction: the o-relation Ř)."""

    name: str
    abstraction: str
    kind: str  # "acASR" | "acSR"
    kappa: Fraction
    beta: Fraction
    lam: Fraction = Fraction(0)
    norm: str = "inf"
    weights: Vec | None = None
    directions: Mat | None = None      # a polyhedral ∞-norm max_i |t_i · v| (rows t_i)
    scale: Fraction = Fraction(1)
    offset: Fraction = Fraction(0)
    matching: InputMatching = field(default_factory=InputMatching)
    d: DMap = field(default_factory=DMap)


@dataclass(frozen=True)
class LinearConstraint:
    """``lo ≤ a · ξ ≤ hi`` (either bound optional)."""

    a: Vec
    lo: Fraction | None = None
    hi: Fraction | None = None

    def holds(self, x) -> bool:
        """Whether ``lo ≤ a · x ≤ hi`` (exact)."""
        v = sum((c * t for c, t in zip(self.a, x)), Fraction(0))
        return (self.lo is None or v >= self.lo) and (self.hi is None or v <= self.hi)


@dataclass(frozen=True)
class Region:
    """A set of states: the conjunction of linear constraints, optionally restricted
    to some modes.  An abstract state belongs to it when its lattice point does."""

    constraints: tuple[LinearConstraint, ...] = ()
    modes: tuple[str, ...] | None = None

    def contains(self, mode: str, x) -> bool:
        """Whether the state (``mode``, ``x``) is in the region."""
        if self.modes is not None and mode not in self.modes:
            return False
        return all(c.holds(x) for c in self.constraints)


@dataclass(frozen=True)
class Specification:
    """The specification on the c-abstraction from which Ŝ_C is synthesised.

    kinds: ``safety`` (□ safe), ``reach`` (◇ target), ``reach-avoid`` (safe U target),
    ``reach-stay`` (□ safe ∧ ◇□ target), ``recurrence`` (□ safe ∧ □◇ target)."""

    kind: str
    safe: Region | None = None
    target: Region | None = None
    note: str = ""
    guarantee: str = "lattice"      # lattice | plant: where the regions must hold (docs/specifications.md)


@dataclass(frozen=True)
class ControllerSpec:
    """The composition data of Sec. 4: d̄ (eq. assum_map), R̂_C (identity unless an
    explicit Ŝ_C is given) and the synthesis specification."""

    dbar: DMap = field(default_factory=DMap)
    specification: Specification | None = None
    automaton: str | None = None  # path of an explicit Ŝ_C (controller JSON)
    observer_cap: int = 100000


@dataclass(frozen=True)
class Design:
    """A complete design: plant, abstractions, relations and controller data."""

    title: str
    plant: Plant
    abstractions: Mapping[str, GridAbstraction]
    relations: Mapping[str, Relation]
    controller: ControllerSpec = field(default_factory=ControllerSpec)
    reference: str = ""
    source: str = ""

    @property
    def c_relation(self) -> Relation:
        """The c-relation R(ε), claimed a (κ, β, λ)-acASR from Ŝ to S (Def. 3)."""
        return self.relations["c"]

    @property
    def o_relation(self) -> Relation:
        """The o-relation Ř(ε), claimed a (κ', β', λ')-acSR from S to Š (Def. 2)."""
        return self.relations["o"]

    @property
    def c_abstraction(self) -> GridAbstraction:
        """The c-abstraction Ŝ (the grid of the c-relation)."""
        return self.abstractions[self.relations["c"].abstraction]

    @property
    def o_abstraction(self) -> GridAbstraction:
        """The o-abstraction Š (the grid of the o-relation)."""
        return self.abstractions[self.relations["o"].abstraction]
