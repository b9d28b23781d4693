"""Wall-time estimate of a study on this 2-core machine, from a cost model of one in-process run."""
from __future__ import annotations

import math
from typing import Sequence

import numpy as np

from musel_ros.run.config import RunConfig

# Cost model of one in-process run (seconds), measured on this 2-core machine with one thread per run
# (docs/STUDIES.md): a 100-iteration run (4.7 s of loop: ~34 ms push, ~6 ms select/log/eval, training
# 2.4e-5 s per sample up to m_train = 2000 samples, 45 ms beyond), checked against a 1000-iteration run
# (measured 49.6 s of loop + 3.7 s start, model 51 s + 4 s), and two runs side by side under the usual background
# load took 1.37x as long as one alone.
COST_PUSH_S = {"one_sphere": 0.034, "two_sphere": 0.036}
COST_STEP_S = 0.006
COST_TRAIN_PER_SAMPLE_S = 2.4e-5
COST_TRAIN_CAP_SAMPLES = 2000
COST_START_S = 4.0
COST_CONTENTION = 1.37


def estimate_run_s(config: RunConfig) -> float:
    """Wall time of one run alone on one core (cost model above)."""
    n = np.arange(config.m_init, config.m_init + config.n_iter * config.k, config.k, dtype=float)
    train = COST_TRAIN_PER_SAMPLE_S * np.minimum(n, COST_TRAIN_CAP_SAMPLES).sum()
    per_iteration = COST_PUSH_S.get(config.task, 0.036) * config.k + COST_STEP_S
    return COST_START_S + config.n_iter * per_iteration + float(train)


def estimate_study_s(configs: Sequence[RunConfig], workers: int, grid_pushes: int = 0) -> float:
    """Wall time of runs on `workers` processes (longest first onto the least busy worker) plus grid pushes."""
    contention = COST_CONTENTION if workers > 1 else 1.0
    busy = [0.0] * max(1, workers)
    for cost in sorted((estimate_run_s(c) for c in configs), reverse=True):
        busy[busy.index(min(busy))] += cost * contention
    grid_s = grid_pushes * COST_PUSH_S["two_sphere"] * contention / max(1, workers)
    return max(busy) + grid_s


def format_duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"
