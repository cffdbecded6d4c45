"""The plant table of a design file (docs/design-format.md, "The plant"): the state
dimension, the modes, the input set U, the maps (discrete-time or sampled ODEs with a
validated enclosure, docs/semantics.md §1.13), the edges with their input guards (a
switched plant), the quantized outputs, the initial states and the domain.

Part of the loader (:mod:`relcheck.io.loader`); the same rules: every value goes through an
explicit validator and each error names the key path, the value and a fix.
"""
from __future__ import annotations

from ..model.design import TIE_RULES, AffineMap, Box, Edge, InitialState, InputSet, MapRadius, Output, Plant
from ..model.numbers import fmt
from .toml_values import (MAX_LIST, _Table, _box, _matrix, _name, _num, _one_of, _point_or_box,
                          _vec_or_scalar, _vector)

MAX_DIM = 16
MAX_MODES = 100000


# ----------------------------------------------------------------------------- plant
def _plant(t: _Table) -> Plant:
    n = t.get("dimension", required=True)
    if not isinstance(n, int) or isinstance(n, bool) or not 1 <= n <= MAX_DIM:
        raise t.err("dimension", f"must be an integer between 1 and {MAX_DIM} (a TOML integer such as 2, not 2.0)"
                    if not isinstance(n, int) or isinstance(n, bool) else f"must lie between 1 and {MAX_DIM}",
                    value=n, expected=f"an integer 1 ≤ n ≤ {MAX_DIM}")
    modes = _modes(t)
    mode_set = frozenset(modes)

    inputs = _inputs(t.table("inputs", required=True))
    maps = _maps(t, n, inputs.dim)
    edges = _edges(t, modes, mode_set, maps, inputs)

    outputs = _outputs(t, n, modes)

    init_v = t.get("initial", required=True)
    if not isinstance(init_v, list) or not init_v:
        raise t.err("initial", "must be a non-empty array of tables", value=init_v,
                    hint="add [[plant.initial]] with mode and point")
    initial = []
    for i, iv in enumerate(init_v):
        it = _Table(iv, f"plant.initial[{i}]", t.source)
        mode = it.string("mode", default=modes[0] if len(modes) == 1 else None, required=len(modes) > 1)
        if mode not in mode_set:
            raise it.err("mode", "names an unknown mode", value=mode, expected=_one_of(modes))
        p, b = _point_or_box(it, n)
        it.finish()
        initial.append(InitialState(mode, p, b))
    domain = _box(t.table("domain"), n) if t.has("domain") else None
    if domain is not None:
        for i, s in enumerate(initial):
            if s.point is not None and not domain.contains(s.point):
                raise t.err(f"initial[{i}].point", "initial state outside plant.domain",
                            value=list(s.point),
                            expected=f"inside [{', '.join(map(fmt, domain.lo))}] × [{', '.join(map(fmt, domain.hi))}]")
            if s.box is not None and not (domain.contains(s.box.lo) and domain.contains(s.box.hi)):
                raise t.err(f"initial[{i}].box", "initial box not inside plant.domain",
                            value=[list(s.box.lo), list(s.box.hi)],
                            expected=f"inside [{', '.join(map(fmt, domain.lo))}] × [{', '.join(map(fmt, domain.hi))}]")
    t.finish()
    return Plant(n=n, modes=modes, maps=maps, edges=edges, inputs=inputs, outputs=outputs,
                 initial=tuple(initial), domain=domain)


def _modes(t: _Table) -> tuple[str, ...]:
    """plant.modes: distinct names (docs/design-format.md, *Names*), at most MAX_MODES."""
    modes = t.get("modes", ["default"])
    if not isinstance(modes, list) or not modes:
        raise t.err("modes", "must be a non-empty list of names", value=modes)
    if len(modes) > MAX_MODES:
        raise t.err("modes", f"{len(modes)} modes", expected=f"at most {MAX_MODES}")
    for i, mname in enumerate(modes):
        _name(mname, f"{t.sub('modes')}[{i}]", "mode", t.source)
    if len(set(modes)) != len(modes):
        seen = set()
        dup = next(m for m in modes if m in seen or seen.add(m))
        raise t.err("modes", "mode names repeat", value=dup)
    return tuple(modes)


def _maps(t: _Table, n: int, m: int) -> dict:
    """plant.maps: named affine maps ξ' = A ξ + B u + c + E w (discrete or sampled)."""
    maps_t = t.table("maps", required=True)
    maps = {}
    for name in maps_t.data:
        _name(name, maps_t.path, "map", t.source)
        maps[name] = _map(maps_t.table(name), n, m)
    maps_t.finish()
    if not maps:
        raise maps_t.err(None, "at least one map is needed", hint="add [plant.maps.NAME] with A and B")
    return maps


def _edges(t: _Table, modes, mode_set, maps, inputs: InputSet) -> tuple[Edge, ...]:
    """plant.edges, duplicates merged (an insertion-ordered dict: O(E)); every mode needs
    an outgoing edge, and with input guards every (mode, input) an edge it enables."""
    edges_v = t.get("edges")
    if edges_v is None:
        if len(modes) == 1 and len(maps) == 1:
            edges = (Edge(modes[0], modes[0], next(iter(maps))),)
        else:
            raise t.err("edges", "missing required key",
                        hint="list the mode transitions as [[plant.edges]] with from, to and map")
    else:
        if not isinstance(edges_v, list) or not edges_v:
            raise t.err("edges", "must be a non-empty array of tables", value=edges_v)
        if len(edges_v) > MAX_LIST:
            raise t.err("edges", f"{len(edges_v)} edge tables", expected=f"at most {MAX_LIST}")
        edges = {}                     # insertion-ordered set: O(1) duplicate test
        for i, ev in enumerate(edges_v):
            et = _Table(ev, f"plant.edges[{i}]", t.source)
            src = et.string("from", required=True)
            to = et.get("to", required=True)
            to = [to] if isinstance(to, str) else to
            if not isinstance(to, list) or not to or not all(isinstance(x, str) for x in to):
                raise et.err("to", "must be a mode name or a list of mode names", value=to)
            mp = et.string("map", required=True)
            when = _guard(et, inputs) if et.has("when") else None
            et.finish()
            for name, key in [(src, "from")] + [(x, "to") for x in to]:
                if name not in mode_set:
                    raise et.err(key, "names an unknown mode", value=name,
                                 expected=_one_of(modes), hint="declare it in plant.modes")
            if mp not in maps:
                raise et.err("map", "names an unknown map", value=mp, expected=_one_of(sorted(maps)))
            for tgt in to:
                edges.setdefault(Edge(src, tgt, mp, when), None)
            if len(edges) > MAX_LIST:
                raise et.err("to", f"more than {MAX_LIST} mode edges", expected=f"at most {MAX_LIST} edges in all")
        edges = tuple(edges)
    sources = {e.source for e in edges}
    for mode in modes:
        if mode not in sources:
            raise t.err("edges", f"mode {mode!r} has no outgoing edge", value=mode,
                        hint="every mode needs a successor: add an edge from it (the plant is non-blocking)")
    if any(e.when is not None for e in edges):
        _check_switched(t, modes, edges, inputs)
    return edges


def _map(mt: _Table, n: int, m: int) -> AffineMap:
    """One map: discrete-time ``ξ' = A ξ + B u + c + E w``, or (``time = "continuous"``)
    ``ẋ = A x + B u + c + E w`` held over ``tau`` and discretised with a validated
    enclosure (relcheck.model.sampled, docs/semantics.md §1.13)."""
    time = mt.string("time", default="discrete", choices=("discrete", "continuous"))
    A = _matrix(mt.get("A", required=True), mt.sub("A"), mt.source)
    if len(A) != n or any(len(r) != n for r in A):
        raise mt.err("A", f"A must be square {n}×{n} (the state dimension)",
                     value=[list(r) for r in A], hint="A maps ξ ∈ ℝⁿ to ℝⁿ")
    B = _matrix(mt.get("B", required=True), mt.sub("B"), mt.source, rows=n, cols=m)
    c = _vector(mt.get("c"), mt.sub("c"), mt.source, n) if mt.has("c") else None
    E = W = None
    if mt.has("E") or mt.has("W"):
        E = _matrix(mt.get("E", required=True), mt.sub("E"), mt.source, rows=n)
        if not E[0]:
            raise mt.err("E", "E needs at least one column (one per disturbance component)")
        W = _box(mt.table("W", required=True), len(E[0]))
    if time == "discrete":
        for key in ("tau", "tolerance"):
            if mt.has(key):
                raise mt.err(key, f"`{key}` is for continuous-time maps", hint='add time = "continuous"')
        mt.finish()
        return AffineMap(A=A, B=B, c=c, E=E, W=W)
    tau = mt.number("tau", required=True)
    if tau <= 0:
        raise mt.err("tau", "the sampling period must be positive", value=tau)
    tol = mt.number("tolerance")
    if tol is not None and tol <= 0:
        raise mt.err("tolerance", "the enclosure tolerance must be positive", value=tol)
    mt.finish()
    from ..model.sampled import discretise
    try:
        sm = discretise(A, B, c, E, tau=tau, **({"tol": tol} if tol is not None else {}))
    except ValueError as e:
        raise mt.err(None, f"the validated discretisation failed: {e}",
                     hint="give a looser tolerance, a shorter tau or smaller coefficients") from None
    rc = tuple(r[0] for r in sm.gamma_c.radius)
    cc = tuple(r[0] for r in sm.gamma_c.centre)
    radius = MapRadius(A=sm.Phi.radius, B=sm.Gamma_B.radius, c=rc,
                       E=sm.Gamma_E.radius if sm.Gamma_E is not None else None)
    return AffineMap(A=sm.Phi.centre, B=sm.Gamma_B.centre, c=cc, E=sm.Gamma_E.centre if sm.Gamma_E is not None else None,
                     W=W, radius=radius, source=sm)


def _guard(et: _Table, inputs: InputSet) -> tuple:
    """``when``: the plant input values under which the edge exists (a switched plant)."""
    v = et.get("when")
    if inputs.kind != "finite":
        raise et.err("when", "input guards need a finite plant input set", value=v,
                     hint="give plant.inputs as a finite list of values")
    if not isinstance(v, list) or not v:
        raise et.err("when", "must be a non-empty list of plant input values", value=v)
    out = []
    for i, x in enumerate(v):
        u = _vec_or_scalar(x, f"{et.sub('when')}[{i}]", et.source, inputs.dim)
        if u not in inputs.values:
            raise et.err("when", "names an input that is not in plant.inputs", value=list(u),
                         expected="one of " + ", ".join("[" + ", ".join(map(fmt, w)) + "]" for w in inputs.values))
        if u not in out:
            out.append(u)
    return tuple(out)


def _check_switched(t: _Table, modes, edges, inputs: InputSet):
    """Every (mode, plant input) has dynamics: some edge it enables (the plant is
    non-blocking, Def. 1: U(x) = U)."""
    for mode in modes:
        for u in inputs.values:
            if not any(e.source == mode and e.enabled(u) for e in edges):
                raise t.err("edges", f"the input [{', '.join(map(fmt, u))}] has no dynamics in mode {mode!r}",
                            value=mode, hint="add an edge from the mode whose `when` lists the input "
                                             "(or one without `when`)")


def _inputs(t: _Table) -> InputSet:
    kind = t.string("kind", default="finite", choices=("finite", "box"))
    if kind == "finite":
        vals = t.get("values", required=True)
        if not isinstance(vals, list) or not vals:
            raise t.err("values", "the input set is empty", value=vals,
                        expected="a non-empty list", hint="give at least one input, e.g. values = [0.032]")
        rows = []
        for i, v in enumerate(vals):
            rows.append(_vector(v, f"{t.sub('values')}[{i}]", t.source) if isinstance(v, list)
                        else (_num(v, f"{t.sub('values')}[{i}]", t.source),))
        if len({len(r) for r in rows}) != 1:
            raise t.err("values", "inputs have different dimensions", value=vals)
        if not rows[0]:
            raise t.err("values", "an input vector is empty", value=vals, expected="at least one component")
        if len(set(rows)) != len(rows):
            raise t.err("values", "inputs repeat", value=vals)
        t.finish()
        return InputSet("finite", tuple(rows))
    lo = t.get("lo", required=True)
    hi = t.get("hi", required=True)
    lo = _vector(lo if isinstance(lo, list) else [lo], t.sub("lo"), t.source)
    hi = _vector(hi if isinstance(hi, list) else [hi], t.sub("hi"), t.source, len(lo))
    if not lo:
        raise t.err("lo", "the input box has no component", value=[], expected="at least one component")
    if any(a > b for a, b in zip(lo, hi)):
        raise t.err("hi", "the input box is empty", value=list(hi), expected="lo ≤ hi")
    t.finish()
    return InputSet("box", box=Box(lo, hi))


def _outputs(t: _Table, n: int, modes) -> dict:
    v = t.get("outputs", required=True)
    if isinstance(v, dict):
        v = [v]
    if not isinstance(v, list) or not v:
        raise t.err("outputs", "must be an array of tables", value=v)
    outputs = {}
    mode_set = frozenset(modes)
    p = None
    for i, ov in enumerate(v):
        ot = _Table(ov, f"plant.outputs[{i}]", t.source)
        ms = ot.get("modes", list(modes))
        if not isinstance(ms, list) or not all(isinstance(x, str) for x in ms):
            raise ot.err("modes", "must be a list of mode names", value=ms)
        kind = ot.string("kind", required=True, choices=("quantized", "constant"))
        if kind == "quantized":
            C = _matrix(ot.get("C", required=True), ot.sub("C"), t.source, cols=n)
            step = ot.number("step", default=1)
            if step <= 0:
                raise ot.err("step", "the quantization step must be positive", value=step)
            ties = ot.string("ties", default="half-up", choices=TIE_RULES)
            out = Output("quantized", C=C, step=step, ties=ties)
            dim = len(C)
        else:
            val = ot.get("value", required=True)
            val = _vector(val if isinstance(val, list) else [val], ot.sub("value"), t.source)
            out = Output("constant", value=val)
            dim = len(val)
        ot.finish()
        if p is None:
            p = dim
        elif p != dim:
            raise ot.err(None, f"output dimension {dim} differs from {p}", hint="all modes share Y")
        for mname in ms:
            if mname not in mode_set:
                raise ot.err("modes", "names an unknown mode", value=mname, expected=_one_of(modes))
            if mname in outputs:
                raise ot.err("modes", "mode already has an output", value=mname)
            outputs[mname] = out
    missing = [m for m in modes if m not in outputs]
    if missing:
        raise t.err("outputs", "modes without an output map", value=missing[:12],
                    hint="every mode needs H: add it to some [[plant.outputs]] modes list")
    return outputs
