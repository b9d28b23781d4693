"""The exact-GP family against independent paths: gpytorch's kernels and marginal likelihood, a direct scipy
Cholesky solve, finite differences, scikit-learn's GaussianProcessRegressor, and the kernel itself for the random
Fourier features."""
from __future__ import annotations

import math
import warnings

import gpytorch
import numpy as np
import pytest
import scipy.linalg
import torch

from musel_ros.model import families
from musel_ros.model.config import ModelConfig
from musel_ros.model.exact_gp import ExactGPModel
from musel_ros.model.stationary import covariance, fourier_basis, fourier_features
from musel_ros.task import ANGLE, LINEAR, EffectDimension, InputDimension, TaskSpace

SPACE = TaskSpace(inputs=(InputDimension("q", "rad", ANGLE, -1.5, 1.5), InputDimension("u", "m", LINEAR, 0.0, 2.0)),
                  effects=(EffectDimension("a", "m", scale=1.0), EffectDimension("b", "s", scale=0.5)))


def effects_of(raw: np.ndarray) -> np.ndarray:
    q, u = raw.T
    return np.column_stack([np.sin(2 * q) * u, 0.3 * np.cos(q + u) + 0.1 * u ** 2])


def data(n: int, seed: int) -> tuple[np.ndarray, np.ndarray]:
    raw = SPACE.sample(n, np.random.default_rng(seed))
    return raw, effects_of(raw)


def gpytorch_kernel(kernel: str, lengthscale: np.ndarray, outputscale: float) -> gpytorch.kernels.Kernel:
    base = gpytorch.kernels.MaternKernel(nu=2.5, ard_num_dims=len(lengthscale)) if kernel == "matern52" else \
        gpytorch.kernels.RBFKernel(ard_num_dims=len(lengthscale))
    scaled = gpytorch.kernels.ScaleKernel(base).double()
    scaled.base_kernel.lengthscale = torch.tensor(lengthscale, dtype=torch.float64)
    scaled.outputscale = torch.tensor(outputscale, dtype=torch.float64)
    return scaled


@pytest.mark.parametrize("kernel", ["matern52", "rbf"])
def test_kernel_equals_gpytorchs(kernel):
    x = torch.from_numpy(SPACE.encode(data(30, 1)[0]))
    lengthscale = np.array([[0.7, 1.3, 0.4]])
    ours = covariance(kernel, x, None, torch.from_numpy(lengthscale), torch.tensor([2.5], dtype=torch.float64))[0]
    with torch.no_grad():
        theirs = gpytorch_kernel(kernel, lengthscale[0], 2.5)(x).to_dense()
    assert torch.allclose(ours, theirs, rtol=0, atol=1e-12)


@pytest.mark.parametrize("kernel", ["matern52", "rbf"])
def test_posterior_after_block_updates_equals_a_direct_cholesky_solve(kernel):
    """Fixed hyperparameters; the posterior grown over three rounds by block updates of its factor equals scipy's
    solve of the whole system (mean and variance to 1e-8)."""
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp", kernel=kernel, refit_growth=1e9))
    raw, effects = data(45, 2)
    lengthscale, outputscale, noise = np.array([[0.6, 0.9, 0.5], [1.1, 0.8, 0.7]]), np.array([1.7, 0.4]), \
        np.array([1e-3, 2e-4])
    model.add(raw[:15], effects[:15])
    model.train_round()
    model.set_hyperparameters(lengthscale, outputscale, noise)
    for chunk in (slice(15, 30), slice(30, 45)):
        model.add(raw[chunk], effects[chunk])
        model.train_round()
    test = SPACE.sample(25, np.random.default_rng(3))
    prediction = model.predict(test)
    x, xs = SPACE.encode(raw), SPACE.encode(test)
    for e, scale in enumerate(model.scales.scale):
        k = gpytorch_kernel(kernel, lengthscale[e], outputscale[e])
        with torch.no_grad():
            gram = k(torch.from_numpy(x)).to_dense().numpy()
            cross = k(torch.from_numpy(x), torch.from_numpy(xs)).to_dense().numpy()
        y = effects[:, e] / scale
        factor = scipy.linalg.cho_factor(gram + noise[e] * np.eye(len(x)), lower=True)
        mean = y.mean() + cross.T @ scipy.linalg.cho_solve(factor, y - y.mean())
        variance = outputscale[e] - np.einsum("ij,ij->j", cross, scipy.linalg.cho_solve(factor, cross)) + noise[e]
        assert np.allclose(prediction.mean[:, e], mean * scale, rtol=0, atol=1e-8 * scale)
        assert np.allclose(prediction.std[:, e] ** 2, variance * scale ** 2, rtol=0, atol=1e-8 * scale ** 2)


def test_training_errors_equal_the_prediction_at_the_training_inputs():
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp"))
    raw, effects = data(40, 4)
    model.add(raw, effects)
    model.train_round()
    direct = np.linalg.norm(model.predict(raw).mean - effects, axis=1)
    assert np.allclose(model.training_errors(), direct, rtol=1e-6, atol=1e-12)


def test_objective_equals_gpytorchs_marginal_likelihood_and_its_gradient_finite_differences():
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp"))
    raw_inputs, effects = data(35, 5)
    model.add(raw_inputs, effects)
    x = model._data.model_inputs[:35]
    y, _ = model._targets(slice(0, 35))
    params = torch.log(torch.tensor([0.5, 1.2, 0.8, 0.9, 0.6, 1.4, 1.3, 0.7, 2e-3, 5e-3], dtype=torch.float64))
    total, grad, each = model._objective(params, x, y)
    lengthscale, outputscale, noise = (t.numpy() for t in model.hyperparameters(params))
    for e in range(2):
        likelihood = gpytorch.likelihoods.GaussianLikelihood(
            noise_constraint=gpytorch.constraints.GreaterThan(1e-12)).double()
        likelihood.noise = torch.tensor(noise[e], dtype=torch.float64)

        class GP(gpytorch.models.ExactGP):
            def __init__(self):
                super().__init__(x, y[e], likelihood)
                self.covar_module = gpytorch_kernel("matern52", lengthscale[e], outputscale[e])

            def forward(self, inputs):
                return gpytorch.distributions.MultivariateNormal(torch.zeros(len(inputs), dtype=torch.float64),
                                                                 self.covar_module(inputs))

        gp = GP().double()
        with torch.no_grad(), gpytorch.settings.max_cholesky_size(10_000):
            log_likelihood = gpytorch.mlls.ExactMarginalLogLikelihood(likelihood, gp)(gp(x), y[e])
        assert float(each[e]) == pytest.approx(-float(log_likelihood), abs=1e-9)
    step = 1e-6
    for i in range(len(params)):
        up, down = params.clone(), params.clone()
        up[i] += step
        down[i] -= step
        numeric = (model._objective(up, x, y)[0] - model._objective(down, x, y)[0]) / (2 * step)
        assert float(grad[i]) == pytest.approx(numeric, rel=1e-5, abs=1e-7)


def test_fit_is_as_accurate_as_scikit_learns_gaussian_process():
    """On 80 samples of a smooth effect, the fitted GP's test RMSE is within 1.25x of scikit-learn's
    GaussianProcessRegressor (ARD RBF + WhiteKernel, normalize_y) on the same encoded inputs."""
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

    raw, effects = data(80, 6)
    test = SPACE.sample(500, np.random.default_rng(7))
    model = families.build(SPACE, ModelConfig(model="exact_gp"))
    model.add(raw, effects)
    model.train_round()
    ours = np.sqrt(np.mean((model.predict(test).mean - effects_of(test)) ** 2))
    kernel = ConstantKernel() * RBF(np.ones(SPACE.encoded_dim)) + WhiteKernel()
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")  # scikit-learn warns of hyperparameters at their bounds
        reference = GaussianProcessRegressor(kernel, normalize_y=True, random_state=0).fit(SPACE.encode(raw), effects)
    theirs = np.sqrt(np.mean((reference.predict(SPACE.encode(test)) - effects_of(test)) ** 2))
    assert ours <= 1.25 * theirs


def test_duplicate_inputs_and_constant_effects_train_and_predict():
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp"))
    row = np.array([[0.3, 1.0]])
    for _ in range(4):
        model.add(np.repeat(row, 3, axis=0), np.zeros((3, 2)))
        result = model.train_round()
        assert math.isfinite(result.loss)
    prediction = model.predict(SPACE.sample(10, np.random.default_rng(8)))
    assert np.all(np.isfinite(prediction.mean)) and np.all(prediction.std > 0)
    assert np.allclose(prediction.mean, 0.0, atol=1e-9)


def test_fourier_features_approximate_the_fitted_kernel():
    """phi(x) . phi(x') -> sum_e s_e k_e(x, x') (Rahimi & Recht): with 20000 features per effect the Gram matrix is
    within 0.05 of the kernels' sum (MC error ~ sqrt(2 / F) s)."""
    x = SPACE.encode(data(12, 9)[0])
    lengthscale, outputscale = np.array([[0.5, 0.8, 0.3], [1.0, 0.6, 0.9]]), np.array([1.0, 0.5])
    for kernel in ("matern52", "rbf"):
        basis = fourier_basis(kernel, 20_000, 3, 2, np.random.default_rng(0))
        phi = fourier_features(x, basis, lengthscale, outputscale)
        exact = covariance(kernel, torch.from_numpy(x), None, torch.from_numpy(lengthscale),
                           torch.from_numpy(outputscale)).sum(0).numpy()
        assert np.abs(phi @ phi.T - exact).max() < 0.05


def test_checkpoint_round_trip_predicts_and_continues_identically(tmp_path):
    for family in ("exact_gp", "auto"):
        settings = {"auto_every": 2, "auto_min_scored": 2} if family == "auto" else {}
        model = families.build(SPACE, ModelConfig(model=family, **settings))
        raw, effects = data(30, 10)
        for chunk in range(3):
            model.add(raw[10 * chunk:10 * chunk + 10], effects[10 * chunk:10 * chunk + 10])
            model.train_round()
        path = tmp_path / f"{family}.ckpt"
        model.save(path)
        loaded = families.load(path)
        assert type(loaded) is type(model)
        test = SPACE.sample(20, np.random.default_rng(11))
        assert np.array_equal(loaded.predict(test).mean, model.predict(test).mean)
        more, more_effects = data(8, 12)
        for m in (model, loaded):
            m.add(more, more_effects)
            m.train_round()
        assert np.array_equal(loaded.predict(test).std, model.predict(test).std)
        assert np.array_equal(loaded.training_errors(), model.training_errors())


def test_above_exact_max_samples_the_gp_conditions_on_the_latest_ones():
    """A run never outgrows the exact GP: past exact_max_samples it conditions on the latest samples (and the
    errors of the older ones are predictions)."""
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp", exact_max_samples=20))
    raw, effects = data(30, 13)
    model.add(raw, effects)
    assert model.train_round().samples_trained == 20
    latest = ExactGPModel(SPACE, ModelConfig(model="exact_gp"))
    latest.add(raw[10:], effects[10:])
    latest.train_round()
    test = SPACE.sample(10, np.random.default_rng(14))
    assert np.array_equal(model.predict(test).mean, latest.predict(test).mean)
    errors = model.training_errors()
    assert len(errors) == 30
    assert np.allclose(errors[:10], np.linalg.norm(latest.predict(raw[:10]).mean - effects[:10], axis=1))
