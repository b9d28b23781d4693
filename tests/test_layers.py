"""The layers are a contract, not a convention: import-linter checks the contracts of pyproject.toml
([tool.importlinter]), and the quick entry points load no heavy module (python -X importtime)."""
import shutil
import subprocess
import sys

import pytest
import yaml

from conftest import REPO, VENV_BIN

LINT = str(VENV_BIN / "lint-imports")
HEAVY = ("torch", "pybullet", "rclpy", "gpytorch")


def lint(cwd, env=None):
    return subprocess.run([LINT, "--no-cache"], cwd=cwd, capture_output=True, text=True, env=env)


def test_every_import_contract_is_kept():
    result = lint(REPO)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "7 kept, 0 broken" in result.stdout


@pytest.mark.parametrize("module, line, contract", [
    ("musel_ros/selection.py", "import rclpy", "The core imports neither ROS"),
    ("musel_ros/run/config.py", "from musel_ros.model.effect_model import EffectModel",
     "Configuration and vocabulary modules load neither torch nor pybullet"),
    ("musel_ros/ros/node_support.py", "import sim_node.node", "The experiment node above the orchestrator"),
    ("musel_ros/orchestrator.py", "import musel_ros.experiment_node", "The experiment node above the orchestrator"),
    ("musel_ros/world/test_grid.py", "import musel_ros.tasks", "The push world imports nothing above it"),
    ("musel_ros/test_grid.py", "import musel_ros.world.push", "The test grid of any task loads no push world"),
    ("musel_ros/study/tables.py", "import musel_ros.study.aggregate", "No import circles"),
    ("musel_ros/model/group.py", "from musel_ros.model.effect_model import EffectModel", "No import circles"),
])
def test_a_forbidden_import_breaks_its_contract(tmp_path, module, line, contract):
    """The same contracts over a copy of the code with one forbidden import added: lint-imports must fail."""
    for name in ("musel_ros", "sim_node", "learner_node", "selector_node"):
        shutil.copytree(REPO / name, tmp_path / name, ignore=shutil.ignore_patterns("__pycache__"))
    shutil.copy(REPO / "pyproject.toml", tmp_path)
    with open(tmp_path / module, "a") as f:
        f.write(f"\n{line}  # deliberate violation\n")
    result = lint(tmp_path, env={"PYTHONPATH": str(tmp_path), "PATH": str(VENV_BIN)})
    assert result.returncode != 0, result.stdout
    broken = [text for text in result.stdout.split("\n\n") if "BROKEN" in text]
    assert len(broken) == 1 and contract in broken[0].replace("\n", " "), result.stdout


def imported_modules(*args, cwd=REPO) -> set[str]:
    """Top-level packages a Python command imports, from -X importtime's report on stderr."""
    result = subprocess.run([sys.executable, "-X", "importtime", *args], cwd=cwd, capture_output=True, text=True)
    assert result.returncode in (0, 1, 2), result.stderr[-2000:]
    return {line.split("|")[-1].strip().split(".")[0] for line in result.stderr.splitlines()
            if line.startswith("import time:") and "|" in line}


def test_musel_run_help_loads_no_heavy_module():
    modules = imported_modules("-m", "musel_ros.orchestrator", "--help")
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
    modules = imported_modules(str(REPO / "scripts" / "study.py"), command, "--study-dir", str(finished_study))
    assert not modules & set(HEAVY), sorted(modules & set(HEAVY))
    produced = {"aggregate": "summary.csv", "figures": "figures/rmse_one_sphere_single.png"}[command]
    assert (finished_study / produced).exists()
