"""The layers are a contract, not a convention: import-linter checks the contracts of pyproject.toml
([tool.importlinter]), and the quick entry points load no heavy module (python -X importtime)."""
import os
import shutil
import subprocess
import sys

import pytest
import yaml

from conftest import REPO, VENV_BIN

LINT = str(VENV_BIN / "lint-imports")
HEAVY = ("torch", "pybullet", "rclpy", "gpytorch")


def lint(cwd, env=None):
    """lint-imports on the tree at cwd: (exit status, {contract name: KEPT or BROKEN}, its output)."""
    env = {**(env or os.environ), "COLUMNS": "500"}  # one line per contract: no name wrapped
    result = subprocess.run([LINT, "--no-cache"], cwd=cwd, capture_output=True, text=True, env=env)
    verdicts = dict(line.rsplit(" ", 1) for line in result.stdout.splitlines()
                    if line.endswith((" KEPT", " BROKEN")))
    return result.returncode, verdicts, result.stdout + result.stderr


CONTRACTS = 9
CORE, LIGHT, LIGHT_STUDY, TASK_FLOOR, APART, BELOW_RUN, WORLD, LAYERS, CIRCLES = (
    "The core imports neither ROS", "Configuration and vocabulary modules load neither torch",
    "Study presets, estimates, aggregation, analysis and figures load neither torch",
    "The task vocabulary is the floor", "The model and the selection know nothing of one another",
    "The push world, the model and the selection import no run or study", "The push world knows no model",
    "The experiment node above the orchestrator", "No import circles")


def test_every_import_contract_is_kept():
    status, verdicts, output = lint(REPO)
    assert status == 0 and len(verdicts) == CONTRACTS and set(verdicts.values()) == {"KEPT"}, output


@pytest.mark.parametrize("module, line, broken", [
    ("musel_ros/selection/utility.py", "import rclpy", {CORE}),
    # the study's tables read run configurations: what makes run.config heavy makes them heavy too
    ("musel_ros/run/config.py", "from musel_ros.model.effect_model import EffectModel", {LIGHT, LIGHT_STUDY}),
    ("musel_ros/ros/node_support.py", "import sim_node.node", {LAYERS}),
    ("musel_ros/orchestrator.py", "import experiment_node.node", {LAYERS}),
    ("musel_ros/task/test_grid.py", "import pybullet", {TASK_FLOOR}),
    ("musel_ros/task/units.py", "import musel_ros.world.config", {TASK_FLOOR, CIRCLES}),
    ("musel_ros/selection/utility.py", "import musel_ros.model.config", {APART}),
    ("musel_ros/world/scene.py", "import musel_ros.selection.distance", {WORLD}),
    ("musel_ros/selection/utility.py", "import musel_ros.run.failures", {BELOW_RUN, CIRCLES}),
    ("musel_ros/study/tables.py", "import musel_ros.study.aggregate", {CIRCLES}),
    ("musel_ros/model/group.py", "from musel_ros.model.effect_model import EffectModel", {CIRCLES}),
])
def test_a_forbidden_import_breaks_its_contracts(tmp_path, module, line, broken):
    """The same contracts over a copy of the code with one forbidden import added: exactly the contracts it
    breaks fail (an import up into a wing that imports the module's own is a circle too)."""
    for name in ("musel_ros", "sim_node", "learner_node", "selector_node", "experiment_node"):
        shutil.copytree(REPO / name, tmp_path / name, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(REPO / "pyproject.toml", tmp_path)
    with open(tmp_path / module, "a") as f:
        f.write(f"\n{line}  # deliberate violation\n")
    status, verdicts, output = lint(tmp_path, env={"PYTHONPATH": str(tmp_path), "PATH": str(VENV_BIN)})
    assert status != 0 and len(verdicts) == CONTRACTS, output
    failed = {name for name, verdict in verdicts.items() if verdict == "BROKEN"}
    assert {prefix for prefix in broken for name in failed if name.startswith(prefix)} == broken, output
    assert len(failed) == len(broken), output


def imported_modules(*args, cwd=REPO) -> set[str]:
    """Top-level packages a Python command imports, from -X importtime's report on stderr."""
    result = subprocess.run([sys.executable, "-X", "importtime", *args], cwd=cwd, capture_output=True, text=True)
    assert result.returncode in (0, 1, 2), result.stderr[-2000:]
    return {line.split("|")[-1].strip().split(".")[0] for line in result.stderr.splitlines()
            if line.startswith("import time:") and "|" in line}


def test_musel_run_help_loads_no_heavy_module():
    modules = imported_modules("-m", "musel_ros.orchestrator", "--help")
    assert "musel_ros" in modules and not modules & set(HEAVY), sorted(modules & set(HEAVY))


def test_musel_model_refuses_what_is_not_a_run_before_it_loads_a_heavy_module(tmp_path):
    """Its one line for a folder without a run comes before the model families (torch) load."""
    modules = imported_modules("-m", "musel_ros.run.model_cli", "describe", str(tmp_path))
    assert "musel_ros" in modules and not modules & set(HEAVY), sorted(modules & set(HEAVY))


@pytest.fixture
def finished_study(tmp_path):
    """A study folder with one completed run, written as the run folder's layout says (no log needed)."""
    run = tmp_path / "runs" / "one_sphere-musel-s0"
    run.mkdir(parents=True)
    (run / "config.yaml").write_text(yaml.safe_dump(
        {"run": {"task": "one_sphere", "strategy": "musel", "seed": 0, "n_iter": 20, "k": 1}}))
    (run / "summary.yaml").write_text(yaml.safe_dump({"completed": True, "final_rmse": 0.05}))
    (run / "metrics.csv").write_text("iteration,n_train,n_test,rmse,rmse_dx,rmse_dy,elapsed_s\n"
                                     "10,11,39,0.08,0.07,0.09,1.0\n20,21,39,0.05,0.04,0.06,2.0\n")
    return tmp_path


@pytest.mark.parametrize("command", ["aggregate", "figures"])
def test_study_aggregate_and_figures_load_no_heavy_module(finished_study, command):
    modules = imported_modules("-m", "musel_ros.study.cli", command, "--study-dir", str(finished_study))
    assert not modules & set(HEAVY), sorted(modules & set(HEAVY))
    produced = {"aggregate": "summary.csv", "figures": "figures/rmse_one_sphere_single.png"}[command]
    assert (finished_study / produced).exists()
