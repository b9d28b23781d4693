"""Each effect's scale inside the model, so that effects of any unit and size learn with the defaults.

The model divides each effect by its scale, and its priors, its initial noise and its noise floor are set in those
scaled units (the GP's outputscale starts at 1, NOISE_FLOOR bounds the noise variance), so an effect learns well
when its scale is about its spread. One scale for every effect cannot serve a task whose effects are a radian and
a millimetre, so there is one per effect dimension, taken by the first rule that applies:

  1. the `effect_scale` setting, when set (> 0): that one scale for every effect (how earlier versions scaled);
  2. the scale the task declares (EffectDimension.scale > 0): its typical size (the push tasks: 0.1 m);
  3. the effect's spread on the run's test grid (its standard deviation over the grid, ddof 0): measured before
     the first iteration, like every test grid, and never trained on (only this one number per effect);
  4. 1 in the effect's own unit, when its spread is 0 or there is no grid (a learner before any run resets it).

The initial likelihood noise std is `initial_noise_std` when set (> 0, in the effects' units), else a tenth of each
effect's scale (INITIAL_NOISE_PER_SCALE); the push tasks' 0.1 m / 10 = 0.01 m is their setting of before.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from musel_ros.model.config import NOISE_FLOOR, ModelConfig
from musel_ros.task import TaskSpace

INITIAL_NOISE_PER_SCALE = 10.0   # the initial noise std is the scale divided by this
UNIT_SCALE = 1.0                 # rule 4
SETTING, TASK, TEST_GRID, UNIT = "setting", "task", "test grid", "unit"
SCALE_SETTINGS = ("effect_scale", "initial_noise_std")  # the ModelConfig settings these rules read


@dataclass(frozen=True)
class EffectScales:
    """Per effect dimension: the scale (effect units), the initial noise std (effect units), where the scale came
    from (SETTING, TASK, TEST_GRID or UNIT)."""

    scale: np.ndarray
    noise_std: np.ndarray
    source: tuple[str, ...]

    def __post_init__(self):
        object.__setattr__(self, "scale", np.asarray(self.scale, dtype=float).reshape(-1))
        object.__setattr__(self, "noise_std", np.asarray(self.noise_std, dtype=float).reshape(-1))
        object.__setattr__(self, "source", tuple(self.source))
        if not (len(self.scale) == len(self.noise_std) == len(self.source)):
            raise ValueError(f"effect scales: {len(self.scale)} scales, {len(self.noise_std)} noise stds and "
                             f"{len(self.source)} sources")
        if not (np.all(np.isfinite(self.scale)) and np.all(self.scale > 0)):
            raise ValueError(f"effect scales must be finite and > 0, got {self.scale.tolist()}")

    def scaled_noise_variance(self) -> np.ndarray:
        """The initial noise variance per output in scaled units."""
        return (self.noise_std / self.scale) ** 2

    def describe(self, space: TaskSpace) -> str:
        """'dx 0.1 m (task), phi 0.42 rad (test grid)': each effect's scale and its rule, for log lines."""
        return ", ".join(f"{d.name} {s:.3g} {d.unit} ({src})"
                         for d, s, src in zip(space.effects, self.scale, self.source))

    def record(self, space: TaskSpace) -> dict:
        """What a run records: per effect, its scale, initial noise std and the rule that gave the scale."""
        return {d.name: {"scale": float(s), "initial_noise_std": float(n), "source": src, "unit": d.unit}
                for d, s, n, src in zip(space.effects, self.scale, self.noise_std, self.source)}


def grid_spread(effects) -> np.ndarray:
    """Rule 3's spread: each effect's standard deviation (ddof 0) over the test grid's effect rows."""
    return np.std(np.asarray(effects, dtype=float), axis=0)


def resolve(space: TaskSpace, config: ModelConfig, spread=None) -> EffectScales:
    """The effect scales of a model of `space` under `config` (the module docstring's rules); spread: each effect's
    spread on the test grid (grid_spread), or None. ValueError when a set initial_noise_std is not above the
    noise floor of some effect's scale."""
    scale, source = [], []
    spread = None if spread is None else np.asarray(spread, dtype=float)
    for i, effect in enumerate(space.effects):
        measured = None if spread is None else float(spread[i])
        if config.effect_scale > 0:
            scale.append(config.effect_scale), source.append(SETTING)
        elif effect.scale > 0:
            scale.append(effect.scale), source.append(TASK)
        elif measured is not None and np.isfinite(measured) and measured > 0:
            scale.append(measured), source.append(TEST_GRID)
        else:
            scale.append(UNIT_SCALE), source.append(UNIT)
    scale = np.array(scale)
    noise = np.full_like(scale, config.initial_noise_std) if config.initial_noise_std > 0 else \
        scale / INITIAL_NOISE_PER_SCALE
    for effect, s, n in zip(space.effects, scale, noise):
        if (n / s) ** 2 <= NOISE_FLOOR:
            raise ValueError(f"initial_noise_std must exceed {np.sqrt(NOISE_FLOOR) * s:.3g} {effect.unit} (the noise "
                             f"floor of effect {effect.name} at its scale {s:.3g} {effect.unit}), got {n}")
    return EffectScales(scale, noise, tuple(source))
