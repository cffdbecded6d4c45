"""relcheck.runtime.forkserver_exit: the LocalCluster's forkserver leaves with os._exit
once its parent ends (after flushing its output), and the module does nothing anywhere
else."""
import os
import subprocess
import sys
import textwrap

import pytest

PROBE = """\
import atexit
print("probe preloaded")                 # stdout is a pipe here: buffered until a flush
atexit.register(lambda: open({mark!r}, "w").write("ran"))
open({loaded!r}, "w").close()
"""

FORKSERVER = """\
import multiprocessing as mp
import multiprocessing.forkserver as fs
import os
import time
mp.set_forkserver_preload({preload!r})
fs.ensure_running()
end = time.monotonic() + 60
while not os.path.exists({loaded!r}):    # the preload has run (nothing forked from it)
    assert time.monotonic() < end, "the forkserver did not preload the probe"
    time.sleep(0.01)
print("parent done", flush=True)
"""


def _forkserver_run(tmp_path, preload):
    """A fresh parent that starts a forkserver preloading ``preload`` and ends; returns the
    output read until every holder of the pipes (the forkserver too) has closed them."""
    mark, loaded = tmp_path / "probe-atexit-ran", tmp_path / "probe-loaded"
    for f in (mark, loaded):
        f.unlink(missing_ok=True)
    (tmp_path / "probe_preload.py").write_text(PROBE.format(mark=str(mark), loaded=str(loaded)))
    code = FORKSERVER.format(preload=preload, loaded=str(loaded))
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
