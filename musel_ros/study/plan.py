"""What a study still has to do: its planned runs against the completed ones in its folder (which must have been
made with the same settings), and the test grids its runs need, simulated once before the first group starts so
that two groups never simulate one twice.

Resumable: a run whose folder holds summary.yaml with ``completed: true`` (and the same run settings) is skipped;
any other folder of a planned run is removed by the runner and the run starts again."""
from __future__ import annotations

import time
from pathlib import Path
from typing import Container, Iterable

import numpy as np
import yaml

from musel_ros.task import test_grid as test_grids
from musel_ros.run.config import RunConfig
from musel_ros.run.failures import UNSETTLED_LEARN
from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.run.stopping import AUTO_RULE
from musel_ros.run.task_kinds import grid_source, open_task
from musel_ros.run.task_refs import is_spec
from musel_ros.settings import to_dict
from musel_ros.study import StudyError
from musel_ros.study.presets import Preset, run_id
from musel_ros.study.tables import RUNS_DIR

EXECUTION_PROBES = 5  # executions that price a task of your own (execution_s)
PUSH_PROBES = 20  # pushes that price a push task the calibration did not run: a push lasts as long as the sphere rolls


def run_record(config: RunConfig) -> dict:
    """The run settings a finished run must match to be reused (grid_workers does not change results)."""
    record = to_dict(config)
    record.pop("grid_workers")
    return record


def _recorded_run(run_dir: Path) -> dict:
    try:
        return dict(RunFolder(run_dir).config()["run"])
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as exc:
        raise StudyError(f"{run_dir}: unreadable config.yaml ({type(exc).__name__})") from None


# Run fields added after runs had been recorded, with the value that does what the code before them did: a run
# recorded without one ran as with this value (settings: none; no execution could fail before execution_retries,
# max_failure_share and unsettled existed, and a push that hit its settle cap was learned as it is; no run had a
# budget; every run had a test grid and no holdout, and with a grid the `auto` stopping rule stops none; the stop
# set is never executed and drawn from a stream of its own, so its size changes neither experiences nor
# evaluations, only which stop-set columns a record has: the paper preset run again at a9620dc gave every
# evaluation of its records made before it, docs/STUDIES.md). The values are history, not today's defaults: a later
# change of a default must not make old records count as made with it.
FORMER_BEHAVIOUR = {"settings": [], "execution_retries": 0, "max_failure_share": 0.5, "unsettled": UNSETTLED_LEARN,
                    "budget_executions": 0, "budget_s": 0.0, "holdout": 0, "stop_set": 500, "stop_rule": AUTO_RULE,
                    "stop_window": 0, "stop_threshold": 0.0}


def check_finished(run_dir: Path, config: RunConfig) -> None:
    """StudyError when a finished run was made with other settings than this study asks for."""
    recorded = _recorded_run(run_dir)
    for name, value in FORMER_BEHAVIOUR.items():
        recorded.setdefault(name, value)
    recorded.pop("grid_workers", None)
    expected = run_record(config)
    diff = [f"{k}={recorded.get(k)!r} (study: {v!r})" for k, v in expected.items() if recorded.get(k) != v]
    if diff:
        raise StudyError(f"{run_dir} was run with {', '.join(diff)}; use another --study-dir or remove it")


def execution_s(configs: Iterable[RunConfig], priced: Container[str] = ()) -> dict[str, float]:
    """Seconds per execution of each task among these runs whose executions `priced` (the cost model's
    execute_cpu_s) does not price, timed on an instance of its own, one random input at a time after one to warm up:
    a task of your own (a study executes it in the group's process; a robot runs on the graph, not in a study) in
    EXECUTION_PROBES executions, a push task the calibration did not run (its pushes run in world processes, the
    same simulation as timed here in this one) in PUSH_PROBES pushes."""
    seconds: dict[str, float] = {}
    for config in configs:
        if config.task in seconds or config.task in priced:
            continue
        probes = EXECUTION_PROBES if is_spec(config.task) else PUSH_PROBES
        task = open_task(config.task_ref(), own=True)
        try:
            inputs = task.task_space.sample(probes + 1, np.random.default_rng(0))
            task.execute(inputs[:1])
            started = time.perf_counter()
            for row in inputs[1:]:
                task.execute(row[None])
            seconds[config.task] = (time.perf_counter() - started) / probes
        finally:
            task.close()
    return seconds


def prepare_grids(configs: Iterable[RunConfig], workers: int, progress: bool = True) -> int:
    """Simulate (or load) the test grid of every configuration once; returns the pushes that were simulated."""
    pushes, seen = 0, set()
    for config in configs:
        source = grid_source(config.task_ref())
        shape = source.grid_shape(config.grid or None)
        path = test_grids.grid_path(source.name, source.config_hash(), shape)  # no need to build the grid's inputs
        if path in seen:
            continue
        seen.add(path)
        cached = path.exists()
        grid = test_grids.load(source, config.grid or None, workers=workers, progress=progress)
        pushes += 0 if cached else len(grid.inputs)
    return pushes


def grid_pushes_needed(configs: Iterable[RunConfig]) -> dict[str, int]:
    """Executions still to do for the test grids of these runs, by task (none where all are cached)."""
    needed = {}
    for config in configs:
        path, points = test_grids.planned(grid_source(config.task_ref()), config.grid or None)
        if not path.exists():
            needed[path] = (config.task, points)
    by_task: dict[str, int] = {}
    for task, points in needed.values():
        by_task[task] = by_task.get(task, 0) + points
    return by_task


def plan_study(study_dir: Path, preset: Preset) -> tuple[list[RunConfig], list[RunConfig], list[RunConfig]]:
    """(all runs, completed runs, runs to do) of a study folder; checks that completed runs match."""
    configs = preset.runs()
    done, todo = [], []
    for config in configs:
        run_dir = study_dir / RUNS_DIR / run_id(config)
        if RunFolder(run_dir).status() == COMPLETED:
            check_finished(run_dir, config)
            done.append(config)
        else:
            todo.append(config)
    return configs, done, todo
