"""sim_node over DDS: a real client in the same process, and the console entry point as a process."""
import os
import signal
import subprocess

import numpy as np
import pytest

from musel_msgs.srv import DescribeTask, Execute, Push, PushBatch
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld
from rosutil import Graph
from conftest import VENV_BIN

PUSH, BATCH, DESCRIBE, EXECUTE = ("/musel/sim/push", "/musel/sim/push_batch", "/musel/sim/describe_task",
                                  "/musel/sim/execute")


@pytest.fixture
def graph(ros_context):
    from sim_node.node import SimNode

    g = Graph(ros_context, SimNode(overrides={"task": "two_sphere"}, context=ros_context))
    yield g
    g.close()


def test_describe_task_matches_the_core_task_space(graph):
    response = graph.call(DescribeTask, DESCRIBE, DescribeTask.Request())
    description, space = response.description, WorldConfig(task="two_sphere").task_space()
    assert response.success and description.task == "two_sphere"
    assert [(d.name, d.unit, d.kind) for d in description.inputs] == [
        ("alpha", "rad", "angle"), ("pos_x", "m", "linear"), ("pos_y", "m", "linear")]
    assert [(d.name, d.unit) for d in description.effects] == [("dx", "m"), ("dy", "m")]
    assert list(description.region_dims) == ["pos_x", "pos_y"]
    assert np.array_equal(np.reshape(description.region_polygon, (-1, 2)), space.region.polygon)
    assert np.array_equal(np.reshape(description.excluded_disks, (-1, 3)), space.region.excluded_disks)
    assert (description.inputs[0].lower, description.inputs[0].upper) == WorldConfig().alpha_range
    assert description.config_hash == WorldConfig(task="two_sphere").config_hash()
    assert list(description.test_grid) == [20, 25, 25]  # the paper's two-sphere grid
    metadata = dict(zip(description.metadata_keys, description.metadata_values))
    assert float(metadata["sphere_radius"]) == WorldConfig().sphere_radius


def test_push_over_dds_equals_the_direct_push(graph):
    with PushWorld(WorldConfig(task="two_sphere")) as world:
        x = world.task_space.sample(2, np.random.default_rng(4))
        direct = world.push_batch(x)
    response = graph.call(Push, PUSH, Push.Request(alpha=x[0, 0], pos_x=x[0, 1], pos_y=x[0, 2]))
    assert response.success, response.message
    assert (response.result.effect_dx, response.result.effect_dy) == tuple(direct[0].effect)
    batch = graph.call(PushBatch, BATCH, PushBatch.Request(rows=2, inputs=x.ravel().tolist()))
    assert batch.success and np.array_equal(np.reshape(batch.effects, (2, 2)), [o.effect for o in direct])
    assert list(batch.settled) == [o.settled for o in direct]
    executed = graph.call(Execute, EXECUTE, Execute.Request(rows=2, inputs=x.ravel().tolist()))
    assert executed.success and list(executed.valid) == [True, True]
    assert np.array_equal(np.reshape(executed.effects, (2, 2)), [o.effect for o in direct])
    assert list(executed.extra_names) == ["second_dx", "second_dy"]
    assert np.array_equal(np.reshape(executed.extras, (2, 2)), [o.second_effect for o in direct])


def test_execute_refuses_a_batch_with_a_bad_row_and_says_which_rows_are_valid(graph):
    rows = [0.0, 0.5, 0.1, 0.0, 0.66, -0.06, 0.3, 0.5, -0.1]  # the middle one overlaps the second sphere
    response = graph.call(Execute, EXECUTE, Execute.Request(rows=3, inputs=rows))
    assert not response.success and "row 1" in response.message and "second sphere" in response.message
    assert list(response.valid) == [True, False, True] and not len(response.effects)


@pytest.mark.parametrize("request_fields, words", [
    (dict(alpha=3.0, pos_x=0.5, pos_y=0.0), "alpha=3"),
    (dict(alpha=0.0, pos_x=0.1, pos_y=0.0), "outside the allowed region"),
    (dict(alpha=0.0, pos_x=0.66, pos_y=-0.06), "overlaps the second sphere"),
    (dict(alpha=float("nan"), pos_x=0.5, pos_y=0.0), "not finite"),
])
def test_bad_push_is_refused_and_the_node_keeps_serving(graph, request_fields, words):
    response = graph.call(Push, PUSH, Push.Request(**request_fields))
    assert not response.success and words in response.message
    assert graph.call(Push, PUSH, Push.Request(alpha=0.0, pos_x=0.5, pos_y=0.1)).success


@pytest.mark.parametrize("rows, inputs, words", [
    (2, [0.0, 0.5, 0.1], "needs 6"),
    (0, [], "empty"),
    (2, [0.0, 0.5, 0.1, 0.0, 0.5, float("inf")], "row 1"),
])
def test_bad_batch_is_refused(graph, rows, inputs, words):
    response = graph.call(PushBatch, BATCH, PushBatch.Request(rows=rows, inputs=inputs))
    assert not response.success and words in response.message


def _start_sim_node(*ros_args):
    return subprocess.Popen([str(VENV_BIN / "sim_node"), "--ros-args", *ros_args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, env=os.environ.copy())


def test_sim_node_process_serves_and_stops_cleanly_on_sigint(ros_context):
    process = _start_sim_node("-p", "arm_mode:=fast")
    graph = Graph(ros_context)
    try:
        response = graph.call(DescribeTask, DESCRIBE, DescribeTask.Request(), timeout=30.0)
        assert response.success and response.description.task == "one_sphere"
    finally:
        graph.close()
        process.send_signal(signal.SIGINT)
        rc = process.wait(timeout=20)
    assert rc == 0, process.stderr.read()


@pytest.mark.parametrize("ros_args, words", [
    (["-p", "task:=three_sphere"], "task must be one of"),
    (["-p", "time_step:=1"], "time_step"),
    (["-p", "rolling_fricton:=0.1"], "unknown parameter"),
])
def test_sim_node_refuses_bad_parameters_with_one_line(ros_args, words):
    process = _start_sim_node(*ros_args)
    _, err = process.communicate(timeout=30)
    assert process.returncode != 0
    lines = [line for line in err.splitlines() if line.strip() and "pybullet build time" not in line]
    assert len(lines) == 1 and words in lines[0], err
