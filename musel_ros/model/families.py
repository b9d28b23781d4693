"""The model families behind the learner's one interface (musel_ros.model.family): which class a setting names,
building one for a task, loading any family's checkpoint, and grouping models of a lockstep group.

  svdkl     the paper's SVDKL (musel_ros.model.effect_model); R of them train as one batched computation
  exact_gp  one exact GP per effect (musel_ros.model.exact_gp); computed one model after another in a group: its
            cost is linear algebra on n x n matrices, not per-operation overhead that batching would share
  auto      both, serving the one with the lower held-out error (musel_ros.model.auto); one after another too
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from musel_ros.model import checkpoints
from musel_ros.model.config import AUTO, DEFAULT, EXACT_GP, SVDKL, ModelConfig
from musel_ros.model.family import EffectLearner
from musel_ros.model.scales import EffectScales
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.task import TaskSpace


def family_class(name: str) -> type:
    from musel_ros.model.auto import AutoModel
    from musel_ros.model.effect_model import EffectModel
    from musel_ros.model.exact_gp import ExactGPModel

    classes = {SVDKL: EffectModel, EXACT_GP: ExactGPModel, AUTO: AutoModel}
    if name not in classes:
        raise ValueError(f"unknown model family {name!r}; known: {', '.join(classes)}")
    return classes[name]


def build(task_space: TaskSpace, config: ModelConfig, scales: EffectScales | None = None,
          task_name: str = "") -> EffectLearner:
    """A new model of the family `config.model` names (DEFAULT resolved for `task_name`: ModelConfig.for_task)."""
    if config.model == DEFAULT:
        config = config.for_task(task_name)
    return family_class(config.model)(task_space, config, scales)


def load(path, family: str | None = None) -> EffectLearner:
    """The model a checkpoint holds (of `family`, or of whichever); it predicts and continues training exactly as
    the saved one would. ValueError (one line) for a file that is not a checkpoint, a damaged one, an unknown
    family or another family than the one asked for."""
    state = checkpoints.read(path)
    if family is not None and state["family"] != family:
        raise ValueError(f"{path}: a checkpoint of model {state['family']}, not {family}")
    return restore(state)


def restore(state: dict) -> EffectLearner:
    """A model from a checkpoint's contents (checkpoints.read; auto's members are stored the same way)."""
    family = state["family"]
    space = state["task_space"]
    if state.get("format") == 2:  # a push task's space, before tasks of one's own
        from musel_ros.world.config import push_task_space

        task_space = push_task_space(tuple(space["alpha_range"]), space["polygon"].numpy(),
                                     space["excluded_disks"].numpy())
    else:
        task_space = TaskSpace.from_description(space)
    config = ModelConfig(**{**state["config"], "model": family})
    # Older checkpoints have no effect_scales; their config sets effect_scale and initial_noise_std, which give
    # the same scales.
    scales = state.get("effect_scales")
    model = family_class(family)(task_space, config,
                                 EffectScales(**scales) if scales else resolve_scales(task_space, config))
    model.load_state(state["model"])
    return model


class Sequential:
    """A group of models that do not batch: each computes alone, in order (the interface of ModelGroup)."""

    def __init__(self, models: Sequence[EffectLearner]):
        self.models = list(models)

    def __len__(self) -> int:
        return len(self.models)

    def train_round(self) -> list:
        sizes = {m.n_samples for m in self.models}
        if len(sizes) != 1:
            raise ValueError(f"a group trains in lockstep: every model needs the same number of samples, "
                             f"got {sorted(sizes)}")
        return [m.train_round() for m in self.models]

    def predict(self, rows: Sequence[int], raws: Sequence[np.ndarray]) -> list:
        return [self.models[row].predict(raw) for row, raw in zip(rows, raws)]

    def training_errors(self, rows: Sequence[int]) -> list[np.ndarray]:
        return [self.models[row].training_errors() for row in rows]


def group(models: Sequence[EffectLearner]):
    """The computation a lockstep group's models share: one ModelGroup for SVDKL models (batched, bitwise as
    alone), else Sequential."""
    if all(m.family == SVDKL for m in models):
        from musel_ros.model.group import ModelGroup

        return ModelGroup(models)
    return Sequential(models)
