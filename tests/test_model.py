"""Unit tests of the SVDKL effect model (musel_ros.model): learning, uncertainty, prioritized training, determinism,
checkpoints, input validation, numerical guards, and the fused ELBO against gpytorch's own."""
import math

import numpy as np
import pytest
import torch

from musel_ros.model import families
from musel_ros.model.config import ModelConfig
from musel_ros.model.effect_model import EffectModel, Prediction, RoundResult
from musel_ros.model.group import ModelGroup
from musel_ros.model.optim import FlatAdam
from musel_ros.world.synthetic import TASK, smooth_effect

torch.set_num_threads(1)


def trained_model(n: int, rounds: int, seed: int = 0, **config) -> EffectModel:
    rng = np.random.default_rng(1000 + seed)
    model = EffectModel(TASK, ModelConfig(seed=seed, **config))
    raw = TASK.sample(n, rng)
    model.add(raw, smooth_effect(raw))
    for _ in range(rounds):
        model.train_round()
    return model


def rmse(model: EffectModel, raw: np.ndarray) -> float:
    return float(np.sqrt(np.mean((model.predict(raw).mean - smooth_effect(raw)) ** 2)))


# ----------------------------------------------------------------------------------------------------- learning
def test_learns_a_smooth_function_within_a_few_rounds():
    rng = np.random.default_rng(1)
    train, test = TASK.sample(2000, rng), TASK.sample(1000, rng)
    mean_predictor_rmse = float(np.sqrt(np.mean((smooth_effect(test) - smooth_effect(train).mean(0)) ** 2)))
    model = EffectModel(TASK, ModelConfig(seed=3))
    model.add(train, smooth_effect(train))
    errors = []
    for _ in range(8):
        result = model.train_round()
        assert result.incident == "" and math.isfinite(result.loss)
        errors.append(rmse(model, test))
    assert errors[-1] < 0.3 * mean_predictor_rmse, (errors, mean_predictor_rmse)   # measured: ~0.1-0.15
    assert errors[-1] < 0.5 * errors[1]


def test_round_result_reports_the_round():
    model = trained_model(n=300, rounds=0)
    result = model.train_round()
    assert isinstance(result, RoundResult)
    assert result.samples_trained == 300 and result.wall_time > 0 and result.incident == ""
    later = [model.train_round().loss for _ in range(10)][-1]
    assert later < result.loss   # the negative ELBO per sample falls


def test_sigma_is_larger_far_from_data_and_shrinks_when_data_arrives_there():
    rng = np.random.default_rng(7)
    pool = TASK.sample(20000, rng)
    near = pool[(pool[:, 1] < 0.55) & (pool[:, 0] < 0)][:300]
    far = pool[(pool[:, 1] > 0.68) & (pool[:, 0] > 0.5)][:300]
    model = EffectModel(TASK, ModelConfig(seed=1))
    model.add(near, smooth_effect(near))
    for _ in range(20):
        model.train_round()
    sigma_near, sigma_far = model.predict(near).sigma.mean(), model.predict(far[150:]).sigma.mean()
    assert sigma_far > 1.4 * sigma_near, (sigma_far, sigma_near)          # measured: 1.9-3.8x
    model.add(far[:150], smooth_effect(far[:150]))
    for _ in range(20):
        model.train_round()
    assert model.predict(far[150:]).sigma.mean() < 0.75 * sigma_far     # measured: 0.25-0.48x


def test_sigma_source_predictive_exceeds_latent_by_the_constant_noise():
    """Homoscedastic noise: sigma_predictive^2 - sigma_latent^2 is the same at every input, and positive; so the
    predictive sigma carries the noise, the latent one does not (each reading of ModelConfig.sigma_source)."""
    query = TASK.sample(50, np.random.default_rng(2))
    predictive = trained_model(n=200, rounds=5).predict(query)
    latent = trained_model(n=200, rounds=5, sigma_source="latent").predict(query)
    assert isinstance(predictive, Prediction) and predictive.std.shape == (50, 2) and predictive.sigma.shape == (50,)
    assert np.array_equal(predictive.mean, latent.mean) and np.array_equal(predictive.std, latent.std)
    gap = predictive.sigma ** 2 - latent.sigma ** 2
    assert gap.min() > 1e-6 and np.ptp(gap) < 1e-3 * gap.mean()
    assert np.all(latent.sigma < predictive.sigma)


def test_training_errors_are_prediction_errors_in_insertion_order():
    model = trained_model(n=100, rounds=3)
    expected = np.linalg.norm(model.predict(model.inputs).mean - model.effects, axis=1)
    np.testing.assert_allclose(model.training_errors(), expected, rtol=1e-5, atol=1e-7)
    assert model.training_errors().shape == (100,)


# ----------------------------------------------------------------------------------------------------- prioritized
def test_counts_rise_evenly_when_all_samples_fit_in_a_round():
    model = trained_model(n=150, rounds=3)
    assert np.all(model.training_counts == 3)


def test_least_trained_samples_go_first_and_new_samples_are_trained_first():
    model = trained_model(n=120, rounds=0, m_train=50)
    for _ in range(5):
        assert model.train_round().samples_trained == 50
        counts = model.training_counts
        assert counts.max() - counts.min() <= 1 and counts.sum() % 50 == 0
    new = TASK.sample(10, np.random.default_rng(5))
    model.add(new, smooth_effect(new))
    model.train_round()
    assert np.all(model.training_counts[-10:] == 1)   # every new sample was among the 50 least-trained


# ----------------------------------------------------------------------------------------------------- determinism
def test_same_seed_same_data_same_calls_gives_identical_predictions():
    query = TASK.sample(100, np.random.default_rng(9))
    a, b = trained_model(n=200, rounds=4, seed=5), trained_model(n=200, rounds=4, seed=5)
    np.testing.assert_array_equal(a.predict(query).mean, b.predict(query).mean)
    np.testing.assert_array_equal(a.predict(query).std, b.predict(query).std)
    c = EffectModel(TASK, ModelConfig(seed=6))
    c.add(a.inputs, a.effects)
    for _ in range(4):
        c.train_round()
    assert not np.array_equal(a.predict(query).mean, c.predict(query).mean)


def test_checkpoint_round_trip_predicts_and_continues_identically(tmp_path):
    query = TASK.sample(100, np.random.default_rng(10))
    model = trained_model(n=150, rounds=3, m_train=100)
    model.save(tmp_path / "model.pt")
    loaded = families.load(tmp_path / "model.pt", "svdkl")
    np.testing.assert_array_equal(loaded.predict(query).mean, model.predict(query).mean)
    np.testing.assert_array_equal(loaded.predict(query).std, model.predict(query).std)
    np.testing.assert_array_equal(loaded.training_counts, model.training_counts)
    np.testing.assert_array_equal(loaded.inputs, model.inputs)
    more = TASK.sample(20, np.random.default_rng(11))
    for m in (model, loaded):
        m.add(more, smooth_effect(more))
        m.train_round()
        m.train_round()
    np.testing.assert_array_equal(loaded.predict(query).mean, model.predict(query).mean)
    np.testing.assert_array_equal(loaded.training_counts, model.training_counts)


def test_a_single_sample_trains_and_predicts():
    model = EffectModel(TASK, ModelConfig())
    raw = np.array([0.1, 0.6, 0.0])
    model.add(raw, smooth_effect(raw[None]))
    result = model.train_round()
    assert result.samples_trained == 1 and result.incident == "" and math.isfinite(result.loss)
    prediction = model.predict(TASK.sample(5, np.random.default_rng(0)))
    assert np.all(np.isfinite(prediction.mean)) and np.all(prediction.sigma > 0)


# ----------------------------------------------------------------------------------------------------- validation
@pytest.mark.parametrize("raw, effects, message", [
    (np.zeros((3, 2)), np.zeros((3, 2)), r"inputs must have shape \(n, 3\)"),
    (np.zeros((3, 3)), np.zeros((3, 3)), r"effects must have shape \(n, 2\)"),
    (np.zeros((3, 3)), np.zeros((2, 2)), r"3 input rows but 2 effect rows"),
    (np.zeros((0, 3)), np.zeros((0, 2)), r"inputs are empty"),
    (np.array([[0.0, 0.6, np.nan]]), np.zeros((1, 2)), r"inputs row 0 is not finite"),
    (np.zeros((2, 3)), np.array([[0.0, 0.0], [np.inf, 0.0]]), r"effects row 1 is not finite"),
    ([["a", 0, 0]], [[0, 0]], r"inputs must be numbers"),
])
def test_bad_training_data_raises_value_error_naming_the_problem(raw, effects, message):
    model = EffectModel(TASK, ModelConfig())
    with pytest.raises(ValueError, match=message):
        model.add(raw, effects)
    assert model.n_samples == 0


def test_predict_and_train_without_data_raise_and_bad_queries_raise():
    model = EffectModel(TASK, ModelConfig())
    with pytest.raises(RuntimeError, match="no training data"):
        model.predict(TASK.sample(3, np.random.default_rng(0)))
    with pytest.raises(RuntimeError, match="no training data"):
        model.train_round()
    model.add(np.array([0.0, 0.6, 0.0]), np.array([0.1, 0.0]))
    with pytest.raises(ValueError, match=r"shape \(n, 3\)"):
        model.predict(np.zeros((4, 4)))


def test_bad_config_raises():
    with pytest.raises(ValueError, match="batch_size"):
        ModelConfig(batch_size=0)
    with pytest.raises(ValueError, match="elbo"):
        ModelConfig(elbo="exact")


# ----------------------------------------------------------------------------------------------------- numerical guards
def test_an_infinite_target_skips_steps_and_reports_instead_of_raising():
    model = trained_model(n=100, rounds=1)
    model._data.model_targets[7, 0] = float("inf")   # bypasses add()'s validation
    result = model.train_round()
    assert "loss is inf" in result.incident or "not finite" in result.incident
    assert np.all(np.isfinite(model.predict(model.inputs).mean))


def _failing_cholesky(monkeypatch, fail):
    """torch.linalg.cholesky_ex reporting failure (info = 1) for the batch elements where fail(call, element)."""
    real = torch.linalg.cholesky_ex
    calls = []

    def cholesky_ex(matrix, *args, **kwargs):
        calls.append(1)
        chol, info = real(matrix, *args, **kwargs)
        forced = torch.tensor([fail(len(calls), i) for i in range(len(info))], dtype=info.dtype)
        return chol, torch.where(forced == 1, forced, info)

    monkeypatch.setattr(torch.linalg, "cholesky_ex", cholesky_ex)


def test_a_failing_cholesky_is_retried_with_more_jitter_then_skipped(monkeypatch):
    model = trained_model(n=100, rounds=1)
    _failing_cholesky(monkeypatch, lambda call, element: call <= 2)
    result = model.train_round()
    assert "succeeded with jitter 1.0e-02" in result.incident
    _failing_cholesky(monkeypatch, lambda call, element: True)
    result = model.train_round()
    assert "step skipped" in result.incident and math.isnan(result.loss)
    monkeypatch.undo()
    assert np.all(np.isfinite(model.predict(model.inputs).mean))


def test_a_cholesky_failing_in_one_model_of_a_group_leaves_the_others_as_if_alone(monkeypatch):
    """Model 1 of three needs more jitter in its first step; models 0 and 2 end bitwise as they do alone."""
    def models():
        out = [EffectModel(TASK, ModelConfig(seed=seed)) for seed in range(3)]
        for seed, model in enumerate(out):
            inputs = TASK.sample(100, np.random.default_rng(10 + seed))
            model.add(inputs, smooth_effect(inputs))
        return out

    alone = models()
    expected = [m.train_round() for m in alone]
    grouped = models()
    group = ModelGroup(grouped)
    outputs = TASK.effect_dim  # K_zz batch elements per model: one per output GP
    _failing_cholesky(monkeypatch, lambda call, element: call <= 2 and element // outputs == 1)
    results = group.train_round()
    assert results[1].incident == "step 1/2: K_zz not positive definite; succeeded with jitter 1.0e-02"
    for row in (0, 2):
        assert results[row].incident == "" and results[row].loss == expected[row].loss
        assert torch.equal(group.flat.values[row], alone[row].group.flat.values[0])
    assert not torch.equal(group.flat.values[1], alone[1].group.flat.values[0])


def test_parameters_that_become_nan_are_restored(monkeypatch):
    model = trained_model(n=100, rounds=1)
    query = model.inputs
    before = model.predict(query).mean
    monkeypatch.setattr(model.group.optimizer, "step",
                        lambda grad, active=None: model.group.flat.values.fill_(float("nan")))
    result = model.train_round()
    assert "restored" in result.incident
    np.testing.assert_array_equal(model.predict(query).mean, before)


# ----------------------------------------------------------------------------------------------------- equivalence
FLOAT32_GRADIENT_ERROR = 2e-3  # of a gradient's largest entry: float32 against float64, with room over 8.4e-4


def double_precision_gradients(model: EffectModel, inputs, targets, num_data: int, jitter: float) -> dict:
    """gpytorch's VariationalELBO and autograd in float64 on a copy of model's parameters: the exact reference."""
    import gpytorch

    copy = EffectModel(TASK, ModelConfig(elbo="gpytorch"))
    modules = [(copy._features, model._features), (copy._gp, model._gp), (copy._likelihood, model._likelihood)]
    for target, source in modules:
        target.load_state_dict(source.state_dict())
        target.double()
    elbo = gpytorch.mlls.VariationalELBO(copy._likelihood, copy._gp, num_data=num_data)
    with gpytorch.settings.variational_cholesky_jitter(float_value=jitter, double_value=jitter):
        loss = -elbo(copy._gp(copy._features(inputs.double())), targets.mT.double())
    named = [(n, p) for module, _ in modules for n, p in module.named_parameters()]
    return dict(zip([n for n, _ in named], torch.autograd.grad(loss, [p for _, p in named])))


def test_fused_elbo_gradient_and_predictive_match_gpytorch():
    fused = trained_model(n=300, rounds=4)
    reference = EffectModel(TASK, ModelConfig(elbo="gpytorch"))
    reference.add(fused.inputs, fused.effects)
    for ref_module, module in [(reference._features, fused._features), (reference._gp, fused._gp),
                               (reference._likelihood, fused._likelihood)]:
        ref_module.load_state_dict(module.state_dict())
    inputs, targets = fused._data.model_inputs[:64], fused._data.model_targets[:64].mT
    (loss,), _ = fused.group.objective.loss_and_gradient(inputs[None], targets[None], 300, [1e-4])
    (ref_loss,), _ = reference.group.objective.loss_and_gradient(inputs[None], targets[None], 300, [1e-4])
    assert loss == pytest.approx(ref_loss, rel=1e-5)

    def named_gradients(model):
        names = {id(p): n for module in (model._features, model._gp, model._likelihood)
                 for n, p in module.named_parameters()}
        flat = model.group.flat
        return {names[id(p)]: g for p, g in zip(model.group.objective.parameter_lists[0],
                                                 flat.row_views(flat.gradient, 0))}

    gradients, ref_gradients = named_gradients(fused), named_gradients(reference)
    assert gradients.keys() == ref_gradients.keys()
    exact = double_precision_gradients(fused, inputs, targets, num_data=300, jitter=1e-4)
    for name, exact_gradient in exact.items():
        # Both float32 gradients carry rounding amplified by K_zz's conditioning (jitter 1e-4): measured over six
        # trained models, at most 8.4e-4 of the largest entry for the fused one and 2.1e-4 for gpytorch's.
        tolerance = {"rtol": 2e-3, "atol": FLOAT32_GRADIENT_ERROR * exact_gradient.abs().max()}
        torch.testing.assert_close(gradients[name].double(), exact_gradient, **tolerance, msg=lambda m: f"{name}: {m}")
        torch.testing.assert_close(ref_gradients[name].double(), exact_gradient, **tolerance,
                                   msg=lambda m: f"gpytorch's {name}: {m}")
    query = TASK.sample(200, np.random.default_rng(4))
    np.testing.assert_allclose(fused.predict(query).mean, reference.predict(query).mean, atol=1e-6)
    np.testing.assert_allclose(fused.predict(query).std, reference.predict(query).std, rtol=1e-4)
    result = reference.train_round()
    assert result.incident == "" and math.isfinite(result.loss)


def test_flat_adam_matches_torch_adam_row_by_row_with_a_skipped_step():
    """Two rows, one torch.optim.Adam each; row 1 skips step 5 (as a model of a group whose step failed)."""
    rng = torch.Generator().manual_seed(0)
    ours = torch.randn(2, 50, generator=rng)
    theirs = [torch.nn.Parameter(ours[row].clone()) for row in range(2)]
    adam = FlatAdam(ours, lr=5e-3)
    torch_adams = [torch.optim.Adam([p], lr=5e-3, foreach=False) for p in theirs]
    for step in range(20):
        grad = torch.randn(2, 50, generator=rng)
        active = [True, step != 5]
        adam.step(grad, active)
        for row in range(2):
            if active[row]:
                theirs[row].grad = grad[row].clone()
                torch_adams[row].step()
    assert adam.steps == [20, 19]
    for row in range(2):
        torch.testing.assert_close(ours[row], theirs[row].detach(), rtol=1e-6, atol=1e-7)


# ----------------------------------------------------------------------------------------------------- groups
def test_models_in_a_group_train_and_predict_bitwise_as_they_do_alone():
    """Three seeds, each with its own data, over rounds that add samples: the group's rows equal the lone models'
    parameters bit for bit, and so do losses, predictions and training errors."""
    def add_data(models, round_):
        for seed, model in enumerate(models):
            inputs = TASK.sample(120 if round_ == 0 else 25, np.random.default_rng(100 * seed + round_))
            model.add(inputs, smooth_effect(inputs))

    alone = [EffectModel(TASK, ModelConfig(seed=seed)) for seed in range(3)]
    grouped = [EffectModel(TASK, ModelConfig(seed=seed)) for seed in range(3)]
    group = ModelGroup(grouped)
    for round_ in range(4):
        add_data(alone, round_)
        add_data(grouped, round_)
        expected = [m.train_round() for m in alone]
        assert [r.loss for r in group.train_round()] == [r.loss for r in expected]
    for row, model in enumerate(alone):
        assert torch.equal(group.flat.values[row], model.group.flat.values[0])
    query = TASK.sample(300, np.random.default_rng(5))
    for model, prediction in zip(alone, group.predict(range(3), [query] * 3)):
        np.testing.assert_array_equal(prediction.sigma, model.predict(query).sigma)
        np.testing.assert_array_equal(prediction.mean, model.predict(query).mean)
    for model, errors in zip(alone, group.training_errors(range(3))):
        np.testing.assert_array_equal(errors, model.training_errors())


def test_a_group_refuses_models_out_of_lockstep_and_a_member_does_not_train_alone():
    models = [trained_model(n=50, rounds=0, seed=0), trained_model(n=60, rounds=0, seed=1)]
    group = ModelGroup(models)
    with pytest.raises(ValueError, match="lockstep"):
        group.train_round()
    with pytest.raises(RuntimeError, match="group of several"):
        models[0].train_round()
    with pytest.raises(ValueError, match="share every model setting"):
        ModelGroup([trained_model(n=50, rounds=0), trained_model(n=50, rounds=0, n_inducing=10)])
