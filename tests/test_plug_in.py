"""A task of your own plugs in without changing learner, selector or orchestrator: the planar-arm example
(examples/planar_arm.py, two angles in, three effects out) runs in-process and on the graph, with the same
experiences, and its log names the example's dimensions."""
import os
import re
import subprocess

import numpy as np
import pytest

from conftest import REPO, VENV_BIN, graph_domain
from runutil import musel_run_here
from musel_ros.run.config import RunConfig
from musel_ros.run.folder import RunFolder
from musel_ros.task import EffectDimension, InputDimension, TaskSpace
from musel_ros.run.task_refs import load_task, task_ref

SPEC = str(REPO / "examples" / "planar_arm.py") + ":TASK"
# The defaults (each effect's scale from the test grid, musel_ros.model.scales; the model auto), but auto with one
# exact GP and short fits, as cheap as the test can have it; the learner node runs with the same settings.
AUTO = {"auto_kernels": "rbf", "refit_iterations": "10"}
RUN = ["--task", SPEC, "--n-iter", "12", "--k", "2", "--eval-every", "6", "--grid", "6", "6", "--seed", "2",
       "--no-progress", "--settings", *(f"{k}={v}" for k, v in AUTO.items())]
LEARNER_ARGS = " ".join(f"-p {k}:=[{v}]" if k == "auto_kernels" else f"-p {k}:={v}" for k, v in AUTO.items())
COLUMNS = ("iteration", "q1", "q2", "effect_x", "effect_y", "effect_phi", "sigma", "utility")


def dataset(run_dir):
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()])


def test_the_example_is_a_task_with_its_own_shape_and_checked_inputs():
    task = load_task(SPEC)
    space = task.task_space
    assert (space.input_dim, space.encoded_dim, space.effect_dim) == (2, 4, 3)
    outcome = task.execute([[0.0, np.pi / 2]])  # shoulder straight ahead, elbow at a right angle
    assert np.allclose(outcome.effects, [[0.30, 0.25, np.pi / 2]])
    with pytest.raises(ValueError, match="q2=3 rad is outside the valid range"):
        task.execute([[0.0, 3.0]])
    with pytest.raises(ValueError, match="has no NOPE"):
        load_task(str(REPO / "examples" / "planar_arm.py") + ":NOPE")
    with pytest.raises(ValueError, match="one_sphere, two_sphere, box, a task of your own .* or served"):
        task_ref("planar")


@pytest.fixture(scope="module")
def in_process(tmp_path_factory):
    runs = tmp_path_factory.mktemp("runs")
    result = musel_run_here("--in-process", *RUN, "--runs-dir", runs, "--run-id", "arm")
    assert result.returncode == 0, result.stderr
    return runs / "arm"


def test_in_process_the_run_learns_the_example_and_logs_its_dimensions(in_process):
    rows = RunFolder(in_process).experiences()
    assert len(rows) == 1 + 12 * 2
    truth = load_task(SPEC).execute(np.array([[r["q1"], r["q2"]] for r in rows])).effects
    assert np.array_equal(truth, [[r["effect_x"], r["effect_y"], r["effect_phi"]] for r in rows])
    evaluations = RunFolder(in_process).evaluations()
    assert [e.iteration for e in evaluations] == [6, 12] and len(evaluations[0].rmse_per_output) == 3
    assert evaluations[-1].rmse < evaluations[0].rmse * 2  # trained, not diverged (a 25-point start)
    scales = RunFolder(in_process).config()["effect_scales"]
    assert [scales[d]["source"] for d in ("x", "y", "phi")] == ["test grid"] * 3 and scales["phi"]["unit"] == "rad"
    summary = RunFolder(in_process).summary()   # metres and radians: each in its unit, and a units-free figure
    assert {d: e["unit"] for d, e in summary["final_rmse_per_effect"].items()} == {"x": "m", "y": "m", "phi": "rad"}
    assert summary["final"].startswith(f"normalised RMSE {summary['final_nrmse']:.3g} (x ")
    assert summary["final_nrmse"] == pytest.approx(evaluations[-1].nrmse) and evaluations[-1].nrmse > 0


def test_on_the_graph_the_example_node_serves_the_task_and_the_run_equals_in_process(in_process, tmp_path):
    """Named by its file (musel-run loads it for the hash and the grid) and as `served` (known only from the graph,
    its test grid executed through the example node, as a robot's would be): both equal the in-process run, so the
    learner node took each effect's scale from the run's test grid as the in-process model did."""
    domain = graph_domain()
    env = dict(os.environ, ROS_DOMAIN_ID=domain)
    served = [str(VENV_BIN / "musel-run"), *RUN, "--task", "served", "--runs-dir", str(tmp_path), "--run-id", "served"]
    both = f'"$@" --runs-dir {tmp_path} --run-id arm && MUSEL_CACHE_DIR={tmp_path / "cache"} {" ".join(served)}'
    task_node = subprocess.Popen([str(VENV_BIN / "python"), str(REPO / "examples" / "planar_arm.py")], env=env,
                                 stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        result = subprocess.run(
            ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--only", "learner,selector",
             "--learner-args", LEARNER_ARGS, "--", "bash", "-c", both, "musel-run",
             str(VENV_BIN / "musel-run"), *RUN], capture_output=True, text=True, timeout=300, env=env)
    finally:
        task_node.terminate()
        task_node.wait(timeout=30)
    assert result.returncode == 0, result.stderr
    assert np.array_equal(dataset(tmp_path / "arm"), dataset(in_process), equal_nan=True)
    assert np.array_equal(dataset(tmp_path / "served"), dataset(in_process), equal_nan=True)
    assert list((tmp_path / "cache").glob("grid-planar_arm-*-6x6.npz")), "the served task's grid was executed"
    assert [e.rmse for e in RunFolder(tmp_path / "served").evaluations()] == [
        e.rmse for e in RunFolder(in_process).evaluations()]
    assert "served" in (tmp_path / "served" / "config.yaml").read_text()


def test_a_served_task_runs_on_the_graph_only():
    result = subprocess.run([str(VENV_BIN / "musel-run"), "--in-process", "--task", "served"], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 2 and "runs on the graph only" in result.stderr.splitlines()[-1]


def test_a_class_names_a_task_once_and_a_broken_file_or_name_is_one_line(tmp_path):
    arm = load_task(str(REPO / "examples" / "planar_arm.py") + ":PlanarArm")
    assert arm.task_space.input_dim == 2 and arm is load_task(str(REPO / "examples" / "planar_arm.py") + ":PlanarArm")
    broken = tmp_path / "broken.py"
    broken.write_text("def oops(:\n")
    with pytest.raises(ValueError, match="cannot load .*SyntaxError"):
        load_task(f"{broken}:TASK")
    with pytest.raises(ValueError, match="taken by the run log's own columns"):
        TaskSpace((InputDimension("sigma", "m", "linear", 0, 1),), (EffectDimension("y", "m"),))


def test_settings_that_do_not_fit_the_task_are_refused_before_the_run():
    with pytest.raises(ValueError, match="lp_bins has 3 counts"):
        RunConfig(task="box", settings=("lp_bins=7,7,7",))
    with pytest.raises(ValueError, match="grid must be 2"):
        RunConfig(task=SPEC, grid=(3, 3, 3))


def test_a_task_without_a_test_grid_runs_on_its_prequential_error_and_grid_gives_it_one(tmp_path):
    plain = tmp_path / "plain.py"
    plain.write_text((REPO / "examples" / "planar_arm.py").read_text().replace("    test_grid = (25, 25)", ""))
    for name, grid in (("none", ()), ("given", ("--grid", "3", "3"))):
        done = musel_run_here("--in-process", "--task", f"{plain}:TASK", "--n-iter", "4", "--eval-every", "2",
                              *grid, "--runs-dir", tmp_path, "--run-id", name, "--no-progress")
        assert done.returncode == 0, done.stderr
    assert RunFolder(tmp_path / "none").summary()["measure"] == "prequential"
    assert [e.n_test for e in RunFolder(tmp_path / "given").evaluations()] == [9, 9]  # 3 x 3


def test_a_run_of_a_task_given_by_a_path_is_named_after_the_task(tmp_path):
    """The spec is a path with a colon; the folder is <time>-<task's name>-<strategy>-s<seed>, one level deep."""
    weird = tmp_path / "my tasks: v2" / "arm.py"
    weird.parent.mkdir()
    weird.write_text((REPO / "examples" / "planar_arm.py").read_text().replace('name = "planar_arm"',
                                                                               'name = "planar arm/v2"'))
    runs = tmp_path / "runs"
    result = musel_run_here("--in-process", "--task", f"{weird}:TASK", "--n-iter", "2", "--grid", "3", "3",
                            "--no-progress", "--runs-dir", runs)
    assert result.returncode == 0, result.stderr
    (folder,) = runs.iterdir()
    assert re.fullmatch(r"\d{8}-\d{6}-planar_arm_v2-musel-s0", folder.name), folder.name
    assert RunFolder(folder).summary()["completed"]
