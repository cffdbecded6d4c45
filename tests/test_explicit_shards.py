"""The explicit engine's step checks sharded per mode (relcheck.obligations.explicit.shards):
on an executor whose tasks leave the process, each mode is a self-contained task (the
design's exact data, no solver state), and the merged result is the one-process result:
the same verdict, the same first counterexample (replayed), the same reasons; a failed
shard is unknown, never holds.  Run through pickle in this process (``Loopback``) and on
a LocalCluster.  Every test is bounded by an alarm (BOUND_S, tests/conftest.py); the cluster is closed by its fixture."""
import pickle
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.context import CheckContext, Options
from relcheck.obligations.explicit import explicit_acasr_step, explicit_acsr_step
from relcheck.runtime.executor import SerialExecutor, TaskFailed

HERE = Path(__file__).parent / "designs"
BOUND_S = 120       # per test (tests/conftest.py)


class Loopback(SerialExecutor):
    """Tasks, functions and results through pickle: the shard path, nothing inherited."""

    kind = "loopback"
    remote = True

    def __init__(self, fail_item=None):
        super().__init__()
        self.fail_item, self.sent = fail_item, 0

    def map(self, fn, items):
        items = [pickle.loads(pickle.dumps(i)) for i in items]
        self.sent += len(items)
        fn = pickle.loads(pickle.dumps(fn))
        out = [TaskFailed("task failed: RuntimeError: injected", "RuntimeError") if k == self.fail_item else fn(i)
               for k, i in enumerate(items)]
        return [pickle.loads(pickle.dumps(r)) for r in out]


def _paper(**c):
    d = load_design("mizoguchi-ushio-2016")
    rel = dict(d.relations)
    for role, kappa in c.items():
        rel[role] = replace(rel[role], kappa=kappa)
    return replace(d, relations=rel)


# (name, design, step, role, expected verdict)
CASES = [
    ("paper c holds", lambda: _paper(), explicit_acasr_step, "c", "holds"),
    ("paper c κ too small", lambda: _paper(c=F(4, 1000)), explicit_acasr_step, "c", "violated"),
    ("paper o holds", lambda: _paper(), explicit_acsr_step, "o", "holds"),
    ("paper o κ' too small", lambda: _paper(o=F(4, 100)), explicit_acsr_step, "o", "violated"),
    ("networked boost c (polygon, sampled)", lambda: load_design("dcdc-boost-networked"),
     explicit_acasr_step, "c", "holds"),
]


def _same(a, b):
    assert (a.verdict, a.reason, a.queries) == (b.verdict, b.reason, b.queries)
    assert (a.counterexample is None) == (b.counterexample is None)
    if a.counterexample is not None:
        assert a.counterexample.replayed and b.counterexample.replayed
        assert a.counterexample.data == b.counterexample.data
        assert a.counterexample.summary == b.counterexample.summary


@pytest.mark.parametrize("name,design,step,role,want", CASES, ids=[c[0] for c in CASES])
def test_mode_shards_decide_as_one_process(name, design, step, role, want):
    d = design()
    local = step(CheckContext(d, Options()), role)
    assert local.verdict == want
    ex = Loopback()
    shard = step(CheckContext(d, Options()), role, executor=ex)
    assert ex.sent == len(d.plant.modes) >= 2
    _same(local, shard)
    assert shard.details["shards"] == {"per": "mode", "tasks": len(d.plant.modes), "failed": 0}


@pytest.mark.parametrize("kappa,want", [(None, "holds"), (F(4, 1000), "violated")])
def test_a_failed_mode_shard_is_unknown_never_holds(kappa, want):
    """Mode 00's task fails.  Where the check holds, the result is unknown with the
    reason; where it is violated in a later mode, the replayed violation stands."""
    d = _paper() if kappa is None else _paper(c=kappa)
    local = explicit_acasr_step(CheckContext(d, Options()), "c")
    assert local.verdict == want
    r = explicit_acasr_step(CheckContext(d, Options()), "c", executor=Loopback(fail_item=0))
    assert r.details["shards"]["failed"] == 1
    if want == "holds":
        assert r.verdict == "unknown" and r.counterexample is None
        assert "mode 00: the shard failed (task failed: RuntimeError: injected)" in r.reason
    else:                 # never holds; a violation found in another mode is replayed
        assert r.verdict in ("violated", "unknown")
        assert r.verdict == "unknown" or r.counterexample.replayed


def test_one_mode_or_a_local_executor_does_not_shard():
    d = load_design("dcdc-boost")                     # one mode
    ex = Loopback()
    assert explicit_acasr_step(CheckContext(d, Options()), "c", executor=ex).verdict == "holds"
    assert ex.sent == 0
    r = explicit_acasr_step(CheckContext(_paper(), Options()), "c", executor=SerialExecutor())
    assert r.verdict == "holds" and "shards" not in r.details


def test_the_context_travels_without_its_executor():
    ctx = CheckContext(_paper(), Options())
    ctx.executor = Loopback()
    again = pickle.loads(pickle.dumps(ctx))
    assert again.executor is None and again.design == ctx.design


@pytest.mark.parametrize("kappa", [None, F(4, 1000)])
def test_mode_shards_on_a_local_cluster(local_dask, kappa):
    d = _paper() if kappa is None else _paper(c=kappa)
    local = explicit_acasr_step(CheckContext(d, Options()), "c")
    before = local_dask.tasks
    shard = explicit_acasr_step(CheckContext(d, Options()), "c", executor=local_dask)
    assert local_dask.tasks == before + len(d.plant.modes)
    _same(local, shard)
