"""Algorithm 1 of the paper (active learning with MUSEL), independent of where its parts run.

`run_loop` drives a Backend: m_init random experiences, then n_iter iterations of train -> select -> push -> add,
evaluating the test RMSE every eval_every iterations. Two backends share this loop: InProcessBackend (the
musel_ros core called directly, no ROS) and musel_ros.ros_backend.GraphBackend (the node graph over DDS). Both
derive every random draw from the run seed in the same way, so the same seed gives the same experiences.
Records go to a sink (the run writer: MCAP log, metrics, live topic).
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass
from typing import Callable, Protocol

import numpy as np
from tqdm import tqdm

from musel_ros.grid import TestGrid
from musel_ros.model import EffectModel, ModelConfig
from musel_ros.run_records import EvaluationRecord, ExperienceRecord, SelectionRecord, TrainingRecord
from musel_ros.selection import STRATEGIES, LearningProgressConfig, Selector, check_request, learning_progress_record
from musel_ros.settings import setting
from musel_ros.task import TaskSpace
from musel_ros.world import ARM_MODES, TASKS, PushWorld, WorldConfig

INIT_STRATEGY = "init"      # strategy name of the m_init random experiences
INIT_STREAM, SELECT_STREAM = 0, 1  # SeedSequence streams of a run seed


@dataclass(frozen=True)
class RunConfig:
    """One run of Algorithm 1; defaults from the paper (Sec. 4.1) where it gives them."""

    task: str = setting("one_sphere", f"task: {', '.join(TASKS)}")
    strategy: str = setting("musel", f"selection strategy: {', '.join(STRATEGIES)}")
    seed: int = setting(0, "run seed: initial experiences, model initialisation and every selection")
    n_iter: int = setting(3000, "active-learning iterations (paper: 3000)")
    m_init: int = setting(1, "random experiences before the first iteration (paper: 1)")
    m_cand: int = setting(500, "candidates sampled per iteration (paper: 500)")
    k: int = setting(1, "inputs selected and executed per iteration (paper: 1)")
    eval_every: int = setting(100, "test-RMSE evaluation every this many iterations (and after the last)")
    grid: tuple[int, ...] = setting((), "test grid points per axis (alpha x y); empty: the paper's grid of the task")
    grid_workers: int = setting(2, "worker processes that simulate a missing test grid")
    arm_mode: str = setting("full", f"arm mode of the world: {', '.join(ARM_MODES)}")
    lp_log_every: int = setting(10, "log the LP of every region every this many training rounds (7^3 values)")

    def __post_init__(self):
        if self.task not in TASKS:
            raise ValueError(f"task must be one of {', '.join(TASKS)}, got {self.task!r}")
        if self.arm_mode not in ARM_MODES:
            raise ValueError(f"arm_mode must be one of {', '.join(ARM_MODES)}, got {self.arm_mode!r}")
        check_request(self.strategy, self.m_cand, self.k)
        if self.seed < 0:
            raise ValueError(f"seed must be >= 0, got {self.seed}")
        minimums = {"n_iter": 0, "m_init": 1, "eval_every": 1, "grid_workers": 1, "lp_log_every": 1}
        for name, minimum in minimums.items():
            if getattr(self, name) < minimum:
                raise ValueError(f"{name} must be at least {minimum}, got {getattr(self, name)}")
        if self.grid and (len(self.grid) != 3 or min(self.grid) < 1):
            raise ValueError(f"grid must be 3 positive point counts (alpha x y), got {list(self.grid)}")

    def world_config(self) -> WorldConfig:
        return WorldConfig(task=self.task, arm_mode=self.arm_mode)


def stream_seed(seed: int, stream: int, index: int = 0) -> int:
    """A 63-bit seed for one purpose (stream) and step (index) of a run, independent of the others."""
    return int(np.random.SeedSequence([seed, stream, index]).generate_state(2, np.uint64)[0] >> np.uint64(1))


Sink = Callable[[object], None]


class Backend(Protocol):
    """Where the world, the learner and the selector run."""

    task_space: TaskSpace

    def reset(self, seed: int) -> None: ...
    def push(self, raw: np.ndarray) -> tuple[np.ndarray, np.ndarray]: ...          # effects k x 2, settled k
    def add(self, raw: np.ndarray, effects: np.ndarray) -> None: ...
    def train(self) -> TrainingRecord: ...
    def select(self, strategy: str, m_cand: int, k: int, seed: int) -> SelectionRecord: ...
    def predict_mean(self, raw: np.ndarray) -> np.ndarray: ...                      # N x 2


class InProcessBackend:
    """The musel_ros core called directly: the same steps the nodes perform, in the same order, without ROS."""

    def __init__(self, world: WorldConfig, model: ModelConfig = ModelConfig(),
                 progress: LearningProgressConfig = LearningProgressConfig(), sink: Sink | None = None):
        self.world = PushWorld(world)
        self.task_space = self.world.task_space
        self.model_config, self.progress_config = model, progress
        self.sink = sink or (lambda record: None)
        self.reset(model.seed)

    def close(self):
        self.world.close()

    def reset(self, seed: int) -> None:
        self.model = EffectModel(self.task_space, dataclasses.replace(self.model_config, seed=seed))
        self.selector = Selector(self.task_space, self.progress_config)
        self.rounds = 0

    def push(self, raw):
        outcomes = self.world.push_batch(raw)
        return np.array([o.effect for o in outcomes]), np.array([o.settled for o in outcomes])

    def add(self, raw, effects):
        self.model.add(raw, effects)

    def train(self) -> TrainingRecord:
        result = self.model.train_round()
        self.rounds += 1
        return TrainingRecord(self.rounds, self.model.n_samples, result.samples_trained, result.loss,
                              result.wall_time, result.incident)

    def select(self, strategy, m_cand, k, seed) -> SelectionRecord:
        # The selector node's order: learner errors -> LP update -> candidates -> sigma -> choose.
        train_raw = self.model.inputs
        if self.selector.observe(self.rounds, train_raw, self.model.training_errors()):
            self.sink(learning_progress_record(self.selector))
        rng = np.random.default_rng(seed)
        candidates = self.selector.sample(m_cand, rng)
        sigma = self.model.predict(candidates).sigma
        selection, _ = self.selector.choose(strategy, k, candidates, train_raw, sigma, rng)
        return SelectionRecord(candidates[selection.picks], selection.pick_sigma, selection.pick_min_distance,
                               selection.pick_learning_progress, selection.pick_utility)

    def predict_mean(self, raw):
        return self.model.predict(raw).mean


def evaluate(backend: Backend, grid: TestGrid, iteration: int, n_train: int) -> EvaluationRecord:
    """RMSE over every test point and both effect components (Sec. 4.1)."""
    error = backend.predict_mean(grid.inputs) - grid.effects
    return EvaluationRecord(iteration, n_train, len(grid.inputs), float(np.sqrt(np.mean(error ** 2))),
                            np.sqrt(np.mean(error ** 2, axis=0)))


@dataclass(frozen=True)
class Resumption:
    """Where a resumed run picks up: the last complete iteration and the experiences logged up to it."""

    iteration: int
    experiences: int


class ServiceError(RuntimeError):
    """A backend step whose service is missing, did not answer in time, or answered success=false.

    unavailable: the node is gone or silent (waiting for it and rebuilding can help), not a refused request.
    Defined here, without ROS, so that callers of the loop can catch it whatever the backend."""

    def __init__(self, message: str, unavailable: bool = True):
        super().__init__(message)
        self.unavailable = unavailable


class ReplayMismatch(RuntimeError):
    """A replayed selection differs from the logged one: the log is not from this configuration or code."""


def logged_iterations(rows: list[dict], m_init: int, k: int) -> dict[int, tuple[np.ndarray, np.ndarray]]:
    """Experience rows (run log order) -> iteration -> (inputs, effects) for the complete iterations 0..J.

    Iteration 0 is complete with m_init experiences, the others with k; everything after the first incomplete
    or missing iteration is dropped (it is redone on resume)."""
    by_iteration: dict[int, list[dict]] = {}
    for row in rows:
        by_iteration.setdefault(int(row["iteration"]), []).append(row)
    logged = {}
    for iteration in range(len(by_iteration)):
        group = by_iteration.get(iteration, [])
        if len(group) != (m_init if iteration == 0 else k):
            break
        logged[iteration] = (np.array([[r["alpha"], r["pos_x"], r["pos_y"]] for r in group]),
                             np.array([[r["effect_dx"], r["effect_dy"]] for r in group]))
    return logged


def replay(backend: Backend, config: RunConfig, logged: dict[int, tuple[np.ndarray, np.ndarray]],
           progress: bool = True) -> Resumption:
    """Rebuild the learner's and selector's state from logged experiences by redoing the run without pushing.

    logged maps iteration -> (inputs k x 3, effects k x 2) for iterations 0..J (0: the m_init random ones). Every
    training round and selection is repeated in the original order (training and selection are deterministic), so
    the state after the replay equals the one the interrupted run had; each replayed selection is checked against
    the logged inputs. Pushes are not repeated: their effects come from the log."""
    backend.reset(config.seed)
    inputs, effects = logged[0]
    backend.add(inputs, effects)
    count = len(inputs)
    last = max(logged)
    for iteration in tqdm(range(1, last + 1), desc="replaying the log", unit="it", disable=not progress):
        backend.train()
        chosen = backend.select(config.strategy, config.m_cand, config.k,
                                stream_seed(config.seed, SELECT_STREAM, iteration))
        inputs, effects = logged[iteration]
        if not np.array_equal(chosen.inputs, inputs):
            raise ReplayMismatch(f"iteration {iteration}: the replay selects {chosen.inputs.tolist()}, the log "
                                 f"holds {inputs.tolist()}; was the run made with other settings or code?")
        backend.add(inputs, effects)
        count += len(inputs)
    return Resumption(last, count)


def run_loop(backend: Backend, config: RunConfig, grid: TestGrid, sink: Sink, progress: bool = True,
             resume: Resumption | None = None) -> int:
    """Algorithm 1. Every record goes to sink as soon as it exists; returns the number of experiences.

    With resume (after `replay`), the loop continues after resume.iteration instead of starting over.
    A KeyboardInterrupt propagates after the records so far were handed to the sink."""
    space = backend.task_space
    if resume is None:
        n_experiences, first = initial_experiences(backend, config, sink), 1
    else:
        n_experiences, first = resume.experiences, resume.iteration + 1
    latest_rmse = np.nan
    bar = tqdm(total=config.n_iter, initial=first - 1, desc=f"{config.task} {config.strategy} seed {config.seed}",
               unit="it", disable=not progress, smoothing=0.05)
    for iteration in range(first, config.n_iter + 1):
        t0 = time.perf_counter()
        status = backend.train()
        t1 = time.perf_counter()
        chosen = backend.select(config.strategy, config.m_cand, config.k,
                                stream_seed(config.seed, SELECT_STREAM, iteration))
        t2 = time.perf_counter()
        effects, settled = backend.push(chosen.inputs)
        t3 = time.perf_counter()
        backend.add(chosen.inputs, effects)
        sink(status)
        for j, (raw, effect) in enumerate(zip(chosen.inputs, effects)):
            sink(ExperienceRecord(iteration, config.strategy, raw, space.encode(raw)[0], effect,
                                  float(chosen.sigma[j]), float(chosen.min_distance[j]),
                                  float(chosen.learning_progress[j]), float(chosen.utility[j]), bool(settled[j]),
                                  t1 - t0, t2 - t1, (t3 - t2) / len(effects)))
            n_experiences += 1
        if status.incident:
            bar.write(f"iteration {iteration}: {status.incident}")
        if iteration % config.eval_every == 0 or iteration == config.n_iter:
            evaluation = evaluate(backend, grid, iteration, n_experiences)
            latest_rmse = evaluation.rmse
            sink(evaluation)
        bar.set_postfix(n=n_experiences, rmse_mm=f"{1e3 * latest_rmse:.2f}", refresh=False)
        bar.update()
    bar.close()
    if config.n_iter == 0:
        sink(evaluate(backend, grid, 0, n_experiences))
    return n_experiences


def initial_experiences(backend: Backend, config: RunConfig, sink: Sink) -> int:
    """Algorithm 1, lines 1-3: a fresh model and m_init random experiences; returns how many."""
    space = backend.task_space
    backend.reset(config.seed)
    init_inputs = space.sample(config.m_init, np.random.default_rng(stream_seed(config.seed, INIT_STREAM)))
    started = time.perf_counter()
    effects, settled = backend.push(init_inputs)
    push_time = (time.perf_counter() - started) / len(init_inputs)
    backend.add(init_inputs, effects)
    for raw, effect, ok in zip(init_inputs, effects, settled):
        sink(ExperienceRecord(0, INIT_STRATEGY, raw, space.encode(raw)[0], effect, np.nan, np.nan, np.nan, np.nan,
                              bool(ok), 0.0, 0.0, push_time))
    return len(init_inputs)
