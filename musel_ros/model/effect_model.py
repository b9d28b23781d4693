"""EffectModel: the SVDKL model of push effects with its growing training set, prioritized training (Sec. 4.1),
numerically guarded steps, prediction with sigma (Sec. 3.3) and checkpoints. See the musel_ros.model docstring."""
from __future__ import annotations

import math
import os
import threading

import numpy as np
import torch

from musel_ros.model import checkpoints
from musel_ros.model.config import SVDKL, ModelConfig
from musel_ros.model.family import (JointCovariance, Prediction, RoundResult,  # noqa: F401 (API)
                                    TrainingData, TrainingSetViews, prediction_in_units)
from musel_ros.model.gp import DTYPE, EffectGP, build_feature_extractor, build_likelihood, set_task_noises
from musel_ros.model.group import ModelGroup
from musel_ros.model.scales import EffectScales
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.task import TaskSpace
from musel_ros.task.space import as_rows

_GLOBAL_TORCH_RNG = threading.Lock()  # held while a model seeds and draws from torch's one global RNG


class EffectModel(TrainingSetViews):
    """SVDKL model of a task's effects (paper Sec. 3.2, 4.1) with prioritized training and numerically guarded steps.

    Callers pass raw input rows and effect rows as the TaskSpace describes them; the model encodes the inputs with
    it (sizes: the task's input, encoded and effect dimensions).

    Determinism: the MLP's initial weights come from a private torch RNG scope (torch.random.fork_rng +
    manual_seed(config.seed), so the global torch RNG is left alone; a lock keeps two threads, e.g. the runs of a
    lockstep group, from seeding that one global RNG at once); a numpy Generator(config.seed) draws the inputs
    whose features initialise the inducing points, the tie-breaking among equally trained samples and the minibatch
    order. Training itself draws no random numbers, so the same seed, data and calls give identical predictions, and
    a checkpoint (which holds the Generator's state and Adam's moments) continues exactly as the original would.
    """

    family = SVDKL

    def __init__(self, task_space: TaskSpace, config: ModelConfig = ModelConfig(), scales: EffectScales | None = None):
        """scales: each effect's scale (musel_ros.model.scales); None: resolved from the task and config alone."""
        self.task_space = task_space
        self.config = config
        self.scales = scales if scales is not None else resolve_scales(task_space, config)
        if len(self.scales.scale) != task_space.effect_dim:
            raise ValueError(f"got {len(self.scales.scale)} effect scales for {task_space.effect_dim} effects "
                             f"({', '.join(task_space.effect_names)})")
        self._rng = np.random.default_rng(config.seed)
        with _GLOBAL_TORCH_RNG, torch.random.fork_rng(devices=[]):
            torch.manual_seed(config.seed)
            self._features = build_feature_extractor(task_space.encoded_dim, config.hidden_sizes).to(DTYPE)
        # Inducing points start as the features of inputs spread over the whole input space, so that they cover the
        # region candidates come from before there are M samples (the paper starts from one sample).
        with torch.no_grad():
            spread = torch.from_numpy(task_space.encode(task_space.sample(config.n_inducing, self._rng))).to(DTYPE)
            initial_inducing = self._features(spread).expand(task_space.effect_dim, -1, -1).contiguous()
        self._gp = EffectGP(initial_inducing).to(DTYPE)
        self._likelihood = build_likelihood(task_space.effect_dim).to(DTYPE)
        set_task_noises(self._likelihood, self.scales.scaled_noise_variance())
        self._data = TrainingData(task_space, self.scales.scale, DTYPE)
        self._mean_initialised = False
        self.group: ModelGroup | None = None
        self._row = 0
        ModelGroup([self])  # alone: the group of one (joins it)
        every_parameter = {id(p) for m in self.modules() for p in m.parameters()}
        assert every_parameter == {id(p) for p in self.group.objective.parameter_lists[self._row]}, \
            "objective misses parameters"

    # ------------------------------------------------------------------------------------------------- data
    def add(self, raw, effects) -> None:
        """Append experiences: N raw input rows and N effect rows of the task; one row may be 1-d.

        Only shape and finiteness are checked: the model does not restrict where it is trained or queried.
        """
        self._data.add(raw, effects)

    # ------------------------------------------------------------------------------------------------- training
    def train_round(self) -> RoundResult:
        """One round of prioritized training (Sec. 4.1): one epoch, in minibatches, over the m_train samples trained
        in the fewest epochs so far (ties in random order); their counts then rise by one.

        The ELBO's KL term is weighted by the whole training set's size N. A failed Cholesky is retried with more
        jitter and the step skipped if it still fails; a non-finite loss or gradient skips the step; parameters that
        end non-finite are restored to those before the round. None of it raises: `incident` says what happened.
        A model in a group of several trains with the group's `train_round`.
        """
        if len(self.group) != 1:
            raise RuntimeError("this model is in a group of several: train with its ModelGroup.train_round()")
        return self.group.train_round()[0]

    # The group's side of a round and of a prediction: modules, state and the per-model steps.
    def modules(self) -> tuple:
        """(feature extractor, GP, likelihood): the modules whose parameters a group holds."""
        return self._features, self._gp, self._likelihood

    def join(self, group: ModelGroup, row: int) -> None:
        """Called by ModelGroup: from now on this model's parameters are row `row` of `group`."""
        self.group, self._row = group, row

    def optimizer_state(self) -> dict:
        return self.group.optimizer.state_dict(self._row)

    @property
    def n_outputs(self) -> int:
        return self.task_space.effect_dim

    def plan_round(self) -> tuple[np.ndarray, torch.Tensor, torch.Tensor]:
        """This model's part of a round before its steps: (chosen sample indices, their model inputs C x (encoded dims) and
        targets T x C in minibatch order)."""
        n = self.n_samples
        if n == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before train_round()")
        if not self._mean_initialised:
            self._initialise_mean()
        chosen = self._least_trained(min(self.config.m_train, n))
        # The epoch's samples in minibatch order, gathered once; the minibatches are then slices (near-equal sizes).
        order = torch.from_numpy(self._rng.permutation(chosen))
        return chosen, self._data.model_inputs[order], self._data.model_targets[order].mT

    def finish_round(self, chosen: np.ndarray) -> None:
        self._data.counts[chosen] += 1

    def _least_trained(self, count: int) -> np.ndarray:
        """Indices of the `count` samples with the fewest training epochs, ties broken by the model's Generator."""
        n = self.n_samples
        return np.lexsort((self._rng.random(n), self._data.counts[:n]))[:count]

    def _initialise_mean(self) -> None:
        """Start each output's constant prior mean at the mean scaled effect of the data present at the first round,
        so that the first steps fit variation instead of an offset."""
        with torch.no_grad():
            self._gp.mean_module.raw_constant.copy_(self._data.model_targets[:self.n_samples].mean(0))
        self._mean_initialised = True

    # ------------------------------------------------------------------------------------------------- prediction
    def predict(self, raw) -> Prediction:
        """Predictive mean and total std (latent variance + likelihood noise) of the effect at N raw input rows;
        sigma as ModelConfig.sigma_source says (predictive: from the total std; latent: from f's std alone)."""
        mean, variance = self._predict_scaled(self.encoded(raw))
        return self.prediction(mean, variance)

    def features(self, raw) -> np.ndarray:
        """The deep kernel's feature map at N raw input rows: the MLP's output, the space the GPs' RBF kernels
        measure distances in (N x feature dim, float64 of the float32 activations). The batch selectors LCMD and
        BAIT work in it (musel_ros.selection.kernel_batch)."""
        with torch.inference_mode():
            return self._features(self.encoded(raw)).numpy().astype(float)

    def joint_covariance(self, raw) -> JointCovariance:
        """The variational posterior's covariance of f at N raw input rows (per effect, its whitened SVGP:
        k(x, x') - a(x)^T a(x') + a(x)^T S a(x'), a = L^-1 k(Z, x); FusedObjective.joint_covariance) and the noise
        variances, in effect units."""
        if self.n_samples == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before predicting")
        latent, noise = self.group.joint_covariance_scaled(self._row, self.encoded(raw))
        return JointCovariance(latent.numpy().astype(float), noise.numpy().astype(float)).in_units(self.scales.scale)

    def training_errors(self) -> np.ndarray:
        """e(x') = ||y_hat(x') - y(x')|| [m] for every training sample, insertion order (the LP errors, Sec. 3.3)."""
        if self.n_samples == 0:
            return np.zeros(0)
        return self.errors(self._predict_scaled(self.training_inputs())[0])

    def encoded(self, raw) -> torch.Tensor:
        """N raw input rows (checked) as model inputs."""
        raw = as_rows(raw, self.task_space.input_dim, "inputs", self.task_space.columns)
        return torch.from_numpy(self.task_space.encode(raw)).to(DTYPE)

    def training_inputs(self) -> torch.Tensor:
        return self._data.model_inputs[:self.n_samples]

    def prediction(self, mean: torch.Tensor, variance: torch.Tensor) -> Prediction:
        """A Prediction in the effects' units from the N x (effect dims) scaled predictive mean and variance."""
        return prediction_in_units(mean, variance, self._likelihood.task_noises, self.scales.scale,
                                   self.config.sigma_source)

    def errors(self, mean: torch.Tensor) -> np.ndarray:
        """||y_hat - y|| (effect units) per training sample from the scaled predictive mean at the training inputs."""
        return np.linalg.norm(mean.numpy().astype(float) * self.scales.scale - self.effects, axis=1)

    def log_scale(self) -> float:
        """sum of log(scale) over the effects: what turns a loss per output in scaled units into effect units."""
        return sum(math.log(s) for s in self.scales.scale)

    def _predict_scaled(self, model_inputs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """N x (effect dims) predictive mean and variance of the scaled effect (noise included), retrying a failed Cholesky."""
        if self.n_samples == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before predicting")
        return self.group.predict_scaled([self._row], [model_inputs])[0]

    # ------------------------------------------------------------------------------------------------- checkpoints
    def state(self) -> dict:
        """Parameters, Adam state, training set, counts and the Generator state: what a checkpoint holds of it."""
        return {"features": self._features.state_dict(), "gp": self._gp.state_dict(),
                "likelihood": self._likelihood.state_dict(), "optimizer": self.optimizer_state(),
                **self._data.state(), "rng_state": self._rng.bit_generator.state,
                "mean_initialised": self._mean_initialised}

    def load_state(self, state: dict) -> None:
        self._features.load_state_dict(state["features"])  # copies into the views of the flat parameter
        self._gp.load_state_dict(state["gp"])
        self._likelihood.load_state_dict(state["likelihood"])
        self.group.optimizer.load_state_dict(state["optimizer"], self._row)
        self._data.load_state(state)
        self._rng.bit_generator.state = state["rng_state"]
        self._mean_initialised = state["mean_initialised"]

    def describe(self) -> str:
        return f"SVDKL, M = {self.config.n_inducing}, features {self.config.hidden_sizes[-1]}"

    def save(self, path: str | os.PathLike) -> None:
        """The model's checkpoint (musel_ros.model.checkpoints)."""
        checkpoints.write(path, self)
