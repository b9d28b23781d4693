"""Model families behind the learner (musel_ros.model.families): a family is named by one setting, settings of
another family are refused, `default` resolves by task, auto scores each family on experiences it has not learned,
and lockstep groups of the families that do not batch give bitwise the runs alone."""
from __future__ import annotations

import signal
import subprocess

import numpy as np
import pytest
import yaml

from conftest import REPO, VENV_BIN
from logutil import wait_for_experiences
from runutil import musel_run, musel_run_here
from musel_ros.model import families
from musel_ros.model.auto import AutoModel
from musel_ros.model.config import ModelConfig
from musel_ros.run.config import RunConfig
from musel_ros.run.folder import RunFolder
from test_exact_gp import SPACE, data

PLANAR = str(REPO / "examples" / "planar_arm.py") + ":TASK"


@pytest.mark.parametrize("settings, words", [
    ({"model": "gp"}, "model must be one of svdkl, exact_gp, auto, default"),
    ({"model": "exact_gp", "n_inducing": 50}, "setting n_inducing applies to model svdkl, not to exact_gp"),
    ({"model": "svdkl", "kernel": "rbf"}, "setting kernel applies to model exact_gp, not to svdkl"),
    ({"model": "exact_gp", "auto_window": 5}, "setting auto_window applies to model auto, not to exact_gp"),
    ({"model": "exact_gp", "kernel": "laplace"}, "kernel must be one of matern52, rbf"),
])
def test_a_bad_family_or_a_setting_of_another_family_is_refused(settings, words):
    with pytest.raises(ValueError, match=words):
        ModelConfig(**settings)


def test_default_is_svdkl_on_the_paper_tasks_and_auto_on_any_other():
    assert RunConfig(task="one_sphere").model_config().model == "svdkl"
    assert RunConfig(task="two_sphere").model_config().model == "svdkl"
    assert RunConfig(task="box").model_config().model == "auto"
    assert RunConfig(task=PLANAR).model_config().model == "auto"
    assert RunConfig(task=PLANAR, settings=("auto_kernels=rbf",)).model_config().auto_kernels == ("rbf",)
    assert RunConfig(task=PLANAR, settings=("refit_growth=0.2",)).model_config().refit_growth == 0.2  # auto's GPs
    with pytest.raises(ValueError, match="kernel applies to model exact_gp, not to svdkl"):
        RunConfig(task="one_sphere", settings=("kernel=rbf",))
    with pytest.raises(ValueError, match=r"kernel applies to model exact_gp, not to auto \(auto's exact GPs take"):
        RunConfig(task=PLANAR, settings=("kernel=rbf",))


def test_musel_run_refuses_an_unknown_family_in_one_line():
    result = musel_run_here("--in-process", "--task", PLANAR, "--settings", "model=gp")
    assert result.returncode == 2
    assert result.stderr.strip().splitlines() == [
        "musel-run: error: model must be one of svdkl, exact_gp, auto, default, got 'gp'"]


def test_the_learner_node_refuses_an_unknown_family_in_one_line():
    process = subprocess.run([str(VENV_BIN / "learner_node"), "--ros-args", "-p", "model:=gp"], capture_output=True,
                             text=True, timeout=60)
    assert process.returncode != 0
    lines = [line for line in process.stderr.splitlines() if line.strip()]
    assert len(lines) == 1 and "model must be one of" in lines[0], process.stderr


def test_auto_scores_each_family_on_experiences_it_had_not_learned_and_serves_the_better():
    model = AutoModel(SPACE, ModelConfig(model="auto", auto_every=1, auto_min_scored=1))
    raw, effects = data(40, 20)
    model.add(raw[:30], effects[:30])
    model.train_round()
    expected = {}
    for family, member in model.members.items():  # a second path: each member's own prediction, before the add
        error = (member.predict(raw[30:]).mean - effects[30:]) / model.scales.scale
        expected[family] = np.mean(error ** 2, axis=1)
    model.add(raw[30:], effects[30:])
    result = model.train_round()
    for family, squared in expected.items():
        assert np.allclose([s for s, _ in model.scores[family]], squared, rtol=1e-12)
    best = min(expected, key=lambda family: expected[family].mean())
    assert model.serving == result.family == best
    assert result.choice.startswith(f"auto: {best} (held-out scaled MSE over the latest 10")
    assert np.array_equal(model.predict(raw[:5]).mean, model.members[best].predict(raw[:5]).mean)


def test_auto_drops_the_exact_gp_above_its_size_limit():
    model = families.build(SPACE, ModelConfig(model="auto", auto_exact_max=20))
    assert list(model.members) == ["svdkl", "exact_gp/matern52", "exact_gp/rbf"]
    raw, effects = data(30, 21)
    model.add(raw[:20], effects[:20])
    assert model.train_round().family == "exact_gp/matern52"
    model.add(raw[20:], effects[20:])
    assert model.train_round().family == "svdkl"
    assert list(model.members) == ["svdkl"]


N_ITER = 30
# auto with one exact GP and short fits: the same mechanism (held-out scores, decisions, an SVDKL beside an exact GP)
# at a third of the default's cost
SETTINGS = ["auto_kernels=rbf", "refit_iterations=10"]
COMMON = ["--task", PLANAR, "--n-iter", str(N_ITER), "--eval-every", str(N_ITER), "--grid", "4", "4", "--settings",
          *SETTINGS]
MEMBERS = [("musel-s0", {"strategy": "musel", "seed": 0}), ("lcmd-s1", {"strategy": "lcmd", "seed": 1})]
TIMES = {"train_time", "select_time", "push_time"}


def recorded(run_dir):
    """Every experience but its wall times, as text (NaN equals NaN), and the evaluations' RMSE."""
    folder = RunFolder(run_dir)
    return [repr({k: v for k, v in e.items() if k not in TIMES}) for e in folder.experiences()], \
        [e.rmse for e in folder.evaluations()]


@pytest.fixture(scope="module")
def alone(tmp_path_factory):
    """auto runs of the planar arm (its default model), each alone."""
    runs = tmp_path_factory.mktemp("alone")
    for name, run in MEMBERS:
        result = musel_run_here("--in-process", "--no-progress", *COMMON, "--strategy", run["strategy"], "--seed",
                                str(run["seed"]), "--runs-dir", runs, "--run-id", name)
        assert result.returncode == 0, result.stderr
    return runs


def test_a_lockstep_group_of_auto_runs_gives_bitwise_the_runs_alone(alone, tmp_path):
    common = {"task": PLANAR, "n_iter": N_ITER, "eval_every": N_ITER, "grid": [4, 4], "settings": SETTINGS}
    spec = tmp_path / "spec.yaml"
    spec.write_text(yaml.safe_dump({"runs": [{"run_id": name, "run": {**common, **run}} for name, run in MEMBERS]}))
    result = musel_run("--group", str(spec), "--runs-dir", str(tmp_path))
    assert result.returncode == 0, result.stderr
    for name, _ in MEMBERS:
        assert recorded(tmp_path / name) == recorded(alone / name)


def test_an_auto_run_killed_and_resumed_gives_the_uninterrupted_run(alone, tmp_path):
    """The replay of a resume redoes auto's held-out scores and decisions: the same run as uninterrupted."""
    name, run = MEMBERS[0]
    process = subprocess.Popen([str(VENV_BIN / "musel-run"), "--in-process", "--no-progress", *COMMON, "--strategy",
                                run["strategy"], "--seed", str(run["seed"]), "--runs-dir", str(tmp_path), "--run-id",
                                name], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    assert wait_for_experiences(tmp_path / name / "experiences.mcap", 12)
    process.send_signal(signal.SIGKILL)
    process.wait()
    result = musel_run_here("--resume", tmp_path / name)
    assert result.returncode == 0, result.stderr
    assert "resumed after iteration" in result.stderr
    assert recorded(tmp_path / name) == recorded(alone / name)


def test_an_experiment_goal_naming_an_unknown_family_is_refused_with_musel_runs_line():
    from musel_msgs.action import RunExperiment
    from experiment_node.node import GOAL_FIELDS, GoalRefused, goal_run

    defaults = RunConfig(task=PLANAR)
    goal = RunExperiment.Goal(sims=1, **{name: getattr(defaults, name) for name in GOAL_FIELDS
                                         if name not in ("grid", "settings")})
    goal.settings = ["model=gp"]
    with pytest.raises(GoalRefused, match="^model must be one of svdkl, exact_gp, auto, default, got 'gp'$"):
        goal_run(goal)
