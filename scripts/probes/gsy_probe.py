#!/usr/bin/env python3
"""Why GSy ranks where it does (issue 35, docs/FIELD.md "BAIT and GSy explained"): where its samples go and where
its model is then wrong, against random and iGS on one sphere.

One lockstep group of random, gsy and igs x seeds 0..SEEDS-1 (the paper's settings, N_ITER iterations, the paper
grid); for every run: the share of its samples whose initial position lies within 10 mm of the region's edge
(musel_ros.study.analysis.in_boundary_band, the band of docs/FIELD.md's boundary counts), and its final model's
test RMSE on the paper grid split into the band and the interior. Each strategy's difference from random is paired
by seed (scipy.stats.ttest_rel). Writes results/gsy_probe.json.

Usage: .venv/bin/python scripts/probes/gsy_probe.py [--seeds 4] [--n-iter 1000] [--out results/gsy_probe.json]
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import yaml
from scipy import stats

from musel_ros.run.folder import RunFolder
from musel_ros.run.trained_model import load_run
from musel_ros.study.analysis import in_boundary_band
from musel_ros.world import test_grid as test_grids
from musel_ros.world.config import WorldConfig

STRATEGIES = ("random", "gsy", "igs")
MUSEL_RUN = str(Path(sys.executable).with_name("musel-run"))


def run_group(seeds: int, n_iter: int, runs_dir: Path) -> None:
    spec = {"runs": [{"run_id": f"{s}-s{seed}", "run": {"strategy": s, "seed": seed, "n_iter": n_iter,
                                                         "eval_every": n_iter}}
                     for s in STRATEGIES for seed in range(seeds)]}
    (runs_dir / "spec.yaml").write_text(yaml.safe_dump(spec))
    subprocess.run([MUSEL_RUN, "--group", str(runs_dir / "spec.yaml"), "--runs-dir", str(runs_dir)], check=True)


def measure(run_dir: Path, grid, band: np.ndarray, space) -> dict:
    experiences = RunFolder(run_dir).experiences()
    positions = np.array([[e["pos_x"], e["pos_y"]] for e in experiences])
    squared = np.mean((load_run(run_dir).predict(grid.inputs).mean - grid.effects) ** 2, axis=1)  # as the runs' RMSE
    return {"samples_in_band": float(np.mean(in_boundary_band(space, positions))),
            "rmse_band_mm": 1e3 * float(np.sqrt(squared[band].mean())),
            "rmse_interior_mm": 1e3 * float(np.sqrt(squared[~band].mean())),
            "rmse_mm": 1e3 * float(np.sqrt(squared.mean()))}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=4)
    parser.add_argument("--n-iter", type=int, default=1000)
    parser.add_argument("--out", type=Path, default=Path("results/gsy_probe.json"))
    args = parser.parse_args()
    started = time.time()
    world = WorldConfig()
    space = world.task_space()
    grid = test_grids.load_or_create(world, test_grids.PAPER_GRID_SHAPES[world.task], progress=False)
    band = in_boundary_band(space, grid.inputs[:, 1:3])
    with tempfile.TemporaryDirectory() as tmp:
        run_group(args.seeds, args.n_iter, Path(tmp))
        runs = {s: [measure(Path(tmp) / f"{s}-s{seed}", grid, band, space) for seed in range(args.seeds)]
                for s in STRATEGIES}
    summary = {}
    for s, rows in runs.items():
        summary[s] = {key: float(np.mean([r[key] for r in rows])) for key in rows[0]}
        if s != "random":
            for key in rows[0]:
                ours, theirs = [r[key] for r in rows], [r[key] for r in runs["random"]]
                summary[s][f"{key}_vs_random_p"] = float(stats.ttest_rel(ours, theirs).pvalue)
    report = {"task": world.task, "n_iter": args.n_iter, "seeds": args.seeds, "grid": list(grid.inputs.shape),
              "grid_in_band": float(band.mean()), "runs": runs, "summary": summary,
              "wall_s": round(time.time() - started, 1)}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1) + "\n")
    print(f"paper grid: {band.mean():.1%} of its points in the 10 mm band; {args.seeds} seeds, {args.n_iter} iterations")
    for s, row in summary.items():
        print(f"  {s:7} samples in band {row['samples_in_band']:.1%}, RMSE band {row['rmse_band_mm']:.1f} mm, "
              f"interior {row['rmse_interior_mm']:.1f} mm, all {row['rmse_mm']:.1f} mm")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
