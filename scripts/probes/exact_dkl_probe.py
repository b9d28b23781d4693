#!/usr/bin/env python3
"""Would the paper's feature extractor help an exact GP (an `exact_dkl` family)? A probe; writes JSON.

For each task and seed, on the experiences of bench_families.py's random runs (runs/bench_families): an SVDKL is
trained on them for `--rounds` rounds (the online run's training and more), then an exact GP (this project's, the
default settings) is fitted on the encoded inputs and another on the SVDKL's learned features of the same inputs;
both are scored on the task's test grid (normalised RMSE). The learned features are frozen: a joint fit of MLP and
exact GP would do at least as well on the training data, so a probe that finds no gain on the test grid with them
says the family is not worth building yet.

Usage: .venv/bin/python scripts/probes/exact_dkl_probe.py [--tasks throw planar_arm box] [--seeds 0 1 2] [--rounds 600]
"""
from __future__ import annotations

import argparse
import json
from pathlib import Path

import numpy as np
import torch

from musel_ros.task import test_grid
from musel_ros.model import families
from musel_ros.model.config import ModelConfig
from musel_ros.model.scales import grid_spread
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.run.folder import RunFolder
from musel_ros.run.task_kinds import grid_source
from musel_ros.task import InputDimension, LINEAR, TaskSpace
from musel_ros.run.task_refs import task_ref
from musel_ros.task.units import normalised_rmse

REPO = Path(__file__).resolve().parents[2]
TASKS = {"throw": str(REPO / "examples" / "throw.py") + ":TASK",
         "planar_arm": str(REPO / "examples" / "planar_arm.py") + ":TASK", "box": "box"}


def nrmse(mean, truth, spread) -> float:
    return normalised_rmse(np.sqrt(np.mean((mean - truth) ** 2, axis=0)), spread)


def probe(task: str, seed: int, rounds: int, runs_dir: Path) -> dict:
    ref = task_ref(TASKS[task], "full")
    space, grid = ref.space(), test_grid.load(grid_source(ref), progress=False)
    spread = grid_spread(grid.effects)
    rows = [e for e in RunFolder(runs_dir / f"{task}-random-svdkl-s{seed}").experiences() if not e["failed"]]
    inputs, effects = np.array([e["input"] for e in rows]), np.array([e["effect"] for e in rows])
    svdkl = families.build(space, ModelConfig(model="svdkl", seed=seed), resolve_scales(space, ModelConfig(), spread))
    svdkl.add(inputs, effects)
    for _ in range(rounds):
        svdkl.train_round()
    exact = families.build(space, ModelConfig(model="exact_gp", seed=seed), resolve_scales(space, ModelConfig(), spread))
    exact.add(inputs, effects)
    exact.train_round()
    # The learned features as a task space of linear inputs, scaled to the unit box over training and grid features.
    train_z, grid_z = svdkl.features(inputs), svdkl.features(grid.inputs)
    low, high = np.minimum(train_z.min(0), grid_z.min(0)), np.maximum(train_z.max(0), grid_z.max(0)) + 1e-9
    feature_space = TaskSpace(tuple(InputDimension(f"z{i}", "1", LINEAR, lo, hi) for i, (lo, hi) in
                                    enumerate(zip(low, high))), space.effects)
    on_features = families.build(feature_space, ModelConfig(model="exact_gp", seed=seed),
                                 resolve_scales(feature_space, ModelConfig(), spread))
    on_features.add(train_z, effects)
    on_features.train_round()
    return {"task": task, "seed": seed, "n": len(rows), "svdkl_rounds": rounds,
            "svdkl": nrmse(svdkl.predict(grid.inputs).mean, grid.effects, spread),
            "exact_gp_on_inputs": nrmse(exact.predict(grid.inputs).mean, grid.effects, spread),
            "exact_gp_on_svdkl_features": nrmse(on_features.predict(grid_z).mean, grid.effects, spread)}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", default=list(TASKS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--rounds", type=int, default=600)
    parser.add_argument("--runs-dir", type=Path, default=REPO / "runs" / "bench_families")
    parser.add_argument("--out", type=Path, default=REPO / "results" / "exact_dkl_probe.json")
    args = parser.parse_args(argv)
    torch.set_num_threads(1)
    results = []
    for task in args.tasks:
        for seed in args.seeds:
            results.append(probe(task, seed, args.rounds, args.runs_dir))
            r = results[-1]
            print(f"{task} s{seed}: svdkl {r['svdkl']:.4g}, exact GP on inputs {r['exact_gp_on_inputs']:.4g}, "
                  f"on the SVDKL's features {r['exact_gp_on_svdkl_features']:.4g}", flush=True)
    args.out.write_text(json.dumps({"results": results}, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
