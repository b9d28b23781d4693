"""The model a run learned, used after the run: the run folder keeps it (model.pt), and `load_run`, `musel-model`
and `model_node` give back the numbers the learner had at the end: each predicts the test grid to the run's own
final evaluation, and all three agree bit for bit. What is not a run's model is refused in one line."""
import csv
import io
import os
import subprocess

import numpy as np
import pytest
import torch
import yaml

from conftest import VENV_BIN, graph_domain
from musel_ros.model import checkpoints
from musel_ros.run import load_run
from musel_ros.run.config import RunConfig
from musel_ros.run.folder import RunFolder
from musel_ros.run.task_kinds import grid_source
from musel_ros.task import test_grid as test_grids
from runutil import musel_model_predict, musel_run_here

GRID = ("2", "3", "3")
NODE_START_S = 60.0


@pytest.fixture(scope="module")
def finished_run(tmp_path_factory):
    """A short in-process run, its folder and its test grid."""
    runs = tmp_path_factory.mktemp("runs")
    done = musel_run_here("--in-process", "--n-iter", "12", "--eval-every", "6", "--grid", *GRID, "--runs-dir", runs,
                          "--run-id", "short", "--no-progress")
    assert done.returncode == 0, done.stderr
    config = RunConfig(grid=tuple(map(int, GRID)))
    return RunFolder(runs / "short"), test_grids.load(grid_source(config.task_ref()), config.grid, progress=False)


def final_rmse(folder: RunFolder) -> float:
    return folder.evaluations()[-1].rmse


def rmse(mean, grid) -> float:
    return float(np.sqrt(np.mean((np.asarray(mean) - grid.effects) ** 2)))


def test_the_run_keeps_its_model_and_it_predicts_the_runs_final_evaluation(finished_run):
    folder, grid = finished_run
    model = load_run(folder.path)
    assert model.family == "svdkl" and model.n_samples == 13  # m_init 1 + 12 iterations
    assert rmse(model.predict(grid.inputs).mean, grid) == pytest.approx(final_rmse(folder), rel=1e-12)


def test_musel_model_predict_writes_the_models_numbers_beside_the_inputs(finished_run, tmp_path):
    folder, grid = finished_run
    inputs = tmp_path / "inputs.csv"
    with open(inputs, "w", newline="") as f:
        writer = csv.writer(f)
        writer.writerow(["label", "pos_y", "alpha", "pos_x"])  # any order, with a column of the user's own
        for i, (alpha, x, y) in enumerate(grid.inputs):
            writer.writerow([f"p{i}", repr(float(y)), repr(float(alpha)), repr(float(x))])
    rows = musel_model_predict(folder.path, inputs, tmp_path / "predicted.csv")
    assert [r["label"] for r in rows] == [f"p{i}" for i in range(len(grid.inputs))]
    expected = load_run(folder.path).predict(grid.inputs)
    mean = np.array([[float(r["dx_mean"]), float(r["dy_mean"])] for r in rows])
    std = np.array([[float(r["dx_std"]), float(r["dy_std"])] for r in rows])
    np.testing.assert_array_equal(mean, expected.mean)
    np.testing.assert_array_equal(std, expected.std)
    np.testing.assert_array_equal([float(r["sigma"]) for r in rows], expected.sigma)
    assert rmse(mean, grid) == pytest.approx(final_rmse(folder), rel=1e-12)


def test_musel_model_describe_names_the_task_and_the_model(finished_run):
    folder, _ = finished_run
    done = subprocess.run([str(VENV_BIN / "musel-model"), "describe", str(folder.path)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    assert "svdkl" in done.stdout and "13 samples" in done.stdout and "alpha [rad]" in done.stdout


def broken(kind: str, folder: RunFolder, tmp_path) -> tuple:
    """A folder of the kind, and words its one-line refusal says."""
    target = tmp_path / kind
    if kind == "not a run":
        target.mkdir()
        (target / "notes.txt").write_text("nothing of a run")
        return target, "not a run folder"
    target.mkdir()
    (target / "config.yaml").write_text(yaml.safe_dump(folder.config()))
    data = folder.model_path.read_bytes()
    if kind == "no model":
        return target, "the run kept no model"
    if kind == "truncated":
        (target / "model.pt").write_bytes(data[: len(data) // 2])
        return target, "damaged or truncated checkpoint"
    state = checkpoints.read(folder.model_path)  # "another version": the same model under a format of the future
    buffer = io.BytesIO()
    torch.save({**state, "format": 99}, buffer)
    (target / "model.pt").write_bytes(checkpoints.MAGIC + buffer.getvalue())
    return target, "a checkpoint of format 99, this version reads 4"


@pytest.mark.parametrize("kind", ["not a run", "no model", "truncated", "another version"])
def test_what_is_not_a_runs_model_is_refused_in_one_line(finished_run, tmp_path, kind):
    target, words = broken(kind, finished_run[0], tmp_path)
    with pytest.raises(ValueError, match=words) as refused:
        load_run(target)
    assert "\n" not in str(refused.value)
    done = subprocess.run([str(VENV_BIN / "musel-model"), "describe", str(target)], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 1 and len(done.stderr.strip().splitlines()) == 1 and words in done.stderr


def test_inputs_that_do_not_fit_the_task_are_named(finished_run, tmp_path):
    inputs = tmp_path / "inputs.csv"
    inputs.write_text("alpha,pos_x\n0.1,0.5\n")
    done = subprocess.run([str(VENV_BIN / "musel-model"), "predict", str(finished_run[0].path), "--inputs",
                           str(inputs)], capture_output=True, text=True, timeout=120)
    assert done.returncode == 1 and "no column pos_y" in done.stderr and len(done.stderr.splitlines()) == 1


def test_model_node_serves_the_runs_model_to_a_planner(finished_run):
    """model_node as a user starts it, in a domain of its own; a planner's client calls Predict and DescribeTask."""
    import rclpy

    from musel_msgs.srv import DescribeTask, Predict
    from musel_ros.ros.node_support import flat
    from rosutil import Graph

    folder, grid = finished_run
    domain = graph_domain()
    node = subprocess.Popen([str(VENV_BIN / "model_node"), "--ros-args", "-p", f"run_folder:={folder.path}"],
                            env={**os.environ, "ROS_DOMAIN_ID": domain}, stdout=subprocess.PIPE,
                            stderr=subprocess.STDOUT, text=True)
    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=int(domain))
    graph = Graph(context)
    try:
        predicted = graph.call(Predict, "/musel/model/predict",
                               Predict.Request(rows=len(grid.inputs), inputs=flat(grid.inputs)), timeout=NODE_START_S)
        described = graph.call(DescribeTask, "/musel/model/describe_task", DescribeTask.Request())
        refused = graph.call(Predict, "/musel/model/predict", Predict.Request(rows=2, inputs=flat([0.1, 0.5, 0.0])))
    finally:
        graph.close()
        rclpy.shutdown(context=context)
        node.terminate()
        output = node.communicate(timeout=30)[0]
    assert predicted.success, predicted.message
    expected = load_run(folder.path).predict(grid.inputs)
    np.testing.assert_array_equal(np.reshape(predicted.mean, (-1, 2)), expected.mean)
    np.testing.assert_array_equal(np.reshape(predicted.std, (-1, 2)), expected.std)
    np.testing.assert_array_equal(predicted.sigma, expected.sigma)
    assert rmse(np.reshape(predicted.mean, (-1, 2)), grid) == pytest.approx(final_rmse(folder), rel=1e-12)
    assert described.success and described.description.task == "one_sphere"
    assert [d.name for d in described.description.inputs] == ["alpha", "pos_x", "pos_y"]
    assert not refused.success and "inputs" in refused.message  # 2 rows announced, one given: the node serves on
    assert node.returncode == 0 and "serving the svdkl model" in output, output


def test_model_node_without_a_model_stops_at_start_with_one_line(tmp_path):
    done = subprocess.run([str(VENV_BIN / "model_node"), "--ros-args", "-p", f"run_folder:={tmp_path}"],
                          capture_output=True, text=True, timeout=60, env={**os.environ, "ROS_DOMAIN_ID": graph_domain()})
    errors = [line for line in done.stderr.splitlines() if line.strip()]
    assert done.returncode == 2 and len(errors) == 1 and "not a run folder" in errors[0], done.stderr
