"""The whole graph: three real nodes plus the orchestrator loop, in one process and as separate processes."""
import contextlib
import dataclasses
import os
import signal
import subprocess
import time
from importlib import metadata

import numpy as np
import pytest
import yaml
from rclpy.executors import MultiThreadedExecutor

from conftest import REPO, VENV_BIN, graph_domain
from logutil import wait_for_experiences
from runutil import musel_run, musel_run_here
from musel_ros.world import test_grid as test_grids
from musel_ros.run import load_run
from musel_ros.run.config import RunConfig
from musel_ros.run.in_process import InProcessBackend
from musel_ros.run.task_kinds import open_task
from musel_ros.run.loop import run_loop
from musel_ros.run.measures import Measures
from musel_ros.log.reader import experiences_table, read_log
from musel_ros.ros.convert import RecordCodec
from musel_ros.run.folder import RunFolder
from musel_ros.run.writer import RunWriter
from musel_ros.selection.strategies import PEER_STRATEGIES
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

CONFIG = RunConfig(n_iter=6, m_init=2, k=2, eval_every=3, grid=(2, 3, 3), strategy="musel", seed=3)
FIELDS = ("alpha", "pos_x", "pos_y", "effect_dx", "effect_dy", "sigma", "min_distance", "learning_progress",
          "utility", "iteration", "predicted_dx", "predicted_dy")


def table(path):
    rows = experiences_table(read_log(path))
    return np.array([[row[f] for f in FIELDS] for row in rows], dtype=float)


@pytest.fixture(scope="module")
def small_grid():
    return test_grids.load_or_create(CONFIG.world_config(), CONFIG.grid, workers=1, progress=False)


@contextlib.contextmanager
def graph_loop(config, grid, run_dir, domain_id=None):
    """Algorithm 1 against sim, learner and selector nodes in one process (one context, one executor; in this
    process's domain, or another so as not to meet a graph still up); yields the experience count, the learner's
    data and the markers a viewer received."""
    import rclpy

    from learner_node.node import LearnerNode
    from musel_ros.ros.graph_backend import GraphBackend
    from selector_node.node import SelectorNode
    from sim_node.node import SimNode

    from visualization_msgs.msg import MarkerArray

    from musel_ros.names import MARKERS_TOPIC

    context = rclpy.context.Context()
    rclpy.init(context=context, domain_id=domain_id)
    nodes = [SimNode(context=context), LearnerNode(context=context), SelectorNode(context=context),
             rclpy.create_node("viewer", context=context),
             rclpy.create_node("orchestrator", namespace="musel", context=context)]
    live_markers = []
    nodes[3].create_subscription(MarkerArray, MARKERS_TOPIC, live_markers.append, 100)
    executor = MultiThreadedExecutor(context=context)
    for node in nodes:
        executor.add_node(node)
    writer = RunWriter(RunFolder(run_dir), {"run": "graph"}, RecordCodec())
    try:
        backend = GraphBackend(nodes[-1], executor)
        backend.wait_until_ready(timeout=60, every_sim=True)  # as musel_ros.run.execute does first
        backend.acquire("integration-test", "tests/test_integration.py")
        backend.attach(writer)
        writer(config.world_config().scene_record())  # as execute does: the scene the markers are drawn in
        count = run_loop(backend, config, Measures.of(config, backend.task_space, grid), writer, progress=False)
        deadline = time.monotonic() + 10
        while len(live_markers) < config.n_iter + 1 and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
    finally:
        writer.close()
    try:
        learner = nodes[1].model
        yield {"dir": run_dir, "count": count, "inputs": learner.inputs, "effects": learner.effects,
               "live_markers": live_markers}
    finally:
        executor.shutdown()
        for node in nodes:
            node.destroy_node()
        rclpy.shutdown(context=context)


def in_process_table(config, grid, run_dir):
    writer = RunWriter(RunFolder(run_dir), {"run": "in-process"}, RecordCodec())
    backend = InProcessBackend(open_task(config.task_ref()), sink=writer)
    try:
        run_loop(backend, config, Measures.of(config, backend.task_space, grid), writer, progress=False)
    finally:
        writer.close()
        backend.close()
    return table(run_dir / "experiences.mcap")


@pytest.fixture(scope="module")
def graph_run(tmp_path_factory, small_grid):
    with graph_loop(CONFIG, small_grid, tmp_path_factory.mktemp("graph-run")) as run:
        yield run


def test_logged_experiences_equal_the_learners_data_and_the_sims_effects(graph_run):
    logged = table(graph_run["dir"] / "experiences.mcap")
    assert len(logged) == graph_run["count"] == CONFIG.m_init + CONFIG.n_iter * CONFIG.k
    assert np.array_equal(logged[:, 0:3], graph_run["inputs"])
    assert np.array_equal(logged[:, 3:5], graph_run["effects"])
    with PushWorld(WorldConfig()) as world:
        again = np.array([o.effect for o in world.push_batch(logged[:, 0:3])])
    assert np.array_equal(again, logged[:, 3:5])
    contents = read_log(graph_run["dir"] / "experiences.mcap")
    assert contents.complete
    assert len(contents.on("/musel/evaluation")) == CONFIG.n_iter // CONFIG.eval_every
    assert len(contents.on("/musel/learner/training_status")) == CONFIG.n_iter


def test_the_viewer_markers_are_published_live_as_they_are_logged(graph_run):
    contents = read_log(graph_run["dir"] / "experiences.mcap")
    logged = contents.on("/musel/markers")
    assert len(graph_run["live_markers"]) == len(logged) == CONFIG.n_iter + 1
    def arrows(arrays):
        return [[(p.x, p.y) for m in array.markers if m.ns == "push" for p in m.points] for array in arrays]

    assert arrows(graph_run["live_markers"]) == arrows(logged)
    assert len(arrows(logged)[-1]) == 2 * CONFIG.k  # start and end of each of the k pushes


def test_in_process_path_gives_the_same_experiences(graph_run, small_grid, tmp_path):
    assert np.array_equal(in_process_table(CONFIG, small_grid, tmp_path), table(graph_run["dir"] / "experiences.mcap"),
                          equal_nan=True)


# One peer per way the selector gets what it selects with (the selection math is tested in-process, tests/
# test_greedy_sampling.py, test_kernel_batch.py, test_prediction_oriented.py): the training effects and the
# predictions (igs), the features (lcmd), the features with a seeded draw (kmeanspp), the joint covariance (ivr).
GRAPH_PEERS = ("igs", "lcmd", "kmeanspp", "ivr")


@pytest.mark.parametrize("strategy", GRAPH_PEERS)
def test_a_peer_strategy_selects_on_the_graph_as_in_process(strategy, small_grid, tmp_path):
    """GSy and iGS take the training effects and the predictions, the kernel-batch peers the features (Features
    service), IVR and EPIG the joint covariance (JointCovariance service)."""
    assert strategy in PEER_STRATEGIES
    config = dataclasses.replace(CONFIG, strategy=strategy)
    with graph_loop(config, small_grid, tmp_path / "graph", domain_id=int(graph_domain())) as run:
        on_graph, count = table(run["dir"] / "experiences.mcap"), run["count"]
    assert np.array_equal(in_process_table(config, small_grid, tmp_path / "in-process"), on_graph, equal_nan=True)
    distances = on_graph[:, FIELDS.index("utility")]
    selected = ~np.isnan(distances)
    assert len(on_graph) == count and selected.sum() >= config.n_iter and np.all(distances[selected] > 0)


def error_lines(stderr):
    return [line for line in stderr.splitlines() if line.strip() and "pybullet build time" not in line]


def test_start_nodes_script_runs_a_short_experiment_across_processes(tmp_path):
    domain = graph_domain()
    # First a run whose settings the nodes do not run with (refused in one line, no folder), then a real one.
    both = ('"$0" --n-iter 1 --grid 2 3 3 --runs-dir "$1/refused" --no-progress --settings lp_normalization=window_mean;'
            ' echo "refused run exited $?" >&2;'
            ' exec "$0" --n-iter 4 --grid 2 3 3 --eval-every 2 --runs-dir "$1" --no-progress')
    result = subprocess.run(
        ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--", "bash", "-c", both,
         str(VENV_BIN / "musel-run"), str(tmp_path)], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "refused run exited 1" in result.stderr and not (tmp_path / "refused").exists()
    assert "lp_normalization='none' (run: 'window_mean')" in result.stderr
    (run_dir,) = tmp_path.iterdir()
    contents = read_log(run_dir / "experiences.mcap")
    assert contents.complete and len(contents.on("/musel/experience")) == 5
    config = yaml.safe_load((run_dir / "config.yaml").read_text())
    assert config["mode"] == "graph" and config["nodes"]["/musel/learner"]["m_train"] == 2000
    head = subprocess.run(["git", "-C", str(REPO), "rev-parse", "HEAD"], capture_output=True, text=True).stdout.strip()
    assert config["code"]["commit"] == head and config["code"]["version"] == metadata.version("musel_ros")
    assert (run_dir / "rmse.png").stat().st_size > 0 and "stopped" in result.stderr
    # The learner's model came over ROS into the run folder: it predicts the test grid to the final evaluation.
    grid = test_grids.load_or_create(WorldConfig(), (2, 3, 3), workers=1, progress=False)
    mean = load_run(run_dir).predict(grid.inputs).mean
    final = RunFolder(run_dir).evaluations()[-1]
    assert np.sqrt(np.mean((mean - grid.effects) ** 2)) == pytest.approx(final.rmse, rel=1e-12)


def test_ctrl_c_leaves_a_readable_log_with_every_experience(tmp_path):
    process = subprocess.Popen([str(VENV_BIN / "musel-run"), "--in-process", "--n-iter", "100000", "--grid", "2",
                                "3", "3", "--runs-dir", str(tmp_path), "--run-id", "stopped", "--no-progress"],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    assert wait_for_experiences(tmp_path / "stopped" / "experiences.mcap", 20), "the run logged no 20 experiences"
    process.send_signal(signal.SIGINT)
    out, err = process.communicate(timeout=60)
    assert process.returncode == 130, err
    (run_dir,) = tmp_path.iterdir()
    contents = read_log(run_dir / "experiences.mcap")
    summary = yaml.safe_load((run_dir / "summary.yaml").read_text())
    iterations = [m.iteration for m in contents.on("/musel/experience")]
    assert contents.complete and not summary["completed"]
    assert len(iterations) == summary["experiences"] >= 20
    assert iterations == list(range(len(iterations)))
    assert f"after {summary['experiences']} experiences" in out


@pytest.mark.parametrize("args, words", [
    (["--strategy", "greedy"], "unknown strategy"),
    (["--n-iter", "-1"], "n_iter must be at least 0"),
    (["--k", "600"], "k must be in"),
    (["--task", "three_sphere"], "task must be one of"),
])
def test_bad_options_exit_non_zero_with_one_line(args, words):
    result = musel_run("--in-process", *args)
    lines = error_lines(result.stderr)
    assert result.returncode == 2 and len(lines) == 1 and words in lines[0], result.stderr


def test_missing_nodes_are_named_in_one_line(tmp_path):
    env = dict(os.environ, ROS_DOMAIN_ID=graph_domain())
    result = musel_run("--n-iter", "1", "--grid", "2", "3", "3", "--wait-timeout", "1", "--runs-dir", str(tmp_path),
                     "--no-progress", env=env)
    lines = error_lines(result.stderr)
    assert result.returncode == 1 and len(lines) == 1, result.stderr
    assert "/musel/learner/train" in lines[0] and "/musel/selector/select" in lines[0]
    assert not any(tmp_path.iterdir()), "no run folder for a run that never started"


def test_a_run_setting_reaches_the_in_process_selector_and_is_recorded(tmp_path):
    """--settings md_space=metres changes what is selected (so it is not ignored) and config.yaml records it."""
    common = ["--in-process", "--n-iter", "12", "--grid", "2", "3", "3", "--eval-every", "12", "--no-progress"]
    for name, extra in (("default", []), ("metres", ["--settings", "md_space=metres"])):
        assert musel_run_here(*common, "--runs-dir", tmp_path, "--run-id", name, *extra).returncode == 0
    record = yaml.safe_load((tmp_path / "metres" / "config.yaml").read_text())
    assert record["run"]["settings"] == ["md_space=metres"] and record["selector"]["md_space"] == "metres"
    default, metres = (np.array([[r["alpha"], r["pos_x"], r["pos_y"]] for r in RunFolder(tmp_path / n).experiences()])
                       for n in ("default", "metres"))
    assert np.array_equal(default[0], metres[0]) and not np.array_equal(default, metres)
