"""TaskSpace: membership, validation messages, sampling and encoding, without ROS or physics."""
import math

import numpy as np
import pytest

from musel_ros.task import InvalidInputError, TaskSpace
from musel_ros.world.config import WorldConfig


@pytest.fixture
def space():
    return WorldConfig(task="two_sphere").task_space()


def test_polygon_excludes_the_corner_cut_by_the_diagonal_wall(space):
    x_min, x_max, y_min, y_max = space.bounds
    assert not space.position_allowed([[x_max, y_max]])[0]
    assert space.position_allowed([[x_min, y_min]])[0]


def test_second_sphere_keep_out_is_excluded(space):
    cx, cy, radius = space.excluded_disks[0]
    assert not space.position_allowed([[cx + 0.99 * radius, cy]])[0]


@pytest.mark.parametrize("bad, words", [
    ([2.0, 0.5, 0.0], ["alpha=2", "valid range"]),
    ([-1.2, 0.5, 0.0], ["alpha=-1.2", "valid range"]),
    ([0.0, 0.1, 0.0], ["outside the allowed region", "x in"]),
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
    counts = np.histogram(a[:, 0], bins=3, range=space.alpha_range)[0]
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
        TaskSpace(alpha_range=(0, 1), polygon=[[0, 0], [0, 1], [1, 1], [1, 0]])
