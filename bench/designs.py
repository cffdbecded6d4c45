"""Designs for the benchmarks, built in code from the paper's example.

* :func:`paper` -- the embedded design ``mizoguchi-ushio-2016`` (Sec. 6).
* :func:`paper_scaled` -- the same plant (4 channel modes, A = diag(0.5, 0.25)), the
  c-lattice spacing 2η = 0.01 kept, the c-domain box scaled to ``side × side`` cells.
* :func:`diag_design` -- one mode only (the paper's "delivered" map
  ξ' = diag(0.5, 0.25) ξ + (3.6056, 3.9051)ᵀ u, U = {0.032, 0.064}): a 2-D affine
  abstraction with 2 inputs, used at the size of SCOTS' DCDC (800 × 799 = 639,200 cells).
* :func:`channel_design` -- the paper's dynamics with a two-mode actuator channel: the
  family on which both engines run side by side (explicit up to 10⁷ cells).
* :func:`o_grid_design` -- the paper's design with the o-grid spacing changed.
"""
from __future__ import annotations

import dataclasses
import math
from fractions import Fraction as F

from relcheck import load_design
from relcheck.model.design import (AffineMap, Box, ControllerSpec, Design, Edge, GridAbstraction, InitialState,
                             InputSet, Output, Plant, Relation)

ETA = F(1, 200)           # the paper's c-grid: 2η = 0.01
STEP = 2 * ETA


def paper() -> Design:
    return load_design("mizoguchi-ushio-2016")


def side_for(cells: int) -> int:
    """Points per axis of a square 2-D lattice with about ``cells`` cells."""
    return max(2, round(math.sqrt(cells)))


def _scaled_abstraction(a: GridAbstraction, side: int) -> GridAbstraction:
    hi = STEP * (side - 1)
    return dataclasses.replace(a, domain=Box((F(0), F(0)), (hi, hi)))


def paper_scaled(side: int) -> Design:
    """The paper's design with the c-domain [0, 0.01·(side−1)]² (side² lattice cells per mode)."""
    d = paper()
    c = _scaled_abstraction(d.abstractions["c"], side)
    return dataclasses.replace(d, abstractions={**d.abstractions, "c": c})


def diag_design(side: int | None = None, kappa=ETA, shape=None) -> Design:
    """One-mode contractive diagonal plant (the paper's delivered map), c-lattice side × side
    (or shape[0] × shape[1])."""
    n1, n2 = shape if shape is not None else (side, side)
    half = F(1, 2)
    A = ((half, F(0)), (F(0), F(1, 4)))
    B = ((F(36056, 10000),), (F(39051, 10000),))
    U = ((F(32, 1000),), (F(64, 1000),))
    plant = Plant(n=2, modes=("m",), maps={"f": AffineMap(A=A, B=B)}, edges=(Edge("m", "m", "f"),),
                  inputs=InputSet("finite", U),
                  outputs={"m": Output.quantized(C=(("2.7042", "2.2535"),), step=1)},
                  initial=(InitialState("m", point=(F(0), F(0))),))
    c = GridAbstraction("c", (ETA, ETA), Box((F(0), F(0)), (STEP * (n1 - 1), STEP * (n2 - 1))), inputs=U,
                        initial=(("m", (F(0), F(0))),))
    o = GridAbstraction("o", (F(1, 20), F(1, 20)), Box((F(0), F(0)), (F(2, 5), F(2, 5))), inputs=U,
                        initial=(("m", (F(0), F(0))),))
    rels = {"c": Relation("c", "c", "acASR", F(kappa), half),
            "o": Relation("o", "o", "acSR", F(1, 20), half)}
    return Design("bench: one-mode diagonal plant", plant, {"c": c, "o": o}, rels, ControllerSpec())


def channel_design(side: int) -> Design:
    """The paper's dynamics with a two-mode actuator channel ("ok", "lost"; no loss twice in
    a row): ok → ok delivered, ok → lost lost (u = 0 at the plant), lost → ok delivered.
    The c-lattice is side × side per mode; κ = η, β = 0.5 as in the paper."""
    d = paper()
    maps = {"delivered": d.plant.maps["delivered"], "lost": d.plant.maps["lost"]}
    edges = (Edge("ok", "ok", "delivered"), Edge("ok", "lost", "lost"), Edge("lost", "ok", "delivered"))
    out = d.plant.outputs["00"]
    plant = Plant(n=2, modes=("ok", "lost"), maps=maps, edges=edges, inputs=d.plant.inputs,
                  outputs={"ok": out, "lost": out}, initial=(InitialState("ok", point=(F(0), F(0))),))
    c = _scaled_abstraction(dataclasses.replace(d.abstractions["c"], initial=(("ok", (F(0), F(0))),)), side)
    o = dataclasses.replace(d.abstractions["o"], initial=(("ok", (F(0), F(0))),))
    return Design("bench: two-mode actuator channel", plant, {"c": c, "o": o}, dict(d.relations), ControllerSpec())


def o_grid_design(o_eta: F) -> Design:
    """The paper's design with the o-grid η changed (domain [0, 0.4]² kept, κ' = η')."""
    d = paper()
    o = dataclasses.replace(d.abstractions["o"], eta=(o_eta, o_eta))
    rel = dataclasses.replace(d.relations["o"], kappa=o_eta)
    return dataclasses.replace(d, abstractions={**d.abstractions, "o": o}, relations={**d.relations, "o": rel})
