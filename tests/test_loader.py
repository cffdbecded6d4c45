"""The design loader: the embedded design, the malformed corpus, unreadable paths.

Every malformed file in tests/designs/malformed/ is listed in CASES with the message it
must produce and the key path the error must name (``""`` for file-level errors).
"""
from __future__ import annotations

import builtins
import json
import os
import re
import subprocess
import tokenize
import tomllib
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.io import loader
from relcheck.model.design import Edge
from relcheck.model.errors import DesignError, DesignFileError
from relcheck.io.loader import load_design, parse_design

HERE = Path(__file__).parent
MALFORMED = HERE / "designs" / "malformed"
ROOT = HERE.parent
PAPER_TEXT = (Path(loader.__file__).parent.parent / "designs" / "mizoguchi-ushio-2016.toml").read_text("utf-8")

# (file, expected substring of the message, expected key path)
CASES = [
    ("unknown-key.toml", "unknown key (got 'half-up')", "abstractions.c.rounding"),
    ("unknown-top-level-key.toml", "unknown key", "titel"),
    ("missing-kappa.toml", "missing required key. Hint: add `kappa = ...` to [relations.o]", "relations.o.kappa"),
    ("missing-plant-inputs.toml", "missing required key", "plant.inputs"),
    ("missing-relation-c.toml", "missing required relation", "relations.c"),
    ("b-wrong-shape.toml", "row has 2 entries (got [3.6056, 1]); expected 1 entry", "plant.maps.delivered.B[0]"),
    ("c-output-wrong-shape.toml", "row has 1 entry (got [2.7042]); expected 2 entries", "plant.outputs[0].C[0]"),
    ("a-not-square.toml", "A must be square 2×2", "plant.maps.delivered.A"),
    ("a-ragged.toml", "row has 0 entries", "plant.maps.f.A[1]"),
    ("eta-zero.toml", "η must be positive on every axis (axis 1) (got 0)", "abstractions.c.eta"),
    ("eta-negative.toml", "η must be positive on every axis (axis 0) (got -0.1)", "abstractions.o.eta"),
    ("empty-input-set.toml", "the input set is empty", "plant.inputs.values"),
    ("edge-unknown-mode.toml", "names an unknown mode (got '02'); expected one of 00, 01, 10, 11", "plant.edges[0].to"),
    ("edge-unknown-map.toml", "names an unknown map (got 'dropped'); expected one of delivered, lost", "plant.edges[1].map"),
    ("mode-without-edge.toml", "mode '11' has no outgoing edge", "plant.edges"),
    ("initial-outside-domain.toml", "initial state outside plant.domain (got [2]); expected inside [0] × [1]",
     "plant.initial[0].point"),
    ("abstract-initial-outside-domain.toml", "an initial state lies outside the abstraction's domain (got [0.5, 0])",
     "abstractions.c.initial"),
    ("abstract-initial-off-lattice.toml", "coordinate 0 is not a lattice point 2ηk (got 0.003)",
     "abstractions.c.initial[0].point"),
    ("kappa-negative.toml", "κ must be ≥ 0 (got -0.005)", "relations.c.kappa"),
    ("beta-one.toml", "β must lie in [0, 1) (got 1)", "relations.o.beta"),
    ("beta-negative.toml", "β must lie in [0, 1) (got -0.5)", "relations.c.beta"),
    ("lambda-negative.toml", "λ must be ≥ 0 (got -1)", "relations.c.lambda"),
    ("malformed-toml.toml", "malformed TOML: Expected '=' after a key in a key/value pair (at line 7, column 11)", ""),
    ("malformed-toml-unclosed.toml", "malformed TOML: Unclosed array (at line 55, column 1)", ""),
    ("binary.toml", "not a text file (it contains NUL bytes)", ""),
    ("not-utf8.toml", "not UTF-8 text (byte 102, line 3, column 13)", ""),
    ("python-injection.toml", "not an exact number: text that is not a number literal (relcheck never evaluates "
     "expressions) (got \"__import__('os').system('touch /tmp/pwned')\")", "relations.c.kappa"),
    ("expression-number.toml", "not an exact number: use an integer, a decimal or integer/integer (got '1+1')",
     "plant.maps.f.B[0][0]"),
    ("boolean-number.toml", "not an exact number: a boolean is not a number (got true)", "relations.c.lambda"),
    ("nan-number.toml", "not an exact number: nan is not a finite number (got nan)", "relations.o.beta"),
    ("inf-number.toml", "not an exact number: inf is not a finite number (got inf)", "abstractions.c.hi[0]"),
    ("unknown-tie-rule.toml", "unknown value (got 'half-odd'); expected one of 'half-up', 'half-down', "
     "'half-even', 'half-away', 'half-toward-zero'", "abstractions.o.ties"),
    ("bad-norm.toml", "unknown value (got 'euclid'); expected one of 'inf', '1', '2'", "relations.c.norm"),
    ("bad-out-of-domain.toml", "unknown value (got 'clip'); expected one of 'block', 'drop'",
     "abstractions.c.out_of_domain"),
    ("output-unknown-mode.toml", "names an unknown mode (got '12')", "plant.outputs[1].modes"),
    ("output-mode-missing.toml", "modes without an output map (got ['11'])", "plant.outputs"),
    ("dimension-float.toml", "must be an integer between 1 and 16", "plant.dimension"),
    ("relation-wrong-kind.toml", "relations.c must be an acASR (got 'acSR')", "relations.c.kind"),
    ("abstraction-empty-domain.toml", "hi[0] < lo[0] (got [1, 0]); expected lo ≤ hi", "abstractions.c.hi"),
    ("quantizer-step-zero.toml", "the quantization step must be positive (got 0)", "plant.outputs[0].step"),
    ("spec-without-target.toml", "a reach specification needs a target region", "controller.specification.target"),
    ("spec-unknown-kind.toml", "unknown value (got 'eventually')", "controller.specification.kind"),
    ("disturbance-without-e.toml", "missing required key", "plant.maps.f.E"),
    ("box-inputs-need-grid.toml", "the plant's input set is a box; a finite abstract input set is needed",
     "abstractions.c.inputs"),
    ("abstract-inputs-wrong-length.toml", "a single number is a 1-vector here, but vectors have 2 entries",
     "abstractions.c.inputs.values[0]"),
    ("observer-cap-zero.toml", "must be a positive integer (got 0)", "controller.observer_cap"),
]


def _load_error(path) -> DesignError:
    with pytest.raises(DesignError) as info:
        load_design(path)
    return info.value


@pytest.mark.parametrize("name, message, key_path", CASES, ids=[c[0] for c in CASES])
def test_malformed(name, message, key_path):
    path = MALFORMED / name
    err = _load_error(path)
    assert isinstance(err, DesignError)
    assert err.path == key_path
    assert message in str(err), str(err)
    # the rendered message names the file and (for key errors) the key path
    assert str(err).startswith(f"{path}: ")
    if key_path:
        assert f": {key_path}: " in str(err)


def test_corpus_is_complete_and_large_enough():
    files = sorted(p.name for p in MALFORMED.iterdir())
    listed = sorted(c[0] for c in CASES)
    assert files == listed
    assert len(files) >= 20


@pytest.mark.parametrize("name", ["malformed-toml.toml", "malformed-toml-unclosed.toml"])
def test_malformed_toml_gives_line_and_column(name):
    err = _load_error(MALFORMED / name)
    assert isinstance(err, DesignFileError)
    assert re.search(r"line \d+, column \d+", str(err))


def test_file_level_errors_are_design_file_errors():
    for name in ("binary.toml", "not-utf8.toml"):
        err = _load_error(MALFORMED / name)
        assert isinstance(err, DesignFileError) and err.path == ""
        assert "Hint: a design file is UTF-8 TOML text" in str(err)


def test_python_injection_is_never_evaluated(monkeypatch, tmp_path):
    pwned = Path("/tmp/pwned")
    existed = pwned.exists()
    before = pwned.stat().st_mtime_ns if existed else None
    calls = []

    def trap(name):
        def f(*a, **k):
            calls.append(name)
            raise AssertionError(f"{name} called while loading a design")
        return f

    monkeypatch.setattr(os, "system", trap("os.system"))
    monkeypatch.setattr(subprocess, "Popen", trap("subprocess.Popen"))
    monkeypatch.setattr(builtins, "eval", trap("eval"))
    monkeypatch.setattr(builtins, "exec", trap("exec"))
    err = _load_error(MALFORMED / "python-injection.toml")
    monkeypatch.undo()
    assert err.path == "relations.c.kappa"
    assert calls == []
    if existed:
        assert pwned.stat().st_mtime_ns == before
    else:
        assert not pwned.exists()
    # the same string anywhere a number is read, given directly as text
    payload = f'"__import__(\'os\').system(\'touch {tmp_path}/pwned\')"'
    for old, new in (("kappa = 0.005", f"kappa = {payload}"),
                     ("eta = [0.005, 0.005]", f"eta = {payload}"),
                     ("values = [0.032, 0.064]", f"values = [{payload}, 0.064]"),
                     ("A = [[0.5, 0], [0, 0.25]]", f"A = [[0.5, {payload}], [0, 0.25]]")):
        with pytest.raises(DesignError, match="never evaluates expressions"):
            parse_design(PAPER_TEXT.replace(old, new, 1))
    assert not (tmp_path / "pwned").exists()


def test_loader_source_has_no_evaluation():
    """Nothing in the loader or the number parser evaluates text as code: no call of
    eval/exec/compile/__import__ and no sympify/parse_expr/literal_eval in the code
    (docstrings and comments aside)."""
    root = Path(loader.__file__).parent.parent
    for mod in ("io/loader.py", "model/numbers.py", "model/design.py"):
        path = root / mod
        with path.open("rb") as fh:
            toks = [t for t in tokenize.tokenize(fh.readline)
                    if t.type not in (tokenize.COMMENT, tokenize.NL, tokenize.NEWLINE)]
        for prev, tok in zip([None] + toks, toks):
            if tok.type != tokenize.NAME:
                continue
            attribute = prev is not None and prev.string == "."
            assert tok.string not in ("sympify", "parse_expr", "literal_eval"), (mod, tok.start)
            if not attribute:
                assert tok.string not in ("eval", "exec", "compile", "__import__"), (mod, tok.start)


def test_missing_path():
    missing = HERE / "designs" / "no-such-design.toml"
    err = _load_error(missing)
    assert isinstance(err, DesignFileError) and isinstance(err, OSError)
    assert err.path == ""
    assert f"design file not found: {missing}" in str(err)
    assert "mizoguchi-ushio-2016" in str(err)          # the hint names the embedded designs


def test_directory():
    err = _load_error(MALFORMED)
    assert isinstance(err, DesignFileError)
    assert err.path == ""
    assert f"{MALFORMED} is a directory, not a design file" in str(err)


def test_unreadable_file(tmp_path):
    if os.geteuid() == 0:
        pytest.skip("root reads any file")
    p = tmp_path / "locked.toml"
    p.write_text(PAPER_TEXT)
    p.chmod(0)
    err = _load_error(p)
    assert err.path == "" and "cannot read" in str(err)


def test_errors_carry_value_expected_and_hint():
    err = _load_error(MALFORMED / "empty-input-set.toml")
    assert err.value == []
    assert err.expected == "a non-empty list"
    assert err.hint and "values = [0.032]" in err.hint
    json.dumps({"value": err.value})                   # values are plain data


def test_error_values_show_exact_decimals_not_fraction_reprs():
    err = _load_error(MALFORMED / "kappa-negative.toml")
    assert "Fraction" not in str(err)
    assert err.value == "-0.005"


# ------------------------------------------------------------------- valid designs
def test_embedded_design_loads_by_name_and_by_default():
    d = load_design()
    assert d.source == "mizoguchi-ushio-2016"
    assert load_design("mizoguchi-ushio-2016") == d
    assert d.plant.n == 2 and d.plant.modes == ("00", "01", "10", "11")
    assert len(d.plant.edges) == 9
    assert d.plant.edges_from("11") == (Edge("11", "00", "delivered"),)
    assert d.plant.outputs["01"].kind == "constant" and d.plant.outputs["01"].value == (F(0),)
    assert d.plant.outputs["10"].kind == "quantized" and d.plant.outputs["10"].ties == "half-up"
    assert d.c_relation.kind == "acASR" and (d.c_relation.kappa, d.c_relation.beta, d.c_relation.lam) == (F(1, 200), F(1, 2), 0)
    assert d.o_relation.kind == "acSR" and (d.o_relation.kappa, d.o_relation.beta) == (F(1, 20), F(1, 2))
    assert d.c_abstraction.out_of_domain == "block" and d.c_abstraction.initial == (("00", (F(0), F(0))),)
    assert d.controller.specification.kind == "recurrence"


def test_embedded_design_from_a_file_path(tmp_path):
    p = tmp_path / "paper.toml"
    p.write_text(PAPER_TEXT, "utf-8")
    d = load_design(p)
    assert d.source == str(p)
    assert d.plant == load_design().plant


def test_bom_is_tolerated(tmp_path):
    p = tmp_path / "bom.toml"
    p.write_bytes(b"\xef\xbb\xbf" + PAPER_TEXT.encode("utf-8"))
    assert load_design(p).plant == load_design().plant


def _doc_designs():
    text = (ROOT / "docs" / "design-format.md").read_text("utf-8")
    blocks = re.findall(r"```toml\n(.*?)```", text, flags=re.S)
    return [b for b in blocks if re.search(r"^format = 1$", b, flags=re.M)]


def test_docs_examples_are_valid_designs():
    blocks = _doc_designs()
    assert len(blocks) >= 2
    for b in blocks:
        parse_design(b, source="docs/design-format.md")


def test_docs_paper_walkthrough_is_the_embedded_design():
    """The walk-through quotes the embedded file verbatim (comments aside)."""
    def strip(t):
        return [ln for ln in (x.split("#")[0].rstrip() for x in t.splitlines()) if ln]
    assert any(strip(b) == strip(PAPER_TEXT) for b in _doc_designs())


def test_second_example_uses_box_inputs_disturbance_and_constraints():
    second = [b for b in _doc_designs() if 'kind = "box"' in b]
    assert second
    d = parse_design(second[0])
    assert d.plant.inputs.kind == "box"
    assert any(m.E is not None for m in d.plant.maps.values())
    assert d.o_relation.matching.kind == "nearest" and d.o_relation.lam > 0


@pytest.mark.parametrize("old, new, check", [
    # a box initial state needs explicit abstract initial states
    ("[[plant.initial]]\nmode = \"00\"\npoint = [0, 0]",
     "[[plant.initial]]\nmode = \"00\"\nbox = { lo = [0, 0], hi = [0.01, 0.01] }",
     lambda d: d.plant.initial[0].box.hi == (F(1, 100), F(1, 100))),
    ('kappa = 0.005', 'kappa = "1/200"', lambda d: d.c_relation.kappa == F(1, 200)),
    ('inputs = "identity"\n\n# Ř', 'inputs = { pairs = [[0.032, 0.032], [0.064, 0.064]] }\n\n# Ř',
     lambda d: d.c_relation.matching.pairs == (((F(4, 125),), (F(4, 125),)), ((F(8, 125),), (F(8, 125),)))),
])
def test_valid_variations(old, new, check):
    assert old in PAPER_TEXT
    assert check(parse_design(PAPER_TEXT.replace(old, new, 1)))


def test_parse_design_reports_the_source_name():
    with pytest.raises(DesignError) as info:
        parse_design("format = 2", source="my.toml")
    assert str(info.value).startswith("my.toml: format: unsupported format version (got 2)")


@pytest.mark.parametrize("text, path, message", [
    ("format = true", "format", "unsupported format version (got true)"),
    ("", "plant", "missing required key"),
    ("plant = 3", "plant", "must be a table (got 3)"),
])
def test_top_level_errors(text, path, message):
    with pytest.raises(DesignError) as info:
        parse_design(text)
    assert info.value.path == path and message in str(info.value)


# --------------------------------------------------------------------------- schema
def _schema():
    return json.loads((Path(loader.__file__).parent.parent / "schemas" / "design.schema.json").read_text("utf-8"))


def test_schema_is_a_valid_2020_12_schema():
    jsonschema = pytest.importorskip("jsonschema")
    schema = _schema()
    assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema"
    jsonschema.Draft202012Validator.check_schema(schema)


def test_embedded_design_validates_against_the_schema():
    jsonschema = pytest.importorskip("jsonschema")
    jsonschema.Draft202012Validator(_schema()).validate(tomllib.loads(PAPER_TEXT))


def test_docs_examples_validate_against_the_schema():
    jsonschema = pytest.importorskip("jsonschema")
    v = jsonschema.Draft202012Validator(_schema())
    for b in _doc_designs():
        v.validate(tomllib.loads(b))


@pytest.mark.parametrize("name", [
    "unknown-key.toml", "unknown-top-level-key.toml", "missing-kappa.toml", "missing-plant-inputs.toml",
    "missing-relation-c.toml", "empty-input-set.toml", "kappa-negative.toml", "beta-one.toml",
    "python-injection.toml", "expression-number.toml", "boolean-number.toml",
    "unknown-tie-rule.toml", "bad-norm.toml", "bad-out-of-domain.toml",
    "eta-negative.toml", "quantizer-step-zero.toml", "spec-unknown-kind.toml", "disturbance-without-e.toml",
    "observer-cap-zero.toml", "lambda-negative.toml",
])
def test_schema_rejects_what_it_can_see(name):
    """Errors that need no cross-reference (dimensions, mode names) are caught by the
    schema too.  (Not: the sign of a number string such as beta = "-1/2", or 2.0 as an
    integer, which JSON Schema counts as an integer.)"""
    jsonschema = pytest.importorskip("jsonschema")
    data = tomllib.loads((MALFORMED / name).read_text("utf-8"))
    assert not jsonschema.Draft202012Validator(_schema()).is_valid(data)


def test_docs_python_api_example_builds_the_smallest_design():
    text = (ROOT / "docs" / "design-format.md").read_text("utf-8")
    (code,) = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    namespace: dict = {}
    exec(compile(code, "docs/design-format.md", "exec"), namespace)   # our own docs, not a design file
    smallest = [b for b in _doc_designs() if 'title = "minimal scalar design"' in b]
    assert len(smallest) == 1
    assert namespace["design"] == parse_design(smallest[0], source="")
