"""The shared vocabulary of a run, as plain data: the records Algorithm 1 hands to its sink (musel_ros.run.loop),
that backends return, and that the MCAP log and the live topics carry as musel_msgs messages (musel_ros.ros.convert
converts). No ROS, no torch."""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np


@dataclass(frozen=True)
class ExperienceRecord:
    iteration: int
    strategy: str
    input_raw: np.ndarray        # the task's input row (push tasks: alpha, x, y)
    input_encoded: np.ndarray    # model encoding
    effect: np.ndarray           # the task's effect row (push tasks: dx, dy [m])
    sigma: float
    min_distance: float
    learning_progress: float
    utility: float               # the strategy's score of this input: U_model = sigma * l * LP for musel (Eq. 8)
    settled: bool
    train_time: float
    select_time: float
    push_time: float
    failed: bool = False         # the execution failed after it started (not learned): failure says why
    failure: str = ""
    attempt: int = 0             # 0: the input's first execution; n: its n-th retry (RunConfig.execution_retries)
    predicted: np.ndarray = field(default_factory=lambda: np.zeros(0))  # the model's effect at the input just
    # before it was learned (effect - predicted: the prequential error, measured at no cost); empty for m_init


@dataclass(frozen=True)
class TrainingRecord:
    round: int
    n_samples: int
    samples_trained: int
    loss: float
    wall_time: float
    incident: str
    family: str = ""   # the model family that serves after the round ('' in logs from before families)
    choice: str = ""   # '' or the auto family's decision of the round, with its scores


@dataclass(frozen=True)
class SelectionRecord:
    """What a backend's select returns: k picks with the factors they were chosen with, and the first `shown` of
    the candidates with their utility (C rows and C values; C = 0 unless asked for) for the run's viewer markers."""

    inputs: np.ndarray           # k raw input rows
    sigma: np.ndarray
    min_distance: np.ndarray
    learning_progress: np.ndarray
    utility: np.ndarray
    candidates: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    candidate_utility: np.ndarray = field(default_factory=lambda: np.zeros(0))
    mean: np.ndarray = field(default_factory=lambda: np.zeros((0, 0)))  # k x E: the model's prediction at each pick


@dataclass(frozen=True)
class ExecutionRecord:
    """What executing k inputs gave (a backend's or a task's execute): the effects (k x effect dimensions), whether
    each came to rest normally (k), further observations that are not learned (k x len(extra_names); the push
    tasks: second_dx, second_dy, the second sphere's displacement, zero without one), and per row why its
    execution failed after it started ("" where it did not: an object that left the table, a protective stop, a
    lost tracker); a failed row's effect is not a measurement (NaN is fine) and is never learned."""

    effects: np.ndarray
    settled: np.ndarray
    extra_names: tuple[str, ...] = ()
    extras: np.ndarray | None = None
    failures: tuple[str, ...] = ()   # k reasons, "" for an execution that did not fail; () when none failed

    def __post_init__(self):
        object.__setattr__(self, "failures", tuple(str(f) for f in self.failures))
        if self.failures and len(self.failures) != len(self.effects):
            raise ValueError(f"{len(self.failures)} failure reasons for {len(self.effects)} executions")

    @property
    def reasons(self) -> tuple[str, ...]:
        """k reasons, "" for each execution that did not fail (failures, or all "" when none failed)."""
        return self.failures or ("",) * len(self.effects)

    @property
    def failed(self) -> np.ndarray:
        """k booleans: the row's execution failed (its reason is not empty)."""
        return np.array([bool(f) for f in self.reasons], dtype=bool)

    def extra(self, name: str) -> np.ndarray | None:
        """The column of one extra observation, or None when there is none of that name."""
        return None if name not in self.extra_names else self.extras[:, self.extra_names.index(name)]


@dataclass(frozen=True)
class SceneRecord:
    """The static world of a run as a viewer draws it (musel_ros.world.config.WorldConfig.scene_record).

    boxes: (name, centre xyz, half extents xyz, yaw) of the table and the walls [m, rad].  region_polygon: V x 2
    allowed positions of the pushed object [m]; excluded_disks: D x 3 (cx, cy, radius) removed from it.
    sphere_radius: half the size of the pushed object (the sphere's radius, the box's half edge).
    second_sphere_xy: the second sphere's start, or None."""

    task: str
    boxes: tuple
    region_polygon: np.ndarray
    excluded_disks: np.ndarray
    alpha_range: tuple[float, float]
    sphere_radius: float
    push_distance: float
    second_sphere_xy: tuple[float, float] | None


@dataclass(frozen=True)
class IterationRecord:
    """One iteration of Algorithm 1 as a viewer draws it: some candidates with the strategy's utility, the k
    chosen inputs (raw, k rows) and what executing them gave. Iteration 0 has no candidates."""

    iteration: int
    strategy: str
    candidates: np.ndarray
    candidate_utility: np.ndarray
    inputs: np.ndarray
    outcomes: ExecutionRecord


@dataclass(frozen=True)
class EvaluationRecord:
    """An evaluation of the model after an iteration (musel_ros.run.evaluation and musel_ros.run.measures say what
    each quantity is); NaN where not measured (metrics of runs made before a quantity was recorded).

    rmse ... sigma_error_spearman are the run's `measure`: its test grid, its held-out set, or (a run with neither)
    the prequential error of the experiences since the last evaluation. The rest are measured in every run, for
    its stopping rule (musel_ros.run.stopping)."""

    iteration: int
    n_train: int
    n_test: int
    rmse: float
    rmse_per_output: np.ndarray
    nrmse: float = float("nan")      # units-free (musel_ros.task.units)
    nll: float = float("nan")
    within_1_sigma: float = float("nan")
    within_2_sigma: float = float("nan")
    sigma_error_spearman: float = float("nan")
    measure: str = "grid"                    # grid, holdout or prequential (musel_ros.run.measures)
    holdout_rmse: float = float("nan")       # over the held-out set, where the run has one
    prequential_rmse: float = float("nan")   # over the experiences learned since the last evaluation
    n_prequential: int = 0                   # how many
    max_sigma: float = float("nan")          # the largest sigma over the run's stop set (unlabelled inputs)
    prediction_change: float = float("nan")  # units-free change of the stop set's predictions since the last one


@dataclass(frozen=True)
class LearningProgressRecord:
    round: int
    bins: tuple[int, int, int]
    learning_progress: np.ndarray
    mean_error: np.ndarray
    history_length: np.ndarray
