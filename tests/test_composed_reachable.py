"""S_C = Ŝ_C ×_R̂C Ŝ's reachable part (relcheck.obligations.thm1.composed_reachable)
against a direct search over Def. 4, also with Ŝ_C transitions that r̂ does not have."""
from __future__ import annotations

import numpy as np
import pytest

from relcheck.io.loader import load_design
from relcheck.obligations.thm1 import composed_reachable
from relcheck.synthesis.automaton import ControllerAutomaton
from relcheck.synthesis.fixpoints import build_sc, synthesize_spec
from relcheck.systems.abstraction import build_abstraction


def _direct(sc, grid):
    S, C = grid.system, sc.system()
    X0 = {int(x) for x in S.initial}
    init = [i for i in sc.initial if sc.states[i] in X0]
    seen, stack, pairs = set(init), list(init), {}
    while stack:
        i = stack.pop()
        x = sc.states[i]
        m, cell = divmod(x, grid.ncells)
        for v in C.enabled(i):
            u = sc.base_input(i, v)
            post = set(S.post(x, u).tolist())
            succ = [int(j) for j in C.post(i, v) if sc.states[int(j)] in post]
            if succ:
                pairs.setdefault((m, u), set()).add(cell)
            for j in succ:
                if j not in seen:
                    seen.add(j)
                    stack.append(j)
    return sorted({sc.states[i] for i in init}), pairs, len(seen)


def _compare(sc, grid):
    init, pairs, n = composed_reachable(sc, grid)
    d_init, d_pairs, d_n = _direct(sc, grid)
    assert init == d_init and n == d_n
    assert {k: set(np.flatnonzero(v).tolist()) for k, v in pairs.items()} == d_pairs


@pytest.mark.parametrize("name", ["mizoguchi-ushio-2016", "quantized-inputs"])
def test_synthesised(name):
    d = load_design(name)
    g = build_abstraction(d, d.relations["c"].abstraction)
    _compare(build_sc(g, synthesize_spec(g, d.controller.specification)), g)


@pytest.mark.parametrize("seed", range(5))
def test_with_transitions_outside_r_hat(seed):
    d = load_design()
    g = build_abstraction(d, d.relations["c"].abstraction)
    sc = build_sc(g, synthesize_spec(g, d.controller.specification))
    rng = np.random.default_rng(seed)
    extra = np.stack([rng.integers(0, sc.n_states, 300), rng.integers(0, sc.n_inputs, 300),
                      rng.integers(0, sc.n_states, 300)], axis=1)
    drop = rng.random(len(sc.transitions)) < 0.2           # and some transitions removed
    t = np.concatenate([sc.transitions[~drop], extra])
    bent = ControllerAutomaton(sc.states, sc.initial, sc.inputs, t, labels=sc.labels)
    _compare(bent, g)


@pytest.mark.parametrize("seed", range(10))
def test_reachable_mask_routes_agree(seed, monkeypatch):
    """The small-graph search and scipy's breadth-first order give the same mask."""
    from relcheck.systems import finite
    rng = np.random.default_rng(seed)
    n, m = int(rng.integers(1, 300)), int(rng.integers(0, 900))
    src, dst = rng.integers(0, n, m), rng.integers(0, n, m)
    init = rng.integers(0, n, int(rng.integers(1, 4)))
    small = finite.reachable_mask(n, src, dst, init) if "scipy.sparse" not in __import__("sys").modules else \
        finite._search(n, src.astype(np.int64), dst.astype(np.int64), np.unique(init), np.zeros(n, dtype=bool))
    monkeypatch.setattr(finite, "_SCIPY_SEARCH_FROM", 0)
    assert np.array_equal(finite.reachable_mask(n, src, dst, init), small)
    seen, stack = set(init.tolist()), list(init.tolist())      # and a plain search
    while stack:
        x = stack.pop()
        for y in dst[src == x].tolist():
            if y not in seen:
                seen.add(y)
                stack.append(y)
    assert set(np.flatnonzero(small).tolist()) == seen
