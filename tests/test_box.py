"""The box task (beyond the paper): a cube pushed with a contact offset, 4 inputs and 3 effects, physical and
deterministic, run through the unchanged graph and in-process with the same experiences."""
import subprocess

import numpy as np
import pytest

from conftest import REPO, VENV_BIN, graph_domain
from runutil import musel_run_here
from musel_ros.run.folder import RunFolder
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

BOX = WorldConfig(task="box")
CENTRE = (0.0, 0.57, 0.0)  # straight along +x from the middle of the region


@pytest.fixture(scope="module")
def world():
    with PushWorld(BOX) as w:
        yield w


def test_the_box_task_has_four_inputs_and_three_effects_and_keeps_the_offset_push_clear_of_the_walls():
    space = BOX.task_space()
    assert space.input_names == ("alpha", "pos_x", "pos_y", "offset")
    assert space.effect_names == ("dx", "dy", "turn") and space.encoded_dim == 5
    sphere = WorldConfig().task_space()
    assert np.allclose(np.diff(sphere.region.bounds)[::2] - np.diff(space.region.bounds)[::2],
                       2 * BOX.max_contact_offset), "the region shrinks by the offset on every side"


def test_only_the_box_settings_leave_the_sphere_tasks_hashes_alone():
    bigger = {"box_half_size": 0.04}
    assert WorldConfig(**bigger).config_hash() == WorldConfig().config_hash()
    assert WorldConfig(task="box", **bigger).config_hash() != BOX.config_hash()


def test_a_centred_push_moves_the_box_straight_and_off_centre_pushes_turn_it_both_ways(world):
    """Physics: no turn without an offset; an offset to the left of the push (+n) turns the box clockwise, one to
    the right counter-clockwise, with mirrored sideways motion."""
    straight, left, right = world.execute([[*CENTRE, 0.0], [*CENTRE, 0.015], [*CENTRE, -0.015]]).effects
    assert straight[0] > 0.05 and abs(straight[1]) < 1e-3 and abs(straight[2]) < 1e-3
    assert left[2] < -0.01 and right[2] > 0.01
    assert np.isclose(left[2], -right[2], rtol=0.2) and np.isclose(left[1], -right[1], rtol=0.3)
    assert left[0] < straight[0] and right[0] < straight[0], "a turning box moves less far"


def test_box_pushes_are_bitwise_the_same_in_any_order_and_world(world):
    raw = BOX.task_space().sample(12, np.random.default_rng(5))
    first = world.execute(raw).effects
    assert np.array_equal(world.execute(raw[::-1]).effects[::-1], first)
    with PushWorld(BOX) as other:
        assert np.array_equal(other.execute(raw).effects, first)


# The box's plumbing with the SVDKL (its default, auto, costs 2x here; auto on the graph: tests/test_plug_in.py)
RUN = ["--task", "box", "--n-iter", "8", "--k", "2", "--eval-every", "4", "--grid", "3", "3", "3", "2", "--seed",
       "1", "--no-progress", "--settings", "model=svdkl"]
COLUMNS = ("iteration", "alpha", "pos_x", "pos_y", "offset", "effect_dx", "effect_dy", "effect_turn", "sigma")


def dataset(run_dir):
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()])


def test_the_box_task_runs_on_the_graph_and_in_process_with_the_same_experiences(tmp_path):
    domain = graph_domain()
    graph = subprocess.run(["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--sim-args",
                            "-p task:=box", "--learner-args", "-p model:=svdkl", "--", str(VENV_BIN / "musel-run"), *RUN, "--runs-dir", str(tmp_path),
                            "--run-id", "graph"], capture_output=True, text=True, timeout=300)
    assert graph.returncode == 0, graph.stderr
    alone = musel_run_here("--in-process", *RUN, "--runs-dir", tmp_path, "--run-id", "alone")
    assert alone.returncode == 0, alone.stderr
    logged = dataset(tmp_path / "graph")
    assert logged.shape == (1 + 8 * 2, len(COLUMNS))
    assert np.array_equal(logged, dataset(tmp_path / "alone"), equal_nan=True)
    assert len(RunFolder(tmp_path / "graph").evaluations()[-1].rmse_per_output) == 3
