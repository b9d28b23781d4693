#!/usr/bin/env python3
"""Do tasks of any effect scale learn with the defaults? The final normalised RMSE of MUSEL runs of the plug-in
examples with the defaults (each effect's own scale, musel_ros.model.scales) beside every one-scale setting a user
could tune (`--settings effect_scale=X`), paired by seed.

Each (example, setting) is one lockstep group of the seeds (`musel-run --group`, in-process), two groups at a time.
Writes results/effect_scales.json (every run's final NRMSE and per-effect RMSE, and per example the best setting, the
defaults' ratio to it and a paired test) and results/effect_scales.png.

    .venv/bin/python scripts/probes/effect_scales.py                      # 2 examples x 7 settings x 5 seeds x 300 it
    .venv/bin/python scripts/probes/effect_scales.py --seeds 0 --n-iter 50 --scales 0.1   # a quick look
"""
from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import numpy as np
import yaml
from scipy import stats

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = {"planar_arm": "examples/planar_arm.py:TASK", "throw": "examples/throw.py:TASK"}
DEFAULTS = "defaults"
ACCEPTED_RATIO = 1.05  # the defaults' final NRMSE may exceed the best setting's by 5 % (issue 22)
MODEL = "model=svdkl"  # the family measured: the scales matter most to the SVDKL, whose priors are in scaled units


def run_group(task: str, setting: str, seeds, n_iter: int, runs_dir: Path) -> dict[int, dict]:
    """One lockstep group of MUSEL runs of `task` under `setting` (DEFAULTS or NAME=VALUE): seed -> summary.yaml."""
    tag = setting.replace("=", "-")
    runs = [{"run_id": f"{tag}-s{seed}",
             "run": {"task": task, "strategy": "musel", "seed": seed, "n_iter": n_iter, "eval_every": n_iter,
                     "settings": [MODEL] if setting == DEFAULTS else [MODEL, setting]}} for seed in seeds]
    spec = runs_dir / f"{tag}.yaml"
    spec.write_text(yaml.safe_dump({"runs": runs}))
    done = subprocess.run([str(Path(sys.executable).with_name("musel-run")), "--group", str(spec), "--runs-dir",
                           str(runs_dir)], cwd=ROOT, capture_output=True, text=True)
    if done.returncode:
        raise RuntimeError(f"musel-run --group {spec} exited {done.returncode}: {done.stderr[-2000:]}")
    return {seed: yaml.safe_load((runs_dir / f"{tag}-s{seed}" / "summary.yaml").read_text()) for seed in seeds}


def verdict(nrmse: dict[str, list[float]]) -> dict:
    """The best setting by mean final NRMSE, the defaults' ratio to it, and a paired test (Wilcoxon signed-rank,
    exact; a t-test beside it) of defaults vs best, by seed."""
    best = min((s for s in nrmse if s != DEFAULTS), key=lambda s: np.mean(nrmse[s]))
    ours, theirs = np.array(nrmse[DEFAULTS]), np.array(nrmse[best])
    ratio = float(np.mean(ours) / np.mean(theirs))
    return {"best_setting": best, "defaults_mean": float(np.mean(ours)), "best_mean": float(np.mean(theirs)),
            "ratio_defaults_to_best": ratio, "accepted": ratio <= ACCEPTED_RATIO, "n_seeds": len(ours),
            "wilcoxon_p": float(stats.wilcoxon(ours, theirs).pvalue) if np.any(ours != theirs) else 1.0,
            "ttest_rel_p": float(stats.ttest_rel(ours, theirs).pvalue) if np.any(ours != theirs) else 1.0}


def plot(results: dict, path: Path) -> None:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(results), figsize=(5 * len(results), 3.6), squeeze=False)
    for ax, (example, by_setting) in zip(axes[0], results.items()):
        names = list(by_setting["nrmse"])
        for x, name in enumerate(names):
            values = by_setting["nrmse"][name]
            ax.scatter([x] * len(values), values, s=12, color="C0" if name == DEFAULTS else "0.5")
            ax.hlines(np.mean(values), x - 0.3, x + 0.3, color="C3" if name == DEFAULTS else "k")
        ax.set_xticks(range(len(names)), [n.replace("effect_scale=", "") for n in names], rotation=30)
        ax.set_yscale("log")
        ax.set_xlabel("effect_scale setting")
        ax.set_ylabel("final normalised RMSE")
        ax.set_title(f"{example}: defaults / best = {by_setting['verdict']['ratio_defaults_to_best']:.3f}")
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--examples", nargs="+", default=list(EXAMPLES), choices=list(EXAMPLES))
    parser.add_argument("--scales", nargs="+", type=float, default=[0.01, 0.03, 0.1, 0.3, 1.0, 3.0])
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2, 3, 4])
    parser.add_argument("--n-iter", type=int, default=300)
    parser.add_argument("--parallel", type=int, default=2, help="groups at a time (one core each)")
    parser.add_argument("--out", type=Path, default=ROOT / "results" / "effect_scales.json")
    args = parser.parse_args(argv)
    settings = [DEFAULTS] + [f"effect_scale={s:g}" for s in args.scales]
    jobs = [(example, setting) for example in args.examples for setting in settings]
    started = time.monotonic()
    with tempfile.TemporaryDirectory(prefix="effect_scales-") as tmp, ThreadPoolExecutor(args.parallel) as pool:
        def job(item):
            example, setting = item
            runs_dir = Path(tmp) / example
            runs_dir.mkdir(exist_ok=True)
            summaries = run_group(EXAMPLES[example], setting, args.seeds, args.n_iter, runs_dir)
            print(f"{example} {setting}: mean NRMSE {np.mean([s['final_nrmse'] for s in summaries.values()]):.4f} "
                  f"({time.monotonic() - started:.0f} s)", flush=True)
            return summaries
        done = dict(zip(jobs, pool.map(job, jobs)))
    results = {}
    for example in args.examples:
        nrmse = {s: [done[example, s][seed]["final_nrmse"] for seed in args.seeds] for s in settings}
        per_effect = {s: [done[example, s][seed]["final_rmse_per_effect"] for seed in args.seeds] for s in settings}
        results[example] = {"task": EXAMPLES[example], "nrmse": nrmse, "rmse_per_effect": per_effect,
                            "verdict": verdict(nrmse) if len(settings) > 1 else {}}
    out = {"command": " ".join(["scripts/probes/effect_scales.py", *(argv if argv is not None else sys.argv[1:])]),
           "n_iter": args.n_iter, "seeds": args.seeds, "strategy": "musel", "wall_s": time.monotonic() - started,
           "examples": results}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(out, indent=1) + "\n")
    plot(results, args.out.with_suffix(".png"))
    for example, result in results.items():
        print(f"{example}: {json.dumps(result['verdict'])}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
