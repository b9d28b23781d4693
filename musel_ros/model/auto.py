"""AutoModel: the learner's family chosen from the data, re-decided as the data grows (ModelConfig.model = auto).

It trains an SVDKL (musel_ros.model.effect_model) and an exact GP (musel_ros.model.exact_gp) per kernel of
`auto_kernels` (Matern 5/2 and RBF: the rougher and the smoother textbook prior) side by side on the same
experiences and serves, for predictions, sigma, features and the LP's training errors, the one whose held-out
error is lower. Held out: each new experience is predicted by both families before either learns it (the
prequential error, Dawid 1984), so the score costs no extra execution and no refit, and it measures each family as
the run actually uses it, online, after the rounds it has had. (A k-fold cross-validation would refit the SVDKL k
times per decision, each to a state its online training never reaches.) The score of a family is its mean squared
error on the latest `auto_window` scored experiences, each effect divided by its scale, so that effects of
different units weigh alike; the mean negative log predictive density is kept beside it for the record.

The decision is made every `auto_every` rounds once `auto_min_scored` experiences are scored (the first exact GP
serves until then: on a few samples a GP is the textbook choice); a tie keeps the member that serves. Above
`auto_exact_max` samples the exact GPs are dropped (their refits grow as n^3) and the SVDKL serves. Everything is
deterministic for a seed; each decision is said in the round's `choice` (logged with the round).
"""
from __future__ import annotations

import dataclasses
import time

import numpy as np
import torch

from musel_ros.model import checkpoints
from musel_ros.model.config import AUTO, EXACT_GP, FAMILY_SETTINGS, SVDKL, ModelConfig
from musel_ros.model.family import JointCovariance, Prediction, RoundResult, experience_rows
from musel_ros.model.scales import EffectScales
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.task import TaskSpace



def exact_name(kernel: str) -> str:
    """A member exact GP's name, as rounds report the member that serves: exact_gp/matern52."""
    return f"{EXACT_GP}/{kernel}"


def member_config(config: ModelConfig, family: str) -> ModelConfig:
    """auto's settings as one member family's: that family named, the other families' settings at their defaults."""
    defaults = ModelConfig()
    others = {name: getattr(defaults, name) for owner, names in FAMILY_SETTINGS.items() if owner != family
              for name in names}
    return dataclasses.replace(config, model=family, **others)


class AutoModel:
    """An SVDKL and exact GPs on the same data, serving the one with the lower held-out error (module docstring)."""

    family = AUTO

    def __init__(self, task_space: TaskSpace, config: ModelConfig = ModelConfig(model=AUTO),
                 scales: EffectScales | None = None):
        from musel_ros.model.effect_model import EffectModel
        from musel_ros.model.exact_gp import ExactGPModel

        self.task_space = task_space
        self.config = config
        self.scales = scales if scales is not None else resolve_scales(task_space, config)
        self.members = {SVDKL: EffectModel(task_space, member_config(config, SVDKL), self.scales)}
        if config.auto_exact_max > 0:
            for kernel in config.auto_kernels:
                self.members[exact_name(kernel)] = ExactGPModel(
                    task_space, dataclasses.replace(member_config(config, EXACT_GP), kernel=kernel), self.scales)
        self.serving = next(iter(self._exact()), SVDKL)
        self.rounds = 0
        # Per member: the squared scaled error and the negative log predictive density of each scored experience.
        self.scores: dict[str, list[tuple[float, float]]] = {family: [] for family in self.members}

    @property
    def active(self):
        return self.members[self.serving]

    @property
    def _svdkl(self):
        return self.members[SVDKL]

    # ------------------------------------------------------------------------------------------------- data
    @property
    def n_samples(self) -> int:
        return self._svdkl.n_samples

    @property
    def inputs(self) -> np.ndarray:
        return self._svdkl.inputs

    @property
    def effects(self) -> np.ndarray:
        return self._svdkl.effects

    @property
    def training_counts(self) -> np.ndarray:
        return self.active.training_counts

    def add(self, raw, effects) -> None:
        """Score each member on the new experiences (predicted before any member learns them), then add them."""
        raw, effects = experience_rows(self.task_space, raw, effects)
        if self.rounds > 0:
            for family, member in self.members.items():
                prediction = member.predict(raw)
                scaled_error = (prediction.mean - effects) / self.scales.scale
                scaled_std = prediction.std / self.scales.scale
                squared = np.mean(scaled_error ** 2, axis=1)
                nlpd = np.mean(0.5 * np.log(2 * np.pi * scaled_std ** 2) + scaled_error ** 2 / (2 * scaled_std ** 2),
                               axis=1)
                self.scores[family] += list(zip(squared.tolist(), nlpd.tolist()))
        for member in self.members.values():
            member.add(raw, effects)

    # ------------------------------------------------------------------------------------------------- training
    def train_round(self) -> RoundResult:
        started = time.perf_counter()
        if self._exact() and self.n_samples > self.config.auto_exact_max:
            self._drop_exact()
        results = {family: member.train_round() for family, member in self.members.items()}
        self.rounds += 1
        choice = ""
        if self.rounds % self.config.auto_every == 0:
            choice = self._decide()
        served = results[self.serving]
        incident = "; ".join(f"{family}: {r.incident}" for family, r in results.items() if r.incident)
        return RoundResult(loss=served.loss, samples_trained=served.samples_trained,
                           wall_time=time.perf_counter() - started, incident=incident, family=self.serving,
                           choice=choice)

    def window_scores(self) -> dict[str, tuple[float, float, int]]:
        """Per member: (mean squared scaled error, mean NLPD, experiences) over the latest auto_window scored."""
        out = {}
        for family, scores in self.scores.items():
            latest = np.array(scores[-self.config.auto_window:]).reshape(-1, 2)
            out[family] = (*latest.mean(axis=0).tolist(), len(latest)) if len(latest) else (np.nan, np.nan, 0)
        return out

    def _decide(self) -> str:
        scores = self.window_scores()
        scored = min(count for _, _, count in scores.values())
        if scored < self.config.auto_min_scored:
            return ""
        best = min(scores, key=lambda family: (scores[family][0], family != self.serving))
        self.serving = best
        each = ", ".join(f"{family} {mse:.3g} (NLPD {nlpd:.3g})" for family, (mse, nlpd, _) in scores.items())
        return f"auto: {best} (held-out scaled MSE over the latest {scored}: {each})"

    def _exact(self) -> list[str]:
        return [name for name in self.members if name != SVDKL]

    def _drop_exact(self) -> None:
        for name in self._exact():
            del self.members[name]
            self.scores.pop(name)
        self.serving = SVDKL

    # ------------------------------------------------------------------------------------------------- prediction
    def predict(self, raw) -> Prediction:
        return self.active.predict(raw)

    def features(self, raw) -> np.ndarray:
        return self.active.features(raw)

    def joint_covariance(self, raw) -> JointCovariance:
        return self.active.joint_covariance(raw)

    def training_errors(self) -> np.ndarray:
        return self.active.training_errors()

    def describe(self) -> str:
        return f"auto, serving {self.serving}: {self.active.describe()}"

    # ------------------------------------------------------------------------------------------------- checkpoints
    def state(self) -> dict:
        return {"serving": self.serving, "rounds": self.rounds,
                "scores": {family: torch.tensor(scores, dtype=torch.float64).reshape(-1, 2)
                           for family, scores in self.scores.items()},
                "members": {family: member.state() for family, member in self.members.items()}}

    def load_state(self, state: dict) -> None:
        if set(state["members"]) == {SVDKL}:
            self._drop_exact()
        for family, member in self.members.items():
            member.load_state(state["members"][family])
        self.serving, self.rounds = state["serving"], int(state["rounds"])
        self.scores = {family: [tuple(row) for row in scores.tolist()] for family, scores in state["scores"].items()}

    def save(self, path) -> None:
        checkpoints.write(path, self)
