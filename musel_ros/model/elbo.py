"""The SVDKL objective, -ELBO / N of a minibatch with its gradient, for R models at once: `FusedObjective` by hand (no
autograd graph), `GpytorchObjective` through gpytorch's VariationalELBO and autograd (the reference, R = 1). Both
expose the parameters as rows of one R x P tensor (`FlatParameters`) for FlatAdam. Why by hand: see the
musel_ros.model docstring; why R models: one computation pays the per-operation overhead once for a lockstep group
(musel_ros.model.batch), and a single model is the group of one, so both run exactly the same operations."""
from __future__ import annotations

import functools
import math
from typing import NamedTuple, Sequence

import gpytorch
import torch
from linear_operator.utils.errors import NotPSDError

from musel_ros.model import elementwise
from musel_ros.model.gp import DTYPE, EffectGP

CHOLESKY_DTYPE = torch.float64        # K_zz is factorised and inverted in double precision (gpytorch factorises
                                      # in double too)
LOG_2PI = math.log(2.0 * math.pi)


class FlatParameters:
    """The parameters of R models as the rows of one R x P tensor, with an R x P gradient buffer, so that Adam updates
    one tensor per step instead of one per parameter and per model. Every module parameter of model r becomes a view
    of row r (its value is copied in first), so gpytorch's state_dict and load_state_dict read and write the rows."""

    def __init__(self, parameter_lists: Sequence[Sequence[torch.nn.Parameter]]):
        first = parameter_lists[0]
        self.shapes = [p.shape for p in first]
        self.sizes = [p.numel() for p in first]
        self.offsets = [sum(self.sizes[:i]) for i in range(len(first))]
        for parameters in parameter_lists:
            if [p.shape for p in parameters] != self.shapes:
                raise ValueError("models of one group must have the same parameter shapes (the same sizes)")
        self.values = torch.stack([torch.cat([p.detach().reshape(-1) for p in ps]) for ps in parameter_lists])
        self.gradient = torch.zeros_like(self.values)
        for row, parameters in enumerate(parameter_lists):
            for p, view in zip(parameters, self.row_views(self.values, row)):
                p.data = view

    @property
    def runs(self) -> int:
        return self.values.shape[0]

    def views(self, tensor: torch.Tensor) -> list[torch.Tensor]:
        """Every parameter of every row of an R' x P tensor, as R' x shape views."""
        rows = tensor.shape[0]
        return [tensor[:, o:o + n].view(rows, *s) for o, n, s in zip(self.offsets, self.sizes, self.shapes)]

    def row_views(self, tensor: torch.Tensor, row: int) -> list[torch.Tensor]:
        """Every parameter of one row, as views in the modules' shapes."""
        return [tensor[row, o:o + n].view(s) for o, n, s in zip(self.offsets, self.sizes, self.shapes)]


class _Posterior(NamedTuple):
    """Whitened-SVGP q(f) at B features for each of the T outputs of R models (G = R T), with the intermediates of
    its gradient."""

    points: torch.Tensor            # G x (M+B) x D  [Z; z] / lengthscale
    kernel: torch.Tensor            # G x M x (M+B)  K(Z, [Z; z]) without jitter
    inv_chol: torch.Tensor          # G x M x M      L^-1, L L^T = K_zz + jitter I
    interp: torch.Tensor            # G x M x B      A = L^-1 K_zx
    coefficients: torch.Tensor      # G x M x (1+M)  [m | L_S]: whitened variational mean and covariance factor
    projected: torch.Tensor         # G x (1+M) x B  [m | L_S]^T A: row 0 is A^T m, the others L_S^T A
    mean: torch.Tensor              # G x B          c + A^T m
    variance: torch.Tensor          # G x B          k(z,z) + jitter - diag(A^T A) + diag(A^T S A)
    failed: list[bool]              # R: K_zz + jitter I was not positive definite (that model's numbers are void)


class _Parameters(NamedTuple):
    """R models' parameters as views of an R x P tensor (writing into them writes into it)."""

    layers: list[tuple[torch.Tensor, torch.Tensor, torch.Tensor]]  # (weight, weight^T, bias) per layer, R x ...
    inducing: torch.Tensor              # R x T x M x D
    variational_mean: torch.Tensor      # R x T x M
    variational_chol: torch.Tensor      # R x T x M x M
    constant: torch.Tensor              # R x T
    raw_hyper: torch.Tensor             # R x 3T  [raw lengthscale | raw outputscale | raw noise]


@functools.cache
def _identity(size: int) -> torch.Tensor:
    """size x size identity in CHOLESKY_DTYPE (cached: it is read, never written)."""
    return torch.eye(size, dtype=CHOLESKY_DTYPE)


def _jitter_tensors(jitters: Sequence[float], n_outputs: int) -> tuple[torch.Tensor, torch.Tensor]:
    """Per-model jitters as G x 1 columns, in double (for K_zz) and in DTYPE (for k(z,z))."""
    double = torch.tensor(jitters, dtype=CHOLESKY_DTYPE).repeat_interleave(n_outputs).unsqueeze(-1)
    return double, double.to(DTYPE)


def _rbf(a: torch.Tensor, sq_a: torch.Tensor, b: torch.Tensor, sq_b: torch.Tensor, outputscale) -> torch.Tensor:
    """G x A x B RBF kernel s exp(-d^2 / 2) between scaled points a and b (their squared norms given), with the
    exponent -|a|^2 / 2 - |b|^2 / 2 + a.b. (Not clamped to <= 0 as gpytorch clamps d^2 >= 0: rounding can only lift
    k a hair above its scale at coinciding points.)"""
    exponent = torch.baddbmm(sq_a[:, :, None] + sq_b[:, None, :], a, b.mT, beta=-0.5)
    return elementwise.exp_(exponent).mul_(outputscale.view(-1, 1, 1))


def _posterior(features, params: _Parameters, inv_lengthscale, outputscale, jitters: Sequence[float]) -> _Posterior:
    """q(f(z)) = N(c + A^T m, k(z,z) - A^T A + A^T S A) with A = L^-1 K_zx, S = L_S L_S^T (whitened SVGP, Hensman et
    al. 2015), as gpytorch's VariationalStrategy computes it, its jitter on k(z,z) included, for R models at once
    (features R x B x D; the hyperparameters G). L is factorised and inverted in double precision (gpytorch also
    factorises in double); A = L^-1 K_zx is then a matrix product. A model whose K_zz + jitter I is not positive
    definite is flagged in `failed`, not raised, so that the other models of a group go on."""
    runs, n_outputs, n_inducing, dim = params.inducing.shape
    batch, n_groups = features.shape[1], runs * n_outputs
    points = torch.cat([params.inducing, features.unsqueeze(1).expand(-1, n_outputs, -1, -1)], dim=2)
    points = points.view(n_groups, n_inducing + batch, dim).mul_(inv_lengthscale.view(-1, 1, 1))
    sq_norms = points.square().sum(-1)
    kernel = _rbf(points[:, :n_inducing], sq_norms[:, :n_inducing], points, sq_norms, outputscale)
    jitter_double, jitter_single = _jitter_tensors(jitters, n_outputs)
    kzz = kernel[:, :, :n_inducing].to(CHOLESKY_DTYPE)
    kzz.diagonal(dim1=-2, dim2=-1).add_(jitter_double)
    chol, info = torch.linalg.cholesky_ex(kzz)
    failed = (info.view(runs, n_outputs) != 0).any(-1).tolist()
    inv_chol = torch.linalg.solve_triangular(chol, _identity(n_inducing), upper=False).to(features.dtype)
    interp = torch.bmm(inv_chol, kernel[:, :, n_inducing:])
    coefficients = torch.cat([params.variational_mean.unsqueeze(-1), params.variational_chol.tril()], dim=-1)
    coefficients = coefficients.view(n_groups, n_inducing, n_inducing + 1)
    projected = torch.bmm(coefficients.mT, interp)
    mean = projected[:, 0] + params.constant.reshape(-1, 1)
    variance = (projected[:, 1:].square() - interp.square()).sum(-2).add_(outputscale.unsqueeze(-1) + jitter_single)
    return _Posterior(points, kernel, inv_chol, interp, coefficients, projected, mean, variance, failed)


class FusedObjective:
    """-ELBO / N of a minibatch and its gradient, by hand, for the SVDKL modules of R models (no autograd graph).

    The quantity, per model, is gpytorch's VariationalELBO for this model:
        -(1/B) sum_b sum_t E_q[log N(y_bt | f_t(z_b), noise_t)] + sum_t KL(q(u_t) || N(0, I)) / N,
    with the closed-form Gaussian expectation E_q[log N(y | f, s2)] = -0.5 (log 2 pi s2 + ((y - mu)^2 + var) / s2)
    and KL = 0.5 (tr S + m^T m - M - log det S). The backward pass goes through the likelihood, the whitened
    predictive, A = L^-1 K_zx, the Cholesky (torch's cholesky_backward formula), the RBF kernel, the softplus
    constraints and the MLP. Each model's parameters are one row of `flat`, the three softplus-constrained
    hyperparameter vectors (lengthscale, outputscale, noise) last, so that they are transformed as one block.
    Every operation is batched over the models (a leading R, or G = R T for the per-output GPs): R models cost
    about the per-operation overhead of one.
    """

    def __init__(self, modules: Sequence[tuple[torch.nn.Sequential, EffectGP,
                                               gpytorch.likelihoods.MultitaskGaussianLikelihood]]):
        self.parameter_lists, bounds = [], None
        for features, gp, likelihood in modules:
            linears = [layer for layer in features if isinstance(layer, torch.nn.Linear)]
            kernel = gp.covar_module
            constrained = [  # (raw parameter, its constraint): value = softplus(raw) + lower bound
                (kernel.base_kernel.raw_lengthscale, kernel.base_kernel.raw_lengthscale_constraint),
                (kernel.raw_outputscale, kernel.raw_outputscale_constraint),
                (likelihood.raw_task_noises, likelihood.raw_task_noises_constraint)]
            self.parameter_lists.append([p for layer in linears for p in (layer.weight, layer.bias)] + [
                gp.inducing_points, gp.q_u.variational_mean, gp.q_u.chol_variational_covar,
                gp.mean_module.raw_constant, *(raw for raw, _ in constrained)])
            bounds = torch.cat([constraint.lower_bound.expand(raw.numel()).to(DTYPE) for raw, constraint in constrained])
        self.flat = FlatParameters(self.parameter_lists)
        self._n_layers = len(linears)
        self._n_outputs = len(likelihood.raw_task_noises)
        self._hyper_lower_bounds = bounds
        # Views of the values and the gradient, built once: both tensors are only ever updated in place.
        self._values = self._parameters(self.flat.values)
        self._gradients = self._parameters(self.flat.gradient)

    def _parameters(self, values: torch.Tensor) -> _Parameters:
        """Batched views of an R' x P tensor laid out as `flat` (the values, or a gradient of the same layout)."""
        views, n = self.flat.views(values), 2 * self._n_layers
        layers = [(w, w.mT, b) for w, b in zip(views[0:n:2], views[1:n:2])]
        return _Parameters(layers, *views[n:n + 4], values[:, self.flat.offsets[-3]:])

    def _hyperparameters(self, raw_hyper: torch.Tensor) -> list[torch.Tensor]:
        """lengthscale, outputscale, noise variance, each G (R' T): the softplus constraints applied."""
        values = torch.nn.functional.softplus(raw_hyper).add_(self._hyper_lower_bounds)
        return [v.reshape(-1) for v in values.view(len(raw_hyper), 3, -1).unbind(1)]

    @staticmethod
    def _mlp(params: _Parameters, inputs: torch.Tensor) -> list[torch.Tensor]:
        """The input of every linear layer, then the features (R x B x ...)."""
        activations = [inputs]
        for i, (_, weight_t, bias) in enumerate(params.layers):
            out = torch.baddbmm(bias.unsqueeze(1), activations[-1], weight_t)
            activations.append(out.clamp_min_(0.0) if i < len(params.layers) - 1 else out)
        return activations

    @torch.inference_mode()
    def predictive(self, inputs: torch.Tensor, jitters: Sequence[float], rows: Sequence[int] | None = None
                   ) -> tuple[torch.Tensor, torch.Tensor, list[bool]]:
        """R' x N x T predictive mean and variance of y (latent variance + noise) at R' x N model inputs, for the
        models `rows` (default: all), and which of them had a K_zz that was not positive definite."""
        values = self.flat.values if rows is None else self.flat.values[list(rows)]
        params = self._values if rows is None else self._parameters(values)
        lengthscale, outputscale, noise = self._hyperparameters(params.raw_hyper)
        post = _posterior(self._mlp(params, inputs)[-1], params, lengthscale.reciprocal(), outputscale, jitters)
        runs, n_outputs = len(values), self._n_outputs
        mean = post.mean.view(runs, n_outputs, -1).mT
        variance = (post.variance + noise.unsqueeze(-1)).view(runs, n_outputs, -1).mT
        return mean, variance, post.failed

    @torch.inference_mode()
    def joint_covariance(self, inputs: torch.Tensor, jitters: Sequence[float], rows: Sequence[int]
                         ) -> tuple[torch.Tensor, torch.Tensor, list[bool]]:
        """R' x T x N x N latent covariance of q(f) at R' x N model inputs, k(x, x') - a(x)^T a(x') + a(x)^T S a(x')
        with a = L^-1 k(Z, x) (its diagonal: the variance `predictive` gives, without the noise), for the models
        `rows`; their R' x T noise variances; and which had a K_zz that was not positive definite."""
        params = self._parameters(self.flat.values[list(rows)])
        lengthscale, outputscale, noise = self._hyperparameters(params.raw_hyper)
        post = _posterior(self._mlp(params, inputs)[-1], params, lengthscale.reciprocal(), outputscale, jitters)
        points = post.points[:, post.interp.shape[1]:]                                  # G x N x D, scaled
        sq_norms = points.square().sum(-1)
        kernel = _rbf(points, sq_norms, points, sq_norms, outputscale)
        kernel.diagonal(dim1=-2, dim2=-1).add_(_jitter_tensors(jitters, self._n_outputs)[1])
        factor = post.projected[:, 1:]                                                  # L_S^T A
        covariance = kernel.sub_(post.interp.mT @ post.interp).add_(factor.mT @ factor)
        runs, n = len(rows), inputs.shape[1]
        return covariance.view(runs, self._n_outputs, n, n), noise.view(runs, self._n_outputs), post.failed

    @torch.inference_mode()  # no autograd bookkeeping at all: ~10% less overhead per operation
    def loss_and_gradient(self, inputs, targets, num_data: int, jitters: Sequence[float]
                          ) -> tuple[list[float], list[bool]]:
        """-ELBO / N of a minibatch per model, inputs R x B x 4 and targets R x T x B (scaled effects, a row per
        output), and which models had a K_zz that was not positive definite (their loss and gradient are void);
        writes the gradients into `flat.gradient`."""
        params, grads = self._values, self._gradients
        runs, batch = inputs.shape[:2]
        n_outputs = self._n_outputs
        lengthscale, outputscale, noise = self._hyperparameters(params.raw_hyper)
        inv_lengthscale = lengthscale.reciprocal()
        activations = self._mlp(params, inputs)
        post = _posterior(activations[-1], params, inv_lengthscale, outputscale, jitters)
        coefficients, points, interp, inv_chol = post.coefficients, post.points, post.interp, post.inv_chol
        n_inducing = coefficients.shape[-2]
        chol_s_diag = coefficients[:, :, 1:].diagonal(dim1=-2, dim2=-1)
        residual = targets.reshape(runs * n_outputs, batch) - post.mean                  # G x B
        sq_error = (residual.square() + post.variance).sum(-1)                           # G
        weight = noise.reciprocal().div_(batch)                   # 1 / (B noise): d loss / d var_gb = weight_g / 2
        scaled_error = sq_error * weight
        nll_sums, coefficients_sq, log_dets = torch.stack([
            (scaled_error + elementwise.log(noise)).view(runs, -1).sum(-1),
            coefficients.reshape(runs, -1).square().sum(-1),
            elementwise.log(chol_s_diag.abs()).view(runs, -1).sum(-1)]).tolist()
        losses = [0.5 * (nll + n_outputs * LOG_2PI) + (0.5 * (sq - n_outputs * n_inducing) - log_det) / num_data
                  for nll, sq, log_det in zip(nll_sums, coefficients_sq, log_dets)]

        # Likelihood -> noise, and the predictive mean and variance through P = [m | L_S]^T A.
        weight_column = weight.view(-1, 1, 1)
        neg_weight_column = weight_column.neg()
        grad_projected = post.projected * weight_column                 # the variance holds sum_k (L_S^T A)_kb^2
        torch.mul(residual, neg_weight_column[:, 0], out=grad_projected[:, 0])  # row 0 is the mean: -(y - mu) w
        grads.constant.copy_(grad_projected[:, 0].sum(-1).view(runs, n_outputs))
        # Variational parameters [m | L_S]: predictive terms + KL / N.
        grad_coefficients = torch.baddbmm(coefficients, interp, grad_projected.mT, beta=1.0 / num_data)
        grads.variational_mean.copy_(grad_coefficients[:, :, 0].view(runs, n_outputs, n_inducing))
        grad_chol_s = grad_coefficients[:, :, 1:].tril()
        grad_chol_s.diagonal(dim1=-2, dim2=-1).sub_(chol_s_diag.reciprocal(), alpha=1.0 / num_data)
        grads.variational_chol.copy_(grad_chol_s.view(grads.variational_chol.shape))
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
        grads.inducing.copy_(grad_points[:, :n_inducing].view(grads.inducing.shape))
        grad_features = grad_points[:, n_inducing:].view(runs, n_outputs, batch, -1).sum(1)
        # Softplus constraints: d softplus(r) / dr = sigmoid(r).
        grad_noise = half_inv_noise.mul_(1.0 - scaled_error)
        grad_hyper = torch.stack([g.view(runs, n_outputs) for g in (grad_lengthscale, grad_outputscale, grad_noise)],
                                 dim=1).view(runs, -1)
        grads.raw_hyper.copy_(grad_hyper.mul_(torch.sigmoid(params.raw_hyper)))
        # MLP, last layer first; a hidden layer's input is a ReLU output, so gradient flows where it is positive.
        grad_out = grad_features
        for i in reversed(range(len(params.layers))):
            layer_input = activations[i]
            grad_weight, _, grad_bias = grads.layers[i]
            grad_weight.copy_(torch.bmm(grad_out.mT, layer_input))
            grad_bias.copy_(grad_out.sum(1))
            if i > 0:
                grad_out = torch.ops.aten.threshold_backward(torch.bmm(grad_out, params.layers[i][0]), layer_input,
                                                             0.0)
        return losses, post.failed


class GpytorchObjective:
    """The same -ELBO / N through gpytorch's VariationalELBO and autograd, for one model (R = 1): the reference for
    FusedObjective, with its interface."""

    def __init__(self, modules):
        if len(modules) != 1:
            raise ValueError("the gpytorch objective trains one model; groups need elbo=fused")
        (self._features, self._gp, self._likelihood), = modules
        self._elbo = gpytorch.mlls.VariationalELBO(self._likelihood, self._gp, num_data=1)
        self.parameter_lists = [[*self._features.parameters(), *self._gp.parameters(),
                                 *self._likelihood.parameters()]]
        self.flat = FlatParameters(self.parameter_lists)

    def predictive(self, inputs: torch.Tensor, jitters: Sequence[float], rows: Sequence[int] | None = None
                   ) -> tuple[torch.Tensor, torch.Tensor, list[bool]]:
        self._gp.eval()  # eval mode caches K_zz's Cholesky; going back to train mode clears that cache
        try:
            with torch.no_grad(), gpytorch.settings.variational_cholesky_jitter(float_value=jitters[0],
                                                                                double_value=jitters[0]):
                predictive = self._likelihood(self._gp(self._features(inputs[0])))
                return predictive.mean.unsqueeze(0), predictive.variance.unsqueeze(0), [False]
        except NotPSDError:
            void = inputs.new_full((1, len(inputs[0]), self._likelihood.num_tasks), math.nan)
            return void, void.clone(), [True]
        finally:
            self._gp.train()

    def joint_covariance(self, inputs: torch.Tensor, jitters: Sequence[float], rows: Sequence[int]
                         ) -> tuple[torch.Tensor, torch.Tensor, list[bool]]:
        """FusedObjective.joint_covariance through gpytorch's own VariationalStrategy (its covariance matrix)."""
        strategy = self._gp.variational_strategy.base_variational_strategy
        self._gp.eval()
        try:
            with torch.no_grad(), gpytorch.settings.variational_cholesky_jitter(float_value=jitters[0],
                                                                                double_value=jitters[0]):
                latent = strategy(self._features(inputs[0])).covariance_matrix
            return latent.unsqueeze(0), self._likelihood.task_noises.detach().unsqueeze(0), [False]
        except NotPSDError:
            void = inputs.new_full((1, self._likelihood.num_tasks, len(inputs[0]), len(inputs[0])), math.nan)
            return void, void[:, :, 0, 0].clone(), [True]
        finally:
            self._gp.train()

    def loss_and_gradient(self, inputs, targets, num_data: int, jitters: Sequence[float]
                          ) -> tuple[list[float], list[bool]]:
        self._elbo.num_data = num_data
        parameters = self.parameter_lists[0]
        try:
            with gpytorch.settings.variational_cholesky_jitter(float_value=jitters[0], double_value=jitters[0]):
                loss = -self._elbo(self._gp(self._features(inputs[0])), targets[0].mT)
        except NotPSDError:
            return [math.nan], [True]
        for out, grad in zip(self.flat.row_views(self.flat.gradient, 0), torch.autograd.grad(loss, parameters)):
            out.copy_(grad)
        return [loss.item()], [False]


OBJECTIVES = {"fused": FusedObjective, "gpytorch": GpytorchObjective}
