"""``relcheck sweep``: settings, variants validated by the loader, the TOML text of a
variant, the table and the plot, on the fork and Dask executors."""
import csv
import io
import json
import subprocess
import sys
import tomllib
from fractions import Fraction
from pathlib import Path

import pytest

from relcheck.io.loader import EMBEDDED, _embedded_text, load_design, parse_design
from relcheck.model.errors import DesignError, UsageError
from relcheck.model.numbers import toml_float
from relcheck.runtime.executor import SerialExecutor, TaskFailed
from relcheck.pipeline.sweep import execute, parse_set, plan, to_toml
from relcheck.pipeline.sweep_table import coarsest, csv_text, markdown, ranked

DESIGNS = Path(__file__).parent / "designs"
SMALL = DESIGNS / "cases" / "certify-small.toml"
F = Fraction


def _relcheck(*args, timeout=180):
    return subprocess.run([sys.executable, "-m", "relcheck.cli", *args], capture_output=True, text=True, timeout=timeout)


# ------------------------------------------------------------------------ settings
@pytest.mark.parametrize("spec, key, values", [
    ("relations.c.kappa=1/40,0.02", "relations.c.kappa", (F(1, 40), F(1, 50))),
    ("abstractions.o.eta=[0.05, 1/40],0.1", "abstractions.o.eta", ([F(1, 20), F(1, 40)], F(1, 10))),
    ("abstractions.c.ties=half-up,half-down", "abstractions.c.ties", ("half-up", "half-down")),
    ("controller.observer_cap=10", "controller.observer_cap", (F(10),)),
    ("plant.outputs.0.step=1e-1", "plant.outputs.0.step", (F(1, 10),)),
])
def test_settings_are_read_exactly(spec, key, values):
    s = parse_set(spec)
    assert s.key == key and s.values == values


@pytest.mark.parametrize("spec, message", [
    ("relations.c.kappa", "expected KEY=V1,V2"),
    ("relations.c.kappa=", "expected KEY=V1,V2"),
    ("=1", "expected KEY=V1,V2"),
    ("relations..kappa=1", "empty part"),
    ("relations.c.kappa=1,,2", "empty value"),
    ("relations.c.kappa=1,", "empty value"),
    ("abstractions.o.eta=[1,2", "unbalanced"),
    ("relations.c.kappa=1/40,0.025", None),         # the same number twice is allowed as text…
    ("relations.c.kappa=0.025,0.025", "given twice"),
])
def test_malformed_settings_are_usage_errors(spec, message):
    if message is None:
        parse_set(spec)
        return
    with pytest.raises(UsageError, match=message):
        parse_set(spec)


def _all_designs():
    out = {n: _embedded_text(n) for n in EMBEDDED}
    for p in sorted((DESIGNS / "cases").glob("*.toml")) + [DESIGNS / "small_loop.toml"]:
        out[p.name] = p.read_text(encoding="utf-8")
    return out


@pytest.mark.parametrize("name", sorted(_all_designs()))
def test_a_variant_text_is_the_same_design(name):
    """to_toml(data) parses to the same Design: every number exact (decimals and p/q)."""
    text = _all_designs()[name]
    again = to_toml(tomllib.loads(text, parse_float=toml_float))
    assert parse_design(again, "x") == parse_design(text, "x")


def test_values_reach_the_design_exactly():
    """1/30 has no decimal: it travels as a fraction string; 0.025 stays 1/40."""
    _, jobs = plan(str(SMALL), [parse_set("relations.c.kappa=1/30,0.025"), parse_set("abstractions.o.eta=[1/20, 1/30]")])
    kappas = [parse_design(j.toml, j.source).relations["c"].kappa for j in jobs]
    etas = [parse_design(j.toml, j.source).abstractions["o"].eta for j in jobs]
    assert kappas == [F(1, 30), F(1, 40)] and etas == [(F(1, 20), F(1, 30))] * 2
    assert [j.assignment for j in jobs][0] == (("relations.c.kappa", "1/30"), ("abstractions.o.eta", "[1/20, 1/30]"))
    base = load_design(str(SMALL))
    d = parse_design(jobs[1].toml, jobs[1].source)
    assert d.plant == base.plant and d.controller == base.controller      # nothing else changed


@pytest.mark.parametrize("spec, path, message", [
    ("relations.c.kapa=1", "relations.c.kapa", "unknown key"),                  # the loader's error
    ("relations.c.kappa=abc", "relations.c.kappa", "not an exact number"),     # the loader's error
    ("relations.c.kappa=-1", "relations.c.kappa", ""),                         # the loader's range check
    ("abstractions.q.eta=1", "abstractions.q", "no such table"),
    ("plant.dimension.x=1", "plant.dimension", "is a value, not a table"),
    ("plant.edges.9.map=lost", "plant.edges.9", "array of 3 entries"),
    ("plant=1", "plant", "is a table"),
])
def test_bad_key_paths_and_values_are_design_errors(spec, path, message):
    with pytest.raises(DesignError) as e:
        plan(str(SMALL), [parse_set(spec)])
    assert e.value.path == path and message in str(e.value)


def test_a_bad_key_path_is_exit_2_before_anything_runs(tmp_path):
    out = tmp_path / "out"
    p = _relcheck("sweep", str(SMALL), "--set", "relations.c.kappa=0.025,0.02", "--set", "abstractions.o.etta=0.05",
                  "--out", str(out), "--executor", "dask")
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [
        f"relcheck: error: {SMALL} [relations.c.kappa=0.025, abstractions.o.etta=0.05]: abstractions.o.etta: "
        "unknown key (got 0.05). Hint: check the spelling against docs/design-format.md"]
    assert not out.exists()                    # nothing written, no cluster started


def test_overlapping_settings_are_refused():
    with pytest.raises(UsageError, match="set the same part"):
        plan(str(SMALL), [parse_set("relations.c.kappa=1"), parse_set("relations.c=1")])


# ------------------------------------------------------------------------- running
@pytest.fixture(scope="module")
def kappa_sweep(tmp_path_factory):
    """certify-small with κ = 0.025 (= η: certifies) and κ = 0.02 (< η: the rounding error
    η is attained, c.acasr.step and thm4 are violated), on two forked workers."""
    out = tmp_path_factory.mktemp("sweep") / "out"
    p = _relcheck("sweep", str(SMALL), "--set", "relations.c.kappa=0.02,0.025", "--executor", "fork", "--jobs", "2",
                  "--out", str(out), "--quiet")
    return p, out


def test_a_sweep_with_a_certified_and_a_violated_combination(kappa_sweep):
    p, out = kappa_sweep
    assert p.returncode == 0, p.stderr              # one combination certifies
    doc = json.loads((out / "sweep.json").read_text())
    rows = {r["values"]["relations.c.kappa"]: r for r in doc["rows"]}
    assert rows["0.025"]["verdict"] == "certified" and rows["0.02"]["verdict"] == "violated"
    assert "c.acasr.step (violated)" in rows["0.02"]["not_holding"]
    # independently of the solver: κ = η = 1/40 is the tightest κ of the c-relation (the
    # rounding error of the lattice), so 0.02 < 1/40 cannot hold and 0.025 is tight
    assert rows["0.02"]["tightest_kappa_c"] == rows["0.025"]["tightest_kappa_c"] == "1/40"
    d = load_design(str(SMALL))                     # Ŝ: the lattice 2η on [lo, hi] per mode
    a = d.abstractions["c"]
    cells = 1
    for lo, hi, eta in zip(a.domain.lo, a.domain.hi, a.eta):
        cells *= int((hi - lo) / (2 * eta)) + 1
    assert rows["0.025"]["c_states"] == rows["0.02"]["c_states"] == cells * len(d.plant.modes) == 162
    assert doc["coarsest"] == rows["0.025"]["index"] and doc["executor"]["kind"] == "fork"
    table = list(csv.DictReader(io.StringIO((out / "sweep.csv").read_text())))
    assert [(r["relations.c.kappa"], r["verdict"]) for r in table] == [("0.02", "violated"), ("0.025", "certified")]
    md = (out / "sweep.md").read_text()
    first = next(line for line in md.splitlines() if line.startswith("| 2 "))
    assert "**certified**" in first and md.index("| 2 ") < md.index("| 1 ")        # the passing row first
    assert "**Coarsest combination that is certified:** `relations.c.kappa=0.025`" in md
    assert md in p.stdout and (out / "sweep.png").stat().st_size > 0


def test_the_same_rows_on_a_local_dask_cluster(kappa_sweep, tmp_path):
    pytest.importorskip("distributed")
    p0, out0 = kappa_sweep
    p = _relcheck("sweep", str(SMALL), "--set", "relations.c.kappa=0.02,0.025", "--executor", "dask", "--jobs", "2",
                  "--out", str(tmp_path / "out"), "--quiet")
    assert p.returncode == 0, p.stderr
    a, b = (json.loads((o / "sweep.json").read_text()) for o in (out0, tmp_path / "out"))
    strip = (lambda rows: [{k: v for k, v in r.items() if k != "seconds"} for r in rows])
    assert strip(a["rows"]) == strip(b["rows"])
    assert b["executor"]["kind"] == "dask" and b["executor"]["workers"] == 2 and b["executor"]["tasks"] == 2
    assert (tmp_path / "out" / "sweep.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"   # its modules loaded meanwhile


@pytest.mark.parametrize("kind, preloads", [("dask", True), ("fork", False), ("serial", False)])
def test_the_plot_modules_load_while_a_dask_cluster_runs_the_combinations(kind, preloads, monkeypatch, tmp_path):
    """The plot's matplotlib modules are imported beside the combinations only where they
    run outside this process (Dask), never beside a fork executor (which forks this process
    while the tasks run) nor in the process that runs them (serial)."""
    if kind == "dask":
        pytest.importorskip("distributed")
    import relcheck.pipeline.sweep_table as table
    from relcheck.cli.main import main
    calls = []
    real = table.preload_plot
    monkeypatch.setattr(table, "preload_plot", lambda: calls.append(kind) or real())
    code = main(["sweep", str(SMALL), "--set", "relations.c.kappa=0.025", "--no-tightest", "--executor", kind,
                 "--jobs", "2", "--out", str(tmp_path / "out"), "--quiet"])
    assert code == 0 and calls == ([kind] if preloads else [])
    assert (tmp_path / "out" / "sweep.png").stat().st_size > 0


def test_no_plot_import_beside_workers_forked_from_this_process():
    """With dask's ``multiprocessing-method: fork`` the LocalCluster's nannies fork this
    process for their workers: the executor says so, and the sweep then imports nothing
    in a helper thread (a forked child would inherit its import locks)."""
    pytest.importorskip("distributed")
    import dask
    from relcheck.runtime.executor import make_executor
    with make_executor(1, kind="dask") as ex:
        assert ex.forks_this_process is False
        with dask.config.set({"distributed.worker.multiprocessing-method": "fork"}):
            assert ex.forks_this_process is True


def test_preloading_the_plot_modules_imports_them_in_a_helper_thread(fresh_python):
    code = ("import sys, threading\n"
            "from relcheck.pipeline.sweep_table import preload_plot\n"
            "assert 'matplotlib.figure' not in sys.modules\n"
            "t = preload_plot()\n"
            "assert isinstance(t, threading.Thread) and t.daemon and t is not threading.current_thread()\n"
            "t.join(120)\n"
            "assert not t.is_alive() and 'matplotlib.figure' in sys.modules\n"
            "assert 'matplotlib.backends.backend_agg' in sys.modules\n"
            "print('ok')\n")
    fresh_python(code, timeout=120)


@pytest.mark.parametrize("kind", ["serial", "fork", "dask"])
def test_each_combination_reports_its_progress_line_as_it_is_done(kind, tmp_path):
    """Without --quiet, one progress line per combination as it is done (how many of how
    many, which combination, its verdict, its time), in the order they finish; the rows
    they announce are those of sweep.json."""
    if kind == "dask":
        pytest.importorskip("distributed")
    p = _relcheck("sweep", str(SMALL), "--set", "relations.c.kappa=0.02,0.025", "--no-tightest", "--executor", kind,
                  "--jobs", "2", "--out", str(tmp_path / "out"))
    assert p.returncode == 0, p.stderr
    lines = [ln.split("sweep: ", 1)[1] for ln in p.stderr.splitlines() if " done: #" in ln]
    assert [ln.split(" done:")[0] for ln in lines] == ["1/2", "2/2"]
    doc = json.loads((tmp_path / "out" / "sweep.json").read_text())
    said = {}
    for ln in lines:
        head, verdict = ln.split(" done: #", 1)[1].rsplit(": ", 1)
        number, label = head.split(" ", 1)
        said[int(number)] = (label, verdict.split(" (")[0])
    assert said == {r["index"] + 1: (f"relations.c.kappa={r['values']['relations.c.kappa']}", r["verdict"])
                    for r in doc["rows"]}
    assert {v for _, v in said.values()} == {"certified", "violated"}
    q = _relcheck("sweep", str(SMALL), "--set", "relations.c.kappa=0.025", "--no-tightest", "--quiet")
    assert q.returncode == 0 and " done: #" not in q.stderr


def test_all_violated_is_exit_1_and_a_failed_task_is_unknown_exit_3():
    p = _relcheck("sweep", str(DESIGNS / "cases" / "kappa-small.toml"), "--set", "relations.c.kappa=0.02,0.01",
                  "--command", "check", "--executor", "serial", "--no-tightest", "--quiet")
    assert p.returncode == 1, p.stderr
    assert "**No combination holds.**" in p.stdout
    # a combination whose task raises (the observer exceeds its cap) is unknown with the reason
    p = _relcheck("sweep", str(SMALL), "--set", "controller.observer_cap=1", "--executor", "serial", "--no-tightest",
                  "--quiet")
    assert p.returncode == 3, p.stderr
    assert "task failed: LimitExceeded: observer state cap exceeded" in p.stdout


class _Failing(SerialExecutor):
    """An executor whose every task fails (as a lost worker beyond the retries would)."""

    def map(self, fn, items):
        return [TaskFailed("worker lost: KilledWorker: …", "KilledWorker") for _ in items]


def test_failed_tasks_never_pass_and_sort_last():
    source, jobs = plan(str(SMALL), [parse_set("relations.c.kappa=0.025")], tightest=False)
    sweep = execute(source, jobs, _Failing(), [parse_set("relations.c.kappa=0.025")])
    assert [r["verdict"] for r in sweep.rows] == ["unknown"] and coarsest(sweep) is None
    assert sweep.rows[0]["reason"] == "task failed: worker lost: KilledWorker: …"
    assert "No combination is certified" in markdown(sweep) and "unknown" in csv_text(sweep)
    assert ranked(sweep) == sweep.rows
