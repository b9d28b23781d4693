"""ExactGP: the textbook Gaussian process of a task's effects, one exact GP per effect on the encoded inputs.

What a robotics researcher fits first on a few hundred experiences (Rasmussen & Williams 2006, Ch. 2 and 5): a
constant mean (each effect's mean over the data), an ARD Matern 5/2 kernel (RBF as a setting) with one lengthscale
per encoded input dimension, and Gaussian noise learned above a floor far below the effects' spread
(ModelConfig.exact_noise_floor, scaled units), so that a deterministic task is interpolated rather than smoothed.
The hyperparameters maximise the log marginal likelihood (L-BFGS with a strong-Wolfe line search, torch.optim),
warm-started from the last fit and refitted on a schedule: whenever the training set has grown by the share
`refit_growth` since the last fit. In between, a round only conditions the posterior on the new experiences with
the hyperparameters fixed: the Cholesky factor of K + noise I grows by a block (O(n^2) per new row, not O(n^3)).

Everything is float64, and the kernels and logs avoid MKL's vector math (musel_ros.model.stationary), as the
SVDKL's do, so that the same seed can give the same bits on other CPUs (not yet checked there: docs/MODEL.md). The model has the EffectModel's
interface (musel_ros.model.family.EffectLearner); its checkpoints continue exactly.
"""
from __future__ import annotations

import math
import time
from dataclasses import asdict, dataclass

import numpy as np
import torch

from musel_ros.model import checkpoints
from musel_ros.model.config import EXACT_GP, JITTER_GROWTH, ModelConfig
from musel_ros.model.family import (JointCovariance, Prediction, RoundResult, TrainingData, TrainingSetViews,
                                    prediction_in_units)
from musel_ros.model.scales import EffectScales
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.model.stationary import (covariance, fourier_basis, fourier_features, log_diagonal_sum, positive,
                                        profile, squared_distance)
from musel_ros.task import TaskSpace

DTYPE = torch.float64
FIRST_JITTER = 1e-10      # added to the noisy diagonal when its Cholesky fails, times the outputscale; x JITTER_GROWTH
                          # each retry
# Bounds of the log-hyperparameters (scaled units, encoded inputs in the unit box), as scikit-learn bounds its own:
# an optimiser's line search that tries a step to a degenerate kernel stays where K + noise I can be factored.
LOG_BOUNDS = {"lengthscale": (math.log(1e-3), math.log(1e4)), "outputscale": (math.log(1e-6), math.log(1e8)),
              "noise": (math.log(1e-12), math.log(10.0))}
INITIAL_LENGTHSCALE = 1.0  # in the encoded unit box (scikit-learn's default initial length scale)
INITIAL_OUTPUTSCALE = 1.0  # scaled effects have about unit spread
LOG_2PI = math.log(2.0 * math.pi)
FIT_TOLERANCE_GRAD = 1e-5    # L-BFGS stops at this largest gradient component (the objective is per sample) ...
FIT_TOLERANCE_CHANGE = 1e-7  # ... or when the objective or the step changes less than this
FOURIER_SEED_OFFSET = 7919  # the features' random basis comes from a Generator of seed + this, apart from the rest


@dataclass(frozen=True)
class Posterior:
    """The GP conditioned on rows start..stop of the training set: their encoded inputs x (n x D), the Cholesky
    factor of K + diagonal I (E x n x n), the diagonal added (noise and any jitter, E), the weights
    (K + diagonal I)^-1 (y - mean) (E x n), the means taken off (E), and the objective per sample (scaled units)."""

    start: int
    stop: int
    x: torch.Tensor
    factor: torch.Tensor
    diagonal: torch.Tensor
    weights: torch.Tensor
    mean: torch.Tensor
    loss: float


class ExactGPModel(TrainingSetViews):
    """One exact GP per effect output of a task (module docstring); the same calls as EffectModel."""

    family = EXACT_GP

    def __init__(self, task_space: TaskSpace, config: ModelConfig = ModelConfig(model=EXACT_GP),
                 scales: EffectScales | None = None):
        self.task_space = task_space
        self.config = config
        self.scales = scales if scales is not None else resolve_scales(task_space, config)
        self._data = TrainingData(task_space, self.scales.scale)
        outputs, dim = task_space.effect_dim, task_space.encoded_dim
        noise = np.maximum(self.scales.scaled_noise_variance() - config.exact_noise_floor, config.exact_noise_floor)
        self.initial = torch.cat([torch.full((outputs * dim,), math.log(INITIAL_LENGTHSCALE), dtype=DTYPE),
                                  torch.full((outputs,), math.log(INITIAL_OUTPUTSCALE), dtype=DTYPE),
                                  torch.from_numpy(np.log(noise))])
        self.raw = self.initial.clone()
        sizes = {"lengthscale": outputs * dim, "outputscale": outputs, "noise": outputs}
        self._bounds = tuple(torch.cat([torch.full((n,), LOG_BOUNDS[k][side], dtype=DTYPE) for k, n in sizes.items()])
                             for side in (0, 1))  # (low, high) of every log-hyperparameter
        self.basis = fourier_basis(config.kernel, config.fourier_features, dim, outputs,
                                   np.random.default_rng(config.seed + FOURIER_SEED_OFFSET))
        self.fitted_at = 0          # training-set size at the last hyperparameter fit (0: never fitted)
        self._posterior: Posterior | None = None

    # ------------------------------------------------------------------------------------------------- data
    def add(self, raw, effects) -> None:
        self._data.add(raw, effects)

    # ------------------------------------------------------------------------------------------------- hyperparameters
    def hyperparameters(self, raw: torch.Tensor | None = None) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """(E x D lengthscales, E outputscales, E noise variances) in scaled units, from the log parameters
        (clamped into LOG_BOUNDS)."""
        raw = (self.raw if raw is None else raw).detach()
        outputs, dim = self.task_space.effect_dim, self.task_space.encoded_dim
        values = positive(raw.clamp(*self._bounds))
        lengthscale = values[:outputs * dim].reshape(outputs, dim)
        return lengthscale, values[outputs * dim:outputs * (dim + 1)], \
            values[outputs * (dim + 1):] + self.config.exact_noise_floor

    def set_hyperparameters(self, lengthscale, outputscale, noise) -> None:
        """Fix the hyperparameters (E x D lengthscales, E outputscales, E noise variances, scaled units) as if a
        fit at the present size had found them: the schedule refits once the set has grown by refit_growth."""
        outputs = self.task_space.effect_dim
        lengthscale = np.broadcast_to(np.asarray(lengthscale, dtype=float), (outputs, self.task_space.encoded_dim))
        noise = np.broadcast_to(np.asarray(noise, dtype=float), (outputs,)) - self.config.exact_noise_floor
        if not (np.all(lengthscale > 0) and np.all(np.asarray(outputscale) > 0) and np.all(noise > 0)):
            raise ValueError(f"lengthscales and outputscales must be > 0 and noise above the floor "
                             f"{self.config.exact_noise_floor:g}")
        self.raw = torch.from_numpy(np.log(np.concatenate([lengthscale.reshape(-1), np.broadcast_to(
            np.asarray(outputscale, dtype=float), (outputs,)), noise])))
        self.fitted_at, self._posterior = max(self.n_samples, 1), None

    def _conditioning(self) -> slice:
        """The samples the GP conditions on: all, or the latest exact_max_samples (a bound on memory and time)."""
        n = self.n_samples
        return slice(max(0, n - self.config.exact_max_samples), n)

    def _targets(self, rows: slice) -> tuple[torch.Tensor, torch.Tensor]:
        """E x n centred scaled targets of the rows and the E means taken off."""
        y = self._data.model_targets[rows].mT.to(DTYPE)
        mean = y.mean(-1)
        return y - mean[:, None], mean

    def _factor(self, x: torch.Tensor, raw: torch.Tensor, kernel_values: torch.Tensor | None = None
                ) -> tuple[torch.Tensor, torch.Tensor, str]:
        """(Cholesky factor E x n x n of K + noise I, the diagonal actually added E, incident): jitter (relative
        to the outputscale) added and grown where a factorisation fails. kernel_values: s k of x, if computed."""
        lengthscale, outputscale, noise = self.hyperparameters(raw)
        gram = covariance(self.config.kernel, x, None, lengthscale, outputscale) if kernel_values is None \
            else kernel_values
        eye = torch.eye(len(x), dtype=DTYPE)
        jitter, incident = torch.zeros_like(noise), ""
        for attempt in range(self.config.jitter_retries + 2):
            diagonal = noise + jitter
            factor, info = torch.linalg.cholesky_ex(gram + diagonal[:, None, None] * eye)
            if not bool(info.any()):
                return factor, diagonal, incident
            jitter = FIRST_JITTER * JITTER_GROWTH ** attempt * outputscale
            incident = f"K + noise I not positive definite; jitter {float(jitter.max()):.1e} added"
        raise torch.linalg.LinAlgError(f"K + noise I is not positive definite even with jitter "
                                       f"{float(jitter.max()):.1e}")

    def _objective(self, raw: torch.Tensor, x: torch.Tensor, y: torch.Tensor
                   ) -> tuple[float, torch.Tensor, torch.Tensor]:
        """The negative log marginal likelihood per sample summed over the outputs (scaled units) and its gradient
        with respect to the log-hyperparameters, by hand (Rasmussen & Williams eq. 5.9): with W = K^-1 - a a^T,
        a = K^-1 y, d(nll)/d(theta) = tr(W dK/d(theta)) / 2, where for log s it is s k, for the log noise
        excess its value times I, and for log l_d it is s k'(r^2) * -2 (z_d - z_d')^2, z = x / l."""
        lengthscale, outputscale, noise = self.hyperparameters(raw)
        r2 = squared_distance(x, None, lengthscale)
        values, slopes = profile(self.config.kernel, r2)
        gram = outputscale[:, None, None] * values
        factor, _, _ = self._factor(x, raw, gram)
        weights = torch.cholesky_solve(y.unsqueeze(-1), factor)                        # E x n x 1
        n = y.shape[-1]
        each = (0.5 * (y * weights.squeeze(-1)).sum(-1) + log_diagonal_sum(factor)) / n + 0.5 * LOG_2PI
        w = torch.cholesky_inverse(factor) - weights @ weights.mT                      # E x n x n
        low, high = self._bounds
        grad_outputscale = 0.5 * (w * gram).sum((-2, -1))
        grad_noise = 0.5 * torch.diagonal(w, dim1=-2, dim2=-1).sum(-1) * (noise - self.config.exact_noise_floor)
        m = w * (outputscale[:, None, None] * slopes)                                 # symmetric, E x n x n
        z = x.unsqueeze(0) / lengthscale.unsqueeze(1)                                  # E x n x D
        grad_lengthscale = -2.0 * ((z * z) * m.sum(-1, keepdim=True)).sum(1) + 2.0 * (z * (m @ z)).sum(1)
        grad = torch.cat([grad_lengthscale.reshape(-1), grad_outputscale, grad_noise]) / n
        clamped = raw.detach().clamp(low, high)
        grad = torch.where((clamped != raw.detach()) & ((raw.detach() < low) == (grad > 0)), 0.0, grad)
        return float(each.sum()), grad, each

    def _fit(self) -> str:
        """Fit the hyperparameters to the conditioning set by L-BFGS from two starts, the last fit's (warm) and
        the initial values (cold), and keep each output's better one (the outputs' objectives are separate): a warm
        start alone stays in the optimum of a few samples (a lengthscale shorter than the data's), which a cold
        start leaves. '' or what went wrong (the last good hyperparameters are then kept)."""
        x, y = self._fit_set()
        fits = [self._minimise(start, x, y) for start in (self.raw, self.initial)]
        fits = [fit for fit in fits if fit is not None]
        if not fits:
            return "hyperparameter fit failed (K + noise I not positive definite); kept the last hyperparameters"
        outputs, dim = self.task_space.effect_dim, self.task_space.encoded_dim
        best = fits[0][0].clone()
        for raw, each in fits[1:]:
            better = (each < fits[0][1]).tolist()
            for e in (e for e, b in enumerate(better) if b):
                for index in (slice(e * dim, (e + 1) * dim), outputs * dim + e, outputs * (dim + 1) + e):
                    best[index] = raw[index]
        self.raw = best
        return ""

    def _fit_set(self) -> tuple[torch.Tensor, torch.Tensor]:
        """The inputs and centred targets a fit sees: the conditioning set, or fit_max_samples of it evenly spread
        over its order (every experience period alike), which bounds a fit's O(n^3) cost while the posterior
        still conditions on every sample."""
        rows = self._conditioning()
        index = np.arange(rows.start, rows.stop)
        if len(index) > self.config.fit_max_samples:
            index = index[np.linspace(0, len(index) - 1, self.config.fit_max_samples).round().astype(int)]
        y = self._data.model_targets[index].mT.to(DTYPE)
        return self._data.model_inputs[index].to(DTYPE), y - y.mean(-1, keepdim=True)

    def _minimise(self, start: torch.Tensor, x: torch.Tensor, y: torch.Tensor
                  ) -> tuple[torch.Tensor, torch.Tensor] | None:
        """(log-hyperparameters, E objectives) of L-BFGS from `start`, or None where it ends where K + noise I
        cannot be factored or non-finite."""
        raw = start.clone().requires_grad_(True)
        optimizer = torch.optim.LBFGS([raw], lr=1.0, max_iter=self.config.refit_iterations,
                                      tolerance_grad=FIT_TOLERANCE_GRAD, tolerance_change=FIT_TOLERANCE_CHANGE,
                                      line_search_fn="strong_wolfe")

        def closure():
            try:
                loss, grad, _ = self._objective(raw, x, y)
            except torch.linalg.LinAlgError:
                loss, grad = math.inf, torch.zeros_like(raw)
            raw.grad = grad
            return torch.tensor(loss, dtype=DTYPE)

        optimizer.step(closure)
        fitted = raw.detach().clamp(*self._bounds)
        try:
            _, _, each = self._objective(fitted, x, y)
        except torch.linalg.LinAlgError:
            return None
        return (fitted, each) if bool(torch.isfinite(each).all()) else None

    # ------------------------------------------------------------------------------------------------- training
    def train_round(self) -> RoundResult:
        """Refit the hyperparameters when the schedule says so (the set grew by refit_growth since the last fit),
        then condition the posterior on every sample of the conditioning set. Never raises for numerical trouble:
        `incident` says what happened."""
        started = time.perf_counter()
        n = self.n_samples
        if n == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before train_round()")
        incidents = []
        if self.fitted_at == 0 or n >= self.fitted_at * (1.0 + self.config.refit_growth):
            incidents.append(self._fit())
            self.fitted_at, self._posterior = n, None
        incidents.append(self._condition())
        rows = self._conditioning()
        self._data.counts[rows] += 1
        incident = "; ".join(i for i in incidents if i)
        return RoundResult(loss=self._posterior.loss + self.log_scale(), samples_trained=rows.stop - rows.start,
                           wall_time=time.perf_counter() - started, incident=incident, family=self.family)

    def _condition(self) -> str:
        """Bring the posterior up to the conditioning set: a block update of the factor for rows added since (the
        hyperparameters unchanged), a full factorisation after a fit or when the window moved."""
        rows = self._conditioning()
        x = self._data.model_inputs[rows].to(DTYPE)
        y, mean = self._targets(rows)
        posterior, incident = self._posterior, ""
        with torch.no_grad():
            if posterior is not None and posterior.start == rows.start and posterior.stop <= rows.stop:
                factor = self._extended(posterior, x)
                diagonal = posterior.diagonal
            else:
                factor, diagonal, incident = self._factor(x, self.raw)
            if factor is None:  # the new block was not positive definite: factor it all, with jitter
                factor, diagonal, incident = self._factor(x, self.raw)
            weights = torch.cholesky_solve(y.unsqueeze(-1), factor).squeeze(-1)
            loss = float((0.5 * (y * weights).sum() + log_diagonal_sum(factor).sum()) / y.shape[-1]
                         + 0.5 * LOG_2PI * y.shape[0])
        self._posterior = Posterior(rows.start, rows.stop, x, factor, diagonal, weights, mean, loss)
        return incident

    def _extended(self, posterior: Posterior, x: torch.Tensor) -> torch.Tensor | None:
        """The factor of the conditioning set from the old one and the new rows:
        [[L, 0], [B, C]] with L B^T = K_old,new and C C^T = K_new,new + noise I - B B^T (None if that fails)."""
        old = posterior.stop - posterior.start
        factor = posterior.factor
        if old == len(x):
            return factor
        lengthscale, outputscale, _ = self.hyperparameters()
        cross = covariance(self.config.kernel, x[:old], x[old:], lengthscale, outputscale)       # E x n x m
        block = torch.linalg.solve_triangular(factor, cross, upper=False).mT                      # E x m x n
        new = covariance(self.config.kernel, x[old:], None, lengthscale, outputscale)
        new = new + posterior.diagonal[:, None, None] * torch.eye(len(x) - old, dtype=DTYPE) - block @ block.mT
        corner, info = torch.linalg.cholesky_ex(new)
        if bool(info.any()):
            return None
        top = torch.cat([factor, torch.zeros(*factor.shape[:-1], len(x) - old, dtype=DTYPE)], dim=-1)
        return torch.cat([top, torch.cat([block, corner], dim=-1)], dim=-2)

    # ------------------------------------------------------------------------------------------------- prediction
    def _predict_scaled(self, x: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor, torch.Tensor]:
        """N x E posterior mean, predictive variance (noise included) and noise variance, scaled units."""
        posterior = self._current()
        lengthscale, outputscale, noise = self.hyperparameters()
        with torch.no_grad():
            cross = covariance(self.config.kernel, posterior.x, x, lengthscale, outputscale)   # E x n x N
            mean = posterior.mean[:, None] + (cross * posterior.weights[:, :, None]).sum(1)
            solved = torch.linalg.solve_triangular(posterior.factor, cross, upper=False)
            latent = (outputscale[:, None] - (solved * solved).sum(1)).clamp_min(0.0)
        return mean.mT, (latent + noise[:, None]).mT, noise.expand(len(x), -1)

    def _current(self) -> Posterior:
        if self.n_samples == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before predicting")
        rows = self._conditioning()
        if self._posterior is None or (self._posterior.start, self._posterior.stop) != (rows.start, rows.stop):
            self._condition()  # predictions always condition on every sample added so far
        return self._posterior

    def predict(self, raw) -> Prediction:
        mean, variance, noise = self._predict_scaled(self.encoded(raw))
        return prediction_in_units(mean, variance, noise, self.scales.scale, self.config.sigma_source)

    def joint_covariance(self, raw) -> JointCovariance:
        """The posterior covariance of f at N raw input rows, K** - K*X (K + noise I)^-1 KX* per effect, and the
        noise variances (effect units)."""
        x = self.encoded(raw)
        posterior = self._current()
        lengthscale, outputscale, noise = self.hyperparameters()
        with torch.no_grad():
            solved = torch.linalg.solve_triangular(
                posterior.factor, covariance(self.config.kernel, posterior.x, x, lengthscale, outputscale), upper=False)
            latent = covariance(self.config.kernel, x, None, lengthscale, outputscale) - solved.mT @ solved
        return JointCovariance(latent.numpy(), noise.numpy()).in_units(self.scales.scale)

    def training_errors(self) -> np.ndarray:
        """e(x') = ||y_hat(x') - y(x')|| for every training sample. On the conditioning set the posterior mean is
        y - (noise + jitter) * weights exactly (K w = y - noise w), with no kernel evaluated."""
        if self.n_samples == 0:
            return np.zeros(0)
        posterior, rows = self._current(), self._conditioning()
        residual = (posterior.diagonal[:, None] * posterior.weights).mT.numpy()
        errors = np.empty(self.n_samples)
        errors[rows] = np.linalg.norm(residual * self.scales.scale, axis=1)
        if rows.start:
            errors[:rows.start] = np.linalg.norm(self.predict(self._data.raw[:rows.start]).mean
                                                 - self._data.effects[:rows.start], axis=1)
        return errors

    def features(self, raw) -> np.ndarray:
        """Random Fourier features of the fitted kernels (musel_ros.model.stationary), N x (E F): what LCMD and BAIT
        take as this family's kernel features."""
        lengthscale, outputscale, _ = self.hyperparameters()
        return fourier_features(self.encoded(raw).numpy(), self.basis, lengthscale.numpy(), outputscale.numpy())

    def encoded(self, raw) -> torch.Tensor:
        return self._data.encode(raw).to(DTYPE)

    def log_scale(self) -> float:
        return float(np.log(self.scales.scale).sum())

    def describe(self) -> str:
        """The fitted hyperparameters, for log lines."""
        lengthscale, outputscale, noise = (t.numpy() for t in self.hyperparameters())
        return "; ".join(f"{d.name}: lengthscales {np.array2string(lengthscale[e], precision=3)}, outputscale "
                         f"{outputscale[e]:.3g}, noise {noise[e]:.2e}" for e, d in enumerate(self.task_space.effects))

    # ------------------------------------------------------------------------------------------------- checkpoints
    def state(self) -> dict:
        """The hyperparameters, the data and the posterior as it stands: the factor grows block by block as
        experiences come (_extended), which a fresh factorisation matches only to the last bits, and a loaded model
        predicts what this one predicts, bit for bit."""
        posterior = {} if self._posterior is None else {"posterior": asdict(self._posterior)}
        return {"raw": self.raw.clone(), "fitted_at": self.fitted_at, **self._data.state(), **posterior}

    def load_state(self, state: dict) -> None:
        self.raw = state["raw"].to(DTYPE)
        self.fitted_at = int(state["fitted_at"])
        self._data.load_state(state)
        self._posterior = Posterior(**state["posterior"]) if "posterior" in state else None

    def save(self, path) -> None:
        checkpoints.write(path, self)
