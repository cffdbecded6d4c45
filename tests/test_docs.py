"""The documentation is self-contained and current (issue 15, item 5).

- Code, docs and tests cite the decisions of docs/semantics.md by section, never a file
  outside the repository, and every cited section exists.
- report.json's ``decisions`` name sections that exist.
- proofs/README.md names, for every obligation id relcheck reports, the function that
  encodes it (the file exists and defines it).
- Every ``relcheck.x.y`` name in the docs resolves, every relative link points to a file.
- The README's Python examples run (and give the verdicts they claim), and its command
  lines are accepted by the command-line parser.
"""
from __future__ import annotations

import importlib
import json
import re
import shlex
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
SEMANTICS = ROOT / "docs" / "semantics.md"
README = ROOT / "README.md"
PROOFS_README = ROOT / "proofs" / "README.md"
DOCS = sorted((ROOT / "docs").glob("*.md")) + [README, PROOFS_README]


def _sources():
    """The files that may cite docs: relcheck/, docs/, README.md, proofs/README.md,
    tests/ and bench/ (not the generated certificates under proofs/*/, which the lead
    regenerates)."""
    out = [*DOCS]
    for top, exts in (("relcheck", ("*.py", "*.json", "*.toml")), ("tests", ("*.py", "*.toml")), ("bench", ("*.py",))):
        for ext in exts:
            out += sorted((ROOT / top).rglob(ext))
    return [p for p in out if p != Path(__file__).resolve()]


OUTSIDE = re.compile("READING" + r"\.md|\bdecisions? [0-9]+\b")


def test_no_citation_of_files_outside_the_repository():
    bad = []
    for p in _sources():
        for n, line in enumerate(p.read_text("utf-8", errors="replace").splitlines(), 1):
            if OUTSIDE.search(line):
                bad.append(f"{p.relative_to(ROOT)}:{n}: {line.strip()[:120]}")
    assert not bad, "cite docs/semantics.md §N instead:\n" + "\n".join(bad)


def _sections() -> set[str]:
    out = set()
    for line in SEMANTICS.read_text("utf-8").splitlines():
        m = re.match(r"#{2,3} (\d+(?:\.\d+)?)\.? ", line)
        if m:
            out.add(m.group(1))
    return out


CITE = re.compile(r"semantics(?:\.md)?\]?(?:\([^)]*\))?[^§\n]{0,12}§\s?(\d+(?:\.\d+)?)(?:\s?[–-]\s?(\d+(?:\.\d+)?))?")


def test_every_cited_section_of_semantics_exists():
    sections = _sections()
    assert {"1.1", "1.8", "1.11", "5.4"} <= sections
    bad = []
    for p in _sources():
        for n, line in enumerate(p.read_text("utf-8", errors="replace").splitlines(), 1):
            for m in CITE.finditer(line):
                for s in filter(None, m.groups()):
                    if s not in sections:
                        bad.append(f"{p.relative_to(ROOT)}:{n}: §{s}")
    assert not bad, "citations of docs/semantics.md sections that do not exist:\n" + "\n".join(bad)


def test_report_decisions_name_their_sections():
    from relcheck.io.report import DECISIONS
    sections = _sections()
    assert [s for s, _, _ in DECISIONS] == sorted({s for s, _, _ in DECISIONS}, key=lambda s: tuple(map(int, s.split("."))))
    for s, topic, choice in DECISIONS:
        assert s in sections and s.startswith("1."), (s, topic)
        assert topic and choice


# ------------------------------------------------------------ obligation id → function
def _obligation_ids() -> set[str]:
    from relcheck.obligations.catalogue import CATALOGUE
    from relcheck.pipeline.certify import STATEMENTS
    ids = {o.id for o in CATALOGUE} | set(STATEMENTS)
    for rep in (ROOT / "proofs").glob("*/report.json"):
        ids |= {o["id"] for o in json.loads(rep.read_text("utf-8"))["obligations"]}
    return ids


def _encoded_by() -> dict[str, str]:
    rows = {}
    for line in PROOFS_README.read_text("utf-8").splitlines():
        m = re.match(r"\| `([a-z0-9.-]+)` \| `(relcheck/[A-Za-z0-9_/]+\.py):([A-Za-z_][A-Za-z0-9_]*)` \|", line)
        if m:
            rows[m.group(1)] = f"{m.group(2)}:{m.group(3)}"
    return rows


def test_proofs_readme_maps_every_obligation_to_its_function():
    rows = _encoded_by()
    ids = _obligation_ids()
    assert len(ids) >= 19
    missing = sorted(ids - set(rows))
    assert not missing, f"proofs/README.md does not say which function encodes {missing}"
    for oid, where in rows.items():
        path, func = where.split(":")
        assert (ROOT / path).is_file(), f"{oid}: {path} does not exist"
        module = importlib.import_module(path[:-3].replace("/", "."))
        assert callable(getattr(module, func, None)), f"{oid}: {path} defines no {func}"


def test_every_function_named_in_proofs_readme_exists():
    text = PROOFS_README.read_text("utf-8")
    named = re.findall(r"`(relcheck/[A-Za-z0-9_/]+\.py):([A-Za-z_][A-Za-z0-9_]*)`", text)
    assert len(named) >= 19
    for path, func in named:
        module = importlib.import_module(path[:-3].replace("/", "."))
        assert callable(getattr(module, func, None)), f"{path} defines no {func}"


# ------------------------------------------------------------------ names and links
# strings that look like module names but are format identifiers ("kind" values, files)
KINDS = {"relcheck.controller", "relcheck.deployed", "relcheck.lock", "relcheck.report", "relcheck.sweep"}


def _resolves(name: str) -> bool:
    parts = name.split(".")
    for i in range(len(parts), 0, -1):
        try:
            obj = importlib.import_module(".".join(parts[:i]))
        except ImportError:
            continue
        for a in parts[i:]:
            if not hasattr(obj, a):
                return False
            obj = getattr(obj, a)
        return True
    return False


@pytest.mark.parametrize("doc", DOCS, ids=[str(p.relative_to(ROOT)) for p in DOCS])
def test_every_relcheck_name_in_the_docs_resolves(doc):
    names = set(re.findall(r"(?<![\w/.-])relcheck(?:\.[A-Za-z_][A-Za-z0-9_]*)+", doc.read_text("utf-8")))
    bad = sorted(n for n in names if n not in KINDS and not _resolves(n))
    assert not bad, f"{doc.relative_to(ROOT)} names what does not exist: {bad}"


@pytest.mark.parametrize("doc", DOCS, ids=[str(p.relative_to(ROOT)) for p in DOCS])
def test_every_relative_link_points_to_a_file(doc):
    bad = []
    for target in re.findall(r"\]\(([^)#\s]+)(?:#[^)]*)?\)", doc.read_text("utf-8")):
        if "://" in target or target.startswith("mailto:"):
            continue
        if not (doc.parent / target).exists():
            bad.append(target)
    assert not bad, f"{doc.relative_to(ROOT)}: broken links {bad}"


# ------------------------------------------------------------------------- README
def _blocks(lang: str) -> list[str]:
    return re.findall(rf"```{lang}\n(.*?)```", README.read_text("utf-8"), flags=re.S)


def test_readme_python_examples_run():
    """The README's Python blocks, in order, in one namespace (the second uses the
    first's ``ctx``): the claims beside them hold."""
    blocks = _blocks("python")
    assert len(blocks) >= 2
    ns: dict = {}
    for i, code in enumerate(blocks):
        exec(compile(code, f"README.md, Python block {i + 1}", "exec"), ns)   # our own README, not user input
    assert ns["r"].verdict == "violated" and ns["r"].counterexample.replayed       # κ = 0.004 is too small
    assert {"thm2.observer", "thm4.closed-loop", "ctrl.nonblocking"} <= set(ns["results"])
    assert ns["results"]["thm4.closed-loop"].verdict == "holds" and len(ns["K"].states) > 0


def _command_lines() -> list[str]:
    lines = []
    for block in _blocks("sh"):
        for line in block.splitlines():
            for part in re.split(r"&&|&(?!&)", line):
                part = part.strip()
                part = re.sub(r"^\.venv/bin/", "", part)
                if part.startswith("relcheck "):
                    lines.append(part)
    return lines


PLACEHOLDERS = {"DESIGN": "mizoguchi-ushio-2016", "SCHEDULER": "localhost"}


def test_readme_command_lines_parse():
    from relcheck.cli.main import build_parser
    lines = _command_lines()
    assert len(lines) >= 3
    for line in lines:
        argv = [PLACEHOLDERS.get(a, a) for a in shlex.split(line)[1:]]
        argv = [re.sub(r"tcp://SCHEDULER", "tcp://localhost", a) for a in argv]
        try:
            build_parser().parse_args(argv)
        except SystemExit as e:                         # argparse refuses
            pytest.fail(f"README command does not parse: {line} (exit {e.code})")


def test_readme_command_table_options_exist():
    """Every option of the README's command table is an option of that command."""
    from relcheck.cli.main import build_parser
    parser = build_parser()
    sub = next(a for a in parser._actions if a.__class__.__name__ == "_SubParsersAction")
    rows = re.findall(r"^\| `relcheck ([a-z-]+)([^`]*)` \|", README.read_text("utf-8"), flags=re.M)
    assert {c for c, _ in rows} >= {"show", "check", "synthesize", "certify", "simulate", "export-c", "sweep"}
    for cmd, usage in rows:
        known = {s for a in sub.choices[cmd]._actions for s in a.option_strings}
        for opt in re.findall(r"--[a-z][a-z0-9-]*", usage):
            assert opt in known, f"README: relcheck {cmd} has no option {opt}"


# ------------------------------------------------------------------------ docstrings
# Files being rewritten on another branch (the executor, the closed-loop split): their
# docstrings are added when that work is merged.  An entry that is complete fails the test,
# so the list cannot go stale.
DOCSTRINGS_PENDING = {
    "relcheck/obligations/closed.py", "relcheck/obligations/strategy.py", "relcheck/obligations/thm2.py",
    "relcheck/runtime/executor.py", "relcheck/runtime/dask_executor.py",
    "relcheck/smt/task.py",
}


def _public_without_docstring(src: str) -> list[str]:
    """``"line name"`` of each public definition of ``src`` without a docstring:
    module-level functions and classes, and the methods of public classes (at any depth),
    whose names have no leading underscore.  Functions nested in functions are local."""
    import ast
    out = []

    def walk(body, prefix):
        for n in body:
            if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)) and not n.name.startswith("_"):
                if ast.get_docstring(n) is None:
                    out.append(f"{n.lineno} {prefix}{n.name}")
                if isinstance(n, ast.ClassDef):
                    walk(n.body, f"{prefix}{n.name}.")
    walk(ast.parse(src).body, "")
    return out


def test_every_public_definition_has_a_docstring():
    missing, pending_done = [], []
    for path in sorted((ROOT / "relcheck").rglob("*.py")):
        rel = str(path.relative_to(ROOT))
        found = _public_without_docstring(path.read_text("utf-8"))
        if rel in DOCSTRINGS_PENDING:
            if not found:
                pending_done.append(rel)
            continue
        missing += [f"{rel}:{f}" for f in found]
    assert not missing, f"{len(missing)} public definitions without a docstring:\n" + "\n".join(missing)
    assert not pending_done, f"complete now, remove from DOCSTRINGS_PENDING: {pending_done}"


def test_the_docstring_count_sees_what_it_must():
    src = ('def f():\n    def g():\n        pass\nclass A:\n    """A."""\n    def m(self):\n        pass\n'
           '    def _p(self):\n        pass\n    class C:\n        def n(self):\n            """N."""\n'
           'class _B:\n    def q(self):\n        pass\n')
    assert [s.split(" ")[1] for s in _public_without_docstring(src)] == ["f", "A.m", "A.C"]
