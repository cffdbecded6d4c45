"""Shared fixtures: certifications are expensive, so each is computed once per session."""
import signal
from pathlib import Path

import pytest

DESIGNS = Path(__file__).parent / "designs"


@pytest.fixture(scope="session")
def small_loop_design():
    from relcheck.io.loader import load_design
    return load_design(str(DESIGNS / "small_loop.toml"))


@pytest.fixture(scope="session")
def small_loop_cert(small_loop_design):
    from relcheck.pipeline.certify import certify
    return certify(small_loop_design, tightest=False)


@pytest.fixture(scope="session")
def paper_cert():
    """The embedded paper design, certified once (about a minute)."""
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    return certify(load_design(), tightest=True)


@pytest.fixture(scope="session")
def small_cert():
    """tests/designs/cases/certify-small.toml certified in one process (no tightest κ)."""
    from relcheck.pipeline.certify import certify
    from relcheck.io.loader import load_design
    return certify(load_design(DESIGNS / "cases" / "certify-small.toml"), tightest=False, jobs=1)


@pytest.fixture
def fresh_python():
    """Run Python ``code`` in a fresh interpreter (nothing imported, no forkserver, no
    cluster yet) that prints ``ok`` as its last line once its own assertions held; fail
    with its stderr otherwise."""
    import subprocess
    import sys

    def run(code: str, timeout: float = 80) -> None:
        p = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=timeout)
        assert p.returncode == 0 and p.stdout.strip().splitlines()[-1:] == ["ok"], p.stderr[-3000:]
    return run


@pytest.fixture(scope="module")
def local_dask():
    """A LocalCluster of 2 worker processes (the Dask executor), closed after the module."""
    pytest.importorskip("distributed")
    from relcheck.runtime.executor import make_executor
    ex = make_executor(2, kind="dask")
    try:
        yield ex
    finally:
        ex.close()


@pytest.fixture(autouse=True)
def _module_deadline(request):
    """A module that sets ``BOUND_S`` has each of its tests end within that many seconds (an
    alarm raises in the main thread; the executors wait in short slices, so it gets
    through)."""
    seconds = getattr(request.module, "BOUND_S", None)
    if not seconds:
        yield
        return

    def expired(signum, frame):
        raise TimeoutError(f"the test ran longer than {seconds} s")
    old = signal.signal(signal.SIGALRM, expired)
    signal.alarm(seconds)
    yield
    signal.alarm(0)
    signal.signal(signal.SIGALRM, old)
