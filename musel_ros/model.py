"""The SVDKL effect model: an MLP feature extractor under one sparse variational GP per effect output.

Paper Sec. 3.2 (SVDKL backbone) and Sec. 4.1 (its settings): x = (sin a, cos a, pos_x, pos_y) goes through an MLP
4-32-64-32 (ReLU after all but the last layer) to a feature z; one SVGP per effect output (dx, dy) with M=20 learned
inducing points in feature space and an RBF kernel; a Gaussian likelihood with one noise per output; the minibatch
ELBO maximised with Adam (lr 5e-3). Sec. 3.3 takes the total predictive std as the uncertainty sigma(x), so `predict`
returns the std of y (latent variance plus likelihood noise), aggregated over the outputs as sqrt(sum of variances).
Sec. 4.1's prioritized training: every round trains one epoch over the m_train least-trained samples.

Why the ELBO and its gradient are written out here: at the paper's sizes one optimizer step is a few hundred tiny
tensor operations, and gpytorch's generic machinery (lazy kernel tensors, linear operators, distributions, autograd
over all of it) costs ~13 ms a step on one CPU thread, where a whole round over 2000 samples has 50 ms. The parameters
still live in gpytorch modules (ApproximateGP with an IndependentMultitaskVariationalStrategy over a whitened
VariationalStrategy, ScaleKernel(RBFKernel), ConstantMean, MultitaskGaussianLikelihood), and `FusedObjective`
computes the same whitened-SVGP ELBO from them, with the gradient derived by hand (no autograd graph, ~160 tensor
operations a step), and all parameters are views into one flat tensor so that Adam (`FlatAdam`) is one update of one
tensor. gpytorch's own computation stays available as `ModelConfig(elbo="gpytorch")`: the tests check that both give
the same loss, gradients and predictions, and scripts/bench_learner.py compares their speed and test RMSE (on a
2-core machine, one thread: a round over 2000 samples ~42 ms fused against ~380 ms through gpytorch, same RMSE).

Effects are divided by `ModelConfig.effect_scale` inside the model, so that the GP's unit-scale priors and initial
hyperparameters fit; every number that leaves the model is in metres.
"""
from __future__ import annotations

import dataclasses
import functools
import math
import os
import time
from dataclasses import dataclass
from typing import NamedTuple

import gpytorch
import numpy as np
import torch
from linear_operator.utils.errors import NotPSDError

from musel_ros.settings import setting
from musel_ros.task import EFFECT_DIM, ENCODED_DIM, INPUT_DIM, TaskSpace, as_rows

DTYPE = torch.float32                 # parameters and activations (gpytorch's default)
CHOLESKY_DTYPE = torch.float64        # K_zz is factorised and inverted in double precision (gpytorch factorises
                                      # in double too)
NOISE_FLOOR = 1e-4                    # lower bound of the likelihood noise variance (gpytorch's default), scaled units
JITTER_GROWTH = 10.0                  # each retry after a failed Cholesky multiplies the diagonal jitter by this
LOG_2PI = math.log(2.0 * math.pi)
INITIAL_CAPACITY = 256                # training-set rows preallocated; doubled when full
CHECKPOINT_FORMAT = 1
ELBO_IMPLEMENTATIONS = ("fused", "gpytorch")


@dataclass(frozen=True)
class ModelConfig:
    """Sizes and optimiser settings of the SVDKL model; defaults are the paper's (Sec. 4.1) where it gives them.

    batch_size=64 is our choice (the paper gives none). Each Adam step costs about the same at 64 or 256 samples (the
    cost is per tensor operation), so fewer, larger batches would be faster per round, but at the fixed lr a round
    then makes less progress: with batch 128 the test RMSE after 30 rounds over 2000 samples was about twice that
    with 64. With the fused objective a round over m_train=2000 samples (32 steps of 64) fits its 50 ms budget.
    """

    hidden_sizes: tuple[int, ...] = setting((32, 64, 32), "MLP widths after the 4-d input (the last: feature dim)")
    n_inducing: int = setting(20, "M: inducing points per output GP, learned in feature space")
    learning_rate: float = setting(5e-3, "Adam learning rate")
    m_train: int = setting(2000, "samples per training round: the least-trained ones")
    batch_size: int = setting(64, "minibatch size within a round's epoch")
    effect_scale: float = setting(0.1, "typical effect size [m]; targets are divided by it inside the model")
    initial_noise_std: float = setting(0.01, "likelihood noise std per output at initialisation [m]")
    cholesky_jitter: float = setting(1e-4, "added to diag K_zz before its Cholesky (gpytorch's float32 default)")
    jitter_retries: int = setting(3, f"after a failed Cholesky, retries, each with {JITTER_GROWTH:g}x the jitter")
    elbo: str = setting("fused", "fused: hand-written ELBO and gradient; gpytorch: VariationalELBO and autograd")
    seed: int = setting(0, "seed of the initial weights, inducing points, tie-breaking and minibatch order")

    def __post_init__(self):
        object.__setattr__(self, "hidden_sizes", tuple(int(h) for h in self.hidden_sizes))
        if not self.hidden_sizes or min(self.hidden_sizes) < 1:
            raise ValueError(f"hidden_sizes must be positive layer widths, got {self.hidden_sizes}")
        for name in ("n_inducing", "m_train", "batch_size"):
            if getattr(self, name) < 1:
                raise ValueError(f"{name} must be >= 1, got {getattr(self, name)}")
        for name in ("learning_rate", "effect_scale", "initial_noise_std", "cholesky_jitter"):
            if not getattr(self, name) > 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if (self.initial_noise_std / self.effect_scale) ** 2 <= NOISE_FLOOR:
            raise ValueError(f"initial_noise_std must exceed {math.sqrt(NOISE_FLOOR) * self.effect_scale:.3g} m "
                             f"(the noise floor at effect_scale={self.effect_scale} m), got {self.initial_noise_std}")
        if self.jitter_retries < 0:
            raise ValueError(f"jitter_retries must be >= 0, got {self.jitter_retries}")
        if self.elbo not in ELBO_IMPLEMENTATIONS:
            raise ValueError(f"elbo must be one of {ELBO_IMPLEMENTATIONS}, got {self.elbo!r}")


@dataclass(frozen=True)
class RoundResult:
    """One training round. loss: mean negative ELBO per sample over the round's minibatches (effects in metres);
    samples_trained: how many samples the epoch visited; wall_time [s]; incident: the numerical trouble that was
    handled ('' if none)."""

    loss: float
    samples_trained: int
    wall_time: float
    incident: str


@dataclass(frozen=True)
class Prediction:
    """Predictive mean and total std (latent + noise) per effect output [m], N x 2 each, and the paper's
    sigma(x) = sqrt(var_dx + var_dy) [m], N."""

    mean: np.ndarray
    std: np.ndarray
    sigma: np.ndarray


def build_feature_extractor(hidden_sizes: tuple[int, ...]) -> torch.nn.Sequential:
    """MLP from the 4-d encoded input to the feature space, ReLU after every layer but the last (Sec. 4.1)."""
    widths = (ENCODED_DIM, *hidden_sizes)
    layers: list[torch.nn.Module] = []
    for i, (n_in, n_out) in enumerate(zip(widths[:-1], widths[1:])):
        layers.append(torch.nn.Linear(n_in, n_out))
        if i < len(hidden_sizes) - 1:
            layers.append(torch.nn.ReLU())
    return torch.nn.Sequential(*layers)


class EffectGP(gpytorch.models.ApproximateGP):
    """One independent SVGP per effect output on the MLP features, as a batch of EFFECT_DIM GPs.

    Whitened variational inducing values u ~ N(m, L_S L_S^T) per output (CholeskyVariationalDistribution), inducing
    locations learned, constant prior mean, ScaleKernel(RBF) with its own lengthscale and outputscale per output.
    The constraints are softplus-positive (gpytorch's default, spelled out because FusedObjective differentiates it).
    """

    def __init__(self, inducing_points: torch.Tensor):
        batch = torch.Size([EFFECT_DIM])
        n_inducing = inducing_points.shape[-2]
        variational_distribution = gpytorch.variational.CholeskyVariationalDistribution(n_inducing, batch_shape=batch)
        strategy = gpytorch.variational.IndependentMultitaskVariationalStrategy(
            gpytorch.variational.VariationalStrategy(
                self, inducing_points, variational_distribution, learn_inducing_locations=True),
            num_tasks=EFFECT_DIM)
        super().__init__(strategy)
        self.mean_module = gpytorch.means.ConstantMean(batch_shape=batch)
        self.covar_module = gpytorch.kernels.ScaleKernel(
            gpytorch.kernels.RBFKernel(batch_shape=batch, lengthscale_constraint=gpytorch.constraints.Positive()),
            batch_shape=batch, outputscale_constraint=gpytorch.constraints.Positive())
        # Start from the whitened prior q(u) = N(0, I) exactly (gpytorch would add random noise to m on first use).
        with torch.no_grad():
            variational_distribution.variational_mean.zero_()
            variational_distribution.chol_variational_covar.copy_(torch.eye(n_inducing).expand(EFFECT_DIM, -1, -1))
        self.variational_strategy.base_variational_strategy.variational_params_initialized.fill_(1)

    def forward(self, features: torch.Tensor) -> gpytorch.distributions.MultivariateNormal:
        return gpytorch.distributions.MultivariateNormal(self.mean_module(features), self.covar_module(features))

    @property
    def inducing_points(self) -> torch.Tensor:
        """EFFECT_DIM x M x D inducing locations in feature space."""
        return self.variational_strategy.base_variational_strategy.inducing_points

    @property
    def q_u(self) -> gpytorch.variational.CholeskyVariationalDistribution:
        """The whitened variational distribution (parameters variational_mean, chol_variational_covar)."""
        return self.variational_strategy.base_variational_strategy._variational_distribution


def build_likelihood() -> gpytorch.likelihoods.MultitaskGaussianLikelihood:
    """Independent Gaussian noise per effect output (rank 0, no shared global term), softplus above NOISE_FLOOR."""
    return gpytorch.likelihoods.MultitaskGaussianLikelihood(
        num_tasks=EFFECT_DIM, rank=0, has_global_noise=False,
        noise_constraint=gpytorch.constraints.GreaterThan(NOISE_FLOOR))


class _Posterior(NamedTuple):
    """Whitened-SVGP q(f) at B features for each of the T outputs, with the intermediates of its gradient."""

    points: torch.Tensor            # T x (M+B) x D  [Z; z] / lengthscale
    kernel: torch.Tensor            # T x M x (M+B)  K(Z, [Z; z]) without jitter
    inv_chol: torch.Tensor          # T x M x M      L^-1, L L^T = K_zz + jitter I
    interp: torch.Tensor            # T x M x B      A = L^-1 K_zx
    coefficients: torch.Tensor      # T x M x (1+M)  [m | L_S]: whitened variational mean and covariance factor
    projected: torch.Tensor         # T x (1+M) x B  [m | L_S]^T A: row 0 is A^T m, the others L_S^T A
    mean: torch.Tensor              # T x B          c + A^T m
    variance: torch.Tensor          # T x B          k(z,z) + jitter - diag(A^T A) + diag(A^T S A)


@functools.cache
def _identity(size: int) -> torch.Tensor:
    """size x size identity in CHOLESKY_DTYPE (cached: it is read, never written)."""
    return torch.eye(size, dtype=CHOLESKY_DTYPE)


def _posterior(features, inducing, inv_lengthscale, outputscale, constant, variational_mean, variational_chol,
               jitter: float) -> _Posterior:
    """q(f(z)) = N(c + A^T m, k(z,z) - A^T A + A^T S A) with A = L^-1 K_zx, S = L_S L_S^T (whitened SVGP, Hensman et
    al. 2015), as gpytorch's VariationalStrategy computes it, its jitter on k(z,z) included. L is factorised and
    inverted in double precision (gpytorch also factorises in double); A = L^-1 K_zx is then a matrix product.

    Raises NotPSDError if K_zz + jitter I is not positive definite.
    """
    n_outputs, n_inducing, _ = inducing.shape
    points = torch.cat([inducing, features.expand(n_outputs, -1, -1)], dim=1).mul_(inv_lengthscale.view(-1, 1, 1))
    sq_norms = points.square().sum(-1)
    # The RBF kernel's exponent -d^2 / 2 = -|a|^2 / 2 - |b|^2 / 2 + a.b, a: inducing, b: all points. (Not clamped to
    # <= 0 as gpytorch clamps d^2 >= 0: rounding can only lift k a hair above its scale at coinciding points.)
    exponent = torch.baddbmm(sq_norms[:, :n_inducing, None] + sq_norms[:, None, :], points[:, :n_inducing],
                             points.mT, beta=-0.5)
    kernel = exponent.exp_().mul_(outputscale.view(-1, 1, 1))
    kzz = kernel[:, :, :n_inducing].to(CHOLESKY_DTYPE)
    kzz.diagonal(dim1=-2, dim2=-1).add_(jitter)
    try:
        chol = torch.linalg.cholesky(kzz)
    except torch.linalg.LinAlgError:
        raise NotPSDError(f"K_zz + {jitter:.1e} I is not positive definite") from None
    inv_chol = torch.linalg.solve_triangular(chol, _identity(n_inducing), upper=False).to(features.dtype)
    interp = torch.bmm(inv_chol, kernel[:, :, n_inducing:])
    coefficients = torch.cat([variational_mean.unsqueeze(-1), variational_chol.tril()], dim=-1)
    projected = torch.bmm(coefficients.mT, interp)
    mean = projected[:, 0] + constant.unsqueeze(-1)
    variance = (projected[:, 1:].square() - interp.square()).sum(-2).add_((outputscale + jitter).unsqueeze(-1))
    return _Posterior(points, kernel, inv_chol, interp, coefficients, projected, mean, variance)


class FlatParameters:
    """Parameters turned into views of one flat tensor, with a flat gradient buffer viewed the same way, so that
    Adam updates one tensor per step instead of one per parameter."""

    def __init__(self, parameters: list[torch.nn.Parameter]):
        self.values = torch.cat([p.detach().reshape(-1) for p in parameters])
        self.gradient = torch.zeros_like(self.values)
        self.gradient_views = []
        self.offsets = []
        offset = 0
        for p in parameters:
            p.data = self.values[offset:offset + p.numel()].view_as(p)
            self.gradient_views.append(self.gradient[offset:offset + p.numel()].view_as(p))
            self.offsets.append(offset)
            offset += p.numel()


class FusedObjective:
    """-ELBO / N of a minibatch and its gradient, by hand, for the SVDKL modules (no autograd graph).

    The quantity is gpytorch's VariationalELBO for this model:
        -(1/B) sum_b sum_t E_q[log N(y_bt | f_t(z_b), noise_t)] + sum_t KL(q(u_t) || N(0, I)) / N,
    with the closed-form Gaussian expectation E_q[log N(y | f, s2)] = -0.5 (log 2 pi s2 + ((y - mu)^2 + var) / s2)
    and KL = 0.5 (tr S + m^T m - M - log det S). The backward pass goes through the likelihood, the whitened
    predictive, A = L^-1 K_zx, the Cholesky (torch's cholesky_backward formula), the RBF kernel, the softplus
    constraints and the MLP. The parameters are laid out in one flat tensor (`flat`), the three softplus-constrained
    hyperparameter vectors (lengthscale, outputscale, noise) last, so that they are transformed as one block.
    """

    def __init__(self, features: torch.nn.Sequential, gp: EffectGP,
                 likelihood: gpytorch.likelihoods.MultitaskGaussianLikelihood):
        linears = [layer for layer in features if isinstance(layer, torch.nn.Linear)]
        kernel = gp.covar_module
        constrained = [  # (raw parameter, its constraint): value = softplus(raw) + lower bound
            (kernel.base_kernel.raw_lengthscale, kernel.base_kernel.raw_lengthscale_constraint),
            (kernel.raw_outputscale, kernel.raw_outputscale_constraint),
            (likelihood.raw_task_noises, likelihood.raw_task_noises_constraint)]
        self.parameters = [p for layer in linears for p in (layer.weight, layer.bias)] + [
            gp.inducing_points, gp.q_u.variational_mean, gp.q_u.chol_variational_covar, gp.mean_module.raw_constant,
            *(raw for raw, _ in constrained)]
        self.flat = FlatParameters(self.parameters)
        # Detached views of the parameters: they follow every in-place update of `flat`, and computing with them
        # records no autograd graph.
        self._layers = [(layer.weight.detach(), layer.weight.detach().mT, layer.bias.detach()) for layer in linears]
        self._inducing = gp.inducing_points.detach()
        self._variational_mean = gp.q_u.variational_mean.detach()
        self._variational_chol = gp.q_u.chol_variational_covar.detach()
        self._constant = gp.mean_module.raw_constant.detach()
        self._n_hyper = len(constrained)
        hyper_start = self.flat.offsets[-self._n_hyper]
        self._raw_hyper = self.flat.values[hyper_start:]             # [raw lengthscale | raw outputscale | raw noise]
        self._grad_raw_hyper = self.flat.gradient[hyper_start:]
        self._hyper_lower_bounds = torch.cat([constraint.lower_bound.expand(raw.numel()).to(DTYPE)
                                              for raw, constraint in constrained])

    def _hyperparameters(self) -> list[torch.Tensor]:
        """lengthscale (T), outputscale (T), noise variance (T): the softplus constraints applied."""
        values = torch.nn.functional.softplus(self._raw_hyper).add_(self._hyper_lower_bounds)
        return values.view(self._n_hyper, -1).unbind()

    def _posterior(self, features: torch.Tensor, inv_lengthscale, outputscale, jitter: float) -> _Posterior:
        return _posterior(features, self._inducing, inv_lengthscale, outputscale, self._constant,
                          self._variational_mean, self._variational_chol, jitter)

    def _mlp(self, inputs: torch.Tensor) -> list[torch.Tensor]:
        """The input of every linear layer, then the features."""
        activations = [inputs]
        for i, (_, weight_t, bias) in enumerate(self._layers):
            out = torch.addmm(bias, activations[-1], weight_t)
            activations.append(out.clamp_min_(0.0) if i < len(self._layers) - 1 else out)
        return activations

    @torch.inference_mode()
    def predictive(self, inputs: torch.Tensor, jitter: float) -> tuple[torch.Tensor, torch.Tensor]:
        """N x T predictive mean and variance of y (latent variance + noise) at N model inputs."""
        lengthscale, outputscale, noise = self._hyperparameters()
        post = self._posterior(self._mlp(inputs)[-1], lengthscale.reciprocal(), outputscale, jitter)
        return post.mean.mT, (post.variance + noise.unsqueeze(-1)).mT

    @torch.inference_mode()  # no autograd bookkeeping at all: ~10% less overhead per operation
    def loss_and_gradient(self, inputs, targets, num_data: int, jitter: float) -> float:
        """-ELBO / N of a minibatch, inputs B x 4 and targets T x B (scaled effects, a row per output); writes its
        gradient into `flat.gradient`."""
        grad_layers = self.flat.gradient_views[:2 * len(self._layers)]
        grad_inducing, grad_variational_mean, grad_chol_s, grad_constant = \
            self.flat.gradient_views[2 * len(self._layers):2 * len(self._layers) + 4]
        batch = inputs.shape[0]
        lengthscale, outputscale, noise = self._hyperparameters()
        inv_lengthscale = lengthscale.reciprocal()
        activations = self._mlp(inputs)
        post = self._posterior(activations[-1], inv_lengthscale, outputscale, jitter)
        coefficients, points, interp, inv_chol = post.coefficients, post.points, post.interp, post.inv_chol
        n_inducing = coefficients.shape[-2]
        chol_s_diag = coefficients[:, :, 1:].diagonal(dim1=-2, dim2=-1)
        residual = targets - post.mean                                                  # T x B
        sq_error = (residual.square() + post.variance).sum(-1)                           # T
        weight = noise.reciprocal().div_(batch)                   # 1 / (B noise): d loss / d var_tb = weight_t / 2
        scaled_error = sq_error * weight
        flat_coefficients = coefficients.view(-1)
        nll_sum, coefficients_sq, log_det = torch.stack([
            (scaled_error + noise.log()).sum(), torch.dot(flat_coefficients, flat_coefficients),
            chol_s_diag.abs().log().sum()]).tolist()
        n_outputs = len(noise)
        loss = 0.5 * (nll_sum + n_outputs * LOG_2PI) + (0.5 * (coefficients_sq - n_outputs * n_inducing)
                                                        - log_det) / num_data

        # Likelihood -> noise, and the predictive mean and variance through P = [m | L_S]^T A.
        weight_column = weight.view(-1, 1, 1)
        neg_weight_column = weight_column.neg()
        grad_projected = post.projected * weight_column                 # the variance holds sum_k (L_S^T A)_kb^2
        torch.mul(residual, neg_weight_column[:, 0], out=grad_projected[:, 0])  # row 0 is the mean: -(y - mu) w
        torch.sum(grad_projected[:, 0], -1, out=grad_constant)
        # Variational parameters [m | L_S]: predictive terms + KL / N.
        grad_coefficients = torch.baddbmm(coefficients, interp, grad_projected.mT, beta=1.0 / num_data)
        grad_variational_mean.copy_(grad_coefficients[:, :, 0])
        torch.tril(grad_coefficients[:, :, 1:], out=grad_chol_s)
        grad_chol_s.diagonal(dim1=-2, dim2=-1).sub_(chol_s_diag.reciprocal(), alpha=1.0 / num_data)
        # A = L^-1 K_zx (with the -diag(A^T A) of the variance): dK_zx = L^-T dA. Cholesky backward:
        # dK_zz = L^-T Phi(L^T dL) L^-1 with dL = -L^-T dA A^T, so L^T dL = -dA A^T; Phi = lower triangle with the
        # diagonal halved. (torch also symmetrises dK_zz; K_zz is symmetric in Z, so the gradients downstream are
        # the same without.)
        grad_interp = torch.baddbmm(interp * neg_weight_column, coefficients, grad_projected)
        phi = torch.bmm(grad_interp, interp.mT).neg_().tril_()
        phi.diagonal(dim1=-2, dim2=-1).mul_(0.5)
        grad_kernel = torch.bmm(inv_chol.mT, torch.cat([torch.bmm(phi, inv_chol), grad_interp], dim=-1))
        # RBF kernel K = s exp(E), E_ij = -|a_i|^2 / 2 - |b_j|^2 / 2 + a_i.b_j over the scaled points.
        grad_exponent = grad_kernel.mul_(post.kernel)
        half_inv_noise = 0.5 / noise
        grad_outputscale = grad_exponent.sum((-1, -2)).div_(outputscale).add_(half_inv_noise)
        scaled_inducing = points[:, :n_inducing]
        grad_points = torch.baddbmm(points * grad_exponent.sum(-2).unsqueeze(-1), grad_exponent.mT, scaled_inducing,
                                    beta=-1.0)
        grad_points[:, :n_inducing] += torch.baddbmm(
            scaled_inducing * grad_exponent.sum(-1, keepdim=True), grad_exponent, points, beta=-1.0)
        # Points = [Z; z] / lengthscale.
        grad_lengthscale = (grad_points * points).sum((-1, -2)).mul_(inv_lengthscale).neg_()
        grad_points.mul_(inv_lengthscale.view(-1, 1, 1))
        grad_inducing.copy_(grad_points[:, :n_inducing])
        grad_features = grad_points[:, n_inducing:].sum(0)
        # Softplus constraints: d softplus(r) / dr = sigmoid(r).
        grad_noise = half_inv_noise.mul_(1.0 - scaled_error)
        torch.mul(torch.cat([grad_lengthscale, grad_outputscale, grad_noise]), torch.sigmoid(self._raw_hyper),
                  out=self._grad_raw_hyper)
        # MLP, last layer first; a hidden layer's input is a ReLU output, so gradient flows where it is positive.
        grad_out = grad_features
        for i in reversed(range(len(self._layers))):
            layer_input = activations[i]
            torch.mm(grad_out.mT, layer_input, out=grad_layers[2 * i])
            torch.sum(grad_out, 0, out=grad_layers[2 * i + 1])
            if i > 0:
                grad_out = torch.ops.aten.threshold_backward(torch.mm(grad_out, self._layers[i][0]), layer_input, 0.0)
        return loss


class GpytorchObjective:
    """The same -ELBO / N through gpytorch's VariationalELBO and autograd: the reference for FusedObjective."""

    def __init__(self, features: torch.nn.Sequential, gp: EffectGP,
                 likelihood: gpytorch.likelihoods.MultitaskGaussianLikelihood):
        self._features = features
        self._gp = gp
        self._likelihood = likelihood
        self._elbo = gpytorch.mlls.VariationalELBO(likelihood, gp, num_data=1)
        self.parameters = [*features.parameters(), *gp.parameters(), *likelihood.parameters()]
        self.flat = FlatParameters(self.parameters)

    def predictive(self, inputs: torch.Tensor, jitter: float) -> tuple[torch.Tensor, torch.Tensor]:
        self._gp.eval()  # eval mode caches K_zz's Cholesky; going back to train mode clears that cache
        try:
            with torch.no_grad(), gpytorch.settings.variational_cholesky_jitter(float_value=jitter,
                                                                                double_value=jitter):
                predictive = self._likelihood(self._gp(self._features(inputs)))
        finally:
            self._gp.train()
        return predictive.mean, predictive.variance

    def loss_and_gradient(self, inputs, targets, num_data: int, jitter: float) -> float:
        self._elbo.num_data = num_data
        with gpytorch.settings.variational_cholesky_jitter(float_value=jitter, double_value=jitter):
            loss = -self._elbo(self._gp(self._features(inputs)), targets.mT)
        for out, grad in zip(self.flat.gradient_views, torch.autograd.grad(loss, self.parameters)):
            out.copy_(grad)
        return loss.item()


OBJECTIVES = {"fused": FusedObjective, "gpytorch": GpytorchObjective}


class FlatAdam:
    """Adam (Kingma & Ba 2015) on one flat tensor: torch.optim.Adam's update with its default betas and eps and no
    weight decay, written out because torch.optim's per-step bookkeeping (~130 us) is a tenth of a fused step."""

    BETA1, BETA2, EPS = 0.9, 0.999, 1e-8

    def __init__(self, parameter: torch.Tensor, lr: float):
        self.parameter = parameter
        self.lr = lr
        self.steps = 0
        self.exp_avg = torch.zeros_like(parameter)
        self.exp_avg_sq = torch.zeros_like(parameter)

    def step(self, grad: torch.Tensor) -> None:
        self.steps += 1
        self.exp_avg.lerp_(grad, 1.0 - self.BETA1)
        self.exp_avg_sq.mul_(self.BETA2).addcmul_(grad, grad, value=1.0 - self.BETA2)
        denom = self.exp_avg_sq.sqrt().div_(math.sqrt(1.0 - self.BETA2 ** self.steps)).add_(self.EPS)
        self.parameter.addcdiv_(self.exp_avg, denom, value=-self.lr / (1.0 - self.BETA1 ** self.steps))

    def state_dict(self) -> dict:
        return {"steps": self.steps, "exp_avg": self.exp_avg.clone(), "exp_avg_sq": self.exp_avg_sq.clone()}

    def load_state_dict(self, state: dict) -> None:
        self.steps = int(state["steps"])
        self.exp_avg.copy_(state["exp_avg"])
        self.exp_avg_sq.copy_(state["exp_avg_sq"])


class _TrainingSet:
    """Growing training set: raw inputs, effects and counts (numpy, for callers) and the model's tensors (encoded
    inputs, scaled effects), preallocated and doubled when full so that `append` costs O(new rows)."""

    def __init__(self, task_space: TaskSpace, effect_scale: float):
        self._task_space = task_space
        self._effect_scale = effect_scale
        self.size = 0
        self.raw = np.empty((INITIAL_CAPACITY, INPUT_DIM))
        self.effects = np.empty((INITIAL_CAPACITY, EFFECT_DIM))
        self.counts = np.zeros(INITIAL_CAPACITY, dtype=np.int64)
        self.model_inputs = torch.empty(INITIAL_CAPACITY, ENCODED_DIM, dtype=DTYPE)
        self.model_targets = torch.empty(INITIAL_CAPACITY, EFFECT_DIM, dtype=DTYPE)

    def append(self, raw: np.ndarray, effects: np.ndarray, counts: np.ndarray | None = None) -> None:
        new = len(raw)
        if self.size + new > len(self.raw):
            self._grow(max(2 * len(self.raw), self.size + new))
        rows = slice(self.size, self.size + new)
        self.raw[rows] = raw
        self.effects[rows] = effects
        self.counts[rows] = 0 if counts is None else counts
        self.model_inputs[rows] = torch.from_numpy(self._task_space.encode(raw)).to(DTYPE)
        self.model_targets[rows] = torch.from_numpy(effects / self._effect_scale).to(DTYPE)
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


class EffectModel:
    """SVDKL model of push effects (paper Sec. 3.2, 4.1) with prioritized training and numerically guarded steps.

    Callers pass raw inputs (alpha [rad], pos_x [m], pos_y [m]); the model encodes them with its TaskSpace.

    Determinism: the MLP's initial weights come from a private torch RNG scope (torch.random.fork_rng +
    manual_seed(config.seed), so the global torch RNG is left alone); a numpy Generator(config.seed) draws the inputs
    whose features initialise the inducing points, the tie-breaking among equally trained samples and the minibatch
    order. Training itself draws no random numbers, so the same seed, data and calls give identical predictions, and
    a checkpoint (which holds the Generator's state and Adam's moments) continues exactly as the original would.
    """

    def __init__(self, task_space: TaskSpace, config: ModelConfig = ModelConfig()):
        self.task_space = task_space
        self.config = config
        self._rng = np.random.default_rng(config.seed)
        with torch.random.fork_rng(devices=[]):
            torch.manual_seed(config.seed)
            self._features = build_feature_extractor(config.hidden_sizes).to(DTYPE)
        # Inducing points start as the features of inputs spread over the whole input space, so that they cover the
        # region candidates come from before there are M samples (the paper starts from one sample).
        with torch.no_grad():
            spread = torch.from_numpy(task_space.encode(task_space.sample(config.n_inducing, self._rng))).to(DTYPE)
            initial_inducing = self._features(spread).expand(EFFECT_DIM, -1, -1).contiguous()
        self._gp = EffectGP(initial_inducing).to(DTYPE)
        self._likelihood = build_likelihood().to(DTYPE)
        self._likelihood.task_noises = torch.full((EFFECT_DIM,), (config.initial_noise_std / config.effect_scale) ** 2)
        self._objective = OBJECTIVES[config.elbo](self._features, self._gp, self._likelihood)
        every_parameter = {id(p) for m in (self._features, self._gp, self._likelihood) for p in m.parameters()}
        assert every_parameter == {id(p) for p in self._objective.parameters}, "objective misses parameters"
        self._flat = self._objective.flat
        self._optimizer = FlatAdam(self._flat.values, lr=config.learning_rate)
        self._data = _TrainingSet(task_space, config.effect_scale)
        self._mean_initialised = False

    # ------------------------------------------------------------------------------------------------- data
    @property
    def n_samples(self) -> int:
        return self._data.size

    @property
    def inputs(self) -> np.ndarray:
        """N x 3 raw training inputs, insertion order (a copy)."""
        return self._data.raw[:self.n_samples].copy()

    @property
    def effects(self) -> np.ndarray:
        """N x 2 training effects [m], insertion order (a copy)."""
        return self._data.effects[:self.n_samples].copy()

    @property
    def training_counts(self) -> np.ndarray:
        """N: the epochs each training sample has been trained in, insertion order (a copy)."""
        return self._data.counts[:self.n_samples].copy()

    def add(self, raw, effects) -> None:
        """Append experiences: raw N x 3 (alpha, pos_x, pos_y) and effects N x 2 (dx, dy) [m]; one row may be 1-d.

        Only shape and finiteness are checked: the model does not restrict where it is trained or queried.
        """
        raw = as_rows(raw, INPUT_DIM, "inputs", "(alpha, pos_x, pos_y)")
        effects = as_rows(effects, EFFECT_DIM, "effects", "(dx, dy)")
        if len(raw) != len(effects):
            raise ValueError(f"got {len(raw)} input rows but {len(effects)} effect rows; they must pair up")
        self._data.append(raw, effects)

    # ------------------------------------------------------------------------------------------------- training
    def train_round(self) -> RoundResult:
        """One round of prioritized training (Sec. 4.1): one epoch, in minibatches, over the m_train samples trained
        in the fewest epochs so far (ties in random order); their counts then rise by one.

        The ELBO's KL term is weighted by the whole training set's size N. A failed Cholesky is retried with more
        jitter and the step skipped if it still fails; a non-finite loss or gradient skips the step; parameters that
        end non-finite are restored to those before the round. None of it raises: `incident` says what happened.
        """
        n = self.n_samples
        if n == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before train_round()")
        started = time.perf_counter()
        if not self._mean_initialised:
            self._initialise_mean()
        chosen = self._least_trained(min(self.config.m_train, n))
        # The epoch's samples in minibatch order, gathered once; the minibatches are then slices (near-equal sizes).
        order = torch.from_numpy(self._rng.permutation(chosen))
        inputs, targets = self._data.model_inputs[order], self._data.model_targets[order].mT
        n_batches = math.ceil(len(chosen) / self.config.batch_size)
        bounds = np.linspace(0, len(chosen), n_batches + 1).round().astype(int)
        before = self._snapshot()
        incidents: list[str] = []
        loss_sum, loss_count = 0.0, 0
        for step, (start, stop) in enumerate(zip(bounds[:-1], bounds[1:])):
            loss = self._guarded_step(inputs[start:stop], targets[:, start:stop], n,
                                      lambda what: incidents.append(f"step {step + 1}/{n_batches}: {what}"))
            if loss is not None:
                loss_sum += loss * (stop - start)
                loss_count += stop - start
        if not bool(torch.isfinite(self._flat.values).all()):
            self._restore(before)
            incidents.append("parameters became non-finite; restored those from before the round")
        self._data.counts[chosen] += 1
        # Per-sample -ELBO in metres: the density of y = scale * y_scaled is lower by log(scale) per output.
        loss = loss_sum / loss_count + EFFECT_DIM * math.log(self.config.effect_scale) if loss_count else math.nan
        return RoundResult(loss=loss, samples_trained=len(chosen), wall_time=time.perf_counter() - started,
                           incident="; ".join(incidents))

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

    def _guarded_step(self, inputs, targets, num_data: int, report) -> float | None:
        """One Adam step on a minibatch; returns its loss, or None (after reporting why) if the step was skipped."""
        for attempt in range(self.config.jitter_retries + 1):
            jitter = self.config.cholesky_jitter * JITTER_GROWTH ** attempt
            try:
                loss = self._objective.loss_and_gradient(inputs, targets, num_data, jitter)
                break
            except NotPSDError:
                continue
        else:
            report(f"K_zz not positive definite even with jitter {jitter:.1e}; step skipped")
            return None
        if attempt:
            report(f"K_zz not positive definite; succeeded with jitter {jitter:.1e}")
        if not math.isfinite(loss):
            report(f"loss is {loss}; step skipped")
            return None
        if not math.isfinite(self._flat.gradient.sum().item()):  # one reduction; also catches overflowing sums
            report("gradient not finite; step skipped")
            return None
        self._optimizer.step(self._flat.gradient)
        return loss

    def _snapshot(self) -> tuple[torch.Tensor, dict]:
        return self._flat.values.clone(), self._optimizer.state_dict()

    def _restore(self, snapshot: tuple[torch.Tensor, dict]) -> None:
        values, optimizer_state = snapshot
        self._flat.values.copy_(values)
        self._optimizer.load_state_dict(optimizer_state)

    # ------------------------------------------------------------------------------------------------- prediction
    def predict(self, raw) -> Prediction:
        """Predictive mean and total std (latent variance + likelihood noise) of the effect at raw inputs N x 3."""
        raw = as_rows(raw, INPUT_DIM, "inputs", "(alpha, pos_x, pos_y)")
        mean, variance = self._predict_scaled(torch.from_numpy(self.task_space.encode(raw)).to(DTYPE))
        scale = self.config.effect_scale
        variance = variance.clamp_min(0.0).numpy().astype(float) * scale ** 2
        return Prediction(mean=mean.numpy().astype(float) * scale, std=np.sqrt(variance),
                          sigma=np.sqrt(variance.sum(axis=1)))

    def training_errors(self) -> np.ndarray:
        """e(x') = ||y_hat(x') - y(x')|| [m] for every training sample, insertion order (the LP errors, Sec. 3.3)."""
        if self.n_samples == 0:
            return np.zeros(0)
        mean, _ = self._predict_scaled(self._data.model_inputs[:self.n_samples])
        return np.linalg.norm(mean.numpy().astype(float) * self.config.effect_scale - self.effects, axis=1)

    def _predict_scaled(self, model_inputs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """N x 2 predictive mean and variance of the scaled effect (noise included), retrying a failed Cholesky."""
        if self.n_samples == 0:
            raise RuntimeError("the model has no training data yet: add() experiences before predicting")
        for attempt in range(self.config.jitter_retries + 1):
            jitter = self.config.cholesky_jitter * JITTER_GROWTH ** attempt
            try:
                return self._objective.predictive(model_inputs, jitter)
            except NotPSDError:
                continue
        raise NotPSDError(f"K_zz is not positive definite even with jitter {jitter:.1e}")

    # ------------------------------------------------------------------------------------------------- checkpoints
    def save(self, path: str | os.PathLike) -> None:
        """Write parameters, Adam state, training set, counts and the Generator state to `path` (torch.save)."""
        n = self.n_samples
        torch.save({
            "format": CHECKPOINT_FORMAT,
            "config": dataclasses.asdict(self.config),
            "task_space": {"alpha_range": list(self.task_space.alpha_range),
                           "polygon": torch.from_numpy(self.task_space.polygon.copy()),
                           "excluded_disks": torch.from_numpy(self.task_space.excluded_disks.copy())},
            "features": self._features.state_dict(),
            "gp": self._gp.state_dict(),
            "likelihood": self._likelihood.state_dict(),
            "optimizer": self._optimizer.state_dict(),
            "raw_inputs": torch.from_numpy(self._data.raw[:n].copy()),
            "effects": torch.from_numpy(self._data.effects[:n].copy()),
            "training_counts": torch.from_numpy(self._data.counts[:n].copy()),
            "rng_state": self._rng.bit_generator.state,
            "mean_initialised": self._mean_initialised,
        }, path)

    @classmethod
    def load(cls, path: str | os.PathLike) -> EffectModel:
        """A model that predicts and continues training exactly as the saved one would."""
        state = torch.load(path, weights_only=True)
        if not isinstance(state, dict) or state.get("format") != CHECKPOINT_FORMAT:
            raise ValueError(f"{path}: not an EffectModel checkpoint of format {CHECKPOINT_FORMAT}")
        space = state["task_space"]
        task_space = TaskSpace(alpha_range=tuple(space["alpha_range"]), polygon=space["polygon"].numpy(),
                               excluded_disks=space["excluded_disks"].numpy())
        model = cls(task_space, ModelConfig(**state["config"]))
        model._features.load_state_dict(state["features"])  # copies into the views of the flat parameter
        model._gp.load_state_dict(state["gp"])
        model._likelihood.load_state_dict(state["likelihood"])
        model._optimizer.load_state_dict(state["optimizer"])
        model._data.append(state["raw_inputs"].numpy(), state["effects"].numpy(), state["training_counts"].numpy())
        model._rng.bit_generator.state = state["rng_state"]
        model._mean_initialised = state["mean_initialised"]
        return model
