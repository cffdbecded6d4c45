"""The sharded obligations (docs/distributed.md, "Sharded obligations"): thm2, thm4 and the
tightest-κ confirmation's symbolic step checks decided as self-contained shards give the
verdicts and counterexamples of the local fork path.

* the merge logic of relcheck.obligations.closed.solve_sites on scripted answers (no
  solver): waves, the per-edge second round of a merged unknown, the first counterexample
  in state order, a model that cannot be asked again, a failed task;
* conformance on real designs, satisfied and violated: the local path (serial, fork), the
  shard path in this process through pickle (``Loopback``: nothing inherited) and on a
  LocalCluster.  The two shard runs agree exactly (verdict, counterexample, reason,
  queries, the written scripts); the local and the shard path agree on the verdict and
  on where the first counterexample is (state, mode, edge, inputs; the solver's model
  may differ between an incremental session and a fresh one), and every
  counterexample's successor is recomputed here from the design's own map.

Every test is bounded by an alarm; the LocalCluster is closed by its fixture.
"""
import os
import pickle
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations import closed, thm2, thm4
from relcheck.obligations.context import CheckContext, Options
from relcheck.obligations.result import Counterexample
from relcheck.runtime.executor import ForkExecutor, SerialExecutor, ships_tasks
from relcheck.smt.task import SmtAnswer, SmtScopes
from relcheck.smt.text import Script

HERE = Path(__file__).parent / "designs"
BOUND_S = 120       # per test (tests/conftest.py)


class Loopback(SerialExecutor):
    """The serial executor as one whose tasks leave the process: every task, its function
    and its result go through pickle, so the obligations take their shard path here."""

    kind = "loopback"
    remote = True

    def map(self, fn, items):
        items = [pickle.loads(pickle.dumps(i)) for i in items]
        out = super().map(pickle.loads(pickle.dumps(fn)), items)
        return [pickle.loads(pickle.dumps(r)) for r in out]


# -------------------------------------------------------- the merge logic, scripted
class Scripted:
    """A solve step with answers by query name: ``status`` (default unsat) for the scopes
    of an SmtScopes, ``model`` (default sat, x = the query's name) for a stand-alone task
    that asks for a model, ``fail``: names whose task raises."""

    def __init__(self, status, model=None, fail=()):
        self.status, self.model, self.fail = status, model or {}, set(fail)

    def __call__(self, item):
        if isinstance(item, list):
            return [self(t) for t in item]
        names = item.names if isinstance(item, SmtScopes) else [item.name]
        if self.fail & set(names):
            raise RuntimeError(f"injected failure on {sorted(self.fail & set(names))[0]}")
        if isinstance(item, SmtScopes):
            return [SmtAnswer(n, self.status.get(n, "unsat"), {}, "timeout" if self.status.get(n) == "unknown" else "")
                    for n in names]
        st = self.model.get(item.name, "sat")
        return SmtAnswer(item.name, st, {"x": "1"} if st == "sat" else {}, "" if st == "sat" else "timeout")


class Driven(Loopback):
    """Loopback with every task's function replaced by a scripted one; ``sent`` records the
    names of the queries of every executor task, ``cancelled`` the dropped submissions."""

    jobs = 1

    def __init__(self, solve):
        self.solve, self.sent, self.cancelled = solve, [], 0

    def submit(self, fn, items):
        items = list(items)
        for it in items:
            for t in (it if isinstance(it, list) else [it]):
                self.sent.append(t.names if isinstance(t, SmtScopes) else t.name)
        done = super().submit(self.solve, items)
        ex = self

        class Handle:
            def result(self):
                return done.result()

            def cancel(self):
                ex.cancelled += 1
        return Handle()


def _sites(n, merge):
    """n sites s0..s{n-1} with edges e0, e1; a replay is a counterexample naming its site and edge."""
    def site(i):
        T0 = Script()
        T0.real("x")
        return closed.Site(T0, ["e0", "e1"], lambda T, it: "true",
                           lambda m, it, i=i: Counterexample({"site": i, "edge": it}, f"s{i}:{it}") if m.value("x") == 1 else None,
                           lambda its: ("x",), lambda its, i=i: f"s{i}:" + "+".join(its), merge=merge)
    return [site(i) for i in range(n)]


def _run(n, merge, status, model=None, fail=(), first_wave=None, monkeypatch=None):
    if first_wave is not None:
        monkeypatch.setattr(closed, "FIRST_WAVE", first_wave)
    ex = Driven(Scripted(status, model, fail))
    q, unknown, cex, scripts = closed.solve_sites(ex, _sites(n, merge), 1000, True)
    return q, unknown, cex.data if cex else None, scripts, ex


CASES = [
    # (id, merge, statuses, models, failing tasks, expected counterexample, expected unknown reasons)
    ("all-unsat", True, {}, {}, (), None, []),
    ("first-sat-in-order", True, {"s2:e0+e1": "sat", "s4:e0+e1": "sat"}, {}, (), {"site": 2, "edge": "e0"}, []),
    ("merged-unknown-then-edge-sat", True, {"s1:e0+e1": "unknown", "s1:e1": "sat", "s3:e0+e1": "sat"}, {}, (),
     {"site": 1, "edge": "e1"}, []),
    ("merged-unknown-edge-unknown", True, {"s1:e0+e1": "unknown", "s1:e0": "unknown", "s3:e0+e1": "sat"}, {}, (),
     {"site": 3, "edge": "e0"}, ["s1:e0: timeout after 1 s (timeout)"]),
    ("model-not-given-again", False, {"s0:e1": "sat", "s2:e0": "sat"}, {"s0:e1": "unknown"}, (),
     {"site": 2, "edge": "e0"}, ["s0:e1: satisfiable, but asked again for its model: unknown (timeout after 1 s (timeout))"]),
    ("failed-task", False, {}, {}, ("s1:e0",), None, None),
    ("unknown-after-the-counterexample-is-not-a-reason", False, {"s0:e0": "sat", "s1:e0": "unknown"}, {}, (),
     {"site": 0, "edge": "e0"}, []),
]


@pytest.mark.parametrize("case", CASES, ids=[c[0] for c in CASES])
def test_solve_sites_merges_answers_in_state_order(case):
    _, merge, status, model, fail, want_cex, want_unknown = case
    _, unknown, cex, _, _ = _run(6, merge, status, model, fail)
    assert cex == want_cex
    if want_unknown is None:             # the failed task: unknown with the exception, never holds
        assert cex is None and unknown
        assert all(u.startswith("s") and "task failed: RuntimeError: injected failure on s1:e0" in u for u in unknown)
    else:
        assert unknown == want_unknown


def test_waves_grow_and_stop_at_the_first_counterexample(monkeypatch):
    """With one site in the first wave: waves of 1, 2, 4, 8 sites; the counterexample at
    site 5 is found in the third wave, the fourth (already sent) is cancelled and no wave
    after it is sent."""
    q, unknown, cex, scripts, ex = _run(40, True, {"s5:e0+e1": "sat", "s20:e0+e1": "sat"}, first_wave=1,
                                        monkeypatch=monkeypatch)
    assert cex == {"site": 5, "edge": "e0"} and unknown == []
    scopes = [n for n in ex.sent if isinstance(n, list)]
    assert [s[0] for s in scopes] == [f"s{i}:e0+e1" for i in range(15)]      # waves 1+2+4+8 = 15 sites
    assert ex.cancelled == 1 and "s5:e0+e1" in ex.sent                       # the model asked for once
    assert q == 7 and len(scripts) == 7          # the waves looked at: 1 + 2 + 4 sites


# ------------------------------------------------------------- conformance, real designs
def _rel(d, role, **kw):
    return replace(d, relations={**d.relations, role: replace(d.relations[role], **kw)})


def _small():
    return load_design(HERE / "small_loop.toml")


DESIGNS = {
    "certify-small": lambda: load_design(HERE / "cases" / "certify-small.toml"),     # certified
    "small-loop": _small,                                                            # certified
    "o-kappa-tight": lambda: _rel(_small(), "o", kappa=F(1, 100)),                   # thm2, thm4 violated
    "o-beta-small": lambda: _rel(_small(), "o", beta=F(2, 5)),                       # violated at state 7
    "o-radius-decreasing": lambda: load_design(HERE / "pipeline" / "o-radius-decreasing.toml"),
}
EXPECTED = {   # (thm2, thm4) in the band; without the band both are violated on every design here
    "certify-small": ("holds", "holds"), "small-loop": ("holds", "holds"), "o-kappa-tight": ("violated", "violated"),
    "o-beta-small": ("violated", "violated"), "o-radius-decreasing": ("violated", "violated"),
}


@pytest.fixture(scope="module")
def certs():
    from relcheck.pipeline.certify import certify
    return {k: certify(f(), Options(keep_smt2=True), tightest=False, jobs=1) for k, f in DESIGNS.items()}


def _executors(request):
    out = {"serial": SerialExecutor(), "loopback": Loopback()}
    if hasattr(os, "fork"):
        out["fork"] = ForkExecutor(2)
    out["dask"] = request.getfixturevalue("local_dask")
    return out


WHERE = {"thm2.observer": ("observer_state", "o_input", "mode", "plant_input", "edge"),
         "thm4.closed-loop": ("state", "mode", "plant_input", "edge")}


def _recheck(cert, oid, band, cex):
    """The counterexample checked against the design's own data, not the checker's: ε in
    its range, and the successor x' = A ξ + B u + c of the edge's map."""
    d = cert.design
    c = cex.data
    xi, u = [F(v) for v in c["plant_state"]], [F(v) for v in c["plant_input"]]
    src, dst = c["edge"].split(" ")[0].split("→")
    maps = {e.map for e in d.plant.edges if e.source == src and e.target == dst}
    got = [F(v) for v in c["plant_successor"]]
    assert c["w"] is None and c["d"] is None
    assert any(got == [sum((F(a) * x for a, x in zip(row, xi)), F(0)) + sum((F(b) * v for b, v in zip(brow, u)), F(0))
                       + F((m.c or [0] * len(xi))[i]) for i, (row, brow) in enumerate(zip(m.A, m.B))]
               for m in (d.plant.maps[n] for n in maps)), (oid, c)
    K = cert.controller
    if oid == "thm2.observer":
        eps = F(c["epsilon"])
        assert eps >= d.relations["o"].kappa and (not band or eps <= K.eps2)
    else:
        e1, e2 = F(c["epsilon1"]), F(c["epsilon2"])
        assert e1 >= d.relations["c"].kappa and e2 >= d.relations["o"].kappa
        assert not band or (e1 <= K.eps1 and e2 <= K.eps2)
    assert cex.replayed


def _obligation(oid, cert, band, ex):
    if oid == "thm2.observer":
        return thm2.thm2_observer(cert.ctx, cert.controller.observer, band=band, executor=ex)
    return thm4.thm4_closed_loop(cert.ctx, cert.controller, band=band, executor=ex)


@pytest.mark.parametrize("design", list(DESIGNS))
@pytest.mark.parametrize("oid", ["thm2.observer", "thm4.closed-loop"])
@pytest.mark.parametrize("band", [True, False], ids=["band", "every-eps"])
def test_sharded_closed_loop_conforms(design, oid, band, certs, request):
    cert = certs[design]
    got = {name: _obligation(oid, cert, band, ex) for name, ex in _executors(request).items()}
    want = EXPECTED[design][0 if oid == "thm2.observer" else 1] if band else "violated"
    assert {k: r.verdict for k, r in got.items()} == dict.fromkeys(got, want)
    lb, dk = got["loopback"], got["dask"]
    # the shard runs: the same tasks, so the same answers, models and scripts
    assert (dk.counterexample.to_json() if dk.counterexample else None) == \
        (lb.counterexample.to_json() if lb.counterexample else None)
    assert (dk.reason, dk.queries, dk.smt2) == (lb.reason, lb.queries, lb.smt2)
    if want == "holds":        # every query decided: the same queries, written identically, as locally
        assert lb.queries == got["serial"].queries and lb.smt2 == got["serial"].smt2
        return
    for r in got.values():
        _recheck(cert, oid, band, r.counterexample)
    where = {k: tuple(str(r.counterexample.data[f]) for f in WHERE[oid]) for k, r in got.items()}
    assert len(set(where.values())) == 1, where      # the first counterexample in state order, everywhere


def test_the_shard_path_is_taken_only_off_this_process(certs, request, monkeypatch):
    """The fork executor keeps the inherited-state chunks (no shard task), the Dask one
    sends shards and runs nothing in its local pool (the triangle bound, which proves
    every site of this design in the client, is off here so that queries remain)."""
    monkeypatch.setattr(thm4, "usable", lambda K, band: False)
    cert = certs["small-loop"]
    dk = request.getfixturevalue("local_dask")
    assert not ships_tasks(SerialExecutor()) and not ships_tasks(ForkExecutor(2)) and ships_tasks(dk)
    before = dict(dk.describe())
    thm4.thm4_closed_loop(cert.ctx, cert.controller, executor=dk)
    after = dk.describe()
    assert after["tasks"] > before["tasks"] and after["local_tasks"] == before["local_tasks"]


def test_a_wave_boundary_keeps_the_first_counterexample(certs, monkeypatch):
    """One site per first wave: the counterexample at controller state 7 (o-beta-small)
    lies in a later wave than the first; it is the one of a single local run."""
    monkeypatch.setattr(closed, "FIRST_WAVE", 1)
    cert = certs["o-beta-small"]
    local = thm4.thm4_closed_loop(cert.ctx, cert.controller, executor=SerialExecutor())
    shard = thm4.thm4_closed_loop(cert.ctx, cert.controller, executor=Loopback())
    assert local.counterexample.data["state"] == shard.counterexample.data["state"] == 7
    assert shard.queries > 1


# ------------------------------------------------------------ the tightest confirmation
TIGHT = {"certify-small": lambda: load_design(HERE / "cases" / "certify-small.toml"),
         "kappa-small": lambda: load_design(HERE / "cases" / "kappa-small.toml")}


@pytest.mark.parametrize("design", list(TIGHT))
def test_tightest_confirmation_conforms(design, request):
    """tightest κ with its symbolic confirmations at κ* (holds) and just below (violated)
    as shards: the same parameters as locally."""
    from relcheck.obligations.tightest import tightest_parameters
    ctx = CheckContext(TIGHT[design](), Options())
    local = tightest_parameters(ctx)
    for name in ("loopback", "dask"):
        ex = Loopback() if name == "loopback" else request.getfixturevalue("local_dask")
        before = ex.tasks
        assert tightest_parameters(ctx, ex) == local, name
        assert ex.tasks > before
    assert all(p.get("confirmations", {}).get("below:symbolic") in (None, "violated") for p in local.values())
    assert any(p.get("confirmations") for p in local.values())


@pytest.mark.parametrize("role", ["c", "o"])
def test_sharded_step_check_at_and_below_the_tightest_kappa(role, request):
    """The symbolic step check at κ* holds and just below it is violated, with a replayed
    counterexample in the same family as locally, on every executor (certify-small)."""
    from relcheck.obligations import def2, def3
    from relcheck.obligations.tightest import _below, tightest_parameters
    ctx = CheckContext(load_design(HERE / "cases" / "certify-small.toml"), Options())
    step = def3.acasr_step if role == "c" else def2.acsr_step
    kstar = F(tightest_parameters(ctx)[role]["tightest_kappa"])
    runs = {name: (step(ctx, role, kappa=kstar, executor=ex), step(ctx, role, kappa=_below(kstar), executor=ex))
            for name, ex in (("local", None), ("loopback", Loopback()), ("dask", request.getfixturevalue("local_dask")))}
    for name, (at, below) in runs.items():
        assert (at.verdict, below.verdict) == ("holds", "violated"), name
        assert below.counterexample.replayed
        assert F(below.counterexample.data["epsilon"]) >= _below(kstar)
    fam = {k: (b.counterexample.data["mode"], str(b.counterexample.data.get("abstract_input", b.counterexample.data.get("plant_input"))))
           for k, (_, b) in runs.items()}
    assert len(set(fam.values())) == 1, fam
    assert runs["loopback"][1].counterexample.to_json() == runs["dask"][1].counterexample.to_json()


# ------------------------------------------------------------------- the whole pipeline
@pytest.mark.parametrize("design", ["certify-small", "o-kappa-tight"])
def test_certify_on_a_local_cluster_conforms(design, certs, request):
    """certify with the Dask executor (the relation obligations in the client, the
    tightest-κ confirmations, thm2 and thm4 as shards) gives every obligation's verdict,
    the tightest κ and the first counterexamples' places of the serial run."""
    from relcheck.pipeline.certify import certify
    dk = request.getfixturevalue("local_dask")
    d = DESIGNS[design]()
    serial = certify(d, Options(), jobs=1)
    before = dk.describe()
    cert = certify(d, Options(), jobs=2, executor=dk)
    after = dk.describe()
    assert after["tasks"] > before["tasks"] and after["local_tasks"] == before["local_tasks"]
    assert [(r.id, r.verdict) for r in cert.results] == [(r.id, r.verdict) for r in serial.results]
    assert (cert.verdict, cert.parameters) == (serial.verdict, serial.parameters)
    for oid in WHERE:
        a, b = serial.result(oid).counterexample, cert.result(oid).counterexample
        assert (a is None) == (b is None)
        if a is not None:
            assert [a.data[f] for f in WHERE[oid]] == [b.data[f] for f in WHERE[oid]]
    for key in ("thm4_every_epsilon", "thm2_every_epsilon"):
        assert (cert.extra.get(key) or {}).get("verdict") == (serial.extra.get(key) or {}).get("verdict")


class _RaiseAlways:
    """A solve step that raises on every executor task (a broken worker)."""

    def __init__(self, fn):
        self.fn = fn

    def __call__(self, item):
        raise RuntimeError("injected failure")


class Broken(Loopback):
    def map(self, fn, items):
        return super().map(_RaiseAlways(fn), items)


@pytest.mark.parametrize("kappa", ["claimed", "below"])
def test_a_failed_step_shard_is_unknown_never_holds(kappa):
    """Every shard of the c-step check fails: unknown with the task's reason, both where
    the check holds and where it is violated."""
    from relcheck.obligations import def3
    from relcheck.obligations.tightest import _below
    ctx = CheckContext(load_design(HERE / "cases" / "certify-small.toml"), Options())
    k = ctx.relation("c").rel.kappa
    k = k if kappa == "claimed" else _below(k) / 4
    assert def3.acasr_step(ctx, "c", kappa=k).verdict == ("holds" if kappa == "claimed" else "violated")
    r = def3.acasr_step(ctx, "c", kappa=k, executor=Broken())
    assert r.verdict == "unknown" and r.counterexample is None
    assert "task failed: RuntimeError: injected failure" in r.reason


def test_threaded_returns_or_raises_in_the_caller():
    from relcheck.runtime.executor import Threaded
    assert Threaded(lambda: 6 * 7).result() == 42
    with pytest.raises(ZeroDivisionError):
        Threaded(lambda: 1 / 0).result()
