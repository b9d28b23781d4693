"""The timing rows of a lockstep group (musel_ros.run.lockstep): what the group writes every PROGRESS_EVERY rounds
and at its end, and what `musel-study calibrate` (musel_ros.study.calibrate) prices a study's groups from.

Columns: the rounds so far, the samples each model holds, the members still running (0 in the last row), and since
the group's start its wall seconds, its process's CPU seconds (every thread), the part of that CPU in the batched
computations (which run while the other members wait), and its world processes' CPU seconds (musel_ros.world.process).
"""
from __future__ import annotations

import csv
from pathlib import Path

PROGRESS_EVERY = 100  # rounds between a group's progress lines and timing rows
TIMING_COLUMNS = ("rounds", "samples", "members", "wall_s", "cpu_s", "batched_cpu_s", "worlds_cpu_s")


class TimingWriter:
    """Appends the rows to a CSV file, flushed at once (a stopped group keeps what it measured)."""

    def __init__(self, path: Path):
        self._file = open(path, "w", newline="")
        self._csv = csv.writer(self._file)
        self._csv.writerow(TIMING_COLUMNS)

    def write(self, rounds: int, samples: int, members: int, wall_s: float, cpu_s: float, batched_cpu_s: float,
              worlds_cpu_s: float) -> None:
        self._csv.writerow([rounds, samples, members, *(f"{v:.4f}" for v in (wall_s, cpu_s, batched_cpu_s,
                                                                             worlds_cpu_s))])
        self._file.flush()

    def close(self) -> None:
        self._file.close()


def read_timing(path: Path) -> list[dict]:
    """The rows of a timing file, as floats by column."""
    with open(path, newline="") as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]
