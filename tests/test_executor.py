"""The executor's background worker and the report's figure worker (forked children)."""
import os
import time
from pathlib import Path

import pytest

from relcheck.model.errors import LimitExceeded
from relcheck.runtime.executor import Background, default_jobs, shared
from waiting import until

needs_fork = pytest.mark.skipif(not hasattr(os, "fork"), reason="needs os.fork")


def _default_sigint():
    """In a test's child process: SIGINT as at a terminal.  A runner started in the
    background inherits SIGINT ignored, and Python then never raises KeyboardInterrupt."""
    import signal
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _square(key):
    return shared(key) ** 2, os.getpid()


def _fail(key):
    raise LimitExceeded(f"cap {shared(key)} exceeded")


@needs_fork
def test_background_runs_in_a_child_and_returns_its_result():
    b = Background(_square, "bg-test", 12, jobs=2)
    value, pid = b.result()
    assert value == 144 and pid != os.getpid()


def test_background_without_workers_runs_here():
    value, pid = Background(_square, "bg-test", 3, jobs=1).result()
    assert value == 9 and pid == os.getpid()


@needs_fork
def test_background_reraises_the_childs_exception():
    b = Background(_fail, "bg-fail", 7, jobs=2)
    with pytest.raises(LimitExceeded, match="cap 7"):
        b.result()


def test_default_jobs_is_bounded():
    assert 1 <= default_jobs() <= 4
    assert default_jobs(cap=1) == 1


@needs_fork
def test_certify_with_workers_gives_the_serial_result(small_loop_design, small_loop_cert, tmp_path):
    """jobs = 2 (tightest κ in the background, the closed-loop queries in workers, the
    figures drawn by a forked worker) gives the same verdicts, parameters and sizes."""
    from relcheck.pipeline.certify import certify
    from relcheck.io.report import write_certification
    par = certify(small_loop_design, tightest=True, jobs=2, figures_dir=tmp_path / "figures")
    ser = certify(small_loop_design, tightest=True, jobs=1)
    assert [(r.id, r.verdict) for r in par.results] == [(r.id, r.verdict) for r in ser.results]
    assert par.parameters == ser.parameters and par.sizes == ser.sizes and par.verdict == ser.verdict
    write_certification(par, tmp_path)
    assert "figures_error" not in par.extra
    assert sorted(p.name for p in (tmp_path / "figures").glob("*.png")) == ["belief-sizes.png"]   # 1-D: no grid figures


@needs_fork
def test_a_figure_worker_that_fails_early_is_reported_not_fatal(small_loop_design, tmp_path, monkeypatch):
    """The figure child dies before reading the belief sizes (as without matplotlib): the
    parent's write meets a closed pipe; certify and the report go on, and report.json
    names the reason."""
    import json
    import relcheck.io.report_figures as rf
    from relcheck.pipeline.certify import certify
    from relcheck.io.report import write_certification

    def broken(cert, outdir):
        raise ImportError("no matplotlib here")
    monkeypatch.setattr(rf, "_winning_figure", broken)
    cert = certify(small_loop_design, tightest=False, jobs=2, figures_dir=tmp_path / "figures")
    write_certification(cert, tmp_path)
    doc = json.loads((tmp_path / "report.json").read_text(encoding="utf-8"))
    assert doc["verdict"] == "certified"
    assert "no matplotlib here" in doc["extra"]["figures_error"]


@needs_fork
def test_figure_worker_draws_every_figure_of_a_2d_design(tmp_path):
    """With workers, the output condition's figure is drawn from the result delivered after
    the background relation obligations are joined (the worker's copy predates them)."""
    from pathlib import Path
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    from relcheck.io.report import write_certification
    d = load_design(Path(__file__).parent / "designs" / "cases" / "certify-small.toml")
    cert = certify(d, tightest=False, jobs=2, figures_dir=tmp_path / "figures")
    assert cert.result("o.output-consistency").verdict == "violated"
    write_certification(cert, tmp_path)
    assert "figures_error" not in cert.extra
    names = sorted(p.name for p in (tmp_path / "figures").glob("*.png"))
    assert names == ["belief-sizes.png", "output-condition.png", "winning-domain.png"]


#: Where certify is interrupted: ``imports`` while the interpreter loads numpy (seen in
#: ``-X importtime`` lines on stderr: a submodule of numpy is done, numpy is not), then
#: the progress lines ``[  t s] stage: item`` certify prints at each stage.
CTRL_C_STAGES = {"imports": " numpy._core", "abstractions": "] abstractions:", "obligations": "] obligations:",
                 "synthesis": "] synthesis:", "output feedback": "] output feedback:", "closed loop": "] closed loop:"}


def _lines(stream, q):
    for line in iter(stream.readline, ""):
        q.put(line)
    q.put(None)


@needs_fork
@pytest.mark.parametrize("stage", list(CTRL_C_STAGES))
def test_ctrl_c_stops_certify_and_its_workers(tmp_path, stage):
    """Ctrl-C (SIGINT to the whole process group) at each stage, start-up imports
    included: exit 130 with "relcheck: interrupted", no traceback (not even z3's at
    interpreter exit), no process left behind, no report.json.  The signal is sent when
    the stage's line appears on stderr, never after a fixed delay."""
    import queue
    import signal
    import subprocess
    import sys
    import threading
    out = tmp_path / "out"
    p = subprocess.Popen([sys.executable, "-X", "importtime", "-m", "relcheck.cli", "certify", "--out", str(out)],
                         stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, start_new_session=True,
                         preexec_fn=_default_sigint)
    q: queue.Queue = queue.Queue()
    threading.Thread(target=_lines, args=(p.stderr, q), daemon=True).start()
    seen, eof = [], False
    try:
        while True:
            line = q.get(timeout=120)
            if line is None:
                eof = True
                break
            seen.append(line)
            if CTRL_C_STAGES[stage] in line:
                os.killpg(p.pid, signal.SIGINT)
                break
        p.wait(timeout=60)
    except (queue.Empty, subprocess.TimeoutExpired):
        os.killpg(p.pid, signal.SIGKILL)
        pytest.fail(f"certify hung at stage {stage}")
    while not eof:                      # the rest of stderr (the reader thread ends at EOF)
        line = q.get(timeout=30)
        eof = line is None
        seen += [] if eof else [line]
    err = "".join(line for line in seen if not line.startswith("import time:"))
    if p.returncode == 0:
        pytest.skip(f"certify finished before the interrupt at {stage}")
    assert p.returncode == 130, err
    assert "Traceback" not in err and "Exception ignored" not in err, err
    assert err.rstrip().endswith("relcheck: interrupted"), err
    import shutil
    if shutil.which("pgrep"):
        left = subprocess.run(["pgrep", "-g", str(p.pid)], capture_output=True, text=True).stdout.split()
        assert left == [], f"processes left behind: {left}"
    assert not (out / "report.json").exists()


def test_relcheck_errors_survive_pickling():
    """Errors raised in a forked worker are pickled back to the parent intact."""
    import pickle
    from relcheck.model.errors import DesignError, DesignFileError, InternalError
    for e in (DesignError("plant.maps.f.A", "not square", value=[[1, 2]], expected="n × n", hint="fix it"),
              DesignFileError("x.toml", "cannot read"), LimitExceeded("cap 3"), InternalError("boom")):
        e2 = pickle.loads(pickle.dumps(e))
        assert type(e2) is type(e) and str(e2) == str(e)
        assert getattr(e2, "path", None) == getattr(e, "path", None)


@needs_fork
def test_ctrl_c_while_waiting_for_the_background_worker_kills_it(tmp_path):
    """The parent waits for the relation obligations' child (made slow here) when Ctrl-C
    arrives: the interrupt is taken at once (short waits, even if another thread got the
    signal) and the child is killed, not left to finish."""
    import subprocess
    import sys
    import textwrap
    script = textwrap.dedent(f"""
        import os, signal, time, threading
        from pathlib import Path
        import relcheck.pipeline.certify as C
        import relcheck.pipeline.relations as R
        from relcheck.io.loader import load_design
        d = load_design(Path({str(Path(__file__).parent / "designs" / "cases" / "certify-small.toml")!r}))
        real = R.run_obligations
        def slow(ctx, only=None, progress=None):
            if only:
                return real(ctx, only=only)
            Path({str(tmp_path / "pid")!r}).write_text(str(os.getpid()))
            time.sleep(5)
            Path({str(tmp_path / "done")!r}).write_text("finished")
            return real(ctx, progress=progress)
        R.run_obligations = slow      # the relation obligations' child (relcheck.pipeline.relations)
        threading.Timer(1.5, lambda: os.kill(os.getpid(), signal.SIGINT)).start()
        t0 = time.time()
        try:
            C.certify(d, tightest=False, jobs=2)
            print("no interrupt")
        except KeyboardInterrupt:
            print(f"interrupted after {{time.time() - t0:.1f}} s")
    """)
    p = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True, timeout=60,
                       preexec_fn=_default_sigint)
    assert "interrupted after" in p.stdout, (p.stdout, p.stderr)
    assert float(p.stdout.split("after")[1].split()[0]) < 5
    time.sleep(4.5)
    assert not (tmp_path / "done").exists(), "the background child ran to the end"


# --------------------------------------------------- map's on_done (progress as tasks finish)
def _square_or_fail(x):
    """x²; x = 3 fails (a TaskFailed in map's result, and in on_done)."""
    if x == 3:
        raise ValueError("injected failure on 3")
    return x * x


def _gate(item):
    """("first", path): at once; ("gate", path): once the file at path exists (which the
    test's on_done creates when "first" is done), "timed out" after 60 s without it."""
    what, path = item
    if what == "first":
        return "first"
    return "opened" if until(lambda: os.path.exists(path)) else "timed out"


def _executor(which, request):
    from relcheck.runtime.executor import ForkExecutor, SerialExecutor
    if which.startswith("fork") and not hasattr(os, "fork"):
        pytest.skip("needs os.fork")
    return {"serial": SerialExecutor, "fork": lambda: ForkExecutor(2), "fork-one": lambda: ForkExecutor(2),
            "dask-local": lambda: request.getfixturevalue("local_dask")}[which]()


@pytest.mark.parametrize("which", ["serial", "fork", "fork-one", "dask-local"])
def test_map_reports_every_item_once_as_it_finishes(which, request):
    """Conformance: on every executor, ``map(fn, items, on_done=…)`` calls on_done exactly
    once per item, with the result that map returns for that item (a TaskFailed for the
    item that raised), and the returned list is in item order."""
    from relcheck.runtime.executor import TaskFailed
    ex = _executor(which, request)
    items = [4] if which == "fork-one" else [0, 1, 2, 3, 4]
    seen = []
    out = ex.map(_square_or_fail, items, on_done=lambda k, r: seen.append((k, r)))
    assert sorted(k for k, _ in seen) == list(range(len(items)))
    assert dict(seen) == dict(enumerate(out))
    assert [r for r in out if not isinstance(r, TaskFailed)] == [x * x for x in items if x != 3]
    if 3 in items:
        failed = out[items.index(3)]
        assert isinstance(failed, TaskFailed) and "injected failure on 3" in failed.reason
    assert ex.map(_square_or_fail, []) == [] and ex.map(_square_or_fail, [], on_done=seen.append) == []


@pytest.mark.parametrize("which", ["serial", "fork", "dask-local"])
def test_on_done_comes_while_the_other_tasks_still_run(which, request, tmp_path):
    """on_done is called as each item finishes, not once the map is over: the second task
    waits for a file that on_done creates when the first is done (a map that reported
    only at its end would leave it waiting out its 60 s, and it would answer "timed out")."""
    ex = _executor(which, request)
    marker = tmp_path / "first-done"
    items = [("first", str(marker)), ("gate", str(marker))]

    def on_done(k, r):
        if r == "first":
            marker.touch()
    assert ex.map(_gate, items, on_done=on_done) == ["first", "opened"]
