"""Test grids of any task (paper Sec. 4.1): every input of a regular grid over the task's input space, executed once
and cached on disk, keyed by the task's name, its configuration hash and the grid's shape, so that every run and
every seed is measured against the same effects without executing them again.

How a grid is executed is the task's business: a run's task reference (musel_ros.run.task_refs) says its grid's shape and
executes its inputs (the push tasks simulate them in worker processes, musel_ros.world.test_grid; a task of your
own, or the graph's served task, executes them through its `execute`, here: `execute_in_chunks`). Finding and
loading a cached grid executes nothing.
"""
from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Protocol

import numpy as np
from tqdm import tqdm

from musel_ros import numerics

CACHE_ENV = "MUSEL_CACHE_DIR"
CHUNK_ROWS = 16   # inputs per execute (or worker task): small enough for a smooth progress bar
GRID_RETRIES = 3  # a grid point whose execution failed is executed again up to this many times


@dataclass(frozen=True)
class TestGrid:
    """Grid inputs (N raw rows) with their effects (N rows) and whether each execution came to rest."""

    __test__ = False  # not a pytest test class

    inputs: np.ndarray
    effects: np.ndarray
    settled: np.ndarray
    path: Path


class GridSource(Protocol):
    """What a run's task reference (musel_ros.run.task_refs) tells the grid: its cache key and how its inputs execute."""

    name: str

    def config_hash(self) -> str: ...
    def has_own_grid(self) -> bool: ...                       # the task names a grid shape of its own
    def grid_shape(self, shape=None) -> tuple[int, ...]: ...   # the shape given, else the task's own (ValueError)
    def grid_inputs(self, shape: tuple[int, ...]) -> np.ndarray: ...
    def execute_grid(self, inputs: np.ndarray, workers: int, progress: bool) -> tuple[np.ndarray, np.ndarray]: ...
    def grid_note(self) -> str: ...                           # what the cache file records of the configuration


def default_cache_dir() -> Path:
    return Path(os.environ.get(CACHE_ENV, Path.home() / ".cache" / "musel"))


def grid_path(task: str, config_hash: str, shape: tuple[int, ...], cache_dir: Path | None = None) -> Path:
    # Grids simulated with the CPU's own kernels (numerics opt-out) differ in the last bits: kept apart.
    native = "-native" if numerics.native() else ""
    name = f"grid-{task}-{config_hash}-{'x'.join(map(str, shape))}{native}.npz"
    return (cache_dir or default_cache_dir()) / name


def planned(source: GridSource, shape=None, cache_dir: Path | None = None) -> tuple[Path, int]:
    """(the cache file, the number of points) of a task's test grid: its own shape unless one is given."""
    shape = source.grid_shape(shape)
    return grid_path(source.name, source.config_hash(), shape, cache_dir), len(source.grid_inputs(shape))


def load(source: GridSource, shape=None, workers: int = 2, progress: bool = True,
         cache_dir: Path | None = None) -> TestGrid:
    """The cached test grid of a task (its own shape unless one is given), executed first if missing."""
    shape = source.grid_shape(shape)
    path = grid_path(source.name, source.config_hash(), shape, cache_dir)
    if path.exists():
        with np.load(path) as data:
            return TestGrid(data["inputs"], data["effects"], data["settled"], path)
    inputs = source.grid_inputs(shape)
    if not len(inputs):
        raise ValueError(f"the test grid {'x'.join(map(str, shape))} of task {source.name} has no point in its input "
                         "space")
    effects, settled = source.execute_grid(inputs, workers, progress)
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npz")
    np.savez(tmp, inputs=inputs, effects=effects, settled=settled, shape=np.array(shape),
             config=np.array(source.grid_note()))
    os.replace(tmp, path)  # atomic: a crash never leaves a half-written grid under the real name
    return TestGrid(inputs, effects, settled, path)


def execute_in_chunks(task, inputs: np.ndarray, progress: bool = True) -> tuple[np.ndarray, np.ndarray]:
    """Effects and settled flags of the inputs through task.execute (musel_ros.task.Task), CHUNK_ROWS at a time."""
    effects, settled = [], []
    for start in tqdm(range(0, len(inputs), CHUNK_ROWS), desc=f"test grid of {len(inputs)} points", unit="chunk",
                      disable=not progress):
        chunk_effects, chunk_settled = _measured(task, inputs[start:start + CHUNK_ROWS])
        effects.append(chunk_effects)
        settled.append(chunk_settled)
    return np.concatenate(effects), np.concatenate(settled)


def _measured(task, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The effects and settled flags of rows, an execution that failed (ExecutionRecord.failures) executed again up
    to GRID_RETRIES times: a test grid is the truth every run is measured against, so each point needs a measured
    effect. ValueError naming the point when one keeps failing."""
    outcome = task.execute(rows)
    effects, settled = np.array(outcome.effects, dtype=float), np.array(outcome.settled, dtype=bool)
    failed, last = outcome.failed, np.array(outcome.reasons, dtype=object)
    for _ in range(GRID_RETRIES):
        if not failed.any():
            break
        again = task.execute(rows[failed])
        effects[failed], settled[failed] = again.effects, again.settled
        last[failed] = again.reasons
        failed[np.flatnonzero(failed)] = again.failed
    if failed.any():
        first = int(np.flatnonzero(failed)[0])
        raise ValueError(f"test grid point {rows[first].tolist()} failed {GRID_RETRIES + 1} times (last: "
                         f"{last[first]}); make the task's execution succeed there or give another --grid")
    return effects, settled


class TaskGrid:
    """The GridSource of a task executed through its `execute` (musel_ros.task.Task): a task of your own, or the
    graph's served task (musel_ros.ros.graph_backend); its shape from the task's `test_grid` unless one is given."""

    def __init__(self, task):
        self.task, self.name = task, task.name

    def config_hash(self) -> str:
        return self.task.config_hash()

    def has_own_grid(self) -> bool:
        return bool(getattr(self.task, "test_grid", None))

    def grid_shape(self, shape=None) -> tuple[int, ...]:
        shape = shape or getattr(self.task, "test_grid", None)
        if not shape:
            raise ValueError(f"task {self.name} names no test grid of its own (test_grid): give --grid, a count per "
                             f"input {self.task.task_space.columns}")
        return tuple(int(n) for n in shape)

    def grid_inputs(self, shape: tuple[int, ...]) -> np.ndarray:
        return self.task.task_space.grid(shape)  # ValueError for a shape of another length

    def execute_grid(self, inputs: np.ndarray, workers: int, progress: bool) -> tuple[np.ndarray, np.ndarray]:
        return execute_in_chunks(self.task, inputs, progress)

    def grid_note(self) -> str:
        return self.name
