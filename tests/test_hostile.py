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
