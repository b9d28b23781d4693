"""A slow robot, end to end, as a user runs one: a task of about 1 s per execution and no test grid
(tests/tasks/robot.py) on the graph, with a held-out set, a budget and the default stopping rule; stopped by
SIGTERM mid-run, resumed on the same graph, ended by its rule; then its model, from the run folder, answers
`musel-model predict` and model_node with the numbers the learner gives for the same inputs at the end."""
import os
import signal
import subprocess

import numpy as np
import pytest

from conftest import REPO, VENV_BIN, graph_domain
from logutil import wait_for_experiences
from musel_ros.log.reader import read_log
from musel_ros.names import DIAGNOSTICS_TOPIC, PREDICT_SERVICE
from musel_ros.run.folder import RunFolder
from runutil import musel_model_predict, musel_run

TASK_NODE = REPO / "tests" / "tasks" / "robot.py"
HOLDOUT, BUDGET = 5, 60
RUN = ("--task", "served", "--holdout", str(HOLDOUT), "--budget-executions", str(BUDGET), "--n-iter", "1000",
       "--eval-every", "1", "--no-progress")
STOP_AFTER = 6  # experiences logged before the SIGTERM
START_S = 120.0


def predict_over_ros(context, service: str, inputs: np.ndarray):
    from musel_msgs.srv import Predict
    from musel_ros.ros.node_support import flat
    from rosutil import Graph

    graph = Graph(context)
    try:
        answer = graph.call(Predict, service, Predict.Request(rows=len(inputs), inputs=flat(inputs)), timeout=START_S)
    finally:
        graph.close()
    assert answer.success, answer.message
    return np.reshape(answer.mean, (len(inputs), -1)), np.reshape(answer.std, (len(inputs), -1))


@pytest.fixture(scope="module")
def robot_run(tmp_path_factory):
    """(the run folder, the output of its SIGTERMed first part, its exit status, the resumed part's result, the
    learner's (mean, std) over the held-out inputs after the run, model_node's)."""
    import rclpy

    tmp = tmp_path_factory.mktemp("robot")
    env = {**os.environ, "ROS_DOMAIN_ID": graph_domain()}
    processes = [subprocess.Popen([str(VENV_BIN / "python"), str(TASK_NODE), "ROBOT"], env=env,
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL),
                 subprocess.Popen(["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id",
                                   env["ROS_DOMAIN_ID"], "--only", "learner,selector", "--log-dir", str(tmp / "nodes")],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)]
    folder = RunFolder(tmp / "runs" / "robot")
    context = rclpy.context.Context()
    try:
        first = subprocess.Popen([str(VENV_BIN / "musel-run"), *RUN, "--runs-dir", str(folder.path.parent),
                                  "--run-id", "robot"], env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                 text=True)
        assert wait_for_experiences(folder.path / "experiences.mcap", STOP_AFTER, START_S), "no experiences logged"
        first.send_signal(signal.SIGTERM)
        stopped = first.communicate(timeout=60)
        stopped_summary = folder.summary()
        resumed = musel_run("--resume", folder.path, "--no-progress", env=env)
        with np.load(folder.holdout_path) as saved:
            inputs = saved["inputs"]
        rclpy.init(context=context, domain_id=int(env["ROS_DOMAIN_ID"]))
        learner = predict_over_ros(context, PREDICT_SERVICE, inputs)
        model_node = subprocess.Popen([str(VENV_BIN / "model_node"), "--ros-args", "-p",
                                       f"run_folder:={folder.path}"], env=env, stdout=subprocess.DEVNULL,
                                      stderr=subprocess.DEVNULL)
        processes.append(model_node)
        served = predict_over_ros(context, "/musel/model/predict", inputs)
    finally:
        rclpy.try_shutdown(context=context)
        for process in processes:
            process.terminate()
        for process in processes:
            process.wait(timeout=60)
    return folder, (first.returncode, stopped[1], stopped_summary), resumed, learner, served


def test_sigterm_stops_the_run_with_a_complete_log_and_its_model(robot_run):
    folder, (status, stderr, summary), _, _, _ = robot_run
    assert status == 130, stderr
    assert not summary["completed"] and summary["experiences"] >= STOP_AFTER
    assert summary["measure"] == "holdout"


def test_the_resumed_run_is_ended_by_the_default_rule_before_its_budget(robot_run):
    folder, _, resumed, _, _ = robot_run
    assert resumed.returncode == 0, resumed.stderr
    summary = folder.summary()
    assert summary["completed"] and summary["ended_by"].startswith("stopped by prequential_plateau"), summary
    assert HOLDOUT + summary["experiences"] < BUDGET
    assert folder.config()["stopping"].startswith("prequential_plateau")  # auto, on a task without a grid
    evaluations = folder.evaluations()
    assert [e.iteration for e in evaluations] == list(range(1, evaluations[-1].iteration + 1))
    assert folder.rmse_plot.stat().st_size > 0


def test_the_runs_model_answers_musel_model_and_model_node_with_the_learners_numbers(robot_run, tmp_path):
    folder, _, _, (mean, std), (served_mean, served_std) = robot_run
    with np.load(folder.holdout_path) as saved:
        inputs, effects = saved["inputs"], saved["effects"]
    # the learner's final evaluation is its RMSE over the held-out set
    assert folder.evaluations()[-1].rmse == pytest.approx(float(np.sqrt(np.mean((mean - effects) ** 2))), rel=1e-9)
    table = tmp_path / "inputs.csv"
    table.write_text("u,v\n" + "".join(f"{float(u)!r},{float(v)!r}\n" for u, v in inputs))
    rows = musel_model_predict(folder.path, table, tmp_path / "predicted.csv")
    np.testing.assert_array_equal([[float(r["dx_mean"]), float(r["dy_mean"])] for r in rows], mean)
    np.testing.assert_array_equal([[float(r["dx_std"]), float(r["dy_std"])] for r in rows], std)
    np.testing.assert_array_equal(served_mean, mean)
    np.testing.assert_array_equal(served_std, std)


def test_the_runs_bag_holds_every_nodes_diagnostics(robot_run):
    folder = robot_run[0]
    statuses = {}
    for segment in folder.log_segments():
        for message in read_log(segment, topics=[DIAGNOSTICS_TOPIC]).on(DIAGNOSTICS_TOPIC):
            statuses.update({s.name: s for s in message.status})
    assert {"/musel/sim", "/musel/learner", "/musel/selector"} <= set(statuses)
    assert statuses["/musel/learner"].message == "active"
    assert any(kv.key == "family" for kv in statuses["/musel/learner"].values)  # it has trained
    assert any(kv.key == "executions_per_second" for kv in statuses["/musel/sim"].values)
