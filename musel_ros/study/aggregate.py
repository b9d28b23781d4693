"""Aggregation of a study: ``summary.csv`` (test RMSE mean, SEM, std per task x strategy x checkpoint iteration,
with n_seeds), ``auc.csv`` (RMSE-AUC per task x strategy: trapezoid area under RMSE vs iteration over each run's
checkpoints, mean and SEM over seeds), ``effects.csv`` (each effect dimension's RMSE, in its unit), ``paired.csv``
(musel_ros.study.paired) and the leaderboard (musel_ros.study.leaderboard). The `unit` column says each task's
RMSE unit, the `measure` column what it measures (musel_ros.study.tables)."""
from __future__ import annotations

import math
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from musel_ros.run.folder import RunFolder
from musel_ros.study.leaderboard import write_leaderboard
from musel_ros.study.paired import PAIRED_COLUMNS, PAIRED_CSV, paired_rows
from musel_ros.study.tables import (RunInfo, by_task_and_strategy, completed_runs, figure, mean_sem, measure_of,
                                    require_study, rmse_auc, write_csv)

SUMMARY_CSV, AUC_CSV, EFFECTS_CSV = "summary.csv", "auc.csv", "effects.csv"


SUMMARY_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "rmse_mean", "rmse_sem", "rmse_std", "nll_mean",
                   "within_1_sigma_mean", "within_2_sigma_mean", "sigma_error_spearman_mean", "unit",
                   "measure")
QUALITY = ("nll", "within_1_sigma", "within_2_sigma", "sigma_error_spearman")
AUC_COLUMNS = ("task", "strategy", "n_seeds", "iteration_first", "iteration_last", "auc_mean", "auc_sem", "auc_std",
               "unit", "measure")
EFFECTS_COLUMNS = ("task", "strategy", "iteration", "effect", "unit", "n_seeds", "rmse_mean", "rmse_sem", "measure")


def summarize(runs: Sequence[RunInfo]) -> tuple[list[dict], list[dict]]:
    """(summary rows, AUC rows) with SUMMARY_COLUMNS and AUC_COLUMNS; RMSE in m, AUC in m x iterations."""
    summary, aucs = [], []
    for (task, strategy), group in by_task_and_strategy(runs).items():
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
                            "unit": group[0].unit, "measure": measure_of(group)})
        mean, sem, std = mean_sem(areas)
        aucs.append({"task": task, "strategy": strategy, "n_seeds": len(group), "iteration_first": min(firsts),
                     "iteration_last": max(lasts), "auc_mean": mean, "auc_sem": sem, "auc_std": std,
                     "unit": group[0].unit, "measure": measure_of(group)})
    return summary, aucs


def effect_rows(runs: Sequence[RunInfo]) -> list[dict]:
    """EFFECTS_COLUMNS rows: each effect dimension's test RMSE (in its unit) per task x strategy x iteration."""
    rows = []
    for (task, strategy), group in by_task_and_strategy(runs).items():
        per_iteration: dict[int, list] = {}
        for run in group:
            for evaluation in RunFolder(run.path).evaluations():
                per_iteration.setdefault(evaluation.iteration, []).append(evaluation.rmse_per_output)
        for iteration in sorted(per_iteration):
            values = np.asarray(per_iteration[iteration], dtype=float)
            for d, (name, unit) in enumerate(group[0].effects):
                mean, sem, _ = mean_sem(values[:, d])
                rows.append({"task": task, "strategy": strategy, "iteration": iteration, "effect": name,
                             "unit": unit, "n_seeds": len(values), "rmse_mean": mean, "rmse_sem": sem,
                             "measure": measure_of(group)})
    return rows


def aggregate(study_dir: Path, out: Callable[[str], None] = print) -> tuple[Path, ...]:
    """Write summary.csv, auc.csv, paired.csv (musel_ros.study.paired) and effects.csv of a study folder, and its
    leaderboard (musel_ros.study.leaderboard) where a task has MUSEL and another strategy; returns the CSV paths."""
    study_dir = require_study(study_dir)
    runs = completed_runs(study_dir, out, "aggregate")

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
