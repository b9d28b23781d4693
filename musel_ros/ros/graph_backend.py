"""The node graph as a Backend (musel_ros.run.backend): every step is a service call over DDS.

The orchestrator's own node holds the clients; calls are made from the main thread and the node is spun only
while a call is pending (never from inside a callback). Every call has a timeout, and a refused call raises
ServiceError with the node's message, so the CLI can report it in one line.

With several sim nodes (/musel/sim, /musel/sim_1, ...: `sims`), the k pushes of an iteration are spread over them
round-robin and run concurrently; the effects come back in the order of the inputs. A sim that goes away, does
not answer in time or answers with an internal error has its rows pushed again on the others (nothing lost, nothing logged twice; a sim that was
only slow may still run its rows, which matters on hardware, not in a simulation) and leaves the rotation;
when none is left, the push raises ServiceError(unavailable), and the rebuild that follows takes back every sim
that is there again.
"""
from __future__ import annotations

import time
from pathlib import Path

import numpy as np
from diagnostic_msgs.msg import DiagnosticArray
from lifecycle_msgs.srv import GetState
from rcl_interfaces.srv import GetParameters, ListParameters
from rclpy.node import Node
from rclpy.parameter import parameter_value_to_python
from rclpy.qos import DurabilityPolicy, QoSProfile
from visualization_msgs.msg import MarkerArray

from musel_msgs.msg import Evaluation, Experience, LearningProgressSnapshot
from musel_msgs.srv import (AddExperiences, DescribeTask, Execute, ExportModel, Lease, Predict, Reset, Select,
                            Train)
from musel_ros import names
from musel_ros.records import ExecutionRecord, SelectionRecord, TrainingRecord
from musel_ros.ros.calls import DISCOVERY_STEP_S, Unanswered, answer, ask, send
from musel_ros.ros.convert import from_snapshot_message, from_training_status
from musel_ros.ros.lifecycle import ACTIVE
from musel_ros.ros.node_support import flat
from musel_ros.ros.task_client import task_space_from_description
from musel_ros.run.backend import ServiceError
from musel_ros.run.writer import LATCHED, Encoded
from musel_ros.task.space import execute_timeout

SERVICES = {
    "add_experiences": (AddExperiences, names.ADD_EXPERIENCES_SERVICE),
    "train": (Train, names.TRAIN_SERVICE),
    "predict": (Predict, names.PREDICT_SERVICE),
    "export_model": (ExportModel, names.EXPORT_MODEL_SERVICE),
    "reset": (Reset, names.RESET_SERVICE),
    "select": (Select, names.SELECT_SERVICE),
    "acquire_graph": (Lease, names.ACQUIRE_GRAPH_SERVICE),
    "release_graph": (Lease, names.RELEASE_GRAPH_SERVICE),
}
PUBLISHED = {names.EXPERIENCE_TOPIC: Experience, names.EVALUATION_TOPIC: Evaluation,  # the orchestrator's own topics
             names.SCENE_TOPIC: MarkerArray, names.MARKERS_TOPIC: MarkerArray, names.LP_MARKERS_TOPIC: MarkerArray}
QUEUE = 100
LATCHED_QOS = QoSProfile(depth=LATCHED[names.SCENE_TOPIC]["depth"], durability=DurabilityPolicy.TRANSIENT_LOCAL)


class GraphBackend:
    """Args:
        node: the orchestrator's node.  executor: spins it (and, in one-process tests, the other nodes).
        call_timeout: seconds per call.  wait_timeout: seconds to wait for every service to appear.
        sims: how many sim nodes push (names.sim_node(0 .. sims-1)); every one must run the same world."""

    def __init__(self, node: Node, executor, call_timeout: float = 60.0, wait_timeout: float = 30.0,
                 sims: int = 1):
        if sims < 1:
            raise ServiceError(f"a run needs at least one sim node, got sims={sims}", unavailable=False)
        self.node, self.executor, self.call_timeout = node, executor, call_timeout
        self.clients = {key: node.create_client(srv, name) for key, (srv, name) in SERVICES.items()}
        self.sim_names = [names.sim_node(i) for i in range(sims)]
        self.sim_clients = [node.create_client(Execute, names.task_node_services(i)[1]) for i in range(sims)]
        self.describe_clients = [node.create_client(DescribeTask, names.task_node_services(i)[0]) for i in range(sims)]
        self.state_clients = [node.create_client(GetState, f"{names.node_path(name)}/get_state")
                              for name in (names.LEARNER_NODE, names.SELECTOR_NODE, *self.sim_names)]
        self.rotation = list(range(sims))  # the sims that take pushes; a failed one leaves until the next rebuild
        self.wait_until_ready(wait_timeout, every_sim=True)
        descriptions = [self._checked(client, self._query(client, DescribeTask.Request())).description
                        for client in self.describe_clients]
        for name, other in zip(self.sim_names[1:], descriptions[1:]):
            if other.config_hash != descriptions[0].config_hash:
                raise ServiceError(f"{names.node_path(name)} runs world {other.config_hash}, "
                                   f"{names.node_path(self.sim_names[0])} runs {descriptions[0].config_hash}: "
                                   "start every sim node with the same settings", unavailable=False)
        self.description = descriptions[0]
        self.execution_time_s = descriptions[0].execution_time_s  # the Execute timeout follows it (execute_timeout)
        self.task_space = task_space_from_description(descriptions[0])
        self.world_hash = descriptions[0].config_hash
        self._parameters = None
        self._expected = None  # the learner's sample count and round as this run's calls made them (after a reset)
        self.run_id, self._holder = "", ""  # set by acquire; every state-changing call carries run_id
        self.effect_spread: list[float] = []  # sent with every reset (set_effect_spread)
        self.publishers = {topic: node.create_publisher(msg_type, topic, LATCHED_QOS if topic in LATCHED else QUEUE)
                           for topic, msg_type in PUBLISHED.items()}

    def configuration(self) -> dict:
        """Every parameter of the graph's nodes, read through their parameter services (the record of a run)."""
        if self._parameters is None:
            self._parameters = self._fetch_parameters()
        return {"nodes": self._parameters, "sim_nodes": [names.node_path(name) for name in self.sim_names],
                "execution_time_s": self.execution_time_s}

    def settings(self) -> dict:
        """The learner's and the selector's parameters by name (the settings a run may override)."""
        nodes = self.configuration()["nodes"]
        return {**nodes.get(names.node_path(names.LEARNER_NODE), {}),
                **nodes.get(names.node_path(names.SELECTOR_NODE), {})}

    def _fetch_parameters(self) -> dict:
        result = {}
        for name in map(names.node_path, (*names.NODES, *self.sim_names[1:])):
            listing = self.node.create_client(ListParameters, f"{name}/list_parameters")
            getter = self.node.create_client(GetParameters, f"{name}/get_parameters")
            try:
                parameter_names = sorted(self._query(listing, ListParameters.Request()).result.names)
                answer = self._query(getter, GetParameters.Request(names=parameter_names))
            finally:
                self.node.destroy_client(listing)
                self.node.destroy_client(getter)
            result[name] = {n: parameter_value_to_python(v) for n, v in zip(parameter_names, answer.values)}
        return result

    def attach(self, writer) -> None:
        """The selector's LP snapshots and every node's /diagnostics go to writer (the run's bag); writer publishes
        the orchestrator's own topics live."""
        self.node.create_subscription(LearningProgressSnapshot, names.LEARNING_PROGRESS_TOPIC,
                                      lambda msg: writer(from_snapshot_message(msg)), QUEUE)
        self.node.create_subscription(DiagnosticArray, names.DIAGNOSTICS_TOPIC,
                                      lambda msg: writer(Encoded(names.DIAGNOSTICS_TOPIC, msg)), QUEUE)
        writer.publish = self.publish

    def close(self) -> None:
        """Nothing to release: the node and its clients belong to the caller."""

    def wait_until_ready(self, timeout: float, every_sim: bool = False):
        """Block until the learner's and the selector's services and the sims are available (again), and every
        managed node among them (musel_ros.ros.lifecycle: it has ~/get_state) is active, or raise ServiceError
        naming what is missing. A run starts with every sim (every_sim); a rebuild goes on with the sims that are
        there once one is (the others rejoin at the next rebuild)."""
        deadline = time.monotonic() + timeout
        sim_clients = self.sim_clients + self.describe_clients
        clients = {client.srv_name: client for client in [*self.clients.values(), *sim_clients]}
        sims = {client.srv_name for client in sim_clients}
        while True:
            self.executor.spin_once(timeout_sec=DISCOVERY_STEP_S)
            missing = [name for name, client in clients.items() if not client.service_is_ready()]
            enough = not missing or (not every_sim and set(missing) < sims)
            if enough:
                missing = self._not_active(deadline)
                enough = not missing
            if enough or time.monotonic() > deadline:
                break
        if not enough:
            hint = ("not active: is their lifecycle manager bringing them up? (musel-graph state)" if
                    all(name.endswith(")") for name in missing) else "are sim_node, learner_node and selector_node "
                    "running in this ROS_DOMAIN_ID?")
            raise ServiceError(f"not available after {timeout:g} s: {', '.join(missing)} ({hint})")
        self.rotation = [i for i, client in enumerate(self.sim_clients) if client.service_is_ready()]

    def _not_active(self, deadline: float) -> list[str]:
        """The managed nodes of the graph that are not active, each as 'NODE (STATE)' (a node whose get_state is
        not discovered is taken as unmanaged: its services are what counts)."""
        found = []
        for client in self.state_clients:
            if not client.service_is_ready():
                continue
            try:
                state = ask(self.executor, client, GetState.Request(), max(DISCOVERY_STEP_S,
                                                                           deadline - time.monotonic()))
            except Unanswered:
                continue  # it went away: the services' wait sees it
            if state.current_state.label != ACTIVE:
                found.append(f"{client.srv_name.rsplit('/', 1)[0]} ({state.current_state.label})")
        return found

    def _call(self, key: str, request):
        """One call; a node that vanishes while the call is pending fails it at once, not after the timeout."""
        return self._answer(self.clients[key], self._send(self.clients[key], request))

    @staticmethod
    def _send(client, request):
        """calls.send: ServiceError when the service is not there."""
        try:
            return send(client, request)
        except Unanswered as exc:
            raise ServiceError(str(exc)) from None

    def _answer(self, client, future, sent: float | None = None, timeout: float | None = None):
        """The response of a pending call sent at `sent` (time.monotonic(); default: now) and given `timeout`
        seconds (default: the call timeout), or ServiceError: refused (the node's message), gone or too slow."""
        timeout = self.call_timeout if timeout is None else timeout
        try:
            response = answer(self.executor, client, future, (time.monotonic() if sent is None else sent) + timeout,
                              timeout)
        except Unanswered as exc:
            raise ServiceError(str(exc)) from None
        return self._checked(client, response)

    def _query(self, client, request):
        """The answer to a call that changes nothing (calls.ask: asked again while unanswered), or ServiceError
        after the call timeout."""
        try:
            return ask(self.executor, client, request, self.call_timeout)
        except Unanswered as exc:
            raise ServiceError(str(exc)) from None

    @staticmethod
    def _checked(client, response):
        """The response, or ServiceError with the node's message when it refused."""
        if not response.success:
            raise ServiceError(f"{client.srv_name} refused: {response.message}",
                               unavailable=response.message.startswith(names.UNAVAILABLE),
                               node_fault=response.message.startswith(names.INTERNAL_ERROR))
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

    # The served task as a musel_ros.task.Task, so that its test grid can be executed through the graph.
    @property
    def name(self) -> str:
        return self.description.task

    def config_hash(self) -> str:
        return self.world_hash

    def set_effect_spread(self, spread) -> None:
        self.effect_spread = flat(spread)

    def reset(self, seed: int) -> None:
        if self.run_id:
            self.acquire(self.run_id, self._holder)
        self._call("reset", Reset.Request(seed=seed, run_id=self.run_id, effect_spread=self.effect_spread))
        self._expected = {"samples": 0, "round": 0}

    def _check(self, what: str, found: int, expected: int) -> None:
        """A call that timed out may still reach its node later (each service has its own DDS writer, so a late
        request can land after the reset of a rebuild): compare the learner's counts with what this run sent, and
        treat a difference like a lost node, so that the state is rebuilt from the log again."""
        if found != expected:
            raise ServiceError(f"the learner reports {what} {found}, this run expects {expected}: a request from "
                               "before an outage arrived late")

    def execute(self, raw) -> ExecutionRecord:
        """The rows of raw spread round-robin over the sims in the rotation, executed concurrently; a sim that
        fails leaves the rotation and its rows go to the others."""
        raw = np.asarray(raw, dtype=float)
        parts, pending = [], np.arange(len(raw))  # parts: (rows, response) of every answered share
        why = {}  # sim -> what it did
        while len(pending):
            if not self.rotation:
                raise ServiceError("no sim node is left to push: " + "; ".join(why.values()) if why else
                                   f"no sim node is left to push ({', '.join(map(names.node_path, self.sim_names))} "
                                   "went away or did not answer)")
            share = {sim: pending[j::len(self.rotation)] for j, sim in enumerate(self.rotation)}
            answered, failed = self._execute_shares(raw, share)
            parts += answered
            why.update(failed)
            for sim in failed:
                self.node.get_logger().warning(
                    f"{names.node_path(self.sim_names[sim])} failed mid-batch (gone, too slow or an internal error); its "
                    f"{len(share[sim])} input(s) go to the other sims, and it leaves the rotation until the graph is "
                    "rebuilt")
            self.rotation = [sim for sim in self.rotation if sim not in failed]
            pending = np.sort(np.concatenate([share[sim] for sim in failed])) if failed else pending[:0]
        return self._assemble(len(raw), parts)

    def _execute_shares(self, raw, share: dict) -> tuple[list, dict]:
        """Send every sim its rows at once and wait for all: ([(rows, response)], {sim that failed: what it did}).
        A refusal of the rows (every sim would refuse them) drops the other calls and raises."""
        calls, failed = {}, {}
        for sim, rows in share.items():
            if len(rows):
                try:
                    calls[sim] = self._send(self.sim_clients[sim], Execute.Request(rows=len(rows),
                                                                                   inputs=flat(raw[rows])))
                except ServiceError as exc:  # not there now
                    failed[sim] = str(exc)
        sent, answered = time.monotonic(), []
        for sim, future in calls.items():
            timeout = execute_timeout(len(share[sim]), self.execution_time_s, self.call_timeout)
            try:
                answered.append((share[sim], self._answer(self.sim_clients[sim], future, sent, timeout)))
            except ServiceError as exc:
                if not (exc.unavailable or exc.node_fault):
                    for other, call in calls.items():
                        if not call.done():
                            self.sim_clients[other].remove_pending_request(call)
                    raise
                failed[sim] = str(exc)
        return answered, failed

    def _assemble(self, n_rows: int, parts: list) -> ExecutionRecord:
        """One ExecutionRecord in input order from the sims' answers; sims that report other extras run other
        tasks (refused)."""
        extra_names = {tuple(response.extra_names) for _, response in parts}
        if len(extra_names) > 1:
            raise ServiceError(f"the sims answer different extras {sorted(map(list, extra_names))}: they run different "
                               "tasks", unavailable=False)
        extra_names = extra_names.pop() if extra_names else ()
        effects = np.empty((n_rows, self.task_space.effect_dim))
        settled = np.empty(n_rows, dtype=bool)
        extras = np.empty((n_rows, len(extra_names)))
        failures = [""] * n_rows
        for rows, response in parts:
            effects[rows] = np.reshape(response.effects, (len(rows), -1))
            settled[rows] = response.settled
            extras[rows] = np.reshape(response.extras, (len(rows), -1))
            if len(response.failures) not in (0, len(rows)):
                raise ServiceError(f"a sim answered {len(response.failures)} failure reasons for {len(rows)} rows",
                                   unavailable=False)
            for row, reason in zip(rows, response.failures):
                failures[row] = reason
        return ExecutionRecord(effects, settled, extra_names, extras, tuple(failures) if any(failures) else ())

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

    def select(self, strategy, m_cand, k, seed, shown=0) -> SelectionRecord:
        r = self._call("select", Select.Request(strategy=strategy, m_cand=m_cand, k=k, seed=seed,
                                                  return_candidates=shown > 0, run_id=self.run_id))
        input_dim = self.task_space.input_dim
        return SelectionRecord(np.reshape(r.selected, (-1, input_dim)), np.asarray(r.sigma),
                               np.asarray(r.min_distance), np.asarray(r.learning_progress), np.asarray(r.utility),
                               np.reshape(r.candidates, (-1, input_dim))[:shown],
                               np.asarray(r.candidate_utility)[:shown],
                               np.reshape(r.mean, (-1, self.task_space.effect_dim)))

    def predict(self, raw):
        response = self._call("predict", Predict.Request(rows=len(raw), inputs=flat(raw)))
        effect_dim = self.task_space.effect_dim
        return (np.reshape(response.mean, (-1, effect_dim)), np.reshape(response.std, (-1, effect_dim)),
                np.asarray(response.sigma))

    def save_model(self, path) -> None:
        """The learner's model as the checkpoint file at path (its bytes come over ROS: the learner may run on
        another machine)."""
        Path(path).write_bytes(self._call("export_model", ExportModel.Request()).checkpoint.tobytes())

    def publish(self, topic: str, message) -> None:
        """Publish a logged message live if the topic is the orchestrator's own (the nodes publish the rest)."""
        publisher = self.publishers.get(topic)
        if publisher is not None:
            publisher.publish(message)
