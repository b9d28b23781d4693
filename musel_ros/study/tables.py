"""The tables every part of a study reads: the completed runs of a study folder (RunInfo), the statistics they
are summarised by (mean and SEM over seeds, the RMSE-AUC) and the CSV writer. SEM = sample std (ddof=1) / sqrt(n),
NaN for n = 1. Only completed runs count.

A task's RMSE is in its effects' unit (the push tasks: m) where they share one, else the normalised RMSE
(musel_ros.task.units); RunInfo.unit says which, and RunInfo.measure what it measures (the test grid, a held-out
set or the prequential error: musel_ros.run.measures)."""
from __future__ import annotations

import csv
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

import numpy as np
import yaml

from musel_ros.run.config import label, parse_label
from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.settings import from_dict, to_dict
from musel_ros.selection.strategies import STRATEGIES
from musel_ros.study import StudyError
from musel_ros.task import TaskSpace
from musel_ros.run.task_refs import is_spec
from musel_ros.task.units import METRE, NORMALISED, measure_unit
from musel_ros.world.config import TASKS, WorldConfig

RUNS_DIR = "runs"
STUDY_FILE = "study.yaml"  # the study's plan and, per invocation of `run`, its timings (musel_ros.study.runner)


@dataclass(frozen=True)
class RunInfo:
    """A completed run of a study folder."""

    run_id: str
    path: Path
    task: str            # a push task's name, or the name of a task of your own
    strategy: str
    seed: int
    n_iter: int
    k: int
    world: dict          # the push world's configuration ({} for a task of your own)
    effects: tuple = (("dx", METRE), ("dy", METRE))  # (name, unit) of each effect dimension
    unit: str = METRE    # of the run's RMSE figure (musel_ros.task.units.measure_unit)
    measure: str = "grid"  # what the figure measures (musel_ros.run.measures; runs of before: their test grid)

    def world_config(self) -> WorldConfig:
        return from_dict(WorldConfig, self.world)

    def metrics(self) -> tuple[np.ndarray, np.ndarray]:
        """(iterations, RMSE in `unit`: the RMSE, or the normalised RMSE for mixed units) of its evaluations."""
        evaluations = RunFolder(self.path).evaluations()
        return (np.array([e.iteration for e in evaluations], dtype=int),
                np.array([figure(self, e) for e in evaluations], dtype=float))


def figure(run: RunInfo, evaluation) -> float:
    """The run's RMSE figure of one evaluation: its RMSE, or its normalised RMSE for a task of mixed units."""
    return evaluation.nrmse if run.unit == NORMALISED else evaluation.rmse


def require_study(study_dir: Path) -> Path:
    study_dir = Path(study_dir)
    if not (study_dir / RUNS_DIR).is_dir():
        raise StudyError(f"no study at {study_dir} (no {RUNS_DIR}/ folder in it)")
    return study_dir


def discover_runs(study_dir: Path) -> tuple[list[RunInfo], list[str]]:
    """(completed runs sorted by task, strategy, seed; names of run folders that are not completed)."""
    study_dir = require_study(study_dir)
    runs, unfinished = [], []
    for path in sorted(p for p in (study_dir / RUNS_DIR).iterdir() if p.is_dir()):
        folder = RunFolder(path)
        if folder.status() != COMPLETED:
            unfinished.append(path.name)
            continue
        try:
            record = folder.config()
            run = record["run"]
            strategy = label(run["strategy"], tuple(run.get("settings") or ()))
            own = is_spec(run["task"])
            world = {} if own else (record.get("world") or to_dict(WorldConfig(task=run["task"])))
            space = TaskSpace.from_description(record["task_space"]) if record.get("task_space") else None
            effects = tuple((d.name, d.unit) for d in space.effects) if space else RunInfo.effects
            runs.append(RunInfo(path.name, path, record.get("task_name", run["task"]), strategy, int(run["seed"]),
                                int(run["n_iter"]), int(run.get("k", 1)), world, effects,
                                measure_unit(space) if space else METRE, str(record.get("measure", "grid"))))
        except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError):
            unfinished.append(path.name)
    order = {name: i for i, name in enumerate(STRATEGIES)}
    runs.sort(key=lambda r: (TASKS.index(r.task) if r.task in TASKS else 99,
                             order.get(parse_label(r.strategy)[0], 99), r.strategy, r.seed))
    return runs, unfinished


def mean_sem(values: Sequence[float]) -> tuple[float, float, float]:
    """(mean, SEM, std) with the sample std (ddof=1); SEM and std are NaN for a single value."""
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return math.nan, math.nan, math.nan
    if len(values) == 1:
        return float(values[0]), math.nan, math.nan
    std = float(np.std(values, ddof=1))
    return float(np.mean(values)), std / math.sqrt(len(values)), std


def rmse_auc(iterations: np.ndarray, rmse: np.ndarray) -> float:
    """Trapezoid area under RMSE [m] vs iteration over the run's checkpoints [m x iterations]."""
    return float(np.trapezoid(rmse, iterations)) if len(rmse) > 1 else 0.0


def by_task_and_strategy(runs: Sequence[RunInfo]) -> dict[tuple[str, str], list[RunInfo]]:
    groups: dict[tuple[str, str], list[RunInfo]] = {}
    for run in runs:
        groups.setdefault((run.task, run.strategy), []).append(run)
    return groups


def measure_of(group: Sequence[RunInfo]) -> str:
    """What a group of runs' figures measure: 'grid', or e.g. 'grid/holdout' when it mixes measures."""
    return "/".join(sorted({run.measure for run in group}))


def write_csv(path: Path, rows: Sequence[dict], columns: Sequence[str]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(columns))
        writer.writeheader()
        for row in rows:
            writer.writerow({c: row[c] for c in columns})
    return path


def read_study_file(study_dir: Path) -> dict:
    """A study folder's study.yaml ({} where there is none or it cannot be read)."""
    try:
        return yaml.safe_load((Path(study_dir) / STUDY_FILE).read_text()) or {}
    except (OSError, yaml.YAMLError):
        return {}


def write_study_file(study_dir: Path, record: dict) -> None:
    (Path(study_dir) / STUDY_FILE).write_text(yaml.safe_dump(record, sort_keys=False))


def completed_runs(study_dir: Path, out: Callable[[str], None], who: str) -> list[RunInfo]:
    """The completed runs of a study folder (StudyError when there is none); unfinished folders are reported."""
    runs, unfinished = discover_runs(study_dir)
    if not runs:
        raise StudyError(f"no completed runs in {study_dir / RUNS_DIR}")
    if unfinished:
        out(f"{who}: {len(unfinished)} run folders not completed, left out: {', '.join(unfinished)}")
    return runs
