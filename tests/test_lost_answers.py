"""Calls that change nothing, over DDS: an answer that never comes is asked for again.

On a loaded machine Fast DDS can drop a service's answer when the server's response writer has not yet matched the
client's reader (musel_ros.ros.calls.ASK_AGAIN_AFTER_S). The servers here leave requests unanswered, which
is what a client sees of such a loss: the nodes' TaskDescriptionClient, and calls' `ask` (the orchestrator) and
`ask_async` (experiment_node's lease probe), must ask again."""
import threading
import time

import numpy as np
import pytest
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import SingleThreadedExecutor
from rclpy.task import Future

from musel_msgs.srv import DescribeTask
from musel_ros.ros import calls
from musel_ros.ros.task_client import TaskDescriptionClient, description_message
from musel_ros.world.config import WorldConfig
from rosutil import Graph

SERVICE = "/test_lost_answers/describe_task"
ASK_AGAIN_AFTER = 0.5  # [s] instead of ASK_AGAIN_AFTER_S, to keep the tests short
SPIN_LIMIT = 20.0  # [s] a client that never asks again waits forever


class SilentServer:
    """A DescribeTask server whose first `unanswered` requests wait forever; the later ones get the description."""

    def __init__(self, node, space, unanswered: int):
        self.space, self.unanswered, self.requests, self._never = space, unanswered, 0, Future()
        # Reentrant: a call back that never ends would, in the node's default group, keep the later ones from
        # being served at all.
        node.create_service(DescribeTask, SERVICE, self._describe, callback_group=ReentrantCallbackGroup())

    async def _describe(self, request, response):
        self.requests += 1
        if self.requests <= self.unanswered:
            await self._never
        response.success = True
        response.description = description_message("push", "test", self.space)
        return response


@pytest.fixture
def space():
    return WorldConfig().task_space()


@pytest.fixture
def nodes(ros_context):
    """(server node, client node, the client's Graph): the server spins in a thread of its own. Spun by the
    client's executor, its never-ending call back would be that executor's pending task, which rclpy 7.1 runs
    first at every spin_once whose timeout differs from the last (wait_for_future's do), so no new request would
    ever be taken."""
    import rclpy

    server_node = rclpy.create_node("task_server", context=ros_context)
    client_node = rclpy.create_node("task_client", context=ros_context)
    server_executor = SingleThreadedExecutor(context=ros_context)
    server_executor.add_node(server_node)
    spinning = threading.Thread(target=server_executor.spin, daemon=True)
    spinning.start()
    graph = Graph(ros_context, client_node)
    yield server_node, client_node, graph
    graph.close()
    server_executor.shutdown()
    spinning.join()
    server_node.destroy_node()


def test_an_unanswered_describe_task_is_sent_again_and_the_task_arrives(nodes, space):
    server_node, client_node, graph = nodes
    server = SilentServer(server_node, space, unanswered=1)
    received = []
    client = TaskDescriptionClient(client_node, SERVICE, lambda s, d: received.append((s, d)),
                                   answer_timeout=ASK_AGAIN_AFTER)
    graph.spin_until(lambda: received, timeout=SPIN_LIMIT)
    asked = server.requests
    deadline = time.monotonic() + 3 * ASK_AGAIN_AFTER
    while time.monotonic() < deadline:  # with the task in hand, the client asks no more
        graph.executor.spin_once(timeout_sec=0.05)
    assert asked >= 2 and server.requests == asked and len(received) == 1
    (got, description), = received
    assert description.task == "push" and client.space is got
    np.testing.assert_array_equal(got.sample(5, np.random.default_rng(0)), space.sample(5, np.random.default_rng(0)))


def ask_from_a_call_back(graph, client, request, timeout):
    """calls.ask_async as a node's coroutine runs it: a task of the node's executor."""
    task = graph.executor.create_task(calls.ask_async(graph.client_node, client, request, timeout))
    graph.spin_until(task.done, timeout=2 * timeout)
    return task.result()


def ask_from_the_main_thread(graph, client, request, timeout):
    return calls.ask(graph.executor, client, request, timeout)


@pytest.mark.parametrize("how", [ask_from_the_main_thread, ask_from_a_call_back])
@pytest.mark.parametrize("unanswered, answered", [(2, True), (100, False)])
def test_ask_sends_again_until_answered_or_its_timeout(nodes, space, monkeypatch, unanswered, answered, how):
    server_node, client_node, graph = nodes
    monkeypatch.setattr(calls, "ASK_AGAIN_AFTER_S", ASK_AGAIN_AFTER)
    server = SilentServer(server_node, space, unanswered=unanswered)
    client = client_node.create_client(DescribeTask, SERVICE)
    timeout = 8 * ASK_AGAIN_AFTER
    started = time.monotonic()
    try:
        response = how(graph, client, DescribeTask.Request(), timeout)
    except calls.Unanswered as exc:
        response = exc
    took = time.monotonic() - started
    if answered:
        assert response.success and response.description.task == "push" and server.requests == unanswered + 1
    else:  # asked again, at most once per ASK_AGAIN_AFTER, and given up at the timeout
        assert isinstance(response, calls.Unanswered) and response.discovered, response
        assert str(response) == f"{SERVICE} did not answer within {timeout:g} s"
        assert took >= timeout and 3 <= server.requests <= timeout / ASK_AGAIN_AFTER


@pytest.mark.parametrize("how", [ask_from_the_main_thread, ask_from_a_call_back])
def test_a_service_that_never_appears_is_named_as_not_available(nodes, how):
    _, client_node, graph = nodes
    client = client_node.create_client(DescribeTask, "/test_lost_answers/nobody_serves_this")
    started = time.monotonic()
    with pytest.raises(calls.Unanswered, match="nobody_serves_this is not available") as raised:
        how(graph, client, DescribeTask.Request(), 1.0)
    assert not raised.value.discovered and time.monotonic() - started >= 1.0
