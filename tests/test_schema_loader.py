"""The published design schema (relcheck/schemas/design.schema.json) and the loader
(relcheck.io.loader) must not disagree (issue 15, item 4).

JSON Schema cannot see every problem (a mode name that is not declared, a dimension that
does not match, the sign of a number string), so the loader may refuse more than the
schema.  The other direction must never happen: a design that the schema refuses must be
refused by the loader too; equivalently, no design that the loader accepts may fail the
schema.  Every design relcheck ships or tests with is run through both: the embedded
designs, tests/designs/** (the malformed corpus included), the hostile corpus
tests/hostile/ (each case's design file, made as the hostile test makes it) and a few
inline variants for the keys no corpus file uses yet (continuous-time maps, guarded edges).
"""
from __future__ import annotations

import tomllib
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.model.errors import DesignError, RelcheckError

jsonschema = pytest.importorskip("jsonschema")

ROOT = Path(__file__).resolve().parents[1]
SCHEMA_PATH = ROOT / "relcheck" / "schemas" / "design.schema.json"
DESIGNS = ROOT / "tests" / "designs"
HOSTILE = ROOT / "tests" / "hostile"
NOT_A_FILE = ("fifo", "dev-zero", "directory", "socket", "sparse", "missing")


@pytest.fixture(scope="module")
def validator():
    import json
    return jsonschema.Draft202012Validator(json.loads(SCHEMA_PATH.read_text("utf-8")))


def _schema_view(path: Path):
    """The design as JSON Schema sees it (plain ``tomllib``, floats as floats), or None
    when it is not TOML at all (then the schema has nothing to say)."""
    try:
        return tomllib.loads(path.read_text("utf-8"))
    except (UnicodeDecodeError, tomllib.TOMLDecodeError, ValueError, RecursionError):
        return None


def _loader_verdict(path: Path) -> str:
    try:
        load_design(path)
    except DesignError as e:
        return f"refused: {e}"
    except RelcheckError as e:            # e.g. a limit; still a refusal with exit 2
        return f"refused: {e}"
    return "accepted"


def _check(path: Path, validator, expect_loader: str | None = None):
    data = _schema_view(path)
    loader = _loader_verdict(path)
    if expect_loader == "accepted":
        assert loader == "accepted", f"{path}: the loader should accept it: {loader}"
    if expect_loader == "refused":
        assert loader != "accepted", f"{path}: the loader should refuse it"
    if data is None:
        assert loader != "accepted", f"{path} is not TOML but the loader accepted it"
        return None
    errors = sorted(validator.iter_errors(data), key=lambda e: list(e.absolute_path))
    if loader == "accepted":
        assert not errors, (f"{path.name}: the loader accepts it but the schema refuses it at "
                            f"{'.'.join(map(str, errors[0].absolute_path))}: {errors[0].message[:300]}")
    return bool(errors)


VALID = sorted((ROOT / "relcheck" / "designs").glob("*.toml")) + sorted(
    p for p in DESIGNS.rglob("*.toml") if "malformed" not in p.parts)
MALFORMED = sorted((DESIGNS / "malformed").glob("*.toml"))


@pytest.mark.parametrize("path", VALID, ids=[str(p.relative_to(ROOT)) for p in VALID])
def test_every_valid_design_passes_the_schema(path, validator):
    _check(path, validator, expect_loader="accepted")


@pytest.mark.parametrize("path", MALFORMED, ids=[p.stem for p in MALFORMED])
def test_what_the_schema_refuses_in_the_malformed_corpus_the_loader_refuses(path, validator):
    _check(path, validator, expect_loader="refused")


def test_the_schema_sees_most_of_the_malformed_corpus(validator):
    """Not a tautology: the schema is a useful first check, it refuses most of the
    malformed designs that are TOML at all (the rest need cross-references)."""
    seen = [p.name for p in MALFORMED if _schema_view(p) is not None and not validator.is_valid(_schema_view(p))]
    toml = [p.name for p in MALFORMED if _schema_view(p) is not None]
    assert len(seen) * 2 > len(toml), (seen, toml)


def _hostile_cases():
    import test_hostile                   # tests/ is on sys.path (pytest's rootdir conftest)
    out = []
    for path in test_hostile.ALL:
        case = test_hostile.load_case(path)
        spec = case.get("design")
        if spec is None or spec.get("kind") in NOT_A_FILE:
            continue
        out.append((path.stem, spec, case.get("automaton")))
    return out


HOSTILE_CASES = _hostile_cases()


@pytest.mark.parametrize("name,spec,automaton", HOSTILE_CASES, ids=[c[0] for c in HOSTILE_CASES])
def test_hostile_designs_schema_and_loader_agree(name, spec, automaton, validator, tmp_path):
    import test_hostile
    target = tmp_path / "design.toml"
    auto = tmp_path / "automaton.json" if automaton is not None else None
    keep = test_hostile._make(spec, target, auto)
    try:
        _check(target, validator)
    finally:
        if keep is not None:
            keep.close()


BASE = (DESIGNS / "cases" / "base-1d.toml").read_text("utf-8")
MAP = "[plant.maps.f]\nA = [[0.5]]\nB = [[1]]\n"
EDGE_TABLES = ('[[plant.edges]]\nfrom = "run"\nto = "run"\nmap = "f"\nwhen = [0.1]\n'
               '[[plant.edges]]\nfrom = "run"\nto = "run"\nmap = "g"\nwhen = [0.2]\n')
VARIANTS = [
    # (what, replacement of MAP, loader accepts)
    ("continuous-time map", '[plant.maps.f]\ntime = "continuous"\ntau = 0.1\nA = [[-1]]\nB = [[1]]\n', True),
    ("continuous-time map with a tolerance", '[plant.maps.f]\ntime = "continuous"\ntau = "1/10"\n'
                                             'tolerance = 1e-20\nA = [[-1]]\nB = [[1]]\n', True),
    ("tau on a discrete map", '[plant.maps.f]\ntau = 0.1\nA = [[0.5]]\nB = [[1]]\n', False),
    ("tolerance on a discrete map", '[plant.maps.f]\ntime = "discrete"\ntolerance = 0.1\nA = [[0.5]]\nB = [[1]]\n', False),
    ("continuous-time map without tau", '[plant.maps.f]\ntime = "continuous"\nA = [[-1]]\nB = [[1]]\n', False),
    ("an unknown time", '[plant.maps.f]\ntime = "hybrid"\nA = [[0.5]]\nB = [[1]]\n', False),
    ("a negative tau", '[plant.maps.f]\ntime = "continuous"\ntau = -0.1\nA = [[-1]]\nB = [[1]]\n', False),
    ("guarded edges (a switched plant)", MAP + "[plant.maps.g]\nA = [[0.25]]\nB = [[1]]\n" + EDGE_TABLES, True),
    ("an empty guard", MAP + '[[plant.edges]]\nfrom = "run"\nto = "run"\nmap = "f"\nwhen = []\n', False),
]


@pytest.mark.parametrize("what,maps,accepted", VARIANTS, ids=[v[0] for v in VARIANTS])
def test_new_map_and_edge_keys_in_schema_and_loader(what, maps, accepted, validator, tmp_path):
    assert MAP in BASE
    p = tmp_path / "design.toml"
    p.write_text(BASE.replace(MAP, maps, 1), encoding="utf-8")
    refused_by_schema = _check(p, validator, expect_loader="accepted" if accepted else "refused")
    assert refused_by_schema is (not accepted)     # each of these problems is visible to the schema


@pytest.mark.parametrize("extra,ok", [
    ('directions = [[1]]\n', True),
    ('directions = [[1]]\nnorm = "1"\n', False),
    ('directions = [[1]]\nweights = [1]\n', False),
    ('directions = []\n', False),
])
def test_schema_knows_polyhedral_directions(extra, ok, validator):
    """relations.*.directions (a polyhedral ∞-norm, on main since cec4487): the schema's
    half of the agreement; the loader's half is the corpus tests above once it reads the key."""
    data = tomllib.loads(BASE.replace('[relations.c]\n', '[relations.c]\n' + extra, 1))
    assert validator.is_valid(data) is ok
