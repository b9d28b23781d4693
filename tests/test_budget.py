"""A robot's budget, and the prediction each experience had before it was learned.

A run with a budget of executions ends cleanly after the iteration that spends it (evaluated, its log complete), and
a resume with a larger budget goes on to the dataset of a run given that budget from the start. Every experience
carries the model's prediction at its input just before it was learned (the prequential error is effect minus it).
"""
import numpy as np
import pytest

from musel_ros.run import load_run
from musel_ros.run.budget import Budget
from musel_ros.run.failures import Attempt
from musel_ros.run.folder import RunFolder
from runutil import musel_run_here

COMMON = ("--in-process", "--n-iter", "100", "--eval-every", "50", "--grid", "2", "3", "3", "--no-progress")
VALUES = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy", "predicted_dx", "predicted_dy", "sigma")


def attempt(seconds: float) -> Attempt:
    return Attempt(pick=0, attempt=0, effect=np.zeros(2), settled=True, failure="", push_time=seconds)


def test_a_budget_is_spent_by_attempts_or_by_their_seconds():
    by_count, by_time = Budget(executions=5), Budget(seconds=1.0)
    for _ in range(4):
        by_count.spend([attempt(0.1)])
    assert by_count.spent() == ""
    by_count.spend([attempt(0.1)])
    assert by_count.spent() == "its budget of 5 executions is spent (5 made)"
    by_time.spend([attempt(0.4), attempt(0.4)])
    assert by_time.spent() == ""
    by_time.spend([attempt(0.4)])  # 1.2 s
    assert by_time.spent() == "its budget of 1 s of execution time is spent (1.2 s)"
    assert Budget().spent() == ""  # no budget: never spent


def table(folder: RunFolder) -> np.ndarray:
    return np.array([[row[name] for name in VALUES] for row in folder.experiences()], dtype=float)


@pytest.fixture(scope="module")
def budget_runs(tmp_path_factory):
    """(a run with a budget of 8 executions, then resumed with 12; the same run given 12 from the start)."""
    runs = tmp_path_factory.mktemp("runs")
    for name, budget in (("raised", "8"), ("whole", "12")):
        done = musel_run_here(*COMMON, "--budget-executions", budget, "--runs-dir", runs, "--run-id", name)
        assert done.returncode == 0, done.stderr
    first = RunFolder(runs / "raised")
    ended = (first.summary(), table(first), [e.iteration for e in first.evaluations()])
    resumed = musel_run_here("--resume", first.path, "--budget-executions", "12", "--no-progress")
    assert resumed.returncode == 0, resumed.stderr
    return ended, first, RunFolder(runs / "whole")


def test_the_run_ends_after_the_iteration_that_spends_its_budget(budget_runs):
    (summary, experiences, evaluated), _, _ = budget_runs
    assert summary["completed"] and summary["ended_by"] == "its budget of 8 executions is spent (8 made)"
    assert len(experiences) == summary["experiences"] == 8  # m_init 1 + 7 iterations of k = 1
    assert evaluated == [7]  # the last iteration is evaluated though it is off the schedule of 50


def test_a_resume_with_a_larger_budget_goes_on_to_the_run_given_it_from_the_start(budget_runs):
    _, raised, whole = budget_runs
    assert raised.summary()["ended_by"] == "its budget of 12 executions is spent (12 made)"
    np.testing.assert_array_equal(table(raised), table(whole))
    assert [e.iteration for e in whole.evaluations()] == [11]


def test_each_experience_carries_the_prediction_it_had_before_it_was_learned(budget_runs):
    _, _, whole = budget_runs
    rows = whole.experiences()
    assert rows[0]["predicted_dx"] is rows[0]["predicted_dy"] is None  # the random start: no model yet
    assert np.isfinite([[r["predicted_dx"], r["predicted_dy"]] for r in rows[1:]]).all()
    # The SVDKL's predictions follow its training alone, not its data: the kept model (the last round's, the last
    # experience added) predicts the last pick as the model did before it was learned.
    last = rows[-1]
    again = load_run(whole.path).predict(np.array([[last["alpha"], last["pos_x"], last["pos_y"]]])).mean[0]
    # (to float32's precision, which the SVDKL computes in: one row rounds otherwise than the 500 candidates did)
    np.testing.assert_allclose(again, [last["predicted_dx"], last["predicted_dy"]], rtol=1e-6)
