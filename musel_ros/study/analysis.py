"""Analyses of a study's runs: the boundary band and its counts (Table 1), sampling histograms (Fig. 4), and LP
profiles of chosen regions (Fig. 2).

Boundary band (`boundary_distance`, `BOUNDARY_BAND_M`): an initial position is *at the boundary* when it lies
within 0.01 m of an edge of the allowed region: the region polygon's edges (each a fixed clearance, push distance +
pusher radius + 10 mm = 0.092 m, inside a wall, see docs/SIMULATION.md) and, in two_sphere, the circle of the
keep-out disk around the second sphere. 0.01 m makes a uniform sampler's share 13 % on one sphere and 21 % on two,
comparable to the paper's Table 1 (MUSEL and MD put 19-22 % of 1000 samples at the boundary). The boundary count at iteration c is the
number of samples selected in iterations 1..c whose position is in the band (mean and SEM over seeds); a uniform
sampler's expectation, c x k x (band area / region area), is given with it (the area fraction is estimated from
200 000 uniform samples of the task space, seed 0).

LP profiles (`LP_PROFILE_REGIONS`): regions of the 7 x 7 x 7 LP grid over (alpha, pos_x, pos_y), indexed
(alpha bin, x bin, y bin). Both use the middle alpha bin (|alpha| < 60/7 = 8.57 deg, as the paper's Fig. 2), so the
push points along +x: the *boundary* region is the last x bin (next to the far end wall that such a push drives
the sphere into) in the middle y bin, (3, 6, 3); the *centre* region is the middle bin of every axis, (3, 3, 3).
"""
from __future__ import annotations

from typing import Sequence

import numpy as np

from musel_ros.names import LEARNING_PROGRESS_TOPIC
from musel_ros.run.folder import RunFolder
from musel_ros.study.tables import RunInfo, by_task_and_strategy, mean_sem
from musel_ros.study.paired import compare

BOUNDARY_STRATEGIES = ("random", "md", "musel")                      # Table 1 (random as the reference)
HISTOGRAM_BINS = 50
LP_BINS_PER_AXIS = 7
BOUNDARY_BAND_M = 0.01      # uniform share 13 % (one sphere), 21 % (two spheres): comparable to the paper's table
BOUNDARY_STEP = 500         # boundary counts at 500, 1000, ..., n_iter
BAND_FRACTION_SAMPLES = 200_000
LP_PROFILE_REGIONS = {"boundary": (3, 6, 3), "centre": (3, 3, 3)}


def boundary_distance(task_space, xy: np.ndarray) -> np.ndarray:
    """N x 2 positions -> distance [m] to the nearest edge of the allowed region: the polygon's edges (segments)
    and the circles of the keep-out disks."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    a = task_space.region.polygon
    b = np.roll(a, -1, axis=0)
    ab = b - a                                                           # V x 2
    t = np.einsum("nvk,vk->nv", xy[:, None, :] - a[None], ab) / np.einsum("vk,vk->v", ab, ab)
    foot = a[None] + np.clip(t, 0.0, 1.0)[..., None] * ab[None]          # N x V x 2
    distance = np.linalg.norm(xy[:, None, :] - foot, axis=-1).min(axis=1)
    for cx, cy, radius in task_space.region.excluded_disks:
        distance = np.minimum(distance, np.abs(np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) - radius))
    return distance


def in_boundary_band(task_space, xy: np.ndarray, band: float = BOUNDARY_BAND_M) -> np.ndarray:
    return boundary_distance(task_space, xy) <= band


def band_fraction(task_space, band: float = BOUNDARY_BAND_M, samples: int = BAND_FRACTION_SAMPLES) -> float:
    """Share of the allowed region (by area) within the boundary band: a uniform sampler's expected share."""
    xy = task_space.sample(samples, np.random.default_rng(0))[:, 1:]
    return float(np.mean(in_boundary_band(task_space, xy, band)))


def selected_positions(run: RunInfo) -> tuple[np.ndarray, np.ndarray]:
    """(iterations, N x 2 initial positions) of the samples selected in iterations >= 1 of a run."""
    rows = [r for r in RunFolder(run.path).experiences() if r["iteration"] >= 1]
    return (np.array([r["iteration"] for r in rows], dtype=int),
            np.array([[r["pos_x"], r["pos_y"]] for r in rows], dtype=float).reshape(-1, 2))


def boundary_checkpoints(n_iter: int, step: int = BOUNDARY_STEP) -> list[int]:
    """step, 2 step, ..., up to n_iter, and n_iter itself (alone when n_iter < step)."""
    points = list(range(step, n_iter + 1, step))
    return points if points and points[-1] == n_iter else points + [n_iter]


BOUNDARY_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "count_mean", "count_sem", "uniform_expected",
                    "band_m")


def boundary_counts_per_seed(runs: Sequence[RunInfo], strategies: Sequence[str] = BOUNDARY_STRATEGIES,
                             band: float = BOUNDARY_BAND_M, step: int = BOUNDARY_STEP) -> dict:
    """{(task, strategy): (checkpoints, {seed: boundary count at each checkpoint})} for the strategies given."""
    result = {}
    for (task, strategy), group in by_task_and_strategy(runs).items():
        if strategy not in strategies:
            continue
        space = group[0].world_config().task_space()
        checkpoints = boundary_checkpoints(min(r.n_iter for r in group), step)
        per_seed = {}
        for run in group:
            iterations, xy = selected_positions(run)
            inside = in_boundary_band(space, xy, band)
            per_seed[run.seed] = [int(np.sum(inside & (iterations <= c))) for c in checkpoints]
        result[(task, strategy)] = (checkpoints, per_seed)
    return result


def boundary_counts(runs: Sequence[RunInfo], strategies: Sequence[str] = BOUNDARY_STRATEGIES,
                    band: float = BOUNDARY_BAND_M, step: int = BOUNDARY_STEP, per_seed: dict | None = None
                    ) -> list[dict]:
    """Rows (BOUNDARY_COLUMNS): selected samples in the boundary band up to each checkpoint, per task x strategy."""
    per_seed = boundary_counts_per_seed(runs, strategies, band, step) if per_seed is None else per_seed
    rows, fractions = [], {}
    k = {(r.task, r.strategy): r.k for r in runs}
    for (task, strategy), (checkpoints, counts) in per_seed.items():
        if task not in fractions:
            space = next(r for r in runs if r.task == task).world_config().task_space()
            fractions[task] = band_fraction(space, band)
        for j, c in enumerate(checkpoints):
            mean, sem, _ = mean_sem([seed_counts[j] for seed_counts in counts.values()])
            rows.append({"task": task, "strategy": strategy, "iteration": c, "n_seeds": len(counts),
                         "count_mean": mean, "count_sem": sem,
                         "uniform_expected": c * k[(task, strategy)] * fractions[task], "band_m": band})
    return rows


BOUNDARY_PAIRED_COLUMNS = ("task", "a", "b", "iteration", "n_seeds", "mean_diff", "ci_low", "ci_high",
                           "wilcoxon_p", "ttest_p")
BOUNDARY_PAIRS = (("musel", "md"), ("musel", "random"), ("md", "random"))   # Table 1: MUSEL against MD


def boundary_paired(per_seed: dict, pairs: Sequence[tuple[str, str]] = BOUNDARY_PAIRS) -> list[dict]:
    """Rows (BOUNDARY_PAIRED_COLUMNS): boundary count differences A - B paired by seed at each checkpoint, with
    musel_ros.study.paired.compare (bootstrap CI, Wilcoxon and paired t)."""
    rows = []
    for task in sorted({task for task, _ in per_seed}):
        for a, b in pairs:
            if (task, a) not in per_seed or (task, b) not in per_seed:
                continue
            (checkpoints_a, counts_a), (checkpoints_b, counts_b) = per_seed[(task, a)], per_seed[(task, b)]
            seeds = sorted(set(counts_a) & set(counts_b))
            for j, c in enumerate(checkpoints_a):
                if c not in checkpoints_b or not seeds:
                    continue
                jb = checkpoints_b.index(c)
                differences = [counts_a[s][j] - counts_b[s][jb] for s in seeds]
                rows.append({"task": task, "a": a, "b": b, "iteration": c, **compare(differences)})
    return rows


def sampling_histogram(runs: Sequence[RunInfo], bins: int = HISTOGRAM_BINS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H, x_edges, y_edges): positions selected in iterations >= 1, pooled over runs, bins x bins over the
    region's bounding box, normalized to sum 1 (H[i, j]: x bin i, y bin j)."""
    space = runs[0].world_config().task_space()
    x0, x1, y0, y1 = space.region.bounds
    xy = np.concatenate([selected_positions(run)[1] for run in runs])
    counts, x_edges, y_edges = np.histogram2d(xy[:, 0], xy[:, 1], bins=bins, range=[[x0, x1], [y0, y1]])
    return counts / max(counts.sum(), 1), x_edges, y_edges


def lp_region_bounds(task_space, region: tuple[int, int, int], bins: int = LP_BINS_PER_AXIS) -> np.ndarray:
    """3 x 2 (low, high) of one LP region over raw (alpha [rad], x [m], y [m])."""
    lower, upper = task_space.lower, task_space.upper
    width = (upper - lower) / bins
    return np.array([[lower[a] + region[a] * width[a], lower[a] + (region[a] + 1) * width[a]] for a in range(3)])


LP_PROFILE_COLUMNS = ("region", "alpha_bin", "x_bin", "y_bin", "seed", "iteration", "learning_progress")


def lp_profiles(runs: Sequence[RunInfo], regions: dict = LP_PROFILE_REGIONS) -> list[dict]:
    """Rows (LP_PROFILE_COLUMNS): LP of each region in every LP snapshot of each run (all its log segments)."""
    rows = []
    for run in runs:
        for msg in RunFolder(run.path).messages(LEARNING_PROGRESS_TOPIC):
            bins = tuple(int(b) for b in msg.bins)
            values = np.asarray(msg.learning_progress, dtype=float)
            for name, region in regions.items():
                rows.append({"region": name, "alpha_bin": region[0], "x_bin": region[1], "y_bin": region[2],
                             "seed": run.seed, "iteration": int(msg.iteration),
                             "learning_progress": float(values[np.ravel_multi_index(region, bins)])})
    return rows
