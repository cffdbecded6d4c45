"""Random finite systems shaped like SCOTS v0.2's examples, built directly as arrays.

Each state is a point of a grid; for each input the successors are a small box of
neighbouring grid points around a displaced position (random local successors).  A pair
(x, u) any of whose successors falls outside the grid is disabled (no transitions), as
SCOTS does for posts that leave the state space.

* :func:`dcdc_like` -- 2-D grid, 2 inputs, boxes of 1 or 2 points per axis (≈ 2.96
  successors per pair).  At 800 × 799 = 639,200 states this has the size of SCOTS' DCDC
  abstraction (3.78·10⁶ transitions).  Game: invariance (safety) of an inner box.
* :func:`vehicle_like` -- 3-D grid (x, y, θ), 7 × 7 = 49 inputs (v, ω), boxes of
  2 × 2 × 2 points, 12 % of them 2 × 2 × 3 (≈ 8.5 successors per pair, fewer at the border).  At 51 × 51 × 35 = 91,035 states this has the
  size of SCOTS' vehicle abstraction (3.58·10⁷ transitions).  Game: reach-avoid (reach a
  target box, avoid obstacle walls).
"""
from __future__ import annotations

import numpy as np

from relcheck.systems.finite import FiniteSystem


def _box_system(shape, n_inputs, base, width, rng_seed=0):
    """States = cells of ``shape``; for input u, successors of x are the box
    ``base[u][x] + [0, width[u][x])`` per axis.  Returns (FiniteSystem, stats)."""
    shape = tuple(int(s) for s in shape)
    d = len(shape)
    n = int(np.prod(shape))
    wmax = int(max(int(w.max()) for w in width)) if width else 1
    strides = np.cumprod((1,) + shape[::-1])[:-1][::-1].astype(np.int64)
    offs = np.array(np.meshgrid(*[np.arange(wmax)] * d, indexing="ij")).reshape(d, -1).T  # (wmax^d, d)
    S = len(offs)
    # build per input: arrays (n, S) with a mask; then interleave to sort by (src, inp)
    dsts = np.empty((n, n_inputs, S), dtype=np.int64)
    mask = np.zeros((n, n_inputs, S), dtype=bool)
    for u in range(n_inputs):
        b, w = base[u], width[u]                        # (n, d) each
        ok_pair = np.ones(n, dtype=bool)
        flat = np.zeros((n, S), dtype=np.int64)
        inbox = np.ones((n, S), dtype=bool)
        for i in range(d):
            c = b[:, i:i + 1] + offs[None, :, i]      # (n, S)
            inbox &= offs[None, :, i] < w[:, i:i + 1]
            hi = b[:, i] + w[:, i] - 1
            ok_pair &= (b[:, i] >= 0) & (hi < shape[i])
            flat += np.clip(c, 0, shape[i] - 1) * strides[i]
        dsts[:, u, :] = flat
        mask[:, u, :] = inbox & ok_pair[:, None]
        del flat, inbox
    src = np.broadcast_to(np.arange(n, dtype=np.int64)[:, None, None], mask.shape)[mask]
    inp = np.broadcast_to(np.arange(n_inputs, dtype=np.int64)[None, :, None], mask.shape)[mask]
    dst = dsts[mask]
    del dsts, mask
    sysm = FiniteSystem(n, n_inputs, np.array([0], dtype=np.int64), src, inp, dst, name="random")
    return sysm


def _coords(shape):
    grids = np.meshgrid(*[np.arange(s, dtype=np.int64) for s in shape], indexing="ij")
    return np.stack([g.reshape(-1) for g in grids], axis=1)           # (n, d)


def dcdc_like(shape=(800, 799), seed=0, safe_box=((0.3, 0.7), (0.3, 0.7))):
    """2-D, 2 inputs, switched-affine-like: input u spirals towards its own equilibrium
    (one left, one right of the safe box), so staying in the box needs switching; box
    widths 1 or 2 per axis with P(2) = 0.72 (≈ 2.96 successors per pair)."""
    rng = np.random.default_rng(seed)
    n1, n2 = shape
    X = _coords(shape).astype(np.float64)
    centres = [np.array([0.15 * n1, 0.5 * n2]), np.array([0.85 * n1, 0.5 * n2])]
    base, width = [], []
    for sign, c in zip((1, -1), centres):
        v = c - X
        rot = sign * np.stack([-v[:, 1], v[:, 0]], axis=1)
        step = 0.004 * v + 0.004 * rot          # chosen so that ≈ 40 % of the safe box wins at 800 × 799
        b = np.floor(X + step + rng.uniform(-0.5, 0.5, size=X.shape)).astype(np.int64)
        w = 1 + (rng.random(size=X.shape) < 0.72).astype(np.int64)
        base.append(b)
        width.append(w)
    sysm = _box_system(shape, 2, base, width)
    coords = X.astype(np.int64)
    (a1, b1), (a2, b2) = safe_box
    safe = ((coords[:, 0] >= a1 * n1) & (coords[:, 0] < b1 * n1) & (coords[:, 1] >= a2 * n2) & (coords[:, 1] < b2 * n2))
    return sysm, safe


def vehicle_like(shape=(51, 51, 35), seed=0):
    """3-D (x, y, θ) unicycle-like, 7 × 7 inputs (v, ω), 2 × 2 × 2(3) successor boxes;
    target: a box in a corner; obstacles: two walls with gaps."""
    rng = np.random.default_rng(seed)
    nx, ny, nt = shape
    X = _coords(shape).astype(np.float64)
    theta = (X[:, 2] / nt) * 2 * np.pi - np.pi
    scale = max(nx, ny) / 51.0
    base, width = [], []
    for vi in range(7):
        v = (vi - 1) * 0.5 * scale          # −0.5 … 2.5 cells per step
        for wi in range(7):
            om = (wi - 3) * 1.0             # θ cells per step
            dx = v * np.cos(theta)
            dy = v * np.sin(theta)
            b = np.stack([X[:, 0] + dx, X[:, 1] + dy, X[:, 2] + om], axis=1)
            b = np.floor(b - 0.5 + rng.uniform(0, 0.3, size=b.shape)).astype(np.int64)
            b[:, 2] = np.clip(b[:, 2], 0, nt - 2)      # θ saturates instead of leaving
            base.append(b)
            w = np.full(b.shape, 2, dtype=np.int64)
            w[:, 2] += rng.random(len(b)) < 0.12       # a few 2 × 2 × 3 boxes: ≈ 8.5 per pair
            width.append(w)
    sysm = _box_system(shape, 49, base, width)
    c = X.astype(np.int64)
    target = (c[:, 0] >= int(0.8 * nx)) & (c[:, 1] >= int(0.8 * ny))
    wall1 = (c[:, 0] >= int(0.3 * nx)) & (c[:, 0] < int(0.3 * nx) + max(1, nx // 25)) & (c[:, 1] < int(0.7 * ny))
    wall2 = (c[:, 0] >= int(0.6 * nx)) & (c[:, 0] < int(0.6 * nx) + max(1, nx // 25)) & (c[:, 1] >= int(0.3 * ny))
    safe = ~(wall1 | wall2)
    return sysm, safe, target


def dcdc_shape_for(transitions: int):
    """A 2-D grid whose dcdc_like system has about ``transitions`` transitions."""
    n = transitions / (2 * 2.96)
    ratio = 799 / 800
    n1 = max(3, int(round((n / ratio) ** 0.5)))
    n2 = max(3, int(round(n / n1)))
    return (n1, n2)


def vehicle_shape_for(transitions: int):
    """A 3-D grid (same aspect as 51 × 51 × 35) with about ``transitions`` transitions."""
    n = transitions / (49 * 8.0)
    f = (n / 91035) ** (1 / 3)
    return (max(3, round(51 * f)), max(3, round(51 * f)), max(3, round(35 * f)))
