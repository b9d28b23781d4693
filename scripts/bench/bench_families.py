#!/usr/bin/env python3
"""The learner's model families against the textbook GP on the same experiences; prints a table, writes JSON and a
figure.

Each (task, strategy, seed, model) is a real in-process musel-run (default settings but `--settings model=...`),
resumable: a finished run folder is not run again. After each run, scikit-learn's GaussianProcessRegressor (one per
effect: ConstantKernel * ARD RBF + WhiteKernel, normalize_y, on the encoded inputs the model sees) is fitted on
that run's own experiences, and both are scored on the run's test grid by the normalised RMSE (musel_ros.task.units);
run_s is the run's own loop time (metrics.csv's elapsed_s at its end: no start-up, no test grid).
The summary per (task, strategy, model): mean nRMSE of the model and of scikit-learn, the per-seed ratio
model / scikit-learn (geometric mean and worst), and, per (task, strategy), each family paired by seed with the
default model (scipy.stats.ttest_rel on log nRMSE; Wilcoxon beside it).

Usage: .venv/bin/python scripts/bench/bench_families.py [--tasks ...] [--strategies random musel] [--seeds 0 1 2 3 4]
       [--models svdkl exact_gp auto] [--n-iter 300] [--workers 2] [--runs-dir runs/bench_families]
       [--out results/bench_families.json]
"""
from __future__ import annotations

import argparse
import csv
import itertools
import json
import os
import platform
import subprocess
import sys
import warnings
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
EXAMPLE_TASKS = [str(REPO / "examples" / "throw.py") + ":TASK", str(REPO / "examples" / "planar_arm.py") + ":TASK",
                 "box"]


def task_label(task: str) -> str:
    return Path(task.split(":")[0]).stem if ":" in task else task


def run_name(task: str, strategy: str, seed: int, model: str) -> str:
    return f"{task_label(task)}-{strategy}-{model}-s{seed}"


def run_once(args, task, strategy, seed, model) -> dict:
    """One musel-run (skipped when its folder finished before), then scikit-learn on its experiences."""
    from musel_ros.run.folder import RunFolder

    name = run_name(task, strategy, seed, model)
    folder = args.runs_dir / name
    if not (folder / "summary.yaml").is_file():
        command = [str(Path(sys.executable).parent / "musel-run"), "--in-process", "--no-progress", "--task", task,
                   "--strategy", strategy, "--seed", str(seed), "--n-iter", str(args.n_iter), "--eval-every",
                   str(args.n_iter), "--runs-dir", str(args.runs_dir), "--run-id", name, "--settings",
                   f"model={model}"]
        result = subprocess.run(command, capture_output=True, text=True)
        if result.returncode != 0:
            raise RuntimeError(f"{name} failed: {result.stderr.strip()[-500:]}")
    run = RunFolder(folder)
    with open(folder / "metrics.csv") as f:
        run_s = float(list(csv.DictReader(f))[-1]["elapsed_s"])  # the run's loop, without start-up and grid
    final = run.evaluations()[-1]
    rows = [e for e in run.experiences() if not e["failed"]]
    reference = textbook_gp(task, np.array([e["input"] for e in rows]), np.array([e["effect"] for e in rows]))
    print(f"{name}: nRMSE {final.nrmse:.4g}, scikit-learn {reference:.4g} (run {run_s:.0f} s)", flush=True)
    return {"task": task_label(task), "strategy": strategy, "seed": seed, "model": model, "nrmse": final.nrmse,
            "rmse": final.rmse, "sklearn_nrmse": reference, "ratio": final.nrmse / reference,
            "experiences": len(rows), "run_s": run_s}


def textbook_gp(task: str, inputs: np.ndarray, effects: np.ndarray) -> float:
    """nRMSE on the task's test grid of one scikit-learn GP per effect fitted on (inputs, effects)."""
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import RBF, ConstantKernel, WhiteKernel

    from musel_ros.task import test_grid
    from musel_ros.model.scales import grid_spread
    from musel_ros.run.task_kinds import grid_source
    from musel_ros.run.task_refs import task_ref
    from musel_ros.task.units import normalised_rmse

    ref = task_ref(task, "full")
    grid = test_grid.load(grid_source(ref), progress=False)
    space = ref.space()
    x, x_test = space.encode(inputs), space.encode(grid.inputs)
    per_effect = []
    for e in range(effects.shape[1]):
        kernel = ConstantKernel() * RBF(np.ones(x.shape[1])) + WhiteKernel()
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")  # hyperparameters at their bounds
            gp = GaussianProcessRegressor(kernel, normalize_y=True, random_state=0).fit(x, effects[:, e])
        per_effect.append(np.sqrt(np.mean((gp.predict(x_test) - grid.effects[:, e]) ** 2)))
    return normalised_rmse(per_effect, grid_spread(grid.effects))


def summarise(runs: list[dict], default_of) -> dict:
    from scipy import stats

    summary = {}
    keys = sorted({(r["task"], r["strategy"]) for r in runs})
    for task, strategy in keys:
        cell = [r for r in runs if (r["task"], r["strategy"]) == (task, strategy)]
        by_model = {}
        for model in sorted({r["model"] for r in cell}):
            rows = sorted((r for r in cell if r["model"] == model), key=lambda r: r["seed"])
            ratios = np.array([r["ratio"] for r in rows])
            by_model[model] = {"seeds": [r["seed"] for r in rows],
                               "nrmse_mean": float(np.mean([r["nrmse"] for r in rows])),
                               "sklearn_nrmse_mean": float(np.mean([r["sklearn_nrmse"] for r in rows])),
                               "ratio_geomean": float(np.exp(np.mean(np.log(ratios)))),
                               "ratio_worst": float(ratios.max()),
                               "run_s_mean": float(np.mean([r["run_s"] for r in rows]))}
        default = default_of(task)
        base = {r["seed"]: r["nrmse"] for r in cell if r["model"] == default}
        for model, entry in by_model.items():
            if model == default:
                continue
            seeds = [r["seed"] for r in cell if r["model"] == model and r["seed"] in base]
            ours = np.log([next(r["nrmse"] for r in cell if r["model"] == model and r["seed"] == s) for s in seeds])
            theirs = np.log([base[s] for s in seeds])
            if len(seeds) >= 2:
                entry[f"vs_{default}"] = {
                    "n_seeds": len(seeds), "mean_log_ratio": float(np.mean(ours - theirs)),
                    "ttest_rel_p": float(stats.ttest_rel(ours, theirs).pvalue),
                    "wilcoxon_p": float(stats.wilcoxon(ours, theirs).pvalue) if np.any(ours != theirs) else 1.0}
        summary[f"{task}/{strategy}"] = by_model
    return summary


def figure(summary: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    cells = list(summary)
    models = sorted({m for cell in summary.values() for m in cell})
    fig, ax = plt.subplots(figsize=(max(6, 1.2 * len(cells)), 3.6), constrained_layout=True)
    width = 0.8 / len(models)
    for i, model in enumerate(models):
        values = [summary[c].get(model, {}).get("ratio_geomean", np.nan) for c in cells]
        ax.bar(np.arange(len(cells)) + i * width, values, width, label=model)
    ax.axhline(1.0, color="k", lw=0.8)
    ax.axhline(1.25, color="k", lw=0.8, ls="--", label="1.25x")
    ax.set_yscale("log")
    ax.set_xticks(np.arange(len(cells)) + 0.4 - width / 2, cells, rotation=20, ha="right")
    ax.set_ylabel("nRMSE / scikit-learn GP (geo. mean)")
    ax.legend(fontsize=8)
    fig.savefig(path, dpi=120)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--tasks", nargs="+", default=EXAMPLE_TASKS)
    parser.add_argument("--strategies", nargs="+", default=["random", "musel"])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2, 3, 4])
    parser.add_argument("--models", nargs="+", default=["svdkl", "exact_gp", "auto"])
    parser.add_argument("--n-iter", type=int, default=300)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--runs-dir", type=Path, default=REPO / "runs" / "bench_families")
    parser.add_argument("--out", type=Path, default=REPO / "results" / "bench_families.json")
    args = parser.parse_args(argv)
    from musel_ros.model.config import ModelConfig

    os.environ.setdefault("OMP_NUM_THREADS", "1")
    plan = list(itertools.product(args.tasks, args.strategies, args.seeds, args.models))
    print(f"{len(plan)} runs of {args.n_iter} iterations on {args.workers} workers", flush=True)
    with ThreadPoolExecutor(args.workers) as pool:
        runs = list(pool.map(lambda item: run_once(args, *item), plan))
    previous = json.loads(args.out.read_text()) if args.out.is_file() else {"runs": []}
    keyed = {(r["task"], r["strategy"], r["seed"], r["model"]): r for r in previous.get("runs", []) + runs
             if "run_s" in r}
    runs = [keyed[k] for k in sorted(keyed)]

    def default_of(task):
        return ModelConfig().for_task(task).model

    summary = summarise(runs, default_of)
    record = {"n_iter": args.n_iter, "machine": platform.processor() or platform.machine(), "cpus": os.cpu_count(),
              "reference": "scikit-learn GaussianProcessRegressor per effect: ConstantKernel * ARD RBF + "
                           "WhiteKernel, normalize_y, on the encoded inputs",
              "summary": summary, "runs": runs}
    args.out.write_text(json.dumps(record, indent=1) + "\n")
    figure(summary, args.out.with_suffix(".png"))
    print(f"\n{'task/strategy':<22} {'model':<9} {'nRMSE':>9} {'sklearn':>9} {'ratio':>7} {'worst':>7}")
    for cell, models in summary.items():
        for model, s in models.items():
            print(f"{cell:<22} {model:<9} {s['nrmse_mean']:>9.3g} {s['sklearn_nrmse_mean']:>9.3g} "
                  f"{s['ratio_geomean']:>7.3f} {s['ratio_worst']:>7.3f}")
    print(f"wrote {args.out} and {args.out.with_suffix('.png')}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
