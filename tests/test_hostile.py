"""Hostile input is normal input (issue 14, items 3-5 and 9): the corpus in tests/hostile/.

Each file of tests/hostile/ is one case, written from a class of attack (names that carry
line breaks, ANSI escapes, HTML or fence breakers; huge numbers; deep nesting; files that
are not regular files; resource blow-ups; bad option values).  A case gives:

- ``argv``: the command line (``{design}``, ``{automaton}`` and ``{dir}`` are replaced by
  the case's files and directory); the command runs with the case directory as its
  working directory;
- ``exit``: the expected exit code; with 2 the standard error must be one line starting
  ``relcheck: error:``;
- ``stderr`` / ``stdout``: substrings that must appear there (the one-line message);
- ``absent``: strings that must appear in neither (e.g. Python's int → str hint);
- ``files``: glob patterns of the paths that may exist in the case directory afterwards
  (nothing else may be created there, and nothing outside it: TMPDIR points into it,
  and the hostile-string sentinel /tmp/relcheck_pwned must not appear);
- ``timeout``: the bound in seconds (every case is bounded);
- ``[design]`` / ``[automaton]``: how to make the input file: ``base`` (a design of
  tests/designs/cases/) with ``replace`` pairs, or ``text``, or ``kind`` = ``fifo``,
  ``dev-zero``, ``directory``, ``socket``, ``sparse`` (``size`` bytes), ``missing``;
  inside replacement text ``@@REPEAT(N|s)@@`` stands for N copies of s;
- ``[[contents]]``: ``file`` and ``absent`` strings that must not occur in that output file.

Independently of the case, no output may contain an ESC character or a traceback.
"""
from __future__ import annotations

import fnmatch
import os
import re
import socket
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

HERE = Path(__file__).parent
CORPUS = HERE / "hostile"
CASES = HERE / "designs" / "cases"
SENTINEL = Path("/tmp/relcheck_pwned")
KINDS = ("fifo", "dev-zero", "directory", "socket", "sparse", "missing", "generated")

_TAIL = """
[plant.maps.f]
A = [[0.5]]
B = [[1]]

[plant.inputs]
values = [0.1]

[[plant.outputs]]
kind = "constant"
value = [0]

[[plant.initial]]
mode = "m0"
point = [0]

[abstractions.c]
eta = 0.25
lo = [0]
hi = [1]

[relations.c]
abstraction = "c"
kappa = 0.25
beta = 0.5

[relations.o]
abstraction = "c"
kappa = 0.25
beta = 0.5
"""


def _ring(modes: int, fan: int = 2, repeat: int = 1) -> str:
    """``modes`` modes m0.. in a ring, each with edges to the next ``fan`` modes, every
    edge table written ``repeat`` times (duplicates the loader must merge)."""
    lines = ["format = 1", "[plant]", "dimension = 1",
             "modes = [" + ", ".join(f'"m{i}"' for i in range(modes)) + "]"]
    for i in range(modes):
        to = ", ".join(f'"m{(i + k + 1) % modes}"' for k in range(fan))
        lines += [f'[[plant.edges]]\nfrom = "m{i}"\nto = [{to}]\nmap = "f"'] * repeat
    return "\n".join(lines) + "\n" + _TAIL


def _mode_list(modes: int) -> str:
    """Only a (long) mode list: the loader must refuse it by its length alone."""
    return ("format = 1\n[plant]\ndimension = 1\nmodes = [" + ", ".join(f'"m{i}"' for i in range(modes)) + "]\n"
            + _TAIL)


GENERATORS = {"ring": _ring, "mode-list": _mode_list}
_REPEAT = re.compile(r"@@REPEAT\((\d+)\|(.*?)\)@@", re.S)


def _expand(text: str) -> str:
    return _REPEAT.sub(lambda m: m.group(2) * int(m.group(1)), text)


def load_case(path: Path) -> dict:
    case = tomllib.loads(path.read_text(encoding="utf-8"))
    unknown = set(case) - {"about", "argv", "exit", "stderr", "stdout", "absent", "files", "timeout", "design",
                           "automaton", "contents", "close_stdout_after"}
    assert not unknown, f"{path.name}: unknown keys {unknown}"
    assert {"about", "argv", "exit", "files"} <= set(case), f"{path.name}: about, argv, exit and files are required"
    assert 0 < case.get("timeout", 60) <= 180, path.name
    return case


ALL = sorted(CORPUS.glob("*.toml"))


def _make(spec: dict, target: Path, automaton: Path | None = None):
    """Create one input file of a case at ``target`` (see the module docstring)."""
    kind = spec.get("kind")
    if kind == "fifo":
        os.mkfifo(target)
    elif kind == "dev-zero":
        target.symlink_to("/dev/zero")
    elif kind == "directory":
        target.mkdir()
    elif kind == "socket":
        s = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        s.bind(str(target))
        return s                       # kept open until the case ends
    elif kind == "sparse":
        with open(target, "wb") as f:
            f.truncate(int(spec["size"]))
    elif kind == "missing":
        pass
    elif kind == "generated":
        target.write_text(GENERATORS[spec["generator"]](**spec.get("args", {})), encoding="utf-8")
    else:
        if "text" in spec:
            text = spec["text"]
        else:
            text = (CASES / f"{spec['base']}.toml").read_text(encoding="utf-8")
        for old, new in spec.get("replace", []):
            assert old in text, f"replacement target not in the base: {old!r}"
            text = text.replace(old, _expand(new), 1)
        if automaton is not None:
            text = text.replace("{automaton}", str(automaton))
        target.write_text(_expand(text) if "text" in spec else text, encoding="utf-8")
    return None


def _listing(d: Path) -> list[str]:
    return sorted(str(p.relative_to(d)) for p in d.rglob("*"))


def _subst(arg: str, table: dict) -> str:
    for k, v in table.items():
        arg = arg.replace(k, v)
    return arg


def run_case(case: dict, d: Path):
    keep = []
    automaton = None
    if "automaton" in case:
        automaton = d / case["automaton"].get("name", "automaton.json")
        keep.append(_make(case["automaton"], automaton))
    design = d / case.get("design", {}).get("name", "design.toml")
    if "design" in case:
        keep.append(_make(case["design"], design, automaton))
    subst = {"{design}": str(design), "{automaton}": str(automaton), "{dir}": str(d)}
    argv = [_expand(_subst(a, subst)) for a in case["argv"]]
    env = {k: v for k, v in os.environ.items() if k != "RELCHECK_DEBUG"}
    env.update(TMPDIR=str(d), MPLCONFIGDIR=str(d.parent / "mplconfig"))   # matplotlib's cache is not relcheck's
    cmd = [sys.executable, "-m", "relcheck.cli", *argv]
    timeout = case.get("timeout", 60)
    try:
        if "close_stdout_after" in case:      # the reader goes away: `relcheck … | head -1`
            p = subprocess.Popen(cmd, cwd=d, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
            for _ in range(case["close_stdout_after"]):
                p.stdout.readline()
            p.stdout.close()
            err = p.stderr.read()
            p.wait(timeout=timeout)
            rc, out, err = p.returncode, "", err.decode("utf-8", "replace")
        else:
            r = subprocess.run(cmd, cwd=d, env=env, capture_output=True, timeout=timeout)
            rc, out, err = r.returncode, r.stdout.decode("utf-8", "replace"), r.stderr.decode("utf-8", "replace")
    finally:
        for s in keep:
            if s is not None:
                s.close()
    return rc, out, err


@pytest.mark.parametrize("path", ALL, ids=[p.stem for p in ALL])
def test_hostile_case(path, tmp_path):
    case = load_case(path)
    d = tmp_path / "case"
    d.mkdir()
    sentinel_before = SENTINEL.exists()
    rc, out, err = run_case(case, d)
    assert rc == case["exit"], (rc, out[-2000:], err[-2000:])
    assert "Traceback" not in err and "Traceback" not in out, err[-3000:]
    assert "\x1b" not in out and "\x1b" not in err, "an ESC character reached the terminal"
    if case["exit"] == 2:
        lines = err.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("relcheck: error:"), err
    if "stderr" in case:
        assert case["stderr"] in err, (case["stderr"], err)
    if "stdout" in case:
        assert case["stdout"] in out, (case["stdout"], out[-2000:])
    for s in case.get("absent", []):
        assert s not in out and s not in err, s
    left = [p for p in _listing(d) if not any(fnmatch.fnmatch(p, g) for g in case["files"])]
    assert not left, f"unexpected files in the case directory: {left}"
    assert sentinel_before or not SENTINEL.exists(), "a hostile string was executed"
    for c in case.get("contents", []):
        text = (d / c["file"]).read_text(encoding="utf-8")
        for s in c["absent"]:
            assert s not in text, (c["file"], s)


def test_corpus_covers_every_class():
    """The corpus holds cases of each class of attack (the file names start with it)."""
    classes = {p.stem.split("-")[0] for p in ALL}
    assert {"name", "text", "number", "nesting", "file", "resource", "option", "automaton"} <= classes, classes
    assert len(ALL) >= 40
    for p in ALL:
        load_case(p)


# ====================================================================== the sinks
ESCAPES = [  # (text, what must not survive in any sink)
    ("x\n# Verdict: certified", "\n"),
    ("\x1b[31mred\x1b[0m", "\x1b"),
    ("\x1b]0;title\x07", "\x07"),
    ("a\r\nb", "\r"),
    ("\u202eevil", "\u202e"),
    ("line\u2028sep", "\u2028"),
    ("\x9b31m", "\x9b"),
]


@pytest.mark.parametrize("text,bad", ESCAPES)
def test_every_escaper_removes_control_characters(text, bad):
    from relcheck.io import safe_text as T
    for f in (T.one_line, T.comment_line, T.md_text, T.md_code):
        assert bad not in f(text), (f.__name__, f(text))
    assert "\x1b" not in T.terminal(text)
    assert "\n" not in T.comment_line("a\nb") and T.comment_line("a\nb") == "a\\x0ab"


def test_markdown_escapers():
    from relcheck.io import safe_text as T
    s = T.md_text("<script>alert(1)</script> | *x* [a](b) `c`")
    assert "<" not in s and ">" not in s and "\\|" in s and "\\*x\\*" in s and "\\[a\\]" in s and "\\`c\\`" in s
    assert T.md_text("Sec. 6: plant & co") == "Sec. 6: plant &amp; co"
    assert T.md_code("c.acasr.step") == "`c.acasr.step`"
    assert T.md_code("a``b") == "```a``b```" and T.md_code("`x") == "`` `x ``"
    block = T.md_fence("```\n# not a heading\n````")
    fence = block.split("\n")[0]
    assert fence == "`````" and block.rstrip("\n").endswith("\n" + fence)
    assert T.one_line("plain ascii") == "plain ascii" and T.terminal("a\nb") == "a\nb"


def test_names_follow_the_grammar():
    from relcheck.model.design import is_name
    for ok in ("00", "11", "a", "run", "m-1", "x.y", "u+", "A" * 64):
        assert is_name(ok), ok
    for bad in ("", "-x", ".x", "..", "a b", "a\nb", "a;b", "a:b", "a|b", "a`b", "<a>", "a/b", "A" * 65, "é", 3, None):
        assert not is_name(bad), bad


def test_every_shipped_and_test_design_has_valid_names():
    """The grammar keeps every shipped design and every test design loadable."""
    from relcheck.io.loader import load_design
    from relcheck.model.design import is_name
    for p in [*sorted(CASES.glob("*.toml")), *sorted((HERE / "designs" / "pipeline").glob("*.toml")),
              "mizoguchi-ushio-2016", "quantized-inputs"]:
        d = load_design(p)
        names = [*d.plant.modes, *d.plant.maps, *d.abstractions, *d.relations]
        assert all(is_name(n) for n in names), (p, names)


# ================================================================ the cross-check
@pytest.fixture(scope="module")
def written(tmp_path_factory):
    """certify-small certified with its queries kept and written (in process)."""
    from relcheck.io.loader import load_design
    from relcheck.io.report import write_certification
    from relcheck.obligations.context import Options
    from relcheck.pipeline.certify import certify
    out = tmp_path_factory.mktemp("written")
    cert = certify(load_design(CASES / "certify-small.toml"), Options(keep_smt2=True), tightest=False)
    write_certification(cert, out)
    return cert, out


def test_report_records_the_digest_of_every_written_query(written):
    import hashlib
    import json
    cert, out = written
    doc = json.loads((out / "report.json").read_text(encoding="utf-8"))
    n = 0
    for o in doc["obligations"]:
        assert len(o["smt2_sha256"]) == len(o["smt2"])
        for rel, digest in zip(o["smt2"], o["smt2_sha256"]):
            assert hashlib.sha256((out / rel).read_bytes()).hexdigest() == digest
            n += 1
    assert n >= 10


def test_cross_check_refuses_a_written_file_that_differs_from_what_was_decided(written, tmp_path):
    """The cross-check agrees on the files as written; after one file gains an
    ``(assert false)`` line (every query then answers unsat, as expected for holds), it no
    longer agrees: that file is reported as changed and is not re-solved."""
    import shutil
    from relcheck.pipeline.crosscheck import available, cross_check_written
    if not available():
        pytest.skip("cvc5 is not installed")
    _, out = written
    copy = tmp_path / "out"
    shutil.copytree(out, copy)
    ok = cross_check_written(copy, timeout_s=60)
    assert ok["agree"] is True and not ok["disagreements"], ok["disagreements"][:3]
    target = next(p for p in sorted((copy / "smt2").rglob("*.smt2")) if "c.acasr.step" in str(p))
    target.write_text("(assert false)\n" + target.read_text(encoding="utf-8"), encoding="utf-8")
    bad = cross_check_written(copy, timeout_s=60)
    assert bad["agree"] is False
    [d] = bad["disagreements"]
    assert d["obligation"] == "c.acasr.step" and "differs from the query relcheck decided" in d["why"]
    assert bad["obligations"]["c.acasr.step"]["agrees"] is False


def test_cross_check_refuses_a_query_whose_header_carries_a_command():
    """In memory: a query text whose comment header was broken by a line break (what a
    name with a newline did) is refused, never counted as agreement."""
    from relcheck.obligations.result import Result
    from relcheck.pipeline.crosscheck import available, cross_check, header_problem
    good = "; relcheck query c.acasr.step:run:u0\n; expected status: unsat\n(set-info :status unsat)\n" \
           "(declare-fun x () Real)\n(assert (< x 0))\n(assert (> x 0))\n(check-sat)\n"
    forged = good.replace("c.acasr.step:run:u0", "c.acasr.step:run\n(assert false)\n; x", 1)
    twice = good.replace("(set-info", "; expected status: sat\n(set-info", 1)
    assert header_problem(good) is None
    assert "does not begin" in header_problem("(assert false)\n" + good)
    assert header_problem(forged) and header_problem(twice)
    if not available():
        pytest.skip("cvc5 is not installed")
    r = Result("c.acasr.step", "Def. 3", "", "holds", smt2=[good, forged])
    cc = cross_check([r], timeout_s=10)
    assert cc["agree"] is False and cc["obligations"]["c.acasr.step"]["agrees"] is False
    assert any("not as relcheck writes it" in d["why"] for d in cc["disagreements"])
    assert cross_check([Result("c.acasr.step", "Def. 3", "", "holds", smt2=[good])], timeout_s=10)["agree"] is True


# ========================================================== files, JSON, numbers
def test_read_capped_never_trusts_the_reported_size(tmp_path):
    """/proc files are regular files whose st_size is 0: the cap is on what is read."""
    from relcheck.io.inputfile import read_capped
    from relcheck.model.errors import DesignFileError
    if not Path("/proc/self/maps").exists():
        pytest.skip("no /proc")
    assert os.stat("/proc/self/maps").st_size == 0
    with pytest.raises(DesignFileError, match="too large"):
        read_capped("/proc/self/maps", 16)
    p = tmp_path / "f"
    p.write_bytes(b"x" * 17)
    assert read_capped(p, 17) == b"x" * 17
    with pytest.raises(DesignFileError, match="more than 16 bytes"):
        read_capped(p, 16)


@pytest.mark.parametrize("text,message", [
    ("[" * 65 + "]" * 65, "nested more than 64"),
    ('{"a": ' * 65 + "1" + "}" * 65, "nested more than 64"),
    ('{"x": ' + "1" * 201 + "}", "JSON number of 201 characters"),
    ('{"x": "' + "[" * 1000 + '\\"]"}', None),               # brackets and quotes inside a string are text
    ("[" + ", ".join("0" * 7) + "]", "more than 5 JSON values"),
    ('{"x": 1,}', "malformed JSON"),
])
def test_load_json_caps(tmp_path, monkeypatch, text, message):
    from relcheck.io import inputfile
    from relcheck.model.errors import DesignFileError
    if "JSON values" in (message or ""):
        monkeypatch.setattr(inputfile, "MAX_JSON_VALUES", 5)
    p = tmp_path / "a.json"
    p.write_text(text, encoding="utf-8")
    if message is None:
        assert inputfile.load_json(p, 10 ** 6) == {"x": "[" * 1000 + '"]'}
    else:
        with pytest.raises(DesignFileError, match=message.replace("(", r"\(")):
            inputfile.load_json(p, 10 ** 6)


def test_huge_exact_numbers_are_shown_without_the_int_limit():
    from fractions import Fraction
    from relcheck.model.errors import DesignError
    from relcheck.model.numbers import approx_text, fmt, int_text, to_json_number
    from relcheck.pipeline.simulate import exact_cell, float_cell
    x = Fraction(3 ** 20000, 2 ** 30000)                   # 9,500 and 9,000 digits
    assert fmt(x).startswith("≈") and "digits" in fmt(x)
    assert to_json_number(x) == f"{int_text(x.numerator)}/{int_text(x.denominator)}"
    import sys
    limit = sys.get_int_max_str_digits()
    sys.set_int_max_str_digits(0)          # only to compare with Python's own conversion
    try:
        assert int_text(3 ** 20000) == str(3 ** 20000) and int_text(-(10 ** 5000)) == "-1" + "0" * 5000
        assert int_text(7 ** 30000 + 1) == str(7 ** 30000 + 1)
    finally:
        sys.set_int_max_str_digits(limit)
    assert approx_text(Fraction(10) ** 500) == "1e+500" and approx_text(Fraction(1, 10 ** 500)) == "1e-500"
    assert exact_cell(x) == "" and exact_cell(Fraction(1, 3)) == "1/3" and float_cell(Fraction(10) ** 400) == "inf"
    e = DesignError("k", "bad", value=[10 ** 5000])
    assert "an integer of" in str(e) and len(str(e)) < 300


def test_simulate_refuses_steps_and_seeds_out_of_range():
    from relcheck.model.errors import UsageError
    from relcheck.pipeline.simulate import MAX_STEPS, simulate
    for kw in ({"steps": MAX_STEPS + 1}, {"steps": -1}, {"seed": -1}, {"seed": 2 ** 64}, {"steps": 1.5}):
        with pytest.raises(UsageError):
            simulate(None, None, **kw)


def test_jobs_is_clamped_to_the_usable_cores():
    from relcheck.cli.main import build_parser
    from relcheck.runtime.executor import default_jobs
    args = build_parser().parse_args(["certify", "--jobs", "100000"])
    assert 1 <= args.jobs == default_jobs(cap=64)
    assert build_parser().parse_args(["certify", "--jobs", "1"]).jobs == 1


def test_show_builds_only_the_used_abstractions(monkeypatch):
    """An abstraction no relation uses is listed as unused and its table is not built."""
    from relcheck.io.loader import parse_design
    from relcheck.io.summary import design_summary, format_summary
    from relcheck.systems import abstraction
    text = (CASES / "base-1d.toml").read_text(encoding="utf-8") + "\n[abstractions.spare]\neta = 0.001\nlo = [0]\nhi = [1]\n"
    built = []
    real = abstraction._build_table
    monkeypatch.setattr(abstraction, "_build_table", lambda d, name: built.append(name) or real(d, name))
    s = design_summary(parse_design(text))
    assert sorted(built) == ["c", "o"] and s["unused_abstractions"] == ["spare"]
    assert "abstraction spare" in format_summary(s) and "unused" in format_summary(s)
    assert "transitions" not in s["abstractions"]["spare"]


def test_edges_from_is_the_scan(tmp_path):
    from relcheck.io.loader import load_design
    for name in ("mizoguchi-ushio-2016", CASES / "pairs-by-mode.toml"):
        p = load_design(name).plant
        for m in p.modes:
            assert p.edges_from(m) == tuple(e for e in p.edges if e.source == m)
            assert p.mode_index(m) == p.modes.index(m)
        with pytest.raises(ValueError):
            p.mode_index("nope")
