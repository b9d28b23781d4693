"""The SVDKL objective, -ELBO / N of a minibatch with its gradient: `FusedObjective` by hand (no autograd graph),
`GpytorchObjective` through gpytorch's VariationalELBO and autograd (the reference). Both expose the parameters as
views into one flat tensor (`FlatParameters`) for FlatAdam. Why by hand: see the musel_ros.model docstring."""
from __future__ import annotations

import functools
import math
from typing import NamedTuple

import gpytorch
import torch
from linear_operator.utils.errors import NotPSDError

from musel_ros.model.gp import DTYPE, EffectGP

CHOLESKY_DTYPE = torch.float64        # K_zz is factorised and inverted in double precision (gpytorch factorises
                                      # in double too)
LOG_2PI = math.log(2.0 * math.pi)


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
