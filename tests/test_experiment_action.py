"""The experiment action (/musel/run_experiment) on a real graph (start_nodes.sh --experiment: four node processes),
driven by an rclpy ActionClient written here: goal -> feedback -> result bitwise equal to musel-run on the same
graph, a cancel mid-run and a resume, a second goal refused naming the holder, a bad goal refused with musel-run's
line, and a node that outlives a client killed mid-goal."""
from __future__ import annotations

import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

from conftest import REPO, VENV_BIN, graph_domain
from musel_ros.log.reader import read_log
from musel_ros.run.folder import RunFolder

N_ITER = 40
RUN = {"n_iter": N_ITER, "grid": [2, 3, 3], "eval_every": 10, "seed": 4}
CLI = ["--n-iter", str(N_ITER), "--grid", "2", "3", "3", "--eval-every", "10", "--seed", "4", "--no-progress"]
COLUMNS = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy")
TIMEOUT = 180


def dataset(run_dir) -> np.ndarray:
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()])


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    """The graph with experiment_node (runs under runs/), its domain, and a client context in that domain. A node
    that ends is started again once (the SIGTERM test ends the experiment node; the graph stays up)."""
    import rclpy

    base = tmp_path_factory.mktemp("action")
    env = {**os.environ, "ROS_DOMAIN_ID": graph_domain()}
    process = subprocess.Popen(
        ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--experiment", "--experiment-args",
         f"-p runs_dir:={base / 'runs'}", "--log-dir", str(base / "nodes"), "--supervise", "1"],
        stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True, env=env)
    for line in process.stderr:  # until every node serves (the learner answers goals' lease checks)
        if "graph ready" in line:
            break
    else:
        pytest.fail(f"the graph did not start: logs in {base / 'nodes'}")
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=int(env["ROS_DOMAIN_ID"]))
    try:
        client = Client(context)
        assert client.action.wait_for_server(timeout_sec=120), "no /musel/run_experiment"
        yield client, base, env
    finally:
        client.node.destroy_node()
        rclpy.shutdown(context=context)
        process.terminate()
        process.wait(timeout=60)


class Client:
    """An ActionClient of RunExperiment, and a /rosout listener (where rejected goals are explained)."""

    def __init__(self, context):
        import rclpy
        from rcl_interfaces.msg import Log
        from rclpy.action import ActionClient
        from rclpy.executors import SingleThreadedExecutor

        from musel_msgs.action import RunExperiment

        self.node = rclpy.create_node("test_action_client", context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.action = ActionClient(self.node, RunExperiment, "/musel/run_experiment")
        self.rosout: list[str] = []
        self.node.create_subscription(Log, "/rosout", lambda m: self.rosout.append(m.msg), 100)
        self.Goal = RunExperiment.Goal

    def spin_until(self, done, timeout=TIMEOUT):
        deadline = time.monotonic() + timeout
        while not done():
            assert time.monotonic() < deadline, "timed out"
            self.executor.spin_once(timeout_sec=0.05)

    def send(self, feedback=None, **fields):
        """The goal handle (accepted or not); feedback messages go to the `feedback` list."""
        future = self.action.send_goal_async(
            self.Goal(**fields), feedback_callback=(lambda m: feedback.append((time.monotonic(), m.feedback)))
            if feedback is not None else None)
        self.spin_until(future.done)
        return future.result()

    def result(self, handle):
        future = handle.get_result_async()
        self.spin_until(future.done)
        return future.result()

    def rejection(self, count_before: int) -> str:
        self.spin_until(lambda: any("goal rejected" in m for m in self.rosout[count_before:]), timeout=10)
        return next(m for m in self.rosout[count_before:] if "goal rejected" in m)


@pytest.fixture(scope="module")
def completed(graph):
    """A goal run to the end, with its feedback."""
    client, base, _ = graph
    feedback = []
    started = time.monotonic()
    handle = client.send(feedback, run_id="whole", **RUN)
    assert handle.accepted
    answer = client.result(handle)
    return answer, feedback, time.monotonic() - started


def test_goal_feedback_result_and_bitwise_musel_run(graph, completed):
    from action_msgs.msg import GoalStatus

    client, base, env = graph
    answer, feedback, _ = completed
    assert answer.status == GoalStatus.STATUS_SUCCEEDED
    result = answer.result
    assert result.completed and result.experiences == N_ITER + 1
    assert result.run_folder == str(base / "runs" / "whole")
    assert RunFolder(result.run_folder).summary()["final_rmse"] == result.final_rmse
    assert result.measure == "grid" and result.ended_by == "n_iter"  # the run went to its end
    assert {f.measure for _, f in feedback if np.isfinite(f.rmse)} == {"grid"}
    iterations = [f.iteration for _, f in feedback]
    assert iterations == sorted(iterations) and iterations[-1] == N_ITER and len(feedback) >= 5
    last = feedback[-1][1]
    assert last.samples == N_ITER + 1 and last.rmse == result.final_rmse and last.eta_s == 0.0
    assert all(f.iterations_per_second > 0 for _, f in feedback if f.iteration > 1)
    evaluated = [f for _, f in feedback if np.isfinite(f.rmse)]
    assert evaluated[0].iteration == 10  # the first evaluation's RMSE is sent at once
    # At most one message per feedback_period (0.25 s) between evaluations, and one per evaluation.
    stamps = [t for t, _ in feedback]
    assert len(feedback) <= (stamps[-1] - stamps[0]) / 0.25 + N_ITER // 10 + 2
    musel_run = subprocess.run([str(VENV_BIN / "musel-run"), *CLI, "--runs-dir", str(base / "cli"), "--run-id",
                                "cli"], capture_output=True, text=True, timeout=TIMEOUT, env=env)
    assert musel_run.returncode == 0, musel_run.stderr
    assert np.array_equal(dataset(result.run_folder), dataset(base / "cli" / "cli"))


def test_a_cancel_stops_with_a_complete_log_and_a_resume_finishes_it(graph, completed):
    from action_msgs.msg import GoalStatus

    client, base, _ = graph
    feedback = []
    handle = client.send(feedback, run_id="cancelled", **RUN)
    assert handle.accepted
    client.spin_until(lambda: any(f.iteration >= 5 for _, f in feedback))
    asked = time.monotonic()
    cancel = handle.cancel_goal_async()
    client.spin_until(cancel.done)
    answer = client.result(handle)
    latency = time.monotonic() - asked
    assert answer.status == GoalStatus.STATUS_CANCELED and latency < 10
    result = answer.result
    assert not result.completed and "resume" in result.message and 5 <= result.experiences < N_ITER
    folder = RunFolder(result.run_folder)
    assert read_log(folder.log_segments()[0]).complete and folder.summary()["completed"] is False
    resumed = client.result(client.send(resume=result.run_folder))
    assert resumed.status == GoalStatus.STATUS_SUCCEEDED and resumed.result.completed
    assert len(folder.log_segments()) == 2
    assert np.array_equal(dataset(folder.path), dataset(completed[0].result.run_folder))


def test_a_goal_while_a_run_holds_the_graph_is_refused_naming_the_holder(graph):
    client, base, env = graph
    feedback = []
    first = client.send(feedback, run_id="holder", **{**RUN, "n_iter": 400})
    assert first.accepted
    client.spin_until(lambda: len(feedback) >= 2)  # running: the run holds the lease
    before = len(client.rosout)
    assert not client.send(**RUN).accepted
    assert "the graph is in use by experiment_node" in client.rejection(before)
    other = subprocess.run([str(VENV_BIN / "musel-run"), *CLI, "--runs-dir", str(base / "cli"), "--run-id", "other"],
                           capture_output=True, text=True, timeout=TIMEOUT, env=env)
    assert other.returncode == 1 and "the graph is in use by experiment_node holder" in other.stderr
    cancel = first.cancel_goal_async()
    client.spin_until(cancel.done)
    client.result(first)


def test_a_bad_goal_is_refused_with_musel_runs_line(graph):
    client, _, _ = graph
    before = len(client.rosout)
    assert not client.send(strategy="musle").accepted
    cli = subprocess.run([str(VENV_BIN / "musel-run"), "--strategy", "musle"], capture_output=True, text=True,
                         timeout=60)
    assert cli.returncode == 2
    reason = cli.stderr.strip().removeprefix("musel-run: error: ")
    assert client.rejection(before) == f"goal rejected: {reason}"


def test_the_node_outlives_a_client_killed_mid_goal(graph):
    client, base, env = graph
    script = textwrap.dedent("""
        import rclpy, sys
        from rclpy.action import ActionClient
        from musel_msgs.action import RunExperiment
        rclpy.init()
        node = rclpy.create_node("doomed_client")
        action = ActionClient(node, RunExperiment, "/musel/run_experiment")
        action.wait_for_server()
        got = []
        action.send_goal_async(RunExperiment.Goal(run_id="orphan", n_iter=30, grid=[2, 3, 3], eval_every=10),
                               feedback_callback=lambda m: got.append(m))
        while len(got) < 2:
            rclpy.spin_once(node, timeout_sec=0.1)
        print("running", flush=True)
        rclpy.spin(node)
    """)
    doomed = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True, env=env)
    assert doomed.stdout.readline().strip() == "running"
    doomed.send_signal(signal.SIGKILL)
    doomed.wait()
    deadline = time.monotonic() + TIMEOUT
    while True:  # refused while the orphaned run goes on, then served again
        handle = client.send(run_id="after", **{**RUN, "n_iter": 5})
        if handle.accepted:
            break
        assert time.monotonic() < deadline
        time.sleep(1.0)
    assert client.result(handle).result.completed
    assert RunFolder(base / "runs" / "orphan").summary()["completed"] is True


def test_a_sigterm_mid_run_ends_the_node_within_2_s_leaving_a_resumable_run(graph, completed):
    """Last in this module: it ends the module's experiment node. The run stops as on a cancel; musel-run --resume
    finishes it on the same graph with the uninterrupted run's dataset."""
    client, base, env = graph
    feedback = []
    handle = client.send(feedback, run_id="terminated", **RUN)
    assert handle.accepted
    client.spin_until(lambda: any(f.iteration >= 3 for _, f in feedback))
    pid = int((base / "nodes" / "experiment_node.pid").read_text())
    os.kill(pid, signal.SIGTERM)
    sent = time.monotonic()
    while os.path.exists(f"/proc/{pid}") and "zombie" not in open(f"/proc/{pid}/status").read().lower():
        assert time.monotonic() - sent < 2.0, "experiment_node outlived its SIGTERM by 2 s"
        time.sleep(0.02)
    folder = RunFolder(base / "runs" / "terminated")
    assert read_log(folder.log_segments()[0]).complete and folder.summary()["completed"] is False
    resumed = subprocess.run([str(VENV_BIN / "musel-run"), "--resume", str(folder.path), "--no-progress"],
                             capture_output=True, text=True, timeout=TIMEOUT, env=env)
    assert resumed.returncode == 0, resumed.stderr
    assert np.array_equal(dataset(folder.path), dataset(completed[0].result.run_folder))


def test_the_goal_defaults_are_musel_runs():
    """The .action's defaults, written in the interface for `ros2 action send_goal "{}"`, are RunConfig's."""
    import dataclasses

    from musel_msgs.action import RunExperiment
    from experiment_node.node import GOAL_FIELDS
    from musel_ros.run.config import RunConfig

    goal, defaults = RunExperiment.Goal(), {f.name: f.default for f in dataclasses.fields(RunConfig)}
    for name in GOAL_FIELDS:
        value = getattr(goal, name)
        assert (list(value) if name in ("grid", "settings") else value) == \
            (list(defaults[name]) if name in ("grid", "settings") else defaults[name]), name
    assert goal.sims == 1 and goal.resume == "" and goal.run_id == ""
