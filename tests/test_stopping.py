"""Stopping rules (musel_ros.run.stopping) on hand-worked evaluation series, and the measures they read
(musel_ros.run.measures) on hand-worked numbers."""
import math

import numpy as np
import pytest

from musel_ros.records import EvaluationRecord, ExperienceRecord
from musel_ros.run.measures import PrequentialWindow, prediction_change, rmse_of
from musel_ros.run.stopping import NO_RULE, RULES, StopRule

NAN = math.nan


def series(**signal) -> list[EvaluationRecord]:
    """Evaluations at iterations 10, 20, ... with one signal's values."""
    (name, values), = signal.items()
    return [EvaluationRecord(10 * (i + 1), 0, 0, 0.0, np.zeros(1), **{name: v}) for i, v in enumerate(values)]


def test_a_plateau_stops_once_the_mean_of_the_last_window_improves_on_the_one_before_by_less_than_the_threshold():
    # window 2: at the 6th value the means are (6 + 5) / 2 = 5.5 and (4.95 + 4.94) / 2 = 4.945, 10.1 % better;
    # at the 7th (5 + 4.95) / 2 = 4.975 and (4.94 + 4.93) / 2 = 4.935: 0.80 % < 2 %
    evaluations = series(holdout_rmse=[10, 8, 6, 5, 4.95, 4.94, 4.93, 4.92])
    rule = StopRule("holdout_plateau", 2, 0.02)
    assert rule.stop_at(evaluations) == 70
    assert rule.reason(evaluations[:7]) == ("stopped by holdout_plateau: its mean holdout_rmse over the last 2 "
                                            "evaluations improved by 0.8 % (< 2 %)")
    assert rule.reason(evaluations[:6]) == ""


def test_a_plateau_skips_evaluations_without_its_signal_and_needs_two_windows():
    evaluations = series(prequential_rmse=[NAN, 3, 3, 3])
    assert StopRule("prequential_plateau", 2, 0.05).stop_at(evaluations) is None  # 3 values < 2 windows
    assert StopRule("prequential_plateau", 1, 0.05).stop_at(evaluations) == 30  # 3 after 3: no gain


def test_max_sigma_stops_when_the_window_stays_below_the_share_of_its_first_value():
    evaluations = series(max_sigma=[1.0, 0.6, 0.45, 0.4, 0.3])
    assert StopRule("max_sigma", 2, 0.5).stop_at(evaluations) == 40   # 0.45 and 0.4 <= 0.5 x 1.0
    assert StopRule("max_sigma", 1, 0.5).stop_at(evaluations) == 30


def test_stable_predictions_stop_after_window_small_changes_in_a_row():
    evaluations = series(prediction_change=[NAN, 0.1, 0.01, 0.03, 0.01, 0.015])
    assert StopRule("stable_predictions", 2, 0.02).stop_at(evaluations) == 60
    assert StopRule("stable_predictions", 1, 0.02).stop_at(evaluations) == 30


def test_auto_is_no_rule_with_a_grid_and_otherwise_the_first_rule_the_run_can_apply():
    assert StopRule.named("auto", has_grid=True).name == NO_RULE
    assert StopRule.named("auto", has_grid=False, has_holdout=True).name == "prequential_plateau"  # measured
    assert StopRule.named("auto", has_grid=False, has_holdout=False).name == "prequential_plateau"
    defaults = StopRule.named("max_sigma")  # 0: the rule's defaults
    assert (defaults.window, defaults.threshold) == (RULES["max_sigma"].window, RULES["max_sigma"].threshold)
    assert StopRule.named("max_sigma", 4, 0.25) == StopRule("max_sigma", 4, 0.25)
    with pytest.raises(ValueError, match="reads the held-out RMSE: give --holdout H"):
        StopRule.named("holdout_plateau", has_grid=False, has_holdout=False)
    with pytest.raises(ValueError, match="stop_rule must be one of auto, none, holdout_plateau"):
        StopRule.named("patience")
    assert StopRule(NO_RULE).stop_at(series(holdout_rmse=[1, 1, 1, 1, 1, 1])) is None


def test_the_prediction_change_is_each_effects_rms_change_over_its_spread():
    before = np.array([[0.0, 10.0], [2.0, 10.0], [4.0, 30.0]])
    now = np.array([[1.0, 10.0], [3.0, 10.0], [5.0, 40.0]])
    # effect 0: RMS change 1 over its spread 2; effect 1: RMS change sqrt(100 / 3) over its spread 10
    assert prediction_change(before, now, np.array([2.0, 10.0])) == pytest.approx(math.sqrt((1 / 4 + 1 / 3) / 2))
    assert math.isnan(prediction_change(None, now, np.array([2.0, 10.0])))
    assert math.isnan(prediction_change(before, now, np.array([2.0, 0.0])))  # no spread to measure against


def experience(predicted, effect, failed=False) -> ExperienceRecord:
    return ExperienceRecord(1, "musel", np.zeros(1), np.zeros(1), np.array(effect), 0, 0, 0, 0, True, 0, 0, 0,
                            failed, "", 0, np.array(predicted))


def test_the_prequential_window_counts_what_was_learned_and_predicted_and_empties_when_taken():
    window = PrequentialWindow()
    window.add(experience([1.0], [2.0]))
    window.add(experience([0.0], [3.0], failed=True))   # not learned
    window.add(experience([], [5.0]))                   # the random start: not predicted
    window.add(experience([4.0], [1.0]))
    predicted, truth = window.take()
    assert rmse_of(predicted, truth)[0] == pytest.approx(math.sqrt((1 + 9) / 2))
    assert len(window.take()[0]) == 0
    rows = [{"iteration": 3, "failed": False, "predicted_y": 1.0, "effect": [2.0]},
            {"iteration": 5, "failed": False, "predicted_y": 0.5, "effect": [2.5]},
            {"iteration": 6, "failed": False, "predicted_y": None, "effect": [2.5]}]
    predicted, truth = PrequentialWindow.from_rows(rows, ("y",), after=4).take()
    assert predicted.tolist() == [[0.5]] and truth.tolist() == [[2.5]]
