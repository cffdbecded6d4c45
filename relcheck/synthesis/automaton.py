"""The finite controller Ŝ_C (Sec. 2.2) as data: :class:`ControllerAutomaton`, its JSON
form (``sc.json``, and the explicit Ŝ_C a design may name: ``controller.automaton``,
docs/specifications.md) and the validation of that JSON against the grid abstraction Ŝ.

The JSON is untrusted input: :func:`load_controller` reads it within the caps of
:func:`relcheck.io.inputfile.load_json`, and :func:`automaton_from_json` checks every
key with the validator core of :mod:`relcheck.io.validate` (each error names its key
path, e.g. ``controller.transitions[3][2]: index out of range``).
"""
from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from ..io.inputfile import load_json
from ..io.validate import JSON, Table, index, json_header, one_of, vector_or_scalar
from ..model.numbers import to_json_number
from ..systems.finite import FiniteSystem

KIND = "relcheck.controller"
MAX_AUTOMATON_BYTES = 256 * 2 ** 20
KNOWN_KEYS = ("format", "kind", "run_id", "abstraction", "note", "inputs", "states", "initial",
              "transitions", "input_map", "input_index")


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
        """|X̂_C|."""
        return len(self.states)

    @property
    def n_inputs(self) -> int:
        """|Û_C|."""
        return len(self.inputs)

    @property
    def n_transitions(self) -> int:
        """The number of transitions of r̂_C."""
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
        :class:`~relcheck.model.errors.DesignError` naming the key path
        (:mod:`relcheck.io.validate`)."""
        return automaton_from_json(data, grid, path)




def automaton_from_json(data, grid, path: str = "controller") -> ControllerAutomaton:
    """Ŝ_C from its JSON form, validated against the grid abstraction Ŝ = ``grid``: the
    states are lattice points of Ŝ in the plant's modes (R̂_CX is the identity), the
    inputs are Ŝ's inputs unless ``input_map``/``input_index`` relate them (R̂_C), and
    every index is in range.  Raises :class:`~relcheck.model.errors.DesignError`."""
    t = Table(data, path, dialect=JSON)
    t.refuse_unknown(KNOWN_KEYS)
    json_header(t, KIND, "a relcheck controller", default=True)
    for key in ("inputs", "states", "transitions"):
        t.get(key, required=True)
    inputs = _inputs(t, grid.plant.m)
    states, labels = _states(t, grid)
    n = len(states)
    initial = [index(v, f"{t.sub('initial')}[{i}]", n)
               for i, v in enumerate(t.list("initial", [], what="a list of state indices"))]
    trans = _triples(t, "transitions", (n, len(inputs), n), "[state, input, state]", " (indices)")
    input_map = _input_map(t, n, len(inputs), len(grid.inputs))
    input_index = _input_index(t, inputs, [tuple(u) for u in grid.inputs], n, input_map)
    note = t.string("note", "")
    return ControllerAutomaton(states, initial, inputs, np.array(trans, dtype=np.int64).reshape(-1, 3),
                               input_index, input_map, labels, str(t.get("abstraction", "")), note)


def _inputs(t: Table, m: int) -> list[tuple]:
    """Û_C: a non-empty list of distinct input vectors of the plant's input dimension m."""
    raw = t.list("inputs", nonempty=True, what="a non-empty list of input vectors")
    inputs = [vector_or_scalar(u, f"{t.sub('inputs')}[{i}]", None, m, JSON) for i, u in enumerate(raw)]
    if len(set(inputs)) != len(inputs):
        raise t.err("inputs", "inputs must be distinct")
    return inputs


def _states(t: Table, grid) -> tuple[list[int], list]:
    """X̂_C: one ``{mode, point}`` per state, a lattice point of Ŝ inside its domain, no
    Ŝ state twice (R̂_C is the identity on states)."""
    plant, lat = grid.plant, grid.lattice
    states, labels, seen = [], [], {}
    for i, st in enumerate(t.tables("states", what="a list of {mode, point}")):
        st.refuse_unknown(("mode", "point"))
        mode = st.get("mode", required=True)
        if not plant.has_mode(mode):
            raise st.err("mode", "names an unknown mode", value=mode, expected=one_of(plant.modes))
        pt = vector_or_scalar(st.get("point", required=True), st.sub("point"), None, lat.n, JSON)
        k = []
        for ax, (x, e) in enumerate(zip(pt, lat.eta)):
            q = x / (2 * e)
            if q.denominator != 1:
                raise st.err(f"point[{ax}]", "not a lattice point of the abstraction", value=str(x),
                             hint=f"points are multiples of 2η = {2 * e}")
            k.append(int(q))
        if not lat.contains_k(k):
            raise st.err("point", "outside the abstraction's domain", value=[str(x) for x in pt])
        sid = grid.state_id(mode, k)
        if sid in seen:
            raise st.err(None, f"repeats state {seen[sid]} (R̂_C is the identity on states)")
        seen[sid] = i
        states.append(sid)
        labels.append((mode, lat.point(k)))
    return states, labels


def _triples(t: Table, key: str, bounds: tuple[int, int, int], shape: str, note: str = "") -> list[tuple]:
    """The list at ``key`` of index triples, entry j of each in [0, bounds[j])."""
    out = []
    for i, row in enumerate(t.list(key, what=f"a list of {shape}")):
        p = f"{t.sub(key)}[{i}]"
        if not isinstance(row, list) or len(row) != 3:
            raise t.err(f"{key}[{i}]", f"must be {shape}{note}", value=row)
        out.append(tuple(index(v, f"{p}[{j}]", bounds[j]) for j, v in enumerate(row)))
    return out


def _input_map(t: Table, n: int, n_inputs: int, n_base: int) -> dict | None:
    """R̂_C's input part per state, when given: ``{(state, input): Ŝ input index}``."""
    if not t.has("input_map"):
        return None
    input_map = {}
    for i, (s, v, u) in enumerate(_triples(t, "input_map", (n, n_inputs, n_base),
                                           "[state, input, abstract input index]")):
        if (s, v) in input_map:
            raise t.err(f"input_map[{i}]", "repeats a (state, input) pair", value=[s, v, u])
        input_map[(s, v)] = u
    return input_map


def _input_index(t: Table, inputs: list, base: list, n: int, input_map) -> list[int] | None:
    """R̂_C's input part: the Ŝ input index of each controller input (``None`` for the
    identity).  Given as ``input_index``, or found as the equal Ŝ input; an input that is
    no Ŝ input needs ``input_map`` at every state."""
    if t.has("input_index"):
        raw = t.get("input_index")
        if not isinstance(raw, list) or len(raw) != len(inputs):
            raise t.err("input_index", "must list one abstract input index per input", value=raw)
        input_index = [index(v, f"{t.sub('input_index')}[{i}]", len(base)) for i, v in enumerate(raw)]
    else:
        input_index = []
        for i, u in enumerate(inputs):
            if u in base:
                input_index.append(base.index(u))
            elif input_map is not None and all((s, i) in input_map for s in range(n)):
                input_index.append(0)    # never used: input_map covers every state
            else:
                raise t.err(f"inputs[{i}]", "is not an input of the abstraction", value=[str(x) for x in u],
                            expected="one of " + ", ".join(str([str(x) for x in b]) for b in base),
                            hint="R̂_C relates û_C to the equal û; give input_map otherwise")
    return None if input_index == list(range(len(inputs))) else input_index


def load_controller(path, grid) -> ControllerAutomaton:
    """Read an explicit Ŝ_C from a JSON file (decimals kept exact).  The file is read as
    untrusted input: a regular file of at most 256 MiB, JSON within the caps of
    :func:`relcheck.io.inputfile.load_json` (nesting depth, value count, number length)."""
    data = load_json(path, MAX_AUTOMATON_BYTES, "controller automaton (JSON)")
    return ControllerAutomaton.from_json(data, grid, "controller")
