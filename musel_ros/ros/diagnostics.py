"""/diagnostics: every node of the graph says how it is, where ROS tools look (rqt_robot_monitor, the diagnostic
aggregator and Foxglove's diagnostics panel read diagnostic_msgs/DiagnosticArray on /diagnostics).

A node's status, named by its full name (/musel/learner), carries its state, the requests it answered and refused
(counted by musel_ros.ros.node_support.serve for every service), and what the node's own work says (the
learner's last training round and model family, the sim's executions per second: `values`). Its level is OK,
WARN when a request was refused since the last report (the refusal is the message), ERROR when one failed with an
internal error. A report goes out every `diagnostics_period` seconds (diagnostic_updater's default: 1 s) and
whenever a node asks for one; a graph run logs every node's reports in its bag (musel_ros.ros.graph_backend).
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Callable
from weakref import WeakKeyDictionary

from diagnostic_msgs.msg import DiagnosticArray, DiagnosticStatus, KeyValue
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from musel_ros import names

PERIOD_S = 1.0  # diagnostic_updater's default period
QUEUE = 10


@dataclass
class Requests:
    """A node's service requests: answered with success, refused (a bad request, no data yet) and failed by an
    internal error; the first refusal or failure since the last report."""

    answered: int = 0
    refused: int = 0
    failed: int = 0
    news: str = ""
    level: bytes = DiagnosticStatus.OK

    def count(self, outcome: bytes, message: str = "") -> None:
        """One request's outcome: DiagnosticStatus.OK (answered), WARN (refused) or ERROR (internal error)."""
        if outcome == DiagnosticStatus.OK:
            self.answered += 1
            return
        if outcome == DiagnosticStatus.WARN:
            self.refused += 1
        else:
            self.failed += 1
        if outcome > self.level or not self.news:
            self.level, self.news = outcome, message

    def report(self) -> tuple[bytes, str]:
        """(level, message) since the last report, and a fresh start."""
        out = (self.level, self.news)
        self.level, self.news = DiagnosticStatus.OK, ""
        return out


_requests: WeakKeyDictionary = WeakKeyDictionary()


def requests_of(node: Node) -> Requests:
    """The node's request counts (a node gets them at its first service request)."""
    counts = _requests.get(node)
    if counts is None:
        counts = _requests[node] = Requests()
    return counts


class Diagnostics:
    """A node's reports on /diagnostics. values: the node's own key-values (names and plain values), state: what
    the node is doing, in a word or two. Declare before refuse_undeclared_parameters: it adds the node's
    `diagnostics_period` parameter (0: no timer, reports only when asked)."""

    def __init__(self, node: Node, values: Callable[[], dict] = dict, state: Callable[[], str] = lambda: "serving"):
        self.node, self.values, self.state = node, values, state
        period = node.declare_parameter("diagnostics_period", PERIOD_S, ParameterDescriptor(
            description="seconds between the node's reports on /diagnostics (0: none)", read_only=True)).value
        if period < 0:
            raise ValueError(f"diagnostics_period must be >= 0, got {period}")
        self.publisher = node.create_publisher(DiagnosticArray, names.DIAGNOSTICS_TOPIC, QUEUE)
        self.timer = node.create_timer(period, self.publish) if period else None

    def status(self) -> DiagnosticStatus:
        """The node's status now (and the requests' news taken)."""
        counts = requests_of(self.node)
        level, news = counts.report()
        state = self.state()
        values = {"state": state, "requests_answered": counts.answered, "requests_refused": counts.refused,
                  "requests_failed": counts.failed, **self.values()}
        return DiagnosticStatus(level=level, name=self.node.get_fully_qualified_name(), message=news or state,
                                hardware_id=names.NAMESPACE,
                                values=[KeyValue(key=k, value=text(v)) for k, v in values.items()])

    def publish(self) -> None:
        message = DiagnosticArray(status=[self.status()])
        message.header.stamp = self.node.get_clock().now().to_msg()
        self.publisher.publish(message)


class Rate:
    """Events per second of a growing count, between one reading and the next (the sim's executions per second
    over the last report period)."""

    def __init__(self, clock: Callable[[], float] = time.monotonic):
        self.clock = clock
        self.count, self.at = 0, clock()

    def __call__(self, count: int) -> float:
        now = self.clock()
        rate = (count - self.count) / (now - self.at) if now > self.at else 0.0
        self.count, self.at = count, now
        return rate


def executions(count: Callable[[], int]) -> Callable[[], dict]:
    """The values of a task's node: executions so far and per second since the last report."""
    rate = Rate()

    def values() -> dict:
        n = count()
        return {"executions": n, "executions_per_second": rate(n)}

    return values


def text(value) -> str:
    """A diagnostic value as text: floats with 4 significant digits, everything else as str()."""
    return f"{value:.4g}" if isinstance(value, float) else str(value)


def values_of(status: DiagnosticStatus) -> dict[str, str]:
    """A status's key-values as a dict (for readers and tests)."""
    return {kv.key: kv.value for kv in status.values}
