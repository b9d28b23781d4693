"""Calling a service while discovery settles: the one way every node and the graph backend ask a service.

On a graph just started, each participant discovers the others on its own: a client can see a service later than
another node does, and an answer can be lost (ASK_AGAIN_AFTER_S). A call therefore waits for its service to be
discovered, then for its answer, and a call that changes nothing is sent again while unanswered. `ask` blocks (code
that spins its own executor: the orchestrator's graph backend); `ask_async` awaits (a node's coroutine call back:
nothing blocks its executor). Both raise Unanswered, whose message says which wait ran out.
"""
from __future__ import annotations

import time

from rclpy.node import Node
from rclpy.task import Future

ASK_AGAIN_AFTER_S = 3.0
"""Seconds a call that changes nothing (DescribeTask, a node's parameter services) may go unanswered before it is
sent again. On a graph just started, the answer can be lost: the client sees the service once its own endpoints
have matched the server's, but the server's response writer may not have matched the client's reader yet, and
Fast DDS waits only 100 ms for that before it drops the answer (ros2/rmw_fastrtps#390, ros2/ros2#1253). CI lost
the selector's DescribeTask answer so on a loaded 2-core box, and the graph never became ready. Such a call
changes nothing, so asking again is safe."""
DISCOVERY_STEP_S = 0.05  # [s] how often a call waiting for its service to be discovered looks again


NOT_AVAILABLE, WENT_AWAY, NO_ANSWER = "is not available", "went away", "did not answer"
WATCH_STEP_S = 1.0  # [s] how often a blocking call checks that its server is still there


class Unanswered(RuntimeError):
    """A call's service was not discovered (NOT_AVAILABLE), went away while the call waited (WENT_AWAY), or did not
    answer within its time (NO_ANSWER); the message names the service and says which."""

    def __init__(self, service: str, why: str, timeout: float = 0.0):
        self.service, self.why = service, why
        super().__init__(f"{service} did not answer within {timeout:g} s" if why == NO_ANSWER else f"{service} {why}")

    @property
    def discovered(self) -> bool:
        return self.why != NOT_AVAILABLE


def wait_for_future(executor, future, timeout: float | None = None, step: float = 0.5) -> bool:
    """Spin `executor` until `future` is done or `timeout` seconds passed; True when done.

    Use this instead of executor.spin_until_future_complete: in rclpy 7.1.6 (Jazzy) that call leaves three tasks
    in the executor per call, so every later call gets slower (+0.07 ms per earlier call, measured: 12.6 ms per
    call after 200 calls instead of 0.8 ms)."""
    deadline = None if timeout is None else time.monotonic() + timeout
    while not future.done() and not future.cancelled():
        left = step if deadline is None else min(step, deadline - time.monotonic())
        if left <= 0:
            return False
        executor.spin_once(timeout_sec=left)
    return future.done()


def ask(executor, client, request, timeout: float, again: bool = True, discovery_timeout: float | None = None,
        again_after: float | None = None):
    """The answer to a call, blocking: the service discovered within `discovery_timeout` (default: `timeout`)
    seconds, then answered within `timeout` seconds of the first send; sent again every `again_after` (default
    ASK_AGAIN_AFTER_S) seconds while unanswered where `again` (a call that changes nothing). Unanswered otherwise, at
    once if the server goes away."""
    discovered = _deadline(discovery_timeout, timeout)
    while not client.service_is_ready():
        if time.monotonic() >= discovered:
            raise Unanswered(client.srv_name, NOT_AVAILABLE)
        executor.spin_once(timeout_sec=DISCOVERY_STEP_S)
    deadline = time.monotonic() + timeout
    while True:
        attempt = time.monotonic() + _wait(again, deadline, again_after)
        try:
            return answer(executor, client, send(client, request), attempt, timeout)
        except Unanswered as exc:
            if exc.why != NO_ANSWER or time.monotonic() >= deadline:
                raise


def send(client, request):
    """The pending call of a request to a discovered service (Unanswered when it is not): `answer` waits for it.
    Apart from `ask` where calls to several servers go out at once (the graph backend's pushes over its sims)."""
    if not client.service_is_ready():
        raise Unanswered(client.srv_name, NOT_AVAILABLE)
    return client.call_async(request)


def answer(executor, client, future, deadline: float, timeout: float):
    """The response of a pending call by `deadline` (time.monotonic()), spinning `executor`; Unanswered (naming
    `timeout`) when it passes, or at once when the server goes away. A call given up is removed from the client."""
    while not wait_for_future(executor, future, max(0.0, min(WATCH_STEP_S, deadline - time.monotonic()))):
        gone = not client.service_is_ready()
        if gone or time.monotonic() >= deadline:
            client.remove_pending_request(future)
            raise Unanswered(client.srv_name, WENT_AWAY if gone else NO_ANSWER, timeout)
    return future.result()


async def ask_async(node: Node, client, request, timeout: float, callback_group=None, again: bool = True,
                    discovery_timeout: float | None = None, again_after: float | None = None):
    """`ask` from inside a node's coroutine call back: the node's executor spins on while the call waits on
    one-shot timers (in `callback_group`, which must let them run beside the waiting call back)."""
    discovered = _deadline(discovery_timeout, timeout)
    while not client.service_is_ready():
        if time.monotonic() >= discovered:
            raise Unanswered(client.srv_name, NOT_AVAILABLE)
        await sleep(node, DISCOVERY_STEP_S, callback_group)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        future = client.call_async(request)
        timer = node.create_timer(_wait(again, deadline, again_after), future.cancel, callback_group=callback_group)
        try:
            response = await future
        finally:
            node.destroy_timer(timer)
        if not future.cancelled():
            return response
        client.remove_pending_request(future)
    raise Unanswered(client.srv_name, NO_ANSWER, timeout)


async def sleep(node: Node, seconds: float, callback_group=None) -> None:
    """Yield to the node's executor for `seconds` (a one-shot timer's future: no thread blocked)."""
    woken = Future()
    timer = node.create_timer(seconds, lambda: woken.done() or woken.set_result(None), callback_group=callback_group)
    try:
        await woken
    finally:
        node.destroy_timer(timer)


def _deadline(discovery_timeout: float | None, timeout: float) -> float:
    return time.monotonic() + (timeout if discovery_timeout is None else discovery_timeout)


def _wait(again: bool, deadline: float, again_after: float | None) -> float:
    """How long one send waits for its answer: until the deadline, or `again_after` (ASK_AGAIN_AFTER_S) where it
    may be sent again (never negative: a timer's period must not be)."""
    left = max(0.0, deadline - time.monotonic())
    return min(ASK_AGAIN_AFTER_S if again_after is None else again_after, left) if again else left
