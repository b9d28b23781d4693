"""The node graph as a Backend of musel_ros.loop: every step is a service call over DDS.

The orchestrator's own node holds the clients; calls are made from the main thread and the node is spun only
while a call is pending (never from inside a callback). Every call has a timeout, and a refused call raises
ServiceError with the node's message, so the CLI can report it in one line.
"""
from __future__ import annotations

import time

import numpy as np
from rclpy.node import Node

from musel_msgs.msg import Experience, LearningProgressSnapshot
from musel_msgs.srv import AddExperiences, DescribeTask, Predict, PushBatch, Reset, Select, Train
from musel_ros import records
from musel_ros.loop import ServiceError
from musel_ros.run_records import SelectionRecord, TrainingRecord
from musel_ros.mcap_log import EXPERIENCE_TOPIC
from musel_ros.ros_util import NAMESPACE, UNAVAILABLE, flat, task_space_from_description, wait_for_future
from musel_ros.task import EFFECT_DIM, INPUT_DIM

SERVICES = {
    "push_batch": (PushBatch, f"/{NAMESPACE}/sim/push_batch"),
    "describe_task": (DescribeTask, f"/{NAMESPACE}/sim/describe_task"),
    "add_experiences": (AddExperiences, f"/{NAMESPACE}/learner/add_experiences"),
    "train": (Train, f"/{NAMESPACE}/learner/train"),
    "predict": (Predict, f"/{NAMESPACE}/learner/predict"),
    "reset": (Reset, f"/{NAMESPACE}/learner/reset"),
    "select": (Select, f"/{NAMESPACE}/selector/select"),
}
SELECTOR_PROGRESS_TOPIC = f"/{NAMESPACE}/selector/learning_progress"
QUEUE = 100
WAIT_STEP = 0.1  # [s] spin granularity while waiting for services
CALL_POLL = 1.0  # [s] how often a pending call checks that its server is still there


class GraphBackend:
    """Args:
        node: the orchestrator's node.  executor: spins it (and, in one-process tests, the other nodes).
        call_timeout: seconds per call.  wait_timeout: seconds to wait for every service to appear.
        on_snapshot: receives the selector's LP snapshots as LearningProgressRecord."""

    def __init__(self, node: Node, executor, call_timeout: float = 60.0, wait_timeout: float = 30.0,
                 on_snapshot=None):
        self.node, self.executor, self.call_timeout = node, executor, call_timeout
        self.clients = {key: node.create_client(srv, name) for key, (srv, name) in SERVICES.items()}
        self.wait_for_services(wait_timeout)
        description = self._call("describe_task", DescribeTask.Request())
        self.task_space = task_space_from_description(description)
        self.description = description
        self.experience_publisher = node.create_publisher(Experience, EXPERIENCE_TOPIC, QUEUE)
        if on_snapshot is not None:
            node.create_subscription(LearningProgressSnapshot, SELECTOR_PROGRESS_TOPIC,
                                     lambda msg: on_snapshot(records.from_snapshot_message(msg)), QUEUE)

    def wait_for_services(self, timeout: float):
        """Block until every service of the graph is available (again), or raise ServiceError naming the missing."""
        deadline = time.monotonic() + timeout
        missing = list(self.clients)
        while missing and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=WAIT_STEP)
            missing = [key for key in missing if not self.clients[key].service_is_ready()]
        if missing:
            names = ", ".join(SERVICES[key][1] for key in missing)
            raise ServiceError(f"not available after {timeout:g} s: {names} (are sim_node, learner_node and "
                               f"selector_node running in this ROS_DOMAIN_ID?)")

    def _call(self, key: str, request):
        """One call; a node that vanishes while the call is pending fails it at once, not after the timeout."""
        client, name = self.clients[key], SERVICES[key][1]
        if not client.service_is_ready():
            raise ServiceError(f"{name} is not available")
        future = client.call_async(request)
        deadline = time.monotonic() + self.call_timeout
        while not wait_for_future(self.executor, future, CALL_POLL):
            if not client.service_is_ready() or time.monotonic() > deadline:
                client.remove_pending_request(future)
                why = "went away" if not client.service_is_ready() else f"did not answer within {self.call_timeout:g} s"
                raise ServiceError(f"{name} {why}")
        response = future.result()
        if not response.success:
            raise ServiceError(f"{name} refused: {response.message}",
                               unavailable=response.message.startswith(UNAVAILABLE))
        return response

    def reset(self, seed: int) -> None:
        self._call("reset", Reset.Request(seed=seed))

    def push(self, raw):
        response = self._call("push_batch", PushBatch.Request(rows=len(raw), inputs=flat(raw)))
        return np.reshape(response.effects, (-1, EFFECT_DIM)), np.array(response.settled, dtype=bool)

    def add(self, raw, effects):
        self._call("add_experiences", AddExperiences.Request(rows=len(raw), inputs=flat(raw), effects=flat(effects)))

    def train(self) -> TrainingRecord:
        s = self._call("train", Train.Request(rounds=1)).status
        return TrainingRecord(s.round, s.n_samples, s.samples_trained, s.loss, s.wall_time, s.incident)

    def select(self, strategy, m_cand, k, seed) -> SelectionRecord:
        r = self._call("select", Select.Request(strategy=strategy, m_cand=m_cand, k=k, seed=seed))
        return SelectionRecord(np.reshape(r.selected, (-1, INPUT_DIM)), np.asarray(r.sigma),
                               np.asarray(r.min_distance), np.asarray(r.learning_progress), np.asarray(r.utility))

    def predict_mean(self, raw):
        response = self._call("predict", Predict.Request(rows=len(raw), inputs=flat(raw)))
        return np.reshape(response.mean, (-1, EFFECT_DIM))

    def publish(self, experience: Experience):
        self.experience_publisher.publish(experience)
