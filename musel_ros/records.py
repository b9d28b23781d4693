"""The shared vocabulary of a run, as plain data: the records Algorithm 1 hands to its sink (musel_ros.run.loop),
that backends return, and that the MCAP log and the live topics carry as musel_msgs messages (musel_ros.ros.convert
converts). No ROS, no torch."""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class ExperienceRecord:
    iteration: int
    strategy: str
    input_raw: np.ndarray        # (alpha, x, y)
    input_encoded: np.ndarray    # model encoding
    effect: np.ndarray           # (dx, dy) [m]
    sigma: float
    min_distance: float
    learning_progress: float
    utility: float               # the strategy's score of this input: U_model = sigma * l * LP for musel (Eq. 8)
    settled: bool
    train_time: float
    select_time: float
    push_time: float


@dataclass(frozen=True)
class TrainingRecord:
    round: int
    n_samples: int
    samples_trained: int
    loss: float
    wall_time: float
    incident: str


@dataclass(frozen=True)
class SelectionRecord:
    """What a backend's select returns: k picks with the factors they were chosen with."""

    inputs: np.ndarray           # k x 3 raw
    sigma: np.ndarray
    min_distance: np.ndarray
    learning_progress: np.ndarray
    utility: np.ndarray


@dataclass(frozen=True)
class EvaluationRecord:
    """A test-grid evaluation (musel_ros.run.evaluation says what each quantity is); NaN where not measured
    (metrics of runs made before the uncertainty quality was recorded)."""

    iteration: int
    n_train: int
    n_test: int
    rmse: float
    rmse_per_output: np.ndarray
    nll: float = float("nan")
    within_1_sigma: float = float("nan")
    within_2_sigma: float = float("nan")
    sigma_error_spearman: float = float("nan")


@dataclass(frozen=True)
class LearningProgressRecord:
    round: int
    bins: tuple[int, int, int]
    learning_progress: np.ndarray
    mean_error: np.ndarray
    history_length: np.ndarray
