"""The relation obligations as one task on a Dask cluster (relcheck.pipeline.relations),
the executor's background start (tasks sent while the LocalCluster starts, from two
threads), sub-tasks sent from inside a task (relcheck.runtime.dask_executor.from_task)
and the LocalCluster's worker settings.

Every test is bounded (an alarm per test, tests/conftest.py) and closes what it starts.
"""
import os
import threading
from pathlib import Path

import pytest

distributed = pytest.importorskip("distributed")

from relcheck.io.loader import load_design  # noqa: E402
from relcheck.obligations.context import CheckContext, Options  # noqa: E402
from relcheck.pipeline.certify import Certification  # noqa: E402
from relcheck.pipeline.relations import Relations  # noqa: E402
from relcheck.runtime.executor import TaskFailed, make_executor  # noqa: E402
from waiting import until  # noqa: E402

CASES = Path(__file__).parent / "designs" / "cases"
BOUND_S = 90          # per test (tests/conftest.py)


def _cert(name):
    d = load_design(name)
    return Certification(d, CheckContext(d, Options()))


def _joined(cert, executor, jobs=1):
    rel = Relations(cert, True, jobs, lambda *a, **k: None, executor)
    rel.join()
    return [(r.id, r.verdict, r.counterexample is not None) for r in cert.results], cert.parameters


@pytest.mark.parametrize("name", [str(CASES / "certify-small.toml"), "mizoguchi-ushio-2016"])
def test_the_relations_task_agrees_with_this_process(local_dask, name):
    """The same verdicts, counterexamples and tightest κ as the serial run here."""
    here = _joined(_cert(name), None)
    before = local_dask.tasks
    there = _joined(_cert(name), local_dask)
    assert there == here
    assert dict(here[1]) and {r: p.get("tightest_kappa") for r, p in there[1].items()} == \
        {r: p.get("tightest_kappa") for r, p in here[1].items()}
    assert local_dask.tasks == before + 1        # one task (no sub-task: no explicit mode shards here)


class _Raising:
    """An executor whose tasks raise in the worker (an injected bug there)."""

    remote = True

    def __init__(self, ex):
        self.ex, self.kind, self.jobs, self.tasks = ex, ex.kind, ex.jobs, 0

    def submit(self, fn, items):
        return self.ex.submit(_Boom(fn), items)


class _Boom:
    def __init__(self, fn):
        self.fn = fn

    def __call__(self, item):
        raise RuntimeError(f"injected failure in {self.fn.__name__}")


def test_a_relations_task_that_raises_makes_every_relation_obligation_unknown(local_dask):
    cert = _cert(str(CASES / "certify-small.toml"))
    got, params = _joined(cert, _Raising(local_dask))
    ids = [i for i, _, _ in _joined(_cert(str(CASES / "certify-small.toml")), None)[0]]
    assert [i for i, _, _ in got] == ids and {v for _, v, _ in got} == {"unknown"} and params == {}
    for r in cert.results:
        assert r.reason.startswith("the relation obligations' task failed: RuntimeError: injected failure in "
                                   "relations_task"), r.reason
        assert r.statement                     # the row's statement, as when it runs


def _plus_one(x):
    return x + 1


def _fails_on_three(x):
    if x == 3:
        raise ValueError("three")
    return x


def _fan_out(n):
    """A task that sends sub-tasks on its own cluster and gathers them."""
    from relcheck.runtime.dask_executor import from_task
    with from_task() as ex:
        ok = ex.map(_plus_one, range(n))
        mixed = ex.map(_fails_on_three, range(5))
        return ok, [(type(m).__name__, str(m)) if isinstance(m, TaskFailed) else m for m in mixed], ex.tasks, ex.jobs


def test_a_task_sends_sub_tasks_on_its_own_cluster(local_dask):
    ok, mixed, sent, jobs = local_dask.map(_fan_out, [4])[0]
    assert ok == [1, 2, 3, 4] and sent == 9 and jobs == 2
    assert mixed[:3] == [0, 1, 2] and mixed[4] == 4
    assert mixed[3][0] == "TaskFailed" and "ValueError: three" in mixed[3][1]


def test_tasks_sent_while_the_cluster_starts_do_not_wait_for_it():
    """submit() during a background start queues the tasks with the starting thread and
    returns without waiting (the client is not there yet); result() gets them."""
    with make_executor(2, kind="dask") as ex:
        ex.start(wait=False)
        h = ex.submit(_plus_one, [1, 2, 3])
        assert ex.client is None and ex.tasks == 3
        assert h.sent.wait(timeout=60)          # sent by the starting thread; this one never joined it
        assert h.result() == [2, 3, 4]
        assert {f.client.id for f in h.futures} == {h.client.id}
    # the start was joined only by close(): the report still names the cluster
    d = ex.describe()
    assert d["scheduler"].startswith("tcp://127.0.0.1:") and d["workers"] == 2 and d["tasks"] == 3


def test_two_threads_sending_during_the_start_share_one_cluster():
    """certify's thm2 (a thread) and thm4 (the main thread) send while the LocalCluster
    starts: one cluster, one client, every task answered (a race once started a second
    LocalCluster, and gathering then failed)."""
    with make_executor(2, kind="dask") as ex:
        ex.start(wait=False)
        out, barrier = {}, threading.Barrier(2)

        def send(tag):
            barrier.wait(timeout=30)
            h = ex.submit(_plus_one, range(4))
            out[tag] = (h.result(), {f.client.id for f in h.futures})
        th = threading.Thread(target=send, args=("thread",), daemon=True)
        th.start()
        send("main")
        th.join(timeout=60)
        assert not th.is_alive()
        clients = out["main"][1] | out["thread"][1]
        assert out["main"][0] == out["thread"][0] == [1, 2, 3, 4]
        assert clients == {ex.client.id} and ex.tasks == 8
        assert len(ex.client.scheduler_info(n_workers=-1)["workers"]) == 2


def _settings(_):
    import dask
    from relcheck.runtime.dask_executor import WORKER_SETTINGS
    return {k: dask.config.get(k) for k in WORKER_SETTINGS}


def test_local_cluster_workers_run_without_monitoring_and_the_settings_are_restored():
    """The LocalCluster's workers run with distributed's profiler off and its monitors at
    their slow rates (dask_executor.WORKER_SETTINGS), started now or in the background,
    forked from the forkserver either way; the process's own settings are back once the
    executor is closed."""
    import dask
    from relcheck.runtime.dask_executor import WORKER_SETTINGS
    assert WORKER_SETTINGS["distributed.worker.profile.enabled"] is False
    before = {k: dask.config.get(k) for k in WORKER_SETTINGS}     # (another module's cluster may be open)
    import multiprocessing.forkserver as fs
    import psutil
    for wait in (True, False):
        with make_executor(2, kind="dask") as ex:
            ex.start(wait=wait)
            assert ex.map(_settings, [0, 1]) == [WORKER_SETTINGS, WORKER_SETTINGS]
            # started now or in the background, the workers are forked from the preloaded forkserver
            parents = {psutil.Process(w).ppid() for w in ex.client.run(os.getpid).values()}
            assert parents == {fs._forkserver._forkserver_pid}
        assert {k: dask.config.get(k) for k in WORKER_SETTINGS} == before


def test_executors_one_after_another_in_a_fresh_process(fresh_python):
    """The first executor of a process imports distributed under its settings; closing it
    keeps distributed's defaults (the next one starts) and puts its own settings back to
    them."""
    code = ("import dask\n"
            "from relcheck.runtime.executor import make_executor\n"
            "from relcheck.runtime.dask_executor import WORKER_SETTINGS\n"
            "if __name__ == '__main__':\n"
            "    for wait in (True, False, True):\n"
            "        with make_executor(1, kind='dask') as ex:\n"
            "            ex.start(wait=wait)\n"
            "            assert ex.map(abs, [-2]) == [2]\n"
            "        defaults = dask.config.merge(*dask.config.defaults)       # distributed's own\n"
            "        expect = {k: dask.config.get(k, config=defaults) for k in WORKER_SETTINGS}\n"
            "        assert expect != WORKER_SETTINGS and expect['distributed.admin.tick.interval'] == '20ms'\n"
            "        back = {k: dask.config.get(k) for k in WORKER_SETTINGS}\n"
            "        assert back == expect, back\n"
            "    print('ok')\n")
    fresh_python(code)


def test_prepare_imports_distributed_and_starts_the_forkserver_and_nothing_else(fresh_python):
    """DaskExecutor.prepare (certify calls it first, before its figure worker's fork):
    distributed imported and the forkserver running, in a fresh process, with no new
    thread and no cluster started; off the main thread it does nothing; the cluster started
    afterwards forks its workers from that forkserver and runs tasks."""
    code = ("import sys, threading\n"
            "import multiprocessing.forkserver as fs\n"
            "from relcheck.runtime.executor import make_executor\n"
            "if __name__ == '__main__':\n"
            "    with make_executor(2, kind='dask') as ex:\n"
            "        threads = set(threading.enumerate())\n"
            "        t = threading.Thread(target=ex.prepare); t.start(); t.join()\n"
            "        assert 'distributed' not in sys.modules and fs._forkserver._forkserver_pid is None\n"
            "        ex.prepare()\n"
            "        pid = fs._forkserver._forkserver_pid\n"
            "        assert 'distributed' in sys.modules and pid is not None\n"
            "        assert set(threading.enumerate()) == threads and ex.client is None and ex.describe()['workers'] == 0\n"
            "        ex.prepare()                       # idempotent\n"
            "        assert fs._forkserver._forkserver_pid == pid\n"
            "        ex.start(wait=False)\n"
            "        assert ex.map(abs, [-1, -2, -3]) == [1, 2, 3]\n"
            "        import os, psutil\n"
            "        parents = {psutil.Process(w).ppid() for w in ex.client.run(os.getpid).values()}\n"
            "        assert parents == {pid}, (parents, pid)\n"
            "    print('ok')\n")
    fresh_python(code)


def _wait_for_file(path):
    """Return once ``path`` exists (the test creates it), "timed out" after 60 s."""
    return "went on" if until(lambda: os.path.exists(path)) else "timed out"


@pytest.mark.parametrize("progress", [False, True])
def test_a_cancelled_task_is_a_failed_item_not_an_error(local_dask, tmp_path, progress):
    """A task cancelled while the others run (a scheduler that restarted drops its tasks)
    comes back as a TaskFailed in its place, with and without on_done, and the others'
    results are there: the caller makes its item unknown instead of stopping."""
    from relcheck.runtime.executor import TaskFailed
    go = tmp_path / "go"
    pending = local_dask.submit(_wait_for_file, [str(go)] * 3)
    assert pending.sent.wait(60)
    pending.client.cancel([pending.futures[1]])
    go.touch()
    seen = []
    out = pending.result(lambda k, r: seen.append((k, r))) if progress else pending.result()
    assert out[0] == out[2] == "went on"
    assert isinstance(out[1], TaskFailed) and "cancelled" in out[1].reason
    assert (sorted(seen, key=lambda kr: kr[0]) == list(enumerate(out))) if progress else seen == []


# ------------------------------------------------- thm2 on the first observer states


def test_thm2_on_the_first_observer_states_as_a_task_agrees_with_this_process(local_dask, small_cert):
    """Step 2 on Dask: the worker builds the same observer from the design and decides
    thm2 on its states; with the states the controller adds, the same result as one process."""
    from relcheck.pipeline.output_feedback import output_feedback
    here = small_cert.result("thm2.observer")
    before = local_dask.tasks
    _, closed = output_feedback(small_cert.ctx, small_cert.sc, jobs=2, executor=local_dask)
    there = closed["thm2.observer"]
    assert (there.verdict, there.queries, there.reason) == (here.verdict, here.queries, here.reason)
    assert local_dask.tasks > before


def test_thm2_first_parts_failed_or_foreign_answers(small_cert):
    """A failed task is unknown with the reason; an answer from a worker whose observer
    is not this one's is not used: those states are decided here."""
    from relcheck.obligations.thm2 import thm2_result
    from relcheck.pipeline.output_feedback import _first_observer, _first_parts, _thm2_timed
    ctx = small_cert.ctx
    obs, fingerprint, _ = _first_observer(ctx)
    first = range(len(obs.beliefs))
    parts, _ = _first_parts([TaskFailed("injected", "RuntimeError")], fingerprint, ctx, obs, first, None)
    r = thm2_result(parts, 0.0)
    assert r.verdict == "unknown" and "a task failed: injected" in r.reason
    mine, _ = _thm2_timed(ctx, obs, first)
    forged = (fingerprint[::-1] + ((10 ** 6,),), [(0, ["forged"], None, [])], 0.0)     # another observer's answer
    parts, _ = _first_parts([forged], fingerprint, ctx, obs, first, None)
    assert [p[:3] for p in parts] == [p[:3] for p in mine] and all("forged" not in p[1] for p in parts)
    ok, _ = _first_parts([(fingerprint, [(0, ["theirs"], None, [])], 0.0)], fingerprint, ctx, obs, first, None)
    assert ok == [(0, ["theirs"], None, [])]        # the same observer: its answer is used
