"""Executions that fail after they started (musel_ros/run/failures.py), with tasks that fail (tests/tasks/flaky.py):
every attempt is logged with its reason, only the others are learned, the policy skips or retries, a run whose
executions fail too often stops with one line and a complete log; in-process, on the graph and in a lockstep group
alike."""
import os
import subprocess
import sys
import time

import numpy as np
import pytest
import yaml

from conftest import REPO, VENV_BIN, graph_domain
from runutil import musel_run
from musel_ros.records import ExecutionRecord
from musel_ros.run.config import RunConfig
from musel_ros.run.failures import (MIN_ATTEMPTS, UNSETTLED_REASON, FailureCount, TooManyFailures,
                                    execute_with_retries, reasons)
from musel_ros.run.folder import RunFolder
from musel_ros.run.resume import logged_iterations

sys.path.insert(0, str(REPO / "tests" / "tasks"))
import flaky  # noqa: E402

FLAKY_SPEC = str(REPO / "tests" / "tasks" / "flaky.py") + ":FLAKY"
RUN = ["--n-iter", "30", "--k", "2", "--eval-every", "15", "--seed", "1", "--no-progress"]
COLUMNS = ("iteration", "u", "v", "effect_y", "sigma", "failed", "attempt")


def table(run_dir):
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()], dtype=float)


# ----------------------------------------------------------------------------------------------------- the policy
def test_retries_execute_only_the_failed_inputs_again_and_give_up_after_the_last():
    sticky = flaky.Flaky("sticky", 30, sticky=True)
    inputs = sticky.task_space.grid((6, 6))
    failing = [flaky.fails(row, 30) for row in inputs]
    attempts, first = execute_with_retries(sticky.execute, inputs, 2, "learn", time.perf_counter)
    assert first.failed.tolist() == failing
    assert len(attempts) == len(inputs) + 2 * sum(failing)               # 1 attempt each, 2 more for the failing
    for pick, fails in enumerate(failing):
        tries = [a for a in attempts if a.pick == pick]
        assert [a.attempt for a in tries] == ([0, 1, 2] if fails else [0])
        assert all(a.failure == flaky.REASON for a in tries) == fails


def test_a_capped_push_is_learned_unless_the_run_says_it_fails():
    capped = ExecutionRecord(np.zeros((3, 2)), np.array([True, False, True]), failures=("", "", "tracker lost"))
    assert reasons(capped, "learn") == ["", "", "tracker lost"]
    assert reasons(capped, "fail") == ["", UNSETTLED_REASON, "tracker lost"]
    with pytest.raises(ValueError, match="unsettled must be one of learn, fail"):
        RunConfig(unsettled="drop")


def test_the_stop_rule_waits_for_min_attempts_then_stops_above_the_share():
    count = FailureCount(0.5, attempts=MIN_ATTEMPTS - 1, failures=MIN_ATTEMPTS - 1)
    count.check()                                             # 19 of 19 failed: too few attempts to judge
    FailureCount(0.5, attempts=20, failures=10).check()       # exactly half: not more than the share
    with pytest.raises(TooManyFailures, match="11 of 20 executions failed \\(55 % > max_failure_share 50 %\\)"):
        FailureCount(0.5, attempts=20, failures=11).check()


# ----------------------------------------------------------------------------------------------------- runs
@pytest.fixture(scope="module")
def skipped(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    result = musel_run("--in-process", "--task", FLAKY_SPEC, *RUN, "--runs-dir", str(runs), "--run-id", "skip")
    assert result.returncode == 0, result.stderr
    return runs / "skip", result


def test_skipped_failures_are_logged_with_their_reason_and_not_learned(skipped):
    run_dir, result = skipped
    rows = RunFolder(run_dir).experiences()
    failed = [r for r in rows if r["failed"]]
    expected = [flaky.fails(np.array([r["u"], r["v"]]), 10) for r in rows]  # the task's own rule, by input
    assert [r["failed"] for r in rows] == expected and failed, "some of ~60 executions fail"
    assert all(r["failure"] == flaky.REASON and np.isnan(r["effect_y"]) and r["attempt"] == 0 for r in failed)
    assert len(rows) == 1 + 30 * 2                                         # one attempt per pick: skipped
    learned = len(rows) - len(failed)
    assert RunFolder(run_dir).evaluations()[-1].n_train == learned         # the model's own count
    summary = RunFolder(run_dir).summary()
    assert summary["experiences"] == learned and summary["failed_executions"] == len(failed)
    assert f"done after {learned} experiences ({len(failed)} execution" in result.stdout


def test_the_csv_export_has_every_attempt_with_its_reason(skipped, tmp_path):
    run_dir, _ = skipped
    out = tmp_path / "rows.csv"
    done = subprocess.run([str(VENV_BIN / "musel-inspect"), str(run_dir), "--csv", str(out)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    lines = out.read_text().splitlines()
    header = lines[0].split(",")
    assert {"failed", "failure", "attempt"} <= set(header) and len(lines) == 1 + 1 + 30 * 2
    assert sum(flaky.REASON in line for line in lines[1:]) == RunFolder(run_dir).summary()["failed_executions"]


def test_retried_failures_are_executed_again_and_every_pick_is_learned(tmp_path):
    result = musel_run("--in-process", "--task", FLAKY_SPEC, *RUN, "--execution-retries", "1", "--runs-dir",
                       str(tmp_path), "--run-id", "retry")
    assert result.returncode == 0, result.stderr
    rows = RunFolder(tmp_path / "retry").experiences()
    failed = [r for r in rows if r["failed"]]
    assert failed and all(r["attempt"] == 0 for r in failed)   # FLAKY's inputs succeed on their second try
    for r in failed:
        again = [s for s in rows if s["iteration"] == r["iteration"] and s["input"] == r["input"] and s["attempt"] == 1]
        assert len(again) == 1 and not again[0]["failed"] and np.isfinite(again[0]["effect_y"])
    assert RunFolder(tmp_path / "retry").summary()["experiences"] == 1 + 30 * 2 == \
        RunFolder(tmp_path / "retry").evaluations()[-1].n_train
    config = RunConfig(task=FLAKY_SPEC, n_iter=30, k=2, seed=1, execution_retries=1)
    complete = logged_iterations(rows, config)
    assert sorted(complete) == list(range(31))
    last_failed = max(i for i, r in enumerate(rows) if r["failed"] and r["iteration"] > 0)
    cut = logged_iterations(rows[:last_failed + 1], config)   # its retry not logged: that iteration is redone
    assert max(cut) == rows[last_failed]["iteration"] - 1


def test_a_run_whose_executions_mostly_fail_stops_in_one_line_with_a_complete_log(tmp_path):
    result = musel_run("--in-process", "--task", str(REPO / "tests" / "tasks" / "flaky.py") + ":BROKEN", *RUN,
                       "--runs-dir", str(tmp_path), "--run-id", "broken")
    assert result.returncode == 1
    errors = [line for line in result.stderr.splitlines() if line.startswith("musel-run: error")]
    assert len(errors) == 1 and "executions failed" in errors[0] and flaky.REASON in errors[0], result.stderr
    folder = RunFolder(tmp_path / "broken")
    rows, summary = folder.experiences(), folder.summary()
    assert not summary["completed"] and summary["failed_executions"] == sum(r["failed"] for r in rows)
    assert len(rows) >= MIN_ATTEMPTS and sum(r["failed"] for r in rows) > len(rows) / 2


def test_on_the_graph_the_failing_task_node_gives_the_in_process_run(skipped, tmp_path):
    """The flaky task served by its own node (its reasons over Execute), learner and selector as usual: the same
    attempts, failures and learned rows as in-process."""
    run_dir, _ = skipped
    domain = graph_domain()
    env = dict(os.environ, ROS_DOMAIN_ID=domain)
    task_node = subprocess.Popen([str(VENV_BIN / "python"), str(REPO / "tests" / "tasks" / "flaky.py"), "FLAKY"],
                                 env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        result = subprocess.run(
            ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--only", "learner,selector",
             "--", str(VENV_BIN / "musel-run"), "--task", FLAKY_SPEC, *RUN, "--runs-dir", str(tmp_path), "--run-id",
             "graph"], capture_output=True, text=True, timeout=300, env=env)
    finally:
        task_node.terminate()
        task_node.wait(timeout=30)
    assert result.returncode == 0, result.stderr
    assert np.array_equal(table(tmp_path / "graph"), table(run_dir), equal_nan=True)
    assert [r["failure"] for r in RunFolder(tmp_path / "graph").experiences()] == [
        r["failure"] for r in RunFolder(run_dir).experiences()]


def test_in_a_lockstep_group_runs_that_fail_differently_run_as_alone(tmp_path):
    """Seeds fail on different iterations, so their models hold different numbers of samples: the group trains
    them by size, and each run's rows equal its run alone. Seed 0 twice: each run has a task of its own (FLAKY
    remembers what it executed: one object for both would let the second run's failing inputs succeed at once)."""
    spec = tmp_path / "group.yaml"
    runs = [{"run_id": f"s{seed}", "run": {"task": FLAKY_SPEC, "seed": seed, "n_iter": 12, "k": 2, "eval_every": 12}}
            for seed in (0, 1, 2)]
    runs.append({"run_id": "s0-again", "run": dict(runs[0]["run"])})
    spec.write_text(yaml.safe_dump({"runs": runs}))
    group = musel_run("--group", str(spec), "--runs-dir", str(tmp_path / "group"))
    assert group.returncode == 0, group.stderr
    counts = {RunFolder(tmp_path / "group" / f"s{seed}").summary()["experiences"] for seed in (0, 1, 2)}
    assert len(counts) > 1, "the seeds' runs learned different numbers of rows"
    assert np.array_equal(table(tmp_path / "group" / "s0-again"), table(tmp_path / "group" / "s0"), equal_nan=True)
    for seed in (0, 1, 2):
        alone = musel_run("--in-process", "--task", FLAKY_SPEC, "--seed", str(seed), "--n-iter", "12", "--k", "2",
                          "--eval-every", "12", "--no-progress", "--runs-dir", str(tmp_path / "alone"), "--run-id",
                          f"s{seed}")  # a process per run: FLAKY remembers, and a process loads a task file once
        assert alone.returncode == 0, alone.stderr
        assert np.array_equal(table(tmp_path / "group" / f"s{seed}"), table(tmp_path / "alone" / f"s{seed}"),
                              equal_nan=True)
