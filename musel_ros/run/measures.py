"""How a run measures what it has learned, with or without a test grid.

On a robot a test grid costs days (the sphere tasks' 9000 pushes), so a run measures by the first of these that it
has (RunConfig.grid, RunConfig.holdout):

  grid         the task's test grid (paper Sec. 4.1), executed once and cached: today's measure, unchanged;
  holdout      H random executions made once before the first iteration and never learned, kept in the run
               folder (holdout.npz) and read back on resume: H executions, once;
  prequential  every experience predicted by the model just before it is learned (Dawid's prequential error):
               the RMSE over the experiences learned since the last evaluation. It costs no execution.

Every evaluation also carries, whatever the measure, the held-out RMSE (where there is a held-out set), the
prequential RMSE, and two signals of the run's *stop set*, `stop_set` random inputs that are never executed: the
largest sigma over it and how much its predicted effects changed since the last evaluation, over the spread of the
effects learned so far. They feed the stopping rules (musel_ros.run.stopping).
"""
from __future__ import annotations

import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

from musel_ros.model.scales import grid_spread
from musel_ros.records import EvaluationRecord, ExperienceRecord
from musel_ros.run.backend import Backend, stream_seed
from musel_ros.run.config import RunConfig
from musel_ros.run.evaluation import evaluate
from musel_ros.run.failures import execute_with_retries, learned
from musel_ros.task import TaskSpace
from musel_ros.task.test_grid import TestGrid
from musel_ros.task.units import normalised_rmse

GRID, HOLDOUT, PREQUENTIAL = "grid", "holdout", "prequential"
HOLDOUT_STREAM, STOP_SET_STREAM = 2, 3  # SeedSequence streams of a run seed (musel_ros.run.backend has 0 and 1)


def measure_of(config: RunConfig, grid: TestGrid | None) -> str:
    """The run's measure: its grid where it has one, else its held-out set, else the prequential error."""
    return GRID if grid is not None else (HOLDOUT if config.holdout else PREQUENTIAL)


def holdout_inputs(space: TaskSpace, config: RunConfig) -> np.ndarray:
    """The run's H held-out inputs: uniform over the input space, from the run seed's own stream."""
    return space.sample(config.holdout, np.random.default_rng(stream_seed(config.seed, HOLDOUT_STREAM)))


def stop_set_inputs(space: TaskSpace, config: RunConfig) -> np.ndarray:
    """The run's stop set: stop_set uniform inputs, from the run seed's own stream, never executed."""
    return space.sample(config.stop_set, np.random.default_rng(stream_seed(config.seed, STOP_SET_STREAM)))


@dataclass(frozen=True)
class Holdout:
    """A run's held-out set (the inputs whose execution succeeded, with their effects) and what making it cost:
    every attempt and its seconds, which count toward the run's budget (musel_ros.run.budget)."""

    set: TestGrid
    executions: int
    seconds: float

    def save(self, path: Path) -> None:
        partial = path.with_name(path.name + ".partial.npz")
        np.savez(partial, inputs=self.set.inputs, effects=self.set.effects, settled=self.set.settled,
                 executions=self.executions, seconds=self.seconds)
        partial.replace(path)  # a run ended while writing leaves no half a set

    @classmethod
    def load(cls, path: Path) -> Holdout:
        with np.load(path) as data:
            return cls(TestGrid(data["inputs"], data["effects"], data["settled"], path), int(data["executions"]),
                       float(data["seconds"]))


def make_holdout(backend: Backend, config: RunConfig, path: Path) -> Holdout:
    """The run's held-out set: read back from `path` where an earlier segment of the run made it, else executed
    now under the run's failure policy (an input that still fails is left out) and saved there."""
    if path.exists():
        return Holdout.load(path)
    inputs = holdout_inputs(backend.task_space, config)
    attempts, _ = execute_with_retries(backend.execute, inputs, config.execution_retries, config.unsettled,
                                       time.perf_counter)
    raw, effects = learned(inputs, attempts)
    if not len(raw):
        raise ValueError(f"every one of the {len(inputs)} held-out executions failed; the run has no held-out set")
    settled = np.array([a.settled for a in attempts if not a.failure], dtype=bool)
    holdout = Holdout(TestGrid(raw, effects, settled, path), len(attempts), sum(a.push_time for a in attempts))
    holdout.save(path)
    return holdout


@dataclass
class PrequentialWindow:
    """The prequential errors of the experiences learned since the last evaluation."""

    predicted: list = field(default_factory=list)
    truth: list = field(default_factory=list)

    def add(self, record: ExperienceRecord) -> None:
        """An experience, counted when it was learned and predicted (the m_init random ones were not)."""
        if not record.failed and len(record.predicted):
            self.predicted.append(np.asarray(record.predicted, dtype=float))
            self.truth.append(np.asarray(record.effect, dtype=float))

    def take(self) -> tuple[np.ndarray, np.ndarray]:
        """(predicted, truth), N x effects each, and an empty window."""
        out = (np.array(self.predicted, dtype=float), np.array(self.truth, dtype=float))
        self.predicted, self.truth = [], []
        return out

    @classmethod
    def from_rows(cls, rows: list[dict], effects: tuple[str, ...], after: int) -> PrequentialWindow:
        """The window of a resumed run: its logged experience rows (musel_ros.log.reader) after iteration `after`,
        the last evaluated one."""
        window = cls()
        for r in rows:
            predicted = [r[f"predicted_{name}"] for name in effects]
            if int(r["iteration"]) > after and not r["failed"] and None not in predicted:
                window.predicted.append(np.array(predicted, dtype=float))
                window.truth.append(np.asarray(r["effect"], dtype=float))
        return window


def prediction_change(before: np.ndarray | None, now: np.ndarray, spread: np.ndarray) -> float:
    """Units-free RMS change of predicted effects (N x effects) on the same inputs: each effect's RMS change over
    its spread (the learned effects' std), RMS over effects (NaN without an earlier prediction or a spread)."""
    if before is None:
        return float("nan")
    if not np.all(spread > 0):
        return float("nan")
    return float(np.sqrt(np.mean((np.sqrt(np.mean((now - before) ** 2, axis=0)) / spread) ** 2)))


def rmse_of(predicted: np.ndarray, truth: np.ndarray) -> tuple[float, np.ndarray]:
    """(RMSE over all rows and effects, RMSE per effect); NaN for no rows."""
    if not len(truth):
        return float("nan"), np.full(truth.shape[1] if truth.ndim == 2 else 0, np.nan)
    error = predicted - truth
    return float(np.sqrt(np.mean(error ** 2))), np.sqrt(np.mean(error ** 2, axis=0))


@dataclass
class Measures:
    """Everything a run's evaluation measures (the module docstring). test: the set of the measure (its grid or
    held-out set; None for prequential). last_stop_mean: the stop set's predictions at the last evaluation.
    history: the run's evaluations so far, in order (a resumed run's from its metrics), for its stopping rule."""

    measure: str
    test: TestGrid | None
    holdout: TestGrid | None
    stop_inputs: np.ndarray
    window: PrequentialWindow = field(default_factory=PrequentialWindow)
    learned: list = field(default_factory=list)  # every effect learned so far
    last_stop_mean: np.ndarray | None = None
    history: list = field(default_factory=list)

    @classmethod
    def of(cls, config: RunConfig, space: TaskSpace, grid: TestGrid | None = None,
           holdout: TestGrid | None = None) -> Measures:
        """The measures of a run with this test grid and held-out set (either may be None)."""
        measure = measure_of(config, grid)
        return cls(measure, grid if measure == GRID else holdout, holdout, stop_set_inputs(space, config))

    def saw(self, record: ExperienceRecord) -> None:
        """An experience of the run, as it is logged."""
        self.window.add(record)
        if not record.failed:
            self.learned.append(np.asarray(record.effect, dtype=float))

    def evaluate(self, backend: Backend, iteration: int, n_train: int) -> EvaluationRecord:
        """The evaluation after `iteration`: the measure, then the held-out set, then the stop set (one predict
        each, in this order, in every run: a lockstep group's members ask for the same computations)."""
        predicted, truth = self.window.take()
        prequential, per_output = rmse_of(predicted, truth)
        learned = np.array(self.learned, dtype=float)
        if self.test is not None:
            record = evaluate(backend, self.test, iteration, n_train)
        else:  # normalised by the spread of every effect learned so far, as a grid's RMSE is by the grid's
            nrmse = normalised_rmse(per_output, grid_spread(learned)) if len(learned) > 1 else float("nan")
            record = EvaluationRecord(iteration, n_train, len(truth), prequential, per_output, nrmse)
        holdout = record.rmse if self.measure == HOLDOUT else (
            evaluate(backend, self.holdout, iteration, n_train).rmse if self.holdout is not None else float("nan"))
        mean, _, sigma = backend.predict(self.stop_inputs)
        change = prediction_change(self.last_stop_mean, mean, grid_spread(learned))
        self.last_stop_mean = np.asarray(mean)
        record = replace(record, measure=self.measure, holdout_rmse=holdout, prequential_rmse=prequential,
                         n_prequential=len(truth), max_sigma=float(np.max(sigma)), prediction_change=change)
        self.history.append(record)
        return record

    def resume(self, rows: list[dict], evaluations: list[EvaluationRecord], last: int,
               effects: tuple[str, ...]) -> int:
        """Take up a run whose log holds `rows` (its attempts up to iteration `last`, musel_ros.log.reader rows of a
        task with these effect names) and `evaluations` (its metrics): the history and the open prequential window
        as they were. Returns the iteration of the last evaluation (0: none), whose stop-set predictions the replay
        gives back (last_stop_mean)."""
        self.history = [e for e in evaluations if e.iteration <= last]
        prior = self.history[-1].iteration if self.history else 0
        self.window = PrequentialWindow.from_rows(rows, effects, prior)
        self.learned = [np.asarray(r["effect"], dtype=float) for r in rows if not r["failed"]]
        return prior
