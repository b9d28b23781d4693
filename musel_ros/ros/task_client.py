"""The task description over ROS: TaskSpace <-> musel_msgs/TaskDescription, and the client that fetches it from the
task's node (every node that samples or encodes inputs must agree with it)."""
from __future__ import annotations

import threading
import time
from typing import Callable

import numpy as np
from rclpy.callback_groups import MutuallyExclusiveCallbackGroup, ReentrantCallbackGroup
from rclpy.node import Node

from musel_msgs.msg import EffectDimension, InputDimension, TaskDescription
from musel_msgs.srv import DescribeTask
from musel_ros.ros.calls import ASK_AGAIN_AFTER_S, Unanswered, ask_async, sleep
from musel_ros.ros.node_support import flat
from musel_ros.task import TaskSpace
from musel_ros.task.space import checked_execution_time

TASK_TIMEOUT_S = 30.0  # [s] a managed node's configure waits this long for the task's description (task_timeout)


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
    """Fetches the task description from the task's node without blocking, however long the node takes to appear.

    Nodes that sample or encode inputs must agree with the task on the input space, so they take it from the task's
    node instead of rebuilding it from their own parameters. Until it arrives, `space` is None and the node logs
    what it waits for every `log_period` seconds; then on_ready(space, description) runs (a managed node with
    autostart configures itself there) and `wait` returns it (a managed node's configure). The fetch is a coroutine
    of the node's executor around calls.ask_async: a call unanswered for `answer_timeout` seconds is sent again
    (calls.ASK_AGAIN_AFTER_S says why), a refusal (e.g. a task node not active yet) asked again after
    `retry_period`."""

    def __init__(self, node: Node, service: str, on_ready: Callable[[TaskSpace, object], None] = lambda *_: None,
                 retry_period: float = 0.2, log_period: float = 5.0, answer_timeout: float = ASK_AGAIN_AFTER_S):
        self._node, self._service, self._on_ready = node, service, on_ready
        self._group = ReentrantCallbackGroup()  # the fetch's timers run while the fetch awaits
        self._client = node.create_client(DescribeTask, service, callback_group=self._group)
        self.space: TaskSpace | None = None
        self.description = None
        self._arrived = threading.Event()
        self._retry_period, self._log_period, self._answer_timeout = retry_period, log_period, answer_timeout
        self._fetching = False
        self._begin()

    def _begin(self) -> None:
        # Started by a timer of its own exclusive group: the fetch holds the group while it runs, so the timer cannot
        # start a second fetch before the first has cancelled it.
        self._fetching = True
        self._start = self._node.create_timer(0.0, self._fetch, callback_group=MutuallyExclusiveCallbackGroup())

    def forget(self) -> None:
        """Drop the description (a managed node's cleanup: the task's node may have changed); the next `wait`
        fetches it again."""
        if not self._fetching:
            self.space = self.description = None
            self._arrived.clear()

    def wait(self, timeout: float) -> tuple[TaskSpace, object]:
        """(space, description), waiting up to `timeout` seconds for it (the fetch must run on another executor
        thread: a multi-threaded executor); RuntimeError saying what is missing."""
        if self.space is None and not self._fetching:
            self._begin()
        deadline = time.monotonic() + timeout
        while not self._arrived.wait(0.1):
            if time.monotonic() > deadline or not self._node.context.ok():
                raise RuntimeError(f"no task description from {self._service} within {timeout:g} s (is the "
                                   "task's node, e.g. sim_node, running and active?)")
        return self.space, self.description

    async def _fetch(self):
        self._node.destroy_timer(self._start)  # once: the fetch goes on until the task is known
        while self.space is None:
            self._node.get_logger().info(f"waiting for the task description from {self._service} "
                                         "(is the task's node, e.g. sim_node, running?)",
                                         throttle_duration_sec=self._log_period)
            try:
                response = await ask_async(self._node, self._client, DescribeTask.Request(), self._log_period,
                                           self._group, again_after=self._answer_timeout)
            except Unanswered:
                continue
            if not response.success:
                await sleep(self._node, self._retry_period, self._group)
                continue
            self.space, self.description = task_space_from_description(response.description), response.description
            self._fetching = False
            self._arrived.set()
            self._on_ready(self.space, response.description)
