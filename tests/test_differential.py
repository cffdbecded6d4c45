"""Differential tests: the symbolic engine (def2 / def3: SMT over the lattice) and the
explicit engine (explicit: exact per cell) agree on random small affine designs
(tests/designs/gen.py), every violation replays, and the explicit closed-form tightest κ is
confirmed by the symbolic engine (holds at κ*, violated just below it).

A verdict *unknown* of either engine (a solver timeout) is not compared.  The default run
draws ~150 designs (∞- and 1-norms) and a fixed table of small 2-norm designs; ``-m slow``
runs thousands (about 30 minutes on 2 cores).
"""
from __future__ import annotations

import sys
from fractions import Fraction as F
from pathlib import Path

import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

sys.path.insert(0, str(Path(__file__).parent))
from designs.gen import random_design  # noqa: E402

from relcheck.obligations import explicit as ex  # noqa: E402
from relcheck.obligations.def2 import acsr_step  # noqa: E402
from relcheck.obligations.def3 import acasr_step  # noqa: E402
from relcheck.obligations.context import CheckContext, Options  # noqa: E402

ENGINES = {"c": (acasr_step, ex.explicit_acasr_step), "o": (acsr_step, ex.explicit_acsr_step)}
TINY = F(1, 10 ** 9)


def _replayed(res):
    if res.verdict == "violated":
        assert res.counterexample is not None and res.counterexample.replayed, res.id


def compare(seed: int, *, norms=None, max_cells=400, timeout_s=3.0, tightest=True, eps_max=False, **gen):
    """Run both engines on ``random_design(seed)``; assert agreement; return the verdicts."""
    design = random_design(seed, norms=norms, max_cells=max_cells, **gen)
    ctx = CheckContext(design, Options(timeout_s=timeout_s))
    out = {}
    for role, (sym, exp) in ENGINES.items():
        kw = {}
        if eps_max:
            rel = design.relations[role]
            kw["eps_max"] = rel.kappa * 3
        e = exp(ctx, role, **kw)
        s = sym(ctx, role, **kw)
        _replayed(e)
        _replayed(s)
        out[role] = (s.verdict, e.verdict)
        if "unknown" not in (e.verdict, s.verdict):
            assert e.verdict == s.verdict, (
                f"seed {seed}, role {role}: symbolic {s.verdict}, explicit {e.verdict}\n"
                f"symbolic: {s.counterexample and s.counterexample.summary}\n"
                f"explicit: {e.counterexample and e.counterexample.summary}")
        if not tightest or design.relations[role].norm != "inf":
            continue
        try:
            kstar, attained, _ = ex.explicit_tightest_kappa(ctx, role)
        except ex.ExplicitUnsupported:
            continue
        if kstar is None:
            # no κ works for the claimed β: in particular the claim is violated
            assert e.verdict == "violated", (seed, role)
            continue
        assert attained
        at = sym(ctx, role, kappa=kstar)
        assert at.verdict in ("holds", "unknown"), (seed, role, kstar, at.counterexample and at.counterexample.summary)
        assert exp(ctx, role, kappa=kstar).verdict == "holds", (seed, role, kstar)
        if kstar > 0:
            below = sym(ctx, role, kappa=kstar - TINY)
            _replayed(below)
            assert below.verdict in ("violated", "unknown"), (seed, role, kstar)
            assert exp(ctx, role, kappa=kstar - TINY).verdict == "violated", (seed, role, kstar)
        if e.verdict != "unknown":
            assert (e.verdict == "holds") == (design.relations[role].kappa >= kstar), (seed, role, kstar)
    return out


DEFAULT_NORMS = ("inf",) * 8 + ("1",) * 2


@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
@example(seed=2)           # pairs matching (several candidates) for both relations, drop
@example(seed=6)           # two maps into one target mode, disturbance, pairs, 1-norm
@example(seed=11)          # two maps into one target mode, disturbance
@example(seed=26)          # 3-D, nearest matching, drop
def test_engines_agree(seed):
    compare(seed, norms=DEFAULT_NORMS)


# the symbolic 2-norm queries (nonlinear, with integer lattice variables) often time out, so
# the default run compares a fixed table of small 2-norm designs on which both engines
# decide quickly (holds and violated for both relations); -m slow draws random ones
TWO_NORM_SEEDS = (1, 2, 3, 4, 5, 6, 8, 10, 14, 15, 18, 19)


@pytest.mark.parametrize("seed", TWO_NORM_SEEDS)
def test_engines_agree_two_norm_small(seed):
    out = compare(seed, norms=("2",), max_cells=30, timeout_s=5.0, tightest=False, dims=(1, 2))
    assert all("unknown" not in v for v in out.values()), out


@pytest.mark.slow
@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_engines_agree_two_norm_many(seed):
    compare(seed, norms=("2",), max_cells=60, timeout_s=2.0, tightest=False, dims=(1, 2))


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_engines_agree_bounded_epsilon(seed):
    compare(seed, norms=DEFAULT_NORMS, tightest=False, eps_max=True)


@pytest.mark.slow
@settings(max_examples=2000, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_engines_agree_many(seed):
    compare(seed, norms=DEFAULT_NORMS, timeout_s=5.0)


@pytest.mark.slow
@settings(max_examples=500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
def test_engines_agree_many_bounded_epsilon(seed):
    compare(seed, norms=DEFAULT_NORMS, timeout_s=5.0, tightest=False, eps_max=True)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(seed=st.integers(0, 2 ** 32 - 1))
@example(seed=2)
@example(seed=6)
@example(seed=26)
@example(seed=103)         # holds over several (mode, input) families: the shared solver's scopes
@example(seed=108)
def test_encodings_agree(seed):
    """The step queries split below (mode, input) or not (docs/semantics.md §2.5): one
    verdict, the explicit engine's."""
    design = random_design(seed, norms=DEFAULT_NORMS, max_cells=300)
    for role, (sym, exp) in ENGINES.items():
        e = exp(CheckContext(design, Options(timeout_s=3.0)), role).verdict
        seen = {}
        for split in ("auto", True, False):
            r = sym(CheckContext(design, Options(timeout_s=3.0, decompose=split)), role)
            _replayed(r)
            seen[split] = r.verdict
        decided = {v for v in seen.values() if v != "unknown"}
        if e != "unknown":
            decided.add(e)
        assert len(decided) == 1, (seed, role, e, seen)     # one verdict, and some run decided it


def test_generator_is_reproducible_and_varied():
    a, b = random_design(7), random_design(7)
    assert a == b
    shapes = set()
    for seed in range(60):
        d = random_design(seed)
        assert all(d.plant.edges_from(m) for m in d.plant.modes)
        for name, g in d.abstractions.items():
            from relcheck.model.lattice import Lattice
            assert Lattice.of(g).size <= 400
        shapes.add((d.plant.n, d.relations["c"].norm, d.relations["c"].matching.kind,
                    d.abstractions["c"].out_of_domain))
    assert {n for n, *_ in shapes} == {1, 2, 3}
    assert {"identity", "pairs", "nearest"} <= {k for _, _, k, _ in shapes}
    assert {"block", "drop"} <= {o for *_, o in shapes}
