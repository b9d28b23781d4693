"""TaskSpace: membership, validation messages, sampling and encoding, without ROS or physics."""
import math

import numpy as np
import pytest

from musel_ros.task import ANGLE, LINEAR, EffectDimension, InputDimension, InvalidInputError, Region, TaskSpace
from musel_ros.world.config import WorldConfig


@pytest.fixture
def space():
    return WorldConfig(task="two_sphere").task_space()


def test_polygon_excludes_the_corner_cut_by_the_diagonal_wall(space):
    (_, x_min, y_min), (_, x_max, y_max) = space.lower, space.upper
    assert not space.region.allows([[x_max, y_max]])[0]
    assert space.region.allows([[x_min, y_min]])[0]


def test_second_sphere_keep_out_is_excluded(space):
    cx, cy, radius = space.region.excluded_disks[0]
    assert not space.region.allows([[cx + 0.99 * radius, cy]])[0]


@pytest.mark.parametrize("bad, words", [
    ([2.0, 0.5, 0.0], ["alpha=2", "valid range"]),
    ([-1.2, 0.5, 0.0], ["alpha=-1.2", "valid range"]),
    ([0.0, 0.1, 0.0], ["outside the allowed region", "pos_x in", "diagonal wall"]),
    ([0.0, 0.66, -0.06], ["overlaps the second sphere"]),
    ([math.nan, 0.5, 0.0], ["not finite"]),
    ([0.0, math.inf, 0.0], ["not finite"]),
])
def test_validate_names_value_and_range(space, bad, words):
    with pytest.raises(InvalidInputError) as err:
        space.validate(bad)
    for word in words:
        assert word in str(err.value)


@pytest.mark.parametrize("shape", [(2, 2), (0, 3), (4,), (2, 3, 1)])
def test_validate_rejects_wrong_shapes(space, shape):
    with pytest.raises(InvalidInputError, match="shape|empty"):
        space.validate(np.zeros(shape))


def test_validate_names_the_first_bad_row(space):
    good = space.sample(3, np.random.default_rng(0))
    batch = np.vstack([good, [[5.0, 0.5, 0.0]]])
    with pytest.raises(InvalidInputError, match="row 3"):
        space.validate(batch)


def test_samples_are_allowed_uniform_and_seeded(space):
    a = space.sample(4000, np.random.default_rng(1))
    assert space.contains(a).all()
    assert np.array_equal(a, space.sample(4000, np.random.default_rng(1)))
    # Uniform in alpha: each third of the range holds about a third of the samples.
    counts = np.histogram(a[:, 0], bins=3, range=(space.lower[0], space.upper[0]))[0]
    assert np.all(np.abs(counts / len(a) - 1 / 3) < 0.03)


def test_encode_puts_positions_on_the_unit_box(space):
    enc = space.encode(space.sample(2000, np.random.default_rng(2)))
    assert enc.shape == (2000, 4)
    assert np.allclose(enc[:, 0] ** 2 + enc[:, 1] ** 2, 1.0)
    assert enc[:, 2:].min() >= 0 and enc[:, 2:].max() <= 1


def test_grid_covers_only_the_allowed_region(space):
    grid = space.grid((5, 6, 6))
    assert 0 < len(grid) < 5 * 6 * 6 and space.contains(grid).all()


def test_non_convex_or_clockwise_polygon_is_refused():
    with pytest.raises(ValueError, match="counter-clockwise"):
        Region(("x", "y"), [[0, 0], [0, 1], [1, 1], [1, 0]])


def arm_space():
    """A task of another shape: two joint angles and a linear speed in, three effects out, no region."""
    return TaskSpace((InputDimension("q1", "rad", ANGLE, -1.0, 1.0), InputDimension("speed", "m/s", LINEAR, 0.1, 0.5),
                      InputDimension("q2", "rad", ANGLE, 0.0, 2.0)),
                     (EffectDimension("x", "m"), EffectDimension("y", "m"), EffectDimension("phi", "rad")))


def test_another_task_encodes_angles_as_sin_cos_and_scales_linear_inputs_in_place():
    space = arm_space()
    assert (space.input_dim, space.encoded_dim, space.effect_dim) == (3, 5, 3)
    encoded = space.encode([[0.5, 0.2, 1.5]])[0]
    assert np.allclose(encoded, [math.sin(0.5), math.cos(0.5), 0.25, math.sin(1.5), math.cos(1.5)])
    assert np.allclose(space.encode([[0.5, 0.2, 1.5]], unit_box=False)[0][2], 0.2)


def test_another_task_samples_and_grids_its_own_box_and_names_its_dimensions_in_errors():
    space = arm_space()
    samples = space.sample(1000, np.random.default_rng(0))
    assert samples.shape == (1000, 3) and space.contains(samples).all()
    assert np.all(samples.min(axis=0) >= space.lower) and np.all(samples.max(axis=0) <= space.upper)
    assert space.grid((2, 3, 4)).shape == (24, 3)
    with pytest.raises(InvalidInputError, match=r"speed=0.9 m/s is outside the valid range \[0.1, 0.5\] m/s"):
        space.validate([0.0, 0.9, 1.0])
    with pytest.raises(ValueError, match="3 point counts"):
        space.grid((2, 3))


def test_a_description_round_trips_and_a_bad_one_is_refused(space):
    assert TaskSpace.from_description(space.description()) == space
    assert TaskSpace.from_description(arm_space().description()) == arm_space()
    plain = space.description()
    plain["inputs"][1]["upper"] += 0.01  # no longer the polygon's bounding box
    with pytest.raises(ValueError, match="bounding box"):
        TaskSpace.from_description(plain)
    with pytest.raises(ValueError, match="kind"):
        InputDimension("q", "rad", "circular", 0, 1)
    with pytest.raises(ValueError, match="linear inputs"):
        TaskSpace(arm_space().inputs, arm_space().effects, Region(("q1", "speed"), [[0, 0], [1, 0], [1, 1]]))
