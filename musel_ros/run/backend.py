"""Where a run's world, learner and selector live: the Backend protocol that Algorithm 1 drives, its errors, and
the seed streams every backend derives its random draws from (so the same seed gives the same run on either)."""
from __future__ import annotations

from pathlib import Path
from typing import Callable, Protocol

import numpy as np

from musel_ros.records import ExecutionRecord, SelectionRecord, TrainingRecord
from musel_ros.task import TaskSpace

INIT_STREAM, SELECT_STREAM = 0, 1  # SeedSequence streams of a run seed

Sink = Callable[[object], None]   # receives every record of a run as soon as it exists


def stream_seed(seed: int, stream: int, index: int = 0) -> int:
    """A 63-bit seed for one purpose (stream) and step (index) of a run, independent of the others."""
    return int(np.random.SeedSequence([seed, stream, index]).generate_state(2, np.uint64)[0] >> np.uint64(1))


class ServiceError(RuntimeError):
    """A backend step whose service is missing, did not answer in time, or answered success=false.

    unavailable: the node is gone or silent (waiting for it and rebuilding can help), not a refused request.
    node_fault: the node answered with an internal error of its own (another node of its kind may succeed).
    Defined here, without ROS, so that callers of the loop can catch it whatever the backend."""

    def __init__(self, message: str, unavailable: bool = True, node_fault: bool = False):
        super().__init__(message)
        self.unavailable, self.node_fault = unavailable, node_fault


class Backend(Protocol):
    """The world, the learner and the selector of a run (musel_ros.run.in_process, musel_ros.ros.graph_backend)."""

    task_space: TaskSpace
    world_hash: str     # config hash of the world that pushes (musel_ros.world.config.WorldConfig.config_hash)

    def set_effect_spread(self, spread: np.ndarray) -> None: ...  # each effect's spread on the run's test set
    # (empty: none): every later reset's model scales the effects of no declared scale by it (musel_ros.model.scales)
    def reset(self, seed: int) -> None: ...
    def execute(self, raw: np.ndarray) -> ExecutionRecord: ...   # k inputs run on the task, in the order of raw's rows
    def add(self, raw: np.ndarray, effects: np.ndarray) -> None: ...
    def train(self) -> TrainingRecord: ...
    def select(self, strategy: str, m_cand: int, k: int, seed: int, shown: int = 0) -> SelectionRecord: ...
    # shown: also return the first `shown` candidates and their utility (for the viewer markers)
    def predict(self, raw: np.ndarray) -> tuple[np.ndarray, np.ndarray, np.ndarray]: ...  # mean, std N x (effects); sigma N
    def save_model(self, path: Path) -> None: ...  # the model's checkpoint file at path (the run folder's model.pt)
    def configuration(self) -> dict: ...     # what the run record says about where the run ran
    def settings(self) -> dict: ...          # the effective learner and selector settings, by name
    def attach(self, writer) -> None: ...     # route LP snapshots to writer (and live topics, where there are any)
    def wait_until_ready(self, timeout: float) -> None: ...  # raise ServiceError(unavailable) if not in time
    def acquire(self, run_id: str, holder: str) -> None: ...  # take the graph for one run, or ServiceError (lease)
    def release(self) -> None: ...            # give it back at the end
    def close(self) -> None: ...


class Stoppable:
    """A Backend whose run stops at its next training round once `stop()` returns True, as Ctrl-C stops it: the
    KeyboardInterrupt raised there leaves a complete, resumable log (musel_ros.run.execute). The round in
    progress, its selection, execution and log records finish first."""

    def __init__(self, backend: Backend, stop: Callable[[], bool]):
        self._backend, self._stop = backend, stop

    def train(self) -> TrainingRecord:
        if self._stop():
            raise KeyboardInterrupt
        return self._backend.train()

    def __getattr__(self, name: str):
        return getattr(self._backend, name)
