"""The task description over ROS: TaskSpace <-> musel_msgs/TaskDescription, and the client that fetches it from the
task's node (every node that samples or encodes inputs must agree with it)."""
from __future__ import annotations

import time
from typing import Callable

import numpy as np
from rclpy.node import Node

from musel_msgs.msg import EffectDimension, InputDimension, TaskDescription
from musel_msgs.srv import DescribeTask
from musel_ros.ros.node_support import ASK_AGAIN_AFTER_S, flat
from musel_ros.task import TaskSpace, checked_execution_time


def description_message(task: str, config_hash: str, space: TaskSpace, test_grid=(), metadata=None,
                        execution_time_s: float = 0.0) -> TaskDescription:
    """The TaskDescription of a task: its name, configuration hash, space, test-grid shape, metadata (str -> str) and
    the longest one execution may take [s] (0: not said)."""
    plain = space.description()
    region = plain["region"] or {"dims": [], "polygon": [], "excluded_disks": [], "note": "", "keep_out_note": ""}
    metadata = dict(metadata or {})
    return TaskDescription(
        task=task, config_hash=config_hash, inputs=[InputDimension(**d) for d in plain["inputs"]],
        effects=[EffectDimension(**d) for d in plain["effects"]], region_dims=list(region["dims"]),
        region_polygon=flat(np.ravel(region["polygon"])), excluded_disks=flat(np.ravel(region["excluded_disks"])),
        region_note=region["note"], keep_out_note=region["keep_out_note"], test_grid=[int(n) for n in test_grid],
        execution_time_s=checked_execution_time(execution_time_s), metadata_keys=list(metadata),
        metadata_values=[str(v) for v in metadata.values()])


def task_space_from_description(description: TaskDescription) -> TaskSpace:
    """The TaskSpace that a TaskDescription describes (ValueError when it is not a valid space)."""
    region = None
    if description.region_dims:
        region = {"dims": list(description.region_dims), "polygon": np.reshape(description.region_polygon, (-1, 2)),
                  "excluded_disks": np.reshape(description.excluded_disks, (-1, 3)), "note": description.region_note,
                  "keep_out_note": description.keep_out_note}
    return TaskSpace.from_description({
        "inputs": [{"name": d.name, "unit": d.unit, "kind": d.kind, "lower": d.lower, "upper": d.upper}
                   for d in description.inputs],
        "effects": [{"name": d.name, "unit": d.unit, "scale": d.scale} for d in description.effects],
        "region": region})


class TaskDescriptionClient:
    """Fetches the task description from the task's node without blocking: retried on a timer until it arrives.

    Nodes that sample or encode inputs must agree with the task on the input space, so they take it from the task's
    node instead of rebuilding it from their own parameters. Until it arrives, `space` is None and the node logs
    what it waits for every `log_period` seconds. A call unanswered for `answer_timeout` seconds is given up and
    sent again (node_support.ASK_AGAIN_AFTER_S says why)."""

    def __init__(self, node: Node, service: str, on_ready: Callable[[TaskSpace, object], None],
                 retry_period: float = 0.2, log_period: float = 5.0, answer_timeout: float = ASK_AGAIN_AFTER_S):
        self._node, self._service, self._on_ready = node, service, on_ready
        self._client = node.create_client(DescribeTask, service)
        self._future = None
        self._sent_at = 0.0
        self.space: TaskSpace | None = None
        self._log_period, self._answer_timeout = log_period, answer_timeout
        self._timer = node.create_timer(retry_period, self._poll)
        self._poll()

    def _poll(self):
        if self.space is not None:
            return
        self._node.get_logger().info(f"waiting for the task description from {self._service} "
                                     "(is the task's node, e.g. sim_node, running?)",
                                     throttle_duration_sec=self._log_period)
        if self._future is not None and time.monotonic() - self._sent_at > self._answer_timeout:
            self._node.get_logger().warning(f"no answer from {self._service} within {self._answer_timeout:g} s: "
                                            "asking again")
            self._client.remove_pending_request(self._future)
            self._future = None
        if self._future is None and self._client.service_is_ready():
            self._future = self._client.call_async(DescribeTask.Request())
            self._sent_at = time.monotonic()
            self._future.add_done_callback(self._received)

    def _received(self, future):
        if future is not self._future:  # a call given up (remove_pending_request) that was answered after all
            return
        response = future.result()
        self._future = None
        if response is None or not response.success:
            return
        self.space = task_space_from_description(response.description)
        self._node.destroy_timer(self._timer)
        self._on_ready(self.space, response.description)
