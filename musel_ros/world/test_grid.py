"""Test grids (paper Sec. 4.1): every input of a regular grid over the allowed input space, executed once.

A push world's grid is simulated once, with worker processes, and cached on disk keyed by the world configuration's
hash and the grid shape, so every run and every seed evaluates against the same effects without re-simulating
them; only the workers load the simulator, so finding and loading a cached grid needs no pybullet. A task of your
own (musel_ros.tasks) has its grid executed in this process, cached by its name, hash and the shape.
"""
from __future__ import annotations

import multiprocessing
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from tqdm import tqdm

from musel_ros import numerics
from musel_ros.settings import to_dict
from musel_ros.tasks import PushTaskRef
from musel_ros.world.config import WorldConfig

PAPER_GRID_SHAPES = {"one_sphere": (25, 20, 20), "two_sphere": (20, 25, 25),  # alpha x pos_x x pos_y (paper)
                     "box": (9, 12, 12, 5)}  # alpha x pos_x x pos_y x offset: beyond the paper, its own grid
CACHE_ENV = "MUSEL_CACHE_DIR"
CHUNK_ROWS = 16  # pushes per worker task: small enough for a smooth progress bar
GRID_RETRIES = 3  # a grid point whose execution failed is executed again up to this many times


@dataclass(frozen=True)
class TestGrid:
    """Grid inputs (N raw rows) with their effects (N rows) and whether each execution came to rest."""

    inputs: np.ndarray
    effects: np.ndarray
    settled: np.ndarray
    path: Path


def default_cache_dir() -> Path:
    return Path(os.environ.get(CACHE_ENV, Path.home() / ".cache" / "musel"))


def grid_path(task: str, config_hash: str, shape: tuple[int, ...], cache_dir: Path | None = None) -> Path:
    # Grids simulated with the CPU's own kernels (numerics opt-out) differ in the last bits: kept apart.
    native = "-native" if numerics.native() else ""
    name = f"grid-{task}-{config_hash}-{'x'.join(map(str, shape))}{native}.npz"
    return (cache_dir or default_cache_dir()) / name


_worker_world = None  # the PushWorld of this worker process


def _init_worker(config: WorldConfig):
    from musel_ros.world.push import PushWorld

    global _worker_world
    _worker_world = PushWorld(config)


def _push_chunk(rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    outcomes = _worker_world.push_batch(rows)
    return np.array([o.effect for o in outcomes]), np.array([o.settled for o in outcomes])


def simulate(config: WorldConfig, inputs: np.ndarray, workers: int = 2, progress: bool = True,
             desc: str = "pushes") -> tuple[np.ndarray, np.ndarray]:
    """Push every row of inputs (N rows) with `workers` processes; returns effects (N rows) and settled (N,)."""
    chunks = [inputs[i:i + CHUNK_ROWS] for i in range(0, len(inputs), CHUNK_ROWS)]
    bar = tqdm(total=len(inputs), desc=desc, unit="push", disable=not progress, smoothing=0.05)
    results = []
    if workers <= 1:
        _init_worker(config)
        for chunk in chunks:
            results.append(_push_chunk(chunk))
            bar.update(len(chunk))
    else:
        # spawn: each worker starts its own pybullet client, independent of any state in this process.
        with multiprocessing.get_context("spawn").Pool(workers, _init_worker, (config,)) as pool:
            for chunk, result in zip(chunks, pool.imap(_push_chunk, chunks)):
                results.append(result)
                bar.update(len(chunk))
    bar.close()
    return np.concatenate([r[0] for r in results]), np.concatenate([r[1] for r in results])


def load_or_create(config: WorldConfig, shape: tuple[int, int, int] | None = None, workers: int = 2,
                   cache_dir: Path | None = None, progress: bool = True) -> TestGrid:
    """The cached grid for this configuration and shape (the paper's shape by default), simulated if missing."""
    shape = tuple(shape or PAPER_GRID_SHAPES[config.task])
    path = grid_path(config.task, config.config_hash(), shape, cache_dir)
    if path.exists():
        return _load(path)
    inputs = config.task_space().grid(shape)
    effects, settled = simulate(config, inputs, workers, progress, desc=f"test grid {'x'.join(map(str, shape))}")
    return _save(path, inputs, effects, settled, shape, str(to_dict(config)))


def planned(task_ref, shape=None) -> tuple[Path, int]:
    """(the cache file, the number of points) of a run's test grid: the task's grid shape unless one is given."""
    if isinstance(task_ref, PushTaskRef):
        world = task_ref.world
        shape = tuple(shape or PAPER_GRID_SHAPES[world.task])
        return grid_path(world.task, world.config_hash(), shape), len(world.task_space().grid(shape))
    task = task_ref.task
    shape = tuple(int(n) for n in (shape or getattr(task, "test_grid", ())))
    return grid_path(task.name, task.config_hash(), shape), len(task.task_space.grid(shape)) if shape else 0


def load_for(task_ref, shape=None, workers: int = 2, progress: bool = True) -> TestGrid:
    """The test grid of a run's task (musel_ros.tasks): a push world's simulated by workers, a task of your own's
    executed here (its test_grid shape by default)."""
    if isinstance(task_ref, PushTaskRef):
        return load_or_create(task_ref.world, shape, workers=workers, progress=progress)
    shape = shape or getattr(task_ref.task, "test_grid", None)
    if not shape:
        raise ValueError(f"task {task_ref.name} names no test grid of its own (test_grid): give --grid, a count per "
                         f"input {task_ref.task.task_space.columns}")
    return load_or_execute(task_ref.task, shape, progress=progress)


def load_or_execute(task, shape, cache_dir: Path | None = None, progress: bool = True) -> TestGrid:
    """The cached grid of a task of your own (musel_ros.task.Task), executed in this process if missing."""
    shape = tuple(int(n) for n in shape)
    path = grid_path(task.name, task.config_hash(), shape, cache_dir)
    if path.exists():
        return _load(path)
    inputs = task.task_space.grid(shape)  # ValueError for a shape of another length
    if not len(inputs):
        raise ValueError(f"the test grid {'x'.join(map(str, shape))} of task {task.name} has no point in its input space")
    effects, settled = [], []
    for start in tqdm(range(0, len(inputs), CHUNK_ROWS), desc=f"test grid {'x'.join(map(str, shape))}",
                      unit="chunk", disable=not progress):
        chunk_effects, chunk_settled = _measured(task, inputs[start:start + CHUNK_ROWS])
        effects.append(chunk_effects)
        settled.append(chunk_settled)
    return _save(path, inputs, np.concatenate(effects), np.concatenate(settled), shape, task.name)


def _measured(task, rows: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The effects and settled flags of rows, an execution that failed (ExecutionRecord.failures) executed again up
    to GRID_RETRIES times: a test grid is the truth every run is measured against, so each point needs a measured
    effect. ValueError naming the point when one keeps failing."""
    outcome = task.execute(rows)
    effects, settled = np.array(outcome.effects, dtype=float), np.array(outcome.settled, dtype=bool)
    failed = outcome.failed
    for _ in range(GRID_RETRIES):
        if not failed.any():
            break
        again = task.execute(rows[failed])
        effects[failed], settled[failed] = again.effects, again.settled
        reasons = np.array(again.failures or ("",) * len(again.effects), dtype=object)
        failed[np.flatnonzero(failed)] = again.failed
        last = reasons[again.failed]
    if failed.any():
        raise ValueError(f"test grid point {rows[failed][0].tolist()} failed {GRID_RETRIES + 1} times (last: "
                         f"{last[0]}); make the task's execution succeed there or give another --grid")
    return effects, settled


def _load(path: Path) -> TestGrid:
    with np.load(path) as data:
        return TestGrid(data["inputs"], data["effects"], data["settled"], path)


def _save(path: Path, inputs, effects, settled, shape, config_text: str) -> TestGrid:
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_suffix(".tmp.npz")
    np.savez(tmp, inputs=inputs, effects=effects, settled=settled, shape=np.array(shape), config=np.array(config_text))
    os.replace(tmp, path)  # atomic: a crash never leaves a half-written grid under the real name
    return TestGrid(inputs, effects, settled, path)
