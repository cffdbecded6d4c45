"""The one validator core (relcheck.io.validate) and the JSON readers built on it.

The core's checks, each with a key path; then the output-feedback controller's JSON
(:meth:`relcheck.systems.controller.ControllerTable.from_json`), table-driven: every
malformed variant is refused with an error at (or under) the key path that is wrong, and
the unmodified file round-trips.  The automaton's and the deployed controller's readers
have their tables in tests/test_synthesis.py and tests/test_deployed.py.
"""
from __future__ import annotations

import copy
import json
from fractions import Fraction as F

import pytest

from relcheck.io import validate as v
from relcheck.model.errors import DesignError
from relcheck.systems.controller import ControllerTable


def _err(fn, *a, **kw) -> DesignError:
    with pytest.raises(DesignError) as e:
        fn(*a, **kw)
    return e.value


@pytest.mark.parametrize("value,exact", [(3, F(3)), ("0.032", F(4, 125)), ("1/3", F(1, 3)), (F(1, 2), F(1, 2)),
                                         ("-1e-3", F(-1, 1000))])
def test_number_is_exact(value, exact):
    assert v.number(value, "k") == exact


@pytest.mark.parametrize("value,needle", [
    (0.5, "binary floats are not accepted"),
    (True, "a boolean is not a number"),
    ("1+1", "not an exact number"),
    ("__import__('os')", "never evaluates expressions"),
    (10 ** 300, "integer too long"),
    (v.BadFloat("nan", "nan is not a finite number"), "nan is not a finite number"),
    ({"a": 1}, "not an exact number"),
])
def test_number_refuses_with_the_key_path(value, needle):
    e = _err(v.number, value, "plant.maps.f.A[1][0]")
    assert e.path == "plant.maps.f.A[1][0]" and needle in str(e)


def test_the_json_dialect_hints_at_strings_for_floats():
    assert "write the number as a string" in str(_err(v.number, 0.5, "x", None, v.JSON))


def test_vectors_matrices_and_indices():
    assert v.vector(["1", 2], "u", n=2) == (F(1), F(2))
    assert _err(v.vector, ["1"], "u", n=2).message == "has length 1"
    assert _err(v.vector, [], "u", nonempty=True).path == "u"
    assert _err(v.vector, ["1", "x"], "u").path == "u[1]"
    assert v.vector_or_scalar("0.5", "u", n=1) == (F(1, 2),)
    assert "1-vector" in _err(v.vector_or_scalar, "0.5", "u", n=2).message
    assert _err(v.vector_or_scalar, {"a": 1}, "u", n=1).message == "must be a list of numbers"
    assert v.matrix([[1, 0], [0, 1]], "A") == ((1, 0), (0, 1))
    assert _err(v.matrix, [[1, 0], [0]], "A").path == "A[1]"
    assert v.index(2, "t[0]", 3) == 2
    e = _err(v.index, 3, "t[0]", 3)
    assert e.message == "index out of range" and e.expected == "an integer in [0, 3)"
    assert _err(v.index, 3, "t[0]", 3, what="a state id").message == "not a state id"
    assert _err(v.index, True, "t[0]", 3).message == "must be an integer"


def test_table_tracks_keys_and_names_paths():
    t = v.Table({"a": 1, "b": {"c": "x"}, "odd key": 2}, "top")
    assert t.integer("a") == 1
    sub = t.table("b")
    assert sub.path == "top.b" and sub.string("c") == "x"
    e = _err(t.finish)
    assert e.path == 'top."odd key"' and e.message == "unknown key"
    assert _err(t.get, "missing", required=True).hint == "add `missing = ...` to [top]"
    j = v.Table({"k": 1}, "controller", dialect=v.JSON)
    assert _err(j.get, "missing", required=True).hint == 'add "missing" to controller'
    assert _err(v.Table, [1], "controller", dialect=v.JSON).message == "not a JSON object"
    assert _err(v.Table, [1], "plant").message == "must be a table"
    assert _err(j.refuse_unknown, ("x",)).path == "controller.k"


def test_json_header():
    ok = v.Table({"kind": "relcheck.x", "format": 1}, "c", dialect=v.JSON)
    v.json_header(ok, "relcheck.x", "an x")
    v.json_header(v.Table({}, "c", dialect=v.JSON), "relcheck.x", "an x", default=True)
    assert _err(v.json_header, v.Table({"kind": "y", "format": 1}, "c", dialect=v.JSON), "relcheck.x", "an x").path == "c.kind"
    assert _err(v.json_header, v.Table({"kind": "relcheck.x", "format": True}, "c", dialect=v.JSON),
                "relcheck.x", "an x").path == "c.format"


# --------------------------------------------------- the output-feedback controller's JSON
def _bad(mutate):
    def f(d):
        mutate(d)
        return d
    return f


CONTROLLER_JSON = [
    ("not an object", lambda d: [1], "controller"),
    ("kind", _bad(lambda d: d.update(kind="relcheck.deployed-controller")), "controller.kind"),
    ("no kind", _bad(lambda d: d.pop("kind")), "controller.kind"),
    ("inputs not a list", _bad(lambda d: d.update(inputs="x")), "controller.inputs"),
    ("float input", _bad(lambda d: d["inputs"][0].__setitem__(0, 0.5)), "controller.inputs[0][0]"),
    ("expression", _bad(lambda d: d["inputs"][0].__setitem__(0, "1+1")), "controller.inputs[0][0]"),
    ("no states", _bad(lambda d: d.pop("states")), "controller.states"),
    ("state not an object", _bad(lambda d: d["states"].__setitem__(0, 7)), "controller.states[0]"),
    ("id order", _bad(lambda d: d["states"][0].update(id=3)), "controller.states[0].id"),
    ("input index", _bad(lambda d: d["states"][0].update(input=99)), "controller.states[0].input"),
    ("target", _bad(lambda d: d["states"][0]["transitions"][0].update(to=10 ** 6)),
     "controller.states[0].transitions[0].to"),
    ("measurement", _bad(lambda d: d["states"][0]["transitions"][0].update(measurement="x")),
     "controller.states[0].transitions[0].measurement"),
    ("candidate mode", _bad(lambda d: d["states"][0]["candidates"][0].update(mode=3)),
     "controller.states[0].candidates[0].mode"),
    ("candidate point", _bad(lambda d: d["states"][0]["candidates"][0].update(point=["a"])),
     "controller.states[0].candidates[0].point[0]"),
    ("no observer candidates", _bad(lambda d: d["states"][0].pop("observer_candidates")),
     "controller.states[0].observer_candidates"),
    ("initial", _bad(lambda d: d.update(initial=[10 ** 6])), "controller.initial"),
    ("no band", _bad(lambda d: d.pop("eps_band")), "controller.eps_band"),
    ("band value", _bad(lambda d: d["eps_band"].update(c="x")), "controller.eps_band.c"),
    ("initial state", _bad(lambda d: d["initial_by_measurement"][0].update(state=10 ** 6)),
     "controller.initial_by_measurement[0].state"),
    ("initial measurement", _bad(lambda d: d["initial_by_measurement"][0].update(measurement=[0.5])),
     "controller.initial_by_measurement[0].measurement[0]"),
]


@pytest.fixture(scope="module")
def controller_json(small_loop_cert):
    return json.loads(json.dumps(small_loop_cert.controller.to_json()))


def test_controller_json_round_trips(controller_json):
    table = ControllerTable.from_json(copy.deepcopy(controller_json))
    assert table.to_json() == controller_json
    extra = dict(copy.deepcopy(controller_json), something_new=1)        # readers ignore unknown keys
    assert ControllerTable.from_json(extra).to_json() == controller_json


@pytest.mark.parametrize("what,mutate,path", CONTROLLER_JSON, ids=[c[0] for c in CONTROLLER_JSON])
def test_malformed_controller_json_names_the_key(controller_json, what, mutate, path):
    data = mutate(copy.deepcopy(controller_json))
    e = _err(ControllerTable.from_json, data)
    assert e.path == path, (what, str(e))
