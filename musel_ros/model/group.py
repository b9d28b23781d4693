"""ModelGroup: R effect models trained and queried as one batched computation (a lockstep group of runs).

A training round of the paper's model is a few hundred tiny tensor operations per minibatch step, so its cost is
the per-operation overhead, not arithmetic (docs/STUDIES.md). R models that train in lockstep (the same number of
samples, so the same minibatch sizes) pay that overhead once: every tensor gets a leading model dimension
(FusedObjective), Adam updates R rows (FlatAdam), and each model keeps its own data, Generator, counts and
incidents. A single EffectModel is the group of one, so a model alone and a model in a group run exactly the same
operations; the tests check that they give bitwise the same parameters and predictions.
"""
from __future__ import annotations

import math
import time
from typing import Callable, Sequence

import numpy as np
import torch
from linear_operator.utils.errors import NotPSDError

from musel_ros.model.config import JITTER_GROWTH
from musel_ros.model.elbo import OBJECTIVES
from musel_ros.model.family import RoundResult
from musel_ros.model.optim import FlatAdam


class ModelGroup:
    """R EffectModels whose parameters are the rows of one tensor, trained and queried together.

    Forming a group moves each model's parameters and Adam state into the group's rows; the models keep working
    through it (predict, training_errors, save), and train with `train_round` of the whole group.
    """

    def __init__(self, models: Sequence):  # EffectModels (not imported: effect_model imports this module)
        if not models:
            raise ValueError("a group needs at least one model")
        keys = {m.config.group_key() for m in models}
        if len(keys) > 1:
            raise ValueError("models of one group must share every model setting but seed and sigma_source")
        config = models[0].config
        states = [m.optimizer_state() if m.group is not None else None for m in models]
        self.models = list(models)
        self.config = config
        self.objective = OBJECTIVES[config.elbo]([m.modules() for m in models])
        self.flat = self.objective.flat
        self.optimizer = FlatAdam(self.flat.values, lr=config.learning_rate)
        for row, state in enumerate(states):
            if state is not None:
                self.optimizer.load_state_dict(state, row)
        for row, model in enumerate(models):
            model.join(self, row)

    def __len__(self) -> int:
        return len(self.models)

    # ----------------------------------------------------------------------------------------------- training
    def train_round(self) -> list[RoundResult]:
        """One round of prioritized training for every model (EffectModel.train_round says what a round is); the
        models must hold the same number of samples (they train in lockstep)."""
        started = time.perf_counter()
        sizes = {m.n_samples for m in self.models}
        if len(sizes) != 1:
            raise ValueError(f"a group trains in lockstep: every model needs the same number of samples, "
                             f"got {sorted(sizes)}")
        n = sizes.pop()
        plans = [m.plan_round() for m in self.models]
        inputs = torch.stack([inputs for _, inputs, _ in plans])
        targets = torch.stack([targets for _, _, targets in plans])
        n_chosen = inputs.shape[1]
        n_batches = math.ceil(n_chosen / self.config.batch_size)
        bounds = np.linspace(0, n_chosen, n_batches + 1).round().astype(int)
        before = self._snapshot()
        incidents: list[list[str]] = [[] for _ in self.models]
        loss_sums, loss_counts = [0.0] * len(self), [0] * len(self)
        for step, (start, stop) in enumerate(zip(bounds[:-1], bounds[1:])):
            def report(row, what, step=step):
                incidents[row].append(f"step {step + 1}/{n_batches}: {what}")
            losses = self._guarded_step(inputs[:, start:stop], targets[:, :, start:stop], n, report)
            for row, loss in enumerate(losses):
                if loss is not None:
                    loss_sums[row] += loss * (stop - start)
                    loss_counts[row] += stop - start
        for row in self._restore_non_finite(before):
            incidents[row].append("parameters became non-finite; restored those from before the round")
        share = (time.perf_counter() - started) / len(self)
        results = []
        for model, (chosen, _, _), loss_sum, count, incident in zip(self.models, plans, loss_sums, loss_counts,
                                                                     incidents):
            model.finish_round(chosen)
            # Per-sample -ELBO in the effects' units: y = scale * y_scaled has a density lower by log(scale)
            loss = loss_sum / count + model.log_scale() if count else math.nan
            results.append(RoundResult(loss=loss, samples_trained=len(chosen), wall_time=share,
                                       incident="; ".join(incident)))
        return results

    def _guarded_step(self, inputs, targets, num_data: int, report: Callable[[int, str], None]) -> list:
        """One Adam step per model on its minibatch; each model's loss, or None (after reporting why) where its
        step was skipped. A failed Cholesky is retried for that model with more jitter; the others are computed
        again with their own jitter (the same numbers) in the same call."""
        attempts = [0] * len(self)
        while True:
            jitters = [self.config.cholesky_jitter * JITTER_GROWTH ** a for a in attempts]
            losses, failed = self.objective.loss_and_gradient(inputs, targets, num_data, jitters)
            retry = [row for row, f in enumerate(failed) if f and attempts[row] < self.config.jitter_retries]
            if not retry:
                break
            for row in retry:
                attempts[row] += 1
        gradient_finite = torch.isfinite(self.flat.gradient.sum(-1)).tolist()  # one reduction; catches overflow too
        active, kept = [], []
        for row, (loss, bad, finite) in enumerate(zip(losses, failed, gradient_finite)):
            ok = False
            if bad:
                report(row, f"K_zz not positive definite even with jitter {jitters[row]:.1e}; step skipped")
            else:
                if attempts[row]:
                    report(row, f"K_zz not positive definite; succeeded with jitter {jitters[row]:.1e}")
                if not math.isfinite(loss):
                    report(row, f"loss is {loss}; step skipped")
                elif not finite:
                    report(row, "gradient not finite; step skipped")
                else:
                    ok = True
            active.append(ok)
            kept.append(loss if ok else None)
        self.optimizer.step(self.flat.gradient, active)
        return kept

    def _snapshot(self) -> tuple[torch.Tensor, list[dict]]:
        return self.flat.values.clone(), [self.optimizer.state_dict(row) for row in range(len(self))]

    def _restore_non_finite(self, snapshot) -> list[int]:
        """Rows whose parameters became non-finite, set back to the snapshot (parameters and Adam state)."""
        values, states = snapshot
        rows = [row for row, ok in enumerate(torch.isfinite(self.flat.values).all(-1).tolist()) if not ok]
        for row in rows:
            self.flat.values[row].copy_(values[row])
            self.optimizer.load_state_dict(states[row], row)
        return rows

    # ----------------------------------------------------------------------------------------------- prediction
    def predict_scaled(self, rows: Sequence[int], inputs: Sequence[torch.Tensor]
                       ) -> list[tuple[torch.Tensor, torch.Tensor]]:
        """N_i x T predictive mean and variance (scaled units, noise included) of the models `rows` at their model
        inputs; models with equally many inputs are computed in one call. A failed Cholesky is retried with more
        jitter; NotPSDError if it still fails."""
        results: dict[int, tuple[torch.Tensor, torch.Tensor]] = {}
        by_size: dict[int, list[int]] = {}
        for i, x in enumerate(inputs):
            by_size.setdefault(len(x), []).append(i)
        for members in by_size.values():
            mean, variance = self._with_jitter_retries(self.objective.predictive, torch.stack(
                [inputs[i] for i in members]), [rows[i] for i in members])
            for j, i in enumerate(members):
                results[i] = (mean[j], variance[j])
        return [results[i] for i in range(len(inputs))]

    def joint_covariance_scaled(self, row: int, inputs: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """T x N x N latent covariance of f and the T noise variances (scaled units) of model `row` at N model
        inputs, with predict_scaled's retries."""
        covariance, noise = self._with_jitter_retries(self.objective.joint_covariance, inputs.unsqueeze(0), [row])
        return covariance[0], noise[0]

    def _with_jitter_retries(self, compute: Callable, stacked: torch.Tensor, rows: list[int]) -> tuple:
        """compute(stacked, jitters, rows) -> (*results, failed), a model whose K_zz failed retried with more
        jitter; NotPSDError after jitter_retries."""
        attempts = [0] * len(rows)
        while True:
            jitters = [self.config.cholesky_jitter * JITTER_GROWTH ** a for a in attempts]
            *results, failed = compute(stacked, jitters, rows)
            retry = [j for j, f in enumerate(failed) if f]
            if not retry:
                return results
            if any(attempts[j] >= self.config.jitter_retries for j in retry):
                raise NotPSDError(f"K_zz is not positive definite even with jitter {max(jitters):.1e}")
            for j in retry:
                attempts[j] += 1

    def predict(self, rows: Sequence[int], raws: Sequence[np.ndarray]) -> list:
        """EffectModel.predict of the models `rows` at their raw inputs, in one call where the sizes allow."""
        models = [self.models[row] for row in rows]
        scaled = self.predict_scaled(rows, [m.encoded(raw) for m, raw in zip(models, raws)])
        return [m.prediction(mean, variance) for m, (mean, variance) in zip(models, scaled)]

    def training_errors(self, rows: Sequence[int]) -> list[np.ndarray]:
        """EffectModel.training_errors of the models `rows`, in one call (they hold equally many samples)."""
        models = [self.models[row] for row in rows]
        scaled = self.predict_scaled(rows, [m.training_inputs() for m in models])
        return [m.errors(mean) for m, (mean, _) in zip(models, scaled)]
