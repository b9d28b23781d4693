"""What every model family of the learner shares: the family names, the interface the rest of the project calls
(EffectLearner), its results (Prediction, RoundResult) and the growing training set.

The learner node, the in-process backend, lockstep groups and the selectors call a model only through this
interface, so a family is one class (musel_ros.model.families lists them): svdkl (the paper's model,
musel_ros.model.effect_model), exact_gp (musel_ros.model.exact_gp) and auto (musel_ros.model.auto, which runs
both and serves the one whose held-out error is lower).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Protocol

import numpy as np
import torch

from musel_ros.model.config import SVDKL
from musel_ros.task import TaskSpace
from musel_ros.task.space import as_rows

INITIAL_CAPACITY = 256                # training-set rows preallocated; doubled when full


@dataclass(frozen=True)
class Prediction:
    """Predictive mean and total std (latent + noise) per effect output, N x (effect outputs) each, and the
    paper's sigma(x) = sqrt of the summed variances of the outputs (push tasks: sqrt(var_dx + var_dy) [m]), N."""

    mean: np.ndarray
    std: np.ndarray
    sigma: np.ndarray


@dataclass(frozen=True)
class JointCovariance:
    """The joint posterior of f at M inputs, per effect output, in the effects' units (squared): latent, E x M x M,
    the covariance of f (no noise); noise, E, each output's observation-noise variance. What IVR and EPIG select
    with (musel_ros.selection.prediction_oriented)."""

    latent: np.ndarray
    noise: np.ndarray

    def in_units(self, scale: np.ndarray) -> JointCovariance:
        """This covariance, given in scaled units, in the effects' units (each output times its scale squared)."""
        scale = np.asarray(scale, dtype=float)
        return JointCovariance(self.latent * (scale ** 2)[:, None, None], self.noise * scale ** 2)


@dataclass(frozen=True)
class RoundResult:
    """One training round. loss: mean negative objective per sample (the ELBO, or the marginal likelihood; effects
    in their units); samples_trained: how many samples the round used; wall_time [s]: the round's share of its
    group's time (the whole time for a model alone); incident: the numerical trouble that was handled ('' if
    none); family: the model that serves predictions after the round (auto: its member, e.g. exact_gp/rbf);
    choice: '' or, when auto decided anew, the choice and its scores."""

    loss: float
    samples_trained: int
    wall_time: float
    incident: str
    family: str = SVDKL
    choice: str = ""


class EffectLearner(Protocol):
    """The calls every family answers (raw input rows and effect rows as the TaskSpace describes them)."""

    family: str
    task_space: TaskSpace

    @property
    def n_samples(self) -> int: ...
    @property
    def inputs(self) -> np.ndarray: ...
    @property
    def effects(self) -> np.ndarray: ...
    def add(self, raw, effects) -> None: ...
    def train_round(self) -> RoundResult: ...
    def predict(self, raw) -> Prediction: ...
    def features(self, raw) -> np.ndarray: ...
    def joint_covariance(self, raw) -> JointCovariance: ...
    def training_errors(self) -> np.ndarray: ...
    def save(self, path) -> None: ...


class TrainingSetViews:
    """The training set's views that every family with its own set (`self._data`, a TrainingData) answers alike."""

    _data: TrainingData

    @property
    def n_samples(self) -> int:
        return self._data.size

    @property
    def inputs(self) -> np.ndarray:
        """N raw training input rows, insertion order (a copy)."""
        return self._data.raw[:self.n_samples].copy()

    @property
    def effects(self) -> np.ndarray:
        """N training effect rows, insertion order (a copy)."""
        return self._data.effects[:self.n_samples].copy()

    @property
    def training_counts(self) -> np.ndarray:
        """N: the rounds each training sample has been trained in (SVDKL: its epochs; exact GP: the rounds it was
        conditioned on), insertion order (a copy)."""
        return self._data.counts[:self.n_samples].copy()


def prediction_in_units(mean: torch.Tensor, variance: torch.Tensor, noise: torch.Tensor, scale: np.ndarray,
                        sigma_source: str) -> Prediction:
    """A Prediction in the effects' units from N x E scaled predictive means, variances (noise included) and noise
    variances; sigma from the total std (sigma_source 'predictive') or from f's alone ('latent')."""
    variance = variance.clamp_min(0.0).numpy().astype(float) * scale ** 2
    if sigma_source == "latent":
        noise = noise.detach().numpy().astype(float) * scale ** 2
        sigma = np.sqrt(np.clip(variance - noise, 0.0, None).sum(axis=1))
    else:
        sigma = np.sqrt(variance.sum(axis=1))
    return Prediction(mean=mean.numpy().astype(float) * scale, std=np.sqrt(variance), sigma=sigma)


def experience_rows(space: TaskSpace, raw, effects) -> tuple[np.ndarray, np.ndarray]:
    """N raw input rows and N effect rows of the task (one row may be 1-d), checked for shape and finiteness only: a
    model does not restrict where it is trained or queried."""
    raw = as_rows(raw, space.input_dim, "inputs", space.columns)
    effects = as_rows(effects, space.effect_dim, "effects", "(" + ", ".join(space.effect_names) + ")")
    if len(raw) != len(effects):
        raise ValueError(f"got {len(raw)} input rows but {len(effects)} effect rows; they must pair up")
    return raw, effects


class TrainingData:
    """Growing training set: raw inputs, effects and counts (numpy, for callers) and the model's tensors (encoded
    inputs, effects divided by their scales, in the family's dtype), preallocated and doubled when full so that
    `add` costs O(new rows)."""

    def __init__(self, task_space: TaskSpace, effect_scale: np.ndarray, dtype: torch.dtype = torch.float64):
        self.task_space = task_space
        self.effect_scale = effect_scale  # per effect dimension
        self.dtype = dtype
        self.size = 0
        self.raw = np.empty((INITIAL_CAPACITY, task_space.input_dim))
        self.effects = np.empty((INITIAL_CAPACITY, task_space.effect_dim))
        self.counts = np.zeros(INITIAL_CAPACITY, dtype=np.int64)
        self.model_inputs = torch.empty(INITIAL_CAPACITY, task_space.encoded_dim, dtype=dtype)
        self.model_targets = torch.empty(INITIAL_CAPACITY, task_space.effect_dim, dtype=dtype)

    def add(self, raw, effects) -> None:
        self.append(*experience_rows(self.task_space, raw, effects))

    def encode(self, raw) -> torch.Tensor:
        """N raw input rows (checked) as model inputs."""
        raw = as_rows(raw, self.task_space.input_dim, "inputs", self.task_space.columns)
        return torch.from_numpy(self.task_space.encode(raw)).to(self.dtype)

    def append(self, raw: np.ndarray, effects: np.ndarray, counts: np.ndarray | None = None) -> None:
        new = len(raw)
        if self.size + new > len(self.raw):
            self._grow(max(2 * len(self.raw), self.size + new))
        rows = slice(self.size, self.size + new)
        self.raw[rows] = raw
        self.effects[rows] = effects
        self.counts[rows] = 0 if counts is None else counts
        self.model_inputs[rows] = torch.from_numpy(self.task_space.encode(raw)).to(self.dtype)
        self.model_targets[rows] = torch.from_numpy(effects / self.effect_scale).to(self.dtype)
        self.size += new

    def _grow(self, capacity: int) -> None:
        def grown(old, allocate):
            new = allocate((capacity, *old.shape[1:]), dtype=old.dtype)
            new[:self.size] = old[:self.size]
            return new
        self.raw = grown(self.raw, np.empty)
        self.effects = grown(self.effects, np.empty)
        self.counts = grown(self.counts, np.zeros)
        self.model_inputs = grown(self.model_inputs, torch.empty)
        self.model_targets = grown(self.model_targets, torch.empty)

    def state(self) -> dict:
        """The rows as a checkpoint holds them."""
        n = self.size
        return {"raw_inputs": torch.from_numpy(self.raw[:n].copy()),
                "effects": torch.from_numpy(self.effects[:n].copy()),
                "training_counts": torch.from_numpy(self.counts[:n].copy())}

    def load_state(self, state: dict) -> None:
        self.append(state["raw_inputs"].numpy(), state["effects"].numpy(), state["training_counts"].numpy())
