"""Test RMSE in the effects' own units, and a units-free figure where a task's effects have several units.

One RMSE over all effects adds their squared errors; it has a unit only when every effect has the same one (the
push tasks: metres, reported in mm as the paper does). A task of mixed units (metres and radians, seconds and
newtons) gets each effect's RMSE in its unit, and one combined figure that has none: the normalised RMSE,

    nrmse = sqrt(mean over effects d of (rmse_d / spread_d)^2),

spread_d being the effect's standard deviation over the test grid (musel_ros.model.scales.grid_spread), so an
nrmse of 1 is a model no better than predicting each effect's mean, and 0 a perfect one. Effects of zero spread
are left out of it.
"""
from __future__ import annotations

import math

import numpy as np

from musel_ros.task.space import TaskSpace

METRE, MILLIMETRE = "m", "mm"
NORMALISED = "normalised"  # the unit of a units-free figure


def normalised_rmse(rmse_per_output, spread) -> float:
    """nrmse (module docstring) of per-effect RMSEs over the effects' spreads; NaN when no spread is positive."""
    rmse, spread = np.asarray(rmse_per_output, dtype=float), np.asarray(spread, dtype=float)
    measured = spread > 0
    return float(np.sqrt(np.mean((rmse[measured] / spread[measured]) ** 2))) if measured.any() else math.nan


def one_unit(space: TaskSpace) -> str | None:
    """The unit every effect shares, or None for mixed units."""
    units = {d.unit for d in space.effects}
    return units.pop() if len(units) == 1 else None


def in_unit(value: float, unit: str) -> str:
    """'38.53 mm' for metres (the paper reports millimetres), else 3 significant digits and the unit."""
    if unit == METRE:
        return f"{1e3 * value:.2f} {MILLIMETRE}"
    return f"{value:.3g} {unit}"


def rmse_text(space: TaskSpace, rmse: float, rmse_per_output, nrmse: float) -> str:
    """The test RMSE in words: 'RMSE 38.53 mm' where the effects share a unit, else 'normalised RMSE 0.0523 (x
    12.30 mm, phi 0.0412 rad)'."""
    unit = one_unit(space)
    if unit is not None:
        return f"RMSE {in_unit(rmse, unit)}"
    each = ", ".join(f"{d.name} {in_unit(r, d.unit)}" for d, r in zip(space.effects, rmse_per_output))
    return f"normalised RMSE {nrmse:.3g} ({each})"


def measure_unit(space: TaskSpace) -> str:
    """The unit of a task's one test figure: the effects' shared unit (its RMSE), or NORMALISED (its nrmse)."""
    return one_unit(space) or NORMALISED


def display(unit: str) -> tuple[float, str]:
    """(factor, label) to show a figure of `unit`: metres as millimetres, the rest as they are."""
    if unit == METRE:
        return 1e3, f"RMSE [{MILLIMETRE}]"
    return (1.0, "normalised RMSE") if unit == NORMALISED else (1.0, f"RMSE [{unit}]")


def headline(space: TaskSpace, rmse: float, nrmse: float) -> tuple[float, str]:
    """(the one number a plot or a progress line shows, its label): the RMSE in its unit (metres as mm), or the
    normalised RMSE for mixed units."""
    unit = measure_unit(space)
    factor, label = display(unit)
    return factor * (nrmse if unit == NORMALISED else rmse), label
