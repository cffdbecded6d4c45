"""The exact triangle bound for thm2 and thm4 sites and the probes beyond the band
(relcheck.obligations.triangle) never change a verdict: on satisfied and violated designs,
thm2.observer and thm4.closed-loop decide as the plain SMT route (the same verdict, and a
violation at the same place, since a proved site is never the first violated one), and
beyond the band a probe's counterexample is an exact replay that the SMT route confirms
by its own verdict."""
from dataclasses import replace
from fractions import Fraction as F
from pathlib import Path

import pytest

from relcheck.io.loader import load_design
from relcheck.obligations import thm2, thm4, triangle
from relcheck.obligations.context import Options

HERE = Path(__file__).parent / "designs"


def _rel(d, role, **kw):
    rel = dict(d.relations)
    rel[role] = replace(rel[role], **kw)
    return replace(d, relations=rel)


def _small():
    return load_design(HERE / "small_loop.toml")


DESIGNS = {
    "paper": lambda: load_design("mizoguchi-ushio-2016"),
    "quantized-inputs": lambda: load_design("quantized-inputs"),
    "certify-small": lambda: load_design(HERE / "cases" / "certify-small.toml"),
    "small-loop": _small,
    "o-kappa-tight": lambda: _rel(_small(), "o", kappa=F(1, 100)),          # thm2, thm4 violated
    "o-beta-small": lambda: _rel(_small(), "o", beta=F(2, 5)),              # violated at a later state
    "o-radius-decreasing": lambda: load_design(HERE / "pipeline" / "o-radius-decreasing.toml"),
}


@pytest.fixture(scope="module")
def certs():
    from relcheck.pipeline.certify import certify
    return {k: certify(f(), Options(), tightest=False, jobs=1) for k, f in DESIGNS.items()}


def _place(r, keys):
    if r.counterexample is None:
        return None
    return tuple(r.counterexample.data.get(k) for k in keys)


def _plain(monkeypatch):
    monkeypatch.setattr(thm4, "usable", lambda K, band: False)
    monkeypatch.setattr(thm2, "usable_observer", lambda obs, band: False)
    monkeypatch.setattr(thm4, "probe_thm4", lambda *a, **k: None)
    monkeypatch.setattr(thm2, "probe_thm2", lambda *a, **k: None)


@pytest.mark.parametrize("name", sorted(DESIGNS))
@pytest.mark.parametrize("band", [True, False])
def test_the_bound_and_the_probes_decide_as_smt(certs, monkeypatch, name, band):
    cert = certs[name]
    ctx, K = cert.ctx, cert.controller
    fast4 = thm4.thm4_closed_loop(ctx, K, band=band)
    fast2 = thm2.thm2_observer(ctx, K.observer, band=band)
    with monkeypatch.context() as m:
        _plain(m)
        slow4 = thm4.thm4_closed_loop(ctx, K, band=band)
        slow2 = thm2.thm2_observer(ctx, K.observer, band=band)
    assert fast4.verdict == slow4.verdict and fast2.verdict == slow2.verdict
    for r in (fast4, fast2):
        assert r.verdict != "violated" or r.counterexample.replayed
    if band:              # the first violated site in state order is the SMT route's
        assert _place(fast4, ("state", "mode", "edge")) == _place(slow4, ("state", "mode", "edge"))
        assert _place(fast2, ("observer_state", "o_input", "mode", "edge")) == \
            _place(slow2, ("observer_state", "o_input", "mode", "edge"))
        assert fast4.queries <= slow4.queries and fast2.queries <= slow2.queries


def test_the_bound_proves_sites_on_the_paper(certs):
    """Most of the paper's thm4 sites and some of its thm2 sites are proved without SMT."""
    cert = certs["paper"]
    ctx, K = cert.ctx, cert.controller
    enc4 = thm4._Encoder(ctx, K, True)
    assert isinstance(enc4.bound, triangle.SiteBound)
    sites4 = list(thm4._sites(enc4, range(len(K.states))))
    assert enc4.bound.proved > 10 * max(1, len(sites4))
    enc2 = thm2._Encoder(ctx, K.observer, True)
    sites2 = list(thm2._sites(enc2, range(len(K.observer.beliefs))))
    assert enc2.bound.proved > 0 and sites2


def test_the_bound_needs_unit_radii(certs):
    cert = certs["o-radius-decreasing"]
    assert not triangle.usable(cert.controller, True)
    assert not triangle.usable(certs["paper"].controller, False)


def test_a_cached_part_is_not_reused_for_a_map_with_a_larger_norm():
    """Two maps with the same image A x̂ + B u + c (here 0) but ‖A‖ = 1/2 and 3: the second
    must not take the first's cached part (it cannot stay in the band: 3 · ε1* > ε1*)."""
    from types import SimpleNamespace as NS
    from relcheck.encode.norms import Norm
    rm = NS(rel=NS(kappa=F(1, 10)), norm=Norm.of("inf", 1), plant=None)
    K = NS(c=rm, o=rm)
    img, x2, top = (F(0),), (F(0),), F(1)
    fresh = triangle.SiteBound(K, F(1, 2))
    assert fresh._part((F(3), img, F(0), rm), x2, top) is None
    primed = triangle.SiteBound(K, F(1, 2))
    assert primed._part((F(1, 2), img, F(0), rm), x2, top) is not None
    assert primed._part((F(3), img, F(0), rm), x2, top) is None
