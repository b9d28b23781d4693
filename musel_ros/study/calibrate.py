"""`musel-study calibrate`: measure the cost model the study estimate uses (musel_ros.study.estimate) on real
lockstep groups, run as a study runs them, and write it (musel_ros/study/cost_model.json).

What runs, in this order on 2 workers (the study's default), the paper's settings (3000 iterations, evaluation
every 100, paper grids), CALIBRATION_GROUPS, groups of musel runs of one task and model family each: one sphere
with 10 runs and two spheres with 5 (the SVDKL at two group sizes, both push tasks), then the throw example with 5
(a task of your own, the family a task of your own learns with by default) for at most OWN_TASK_ITERATIONS. Each
group writes its timing rows (musel_ros.run.group_timing); every window of PROGRESS_EVERY rounds gives
the group process's CPU per round and its batched part at the window's mean training-set size, and the world
processes' CPU per push. `efficiency` is the measured wall of the whole calibration over the estimate's model of
it. About 15 minutes on this 2-core machine; `--n-iter` shortens it (the tables then end at that n and are held
beyond it).
"""
from __future__ import annotations

import concurrent.futures
import json
import os
import platform
import shlex
import sys
import tempfile
import time
from pathlib import Path
from typing import Callable, Sequence

import numpy as np

from musel_ros.run.config import RunConfig
from musel_ros.run.group_timing import PROGRESS_EVERY, read_timing
from musel_ros.run.task_refs import is_spec
from musel_ros.study import StudyError, estimate
from musel_ros.study.groups import timing_path
from musel_ros.study.plan import execution_s, prepare_grids
from musel_ros.study.presets import customize, get_preset, run_config

REPO = Path(__file__).resolve().parents[2]
OWN_TASK = "examples/throw.py:TASK"
CALIBRATION_GROUPS = (("one_sphere", 10), ("two_sphere", 5), (OWN_TASK, 5))  # (task, runs)
OWN_TASK_ITERATIONS = 300
MIN_ITERATIONS = 2 * PROGRESS_EVERY  # two timing windows: the first holds the group's warm-up


def family_of(config: RunConfig) -> str:
    return config.model_config().for_task(config.task).model


def calibration_groups(n_iter: int) -> list[list[RunConfig]]:
    paper = customize(get_preset("paper"), n_iter=n_iter)
    groups = []
    for task, runs in CALIBRATION_GROUPS:
        preset = paper if task != OWN_TASK else customize(paper, n_iter=min(n_iter, OWN_TASK_ITERATIONS))
        groups.append([run_config(preset, str(REPO / task) if task == OWN_TASK else task, "musel", seed)
                       for seed in range(runs)])
    return groups


def windows(rows: Sequence[dict], executions_per_round: float, own_execute_s: float) -> list[dict]:
    """Per window between two timing rows: its mean n, the group process's CPU per round (less a task of your
    own's executions, priced apart), its batched part, and the world processes' CPU per execution."""
    found = []
    for a, b in zip(rows[:-1], rows[1:]):
        rounds = b["rounds"] - a["rounds"]
        if rounds <= 0:
            continue
        executions = rounds * executions_per_round
        found.append({"n": (a["samples"] + b["samples"]) / 2,
                      "group_cpu_s": (b["cpu_s"] - a["cpu_s"]) / rounds - own_execute_s * executions_per_round,
                      "batched_cpu_s": (b["batched_cpu_s"] - a["batched_cpu_s"]) / rounds,
                      "execute_cpu_s": (b["worlds_cpu_s"] - a["worlds_cpu_s"]) / executions})
    return found


def fit(groups: Sequence[Sequence[RunConfig]], timings: Sequence[list[dict]], walls: Sequence[float],
        own_s: dict, previous: dict) -> dict:
    """The cost model from the calibration groups' timing rows and process walls (efficiency not yet set)."""
    model = {"cores": os.cpu_count(), "group_cpu_s": {}, "batched_cpu_s": {}, "execute_cpu_s": {}}
    if estimate.PEER_SELECT_KEY in previous:
        model[estimate.PEER_SELECT_KEY] = previous[estimate.PEER_SELECT_KEY]
    starts = []
    for configs, rows, wall in zip(groups, timings, walls):
        first = configs[0]
        per_round = len(configs) * first.k
        found = windows(rows, per_round, own_s.get(first.task, 0.0))
        family = family_of(first)
        for key in ("group_cpu_s", "batched_cpu_s"):
            model[key].setdefault(family, {})[str(len(configs))] = {str(round(w["n"])): round(w[key], 6)
                                                                    for w in found}
        if first.task not in own_s:
            model["execute_cpu_s"][first.task] = float(np.median([w["execute_cpu_s"] for w in found]))
        starts.append(wall - rows[-1]["wall_s"])
    model["start_s"] = float(np.median(starts))
    return model


def run_groups(groups: Sequence[Sequence[RunConfig]], work: Path, workers: int,
               out: Callable[[str], None]) -> list[float]:
    """The groups on `workers` processes in order, as a study runs them (LocalGroups); each group's wall."""
    from musel_ros.study.local_pool import LocalGroups

    runs_dir, logs_dir = work / "runs", work / "logs"
    runs_dir.mkdir(parents=True)
    logs_dir.mkdir()
    executor = LocalGroups(runs_dir, logs_dir, sys.executable)
    walls = [0.0] * len(groups)
    with concurrent.futures.ThreadPoolExecutor(max_workers=workers) as pool:
        futures = [pool.submit(executor.run, index, group) for index, group in enumerate(groups)]
        for future in concurrent.futures.as_completed(futures):
            index, rc, seconds = future.result()
            if rc != 0:
                raise RuntimeError(f"calibration group {index} exited with status {rc}: "
                                   f"{executor.log_path(index).read_text()[-500:]}")
            walls[index] = seconds
            out(f"calibration group {index} ({CALIBRATION_GROUPS[index][0]}, {len(groups[index])} runs) done in "
                f"{estimate.format_duration(seconds)}")
    return walls


def calibrate(n_iter: int = 3000, workers: int = 2, out_path: Path = estimate.COST_MODEL_FILE,
              out: Callable[[str], None] = print) -> dict:
    """Run the calibration groups, fit the cost model, write it to out_path; returns it."""
    from musel_ros.provenance import code_record

    if n_iter < MIN_ITERATIONS or workers < 1:
        raise StudyError(f"calibrate needs --n-iter >= {MIN_ITERATIONS} (two timing windows) and --workers >= 1, "
                         f"got {n_iter} and {workers}")
    groups = calibration_groups(n_iter)
    prepare_grids([g[0] for g in groups], workers)
    own_s = execution_s([g[0] for g in groups if is_spec(g[0].task)])  # the push tasks' pushes: measured here
    out(f"calibrating the study estimate: {len(groups)} lockstep groups "
        f"({', '.join(f'{label} x {runs}' for label, runs in CALIBRATION_GROUPS)}) on {workers} workers, "
        f"{n_iter} iterations")
    began = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="musel-calibrate-") as tmp:
        walls = run_groups(groups, Path(tmp), workers, out)
        measured = time.monotonic() - began
        timings = [read_timing(timing_path(Path(tmp) / "logs" / f"group-{i}.yaml")) for i in range(len(groups))]
    previous_path = out_path if out_path.exists() else estimate.COST_MODEL_FILE  # the peers' costs carry over
    previous = json.loads(previous_path.read_text()) if previous_path.exists() else {}
    model = fit(groups, timings, walls, own_s, previous)
    model["efficiency"] = 1.0
    modelled = estimate.estimate_study_s(groups, workers, model=model, execute_s=own_s)
    model["efficiency"] = measured / modelled
    model = {"measured": time.strftime("%Y-%m-%d"), "by": shlex.join(["musel-study", *sys.argv[1:]]),
             "code": code_record(), "machine": {"cpus": os.cpu_count(), "platform": platform.platform(),
                                                "python": platform.python_version()},
             "calibration": {"groups": [f"{label} x {len(g)} x {g[0].n_iter}"
                                        for (label, _), g in zip(CALIBRATION_GROUPS, groups)],
                             "workers": workers, "measured_s": measured, "group_walls_s": walls,
                             "own_task_execute_s": own_s},
             **model}
    out_path.write_text(json.dumps(model, indent=1) + "\n")
    out(f"calibration took {estimate.format_duration(measured)} (the model alone: {estimate.format_duration(modelled)},"
        f" efficiency {model['efficiency']:.3f}); wrote {out_path}")
    return model
