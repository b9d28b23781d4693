"""The musel_ros core called directly: the same steps the nodes perform, in the same order, without ROS."""
from __future__ import annotations

import dataclasses

import numpy as np

from musel_ros.model import families
from musel_ros.model.config import ModelConfig
from musel_ros.model.family import Prediction, RoundResult
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.records import SelectionRecord, TrainingRecord
from musel_ros.run.backend import Sink
from musel_ros.selection.config import SelectorConfig
from musel_ros.selection.selector import Selector, learning_progress_record, needs_covariance, needs_features
from musel_ros.settings import to_dict
from musel_ros.task import Task




class InProcessBackend:
    """A Backend (musel_ros.run.backend) whose world, model and selector live in this process.

    The selection drives musel_ros.selection.selector.Selector's two phases exactly as the selector node does: learner
    errors -> begin (LP update, candidates) -> prediction (sigma, mean) -> finish."""

    def __init__(self, task: Task, model: ModelConfig = ModelConfig(),
                 selector: SelectorConfig = SelectorConfig(), sink: Sink | None = None):
        """task: what executes inputs (a push world, or a task of your own; musel_ros.run.task_refs opens it); closed by
        close()."""
        self.world = task
        self.task_space = task.task_space
        self.world_hash = task.config_hash()
        self.model_config, self.selector_config = model, selector
        self.sink = sink or (lambda record: None)
        self.effect_spread = None
        self.reset(model.seed)

    def close(self):
        self.world.close()

    def configuration(self) -> dict:
        return {"model": to_dict(self.model_config), "selector": to_dict(self.selector_config)}

    def settings(self) -> dict:
        return {**to_dict(self.model_config), **to_dict(self.selector_config)}

    def attach(self, writer) -> None:
        self.sink = writer

    def wait_until_ready(self, timeout: float) -> None:
        """Everything is in this process: always ready."""

    def acquire(self, run_id: str, holder: str) -> None:
        """Nothing here is shared with another run: nothing to acquire."""

    def release(self) -> None:
        """Nothing to give back."""

    def set_effect_spread(self, spread) -> None:
        self.effect_spread = np.asarray(spread, dtype=float) if len(spread) else None  # empty: no test set

    def reset(self, seed: int) -> None:
        config = dataclasses.replace(self.model_config, seed=seed)
        self.model = families.build(self.task_space, config, resolve_scales(self.task_space, config, self.effect_spread),
                                    task_name=self.world.name)
        self.selector = Selector(self.task_space, self.selector_config)
        self.rounds = 0

    def execute(self, raw):
        return self.world.execute(raw)

    def add(self, raw, effects):
        self.model.add(raw, effects)

    def train(self) -> TrainingRecord:
        result = self._train_round()
        self.rounds += 1
        return TrainingRecord(self.rounds, self.model.n_samples, result.samples_trained, result.loss,
                              result.wall_time, result.incident, result.family, result.choice)

    def select(self, strategy, m_cand, k, seed, shown=0) -> SelectionRecord:
        pending = self.selector.begin(strategy, m_cand, k, seed, self.rounds, self.model.inputs,
                                      self._training_errors(), self.model.effects)
        if pending.lp_updated:
            self.sink(learning_progress_record(self.selector))
        prediction = self._predict(pending.candidates)
        features = covariance = None
        if needs_features(strategy):
            features = (self.model.features(pending.candidates), self.model.features(pending.train_raw))
        if needs_covariance(strategy):
            joint = self.model.joint_covariance(pending.joint_inputs())
            covariance = (joint.latent, joint.noise)
        selection, _ = self.selector.finish(pending, prediction.sigma, prediction.mean, features, covariance)
        return SelectionRecord(pending.candidates[selection.picks], selection.pick_sigma,
                               selection.pick_min_distance, selection.pick_learning_progress, selection.pick_utility,
                               pending.candidates[:shown], selection.candidate_utility[:shown],
                               np.asarray(prediction.mean)[selection.picks])

    def predict(self, raw):
        prediction = self._predict(raw)
        return prediction.mean, prediction.std, prediction.sigma

    def save_model(self, path) -> None:
        self.model.save(path)

    # The model's three computations; a member of a lockstep group (musel_ros.run.lockstep) does them with its group.
    def _train_round(self) -> RoundResult:
        return self.model.train_round()

    def _training_errors(self) -> np.ndarray:
        return self.model.training_errors()

    def _predict(self, raw) -> Prediction:
        return self.model.predict(raw)
