"""A push world in a process of its own (musel_ros.world.process): the effects of the world in this process, bitwise;
bad input refused as here; a Ctrl-C to the process group does not end it; a dead one is said in one line."""
import os
import signal
import time

import numpy as np
import pytest

from musel_ros.task import InvalidInputError
from musel_ros.world.config import WorldConfig
from musel_ros.world.process import WorldProcess
from musel_ros.world.push import PushWorld

CONFIG = WorldConfig(task="two_sphere")  # the second sphere's extras travel too


@pytest.fixture(scope="module")
def inputs():
    return CONFIG.task_space().sample(8, np.random.default_rng(11))


@pytest.fixture(scope="module")
def here(inputs):
    with PushWorld(CONFIG) as world:
        return world.execute(inputs)


def test_its_pushes_give_bitwise_the_records_of_the_world_in_this_process(inputs, here):
    with WorldProcess(CONFIG) as world:
        assert (world.name, world.config_hash(), world.task_space) == (CONFIG.task, CONFIG.config_hash(),
                                                                        CONFIG.task_space())
        backwards = world.execute(inputs[::-1])  # another history before each push
        one_by_one = [world.execute(row[None]) for row in inputs]
    assert backwards.effects[::-1].tobytes() == here.effects.tobytes()
    assert backwards.extras[::-1].tobytes() == here.extras.tobytes()
    assert np.vstack([r.effects for r in one_by_one]).tobytes() == here.effects.tobytes()
    assert [bool(r.settled[0]) for r in one_by_one] == list(here.settled)
    assert one_by_one[0].extra_names == here.extra_names


def test_bad_input_is_refused_as_here_and_the_world_goes_on(inputs, here):
    bad = np.array([[0.0, 5.0, 0.0]])
    with PushWorld(CONFIG) as local, pytest.raises(InvalidInputError) as refused_here:
        local.execute(bad)
    with WorldProcess(CONFIG) as world:
        with pytest.raises(InvalidInputError) as refused:
            world.execute(bad)
        assert str(refused.value) == str(refused_here.value)
        assert world.execute(inputs[:1]).effects.tobytes() == here.effects[:1].tobytes()


def test_a_ctrl_c_to_the_process_group_leaves_it_serving_and_close_ends_it(inputs, here):
    world = WorldProcess(CONFIG)
    world.execute(inputs[:1])
    os.kill(world._process.pid, signal.SIGINT)  # what Ctrl-C or a study's stop sends every process of the group
    os.kill(world._process.pid, signal.SIGTERM)
    assert world.execute(inputs[1:2]).effects.tobytes() == here.effects[1:2].tobytes()
    world.close()
    assert world._process.exitcode == 0


def test_a_world_whose_process_died_says_so_in_one_line(inputs):
    world = WorldProcess(CONFIG)
    world.execute(inputs[:1])
    world._process.kill()
    world._process.join(10)
    with pytest.raises(RuntimeError, match=r"the two_sphere world's process ended \(exit code -9\)"):
        world.execute(inputs[:1])
    world.close()


def test_its_process_ends_when_its_owner_is_gone(inputs):
    """The owner killed (no close): the child sees its pipe close and ends by itself."""
    world = WorldProcess(CONFIG)
    world.execute(inputs[:1])
    world._connection.close()  # what the owner's death does to the pipe
    deadline = time.monotonic() + 10
    while world._process.is_alive() and time.monotonic() < deadline:
        time.sleep(0.05)
    assert world._process.exitcode == 0
