"""relcheck.runtime.forkserver_exit: the LocalCluster's forkserver leaves with os._exit
once its parent ends (after flushing its output); the processes forked from it keep their
exit status, a crashed forkserver exits as usual, and the module does nothing anywhere
else (a forkserver's child included)."""
import os
import subprocess
import sys
import textwrap

import pytest

PROBE = """\
import atexit
import os
import sys
print("probe preloaded")                 # stdout is a pipe here: buffered until a flush
atexit.register(lambda: open({mark!r}, "w").write("ran"))
open({loaded!r}, "w").close()


def child_imports_it():
    # a process forked from the forkserver imports the module itself: not armed there
    import relcheck.runtime.forkserver_exit as m
    sys.exit(7 if not m.ARMED else 8)


def grandchild_runs_the_exit_handlers():
    # a process forked from a worker runs the exit handlers it inherited (as Python 3.13's
    # fork children do): the forkserver's handler must leave its exit status alone
    pid = os.fork()
    if pid == 0:
        atexit._run_exitfuncs()
        os._exit(5)
    sys.exit(os.waitstatus_to_exitcode(os.waitpid(pid, 0)[1]) + 10)
"""

FORKSERVER = """\
import multiprocessing as mp
import multiprocessing.forkserver as fs
import os
mp.set_forkserver_preload({preload!r})
fs.ensure_running()
# the forkserver serves a fork only once its preload has run; this child leaves with
# os._exit at once, so it does not flush the copy of the probe's buffered line it inherits
p = mp.get_context("forkserver").Process(target=os._exit, args=(0,))
p.start()
p.join()
assert p.exitcode == 0 and os.path.exists({loaded!r}), (p.exitcode, "the forkserver did not preload the probe")
target = {target!r}
if target:
    import probe_preload
    p = mp.get_context("forkserver").Process(target=getattr(probe_preload, target))
    p.start()
    p.join()
    print("child exit code", p.exitcode, flush=True)
print("parent done", flush=True)
"""


def _forkserver_run(tmp_path, preload, target=""):
    """A fresh parent that starts a forkserver preloading ``preload`` and ends; returns the
    output read until every holder of the pipes (the forkserver too) has closed them."""
    mark, loaded = tmp_path / "probe-atexit-ran", tmp_path / "probe-loaded"
    for f in (mark, loaded):
        f.unlink(missing_ok=True)
    (tmp_path / "probe_preload.py").write_text(PROBE.format(mark=str(mark), loaded=str(loaded)))
    code = FORKSERVER.format(preload=preload, loaded=str(loaded), target=target)
    # on PYTHONPATH: Python 3.11's forkserver ignores the parent's sys.path
    # without PYTHONUNBUFFERED: the forkserver's stdout, a pipe, is buffered as by default
    env = {k: v for k, v in os.environ.items() if k != "PYTHONUNBUFFERED"}
    env["PYTHONPATH"] = os.pathsep.join([str(tmp_path), *filter(None, [os.environ.get("PYTHONPATH")])])
    p = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=120, env=env)
    assert p.returncode == 0, p.stderr[-3000:]
    return p.stdout, mark.exists()


@pytest.mark.skipif("forkserver" not in __import__("multiprocessing").get_all_start_methods(),
                    reason="no forkserver on this platform")
def test_the_forkserver_leaves_through_it_after_flushing_its_output(tmp_path):
    # without it (the control): the forkserver's ordinary exit runs the probe's handler
    out, ran = _forkserver_run(tmp_path, ["probe_preload"])
    assert out.count("probe preloaded") == 1 and ran
    # with it last in the preload: its handler runs first and leaves at once, so the probe's
    # handler (registered before) never runs; the probe's buffered line was flushed first
    out, ran = _forkserver_run(tmp_path, ["probe_preload", "relcheck.runtime.forkserver_exit"])
    assert out.count("probe preloaded") == 1 and "parent done" in out
    assert not ran


@pytest.mark.skipif("forkserver" not in __import__("multiprocessing").get_all_start_methods(),
                    reason="no forkserver on this platform")
def test_the_processes_forked_from_the_forkserver_keep_their_exit_status(tmp_path):
    # a child of a forkserver that did not preload it imports it: not armed, status kept
    out, _ = _forkserver_run(tmp_path, ["probe_preload"], target="child_imports_it")
    assert "child exit code 7" in out, out
    # a grandchild of a forkserver that preloaded it runs the inherited handler: status kept
    out, _ = _forkserver_run(tmp_path, ["probe_preload", "relcheck.runtime.forkserver_exit"],
                               target="grandchild_runs_the_exit_handlers")
    assert "child exit code 15" in out, out


@pytest.mark.parametrize("crashed", [False, True])
def test_after_an_exception_the_forkserver_exits_as_usual(crashed):
    # _leave in "the forkserver" (this pid): after a clean SystemExit it leaves with status
    # 0 at once; after an unhandled exception (sys.last_value set) it returns, so that the
    # rest of the exit runs and the status stays the interpreter's
    code = textwrap.dedent(f"""\
        import sys
        import relcheck.runtime.forkserver_exit as m
        m._FORKSERVER_PID = __import__("os").getpid()
        if {crashed}:
            sys.last_value = RuntimeError("the forkserver's loop raised")
        m._leave()
        print("returned", flush=True)
        sys.exit(1)
        """)
    p = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=60)
    assert (p.returncode, p.stdout.strip()) == ((1, "returned") if crashed else (0, "")), p.stderr[-3000:]


def test_imported_anywhere_else_it_does_nothing():
    from relcheck.runtime import forkserver_exit
    assert forkserver_exit.ARMED is False
    # a process that imports it keeps its own exit status and its other exit handlers
    code = textwrap.dedent("""\
        import atexit, sys
        atexit.register(lambda: print("handler ran", flush=True))
        import relcheck.runtime.forkserver_exit as m
        assert m.ARMED is False
        sys.exit(3)
        """)
    p = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True, text=True, timeout=60)
    assert p.returncode == 3 and p.stdout.strip() == "handler ran", p.stderr[-3000:]


def test_it_is_the_last_module_the_local_clusters_forkserver_preloads():
    pytest.importorskip("distributed")
    from relcheck.runtime.dask_executor import PRELOAD
    assert PRELOAD[-1] == "relcheck.runtime.forkserver_exit"
