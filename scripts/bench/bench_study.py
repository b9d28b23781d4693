#!/usr/bin/env python3
"""Benchmark of the study engine: the cost per run-iteration of runs alone (R = 1) against lockstep groups of
R = 2, 5, 10, split into train / select / push / eval, at training-set sizes n over a 3000-iteration run, side by
side in one process; then the contention of two groups side by side.

    .venv/bin/python scripts/bench/bench_study.py [--out results/bench_study.json]

Each (R, n) point builds a LockstepGroup (its members' real backends: worlds, selectors, models), pre-fills each
member with n samples (synthetic effects: the cost does not depend on their values) and times the group's real
computations as a run's iteration performs them (the rendezvous itself, a lock and a wake-up per call, is left
out; the contention run below includes it). Pushes are real full-arm pushes and do not depend on R or n. These
are the phases timed apart; what a study's estimate prices a group at is measured on real groups (`musel-study
calibrate`, musel_ros.study.calibrate).
"""
from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import torch

from musel_ros import numerics
from musel_ros.run.backend import SELECT_STREAM, stream_seed
from musel_ros.run.config import RunConfig
from musel_ros.run.lockstep import LockstepGroup
from musel_ros.study.groups import RUN_ENV, group_command, group_spec
from musel_ros.world.synthetic import smooth_effect
from musel_ros.world import test_grid

REPO = Path(__file__).resolve().parents[2]
SIZES = (100, 500, 1000, 2000, 3000)
GROUP_SIZES = (1, 2, 5, 10)
REPEATS = 3
PUSHES = 30
CONTENTION_GROUP, CONTENTION_ITERATIONS = 5, 150
PAPER_PROTOCOL = {"one_sphere": ["random", "md", "musel", "sigma", "lp", "musel-no-sigma", "musel-no-lp",
                                 "musel-no-md"], "two_sphere": ["random", "md", "musel"]}


def prefilled(size: int, n: int, task: str = "one_sphere") -> LockstepGroup:
    group = LockstepGroup([RunConfig(task=task, seed=seed) for seed in range(size)], out=lambda line: None,
                          world_processes=False)
    for member, backend in enumerate(group.backends):
        raw = backend.task_space.sample(n, np.random.default_rng(1000 * member + n))
        backend.add(raw, smooth_effect(raw))
    group.train({m: None for m in range(size)})  # warm-up; forms the group's ModelGroup
    return group


def select_all(group: LockstepGroup, iteration: int) -> None:
    """What every member's select does (InProcessBackend.select), with the model computations batched."""
    members = {m: None for m in range(len(group.backends))}
    errors = group.training_errors(members)
    pending = {}
    for m, (backend, config) in enumerate(zip(group.backends, group.configs)):
        pending[m] = backend.selector.begin(config.strategy, config.m_cand, config.k,
                                            stream_seed(config.seed, SELECT_STREAM, iteration), iteration,
                                            backend.model.inputs, errors[m], backend.model.effects)
    sigma = group.predict({m: p.candidates for m, p in pending.items()})
    for m, p in pending.items():
        group.backends[m].selector.finish(p, sigma[m].sigma, sigma[m].mean)


def timed(fn, repeats: int) -> float:
    """Median seconds of fn() over repeats calls."""
    samples = []
    for i in range(repeats):
        started = time.perf_counter()
        fn(i)
        samples.append(time.perf_counter() - started)
    return float(np.median(samples))


def phase_costs(grids: dict) -> dict:
    """{R: {n: {train, select, eval_per_point}}} seconds per group call."""
    costs = {}
    grid = grids["one_sphere"]
    for size in GROUP_SIZES:
        costs[size] = {}
        for n in SIZES:
            group = prefilled(size, n)
            members = {m: None for m in range(size)}
            train = timed(lambda i: group.train(members), REPEATS)
            select = timed(lambda i: select_all(group, i), REPEATS)
            evaluation = timed(lambda i: group.predict({m: grid.inputs for m in members}), 1)
            costs[size][n] = {"train": train, "select": select, "eval_per_point": evaluation / (size * len(grid.inputs))}
            group.close()
            print(f"R={size:2d} n={n:4d}: train {1e3 * train:7.1f} ms, select {1e3 * select:6.1f} ms per group "
                  f"iteration ({1e3 * (train + select) / size:5.1f} ms per run-iteration)", flush=True)
    return costs


def push_costs() -> dict:
    """Median seconds of one full-arm push per task (a member's world, PUSHES random inputs)."""
    out = {}
    for task in PAPER_PROTOCOL:
        group = LockstepGroup([RunConfig(task=task)], out=lambda line: None, world_processes=False)
        backend = group.backends[0]
        raw = backend.task_space.sample(PUSHES, np.random.default_rng(3))
        out[task] = timed(lambda i: backend.execute(raw[i:i + 1]), PUSHES)
        group.close()
    return out


def push_physical_limit() -> dict:
    """Simulation steps per push and the mean cost of one stepSimulation within the push (timed around the bare
    call): their product is what a push costs with nothing but physics (the rest: IK, motor commands, the rest
    test, Python)."""
    group = LockstepGroup([RunConfig()], out=lambda line: None, world_processes=False)
    world = group.backends[0].world
    step, spent = world.scene.step, []

    def timed_step():
        started = time.perf_counter()
        step()
        spent.append(time.perf_counter() - started)

    world.scene.step = timed_step
    raw = world.task_space.sample(PUSHES, np.random.default_rng(3))
    started = time.perf_counter()
    for row in raw:
        world.push(*row)
    per_push = (time.perf_counter() - started) / PUSHES
    group.close()
    steps = len(spent) / PUSHES
    physics = sum(spent) / PUSHES
    return {"steps_per_push": steps, "step_us": 1e6 * physics / steps, "physics_ms": 1e3 * physics,
            "push_mean_ms": 1e3 * per_push, "physics_share": physics / per_push}


def command_for(configs, runs_dir: Path) -> list[str]:
    """The `musel-run --group` command of these runs (its spec written into runs_dir)."""
    spec = runs_dir / f"spec-{len(list(runs_dir.glob('spec-*')))}.yaml"
    spec.write_text(group_spec(configs))
    return group_command(spec, runs_dir)


def contention() -> dict:
    """Wall time of one real group process alone and of two side by side (same sizes, other seeds)."""
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        env = {**os.environ, **RUN_ENV}

        def group(first_seed):
            return [RunConfig(seed=first_seed + s, n_iter=CONTENTION_ITERATIONS, eval_every=CONTENTION_ITERATIONS)
                    for s in range(CONTENTION_GROUP)]

        started = time.perf_counter()
        subprocess.run(command_for(group(0), tmp), env=env, check=True, capture_output=True)
        alone = time.perf_counter() - started
        started = time.perf_counter()
        procs = [subprocess.Popen(command_for(group(100 * (i + 1)), tmp), env=env, stdout=subprocess.DEVNULL,
                                  stderr=subprocess.DEVNULL) for i in range(2)]
        assert all(p.wait() == 0 for p in procs)
        both = time.perf_counter() - started
    return {"group_size": CONTENTION_GROUP, "iterations": CONTENTION_ITERATIONS, "alone_s": alone,
            "two_side_by_side_s": both, "contention": both / alone}


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, default=REPO / "results" / "bench_study.json")
    args = parser.parse_args()
    torch.set_num_threads(1)
    grids = {task: test_grid.load_or_create(RunConfig(task=task).world_config(), None, workers=2)
             for task in PAPER_PROTOCOL}
    started = time.perf_counter()
    prefilled(1, 1).close()
    start_s = time.perf_counter() - started + 3.0  # + the interpreter and imports of a group process (~3 s here)
    pushes = push_costs()
    print(f"push (median of {PUSHES}): " + ", ".join(f"{t} {1e3 * s:.1f} ms" for t, s in pushes.items()), flush=True)
    limit = push_physical_limit()
    print(f"push physics: {limit['steps_per_push']:.0f} steps x {limit['step_us']:.1f} us = "
          f"{limit['physics_ms']:.1f} ms of a {limit['push_mean_ms']:.1f} ms push (mean)", flush=True)
    costs = phase_costs(grids)
    side_by_side = contention()
    print(f"contention: one group of {CONTENTION_GROUP} alone {side_by_side['alone_s']:.1f} s, two side by side "
          f"{side_by_side['two_side_by_side_s']:.1f} s: x{side_by_side['contention']:.2f}", flush=True)
    per_run_iteration = {}
    n_all = np.arange(1, 3001, dtype=float)
    eval_per_point = float(np.median([c[n]["eval_per_point"] for c in costs.values() for n in c]))
    for size in GROUP_SIZES:
        train, select = (np.interp(n_all, SIZES, [costs[size][n][phase] for n in SIZES]).mean() / size
                         for phase in ("train", "select"))
        per_run_iteration[size] = {"train_ms": 1e3 * train, "select_ms": 1e3 * select,
                                   "push_ms": 1e3 * pushes["one_sphere"],
                                   "eval_ms": 1e3 * eval_per_point * len(grids["one_sphere"].inputs) / 100}
        per_run_iteration[size]["total_ms"] = sum(per_run_iteration[size].values())
    solo_train = per_run_iteration[1]["train_ms"]
    report = {
        "machine": f"{os.cpu_count()} cores", "torch_threads": 1, "numerics": numerics.record(),
        "sizes_n": list(SIZES), "group_sizes": list(GROUP_SIZES), "repeats": REPEATS,
        "per_run_iteration_mean_over_n_1_to_3000": {str(r): v for r, v in per_run_iteration.items()},
        "training_cost_ratio_group_to_solo": {str(r): per_run_iteration[r]["train_ms"] / solo_train
                                              for r in GROUP_SIZES},
        "phase_costs_per_group_call_s": {str(r): {str(n): c for n, c in by_n.items()} for r, by_n in costs.items()},
        "push_median_s": pushes, "push_physical_limit": limit, "contention": side_by_side,
        "start_s": start_s,
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    for size in GROUP_SIZES:
        p = per_run_iteration[size]
        print(f"R={size:2d}: per run-iteration train {p['train_ms']:.1f} select {p['select_ms']:.1f} push "
              f"{p['push_ms']:.1f} eval {p['eval_ms']:.2f} = {p['total_ms']:.1f} ms; training x"
              f"{p['train_ms'] / solo_train:.2f} of solo")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    numerics.pin_process()
    sys.exit(main())
