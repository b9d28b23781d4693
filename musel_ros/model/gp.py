"""The SVDKL model's modules (paper Sec. 3.2, 4.1): the MLP feature extractor, one SVGP per effect output on its
features, and the Gaussian likelihood with one noise per output."""
from __future__ import annotations

import gpytorch
import torch

from musel_ros.model import elementwise
from musel_ros.model.config import NOISE_FLOOR

DTYPE = torch.float32                 # parameters and activations (gpytorch's default)


def build_feature_extractor(encoded_dim: int, hidden_sizes: tuple[int, ...]) -> torch.nn.Sequential:
    """MLP from the encoded input (4-d for the push tasks) to the feature space, ReLU after every layer but the
    last (Sec. 4.1)."""
    widths = (encoded_dim, *hidden_sizes)
    layers: list[torch.nn.Module] = []
    for i, (n_in, n_out) in enumerate(zip(widths[:-1], widths[1:])):
        layers.append(torch.nn.Linear(n_in, n_out))
        if i < len(hidden_sizes) - 1:
            layers.append(torch.nn.ReLU())
    return torch.nn.Sequential(*layers)


class EffectGP(gpytorch.models.ApproximateGP):
    """One independent SVGP per effect output on the MLP features, as a batch of one GP per output.

    Whitened variational inducing values u ~ N(m, L_S L_S^T) per output (CholeskyVariationalDistribution), inducing
    locations learned, constant prior mean, ScaleKernel(RBF) with its own lengthscale and outputscale per output.
    The constraints are softplus-positive (gpytorch's default, spelled out because FusedObjective differentiates it).
    """

    def __init__(self, inducing_points: torch.Tensor):
        """inducing_points: (effect outputs) x M x D initial inducing locations in feature space."""
        effect_dim = inducing_points.shape[0]
        batch = torch.Size([effect_dim])
        n_inducing = inducing_points.shape[-2]
        variational_distribution = gpytorch.variational.CholeskyVariationalDistribution(n_inducing, batch_shape=batch)
        strategy = gpytorch.variational.IndependentMultitaskVariationalStrategy(
            gpytorch.variational.VariationalStrategy(
                self, inducing_points, variational_distribution, learn_inducing_locations=True),
            num_tasks=effect_dim)
        super().__init__(strategy)
        self.mean_module = gpytorch.means.ConstantMean(batch_shape=batch)
        self.covar_module = gpytorch.kernels.ScaleKernel(
            gpytorch.kernels.RBFKernel(batch_shape=batch, lengthscale_constraint=gpytorch.constraints.Positive()),
            batch_shape=batch, outputscale_constraint=gpytorch.constraints.Positive())
        # Start from the whitened prior q(u) = N(0, I) exactly (gpytorch would add random noise to m on first use).
        with torch.no_grad():
            variational_distribution.variational_mean.zero_()
            variational_distribution.chol_variational_covar.copy_(torch.eye(n_inducing).expand(effect_dim, -1, -1))
        self.variational_strategy.base_variational_strategy.variational_params_initialized.fill_(1)

    def forward(self, features: torch.Tensor) -> gpytorch.distributions.MultivariateNormal:
        return gpytorch.distributions.MultivariateNormal(self.mean_module(features), self.covar_module(features))

    @property
    def inducing_points(self) -> torch.Tensor:
        """(effect outputs) x M x D inducing locations in feature space."""
        return self.variational_strategy.base_variational_strategy.inducing_points

    @property
    def q_u(self) -> gpytorch.variational.CholeskyVariationalDistribution:
        """The whitened variational distribution (parameters variational_mean, chol_variational_covar)."""
        return self.variational_strategy.base_variational_strategy._variational_distribution


def build_likelihood(effect_dim: int) -> gpytorch.likelihoods.MultitaskGaussianLikelihood:
    """Independent Gaussian noise per effect output (rank 0, no shared global term), softplus above NOISE_FLOOR."""
    return gpytorch.likelihoods.MultitaskGaussianLikelihood(
        num_tasks=effect_dim, rank=0, has_global_noise=False,
        noise_constraint=gpytorch.constraints.GreaterThan(NOISE_FLOOR))


def set_task_noises(likelihood: gpytorch.likelihoods.MultitaskGaussianLikelihood, variance) -> None:
    """Each output's noise variance := variance (one per output, or one for all), as gpytorch's setter does (raw =
    inverse softplus of the excess over the floor, x + log(-expm1(-x))) but with its log off VML
    (musel_ros.model.elementwise)."""
    constraint = likelihood.raw_task_noises_constraint
    raw = likelihood.raw_task_noises
    excess = torch.as_tensor(variance, dtype=raw.dtype).expand_as(raw) - constraint.lower_bound
    with torch.no_grad():
        likelihood.raw_task_noises.copy_(excess + elementwise.log(-torch.expm1(-excess)))
