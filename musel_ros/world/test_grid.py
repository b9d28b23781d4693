"""The push world's test grids (paper Sec. 4.1): the paper's grid shapes, and the pushes of a grid simulated in
parallel worker processes, plugged into the grid of any task (musel_ros.task.test_grid) as the push tasks' GridSource.
Only the workers load the simulator, so finding and loading a cached grid needs no pybullet."""
from __future__ import annotations

import multiprocessing
from pathlib import Path

import numpy as np
from tqdm import tqdm

from musel_ros.task import test_grid as grids
from musel_ros.settings import to_dict
from musel_ros.world.config import WorldConfig

PAPER_GRID_SHAPES = {"one_sphere": (25, 20, 20), "two_sphere": (20, 25, 25),  # alpha x pos_x x pos_y (paper)
                     "box": (9, 12, 12, 5)}  # alpha x pos_x x pos_y x offset: beyond the paper, its own grid
CHUNK_ROWS = grids.CHUNK_ROWS  # pushes per worker task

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


class PushGrid:
    """The GridSource (musel_ros.task.test_grid) of a push world: the paper's shape by default, simulated in parallel."""

    def __init__(self, config: WorldConfig):
        self.config, self.name = config, config.task

    def config_hash(self) -> str:
        return self.config.config_hash()

    def has_own_grid(self) -> bool:
        return True  # the paper's

    def grid_shape(self, shape=None) -> tuple[int, ...]:
        return tuple(shape or PAPER_GRID_SHAPES[self.config.task])

    def grid_inputs(self, shape: tuple[int, ...]) -> np.ndarray:
        return self.config.task_space().grid(shape)

    def execute_grid(self, inputs: np.ndarray, workers: int, progress: bool) -> tuple[np.ndarray, np.ndarray]:
        # A grid of a few chunks is quicker in this process than through a pool of freshly spawned workers.
        workers = 1 if len(inputs) <= 4 * CHUNK_ROWS else workers
        return simulate(self.config, inputs, workers, progress, desc=f"test grid of {len(inputs)} pushes")

    def grid_note(self) -> str:
        return str(to_dict(self.config))


def load_or_create(config: WorldConfig, shape: tuple[int, ...] | None = None, workers: int = 2,
                   cache_dir: Path | None = None, progress: bool = True) -> grids.TestGrid:
    """The cached grid of this world and shape (the paper's shape by default), simulated if missing."""
    return grids.load(PushGrid(config), shape, workers, progress, cache_dir)
