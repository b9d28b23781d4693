#!/usr/bin/env python3
"""Benchmark one iteration's learning-progress work (paper Sec. 3.4) side by side with the same code at another
commit: the update with the training errors of n samples, the candidates' LP and the snapshot's region values, as
a run does them once per iteration, on the paper's 7 x 7 x 7 regions. Both implementations get the same inputs and
must give bitwise the same LP; the JSON holds each one's median and the ratio (this machine is noisy: compare the
ratio, measured in one run).

Usage: .venv/bin/python scripts/bench/bench_lp.py [--against HEAD~1] [--n 3000] [--repeats 200]
       [--out results/bench_lp.json]
"""
from __future__ import annotations

import argparse
import importlib.util
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from musel_ros.selection import learning_progress
from musel_ros.world.config import WorldConfig

REPO = Path(__file__).resolve().parents[2]
MODULE = "musel_ros/selection/learning_progress.py"
CANDIDATES, BINS = 500, (7, 7, 7)


def module_at(revision: str):
    """musel_ros.selection.learning_progress as it was at `revision` (git show), imported under another name."""
    source = subprocess.run(["git", "-C", str(REPO), "show", f"{revision}:{MODULE}"], capture_output=True,
                            text=True, check=True).stdout
    path = Path(tempfile.mkdtemp()) / "learning_progress_then.py"
    path.write_text(source)
    spec = importlib.util.spec_from_file_location("learning_progress_then", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def iteration_seconds(module, train: np.ndarray, errors: np.ndarray, candidates: np.ndarray, repeats: int
                      ) -> tuple[list[float], np.ndarray]:
    space = WorldConfig().task_space()
    progress = module.LearningProgress(space.lower, space.upper, BINS)
    seconds = []
    for i in range(repeats):
        started = time.perf_counter()
        progress.update(train, errors[i])
        lp = progress(candidates)
        progress.region_values()  # the snapshot record's
        seconds.append(time.perf_counter() - started)
    return seconds, lp


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--against", default="HEAD~1", help="the commit to compare with")
    parser.add_argument("--n", type=int, default=3000, help="training samples")
    parser.add_argument("--repeats", type=int, default=200)
    parser.add_argument("--out", type=Path, default=Path("results/bench_lp.json"))
    args = parser.parse_args()
    space = WorldConfig().task_space()
    rng = np.random.default_rng(0)
    train, candidates = space.sample(args.n, rng), space.sample(CANDIDATES, rng)
    errors = np.abs(rng.normal(0.02, 0.01, (args.repeats, args.n))) * np.linspace(1.0, 0.5, args.repeats)[:, None]
    then = module_at(args.against)
    results = {}
    for name, module in (("then", then), ("now", learning_progress), ("then_again", then)):
        seconds, lp = iteration_seconds(module, train, errors, candidates, args.repeats)
        results[name] = {"median_ms": 1e3 * float(np.median(seconds)), "p90_ms": 1e3 * float(np.percentile(seconds, 90)),
                         "lp": lp}
    if not all(np.array_equal(results["now"]["lp"], results[k]["lp"]) for k in ("then", "then_again")):
        sys.exit("bench_lp: the two implementations give different LP")
    then_ms = min(results["then"]["median_ms"], results["then_again"]["median_ms"])
    report = {"what": "one iteration's LP work: update with n training errors, LP of the candidates, region values "
                      "of the snapshot (scripts/bench/bench_lp.py)",
              "against": subprocess.run(["git", "-C", str(REPO), "rev-parse", args.against], capture_output=True,
                                        text=True, check=True).stdout.strip(),
              "n_train": args.n, "candidates": CANDIDATES, "regions": int(np.prod(BINS)), "repeats": args.repeats,
              "then_ms": then_ms, "now_ms": results["now"]["median_ms"],
              "speedup": then_ms / results["now"]["median_ms"], "bitwise_equal_lp": True,
              "load_1min": os.getloadavg()[0]}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=1) + "\n")
    print(f"LP per iteration at n={args.n}: then {then_ms:.3f} ms, now {report['now_ms']:.3f} ms "
          f"(x{report['speedup']:.2f}); bitwise the same LP; wrote {args.out}")


if __name__ == "__main__":
    main()
