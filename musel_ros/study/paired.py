"""Strategy comparisons paired by seed: runs with the same seed start from the same initial experience, so each
seed gives one difference (A - B) of RMSE-AUC, and of RMSE at every common checkpoint of 500, 1000, ... iterations
and the last. Per pair and measure: the mean difference, a bootstrap 95 % CI of it, the Wilcoxon signed-rank and
the paired t-test p-values (scipy.stats), and the number of seeds. Negative differences favour A (lower RMSE)."""
from __future__ import annotations

import itertools
import math
from typing import Sequence

import numpy as np
from scipy import stats

from musel_ros.study.tables import RunInfo, rmse_auc

PAIRED_CSV = "paired.csv"
PAIRED_COLUMNS = ("task", "a", "b", "measure", "n_seeds", "mean_diff", "ci_low", "ci_high", "wilcoxon_p", "ttest_p")
CHECKPOINT_STEP = 500
BOOTSTRAP_SAMPLES = 10_000
BOOTSTRAP_SEED = 0
CONFIDENCE = 0.95


def measures(run: RunInfo) -> dict[str, float]:
    """'auc' and 'rmse@<iteration>' (every CHECKPOINT_STEP-th evaluation and the last) of one run, RMSE in m."""
    iterations, rmse = run.metrics()
    values = {"auc": rmse_auc(iterations, rmse)}
    for i, value in zip(iterations, rmse):
        if i % CHECKPOINT_STEP == 0 or i == iterations[-1]:
            values[f"rmse@{int(i)}"] = float(value)
    return values


def compare(differences: Sequence[float]) -> dict[str, float]:
    """Mean, bootstrap CI, Wilcoxon and paired-t p-values of per-seed differences (NaN where undefined)."""
    d = np.asarray(differences, dtype=float)
    result = {"n_seeds": len(d), "mean_diff": float(d.mean()) if len(d) else math.nan,
              "ci_low": math.nan, "ci_high": math.nan, "wilcoxon_p": math.nan, "ttest_p": math.nan}
    if len(d) < 2:
        return result
    means = np.random.default_rng(BOOTSTRAP_SEED).choice(d, size=(BOOTSTRAP_SAMPLES, len(d))).mean(axis=1)
    tail = (1 - CONFIDENCE) / 2
    result["ci_low"], result["ci_high"] = (float(q) for q in np.quantile(means, [tail, 1 - tail]))
    if np.any(d != 0):
        result["wilcoxon_p"] = float(stats.wilcoxon(d).pvalue)
        result["ttest_p"] = float(stats.ttest_1samp(d, 0.0).pvalue)  # = ttest_rel(a, b)
    return result


def paired_rows(runs: Sequence[RunInfo]) -> list[dict]:
    """PAIRED_COLUMNS rows for every pair of strategy labels of each task, over their common seeds."""
    by_group: dict[tuple[str, str], dict[int, dict[str, float]]] = {}
    for run in runs:
        by_group.setdefault((run.task, run.strategy), {})[run.seed] = measures(run)
    rows = []
    tasks = sorted({task for task, _ in by_group})
    for task in tasks:
        labels = [label for t, label in by_group if t == task]
        for a, b in itertools.combinations(labels, 2):
            runs_a, runs_b = by_group[(task, a)], by_group[(task, b)]
            seeds = sorted(set(runs_a) & set(runs_b))
            if not seeds:
                continue
            names = sorted(set.intersection(*(set(runs_a[s]) & set(runs_b[s]) for s in seeds)),
                           key=lambda m: (m != "auc", int(m.split("@")[1]) if "@" in m else 0))
            for measure in names:
                differences = [runs_a[s][measure] - runs_b[s][measure] for s in seeds]
                rows.append({"task": task, "a": a, "b": b, "measure": measure, **compare(differences)})
    return rows
