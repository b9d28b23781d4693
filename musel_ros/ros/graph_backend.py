"""The node graph as a Backend (musel_ros.run.backend): every step is a service call over DDS.

The orchestrator's own node holds the clients; calls are made from the main thread and the node is spun only
while a call is pending (never from inside a callback). Every call has a timeout, and a refused call raises
ServiceError with the node's message, so the CLI can report it in one line.
"""
from __future__ import annotations

import time

import numpy as np
from rclpy.node import Node

from rcl_interfaces.srv import GetParameters, ListParameters
from rclpy.parameter import parameter_value_to_python

from musel_msgs.msg import Evaluation, Experience, LearningProgressSnapshot
from musel_msgs.srv import AddExperiences, DescribeTask, Lease, Predict, PushBatch, Reset, Select, Train
from musel_ros import names
from musel_ros.records import SelectionRecord, TrainingRecord
from musel_ros.ros.convert import from_snapshot_message, from_training_status
from musel_ros.ros.node_support import flat, wait_for_future
from musel_ros.ros.task_client import task_space_from_description
from musel_ros.run.backend import ServiceError
from musel_ros.task import EFFECT_DIM, INPUT_DIM

SERVICES = {
    "push_batch": (PushBatch, names.PUSH_BATCH_SERVICE),
    "describe_task": (DescribeTask, names.DESCRIBE_TASK_SERVICE),
    "add_experiences": (AddExperiences, names.ADD_EXPERIENCES_SERVICE),
    "train": (Train, names.TRAIN_SERVICE),
    "predict": (Predict, names.PREDICT_SERVICE),
    "reset": (Reset, names.RESET_SERVICE),
    "select": (Select, names.SELECT_SERVICE),
    "acquire_graph": (Lease, names.ACQUIRE_GRAPH_SERVICE),
    "release_graph": (Lease, names.RELEASE_GRAPH_SERVICE),
}
PUBLISHED = {names.EXPERIENCE_TOPIC: Experience, names.EVALUATION_TOPIC: Evaluation}  # the orchestrator's own topics
QUEUE = 100
WAIT_STEP = 0.1  # [s] spin granularity while waiting for services
CALL_POLL = 1.0  # [s] how often a pending call checks that its server is still there


class GraphBackend:
    """Args:
        node: the orchestrator's node.  executor: spins it (and, in one-process tests, the other nodes).
        call_timeout: seconds per call.  wait_timeout: seconds to wait for every service to appear."""

    def __init__(self, node: Node, executor, call_timeout: float = 60.0, wait_timeout: float = 30.0):
        self.node, self.executor, self.call_timeout = node, executor, call_timeout
        self.clients = {key: node.create_client(srv, name) for key, (srv, name) in SERVICES.items()}
        self.wait_until_ready(wait_timeout)
        description = self._call("describe_task", DescribeTask.Request())
        self.task_space = task_space_from_description(description)
        self.world_hash = description.config_hash
        self._parameters = None
        self._expected = None  # the learner's sample count and round as this run's calls made them (after a reset)
        self.run_id, self._holder = "", ""  # set by acquire; every state-changing call carries run_id
        self.publishers = {topic: node.create_publisher(msg_type, topic, QUEUE) for topic, msg_type in PUBLISHED.items()}

    def configuration(self) -> dict:
        """Every parameter of the graph's nodes, read through their parameter services (the record of a run)."""
        if self._parameters is None:
            self._parameters = self._fetch_parameters()
        return {"nodes": self._parameters}

    def settings(self) -> dict:
        """The learner's and the selector's parameters by name (the settings a run may override)."""
        nodes = self.configuration()["nodes"]
        return {**nodes.get(names.node_path(names.LEARNER_NODE), {}),
                **nodes.get(names.node_path(names.SELECTOR_NODE), {})}

    def _fetch_parameters(self) -> dict:
        result = {}
        for name in map(names.node_path, names.NODES):
            values = {}
            listing = self.node.create_client(ListParameters, f"{name}/list_parameters")
            getter = self.node.create_client(GetParameters, f"{name}/get_parameters")
            future = listing.call_async(ListParameters.Request())
            if wait_for_future(self.executor, future, self.call_timeout):
                parameter_names = sorted(future.result().result.names)
                future = getter.call_async(GetParameters.Request(names=parameter_names))
                if wait_for_future(self.executor, future, self.call_timeout):
                    values = {n: parameter_value_to_python(v)
                              for n, v in zip(parameter_names, future.result().values)}
            self.node.destroy_client(listing)
            self.node.destroy_client(getter)
            result[name] = values
        return result

    def attach(self, writer) -> None:
        """The selector's LP snapshots go to writer; writer publishes the orchestrator's own topics live."""
        self.node.create_subscription(LearningProgressSnapshot, names.LEARNING_PROGRESS_TOPIC,
                                      lambda msg: writer(from_snapshot_message(msg)), QUEUE)
        writer.publish = self.publish

    def close(self) -> None:
        """Nothing to release: the node and its clients belong to the caller."""

    def wait_until_ready(self, timeout: float):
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
                               unavailable=response.message.startswith(names.UNAVAILABLE))
        return response

    def acquire(self, run_id: str, holder: str) -> None:
        """Take the graph's lease for this run (musel_ros.lease); ServiceError naming the holder if another run
        has it. Every reset takes it again, so a rebuild after a node restart (which forgets the lease) holds it."""
        self.run_id, self._holder = run_id, holder
        self._call("acquire_graph", Lease.Request(run_id=run_id, holder=holder))

    def release(self) -> None:
        """Give the lease back (best effort: a graph that is gone has nothing to release)."""
        if self.run_id and self.clients["release_graph"].service_is_ready():
            try:
                self._call("release_graph", Lease.Request(run_id=self.run_id, holder=self._holder))
            except ServiceError:
                pass

    def reset(self, seed: int) -> None:
        if self.run_id:
            self.acquire(self.run_id, self._holder)
        self._call("reset", Reset.Request(seed=seed, run_id=self.run_id))
        self._expected = {"samples": 0, "round": 0}

    def _check(self, what: str, found: int, expected: int) -> None:
        """A call that timed out may still reach its node later (each service has its own DDS writer, so a late
        request can land after the reset of a rebuild): compare the learner's counts with what this run sent, and
        treat a difference like a lost node, so that the state is rebuilt from the log again."""
        if found != expected:
            raise ServiceError(f"the learner reports {what} {found}, this run expects {expected}: a request from "
                               "before an outage arrived late")

    def push(self, raw):
        response = self._call("push_batch", PushBatch.Request(rows=len(raw), inputs=flat(raw)))
        return np.reshape(response.effects, (-1, EFFECT_DIM)), np.array(response.settled, dtype=bool)

    def add(self, raw, effects):
        response = self._call("add_experiences", AddExperiences.Request(rows=len(raw), inputs=flat(raw),
                                                                         effects=flat(effects), run_id=self.run_id))
        if self._expected is not None:
            self._expected["samples"] += len(raw)
            self._check("n_samples", response.n_samples, self._expected["samples"])

    def train(self) -> TrainingRecord:
        record = from_training_status(self._call("train", Train.Request(rounds=1, run_id=self.run_id)).status)
        if self._expected is not None:
            self._expected["round"] += 1
            self._check("training round", record.round, self._expected["round"])
            self._check("n_samples", record.n_samples, self._expected["samples"])
        return record

    def select(self, strategy, m_cand, k, seed) -> SelectionRecord:
        r = self._call("select", Select.Request(strategy=strategy, m_cand=m_cand, k=k, seed=seed,
                                                  run_id=self.run_id))
        return SelectionRecord(np.reshape(r.selected, (-1, INPUT_DIM)), np.asarray(r.sigma),
                               np.asarray(r.min_distance), np.asarray(r.learning_progress), np.asarray(r.utility))

    def predict(self, raw):
        response = self._call("predict", Predict.Request(rows=len(raw), inputs=flat(raw)))
        return (np.reshape(response.mean, (-1, EFFECT_DIM)), np.reshape(response.std, (-1, EFFECT_DIM)),
                np.asarray(response.sigma))

    def publish(self, topic: str, message) -> None:
        """Publish a logged message live if the topic is the orchestrator's own (the nodes publish the rest)."""
        publisher = self.publishers.get(topic)
        if publisher is not None:
            publisher.publish(message)
