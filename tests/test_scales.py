"""Per-effect scales (musel_ros.model.scales) and units (musel_ros.task.units): the rules on hand-worked cases, and the
fact that they exist for: a change of unit changes nothing the model learns."""
import math

import numpy as np
import pytest
import torch

from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.model.scales import SETTING, TASK, TEST_GRID, UNIT, resolve, grid_spread
from musel_ros.world.synthetic import TASK as PUSH_LIKE
from musel_ros.world.synthetic import smooth_effect
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace
from musel_ros.task.units import headline, normalised_rmse, rmse_text

torch.set_num_threads(1)

INPUTS = (InputDimension("u", "m", LINEAR, 0.0, 1.0), InputDimension("v", "m", LINEAR, 0.0, 1.0))
MIXED = TaskSpace(INPUTS, (EffectDimension("reach", "m"), EffectDimension("turn", "rad", scale=0.5)))


# ----------------------------------------------------------------------------------------------------- the rules
def test_a_declared_scale_wins_over_the_test_grid_and_the_grid_over_one_unit():
    scales = resolve(MIXED, ModelConfig(), spread=[0.2, 3.0])
    assert scales.scale.tolist() == [0.2, 0.5] and scales.source == (TEST_GRID, TASK)
    assert scales.noise_std.tolist() == pytest.approx([0.02, 0.05])   # a tenth of each scale
    assert resolve(MIXED, ModelConfig()).source == (UNIT, TASK)       # no grid (a learner not yet reset)
    assert resolve(MIXED, ModelConfig(), spread=[0.0, 3.0]).scale.tolist() == [1.0, 0.5]   # a constant effect


def test_the_effect_scale_setting_overrides_every_effect_and_initial_noise_std_every_noise():
    scales = resolve(MIXED, ModelConfig(effect_scale=0.3, initial_noise_std=0.04), spread=[0.2, 3.0])
    assert scales.scale.tolist() == [0.3, 0.3] and scales.source == (SETTING, SETTING)
    assert scales.noise_std.tolist() == [0.04, 0.04]
    assert scales.scaled_noise_variance() == pytest.approx([(0.04 / 0.3) ** 2] * 2)


def test_the_push_tasks_keep_the_scale_and_noise_of_before():
    scales = resolve(PUSH_LIKE, ModelConfig())
    assert scales.scale.tolist() == [0.1, 0.1] and scales.source == (TASK, TASK)
    assert scales.noise_std.tolist() == pytest.approx([0.01, 0.01])


def test_an_initial_noise_at_the_floor_of_one_effect_is_refused_naming_it():
    # NOISE_FLOOR 1e-4 in scaled units: the floor of an effect of scale 0.5 rad is 0.005 rad.
    with pytest.raises(ValueError, match=r"exceed 0.005 rad .*effect turn"):
        resolve(MIXED, ModelConfig(initial_noise_std=0.004), spread=[0.01, 1.0])
    with pytest.raises(ValueError, match="effect_scale must be >= 0"):
        ModelConfig(effect_scale=-1.0)


def test_grid_spread_is_the_population_std_per_effect():
    assert grid_spread([[0.0, 1.0], [2.0, 1.0]]).tolist() == [1.0, 0.0]


# ----------------------------------------------------------------------------------------------------- units
def test_normalised_rmse_on_a_hand_worked_case():
    # (0.1 / 0.5)^2 = (0.02 / 0.1)^2 = 0.04, so sqrt(0.04) = 0.2; an effect of zero spread is left out.
    assert normalised_rmse([0.1, 0.02], [0.5, 0.1]) == pytest.approx(0.2)
    assert normalised_rmse([0.1, 0.02, 7.0], [0.5, 0.1, 0.0]) == pytest.approx(0.2)
    assert math.isnan(normalised_rmse([0.1], [0.0]))


def test_rmse_in_words_and_in_plots_follows_the_units():
    assert rmse_text(PUSH_LIKE, 0.03853, [0.03, 0.02], 0.4) == "RMSE 38.53 mm"
    assert rmse_text(MIXED, 1.0, [0.0123, 0.0412], 0.0523) == "normalised RMSE 0.0523 (reach 12.30 mm, turn 0.0412 rad)"
    assert headline(PUSH_LIKE, 0.03853, 0.4) == (pytest.approx(38.53), "RMSE [mm]")
    assert headline(MIXED, 1.0, 0.0523) == (0.0523, "normalised RMSE")
    seconds = TaskSpace(INPUTS, (EffectDimension("t", "s"),))
    assert rmse_text(seconds, 0.25, [0.25], 0.5) == "RMSE 0.25 s" and headline(seconds, 0.25, 0.5)[1] == "RMSE [s]"


# ----------------------------------------------------------------------------------------------------- invariance
def _trained_predictions(space: TaskSpace, unit_factor, config: ModelConfig = ModelConfig(seed=2)) -> np.ndarray:
    """Predictions on fixed queries of a model trained on the smooth effect in units unit_factor x metres, its scales
    by the rules (the test grid's rule 3 from the training effects' spread), given back in metres."""
    rng = np.random.default_rng(5)
    raw, queries = PUSH_LIKE.sample(300, rng), PUSH_LIKE.sample(50, rng)
    effects = smooth_effect(raw) * unit_factor
    model = EffectModel(space, config, resolve(space, config, grid_spread(effects)))
    model.add(raw, effects)
    for _ in range(3):
        model.train_round()
    return model.predict(queries).mean / unit_factor


def test_the_same_effects_in_other_units_learn_the_same_model():
    """dy in millimetres instead of metres (1000x the numbers) gives the same model, once converted back: the
    scales and the noise follow the unit, so nothing a user must tune depends on it. One scale for both (the
    effect_scale setting, as before) does not."""
    space_m = TaskSpace(PUSH_LIKE.inputs, (EffectDimension("dx", "m"), EffectDimension("dy", "m")), PUSH_LIKE.region)
    space_mm = TaskSpace(PUSH_LIKE.inputs, (EffectDimension("dx", "m"), EffectDimension("dy", "mm")),
                         PUSH_LIKE.region)
    in_m = _trained_predictions(space_m, np.array([1.0, 1.0]))
    in_mm = _trained_predictions(space_mm, np.array([1.0, 1000.0]))
    assert np.allclose(in_mm, in_m, rtol=1e-4, atol=1e-6), np.abs(in_mm - in_m).max()
    one_scale = _trained_predictions(space_mm, np.array([1.0, 1000.0]), ModelConfig(seed=2, effect_scale=0.1))
    assert not np.allclose(one_scale, in_m, rtol=1e-2, atol=1e-3)
