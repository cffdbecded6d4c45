"""Loading and validating design files (docs/design-format.md).

Design files are untrusted data: TOML is parsed with floats kept exact
(:func:`relcheck.model.numbers.toml_float`) and every value goes through the explicit
validators below; nothing is evaluated.  Each error names the key path, the value,
what was expected and a hint (:class:`relcheck.model.errors.DesignError`).
"""
from __future__ import annotations

import math
import tomllib
from fractions import Fraction
from importlib import resources
from pathlib import Path

from ..model.design import (DOMAIN_SEMANTICS, NORMS, SPEC_KINDS, TIE_RULES, Box, ControllerSpec, Design, DMap,
                            GridAbstraction, InputMatching, LinearConstraint, Plant, Region, Relation,
                            Specification)
from ..model.errors import DesignError, DesignFileError  # noqa: F401  (DesignError: re-exported, loader.DesignError)
from ..model.numbers import fmt
from .inputfile import read_capped
from .plant_table import _plant
from .toml_values import (MAX_DEPTH, MAX_LIST, _Table, _box, _depth, _derr, _matrix, _name, _parse_float,
                          _vec_or_scalar, _vector, count_text)

EMBEDDED = {"mizoguchi-ushio-2016": "mizoguchi-ushio-2016.toml",
            "quantized-inputs": "quantized-inputs.toml",
            "dcdc-boost": "dcdc-boost.toml",
            "dcdc-boost-networked": "dcdc-boost-networked.toml"}
DEFAULT_DESIGN = "mizoguchi-ushio-2016"
FORMAT_VERSION = 1
MAX_INDEX = 2 ** 62          # |k| of a lattice point 2ηk, and cells × modes (int64 headroom)
MAX_FILE_BYTES = 64 * 2 ** 20
MAX_DIRECTIONS = 64
MAX_VERTEX_SUBSETS = 20000    # C(k, n)·2ⁿ candidate vertices of a polyhedral unit ball




# ----------------------------------------------------------------------- abstractions
def _lattice_values(lo, hi, eta):
    """Lattice points 2ηk in [lo, hi] for one axis."""
    import math
    k0 = math.ceil(lo / (2 * eta))
    k1 = math.floor(hi / (2 * eta))
    return k0, k1


def _abstraction(name: str, t: _Table, plant: Plant) -> GridAbstraction:
    n = plant.n
    eta_v = t.get("eta", required=True)
    eta = _vector(eta_v if isinstance(eta_v, list) else [eta_v] * n, t.sub("eta"), t.source, n)
    for i, e in enumerate(eta):
        if e <= 0:
            raise t.err("eta", f"η must be positive on every axis (axis {i})", value=e,
                        hint="the lattice spacing is 2η > 0")
    lo = _vector(t.get("lo", required=True), t.sub("lo"), t.source, n)
    hi = _vector(t.get("hi", required=True), t.sub("hi"), t.source, n)
    cells = 1
    for i in range(n):
        if lo[i] > hi[i]:
            raise t.err("hi", f"hi[{i}] < lo[{i}]", value=[lo[i], hi[i]], expected="lo ≤ hi")
        k0, k1 = _lattice_values(lo[i], hi[i], eta[i])
        if max(abs(k0), abs(k1)) > MAX_INDEX:
            raise t.err("eta", f"the lattice index k of the points 2ηk reaches {count_text(max(abs(k0), abs(k1)))} "
                        f"on axis {i}", value=[eta[i], lo[i], hi[i]], expected="|k| ≤ 2^62 (about 4.6·10^18)",
                        hint="coarsen η or move [lo, hi] nearer to 0")
        cells *= max(k1 - k0 + 1, 0)
        if k0 > k1:
            raise t.err("hi", f"the domain holds no lattice point on axis {i}",
                        value=[lo[i], hi[i]], hint="widen [lo, hi] or refine η")
    if cells * len(plant.modes) > MAX_INDEX:
        # a sanity cap only (state ids stay int64); the memory a command needs is
        # estimated before it starts (relcheck.systems.abstraction.table_bytes)
        raise t.err("eta", f"the lattice has {count_text(cells)} cells per mode × {len(plant.modes)} modes",
                    value=list(eta), expected="at most 2^62 states (about 4.6·10^18)",
                    hint="coarsen η or shrink [lo, hi]")
    ties = t.string("ties", default="half-up", choices=TIE_RULES)
    ood = t.string("out_of_domain", default="block", choices=DOMAIN_SEMANTICS)
    inputs = _abstract_inputs(t, plant)
    if plant.switched:
        for mode in plant.modes:
            for u in inputs:
                if not plant.edges_from(mode, u):
                    raise t.err("inputs", f"the abstract input [{', '.join(map(fmt, u))}] has no dynamics in mode {mode!r}",
                                value=list(u), hint="a switched plant's edges name the input values they run under "
                                                    "(`when`): use abstract inputs that some edge of every mode names")
    initial = _abstract_initial(t, plant, eta, ties)
    box = Box(lo, hi)
    for mode, p in initial:
        if not box.contains(p):
            raise t.err("initial", "an initial state lies outside the abstraction's domain",
                        value=list(p), expected=f"inside [{', '.join(map(fmt, lo))}] × [{', '.join(map(fmt, hi))}]")
    t.finish()
    return GridAbstraction(name=name, eta=eta, domain=box, ties=ties, out_of_domain=ood,
                           inputs=tuple(inputs), initial=tuple(initial))


def _abstract_inputs(t: _Table, plant: Plant) -> tuple:
    """``abstractions.NAME.inputs``: "plant" (the finite plant input set), explicit
    ``values``, or a ``grid`` over a box input set."""
    inp = t.get("inputs", "plant")
    if inp == "plant":
        if plant.inputs.kind != "finite":
            raise t.err("inputs", "the plant's input set is a box; a finite abstract input set is needed",
                        value=inp, hint='use inputs = { grid = [step...] } to quantize the box')
        inputs = plant.inputs.values
    elif isinstance(inp, dict):
        it = _Table(inp, t.sub("inputs"), t.source)
        if it.has("values"):
            vals = it.get("values")
            if not isinstance(vals, list) or not vals:
                raise it.err("values", "the abstract input set is empty", value=vals)
            inputs = tuple(_vec_or_scalar(v, f"{it.sub('values')}[{i}]", t.source, plant.m)
                           for i, v in enumerate(vals))
            if len(set(inputs)) != len(inputs):
                raise it.err("values", "abstract inputs repeat", value=vals)
        else:
            if plant.inputs.kind != "box":
                raise it.err("grid", "a grid of inputs needs a box input set in plant.inputs")
            g = it.get("grid", required=True)
            g = _vector(g if isinstance(g, list) else [g], it.sub("grid"), t.source, plant.m)
            if any(x <= 0 for x in g):
                raise it.err("grid", "grid steps must be positive", value=list(g))
            count = 1
            for lo_u, hi_u, s_u in zip(plant.inputs.box.lo, plant.inputs.box.hi, g):
                count *= max(math.floor(hi_u / s_u) - math.ceil(lo_u / s_u) + 1, 0)
            if count > MAX_LIST:
                raise it.err("grid", f"the input grid has {count} points", value=list(g),
                             expected=f"at most {MAX_LIST}", hint="use a coarser grid step")
            inputs = _grid_points(plant.inputs.box, g)
            if not inputs:
                raise it.err("grid", "the grid has no point in the input box")
        it.finish()
    else:
        raise t.err("inputs", 'must be "plant" or a table', value=inp)
    return tuple(inputs)


def _abstract_initial(t: _Table, plant: Plant, eta, ties) -> list:
    """``abstractions.NAME.initial``: explicit lattice points, or the plant's initial points
    rounded to the lattice."""
    n = plant.n
    init_v = t.get("initial")
    initial = []
    if init_v is None:
        for s in plant.initial:
            if s.point is None:
                raise t.err("initial", "missing: a plant initial box needs explicit abstract initial states")
            initial.append((s.mode, tuple(_round_to_lattice(x, e, ties) for x, e in zip(s.point, eta))))
    else:
        if not isinstance(init_v, list) or not init_v:
            raise t.err("initial", "must be a non-empty list of {mode, point}", value=init_v)
        for i, iv in enumerate(init_v):
            it = _Table(iv, f"{t.sub('initial')}[{i}]", t.source)
            mode = it.string("mode", required=True)
            if not plant.has_mode(mode):
                raise it.err("mode", "names an unknown mode", value=mode)
            p = _vector(it.get("point", required=True), it.sub("point"), t.source, n)
            it.finish()
            for j, (x, e) in enumerate(zip(p, eta)):
                if (x / (2 * e)).denominator != 1:
                    raise it.err("point", f"coordinate {j} is not a lattice point 2ηk", value=x)
            initial.append((mode, p))
    return initial


def _grid_points(box: Box, step):
    import itertools
    import math
    axes = []
    for lo, hi, s in zip(box.lo, box.hi, step):
        k0, k1 = math.ceil(lo / s), math.floor(hi / s)
        axes.append([s * k for k in range(k0, k1 + 1)])
    return tuple(tuple(p) for p in itertools.product(*axes))


def _round_to_lattice(x: Fraction, eta: Fraction, ties: str) -> Fraction:
    from ..model.lattice import round_ratio
    return 2 * eta * round_ratio(Fraction(x) / (2 * eta), ties)


# -------------------------------------------------------------------------- relations
def _dmap(v, path, source) -> DMap:
    if v is None:
        return DMap()
    t = _Table(v, path, source)
    scale = t.number("scale", default=0)
    offset = t.number("offset", default=0)
    norm = t.string("norm", default="inf", choices=("inf", "1"))
    t.finish()
    if scale < 0 or offset < 0:
        raise t.err(None, "d maps into ℝ≥0: scale and offset must be ≥ 0", value=[scale, offset])
    return DMap(scale, offset, norm)


def _relation(name: str, t: _Table, design_abs: dict, plant: Plant) -> Relation:
    absname = t.string("abstraction", required=True)
    if absname not in design_abs:
        raise t.err("abstraction", "names an unknown abstraction", value=absname,
                    expected="one of " + ", ".join(sorted(design_abs)))
    default_kind = {"c": "acASR", "o": "acSR"}.get(name)
    kind = t.string("kind", default=default_kind, required=default_kind is None, choices=("acASR", "acSR"))
    kappa = t.number("kappa", required=True)
    beta = t.number("beta", required=True)
    lam = t.number("lambda", default=0)
    if kappa < 0:
        raise t.err("kappa", "κ must be ≥ 0", value=kappa, hint="κ ∈ ℝ≥0 (Def. 2)")
    if not 0 <= beta < 1:
        raise t.err("beta", "β must lie in [0, 1)", value=beta, hint="β ∈ [0, 1[ (Def. 2)")
    if lam < 0:
        raise t.err("lambda", "λ must be ≥ 0", value=lam)
    norm = t.string("norm", default="inf", choices=NORMS)
    w = t.get("weights")
    weights = None
    if w is not None:
        weights = _vector(w, t.sub("weights"), t.source, plant.n)
        if any(x <= 0 for x in weights):
            raise t.err("weights", "weights must be positive", value=list(weights))
    directions = _directions(t, norm, weights, plant.n) if t.has("directions") else None
    scale = t.number("scale", default=1)
    offset = t.number("offset", default=0)
    if offset < 0:
        raise t.err("offset", "the radius offset must be ≥ 0", value=offset)
    inp = t.get("inputs", "identity")
    if inp == "nearest" and kind == "acASR" and plant.inputs.kind == "box":
        # the acASR matches each abstract input with plant inputs: with a box U there is
        # no finite set to pick the nearest from (relcheck.systems.relations.candidates)
        raise t.err("inputs", "the nearest matching needs a finite set to choose from, but this acASR relates "
                    "abstract inputs to the plant's box input set", value=inp,
                    expected='"identity" or a table with pairs',
                    hint='use inputs = "identity" (or pairs) here; "nearest" belongs on the acSR (plant → abstraction)')
    if inp in ("identity", "nearest"):
        matching = InputMatching(inp)
    elif isinstance(inp, dict):
        it = _Table(inp, t.sub("inputs"), t.source)
        pairs = _pairs(it.get("pairs"), it.sub("pairs"), t.source, plant.m) if it.has("pairs") else ()
        by_mode = {}
        bm = it.table("by_mode")
        if bm is not None:
            for mode in bm.data:
                if not plant.has_mode(mode):
                    raise bm.err(mode, "names an unknown mode", value=mode)
                by_mode[mode] = _pairs(bm.get(mode), bm.sub(mode), t.source, plant.m)
            bm.finish()
        it.finish()
        if not pairs and not by_mode:
            raise it.err(None, "an input matching needs pairs or by_mode")
        matching = InputMatching("pairs", pairs, by_mode)
    else:
        raise t.err("inputs", "unknown input matching", value=inp,
                    expected='"identity", "nearest" or a table with pairs')
    d = _dmap(t.get("d"), t.sub("d"), t.source)
    t.finish()
    return Relation(name=name, abstraction=absname, kind=kind, kappa=kappa, beta=beta, lam=lam,
                    norm=norm, weights=weights, directions=directions, scale=scale, offset=offset,
                    matching=matching, d=d)


def _directions(t: _Table, norm: str, weights, n: int):
    """``directions``: the rows t_i of a polyhedral ∞-norm ‖v‖ = max_i |t_i · v|
    (docs/design-format.md, relations)."""
    from ..model.linalg import full_column_rank
    if norm != "inf":
        raise t.err("directions", "directions define a polyhedral ∞-norm", value=norm, hint='use norm = "inf"')
    if weights is not None:
        raise t.err("directions", "give weights or directions, not both",
                    hint="a weighted norm is the directions diag(weights)")
    rows = _matrix(t.get("directions"), t.sub("directions"), t.source, cols=n)
    if len(rows) > MAX_DIRECTIONS:
        raise t.err("directions", f"{len(rows)} directions", expected=f"at most {MAX_DIRECTIONS}")
    subsets = math.comb(len(rows), n) * 2 ** n
    if subsets > MAX_VERTEX_SUBSETS:
        raise t.err("directions", f"{len(rows)} directions in ℝ^{n}: the unit ball's vertices need "
                    f"C({len(rows)}, {n})·2^{n} = {subsets} candidate solves", expected=f"at most {MAX_VERTEX_SUBSETS}",
                    hint="use fewer directions (a polyhedral norm pays off in low dimension)")
    if not full_column_rank(rows):
        raise t.err("directions", f"the directions do not span ℝ^{n}, so max_i |t_i · v| is not a norm",
                    hint="add directions until they span every axis")
    return rows


def _pairs(v, path, source, m):
    if not isinstance(v, list) or not v:
        raise _derr(path, "must be a non-empty list of [first, second] input pairs", value=v, source=source)
    out = []
    for i, pr in enumerate(v):
        if not isinstance(pr, list) or len(pr) != 2:
            raise _derr(f"{path}[{i}]", "must be a pair [first, second]", value=pr, source=source)
        a, b = (_vec_or_scalar(x, f"{path}[{i}][{j}]", source, m) for j, x in enumerate(pr))
        out.append((a, b))
    return tuple(out)


# --------------------------------------------------------------------------- controller
def _region(v, path, source, plant: Plant) -> Region:
    t = _Table(v, path, source)
    cons = []
    cv = t.get("constraints", [])
    if not isinstance(cv, list):
        raise t.err("constraints", "must be a list of {a, lo, hi}", value=cv)
    for i, c in enumerate(cv):
        ct = _Table(c, f"{t.sub('constraints')}[{i}]", source)
        a = _vector(ct.get("a", required=True), ct.sub("a"), source, plant.n)
        lo, hi = ct.number("lo"), ct.number("hi")
        if lo is None and hi is None:
            raise ct.err(None, "a constraint needs lo or hi")
        ct.finish()
        cons.append(LinearConstraint(a, lo, hi))
    if t.has("box"):
        b = _box(t.table("box"), plant.n)
        for i in range(plant.n):
            cons.append(LinearConstraint(tuple(Fraction(int(j == i)) for j in range(plant.n)), b.lo[i], b.hi[i]))
    modes = t.get("modes")
    if modes is not None:
        if not isinstance(modes, list) or not all(isinstance(x, str) and plant.has_mode(x) for x in modes):
            raise t.err("modes", "must list known mode names", value=modes)
        modes = tuple(modes)
    t.finish()
    return Region(tuple(cons), modes)


def _controller(t: _Table | None, plant: Plant) -> ControllerSpec:
    if t is None:
        return ControllerSpec()
    dbar = _dmap(t.get("dbar"), t.sub("dbar"), t.source)
    spec = None
    st = t.table("specification")
    if st is not None:
        kind = st.string("kind", required=True, choices=SPEC_KINDS)
        safe = _region(st.get("safe"), st.sub("safe"), t.source, plant) if st.has("safe") else None
        target = _region(st.get("target"), st.sub("target"), t.source, plant) if st.has("target") else None
        note = st.string("note", default="")
        guarantee = st.string("guarantee", default="lattice", choices=("lattice", "plant"))
        st.finish()
        if kind != "safety" and target is None:
            raise st.err("target", f"a {kind} specification needs a target region")
        if kind == "safety" and safe is None:
            raise st.err("safe", "a safety specification needs a safe region")
        spec = Specification(kind, safe, target, note, guarantee)
    automaton = t.string("automaton")
    cap = t.get("observer_cap", 100000)
    if not isinstance(cap, int) or isinstance(cap, bool) or cap < 1:
        raise t.err("observer_cap", "must be a positive integer", value=cap)
    t.finish()
    return ControllerSpec(dbar=dbar, specification=spec, automaton=automaton, observer_cap=cap)


# ------------------------------------------------------------------------------ entry
def parse_design(text: str, source: str = "<string>") -> Design:
    """Parse and validate a design from TOML text."""
    try:
        data = tomllib.loads(text, parse_float=_parse_float)
    except tomllib.TOMLDecodeError as e:
        raise DesignFileError("", f"malformed TOML: {e}", source=source,
                              hint="fix the syntax at the line and column given") from None
    except ValueError as e:
        why = str(e)
        if "Exceeds the limit" in why:          # tomllib's int(): never show Python's hint
            why = "an integer literal of more than 4300 digits (numbers have at most 200)"
        raise DesignFileError("", f"malformed TOML number: {why}", source=source) from None
    except RecursionError:
        raise DesignFileError("", "malformed TOML: arrays or tables nested too deeply", source=source) from None
    if _depth(data) > MAX_DEPTH:
        raise DesignFileError("", f"arrays or tables nested more than {MAX_DEPTH} levels deep", source=source)
    top = _Table(data, "", source)
    version = top.get("format", FORMAT_VERSION)
    if type(version) is not int or version != FORMAT_VERSION:
        raise top.err("format", "unsupported format version", value=version, expected=f"the integer {FORMAT_VERSION}")
    title = top.string("title", default="untitled design")
    reference = top.string("reference", default="")
    plant = _plant(top.table("plant", required=True))
    abs_t = top.table("abstractions", required=True)
    abstractions = {_name(name, abs_t.path, "abstraction", abs_t.source): _abstraction(name, abs_t.table(name), plant)
                    for name in abs_t.data}
    abs_t.finish()
    if not abstractions:
        raise abs_t.err(None, "at least one abstraction is needed")
    rel_t = top.table("relations", required=True)
    relations = {}
    for name in rel_t.data:
        _name(name, rel_t.path, "relation", rel_t.source)
        relations[name] = _relation(name, rel_t.table(name), abstractions, plant)
    rel_t.finish()
    for role, kind in (("c", "acASR"), ("o", "acSR")):
        if role not in relations:
            if role == "o":          # a state-feedback design: certify stops at Thm. 1 (docs/design-format.md)
                continue
            raise rel_t.err(role, "missing required relation",
                            hint=f"relations.{role} is the {'c' if role == 'c' else 'o'}-relation ({kind})")
        if relations[role].kind != kind:
            raise rel_t.err(f"{role}.kind", f"relations.{role} must be an {kind}", value=relations[role].kind)
    controller = _controller(top.table("controller"), plant)
    top.finish()
    return Design(title=title, plant=plant, abstractions=abstractions, relations=relations,
                  controller=controller, reference=reference, source=source)


def _embedded_text(name: str) -> str:
    """Text of an embedded design.  Read next to this module first (works for editable
    and regular installs, even while ``relcheck`` is a namespace package, where
    ``importlib.resources.files`` fails on editable path hooks); fall back to
    :mod:`importlib.resources` for zipped installs."""
    fname = EMBEDDED[name]
    here = Path(__file__).resolve().parent.parent / "designs" / fname
    try:
        if here.is_file():
            return here.read_text("utf-8")
        return resources.files("relcheck").joinpath("designs").joinpath(fname).read_text("utf-8")
    except (OSError, ValueError, TypeError) as e:
        raise DesignFileError("", f"embedded design {name!r} is not available ({fname})", source=name,
                              hint="reinstall relcheck; embedded designs ship in relcheck/designs/") from e


def load_design(spec: str | Path | None = None) -> Design:
    """Load a design by embedded name (``mizoguchi-ushio-2016``) or file path.

    ``None`` gives the embedded paper design."""
    if spec is None:
        spec = DEFAULT_DESIGN
    name = str(spec)
    if name in EMBEDDED:
        return parse_design(_embedded_text(name), source=name)
    raw = read_capped(name, MAX_FILE_BYTES, "design file",
                      missing_hint="give a path to a .toml design or an embedded name: " + ", ".join(EMBEDDED))
    if b"\x00" in raw:
        raise DesignFileError("", "not a text file (it contains NUL bytes)", source=name,
                              hint="a design file is UTF-8 TOML text")
    try:
        text = raw.decode("utf-8-sig")  # a leading BOM is tolerated
    except UnicodeDecodeError as e:
        line = raw.count(b"\n", 0, e.start) + 1
        col = e.start - (raw.rfind(b"\n", 0, e.start) + 1) + 1
        raise DesignFileError("", f"not UTF-8 text (byte {e.start}, line {line}, column {col})", source=name,
                              hint="a design file is UTF-8 TOML text") from None
    return parse_design(text, source=name)
