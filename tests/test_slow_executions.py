"""A task's execution time sets the graph's Execute timeout (musel_ros.task.space.execute_timeout): a task that takes 2 s
per execution and says so runs under a call timeout of 10 s with k = 6 (12 s per Execute); the same task not saying
it times out; one that hangs past its time is a lost node, as a sim that went away. (The call timeout is every
call's: 10 s leaves the learner's first training round room on a loaded machine, where 3 s and 6 s did not: at 6 s
the first Train timed out before the Execute under test, in a fresh-clone suite with 1027 s of busy CPU.)"""
import os
import subprocess

import pytest

from conftest import REPO, VENV_BIN, graph_domain
from musel_ros.run.folder import RunFolder
from musel_ros.task.space import execute_timeout

TASK = str(REPO / "tests" / "tasks" / "slow.py")
CALL_TIMEOUT_S = 10
K = 6  # K x 2 s per Execute: over CALL_TIMEOUT_S


def test_the_timeout_is_the_call_timeout_plus_each_rows_time():
    assert execute_timeout(4, 2.5, 60.0) == 70.0 and execute_timeout(4, 0.0, 60.0) == 60.0


def run_against(served: str, tmp_path, *run_args):
    """musel-run (spec: the file's SLOW, for the grid) on a graph whose task node serves `served`."""
    domain = graph_domain()
    env = dict(os.environ, ROS_DOMAIN_ID=domain)
    node = subprocess.Popen([str(VENV_BIN / "python"), TASK, served], env=env, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        return subprocess.run(
            ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--only", "learner,selector",
             "--", str(VENV_BIN / "musel-run"), "--task", f"{TASK}:SLOW", "--eval-every", "1",
             "--call-timeout", str(CALL_TIMEOUT_S), "--no-progress", "--runs-dir", str(tmp_path), "--run-id", served,
             *run_args], capture_output=True, text=True, timeout=240, env=env)
    finally:
        node.kill()  # a hanging execution holds the node's only thread
        node.wait(timeout=30)


@pytest.mark.parametrize("served, completes", [("SLOW", True), ("UNSAID", False)])
def test_a_slow_task_runs_when_it_says_how_long_an_execution_takes(tmp_path, served, completes):
    result = run_against(served, tmp_path, "--k", str(K), "--n-iter", "1", "--max-reconnects", "0")
    assert (result.returncode == 0) == completes, result.stderr
    if completes:
        assert RunFolder(tmp_path / served).summary()["experiences"] == 1 + K
        assert RunFolder(tmp_path / served).config()["execution_time_s"] == 2.5
    else:
        assert f"/musel/sim/execute did not answer within {CALL_TIMEOUT_S} s" in result.stderr


def test_an_execution_that_hangs_past_its_time_is_a_lost_node(tmp_path):
    result = run_against("HANGING", tmp_path, "--n-iter", "2", "--max-reconnects", "0")
    errors = [line for line in result.stderr.splitlines() if line.startswith("musel-run: error")]
    assert result.returncode == 1 and len(errors) == 1, result.stderr
    assert f"/musel/sim/execute did not answer within {CALL_TIMEOUT_S + 2.5:g} s" in errors[0]
    folder = RunFolder(tmp_path / "HANGING")
    assert folder.summary()["experiences"] == 2 and not folder.summary()["completed"]  # init and iteration 1 kept
