"""Aggregation of a study: ``summary.csv`` (test RMSE mean, SEM, std per task x strategy x checkpoint iteration,
with n_seeds), ``auc.csv`` (RMSE-AUC per task x strategy: trapezoid area under RMSE vs iteration over each run's
checkpoints, mean and SEM over seeds) and ``effects.csv`` (each effect dimension's RMSE, in its unit). SEM = sample
std (ddof=1) / sqrt(n), NaN for n = 1. Only completed runs count.

A task's RMSE is in its effects' unit (the push tasks: m) where they share one, else the normalised RMSE
(musel_ros.units); the `unit` column says which."""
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
from musel_ros.strategies import STRATEGIES
from musel_ros.study import StudyError
from musel_ros.task import TaskSpace
from musel_ros.tasks import is_spec
from musel_ros.units import METRE, NORMALISED, measure_unit
from musel_ros.world.config import TASKS, WorldConfig

RUNS_DIR = "runs"
SUMMARY_CSV, AUC_CSV, EFFECTS_CSV = "summary.csv", "auc.csv", "effects.csv"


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
    unit: str = METRE    # of the run's RMSE figure (musel_ros.units.measure_unit)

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
                                measure_unit(space) if space else METRE))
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


def _groups(runs: Sequence[RunInfo]) -> dict[tuple[str, str], list[RunInfo]]:
    groups: dict[tuple[str, str], list[RunInfo]] = {}
    for run in runs:
        groups.setdefault((run.task, run.strategy), []).append(run)
    return groups


SUMMARY_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "rmse_mean", "rmse_sem", "rmse_std", "nll_mean",
                   "within_1_sigma_mean", "within_2_sigma_mean", "sigma_error_spearman_mean", "unit")
QUALITY = ("nll", "within_1_sigma", "within_2_sigma", "sigma_error_spearman")
AUC_COLUMNS = ("task", "strategy", "n_seeds", "iteration_first", "iteration_last", "auc_mean", "auc_sem", "auc_std",
               "unit")
EFFECTS_COLUMNS = ("task", "strategy", "iteration", "effect", "unit", "n_seeds", "rmse_mean", "rmse_sem")


def summarize(runs: Sequence[RunInfo]) -> tuple[list[dict], list[dict]]:
    """(summary rows, AUC rows) with SUMMARY_COLUMNS and AUC_COLUMNS; RMSE in m, AUC in m x iterations."""
    summary, aucs = [], []
    for (task, strategy), group in _groups(runs).items():
        per_iteration: dict[int, list[float]] = {}
        quality: dict[int, list[list[float]]] = {}
        areas, firsts, lasts = [], [], []
        for run in group:
            evaluations = RunFolder(run.path).evaluations()  # metrics.csv, read once per run
            iterations = np.array([e.iteration for e in evaluations], dtype=int)
            rmse = np.array([figure(run, e) for e in evaluations], dtype=float)
            for evaluation in evaluations:
                per_iteration.setdefault(evaluation.iteration, []).append(figure(run, evaluation))
                quality.setdefault(evaluation.iteration, []).append([getattr(evaluation, q) for q in QUALITY])
            areas.append(rmse_auc(iterations, rmse))
            firsts.append(int(iterations[0]) if len(iterations) else 0)
            lasts.append(int(iterations[-1]) if len(iterations) else 0)
        for iteration in sorted(per_iteration):
            mean, sem, std = mean_sem(per_iteration[iteration])
            means = np.nanmean(quality[iteration], axis=0) if np.isfinite(quality[iteration]).any() else \
                [math.nan] * len(QUALITY)
            summary.append({"task": task, "strategy": strategy, "iteration": iteration,
                            "n_seeds": len(per_iteration[iteration]), "rmse_mean": mean, "rmse_sem": sem,
                            "rmse_std": std, **{f"{q}_mean": float(m) for q, m in zip(QUALITY, means)},
                            "unit": group[0].unit})
        mean, sem, std = mean_sem(areas)
        aucs.append({"task": task, "strategy": strategy, "n_seeds": len(group), "iteration_first": min(firsts),
                     "iteration_last": max(lasts), "auc_mean": mean, "auc_sem": sem, "auc_std": std,
                     "unit": group[0].unit})
    return summary, aucs


def effect_rows(runs: Sequence[RunInfo]) -> list[dict]:
    """EFFECTS_COLUMNS rows: each effect dimension's test RMSE (in its unit) per task x strategy x iteration."""
    rows = []
    for (task, strategy), group in _groups(runs).items():
        per_iteration: dict[int, list] = {}
        for run in group:
            for evaluation in RunFolder(run.path).evaluations():
                per_iteration.setdefault(evaluation.iteration, []).append(evaluation.rmse_per_output)
        for iteration in sorted(per_iteration):
            values = np.asarray(per_iteration[iteration], dtype=float)
            for d, (name, unit) in enumerate(group[0].effects):
                mean, sem, _ = mean_sem(values[:, d])
                rows.append({"task": task, "strategy": strategy, "iteration": iteration, "effect": name,
                             "unit": unit, "n_seeds": len(values), "rmse_mean": mean, "rmse_sem": sem})
    return rows


def write_csv(path: Path, rows: Sequence[dict], columns: Sequence[str]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(columns))
        writer.writeheader()
        for row in rows:
            writer.writerow({c: row[c] for c in columns})
    return path


def completed_runs(study_dir: Path, out: Callable[[str], None], who: str) -> list[RunInfo]:
    """The completed runs of a study folder (StudyError when there is none); unfinished folders are reported."""
    runs, unfinished = discover_runs(study_dir)
    if not runs:
        raise StudyError(f"no completed runs in {study_dir / RUNS_DIR}")
    if unfinished:
        out(f"{who}: {len(unfinished)} run folders not completed, left out: {', '.join(unfinished)}")
    return runs


def aggregate(study_dir: Path, out: Callable[[str], None] = print) -> tuple[Path, ...]:
    """Write summary.csv, auc.csv, paired.csv (musel_ros.study.paired) and effects.csv of a study folder, and its
    leaderboard (musel_ros.study.leaderboard) where a task has MUSEL and another strategy; returns the CSV paths."""
    study_dir = require_study(study_dir)
    runs = completed_runs(study_dir, out, "aggregate")
    from musel_ros.study.leaderboard import write_leaderboard
    from musel_ros.study.paired import PAIRED_COLUMNS, PAIRED_CSV, paired_rows

    summary, aucs = summarize(runs)
    paired = paired_rows(runs)
    paths = (write_csv(study_dir / SUMMARY_CSV, summary, SUMMARY_COLUMNS),
             write_csv(study_dir / AUC_CSV, aucs, AUC_COLUMNS),
             write_csv(study_dir / PAIRED_CSV, paired, PAIRED_COLUMNS),
             write_csv(study_dir / EFFECTS_CSV, effect_rows(runs), EFFECTS_COLUMNS))
    board = write_leaderboard(study_dir, summary, aucs, paired)
    out(f"aggregate: {len(runs)} runs in {len(aucs)} task x strategy groups -> "
        f"{', '.join(map(str, (*paths, *board)))}")
    return paths
