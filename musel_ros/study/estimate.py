"""Wall time of a study, from a cost model measured on real lockstep groups (cost_model.json beside this module,
written by `musel-study calibrate`, musel_ros.study.calibrate).

What a group costs. Every PROGRESS_EVERY rounds a group writes its wall and CPU seconds (its timing rows:
musel_ros.run.group_timing); the calibration turns them into, per model family (one it did not measure is priced
as SVDKL), group size R and training-set size n, the CPU seconds of one round of the group's process (`group_cpu_s`:
every member's train, select, LP, logging and evaluation, the paper's evaluation cadence included) and the part of
it in the batched computations (`batched_cpu_s`: the training round, the training errors, the predictions, during
which the other members wait), and per push task the CPU seconds of one execution in its world process
(`execute_cpu_s`). Between measured R the costs are interpolated, beyond them
extrapolated, linearly in R (a batched computation costs a part per group and a part per member); between measured
n linearly, held beyond the last. The peers' own selection (`peer_select`, per model family and number of a task's
effects, measured at one or more n by scripts/bench/bench_selection.py --cost-model --family F --effects E --n N)
adds per run and round its price at the round's n: linear between the measured n and held beyond the last; below
the first, `linear_s` falls linearly to zero (the kernel-batch peers: features and distances over the n training
rows) and `fixed_s` is held (IVR and EPIG: on the SVDKL the joint covariance over the candidates and reference
inputs does not grow with the training set). The number of effects matters where the features are per effect: the
exact GP's random Fourier features are ModelConfig.fourier_features per effect, and on three effects BAIT and
MaxDet cost 2.3-2.9x their two-effect price (results/bench_selection_exact_gp_*_3effects.json). A task with a number of
effects not measured is priced at the nearest measured number (the larger on a tie), scaled in proportion to its
effects (an approximation that underprices the methods whose cost grows faster than the feature width).
Each n is priced by the family that serves there: a run's own, and for auto its exact GP while auto offers one
(n <= auto_exact_max: it serves the first rounds, and all 90 auto runs of results/studies/field-examples ended on
it; its random Fourier features make LCMD, BAIT, maxdet and k-means++ dearer than the SVDKL's 32 features do) and
the SVDKL beyond; a family not measured is priced as the SVDKL. A task of your own executes in the group's process
at the cost the study measured by executing it (`execute_s`); a push task the calibration did not run (the box)
pushes in world processes at the cost the study measured by pushing in it (musel_ros.study.plan.execution_s).

From costs to wall time. A group alone on the machine's cores overlaps its pushes (world processes: musel_ros.world
.process) with its members' own work, but not with its batched computations:
    round wall = batched + max(own, (own + pushes) / cores),   own = group CPU - batched (+ a task of your own)
A study runs its groups in plan order on `workers` processes; while the groups that run together would use more
cores than the machine has, each goes slower by the same factor (a fluid model of the shared cores). The result is
scaled by `efficiency`, the calibration's measured wall over this model's (what the model leaves out: scheduling,
caches, the memory bus).
"""
from __future__ import annotations

import json
import math
from dataclasses import dataclass
from functools import cache
from pathlib import Path
from typing import Mapping, Sequence

import numpy as np

from musel_ros.model.config import AUTO, EXACT_GP, SVDKL
from musel_ros.run.config import RunConfig
from musel_ros.run.task_refs import is_spec

COST_MODEL_FILE = Path(__file__).with_name("cost_model.json")


@cache
def cost_model() -> dict:
    return json.loads(COST_MODEL_FILE.read_text())


def table_cost(table: Mapping, group_size: int, n: np.ndarray) -> np.ndarray:
    """A cost table {R: {n: seconds}} at group size R (linear in R through the two nearest measured sizes) and
    sample counts n (linear, held beyond the last measured n); clipped at zero."""
    sizes = sorted(int(r) for r in table)
    curves = {r: np.interp(n, *zip(*sorted((int(k), v) for k, v in table[str(r)].items()))) for r in sizes}
    if len(sizes) == 1:
        return curves[sizes[0]] * group_size / sizes[0]
    upper = next((i for i, r in enumerate(sizes) if r >= group_size), len(sizes) - 1)
    lower, upper = (upper - 1, upper) if upper > 0 else (0, 1)
    r0, r1 = sizes[lower], sizes[upper]
    weight = (group_size - r0) / (r1 - r0)
    return np.maximum(curves[r0] * (1 - weight) + curves[r1] * weight, 0.0)

# What scripts/bench/bench_selection.py --cost-model writes into the model (the calibration carries it over):
# {family: {effects: {"linear_s": {strategy: {n: s}}, "fixed_s": {strategy: {n: s}}, "by": {n: how measured}}}}.
PEER_SELECT_KEY = "peer_select"


@dataclass(frozen=True)
class GroupCost:
    """One group's wall time alone on the machine, the CPU seconds it spends, and the part of them in its executions
    (the pushes in its world processes, or a task of your own's executions; all in seconds)."""

    alone_s: float
    cpu_s: float
    executions_cpu_s: float = 0.0


@dataclass(frozen=True)
class Floor:
    """The least wall time a study's CPU allows on the machine's cores, however well its work overlapped: all of it
    (test grids, groups), and its executions alone (grids and runs): the physics a study cannot do without."""

    cpu_s: float
    executions_s: float


def group_cost(configs: Sequence[RunConfig], model: dict | None = None,
               execute_s: Mapping[str, float] | None = None) -> GroupCost:
    """What a lockstep group (runs sharing n_iter, m_init, k) costs; execute_s: seconds per execution by task name,
    measured by the study (musel_ros.study.plan.execution_s) for a task the model does not price: a task of your
    own, or a push task the calibration did not run."""
    model = model or cost_model()
    first, size = configs[0], len(configs)
    n = np.arange(first.m_init, first.m_init + first.n_iter * first.k, first.k, dtype=float)
    family = model_family(first, model)
    group_cpu = table_cost(model["group_cpu_s"][family], size, n)
    batched = np.minimum(table_cost(model["batched_cpu_s"][family], size, n), group_cpu)
    own = group_cpu - batched + peer_select_cpu_s(configs, n, model)
    per_execution = model["execute_cpu_s"].get(first.task, (execute_s or {}).get(first.task, 0.0))
    pushes = np.full_like(n, size * first.k * per_execution)
    if is_spec(first.task):  # a task of your own executes in the group's process
        rounds = batched + own + pushes
    else:  # a push task: its pushes in world processes, beside the group's work
        rounds = batched + np.maximum(own, (own + pushes) / model["cores"])
    start = model["start_s"]
    return GroupCost(start + float(rounds.sum()), start + float((batched + own + pushes).sum()), float(pushes.sum()))


def peer_select_cpu_s(configs: Sequence[RunConfig], n: np.ndarray, model: dict) -> np.ndarray:
    """CPU seconds of the group's peers' own selection per round at training-set sizes n, each n priced by the
    family that serves there (served_family), at the task's number of effects (prices_for_effects)."""
    prices = model.get(PEER_SELECT_KEY, {})
    serving = served_family(configs[0], n)
    effects = task_effects(configs[0])
    cost = np.zeros_like(n)
    for family in np.unique(serving):
        price, scale = prices_for_effects(prices.get(family, prices.get(SVDKL, {})), effects)
        rows = serving == family
        for kind, through_zero in (("linear_s", True), ("fixed_s", False)):
            for config in configs:
                if config.strategy in price.get(kind, {}):
                    cost[rows] += scale * price_at(price[kind][config.strategy], n[rows], through_zero)
    return cost


def prices_for_effects(by_effects: Mapping[str, dict], effects: int | None) -> tuple[dict, float]:
    """A family's peer prices for a task of `effects` effects: those measured at the nearest number of effects
    (the larger on a tie) and the factor effects / that number; unknown effects (None): the least measured, as
    measured."""
    if not by_effects:
        return {}, 1.0
    measured = sorted(int(e) for e in by_effects)
    if effects is None:
        return by_effects[str(measured[0])], 1.0
    nearest = min(measured, key=lambda e: (abs(e - effects), -e))
    return by_effects[str(nearest)], effects / nearest


def task_effects(config: RunConfig) -> int | None:
    """The number of effects of the run's task (None for the task the graph serves: unknown before it runs)."""
    space = config.task_ref().space()
    return None if space is None else len(space.effects)


def price_at(points: Mapping[str, float], n: np.ndarray, through_zero: bool) -> np.ndarray:
    """A price measured at some n ({n: seconds}) at sizes n: linear between them, held beyond the last; below the
    first, linear to zero at n = 0 (through_zero) or held."""
    sizes, seconds = zip(*sorted((int(k), v) for k, v in points.items()))
    if through_zero:
        sizes, seconds = (0, *sizes), (0.0, *seconds)
    return np.interp(n, sizes, seconds)


def served_family(config: RunConfig, n: np.ndarray) -> np.ndarray:
    """The family that serves the run at training-set sizes n: its own; auto's exact GP while auto offers one
    (n <= auto_exact_max), its SVDKL beyond."""
    settings = config.model_config().for_task(config.task)
    if settings.model != AUTO:
        return np.full(n.shape, settings.model)
    return np.where(n <= settings.auto_exact_max, EXACT_GP, SVDKL)


def model_family(config: RunConfig, model: dict) -> str:
    """The model family whose costs price this run: its own, or (one the calibration did not measure) SVDKL's."""
    family = config.model_config().for_task(config.task).model
    return family if family in model["group_cpu_s"] else SVDKL


def estimate_study_s(groups: Sequence[Sequence[RunConfig]], workers: int, grid_pushes: Mapping[str, int] | None = None,
                     model: dict | None = None, execute_s: Mapping[str, float] | None = None) -> float:
    """Wall time of the groups, in this order, on `workers` processes (each takes the next group when its last one
    ends), after the test grids still to simulate (grid_cpu_s, on `workers` processes)."""
    model = model or cost_model()
    cores = model["cores"]
    grid_s = grid_cpu_s(grid_pushes, model, execute_s) / min(max(1, workers), cores)
    costs = [group_cost(g, model, execute_s) for g in groups]
    return model["efficiency"] * (grid_s + shared_cores_s(costs, max(1, workers), cores))


def study_floor(groups: Sequence[Sequence[RunConfig]], grid_pushes: Mapping[str, int] | None = None,
                model: dict | None = None, execute_s: Mapping[str, float] | None = None) -> Floor:
    """The least wall time the study's CPU allows on the model's cores (Floor): what no overlap can beat, and no
    change that keeps every experience bitwise can take below its executions' part."""
    model = model or cost_model()
    costs = [group_cost(g, model, execute_s) for g in groups]
    grid_cpu = grid_cpu_s(grid_pushes, model, execute_s)
    return Floor((grid_cpu + sum(c.cpu_s for c in costs)) / model["cores"],
                 (grid_cpu + sum(c.executions_cpu_s for c in costs)) / model["cores"])


def grid_cpu_s(grid_pushes: Mapping[str, int] | None, model: dict, execute_s: Mapping[str, float] | None) -> float:
    """CPU seconds of the test grids still to simulate (executions by task; a task the model and execute_s do not
    price at the dearest push)."""
    per_execution = {**{task: max(model["execute_cpu_s"].values()) for task in grid_pushes or {}},
                     **(execute_s or {}), **model["execute_cpu_s"]}
    return sum(count * per_execution[task] for task, count in (grid_pushes or {}).items())


def shared_cores_s(costs: Sequence[GroupCost], workers: int, cores: float) -> float:
    """The wall time of the groups run in order on `workers` processes, where the groups that run together share
    `cores`: each progresses at its alone pace, slowed by cores / (the cores they would use together) when that
    is below one."""
    waiting = list(costs)
    running: list[list] = []  # [fraction left, cost]
    clock = 0.0
    while waiting or running:
        while waiting and len(running) < workers:
            running.append([1.0, waiting.pop(0)])
        demand = sum(c.cpu_s / c.alone_s for _, c in running if c.alone_s > 0)
        slowdown = max(1.0, demand / cores)
        finish = [left * c.alone_s * slowdown for left, c in running]
        step = min(finish)
        clock += step
        for item, needed in zip(running, finish):
            item[0] = 0.0 if needed <= step else item[0] * (1 - step / needed)
        running = [item for item in running if item[0] > 0.0]
    return clock


def format_duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"
