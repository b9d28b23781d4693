"""learner_node: owns the effect model and its training set (paper Sec. 3.2-3.3): the paper's SVDKL, an exact GP or
the family chosen from the data (parameter `model`, musel_ros.model.families).

Services add experiences, train rounds, predict with sigma, give the deep kernel's features (for the kernel-batch
peers) and the joint posterior covariance at given inputs (for IVR and EPIG), report training-set errors (for
learning progress), reset with a new seed, save/load checkpoints, and export the model as a checkpoint's bytes (a
run keeps it in its folder); every round is published on ~/training_status. The
model lives in musel_ros.model; the input space comes from the sim node, so inputs are encoded exactly as the sim
defines them. The learner also holds the graph's lease (musel_ros.lease, ~/acquire_graph and ~/release_graph):
while a run holds it, every state-changing call (add, train, reset, checkpoints, and the training errors of a
selection) from anyone else is refused. A refused request answers success=false with the reason and the node keeps
serving.
"""
from __future__ import annotations

import array
import dataclasses

import torch
from rcl_interfaces.msg import ParameterDescriptor

from musel_msgs.msg import TrainingStatus
from musel_msgs.srv import (AddExperiences, Checkpoint, ExportModel, Features, JointCovariance, Lease, Predict,
                            Reset, Train, TrainingErrors)
from musel_ros import names
from musel_ros.lease import DEFAULT_TIMEOUT_S, GraphLease
from musel_ros.model import checkpoints, families
from musel_ros.model.config import ModelConfig
from musel_ros.model.family import EffectLearner
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.ros.diagnostics import Diagnostics
from musel_ros.ros.lifecycle import ManagedNode, waiting_executor
from musel_ros.ros.node_support import (check_limit, declare_limit, declare_parameters_of, end_process, flat,
                                        read_settings, refuse_undeclared_parameters, rows, run_node)
from musel_ros.ros.task_client import TASK_TIMEOUT_S, TaskDescriptionClient
from musel_ros.task.test_grid import default_cache_dir

STATUS_QUEUE = 10
MAX_ROWS = 100_000
MAX_COVARIANCE_ROWS = 2000
MAX_ROUNDS = 100


class LearnerNode(ManagedNode):
    """A managed node (musel_ros.ros.lifecycle): configure takes the task's description (waiting up to
    `task_timeout`), builds the model and creates the services; with autostart (the default) that happens as soon
    as the description arrives. Its services appear only then, so a client that sees them can rely on the model."""

    def __init__(self, overrides: dict | None = None, **node_kwargs):
        super().__init__(names.LEARNER_NODE, **node_kwargs)
        declare_parameters_of(self, ModelConfig, overrides)
        task_service = self.declare_parameter("task_service", names.DESCRIBE_TASK_SERVICE, ParameterDescriptor(
            description="DescribeTask service of the task's node (defines the input encoding)", read_only=True)).value
        self.task_timeout = self.declare_parameter("task_timeout", TASK_TIMEOUT_S, ParameterDescriptor(
            description="seconds configure waits for the task's description", read_only=True)).value
        threads = self.declare_parameter("torch_threads", 1, ParameterDescriptor(
            description="torch CPU threads (the model is small and shares the CPU with the graph)",
            read_only=True)).value
        checkpoint_dir = (overrides or {}).get("checkpoint_dir", str(default_cache_dir() / "checkpoints"))
        self.checkpoint_dir = self.declare_parameter("checkpoint_dir", checkpoint_dir, ParameterDescriptor(
            description="folder of save/load_checkpoint: a request names a file inside it", read_only=True)).value
        self.max_rows = declare_limit(self, "max_rows", MAX_ROWS, "most rows one add or predict call may carry")
        self.max_covariance_rows = declare_limit(self, "max_covariance_rows", MAX_COVARIANCE_ROWS,
                                                 "most rows one joint_covariance call may carry (its answer holds "
                                                 "rows^2 values per effect)")
        self.max_rounds = declare_limit(self, "max_rounds", MAX_ROUNDS,
                                        "most training rounds one Train call may ask for")
        lease_timeout = self.declare_parameter("lease_timeout", (overrides or {}).get(
            "lease_timeout", DEFAULT_TIMEOUT_S), ParameterDescriptor(
            description="seconds after the holding run's last call until its lease of the graph lapses (a run "
                        "that died blocks a new one this long)", read_only=True)).value
        self.last_round: TrainingStatus | None = None
        self.model: EffectLearner | None = None
        self.diagnostics = Diagnostics(self, self.diagnostic_values, self.describe_state)
        refuse_undeclared_parameters(self)
        # autostart: a bad value ends the node now, not once the task is there
        self.config = read_settings(self, ModelConfig) if self.autostart else None
        self.lease_timeout = float(lease_timeout)
        self.lease = GraphLease(self.lease_timeout)
        torch.set_num_threads(threads)
        self.rounds = 0
        self.status_publisher = self.create_publisher(TrainingStatus, f"~/{names.TRAINING_STATUS}", STATUS_QUEUE)
        self.task = TaskDescriptionClient(self, task_service, lambda *_: self.autostart and self.bring_up_soon())

    def configure(self):
        config = read_settings(self, ModelConfig)
        self.space, description = self.task.wait(self.task_timeout)  # the task's, for the sizes of requests
        self.config = config.for_task(description.task)  # the family of `model: default` for this task
        self.model, self.rounds = families.build(self.space, self.config), 0
        for srv, name, callback in [
            (AddExperiences, names.ADD_EXPERIENCES, self.on_add_experiences),
            (Train, names.TRAIN, self.on_train),
            (Predict, names.PREDICT, self.on_predict),
            (Features, names.FEATURES, self.on_features),
            (JointCovariance, names.JOINT_COVARIANCE, self.on_joint_covariance),
            (TrainingErrors, names.TRAINING_ERRORS, self.on_training_errors),
            (Reset, names.RESET, self.on_reset),
            (Checkpoint, names.SAVE_CHECKPOINT, self.on_save),
            (Checkpoint, names.LOAD_CHECKPOINT, self.on_load),
            (ExportModel, names.EXPORT_MODEL, self.on_export),
            (Lease, names.ACQUIRE_GRAPH, self.on_acquire),
            (Lease, names.RELEASE_GRAPH, self.on_release),
        ]:
            self.serve(srv, f"~/{name}", callback)
        self.get_logger().info(f"task {description.task} (config {description.config_hash}): model "
                               f"{self.config.model} ready, seed {self.config.seed}")

    def release(self):
        """The model, its data and the lease go; the next configure takes the task's description again."""
        if self.model is not None:
            self.task.forget()
        self.model, self.last_round, self.rounds = None, None, 0
        self.lease = GraphLease(self.lease_timeout)

    def on_acquire(self, request, response):
        holder = self.lease.acquire(request.run_id, request.holder or f"run {request.run_id}")
        self._describe_lease(response)
        response.message = f"the graph is held by {holder.description}"

    def on_release(self, request, response):
        released = self.lease.release(request.run_id)
        self._describe_lease(response)
        response.message = "released" if released else f"run {request.run_id} did not hold the graph"

    def _describe_lease(self, response):
        holder = self.lease.holder()
        if holder is not None:
            response.holder_run_id, response.since = holder.run_id, holder.since
            response.expires_in = self.lease.timeout

    def on_add_experiences(self, request, response):
        self.lease.admit(request.run_id)
        check_limit(request.rows, self.max_rows, "rows", "max_rows")
        self.model.add(rows(request.inputs, request.rows, self.space.input_dim, "inputs"),
                       rows(request.effects, request.rows, self.space.effect_dim, "effects"))
        response.n_samples = self.model.n_samples

    def on_train(self, request, response):
        self.lease.admit(request.run_id)
        check_limit(request.rounds, self.max_rounds, "rounds", "max_rounds")
        for _ in range(max(1, request.rounds)):
            result = self.model.train_round()
            self.rounds += 1
            status = TrainingStatus(round=self.rounds, n_samples=self.model.n_samples,
                                    samples_trained=result.samples_trained, loss=result.loss,
                                    wall_time=result.wall_time, incident=result.incident, family=result.family,
                                    choice=result.choice)
            self.status_publisher.publish(status)
            self.last_round = status
            if result.incident:
                self.get_logger().warning(f"round {self.rounds}: {result.incident}")
            if result.choice:
                self.get_logger().info(f"round {self.rounds}: {result.choice}")
        response.status = status
        response.message = status.incident

    def diagnostic_values(self) -> dict:
        """The model and the last training round, for /diagnostics."""
        values = {"model": self.config.model if self.config else "-",
                  "samples": self.model.n_samples if self.model else 0,
                  "rounds": self.rounds}
        if self.last_round is not None:
            r = self.last_round
            values.update(family=r.family, last_round_loss=r.loss, last_round_wall_time_s=r.wall_time,
                          last_round_samples_trained=r.samples_trained, last_round_incident=r.incident or "none")
        return values

    def on_predict(self, request, response):
        answer_predict(self.model, self.space, self.max_rows, request, response)

    def on_features(self, request, response):
        check_limit(request.rows, self.max_rows, "rows", "max_rows")
        features = self.model.features(rows(request.inputs, request.rows, self.space.input_dim, "inputs"))
        response.dim, response.features = features.shape[1], flat(features)

    def on_joint_covariance(self, request, response):
        check_limit(request.rows, self.max_covariance_rows, "rows", "max_covariance_rows")
        joint = self.model.joint_covariance(rows(request.inputs, request.rows, self.space.input_dim, "inputs"))
        response.outputs, response.covariance, response.noise = len(joint.noise), flat(joint.latent), flat(joint.noise)

    def on_training_errors(self, request, response):
        if request.run_id:  # a selection (it changes the selector's LP state); empty: a read-only query
            self.lease.admit(request.run_id)
        response.errors = flat(self.model.training_errors())
        response.inputs, response.effects = flat(self.model.inputs), flat(self.model.effects)
        response.rows, response.round = self.model.n_samples, self.rounds

    def on_reset(self, request, response):
        self.lease.admit(request.run_id)
        if request.seed < 0:
            raise ValueError(f"seed must be >= 0, got {request.seed}")
        spread = None
        if len(request.effect_spread):
            spread = rows(request.effect_spread, 1, self.space.effect_dim, "effect_spread")[0]
        self.config = dataclasses.replace(self.config, seed=request.seed)
        scales = resolve_scales(self.space, self.config, spread)
        self.model, self.rounds = families.build(self.space, self.config, scales), 0
        response.message = f"empty model with seed {request.seed}, effect scales {scales.describe(self.space)}"

    def on_save(self, request, response):
        self.lease.admit(request.run_id)
        path = checkpoints.for_saving(self.checkpoint_dir, request.path)
        self.model.save(path)
        response.message = f"saved {self.model.n_samples} samples to {path}"

    def on_export(self, request, response):
        """The model as a checkpoint's bytes (read-only: no lease needed), for the run folder's model.pt."""
        response.checkpoint = array.array("B", checkpoints.encode(self.model))
        response.message = f"{self.model.family} model of {self.model.n_samples} samples"

    def on_load(self, request, response):
        self.lease.admit(request.run_id)
        path = checkpoints.for_loading(self.checkpoint_dir, request.path)
        model = families.load(path)
        if model.task_space != self.space:
            raise ValueError(f"{path} was trained on a different task space than the sim node serves")
        self.model, self.config = model, model.config
        response.message = f"loaded {model.n_samples} samples from {path}"


def answer_predict(model: EffectLearner, space, max_rows: int, request, response) -> None:
    """A Predict request's answer from `model` of the task `space` (the learner's, or a finished run's:
    learner_node.model_node)."""
    check_limit(request.rows, max_rows, "rows", "max_rows")
    prediction = model.predict(rows(request.inputs, request.rows, space.input_dim, "inputs"))
    response.mean, response.std, response.sigma = flat(prediction.mean), flat(prediction.std), flat(prediction.sigma)


def main(args=None):
    # Multi-threaded so that a managed configure can wait for the task's description (the fetch runs on another
    # thread); the services, the transitions and the diagnostics share the default group: one at a time.
    end_process(run_node(LearnerNode, executor_factory=waiting_executor, args=args))


if __name__ == "__main__":
    main()
