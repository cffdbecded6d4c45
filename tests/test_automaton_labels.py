"""Ŝ_C's lazy grid labels and its transition de-duplication agree with the direct routes
(relcheck.synthesis.automaton.GridLabels, _sorted_unique_rows)."""
from __future__ import annotations

import numpy as np
import pytest

from relcheck.io.loader import load_design
from relcheck.model.numbers import to_json_number
from relcheck.synthesis.automaton import GridLabels, _sorted_unique_rows
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
from relcheck.systems.abstraction import build_abstraction


@pytest.mark.parametrize("seed", range(20))
def test_unique_rows_match_numpy(seed):
    rng = np.random.default_rng(seed)
    n, m, k = int(rng.integers(1, 60)), int(rng.integers(1, 6)), int(rng.integers(1, 400))
    t = np.stack([rng.integers(0, n, k), rng.integers(0, m, k), rng.integers(0, n, k)], axis=1)
    assert np.array_equal(_sorted_unique_rows(t, n, m), np.unique(t, axis=0))
    bad = t.copy()
    bad[0, 2] = n + 3                      # out of range: the generic route, same answer
    assert np.array_equal(_sorted_unique_rows(bad, n, m), np.unique(bad, axis=0))


@pytest.fixture(scope="module")
def paper_sc():
    d = load_design()
    g = build_abstraction(d, d.relations["c"].abstraction)
    return g, build_sc(g, synthesize_spec(g, d.controller.specification))


def test_grid_labels_are_the_exact_points(paper_sc):
    g, sc = paper_sc
    assert isinstance(sc.labels, GridLabels) and len(sc.labels) == sc.n_states > 0
    for i in range(0, sc.n_states, max(1, sc.n_states // 50)):
        mode, k = g.state_of(sc.states[i])
        assert sc.labels[i] == (mode, g.lattice.point(k))
    direct = [{"mode": m, "point": [to_json_number(x) for x in p]} for m, p in list(sc.labels)]
    assert sc.labels.json_states() == direct
    assert sc.to_json()["states"] == direct


def test_reachable_part_keeps_the_labels(paper_sc):
    g, sc = paper_sc
    sub = sc.reachable_part()
    assert [sub.labels[i] for i in range(sub.n_states)] == [g_label(g, s) for s in sub.states]


def g_label(g, sid):
    mode, k = g.state_of(sid)
    return mode, g.lattice.point(k)
