"""Wall-time estimate of a study from the measured cost model of lockstep groups (cost_model.json beside this module,
written by `scripts/bench/bench_study.py --write-cost-model` on this 2-core machine).

The cost model, all in seconds: per push (by task); per group iteration the training round and the selection of a
group of R runs at n samples (tables over n and R, interpolated linearly, held constant beyond the last n); per
evaluation of a group the test-grid prediction per test point; per group the start (process, imports, models);
the slow-down of `workers` groups side by side against one alone (contention); and, for the peers, their own
selection's cost beyond musel's at n = 3000 (peer_select_s, from scripts/bench/bench_selection.py), linear in n (their
distances and LCMD's TP mode visit every training sample once).
"""
from __future__ import annotations

import json
import math
from functools import cache
from pathlib import Path
from typing import Sequence

import numpy as np

from musel_ros.run.config import RunConfig

COST_MODEL_FILE = Path(__file__).with_name("cost_model.json")


@cache
def cost_model() -> dict:
    return json.loads(COST_MODEL_FILE.read_text())


def table_cost(table: dict, group_size: int, n: np.ndarray) -> np.ndarray:
    """A cost table {R: {n: seconds}} at group size R (interpolated between the measured R) and sample counts n."""
    sizes = sorted(int(r) for r in table)
    per_size = []
    for r in sizes:
        points = sorted((int(k), v) for k, v in table[str(r)].items())
        per_size.append(np.interp(n, [p for p, _ in points], [v for _, v in points]))
    if group_size <= sizes[0]:
        return per_size[0]
    if group_size >= sizes[-1]:  # beyond the table: the largest group's cost, scaled by the group size
        return per_size[-1] * group_size / sizes[-1]
    upper = next(i for i, r in enumerate(sizes) if r >= group_size)
    lower = upper - 1
    weight = (group_size - sizes[lower]) / (sizes[upper] - sizes[lower])
    return per_size[lower] * (1 - weight) + per_size[upper] * weight


def estimate_group_s(configs: Sequence[RunConfig], model: dict | None = None) -> float:
    """Wall time of one lockstep group alone on one core (its runs share n_iter, m_init, k and eval_every)."""
    model = model or cost_model()
    first, size = configs[0], len(configs)
    n = np.arange(first.m_init, first.m_init + first.n_iter * first.k, first.k, dtype=float)
    per_iteration = (table_cost(model["train_s"], size, n) + table_cost(model["select_s"], size, n)
                     + size * first.k * model["push_s"].get(first.task, max(model["push_s"].values())))
    n_evaluations = sum(first.evaluates_at(i) for i in range(1, first.n_iter + 1))
    points = model["test_points"].get(first.task, max(model["test_points"].values())) if not first.grid else \
        math.prod(first.grid)
    evaluation = n_evaluations * size * points * model["eval_s_per_point"]
    peers = model.get("peer_select_s", {})
    reference_n = model.get("peer_select_n", 3000)
    peer_selection = sum(peers.get(c.strategy, 0.0) for c in configs) * float((n / reference_n).sum())
    return model["start_s"] + float(per_iteration.sum()) + evaluation + peer_selection


def estimate_study_s(groups: Sequence[Sequence[RunConfig]], workers: int, grid_pushes: int = 0,
                     model: dict | None = None) -> float:
    """Wall time of the groups on `workers` processes (longest first onto the least busy worker) plus grid pushes."""
    model = model or cost_model()
    contention = model["contention"] if workers > 1 else 1.0
    busy = [0.0] * max(1, workers)
    for cost in sorted((estimate_group_s(g, model) for g in groups), reverse=True):
        busy[busy.index(min(busy))] += cost * contention
    grid_s = grid_pushes * max(model["push_s"].values()) * contention / max(1, workers)
    return max(busy) + grid_s


def format_duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"
