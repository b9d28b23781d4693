"""The task description from the sim node: the input space every node must agree on."""
from __future__ import annotations

from typing import Callable

import numpy as np
from rclpy.node import Node

from musel_msgs.srv import DescribeTask
from musel_ros.task import TaskSpace


def task_space_from_description(response) -> TaskSpace:
    """The TaskSpace that a DescribeTask response describes."""
    return TaskSpace(alpha_range=(response.alpha_min, response.alpha_max),
                     polygon=np.reshape(response.region_polygon, (-1, 2)),
                     excluded_disks=np.reshape(response.excluded_disks, (-1, 3)))


class TaskDescriptionClient:
    """Fetches the task description from the sim node without blocking: retried on a timer until it arrives.

    Nodes that sample or encode inputs must agree with the sim on the input space, so they take it from the sim
    instead of rebuilding it from their own parameters. Until it arrives, `space` is None and the node logs what
    it waits for every `log_period` seconds."""

    def __init__(self, node: Node, service: str, on_ready: Callable[[TaskSpace, object], None],
                 retry_period: float = 0.2, log_period: float = 5.0):
        self._node, self._service, self._on_ready = node, service, on_ready
        self._client = node.create_client(DescribeTask, service)
        self._future = None
        self.space: TaskSpace | None = None
        self._log_period = log_period
        self._timer = node.create_timer(retry_period, self._poll)
        self._poll()

    def _poll(self):
        if self.space is not None:
            return
        self._node.get_logger().info(f"waiting for the task description from {self._service} "
                                     "(is sim_node running?)", throttle_duration_sec=self._log_period)
        if self._future is None and self._client.service_is_ready():
            self._future = self._client.call_async(DescribeTask.Request())
            self._future.add_done_callback(self._received)

    def _received(self, future):
        response = future.result()
        self._future = None
        if response is None or not response.success:
            return
        self.space = task_space_from_description(response)
        self._node.destroy_timer(self._timer)
        self._on_ready(self.space, response)
