"""The layout of docs/architecture.md, checked on the source (ast, nothing imported).

- **Layering.** Each package of relcheck/ may import only the packages below it
  (:data:`MAY_IMPORT`); every import counts, at module top or inside a function, so a
  deferred import cannot hide a cycle.  The input-file leaves of io/ (:data:`IO_INPUT`)
  import only model/, so that systems/ and synthesis/ may use the one validator without
  depending on the loader or the report writers.
- **The solver and the heavy optional libraries stay in their modules.**  z3 only in
  smt/z3backend.py, cvc5 only in the cross-check, dask only in the Dask executor,
  matplotlib only in the plotting modules (:data:`ONLY_IN`).
- **Sizes.** No module over 600 lines and no function over 100 lines, except the named
  ones in :data:`TOO_LONG`, each with its reason; an entry that no longer needs its
  exception is reported too, so the list cannot go stale.

Every exception below names its reason; docs/architecture.md lists the same ones.
"""
from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PKG = ROOT / "relcheck"

LAYERS = ("model", "runtime", "smt", "encode", "systems", "synthesis", "obligations", "io", "pipeline", "cli")
MAY_IMPORT = {
    "model": set(),
    "runtime": {"model"},
    "smt": {"model", "runtime"},
    "encode": {"model", "smt"},
    "systems": {"model", "smt", "encode", "io.input"},
    "synthesis": {"model", "systems", "io.input"},
    "obligations": {"model", "runtime", "smt", "encode", "systems", "synthesis"},
    "io": {"model", "runtime", "smt", "systems"},
    "pipeline": {"model", "runtime", "smt", "encode", "systems", "synthesis", "obligations", "io"},
    "cli": {"model", "runtime", "smt", "encode", "systems", "synthesis", "obligations", "io", "pipeline"},
}
# io/'s input side: reading untrusted files and validating what they hold (model/ only)
IO_INPUT = {"relcheck.io.inputfile", "relcheck.io.validate", "relcheck.io.toml_values", "relcheck.io.safe_text"}
# the package's entry points may import anything
ENTRY = {"relcheck", "relcheck.__main__", "relcheck.proofs"}

# (importing module, imported module): why the edge is there
LAYER_EXCEPTIONS = {
    ("relcheck.systems.deployed", "relcheck.io.loader"):
        "sha256_of hashes the embedded design's text (loader.EMBEDDED); the text belongs in model/ or io/'s input side",
}

ONLY_IN = {
    "z3": {"relcheck.smt.z3backend"},
    "cvc5": {"relcheck.pipeline.crosscheck"},
    "dask": {"relcheck.runtime.dask_executor"},
    "distributed": {"relcheck.runtime.dask_executor"},
    "matplotlib": {"relcheck.io.plots", "relcheck.io.report_figures", "relcheck.pipeline.sweep_table"},
}

MAX_MODULE_LINES, MAX_FUNCTION_LINES = 600, 100
# "path" (a module) or "path:qualified.name" (a function): why it is longer
TOO_LONG: dict[str, str] = {}


def _module_name(path: Path) -> str:
    parts = list(path.relative_to(ROOT).with_suffix("").parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


MODULES = {_module_name(p): p for p in sorted(PKG.rglob("*.py"))}


def _imports(name: str, path: Path):
    """Every module ``name`` imports (absolute names), at any depth of the file."""
    return _imports_in(name, path.read_text("utf-8"), path.name == "__init__.py")


def _imports_in(name: str, text: str, is_pkg: bool = False):
    here = name.split(".") if is_pkg else name.split(".")[:-1]
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            for a in node.names:
                yield a.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = here[:len(here) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module
            for a in node.names:       # `from ..io import loader` imports the module relcheck.io.loader
                sub = f"{mod}.{a.name}"
                yield (sub if sub in MODULES else mod), node.lineno


def _layer(module: str) -> str | None:
    parts = module.split(".")
    if parts[0] != "relcheck" or len(parts) < 2:
        return None
    if module in IO_INPUT:
        return "io.input"
    return parts[1] if parts[1] in MAY_IMPORT else None


def _edges():
    for name, path in MODULES.items():
        for target, line in _imports(name, path):
            yield name, target, line


def test_every_module_is_in_a_layer():
    stray = [m for m in MODULES if m not in ENTRY and _layer(m) is None]
    assert not stray, f"modules outside the layout of docs/architecture.md: {stray}"


def _allowed(a: str, b: str) -> bool:
    """May a module of layer ``a`` import one of layer ``b``?"""
    if a == b:
        return True
    if a == "io.input":                      # the input leaves: model/ only
        return b == "model"
    if b == "io.input":                      # whoever may use io/, or the input leaves, may use them
        return a == "io" or bool({"io", "io.input"} & MAY_IMPORT[a])
    return b in MAY_IMPORT[a]


def _violations():
    bad, used = [], set()
    for src, target, line in _edges():
        if src in ENTRY or not target.startswith("relcheck"):
            continue
        a, b = _layer(src), _layer(target)
        if b is None:
            bad.append(f"{src}:{line} imports {target}, which is in no layer")
        elif (src, target) in LAYER_EXCEPTIONS:
            used.add((src, target))
        elif not _allowed(a, b):
            bad.append(f"{src}:{line} ({a}) imports {target} ({b})")
    return bad, used


def test_layering():
    bad, used = _violations()
    assert not bad, "imports against the layering of docs/architecture.md:\n" + "\n".join(bad)
    stale = set(LAYER_EXCEPTIONS) - used
    assert not stale, f"exceptions that are no longer needed (remove them here and in docs/architecture.md): {stale}"


def test_io_input_leaves_import_only_model():
    bad = [f"{s}:{line} imports {t}" for s, t, line in _edges()
           if s in IO_INPUT and t.startswith("relcheck") and _layer(t) not in ("model", "io.input")]
    assert not bad, bad


@pytest.mark.parametrize("library", sorted(ONLY_IN))
def test_libraries_stay_in_their_modules(library):
    where = {s for s, t, _ in _edges() if t == library or t.startswith(library + ".")}
    assert where <= ONLY_IN[library], f"{library} imported outside {sorted(ONLY_IN[library])}: {sorted(where - ONLY_IN[library])}"


def test_the_layers_are_ordered():
    """MAY_IMPORT only points down the order of LAYERS: no cycle between packages."""
    for a, below in MAY_IMPORT.items():
        for b in below:
            assert LAYERS.index(b.split(".")[0]) < LAYERS.index(a) or b == "io.input", (a, b)


def _functions(tree):
    """(qualified name, node) of every function and method, nested ones included."""
    stack = [("", n) for n in tree.body]
    while stack:
        prefix, n = stack.pop()
        if isinstance(n, (ast.FunctionDef, ast.AsyncFunctionDef, ast.ClassDef)):
            q = prefix + n.name
            if not isinstance(n, ast.ClassDef):
                yield q, n
            stack.extend((q + ".", c) for c in ast.iter_child_nodes(n))
        else:
            stack.extend((prefix, c) for c in ast.iter_child_nodes(n))


def _sizes():
    out = {}
    for path in MODULES.values():
        rel = str(path.relative_to(ROOT))
        text = path.read_text("utf-8")
        out[rel] = (len(text.splitlines()), MAX_MODULE_LINES)
        for q, node in _functions(ast.parse(text)):
            out[f"{rel}:{q}"] = (node.end_lineno - node.lineno + 1, MAX_FUNCTION_LINES)
    return out


def test_size_limits():
    sizes = _sizes()
    over = {k: n for k, (n, cap) in sizes.items() if n > cap}
    unexplained = {k: n for k, n in over.items() if k not in TOO_LONG}
    assert not unexplained, f"over the size limits ({MAX_MODULE_LINES} lines a module, {MAX_FUNCTION_LINES} a function): {unexplained}"
    stale = [k for k in TOO_LONG if k not in over]
    assert not stale, f"within the limits now: remove from TOO_LONG and docs/architecture.md: {stale}"


def test_the_checks_can_fail():
    """The parser sees what it must: a relative import deep inside a function, a
    ``from package import module``, a nested function's size; and the rules refuse."""
    src = "def f():\n    if True:\n        from ..runtime import executor\n    from ..io import loader\n"
    got = sorted(_imports_in("relcheck.systems.x", src))
    assert got == [("relcheck.io.loader", 4), ("relcheck.runtime.executor", 3)]
    src = "class A:\n    def m(self):\n        def g():\n            pass\n"
    assert sorted(q for q, _ in _functions(ast.parse(src))) == ["A.m", "A.m.g"]
    assert _layer("relcheck.io.validate") == "io.input" and _layer("relcheck.io.report") == "io"
    assert not _allowed("systems", "obligations") and not _allowed("smt", "pipeline")
    assert not _allowed("io.input", "io") and _allowed("io", "io.input") and _allowed("synthesis", "io.input")
    assert not _allowed("systems", "io") and not _allowed("obligations", "pipeline")
