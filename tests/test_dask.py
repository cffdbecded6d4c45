"""The executor interface on Dask distributed (relcheck.runtime.dask_executor) and the
SMT shards (relcheck.smt.task): the same answers on serial, fork and Dask executors; a
LocalCluster; a scheduler and two workers started as separate processes with the
``dask scheduler`` / ``dask worker`` commands; a worker killed mid-run; a task that raises.

Every test is bounded (an alarm per test, timeouts on every wait) and tears down what it
started (clusters, scheduler and worker processes) on failure too.
"""
import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import threading
from fractions import Fraction
from pathlib import Path

import pytest

distributed = pytest.importorskip("distributed")
import psutil  # noqa: E402  (a dependency of distributed)

from relcheck.io.loader import load_design  # noqa: E402
from relcheck.obligations.context import Options  # noqa: E402
from relcheck.runtime.executor import ForkExecutor, SerialExecutor, TaskFailed, make_executor  # noqa: E402
from relcheck.smt.task import SmtTask, solve_task, solve_tasks  # noqa: E402
from waiting import until  # noqa: E402


CASES = Path(__file__).parent / "designs" / "cases"
BOUND_S = 90          # per test (tests/conftest.py)
needs_fork = pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")


def _wait_for(cond, timeout, what):
    """Wait for an event (a file, a process state), polling; fail after ``timeout``."""
    return until(cond, timeout, 0.05) or pytest.fail(f"timed out after {timeout} s waiting for {what}")


# ------------------------------------------------------------------------- the shards
def _declared(script: str) -> tuple:
    return tuple(re.findall(r"\(declare-(?:fun|const) (\S+)", script))


def _hand_built():
    """Scripts whose answers are known by construction (not from the solver), written as
    plain SMT-LIB2: 3x = 1 ∧ y = x + 2/7 (x = 1/3, y = 13/21); k = round-half-up(5/2)
    (k = 3); 1 ≤ z ≤ 0 (unsat)."""
    line = SmtTask("hand/line", "(declare-const x Real)\n(declare-const y Real)\n(assert (= (* 3 x) 1))\n"
                   "(assert (= y (+ x (/ 2 7))))", ("x", "y"))
    rnd = SmtTask("hand/round", "(declare-const k Int)\n(assert (or (and (< (- (to_real k) 0.5) 2.5) "
                  "(< 2.5 (+ (to_real k) 0.5))) (= 2.5 (- (to_real k) 0.5))))", ("k",))
    empty = SmtTask("hand/empty", "(declare-const z Real)\n(assert (>= z 1))\n(assert (<= z 0))", ("z",))
    return [(line, "sat", {"x": Fraction(1, 3), "y": Fraction(13, 21)}),
            (rnd, "sat", {"k": Fraction(3)}), (empty, "unsat", {})]


@pytest.fixture(scope="module")
def shards():
    """Real queries of the pipeline (certify-small: thm2, thm4 and the relation checks;
    kappa-small: violated steps, so sat) with the verdicts of their obligations, and the
    hand-built scripts."""
    from relcheck.obligations.catalogue import run_obligations
    from relcheck.obligations.context import CheckContext
    from relcheck.obligations import thm2, thm4
    from relcheck.pipeline.certify import certify
    with pytest.MonkeyPatch.context() as m:      # the triangle bound would prove every site: keep the queries
        m.setattr(thm4, "usable", lambda K, band: False)
        m.setattr(thm2, "usable_observer", lambda obs, band: False)
        cert = certify(load_design(CASES / "certify-small.toml"), Options(keep_smt2=True), tightest=False, jobs=1)
    results = list(cert.results)
    results += run_obligations(CheckContext(load_design(CASES / "kappa-small.toml"), Options(keep_smt2=True)))
    real = []
    for r in results:
        for i, text in enumerate(r.smt2):
            real.append((r.id, r.verdict, SmtTask(f"{r.id}/{len(real)}", text, _declared(text))))
    assert {"thm2.observer", "thm4.closed-loop"} <= {oid for oid, _, _ in real}
    return {"real": real, "hand": _hand_built()}


def _all_tasks(shards):
    return [t for _, _, t in shards["real"]] + [t for t, _, _ in shards["hand"]]


@pytest.fixture(scope="module")
def serial_answers(shards):
    return [a.decision() for a in solve_tasks(None, _all_tasks(shards))]


# ----------------------------------------------------------------------- the clusters


def _dask_cli():
    exe = Path(sys.executable).with_name("dask")
    return str(exe) if exe.exists() else shutil.which("dask")


@pytest.fixture(scope="module")
def cli_cluster(tmp_path_factory):
    """``dask scheduler`` and two ``dask worker`` processes on 127.0.0.1, as a user starts
    them; each in its own process group, killed at the end."""
    dask = _dask_cli()
    if dask is None:
        pytest.skip("the dask command is not installed")
    d = tmp_path_factory.mktemp("dask-cli")
    sfile = d / "scheduler.json"
    procs = []

    # the scheduler unpickles the tasks and the workers run them: both import this file's
    # task classes (RaiseOn, Gated), as a user's cluster imports relcheck
    paths = [str(Path(__file__).parent)] + [p for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    env = {**os.environ, "PYTHONPATH": os.pathsep.join(paths)}

    def start(*args, log):
        with open(d / log, "wb") as f:
            procs.append(subprocess.Popen([dask, *args], stdout=f, stderr=subprocess.STDOUT, cwd=d, env=env,
                                          start_new_session=True))

    def ready():
        if any(p.poll() is not None for p in procs):
            pytest.fail("a dask process exited at start-up: " + (d / "scheduler.log").read_text()[-2000:])
        try:
            return json.loads(sfile.read_text())["address"]
        except (OSError, ValueError, KeyError):
            return None
    try:
        start("scheduler", "--host", "127.0.0.1", "--port", "0", "--no-dashboard", "--scheduler-file", str(sfile),
              log="scheduler.log")
        address = _wait_for(ready, 60, "the scheduler's address file")
        env["DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED"] = "False"     # as the README starts workers
        for i in range(2):
            start("worker", address, "--host", "127.0.0.1", "--nthreads", "1", "--nworkers", "1", "--no-dashboard",
                  "--name", f"w{i}", "--local-directory", str(d / f"w{i}"), log=f"worker{i}.log")
        with distributed.Client(address, timeout="30s", set_as_default=False) as c:
            c.wait_for_workers(2, timeout=60)
        yield address
    finally:
        for p in procs:
            _stop(p)


def _stop(p):
    """Stop a process group this test started: SIGTERM, then SIGKILL."""
    for sig, wait in ((signal.SIGTERM, 15), (signal.SIGKILL, 15)):
        if p.poll() is not None:
            break
        try:
            os.killpg(p.pid, sig)
        except ProcessLookupError:
            break
        try:
            p.wait(timeout=wait)
        except subprocess.TimeoutExpired:
            continue
    try:                       # the group's other members (the nanny's worker) too
        os.killpg(p.pid, signal.SIGKILL)
    except (ProcessLookupError, PermissionError):
        pass


# --------------------------------------------------------------------------- the tests
def test_hand_built_answers_are_exact(shards):
    """The solver's values equal those known by construction; unsat has no values."""
    for task, status, values in shards["hand"]:
        a = solve_task(task)
        assert a.status == status and a.exact() == values, task.name


def test_real_answers_agree_with_their_obligations(serial_answers, shards):
    """Each query of an obligation that holds has the status its script expects (the
    header written with it); a violated step obligation has a query that does not (its
    model is the counterexample the pipeline replayed exactly)."""
    by = {}
    for (oid, verdict, task), (name, status, *_rest) in zip(shards["real"], serial_answers):
        expect = re.search(r"^; expected status: (\w+)", task.script, re.M).group(1)
        by.setdefault((oid, verdict), []).append(status == expect)
    assert len(by) >= 8
    for (oid, verdict), agree in by.items():
        if verdict == "holds":
            assert all(agree), oid
        elif verdict == "violated" and oid.endswith(".step"):
            assert not all(agree), oid


@pytest.mark.parametrize("which", ["serial", "fork", "fork-batched", "dask-local", "dask-local-batched", "dask-cli"])
def test_the_same_answers_on_every_executor(which, shards, serial_answers, request):
    """Conformance: every script gives the same status, exact values and reason."""
    if which.startswith("fork") and not hasattr(os, "fork"):
        pytest.skip("needs os.fork")
    ex = {"serial": lambda: SerialExecutor(), "fork": lambda: ForkExecutor(2), "fork-batched": lambda: ForkExecutor(2),
          "dask-local": lambda: request.getfixturevalue("local_dask"),
          "dask-local-batched": lambda: request.getfixturevalue("local_dask"),
          "dask-cli": lambda: None}[which]()
    tasks = _all_tasks(shards)
    batch = 7 if which.endswith("batched") else 1
    if which == "dask-cli":
        with make_executor(None, kind="dask", scheduler=request.getfixturevalue("cli_cluster")) as ex:
            got = [a.decision() for a in solve_tasks(ex, tasks, batch=batch)]
            d = ex.describe()
        assert d["kind"] == "dask" and d["local_cluster"] is False and d["workers"] == 2 and d["tasks"] == len(tasks)
    else:
        before = ex.tasks
        got = [a.decision() for a in solve_tasks(ex, tasks, batch=batch)]
        assert ex.tasks - before == -(-len(tasks) // batch)
    assert got == serial_answers


def test_local_cluster_starts_with_the_first_task_and_is_described():
    with make_executor(2, kind="dask") as ex:
        d = ex.describe()
        assert d == {"kind": "dask", "scheduler": None, "workers": 0, "tasks": 0, "local_cluster": True,
                     "local_tasks": 0, "retries": 1} and ex.jobs == 2 and ex.client is None
        pids = set(ex.map(_pid, range(8)))
        d = ex.describe()
    assert os.getpid() not in pids and 1 <= len(pids) <= 2
    assert d["workers"] == 2 and d["tasks"] == 8 and d["scheduler"].startswith("tcp://127.0.0.1:")


def test_a_local_cluster_is_closed_on_leaving_even_after_an_error():
    with pytest.raises(ZeroDivisionError):
        with make_executor(1, kind="dask") as ex:
            ex.start()
            cluster = ex.cluster
            pids = list(ex.client.run(os.getpid).values())          # the worker processes
            assert len(pids) == 1 and all(psutil.pid_exists(p) for p in pids)
            1 / 0
    assert cluster.status.name == "closed"
    _wait_for(lambda: not any(_alive(p) for p in pids), 30, "the LocalCluster's workers to exit")


def _alive(pid):
    try:
        return psutil.Process(pid).status() != psutil.STATUS_ZOMBIE
    except psutil.NoSuchProcess:
        return False


class RaiseOn:
    """A solve step that fails on one task (an injected bug on the worker)."""

    def __init__(self, name):
        self.name = name

    def __call__(self, task):
        if task.name == self.name:
            raise RuntimeError(f"injected failure on {task.name}")
        return solve_task(task)


@pytest.mark.parametrize("which", ["serial", "fork", "dask-local"])
def test_a_task_that_raises_is_unknown_with_the_reason(which, shards, request):
    """The failing task's answer is unknown with the exception as the reason (so its
    obligation cannot hold); the other answers are unaffected."""
    if which == "fork" and not hasattr(os, "fork"):
        pytest.skip("needs os.fork")
    ex = {"serial": SerialExecutor, "fork": lambda: ForkExecutor(2),
          "dask-local": lambda: request.getfixturevalue("local_dask")}[which]()
    tasks = [t for t, _, _ in shards["hand"]]
    answers = solve_tasks(ex, tasks, solve=RaiseOn("hand/round"))
    bad = answers[1]
    assert bad.status == "unknown" and bad.failed
    assert bad.reason == "task failed: RuntimeError: injected failure on hand/round"
    assert [a.decision() for a in (answers[0], answers[2])] == [solve_task(tasks[i]).decision() for i in (0, 2)]
    raw = ex.map(RaiseOn("hand/line"), tasks[:1])
    assert isinstance(raw[0], TaskFailed) and raw[0].error == "RuntimeError"


class Sabotaged:
    """A Dask executor whose workers' solve step raises on the executor task that holds
    the query named ``target`` (an injected bug on the worker, for an obligation's shards)."""

    remote = True

    def __init__(self, ex, target):
        self.ex, self.target = ex, target
        self.kind, self.jobs = ex.kind, ex.jobs

    def submit(self, fn, items):
        return self.ex.submit(FailOn(fn, self.target), items)

    def map(self, fn, items):
        return self.submit(fn, items).result()


class FailOn:
    def __init__(self, fn, target):
        self.fn, self.target = fn, target

    def __call__(self, item):
        names = [n for t in (item if isinstance(item, list) else [item])
                 for n in (getattr(t, "names", None) or [t.name])]
        if self.target in names:
            raise RuntimeError(f"injected failure on {self.target}")
        return self.fn(item)


def test_a_worker_that_raises_makes_a_sharded_thm4_unknown(local_dask, small_cert, monkeypatch):
    """thm4 (holds on certify-small) as shards on a LocalCluster whose worker raises on the
    task of one query: unknown, the reason names the query and the exception (the triangle
    bound, which would prove every site here, is off so that the queries are sent)."""
    from relcheck.obligations import thm4
    from relcheck.obligations.thm4 import thm4_closed_loop
    monkeypatch.setattr(thm4, "usable", lambda K, band: False)
    K = small_cert.controller
    fine = thm4_closed_loop(small_cert.ctx, K, executor=local_dask)
    assert fine.verdict == "holds" and fine.queries > 1
    target = "thm4.closed-loop:q0:on:e0"
    bad = thm4_closed_loop(small_cert.ctx, K, executor=Sabotaged(local_dask, target))
    assert bad.verdict == "unknown" and bad.counterexample is None
    assert bad.reason.startswith(f"{target}: task failed: RuntimeError: injected failure on {target}")


def _lying(task):
    """A broken solve step: sat without the values the task reads, under another name."""
    from relcheck.smt.task import SmtAnswer
    return SmtAnswer(task.name + "?", "sat", {}) if task.name.endswith("line") else SmtAnswer(task.name, "sat", {})


def test_an_answer_that_does_not_fit_its_task_is_unknown(shards):
    tasks = [t for t, _, _ in shards["hand"]]
    answers = solve_tasks(SerialExecutor(), tasks, solve=_lying)
    assert [a.status for a in answers] == ["unknown"] * 3
    assert all(a.failed and "malformed answer" in a.reason for a in answers)
    fine = solve_tasks(SerialExecutor(), tasks)
    assert [a.status for a in fine] == ["sat", "sat", "unsat"] and not any(a.failed for a in fine)


class Gated:
    """A solve step that records its start (task name and worker pid) in ``gate`` and
    blocks until the file ``gate/release`` exists."""

    def __init__(self, gate):
        self.gate = gate

    def __call__(self, task):
        Path(self.gate, f"started.{task.name.replace('/', '_')}.{os.getpid()}").touch()
        if not until(lambda: Path(self.gate, "release").exists(), 60, 0.02):
            raise TimeoutError("never released")
        return solve_task(task)


def _started(gate):
    out = {}
    for p in Path(gate).glob("started.*"):
        name, pid = p.name[len("started."):].rsplit(".", 1)
        out.setdefault(name, set()).add(int(pid))
    return out


def test_a_worker_killed_mid_run_is_rescheduled(cli_cluster, shards, tmp_path):
    """Two tasks start on the two workers; one worker process is killed (SIGKILL) while
    its task runs; the scheduler reschedules it and the answers are those of a serial run."""
    tasks = [t for t, _, _ in shards["hand"]] + [t for _, _, t in shards["real"][:3]]
    expected = [solve_task(t).decision() for t in tasks]
    gate = tmp_path / "gate"
    gate.mkdir()
    got = {}
    with make_executor(None, kind="dask", scheduler=cli_cluster) as ex:
        ex.client.wait_for_workers(2, timeout=60)
        def solve():
            try:
                got["a"] = solve_tasks(ex, tasks, solve=Gated(str(gate)))
            except BaseException as e:       # shown by the main thread
                got["error"] = e
        th = threading.Thread(target=solve, daemon=True)
        th.start()

        def both_running():
            if "error" in got:
                raise got["error"]
            s = _started(gate)
            return s if len({p for v in s.values() for p in v}) >= 2 else None
        running = _wait_for(both_running, 60, "tasks running on both workers")
        victim_task, victim = next((n, min(ps)) for n, ps in sorted(running.items()))
        os.kill(victim, signal.SIGKILL)          # a worker process (child of a `dask worker` we started)
        _wait_for(lambda: ex.client.scheduler_info(n_workers=-1)["workers"] and all(
            w.get("pid") != victim for w in ex.client.scheduler_info(n_workers=-1)["workers"].values()),
            30, "the scheduler to notice the lost worker")
        (gate / "release").touch()
        th.join(timeout=60)
        assert not th.is_alive(), "the run did not complete after the worker was lost"
    assert [a.decision() for a in got["a"]] == expected
    assert len(_started(gate)[victim_task]) >= 2, "the killed worker's task was not run again elsewhere"


def _pid(_):
    return os.getpid()


def _profiling(_):
    import dask
    return dask.config.get("distributed.worker.profile.enabled")


def test_the_readmes_worker_setting_switches_the_profiler_off(cli_cluster):
    """The README starts workers with DASK_DISTRIBUTED__WORKER__PROFILE__ENABLED=False: the
    workers then do not sample their tasks' stacks."""
    with make_executor(None, kind="dask", scheduler=cli_cluster) as ex:
        ex.client.wait_for_workers(2, timeout=60)
        assert set(ex.client.run(_profiling, None).values()) == {False}


# ------------------------------------------------------------------------ the command
def _relcheck(*args, timeout=120, env=None):
    return subprocess.run([sys.executable, "-m", "relcheck.cli", *args], capture_output=True, text=True,
                          timeout=timeout, env=env)


def test_certify_on_a_local_cluster_records_the_executor(tmp_path, small_certify_verdicts):
    import jsonschema
    out = tmp_path / "out"
    p = _relcheck("certify", str(CASES / "certify-small.toml"), "--executor", "dask", "--jobs", "2", "--out", str(out),
                  "--quiet")
    assert p.returncode == 0, p.stderr
    doc = json.loads((out / "report.json").read_text())
    schema = json.loads((Path(__file__).parent.parent / "relcheck" / "schemas" / "report.schema.json").read_text())
    jsonschema.validate(doc, schema)
    ex = doc["extra"]["executor"]
    # the sharded work went to the LocalCluster (thm2, thm4, the tightest-κ confirmations):
    # nothing ran in the local fork pool
    assert ex["scheduler"].startswith("tcp://127.0.0.1:") and ex["tasks"] > 0
    assert ex == {"kind": "dask", "scheduler": ex["scheduler"], "workers": 2, "tasks": ex["tasks"], "local_cluster": True,
                  "local_tasks": 0, "retries": 1}
    assert [(o["id"], o["verdict"]) for o in doc["obligations"]] == small_certify_verdicts


def test_certify_against_a_running_scheduler(cli_cluster, tmp_path, small_certify_verdicts):
    out = tmp_path / "out"
    p = _relcheck("certify", str(CASES / "certify-small.toml"), "--executor", "dask", "--scheduler", cli_cluster,
                  "--out", str(out), "--quiet")
    assert p.returncode == 0, p.stderr
    doc = json.loads((out / "report.json").read_text())
    ex = doc["extra"]["executor"]
    assert ex["kind"] == "dask" and ex["scheduler"] == cli_cluster and ex["local_cluster"] is False
    assert ex["workers"] == 2
    assert [(o["id"], o["verdict"]) for o in doc["obligations"]] == small_certify_verdicts


@pytest.fixture(scope="module")
def small_certify_verdicts():
    from relcheck.pipeline.certify import certify
    cert = certify(load_design(CASES / "certify-small.toml"), tightest=True, jobs=1)
    return [(r.id, r.verdict) for r in cert.results]


def test_without_dask_the_command_says_what_to_install(tmp_path):
    """relcheck works without dask; asking for it is a usage error (exit 2, one line)."""
    code = ("import sys; sys.modules['distributed'] = None; from relcheck.cli.main import main; "
            f"raise SystemExit(main(['certify', {str(CASES / 'certify-small.toml')!r}, '--executor', 'dask', "
            f"'--out', {str(tmp_path / 'out')!r}]))")
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60)
    assert p.returncode == 2
    assert p.stderr.strip().splitlines() == [
        "relcheck: error: --executor dask needs dask and distributed: install relcheck[dask] "
        "(pip install 'relcheck[dask]')"]
    assert not (tmp_path / "out" / "report.json").exists()


def test_scheduler_without_dask_executor_is_a_usage_error():
    p = _relcheck("certify", str(CASES / "certify-small.toml"), "--scheduler", "tcp://127.0.0.1:8786", timeout=60)
    assert p.returncode == 2 and "--scheduler needs --executor dask" in p.stderr and "Traceback" not in p.stderr


def test_an_unreachable_scheduler_is_a_usage_error():
    from relcheck.model.errors import UsageError
    from relcheck.runtime.dask_executor import DaskExecutor
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    port = s.getsockname()[1]
    s.close()                                     # nothing listens there now
    with pytest.raises(UsageError, match=f"--scheduler tcp://127.0.0.1:{port}: cannot connect"):
        DaskExecutor(scheduler=f"tcp://127.0.0.1:{port}", connect_timeout_s=2)


@pytest.mark.skipif(not shutil.which("pgrep"), reason="needs pgrep")
def test_ctrl_c_stops_a_sweep_and_closes_its_local_cluster(tmp_path):
    """Ctrl-C (SIGINT to the process group) while the workers of a LocalCluster certify:
    exit 130, no KeyboardInterrupt traceback (the workers ignore SIGINT; a Ctrl-C that
    Python swallowed in a callback is raised again), nothing written, and every process of
    the group (the cluster's workers) gone."""
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "relcheck.cli", "sweep", "--set", "relations.c.kappa=0.005,0.006",
                          "--no-tightest", "--executor", "dask", "--jobs", "2", "--out", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        seen = []
        for line in p.stderr:            # the event: the tasks are on the workers
            seen.append(line)
            if "sweep: 2 combinations on dask" in line:
                break
        else:
            pytest.fail("the sweep ended early: " + "".join(seen)[-2000:])
        os.killpg(p.pid, signal.SIGINT)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=30)
    assert p.returncode == 130, err[-3000:]
    assert "relcheck: interrupted" in err and "KeyboardInterrupt" not in err, err[-3000:]
    assert not (out / "sweep.md").exists()
    _wait_for(lambda: not subprocess.run(["pgrep", "-g", str(p.pid)], capture_output=True, text=True).stdout.split(),
              30, "every process of the interrupted sweep to exit")


@pytest.mark.skipif(not shutil.which("pgrep"), reason="needs pgrep")
def test_ctrl_c_stops_certify_on_a_local_cluster(tmp_path):
    """Ctrl-C (SIGINT to the process group) while certify (the paper's design) sends thm4's
    shards to a LocalCluster started in the background (workers forked from a forkserver
    that ignores SIGINT): exit 130, no traceback, nothing written, every process of the
    group gone."""
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-m", "relcheck.cli", "certify", "mizoguchi-ushio-2016",
                          "--executor", "dask", "--jobs", "2", "--out", str(out)],
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True, preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    try:
        seen = []
        for line in p.stderr:            # the event: thm4's shards are being sent
            seen.append(line)
            if "closed loop: thm4.closed-loop" in line:
                break
        else:
            pytest.fail("certify ended early: " + "".join(seen)[-2000:])
        os.killpg(p.pid, signal.SIGINT)
        _, err = p.communicate(timeout=60)
    finally:
        if p.poll() is None:
            os.killpg(p.pid, signal.SIGKILL)
            p.wait(timeout=30)
    assert p.returncode == 130, err[-3000:]
    assert "Traceback" not in err and "KeyboardInterrupt" not in err, err[-3000:]
    assert "relcheck: interrupted" in err and not (out / "report.json").exists()
    _wait_for(lambda: not subprocess.run(["pgrep", "-g", str(p.pid)], capture_output=True, text=True).stdout.split(),
              30, "every process of the interrupted certify to exit")
