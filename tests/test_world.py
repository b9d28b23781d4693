"""The pybullet push world: determinism, plausible effects, bad input, reachability, and cached test grids."""
import subprocess
import sys

import numpy as np
import pybullet
import pytest

from musel_ros.task import test_grid as grids
from musel_ros.world import test_grid as grid
from musel_ros.task import InvalidInputError
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

N_PUSHES = 24
SAMPLE_SEED = 3


@pytest.fixture(scope="module")
def one_sphere():
    with PushWorld(WorldConfig()) as world:
        yield world


@pytest.fixture(scope="module")
def pushes(one_sphere):
    inputs = one_sphere.task_space.sample(N_PUSHES, np.random.default_rng(SAMPLE_SEED))
    return inputs, one_sphere.push_batch(inputs)


def effects(outcomes):
    return np.array([o.effect for o in outcomes])


def test_same_input_gives_bitwise_identical_effect_whatever_was_pushed_before(one_sphere, pushes):
    inputs, outcomes = pushes
    shuffled = np.random.default_rng(0).permutation(len(inputs))
    again = effects(one_sphere.push_batch(inputs[shuffled]))
    assert effects(outcomes)[shuffled].tobytes() == again.tobytes()


def test_effects_are_identical_in_another_process(pushes):
    inputs, outcomes = pushes
    code = ("import sys, numpy as np; from musel_ros.world.config import WorldConfig; "
            "from musel_ros.world.push import PushWorld; "
            "x = np.frombuffer(bytes.fromhex(sys.argv[1])).reshape(-1, 3); "
            "print(np.array([o.effect for o in PushWorld(WorldConfig()).push_batch(x)]).tobytes().hex())")
    out = subprocess.run([sys.executable, "-c", code, inputs[:6].tobytes().hex()], capture_output=True, text=True,
                         check=True).stdout.split()[-1]
    assert out == effects(outcomes[:6]).tobytes().hex()


def test_effects_are_plausible(one_sphere, pushes):
    inputs, outcomes = pushes
    eff = effects(outcomes)
    config = one_sphere.config
    assert np.all(np.linalg.norm(eff, axis=1) > 0.01), "every push moves the sphere"
    final = inputs[:, 1:] + eff
    r = config.sphere_radius
    assert np.all((final[:, 0] > config.arena_x[0] + 0.9 * r) & (final[:, 0] < config.arena_x[1] - 0.9 * r))
    assert np.all((final[:, 1] > config.arena_y[0] + 0.9 * r) & (final[:, 1] < config.arena_y[1] - 0.9 * r))
    assert all(o.settled for o in outcomes) and all(0 < o.sim_time < config.max_settle_time for o in outcomes)
    assert all(not o.second_effect.any() for o in outcomes)


def test_some_pushes_bounce_off_walls(pushes):
    """Watch the pushed sphere's contacts step by step: some pushes, not all, hit a wall."""
    inputs, _ = pushes
    with PushWorld(WorldConfig()) as world:
        scene, hits = world.scene, []
        step = scene.step

        def watched_step():
            step()
            contacts = pybullet.getContactPoints(bodyA=scene.pushed, physicsClientId=scene.client)
            hits[-1] |= any(c[2] in scene.walls for c in contacts)

        scene.step = watched_step
        for row in inputs:
            hits.append(False)
            world.push(*row)
    assert 0 < sum(hits) < len(hits)


def test_settle_time_cap_is_reported_not_silent():
    with PushWorld(WorldConfig(max_settle_time=0.05)) as world:
        outcome = world.push(0.0, 0.5, 0.0)
    assert not outcome.settled


def test_second_sphere_moves_under_physics_sometimes():
    with PushWorld(WorldConfig(task="two_sphere")) as world:
        inputs = world.task_space.sample(N_PUSHES, np.random.default_rng(SAMPLE_SEED))
        moved = [np.linalg.norm(o.second_effect) > 1e-3 for o in world.push_batch(inputs)]
    assert 0 < sum(moved) < len(moved)


@pytest.mark.parametrize("bad", [[2.0, 0.5, 0.0], [0.0, 0.2, 0.0], [np.nan, 0.5, 0.0], [0.0, 0.5, np.inf]])
def test_bad_input_raises_and_the_world_stays_usable(one_sphere, pushes, bad):
    inputs, outcomes = pushes
    with pytest.raises(InvalidInputError):
        one_sphere.push(*bad)
    assert one_sphere.push(*inputs[0]).effect.tobytes() == outcomes[0].effect.tobytes()


def test_batch_with_one_bad_row_pushes_nothing(one_sphere, pushes):
    inputs, _ = pushes
    with pytest.raises(InvalidInputError, match="row 1"):
        one_sphere.push_batch(np.vstack([inputs[:1], [[0.0, 5.0, 0.0]]]))


def test_the_arm_reaches_p_start_and_p_end_over_the_whole_region(one_sphere):
    corners_and_inside = one_sphere.task_space.grid((3, 6, 6))
    assert one_sphere.ik_errors(corners_and_inside).max() < 2e-3  # [m]


def test_fast_mode_is_deterministic_and_close_in_kind(pushes):
    inputs, outcomes = pushes
    with PushWorld(WorldConfig(arm_mode="fast")) as fast:
        a = effects(fast.push_batch(inputs[:8]))
        b = effects(fast.push_batch(inputs[:8]))
    assert a.tobytes() == b.tobytes()
    assert np.median(np.linalg.norm(a - effects(outcomes[:8]), axis=1)) < 0.15  # same task, not the same numbers


def test_invalid_config_is_refused():
    with pytest.raises(ValueError, match="task must be one of"):
        WorldConfig(task="three_sphere")


def test_test_grid_is_simulated_once_and_cached_by_config_hash(tmp_path, monkeypatch):
    config, shape = WorldConfig(), (2, 3, 3)
    first = grid.load_or_create(config, shape, workers=2, cache_dir=tmp_path, progress=False)
    assert first.path.exists() and len(first.inputs) == len(first.effects) > 0
    monkeypatch.setattr(grid, "simulate", lambda *a, **k: pytest.fail("a cached grid must not be re-simulated"))
    second = grid.load_or_create(config, shape, cache_dir=tmp_path)
    assert second.effects.tobytes() == first.effects.tobytes()
    other_world = WorldConfig(rolling_friction=3e-3)
    other = grids.grid_path(other_world.task, other_world.config_hash(), shape, tmp_path)
    assert other != first.path


def test_one_worker_and_two_workers_give_the_same_grid(tmp_path):
    inputs = WorldConfig().task_space().grid((2, 3, 2))
    one, _ = grid.simulate(WorldConfig(), inputs, workers=1, progress=False)
    two, _ = grid.simulate(WorldConfig(), inputs, workers=2, progress=False)
    assert one.tobytes() == two.tobytes()
