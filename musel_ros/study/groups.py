"""A lockstep group of a study as a process: its --group SPEC file, the `musel-run --group` command line that runs
it (the runs inside are exactly `musel-run --in-process` runs, bitwise), the environment it runs in, how a study
forms its groups, and the progress a group's log shows.

Each group process gets one torch/BLAS thread (``OMP_NUM_THREADS=1``): with the default two threads on this 2-core
machine, busy processes oversubscribe the cores: measured, a training round took ~270 ms instead of 2.5 ms and a
100-iteration run 48 s instead of 4.8 s. The thread count also changes the last bits of the results (another RMSE
after 100 iterations), so every run of a study uses the same one.
"""
from __future__ import annotations

import math
import os
import re
import sys
from pathlib import Path
from typing import Sequence

import numpy as np
import yaml

from musel_ros.run.config import RunConfig
from musel_ros.settings import to_dict
from musel_ros.study.presets import run_id

RUN_ENV = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}
PROGRESS_LINE = re.compile(r"lockstep group of \d+: iteration (\d+)/(\d+)")


def group_command(spec: Path, runs_dir: Path, python: str = sys.executable) -> list[str]:
    """`musel-run --group SPEC` into runs_dir, its timing rows beside the spec (timing_path)."""
    return [python, "-m", "musel_ros.orchestrator", "--group", str(spec), "--runs-dir", str(runs_dir), "--no-progress",
            "--timing", str(timing_path(spec))]


def timing_path(spec: Path) -> Path:
    """Where the group of this spec writes its timing rows (musel_ros.run.lockstep.TIMING_COLUMNS)."""
    return Path(spec).with_suffix(".timing.csv")


def group_spec(configs: Sequence[RunConfig]) -> str:
    """The --group SPEC file of these runs (YAML): every run setting spelled out."""
    return yaml.safe_dump({"runs": [{"run_id": run_id(c), "run": to_dict(c)} for c in configs]}, sort_keys=False)


def form_groups(configs: Sequence[RunConfig], group_size: int, workers: int) -> list[list[RunConfig]]:
    """Lockstep groups of at most group_size runs with the same RunConfig.lockstep_key, near-equal in size, and
    (where there are enough runs) a multiple of `workers` groups per key, so that the workers end together."""
    by_key: dict[tuple, list[RunConfig]] = {}
    for config in configs:
        by_key.setdefault(config.lockstep_key(), []).append(config)
    groups = []
    for members in by_key.values():
        count = math.ceil(len(members) / group_size)
        if count % workers:
            count = min(len(members), count + workers - count % workers)
        bounds = np.linspace(0, len(members), count + 1).round().astype(int)
        groups += [members[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
    return sorted(groups, key=len, reverse=True)


def last_progress(log: Path) -> tuple[int, int] | None:
    """(iteration, n_iter) of the last progress line a group wrote (musel_ros.run.lockstep), if any yet."""
    try:
        with open(log, "rb") as f:
            f.seek(max(0, f.seek(0, os.SEEK_END) - 4096))
            tail = f.read().decode(errors="replace")
    except OSError:
        return None
    found = PROGRESS_LINE.findall(tail)
    return (int(found[-1][0]), int(found[-1][1])) if found else None
