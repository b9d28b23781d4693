"""IVR and EPIG (musel_ros.selection.prediction_oriented) against independent paths: BoTorch's
qNegIntegratedPosteriorVariance on the same GP and reference points, the Monte Carlo estimator of the EPIG paper,
the exact GP refitted with the picks among its data (for a batch's conditioning), and every family's joint
covariance against its own predictive variance."""
from __future__ import annotations

import gpytorch
import numpy as np
import pytest
import torch
from botorch.acquisition.active_learning import qNegIntegratedPosteriorVariance
from botorch.models import SingleTaskGP
from scipy.stats import norm

from musel_ros.model import families
from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel
from musel_ros.model.exact_gp import ExactGPModel
from musel_ros.run.in_process import InProcessBackend
from musel_ros.selection.prediction_oriented import (Conditioning, blocks, epig_scores, ivr_scores,
                                                     prediction_oriented)
from musel_ros.selection.selector import Selector
from musel_ros.selection.config import SelectorConfig
from musel_ros.task import ANGLE, LINEAR, EffectDimension, InputDimension, TaskSpace
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

SPACE = TaskSpace(inputs=(InputDimension("q", "rad", ANGLE, -1.5, 1.5), InputDimension("u", "m", LINEAR, 0.0, 2.0)),
                  effects=(EffectDimension("a", "m", scale=1.0), EffectDimension("b", "s", scale=0.5)))
LENGTHSCALE = np.array([[0.6, 0.9, 0.5], [1.1, 0.8, 0.7]])  # per effect, over the encoded (sin q, cos q, u)
OUTPUTSCALE, NOISE = np.array([1.7, 0.4]), np.array([0.05, 0.02])  # scaled units


def effects_of(raw: np.ndarray) -> np.ndarray:
    q, u = raw.T
    return np.column_stack([np.sin(2 * q) * u, 0.3 * np.cos(q + u) + 0.1 * u ** 2])


def fixed_exact_gp(n: int = 25, seed: int = 3) -> ExactGPModel:
    model = ExactGPModel(SPACE, ModelConfig(model="exact_gp", kernel="rbf", refit_growth=1e9))
    raw = SPACE.sample(n, np.random.default_rng(seed))
    model.add(raw, effects_of(raw))
    model.set_hyperparameters(LENGTHSCALE, OUTPUTSCALE, NOISE)
    return model


def botorch_gp(model: ExactGPModel, output: int) -> SingleTaskGP:
    """BoTorch's GP of one effect with the exact GP's fixed hyperparameters, on the same encoded data."""
    x = model.encoded(model.inputs)
    y = torch.from_numpy(model.effects[:, output:output + 1] / model.scales.scale[output])
    kernel = gpytorch.kernels.ScaleKernel(gpytorch.kernels.RBFKernel(ard_num_dims=x.shape[1])).double()
    gp = SingleTaskGP(x, y, covar_module=kernel, outcome_transform=None).double()
    lengthscale, outputscale, noise = model.hyperparameters()
    kernel.base_kernel.lengthscale = lengthscale[output].unsqueeze(0)
    kernel.outputscale = outputscale[output]
    gp.likelihood.noise = noise[output].reshape(1)
    return gp.eval()


def test_ivr_is_botorchs_integrated_posterior_variance_reduction_on_the_same_gp():
    """IVR(x) = sum_e scale_e^2 (mean var_e(x*) now + qNIPV_e(x)): BoTorch's fantasy model after an observation at
    x, integrated over the same reference points, per effect in the exact GP's scaled units."""
    model = fixed_exact_gp()
    rng = np.random.default_rng(8)
    candidates, reference = SPACE.sample(40, rng), SPACE.sample(30, rng)
    joint = model.joint_covariance(np.concatenate([candidates, reference]))
    ours = ivr_scores(joint.latent, joint.noise, len(candidates))
    theirs = np.zeros(len(candidates))
    for output, scale in enumerate(model.scales.scale):
        gp = botorch_gp(model, output)
        mc_points = model.encoded(reference)
        with torch.no_grad():
            now = gp.posterior(mc_points).variance.mean().item()
            after = qNegIntegratedPosteriorVariance(gp, mc_points=mc_points)(model.encoded(candidates).unsqueeze(1))
        theirs += scale ** 2 * (now + after.numpy())
    np.testing.assert_allclose(ours, theirs, rtol=1e-6, atol=1e-12)
    assert list(np.argsort(ours)) == list(np.argsort(theirs))


def mc_mutual_information(covariance: np.ndarray, noise: np.ndarray, rng: np.random.Generator,
                          n_outer: int = 1500, n_inner: int = 2000) -> tuple[float, float]:
    """I(y; y*) for y, y* the noisy values of E independent latent pairs (E x 2 x 2 covariances), by the EPIG paper's
    estimator (Bickford Smith et al. 2023, Eq. 6): p(y, y*) and p(y), p(y*) as averages over posterior samples of
    f, at (y, y*) drawn from the model. Returns the estimate and its standard error."""
    log_ratio = np.zeros(n_outer)
    for cov, s2 in zip(covariance, noise):
        std = np.sqrt(s2)
        outer = rng.multivariate_normal(np.zeros(2), cov, n_outer) + rng.normal(0, std, (n_outer, 2))
        inner = rng.multivariate_normal(np.zeros(2), cov, n_inner)
        dens_y = norm.pdf(outer[:, None, 0], inner[None, :, 0], std)        # n_outer x n_inner
        dens_star = norm.pdf(outer[:, None, 1], inner[None, :, 1], std)
        log_ratio += np.log((dens_y * dens_star).mean(1)) - np.log(dens_y.mean(1)) - np.log(dens_star.mean(1))
    return log_ratio.mean(), log_ratio.std(ddof=1) / np.sqrt(n_outer)


def test_epig_closed_form_equals_the_monte_carlo_estimate_within_its_error_bars():
    model = fixed_exact_gp(n=8)
    rng = np.random.default_rng(4)
    candidates, reference = SPACE.sample(3, rng), SPACE.sample(2, rng)
    joint = model.joint_covariance(np.concatenate([candidates, reference]))
    closed = epig_scores(joint.latent, joint.noise, len(candidates))
    for c in range(len(candidates)):
        estimates = []
        for r in range(len(reference)):
            pair = np.ix_(range(2), [c, len(candidates) + r], [c, len(candidates) + r])
            estimates.append(mc_mutual_information(joint.latent[pair], joint.noise, rng))
        value, error = np.mean([e for e, _ in estimates]), np.sqrt(np.sum([s ** 2 for _, s in estimates])) / 2
        assert closed[c] > 0.05  # informative pairs, not a trivial zero
        assert abs(closed[c] - value) < 4 * error + 0.01 * closed[c], (c, closed[c], value, error)


def test_conditioning_on_picks_is_the_gp_with_those_inputs_among_its_data():
    """A batch's next pick is scored under the posterior after the earlier ones: the incremental updates equal the
    exact GP's covariance with the picks added to its training set (any labels: the covariance does not depend on
    them)."""
    model = fixed_exact_gp()
    rng = np.random.default_rng(6)
    rows, n_candidates = SPACE.sample(20, rng), 12
    joint = model.joint_covariance(rows)
    posterior = Conditioning(joint.latent, joint.noise, n_candidates)
    for row in (7, 2, 7):  # the same input twice: two observations there
        posterior.observe(row)
    model.add(rows[[7, 2, 7]], np.array([[123.0, -4.0], [0.0, 1.0], [5.0, 5.0]]))
    model.set_hyperparameters(LENGTHSCALE, OUTPUTSCALE, NOISE)
    after = model.joint_covariance(rows)
    for ours, theirs in zip(posterior.blocks, blocks(after.latent, after.noise, n_candidates)):
        np.testing.assert_allclose(ours, theirs, rtol=0, atol=1e-9)


@pytest.mark.parametrize("strategy", ["ivr", "epig"])
def test_a_batch_is_the_first_pick_then_the_best_under_the_conditioned_posterior(strategy):
    model = fixed_exact_gp()
    rng = np.random.default_rng(9)
    candidates, reference = SPACE.sample(30, rng), SPACE.sample(25, rng)
    joint = model.joint_covariance(np.concatenate([candidates, reference]))
    picks, scores, initial = prediction_oriented(strategy, 3, joint.latent, joint.noise, len(candidates),
                                                 np.random.default_rng(0))
    assert picks[0] == np.argmax(initial) and scores[0] == initial.max() and len(set(picks)) == 3
    # The second pick, by the GP that holds the first among its data (hyperparameters fixed).
    model.add(candidates[picks[0]:picks[0] + 1], np.zeros((1, 2)))
    model.set_hyperparameters(LENGTHSCALE, OUTPUTSCALE, NOISE)
    after = model.joint_covariance(np.concatenate([candidates, reference]))
    again = prediction_oriented(strategy, 1, after.latent, after.noise, len(candidates), np.random.default_rng(0))[2]
    again[picks[0]] = -np.inf
    assert picks[1] == np.argmax(again) and scores[1] == pytest.approx(again.max(), rel=1e-8)
    assert scores[1] < scores[0]  # what the first pick told about the reference inputs is no longer news


@pytest.mark.parametrize("family", ["svdkl", "exact_gp", "auto"])
def test_every_familys_joint_covariance_has_its_predictive_variance_on_the_diagonal(family):
    """The joint covariance (the SVDKL's whitened SVGP, the exact GP's closed form, auto's from the model it
    serves) against each family's own predict: var f + noise = std^2 per effect; the matrix is symmetric and
    positive semi-definite."""
    space = WorldConfig().task_space()
    model = families.build(space, ModelConfig(model=family))
    raw = space.sample(40, np.random.default_rng(2))
    model.add(raw, np.column_stack([0.1 * np.cos(raw[:, 0]), 0.05 * raw[:, 2]]))
    model.train_round()
    rows = space.sample(50, np.random.default_rng(3))
    joint = model.joint_covariance(rows)
    variance = np.diagonal(joint.latent, axis1=1, axis2=2).T + joint.noise
    np.testing.assert_allclose(variance, model.predict(rows).std ** 2, rtol=2e-5)
    np.testing.assert_allclose(joint.latent, joint.latent.transpose(0, 2, 1), rtol=0, atol=1e-6 * joint.latent.max())
    assert np.linalg.eigvalsh(joint.latent).min() > -1e-6 * joint.latent.max()


def test_svdkl_joint_covariance_by_hand_is_gpytorchs():
    """The SVDKL's joint covariance (FusedObjective, by hand) against gpytorch's VariationalStrategy on the same
    parameters (a model with elbo=gpytorch: GpytorchObjective), float32 both."""
    space = WorldConfig().task_space()
    raw = space.sample(60, np.random.default_rng(4))
    effects = np.column_stack([0.1 * np.cos(raw[:, 0]), 0.05 * raw[:, 2]])
    fused, reference = (EffectModel(space, ModelConfig(elbo=elbo)) for elbo in ("fused", "gpytorch"))
    for model in (fused, reference):
        model.add(raw, effects)
    for _ in range(3):
        fused.train_round()
    for ours, theirs in zip(reference.modules(), fused.modules()):
        ours.load_state_dict(theirs.state_dict())
    rows = space.sample(80, np.random.default_rng(5))
    by_hand, through_gpytorch = fused.joint_covariance(rows), reference.joint_covariance(rows)
    np.testing.assert_allclose(by_hand.latent, through_gpytorch.latent, rtol=0,
                               atol=1e-5 * np.abs(through_gpytorch.latent).max())
    np.testing.assert_allclose(by_hand.noise, through_gpytorch.noise, rtol=1e-6)


@pytest.fixture(scope="module")
def pushes():
    """A learner with 30 pushes of the one-sphere world and a training round."""
    world = PushWorld(WorldConfig())
    backend = InProcessBackend(world, selector=SelectorConfig(reference_inputs=40))
    raw = world.task_space.sample(30, np.random.default_rng(5))
    backend.add(raw, world.execute(raw).effects)
    backend.train()
    yield backend
    backend.close()


@pytest.mark.parametrize("strategy", ["ivr", "epig"])
def test_a_runs_selection_draws_its_reference_inputs_after_the_candidates(pushes, strategy):
    """The in-process selection is the scores on the learner's covariance at [candidates; reference], the reference
    inputs drawn from the task's sampler after the candidates with the request's Generator."""
    seed, m_cand = 13, 200
    record = pushes.select(strategy, m_cand, 1, seed)
    rng = np.random.default_rng(seed)
    candidates, reference = pushes.task_space.sample(m_cand, rng), pushes.task_space.sample(40, rng)
    joint = pushes.model.joint_covariance(np.concatenate([candidates, reference]))
    scores = {"ivr": ivr_scores, "epig": epig_scores}[strategy](joint.latent, joint.noise, m_cand)
    np.testing.assert_array_equal(record.inputs, candidates[[np.argmax(scores)]])
    assert record.utility[0] == scores.max()


def test_finish_without_the_covariance_is_refused_with_a_message():
    selector = Selector(SPACE, SelectorConfig(reference_inputs=5))
    raw = SPACE.sample(4, np.random.default_rng(0))
    pending = selector.begin("ivr", 10, 1, 0, 1, raw, np.zeros(4), effects_of(raw))
    assert pending.joint_inputs().shape == (15, 2)
    with pytest.raises(ValueError, match="needs its covariance"):
        selector.finish(pending, np.ones(10), np.zeros((10, 2)))
    assert selector.begin("igs", 10, 1, 0, 1, raw, np.zeros(4), effects_of(raw)).reference.shape == (0, 2)
