"""Runs without a test grid (musel_ros.run.measures): a held-out set made once and never learned, the prequential
error, a stopping rule that ends a run as a budget does, and a resume that gives back every measured column.

Each fact is checked along a second path: the held-out effects against the task executed directly, the held-out
RMSE against the saved model's predictions, the prequential RMSE against the logged experiences, the online stop
against the rule applied afterwards to a run that went on.
"""
import math

import numpy as np
import pytest

from musel_ros.run import load_run
from musel_ros.run.folder import SIGNAL_COLUMNS, RunFolder
from musel_ros.run.stopping import StopRule
from runutil import musel_run_here
from tasks.robot import QUICK

COMMON = ("--in-process", "--no-progress")
# The robot task's default model (auto) with one exact GP and short hyperparameter fits, a third of the default's
# cost (as tests/test_families.py): these tests are of the measures, budgets and rules, not of the model.
ROBOT = ("--task", "tests/tasks/robot.py:QUICK", "--settings", "auto_kernels=rbf", "refit_iterations=10")
INPUTS = ("u", "v")


def run(runs, name, *args, task=ROBOT) -> RunFolder:
    done = musel_run_here(*COMMON, *task, *args, "--runs-dir", runs, "--run-id", name)
    assert done.returncode == 0, done.stderr
    return RunFolder(runs / name)


def learned(folder: RunFolder, inputs: tuple[str, ...] = INPUTS) -> np.ndarray:
    """The run's learned inputs, in order."""
    return np.array([[r[name] for name in inputs] for r in folder.experiences()], dtype=float)


def columns(folder: RunFolder) -> list[tuple]:
    """Every measured value of every evaluation (NaN as a string, so that equal NaNs compare equal)."""
    return [(e.iteration, e.n_train, e.measure, *map(repr, (e.rmse, *e.rmse_per_output, *(getattr(e, c) for c in
                                                                                           SIGNAL_COLUMNS))))
            for e in folder.evaluations()]


@pytest.fixture(scope="module")
def runs(tmp_path_factory):
    return tmp_path_factory.mktemp("runs")


@pytest.fixture(scope="module")
def holdout_run(runs):
    return run(runs, "holdout", "--n-iter", "12", "--eval-every", "3", "--holdout", "6", "--stop-rule", "none")


def test_a_task_without_a_grid_measures_by_its_held_out_set_whose_effects_are_the_tasks(holdout_run):
    assert holdout_run.summary()["measure"] == "holdout"
    assert {e.measure for e in holdout_run.evaluations()} == {"holdout"}
    with np.load(holdout_run.holdout_path) as saved:
        inputs, effects = saved["inputs"], saved["effects"]
        assert int(saved["executions"]) == 6
    assert inputs.shape == (6, 2)
    np.testing.assert_array_equal(effects, QUICK.execute(inputs).effects)  # the task itself, executed again
    inputs_learned = learned(holdout_run)
    assert not any(np.all(inputs_learned == x, axis=1).any() for x in inputs)  # never learned


def test_the_held_out_rmse_is_what_the_saved_model_predicts_for_the_held_out_set(holdout_run):
    with np.load(holdout_run.holdout_path) as saved:
        inputs, effects = saved["inputs"], saved["effects"]
    final = holdout_run.evaluations()[-1]
    mean = load_run(holdout_run.path).predict(inputs).mean
    assert final.iteration == 12 and final.rmse == final.holdout_rmse
    assert final.rmse == pytest.approx(float(np.sqrt(np.mean((mean - effects) ** 2))), rel=1e-5)


def test_the_prequential_rmse_is_that_of_the_experiences_learned_since_the_last_evaluation(holdout_run):
    rows = holdout_run.experiences()
    before = 0
    for evaluation in holdout_run.evaluations():
        window = [r for r in rows if before < r["iteration"] <= evaluation.iteration]
        error = [[r["effect_dx"] - r["predicted_dx"], r["effect_dy"] - r["predicted_dy"]] for r in window]
        assert evaluation.n_prequential == len(window) == 3
        assert evaluation.prequential_rmse == pytest.approx(float(np.sqrt(np.mean(np.square(error)))), rel=1e-6)
        before = evaluation.iteration
    assert all(math.isfinite(e.max_sigma) and e.max_sigma > 0 for e in holdout_run.evaluations())
    changes = [e.prediction_change for e in holdout_run.evaluations()]
    assert math.isnan(changes[0]) and all(c > 0 for c in changes[1:])  # nothing to compare the first with


def test_the_held_out_executions_count_toward_the_budget(runs):
    folder = run(runs, "budget", "--n-iter", "30", "--eval-every", "3", "--holdout", "6", "--budget-executions",
                 "10", "--stop-rule", "none")
    summary = folder.summary()
    assert summary["ended_by"] == "its budget of 10 executions is spent (10 made)"
    assert summary["experiences"] == 4  # 10 - 6 held out: m_init 1 + 3 iterations


def test_a_resumed_run_measures_bitwise_as_the_run_that_went_on(runs):
    args = ("--n-iter", "30", "--eval-every", "3", "--holdout", "6", "--stop-rule", "none")
    first = run(runs, "first", *args, "--budget-executions", "13")  # 6 held out + 1 + 6 iterations
    assert [e.iteration for e in first.evaluations()] == [3, 6]
    resumed = musel_run_here("--resume", first.path, "--budget-executions", "25", "--no-progress")
    assert resumed.returncode == 0, resumed.stderr
    whole = run(runs, "whole", *args, "--budget-executions", "25")
    assert columns(first) == columns(whole) and len(columns(whole)) == 6
    np.testing.assert_array_equal(learned(first), learned(whole))


def test_a_rule_stops_the_run_where_it_stops_the_run_that_went_on(runs):
    args = ("--n-iter", "40", "--eval-every", "2", "--holdout", "4")
    rule = StopRule("holdout_plateau", 2, 0.5)  # a loose threshold, so that it fires within 40 iterations
    went_on = run(runs, "went_on", *args, "--stop-rule", "none")
    stop = rule.stop_at(went_on.evaluations())
    assert stop is not None and stop < 40
    stopped = run(runs, "stopped", *args, "--stop-rule", rule.name, "--stop-window", "2", "--stop-threshold", "0.5")
    summary = stopped.summary()
    assert summary["completed"] and summary["ended_by"] == rule.reason(went_on.evaluations()[:stop // 2])
    assert [e.iteration for e in stopped.evaluations()][-1] == stop
    np.testing.assert_array_equal(learned(stopped), learned(went_on)[:1 + stop])


def test_without_a_held_out_set_the_run_measures_its_prequential_error_and_stops_by_it(runs):
    folder = run(runs, "prequential", "--n-iter", "60", "--eval-every", "2")
    summary = folder.summary()
    assert summary["measure"] == "prequential"
    evaluations = folder.evaluations()
    assert all(e.rmse == e.prequential_rmse and math.isnan(e.holdout_rmse) for e in evaluations)
    assert not folder.holdout_path.exists()
    assert folder.config()["stopping"].startswith("prequential_plateau")  # auto, without a held-out set


def test_a_push_task_with_its_grid_keeps_its_grid_run_and_adds_the_held_out_rmse(runs):
    args = ("--task", "one_sphere", "--n-iter", "4", "--eval-every", "2", "--grid", "2", "3", "3")
    plain, held = run(runs, "plain", *args, task=()), run(runs, "held", *args, "--holdout", "3", task=())
    assert held.summary()["measure"] == "grid" and held.config()["stopping"] == "none"  # auto with a grid
    assert all(e.measure == "grid" and math.isfinite(e.holdout_rmse) for e in held.evaluations())
    # the held-out pushes are made on their own stream: the run learns and is measured as it is without them
    assert [(e.iteration, e.n_test, e.rmse) for e in held.evaluations()] == \
        [(e.iteration, e.n_test, e.rmse) for e in plain.evaluations()]
    np.testing.assert_array_equal(learned(held, ("alpha", "pos_x", "pos_y")), learned(plain, ("alpha", "pos_x",
                                                                                             "pos_y")))


@pytest.mark.parametrize("args, says", [
    (("--stop-rule", "holdout_plateau"), "stop_rule holdout_plateau reads the held-out RMSE: give --holdout H"),
    (("--stop-rule", "soon"), "stop_rule must be one of auto, none, holdout_plateau"),
])
def test_a_rule_the_run_cannot_apply_is_one_line(runs, args, says):
    done = musel_run_here(*COMMON, *ROBOT, "--n-iter", "3", *args, "--runs-dir", runs)
    assert done.returncode != 0 and says in done.stderr and len(done.stderr.strip().splitlines()) == 1
