"""selector_node: samples candidates, asks the learner for sigma and predictions, applies LP and MD, returns the top k.

Paper Sec. 3.4-3.5 and Algorithm 1, lines 6-8; the formulas live in musel_ros.selection. State is pulled from the
learner: every select first fetches the learner's training inputs and per-sample errors (TrainingErrors); when the
learner's round has advanced since the last select, those errors become one LP update (E^t per region), and the
inputs are the set MD is measured to. So the selector never disagrees with the learner about the data, and the
orchestrator sends it nothing but the select request, with its run id, which the learner checks against the graph's
lease (musel_ros.lease) before the LP state changes. Learner calls are awaited asynchronously (clients in their
own callback group, no nested spinning) and time out after `learner_timeout`.
"""
from __future__ import annotations

import time

import numpy as np
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.callback_groups import ReentrantCallbackGroup

from musel_msgs.msg import LearningProgressSnapshot
from musel_msgs.srv import Features, JointCovariance, Predict, Select, TrainingErrors
from musel_ros import names
from musel_ros.ros.calls import Unanswered, ask_async
from musel_ros.ros.convert import to_message
from musel_ros.ros.diagnostics import Diagnostics
from musel_ros.ros.lifecycle import ManagedNode, waiting_executor
from musel_ros.ros.node_support import (check_limit, declare_limit, declare_parameters_of, end_process, flat,
                                        read_settings, refuse_undeclared_parameters, run_node)
from musel_ros.ros.task_client import TASK_TIMEOUT_S, TaskDescriptionClient
from musel_ros.selection.config import SelectorConfig
from musel_ros.selection.selector import Selector, learning_progress_record, needs_covariance, needs_features
from musel_ros.selection.strategies import check_request

SNAPSHOT_QUEUE = 10
MAX_CANDIDATES = 100_000


class LearnerUnavailable(RuntimeError):
    """The learner is gone or did not answer in time (the message says so with the UNAVAILABLE mark)."""

    def __init__(self, message: str):
        super().__init__(f"{names.UNAVAILABLE} {message}")


class LearnerRefused(RuntimeError):
    """The learner answered success=false."""


class SelectorNode(ManagedNode):
    """A managed node (musel_ros.ros.lifecycle): configure takes the task's description (waiting up to
    `task_timeout`), builds the selection and its service; with autostart (the default) as soon as the description
    arrives."""

    def __init__(self, overrides: dict | None = None, **node_kwargs):
        super().__init__(names.SELECTOR_NODE, **node_kwargs)
        declare_parameters_of(self, SelectorConfig, overrides)

        def parameter(name, default, description):
            value = (overrides or {}).get(name, default)
            return self.declare_parameter(name, value, ParameterDescriptor(description=description,
                                                                           read_only=True)).value

        self.learner_timeout = parameter("learner_timeout", 5.0, "seconds to wait for each learner call: for its "
                                          "service to be discovered, then for its answer")
        task_service = parameter("task_service", names.DESCRIBE_TASK_SERVICE,
                                 "DescribeTask service of the sim node")
        self.task_timeout = parameter("task_timeout", TASK_TIMEOUT_S, "seconds configure waits for the task's "
                                      "description")
        predict_service = parameter("predict_service", names.PREDICT_SERVICE, "Predict service of the learner")
        errors_service = parameter("errors_service", names.TRAINING_ERRORS_SERVICE,
                                   "TrainingErrors service of the learner")
        features_service = parameter("features_service", names.FEATURES_SERVICE,
                                     "Features service of the learner (for the kernel-batch peers)")
        covariance_service = parameter("covariance_service", names.JOINT_COVARIANCE_SERVICE,
                                       "JointCovariance service of the learner (for ivr and epig)")
        self.max_candidates = declare_limit(self, "max_candidates", MAX_CANDIDATES,
                                            "most candidates one select may ask for")
        self.selector: Selector | None = None
        self.diagnostics = Diagnostics(self, state=self.describe_state)
        refuse_undeclared_parameters(self)
        # autostart: a bad value ends the node now, not once the task is there
        self.config = read_settings(self, SelectorConfig) if self.autostart else None
        self.clients_group = ReentrantCallbackGroup()
        self.predict_client = self.create_client(Predict, predict_service, callback_group=self.clients_group)
        self.errors_client = self.create_client(TrainingErrors, errors_service, callback_group=self.clients_group)
        self.features_client = self.create_client(Features, features_service, callback_group=self.clients_group)
        self.covariance_client = self.create_client(JointCovariance, covariance_service,
                                                    callback_group=self.clients_group)
        self.task = TaskDescriptionClient(self, task_service, lambda *_: self.autostart and self.bring_up_soon())
        self.snapshot_publisher = self.create_publisher(LearningProgressSnapshot, f"~/{names.LEARNING_PROGRESS}",
                                                        SNAPSHOT_QUEUE)

    def configure(self):
        """The select service appears only now, so a client that sees it can rely on the input space."""
        self.config = read_settings(self, SelectorConfig)
        space, description = self.task.wait(self.task_timeout)
        try:
            self.selector = Selector(space, self.config)
        except ValueError as exc:  # e.g. lp_bins for another number of input dimensions
            raise ValueError(f"cannot select for task {description.task}: {exc}") from None
        self.space = space  # the task's, for the sizes of requests
        self.serve(Select, f"~/{names.SELECT}", self.on_select)
        self.get_logger().info(f"task {description.task} (config {description.config_hash}): selecting")

    def release(self):
        """The LP state goes; the next configure takes the task's description again."""
        if self.selector is not None:
            self.task.forget()
        self.selector = None

    async def _call(self, client, request):
        """A learner call (calls.ask_async: the service discovered within learner_timeout, on a graph just started
        this node can see it later than the orchestrator does; then answered within learner_timeout; sent once, as
        the learner may be busy training); LearnerUnavailable or LearnerRefused with the reason."""
        try:
            response = await ask_async(self, client, request, self.learner_timeout, self.clients_group, again=False)
        except Unanswered as exc:
            hint = "" if exc.discovered else " (is learner_node running?)"
            raise LearnerUnavailable(f"{exc}{hint}") from None
        if not response.success:
            if response.message.startswith(names.UNAVAILABLE):  # e.g. a managed learner not active: wait for it
                raise LearnerUnavailable(f"{client.srv_name}: {response.message.removeprefix(names.UNAVAILABLE)}")
            raise LearnerRefused(f"{client.srv_name}: {response.message}")
        return response

    async def on_select(self, request, response):
        # Refuse a bad request before asking the learner anything (begin checks it again, cheaply).
        if not request.run_id:
            raise ValueError("select needs the calling run's run_id (a select updates the LP state; the learner "
                             "refuses it while another run holds the graph)")
        check_request(request.strategy, request.m_cand, request.k, request.seed)
        check_limit(request.m_cand, self.max_candidates, "m_cand", "max_candidates")
        await self._select(request, response)

    async def _select(self, request, response):
        selector, timings = self.selector, {}
        clock = time.perf_counter()

        def lap(name):
            nonlocal clock
            now = time.perf_counter()
            timings[name], clock = now - clock, now

        # The run id goes with the learner call: the learner refuses it unless that run holds the graph (or it is
        # free), so a select from another run never reaches the LP state.
        errors = await self._call(self.errors_client, TrainingErrors.Request(run_id=request.run_id))
        lap("learner_errors")
        pending = selector.begin(request.strategy, request.m_cand, request.k, request.seed, errors.round,
                                 np.reshape(errors.inputs, (-1, self.space.input_dim)), np.asarray(errors.errors),
                                 np.asarray(errors.effects))
        if pending.lp_updated:
            self._publish_snapshot()
        lap("lp_update_and_sampling")
        candidates = pending.candidates
        predicted = await self._call(self.predict_client, Predict.Request(rows=len(candidates),
                                                                          inputs=flat(candidates)))
        sigma = np.asarray(predicted.sigma)
        lap("sigma")
        features = None
        if needs_features(request.strategy):
            features = await self._features(candidates, pending.train_raw)
            lap("features")
        covariance = None
        if needs_covariance(request.strategy):
            covariance = await self._joint_covariance(pending.joint_inputs())
            lap("joint_covariance")
        selection, lp = selector.finish(pending, sigma, np.asarray(predicted.mean), features, covariance)
        lap("lp_md_and_ranking")
        response.selected = flat(candidates[selection.picks])
        response.sigma, response.min_distance = flat(selection.pick_sigma), flat(selection.pick_min_distance)
        response.learning_progress = flat(selection.pick_learning_progress)
        response.utility = flat(selection.pick_utility)
        response.mean = flat(np.reshape(predicted.mean, (len(candidates), -1))[selection.picks])
        if request.return_candidates:
            response.candidates, response.candidate_sigma = flat(candidates), flat(sigma)
            response.candidate_min_distance = flat(selection.candidate_min_distance)
            response.candidate_learning_progress = flat(lp)
            response.candidate_utility = flat(selection.candidate_utility)
        response.timing_names, response.timing_seconds = list(timings), flat(list(timings.values()))
        response.training_round = errors.round

    async def _features(self, candidates: np.ndarray, train_raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The learner's features of the candidates and of the training inputs, in one call."""
        both = np.concatenate([candidates, train_raw])
        answer = await self._call(self.features_client, Features.Request(rows=len(both), inputs=flat(both)))
        features = np.reshape(answer.features, (len(both), answer.dim))
        return features[:len(candidates)], features[len(candidates):]

    async def _joint_covariance(self, inputs: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The learner's joint covariance (E x M x M latent, E noise variances) at the M rows of inputs."""
        answer = await self._call(self.covariance_client, JointCovariance.Request(rows=len(inputs),
                                                                                 inputs=flat(inputs)))
        latent = np.reshape(answer.covariance, (answer.outputs, len(inputs), len(inputs)))
        return latent, np.asarray(answer.noise)

    def _publish_snapshot(self):
        self.snapshot_publisher.publish(to_message(learning_progress_record(self.selector))[1])


def main(args=None):
    end_process(run_node(SelectorNode, executor_factory=waiting_executor, args=args))


if __name__ == "__main__":
    main()
