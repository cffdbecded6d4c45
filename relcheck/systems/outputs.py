"""The output map H of the plant (Sec. 3), evaluated exactly."""
from __future__ import annotations

from fractions import Fraction

from ..model.lattice import quantize


def plant_output(plant, mode, xi) -> tuple:
    """H(ξ, m): the quantized output of the mode, or its constant (exact)."""
    out = plant.outputs[mode]
    if out.kind == "constant":
        return tuple(out.value)
    return tuple(quantize(sum((c * x for c, x in zip(row, xi)), Fraction(0)), out.step, out.ties) for row in out.C)
