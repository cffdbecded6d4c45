"""Design sweeps (``relcheck sweep``): certify or check every combination of settings.

A setting is ``KEY=V1,V2,…`` with a dotted KEY path into the design's TOML data
(``abstractions.o.eta``, ``relations.c.kappa``, ``plant.outputs.0.step``: a number
addresses an entry of an array of tables).  Values are read as the design format reads
numbers, exactly (``1/40``, ``0.025``, ``[0.05, 0.025]`` for a vector); a value that is no
number stays text (``ties=half-up,half-down``).

1. :func:`plan` applies each combination (the product of the settings, in the order
   given) to the design's data and validates every variant with the normal loader, so a
   bad KEY path or value gets the loader's key-path error before anything runs;
2. :func:`execute` runs one pure task per combination (:func:`sweep_job`: the variant's
   TOML text in, a row of plain data out) on an executor, in parallel;
3. :mod:`relcheck.pipeline.sweep_table` writes the table and the plot.

A task that fails (it raised, its worker was lost too often) gives a row with verdict
unknown and the reason.
"""
from __future__ import annotations

import copy
import itertools
import json
import time
import tomllib
from dataclasses import dataclass, field
from fractions import Fraction
from pathlib import Path

from ..model.errors import DesignError, UsageError
from ..model.numbers import fmt, parse_number, to_json_number, toml_float

COMMANDS = ("certify", "check")
MAX_COMBINATIONS = 10000
PASS = {"certify": "certified", "check": "holds"}


@dataclass(frozen=True)
class Setting:
    """``--set KEY=V1,V2,…``: the KEY path, the values (exact) and their text as given."""

    key: str
    values: tuple
    texts: tuple[str, ...]


@dataclass(frozen=True)
class SweepJob:
    """One combination, self-contained: the variant's TOML text and how to run it."""

    index: int
    assignment: tuple[tuple[str, str], ...]     # (KEY, value text) per setting
    toml: str
    source: str
    command: str = "certify"
    timeout_s: float = 60.0
    tightest: bool = True


@dataclass
class Sweep:
    """The result of a sweep: the design, the command, the settings, one row per combination,
    the executor's description and the time."""

    design: str
    command: str
    settings: list
    rows: list = field(default_factory=list)
    executor: dict = field(default_factory=dict)
    seconds: float = 0.0

    @property
    def keys(self) -> list[str]:
        """The swept design keys, in order."""
        return [s.key for s in self.settings]


# --------------------------------------------------------------------------- settings
def parse_set(spec: str) -> Setting:
    """``KEY=V1,V2,…`` (commas inside ``[…]`` belong to a vector value)."""
    key, eq, rhs = spec.partition("=")
    key = key.strip()
    if not eq or not key or not rhs.strip():
        raise UsageError(f"--set {spec!r}: expected KEY=V1,V2,… (e.g. relations.c.kappa=1/40,1/20)")
    if any(not part for part in key.split(".")):
        raise UsageError(f"--set {spec!r}: empty part in the KEY path {key!r}")
    texts = _split(rhs, spec)
    if len(set(texts)) != len(texts):
        raise UsageError(f"--set {key}: a value is given twice ({rhs})")
    return Setting(key, tuple(_value(t, key) for t in texts), tuple(texts))


def _split(rhs: str, spec: str) -> list[str]:
    items, depth, cur = [], 0, ""
    for ch in rhs:
        depth += (ch == "[") - (ch == "]")
        if depth < 0:
            raise UsageError(f"--set {spec!r}: unbalanced ']'")
        if ch == "," and depth == 0:
            items.append(cur.strip())
            cur = ""
        else:
            cur += ch
    if depth:
        raise UsageError(f"--set {spec!r}: unbalanced '['")
    items.append(cur.strip())
    if any(not i for i in items):
        raise UsageError(f"--set {spec!r}: an empty value (two commas in a row, or a trailing comma)")
    return items


def _value(text: str, key: str):
    """A value as the design format reads it: exact numbers, vectors, true/false, text."""
    if text.startswith("["):
        inner = text[1:-1].strip()
        return [_value(t, key) for t in _split(inner, f"{key}={text}")] if inner else []
    if text in ("true", "false"):
        return text == "true"
    if len(text) >= 2 and text[0] == text[-1] == '"':
        return text[1:-1]
    try:
        return parse_number(text)
    except ValueError:
        return text                  # the loader says whether text is allowed here


def design_text(spec) -> tuple[str, str]:
    """The design's TOML text and its source name (an embedded name or a path), after the
    loader accepted it as it is."""
    from ..io import loader
    name = loader.DEFAULT_DESIGN if spec is None else str(spec)
    loader.load_design(name)                    # the file's own errors first
    if name in loader.EMBEDDED:
        return loader._embedded_text(name), name
    return Path(name).read_bytes().decode("utf-8-sig"), name


# ------------------------------------------------------------------------------ plan
def plan(spec, settings: list[Setting], *, command: str = "certify", timeout_s: float = 60.0,
         tightest: bool = True) -> tuple[str, list[SweepJob]]:
    """Every combination as a validated :class:`SweepJob` (the loader's errors, with the
    variant named in the source, are raised here)."""
    from ..io.loader import parse_design
    if command not in COMMANDS:
        raise UsageError(f"--command: expected one of {', '.join(COMMANDS)} (got {command!r})")
    if not settings:
        raise UsageError("sweep: give at least one --set KEY=V1,V2,…")
    keys = [s.key for s in settings]
    for a, b in itertools.combinations(keys, 2):
        if a == b or a.startswith(b + ".") or b.startswith(a + "."):
            raise UsageError(f"--set {a} and --set {b} set the same part of the design")
    n = 1
    for s in settings:
        n *= len(s.values)
    if n > MAX_COMBINATIONS:
        raise UsageError(f"sweep: {n} combinations; at most {MAX_COMBINATIONS}")
    text, source = design_text(spec)
    base = tomllib.loads(text, parse_float=toml_float)
    jobs = []
    for i, combo in enumerate(itertools.product(*(range(len(s.values)) for s in settings))):
        data = copy.deepcopy(base)
        assignment = []
        for s, k in zip(settings, combo):
            _assign(data, s.key, s.values[k], source)
            assignment.append((s.key, s.texts[k]))
        label = ", ".join(f"{k}={v}" for k, v in assignment)
        vsource = f"{source} [{label}]"
        toml = to_toml(data)
        parse_design(toml, vsource)            # the loader's key-path errors, before anything runs
        jobs.append(SweepJob(i, tuple(assignment), toml, vsource, command, timeout_s, tightest))
    return source, jobs


def _assign(data: dict, key: str, value, source: str = ""):
    """Set the dotted ``key`` in the TOML data: every table on the way must exist (a table
    is named by its key, an entry of an array of tables by its index); the last part may
    be new (the loader then says whether the format knows it)."""
    parts = key.split(".")
    node, path = data, []
    for p in parts[:-1]:
        where = ".".join(path) or "the top level"
        if isinstance(node, list):
            if not p.isdigit() or int(p) >= len(node):
                raise DesignError(".".join(path + [p]), f"{where} is an array of {len(node)} entries: address one by "
                                  f"its index 0…{len(node) - 1}", hint=f"e.g. {'.'.join(path)}.0.{parts[-1]}", source=source)
            node = node[int(p)]
        elif isinstance(node, dict):
            if p in node and not _is_table(node[p]):
                raise DesignError(".".join(path + [p]), "is a value, not a table", value=node[p], source=source,
                                  hint=f"set it as {'.'.join(path + [p])}=V1,V2,…")
            if p not in node:
                known = ", ".join(k for k, v in node.items() if _is_table(v))
                raise DesignError(".".join(path + [p]), "no such table in the design",
                                  hint=f"tables in {where}: {known or 'none'} (docs/design-format.md)", source=source)
            node = node[p]
        path.append(p)
    last = parts[-1]
    if isinstance(node, list):
        if not last.isdigit() or int(last) >= len(node):
            raise DesignError(key, f"{'.'.join(path)} is a list of {len(node)} entries: address one by its index", source=source)
        node[int(last)] = value
    elif isinstance(node, dict):
        if isinstance(node.get(last), dict):
            raise DesignError(key, "is a table; set one of its keys", hint=f"e.g. {key}.{next(iter(node[last]), 'KEY')}", source=source)
        node[last] = value
    else:
        raise DesignError(".".join(path), "is a value, not a table", value=node, source=source)


def _is_table(v) -> bool:
    """A table or an array of tables (what a KEY path can go through)."""
    return isinstance(v, dict) or (isinstance(v, list) and bool(v) and all(isinstance(x, dict) for x in v))


# ------------------------------------------------------------------------- TOML text
def to_toml(data: dict) -> str:
    """TOML text of the design data: one dotted key per value, exact numbers (a decimal
    when it is exact, else a ``"p/q"`` string, which the loader reads as the fraction)."""
    lines = []

    def walk(prefix, d):
        for k, v in d.items():
            path = prefix + [_key(k)]
            if isinstance(v, dict) and v:
                walk(path, v)
            else:
                lines.append(f"{'.'.join(path)} = {_toml_value(v)}")
    walk([], data)
    return "\n".join(lines) + "\n"


def _key(k: str) -> str:
    return json.dumps(k, ensure_ascii=False)


def _toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, Fraction):
        return _number(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)       # a valid TOML basic string
    if isinstance(v, list):
        return "[" + ", ".join(_toml_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "{" + ", ".join(f"{_key(k)} = {_toml_value(x)}" for k, x in v.items()) + "}"
    raise DesignError("", f"cannot write a {type(v).__name__} into a design variant")


def _number(q: Fraction) -> str:
    if q.denominator == 1:
        return str(q.numerator)
    d, twos, fives = q.denominator, 0, 0
    while d % 2 == 0:
        d, twos = d // 2, twos + 1
    while d % 5 == 0:
        d, fives = d // 5, fives + 1
    if d != 1:
        return json.dumps(to_json_number(q))
    k = max(twos, fives)
    digits = str(abs(q.numerator * 10 ** k // q.denominator)).rjust(k + 1, "0")
    return ("-" if q < 0 else "") + digits[:-k] + "." + digits[-k:]


# -------------------------------------------------------------------------- running
def execute(source: str, jobs: list[SweepJob], executor, settings: list[Setting], on_row=None) -> Sweep:
    """Every job on ``executor`` (results in combination order; a failed task is a row
    with verdict unknown and the reason).  ``on_row(job, row)``: called as each
    combination is done, in the order they finish (the command line's progress)."""
    from ..runtime.executor import TaskFailed

    def row(job, r):
        return failed_row(job, r) if isinstance(r, TaskFailed) else r
    t0 = time.perf_counter()
    if on_row is None:
        results = executor.map(sweep_job, jobs)
    else:
        results = executor.map(sweep_job, jobs, on_done=lambda k, r: on_row(jobs[k], row(jobs[k], r)))
    rows = [row(j, r) for j, r in zip(jobs, results)]
    cmd = jobs[0].command if jobs else "certify"
    return Sweep(source, cmd, settings, rows, executor.describe(), time.perf_counter() - t0)


def failed_row(job: SweepJob, failure) -> dict:
    """The row of a combination whose task failed: verdict unknown with the reason, never holds."""
    return {"index": job.index, "values": dict(job.assignment), "verdict": "unknown",
            "reason": f"task failed: {failure.reason}", "error": failure.error, "seconds": None,
            "tightest_kappa_c": None, "tightest_kappa_o": None, "c_states": None, "o_states": None,
            "observer_states": None, "controller_states": None, "not_holding": []}


def sweep_job(job: SweepJob) -> dict:
    """Certify (or check) one variant.  Pure: its TOML text in, a row of plain data out
    (exact numbers as strings), wherever it runs."""
    from ..io.loader import parse_design
    from ..obligations.context import CheckContext, Options
    t0 = time.perf_counter()
    design = parse_design(job.toml, job.source)
    options = Options(timeout_s=job.timeout_s)
    if job.command == "certify":
        from .certify import certify
        cert = certify(design, options, tightest=job.tightest, jobs=1)
        ctx, results, params, verdict = cert.ctx, cert.results, cert.parameters, cert.verdict
        reason, sizes = cert.basis, cert.sizes
    else:
        from ..obligations.catalogue import run_obligations
        from ..obligations.result import combine
        ctx = CheckContext(design, options)
        results = run_obligations(ctx)
        params = {}
        if job.tightest:
            from ..obligations.tightest import tightest_parameters
            params = tightest_parameters(ctx)
        verdict, reason, sizes = combine(r.verdict for r in results), "", {}
    not_holding = [f"{r.id} ({r.verdict})" for r in results if r.verdict != "holds"]
    return {"index": job.index, "values": dict(job.assignment), "verdict": verdict,
            "reason": reason,
            "seconds": round(time.perf_counter() - t0, 3),
            "tightest_kappa_c": _tightest(params.get("c")), "tightest_kappa_o": _tightest(params.get("o")),
            "c_states": ctx.relation("c").grid.system.n_states, "o_states": ctx.relation("o").grid.system.n_states,
            "observer_states": sizes.get("observer_states"), "controller_states": sizes.get("controller_states"),
            "not_holding": not_holding}


def _tightest(p) -> str | None:
    """The tightest κ as exact text, or what the search found instead ("none: …")."""
    if not p:
        return None
    return p.get("tightest_kappa") or p.get("tightest_kappa_text")


def exit_verdict(sweep: Sweep) -> str:
    """The sweep's verdict for the exit code: one combination passes → it passes; else
    any unknown → unknown (passing is not excluded); else violated."""
    vs = [r["verdict"] for r in sweep.rows]
    if PASS[sweep.command] in vs:
        return "holds"
    return "unknown" if "unknown" in vs or not vs else "violated"


def display(v) -> str:
    """Exact text for the table (``1/40`` as ``0.025``)."""
    if v is None:
        return "—"
    if isinstance(v, str) and v.lstrip("-").replace("/", "").isdigit():
        return fmt(Fraction(v))
    return str(v)
