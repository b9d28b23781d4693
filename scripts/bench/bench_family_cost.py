#!/usr/bin/env python3
"""Cost of each model family per active-learning iteration as the training set grows; prints a table, writes JSON.

For each family (svdkl, exact_gp, auto) and training-set size n, in a fresh process each (so that its peak memory
is its own), on the push tasks' shape (musel_ros.world.synthetic: 3 inputs encoded as 4, 2 effects), one thread:
  round_ms     a training round without a hyperparameter fit (exact_gp: the block update for one new sample)
  refit_ms     a round with a fit (exact_gp: L-BFGS from two starts; svdkl: none, so its round)
  predict_ms   a prediction of the paper's 500 candidates
  errors_ms    the training errors of all n samples (the LP's input)
  iteration_ms what an iteration costs on average at this size: round + predict + errors, plus the refit's
               cost spread over the iterations between two refits (n * refit_growth of them)
  peak_rss_mb  the process's peak resident memory, and per effect output above the process's baseline

Usage: .venv/bin/python scripts/bench/bench_family_cost.py [--sizes 100 500 1000 2000 3000] [--quick]
       [--out results/bench_family_cost.json]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
FAMILIES = ("svdkl", "exact_gp", "auto")
SIZES = (100, 500, 1000, 2000, 3000)
CANDIDATES = 500
REPEATS = 3


def peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def measure(family: str, n: int) -> dict:
    """One family at one size, in this process."""
    import torch

    from musel_ros.model import families
    from musel_ros.model.config import ModelConfig
    from musel_ros.world.synthetic import TASK, smooth_effect

    torch.set_num_threads(1)
    rng = np.random.default_rng(n)
    settings = {"auto_exact_max": n + REPEATS + 1} if family == "auto" else {}
    model = families.build(TASK, ModelConfig(model=family, seed=0, **settings))
    raw = TASK.sample(n + REPEATS, rng)
    effects = smooth_effect(raw)
    baseline = peak_rss_mb()
    model.add(raw[:n], effects[:n])
    started = time.perf_counter()
    model.train_round()  # the first round fits (exact_gp) or initialises (svdkl)
    refit_ms = 1e3 * (time.perf_counter() - started)
    rounds = []
    for i in range(REPEATS):  # one new sample each, as an iteration adds it: no refit (growth < refit_growth)
        model.add(raw[n + i:n + i + 1], effects[n + i:n + i + 1])
        started = time.perf_counter()
        model.train_round()
        rounds.append(time.perf_counter() - started)
    candidates = TASK.sample(CANDIDATES, rng)
    predict, errors = [], []
    for _ in range(REPEATS):
        started = time.perf_counter()
        model.predict(candidates)
        predict.append(time.perf_counter() - started)
        started = time.perf_counter()
        model.training_errors()
        errors.append(time.perf_counter() - started)
    round_ms, predict_ms, errors_ms = (1e3 * float(np.median(t)) for t in (rounds, predict, errors))
    config = model.config
    between_refits = max(1.0, n * config.refit_growth) if family != "svdkl" else 1.0
    refit_share = refit_ms / between_refits if family != "svdkl" else 0.0
    peak = peak_rss_mb()
    return {"family": family, "n": n, "round_ms": round_ms, "refit_ms": refit_ms if family != "svdkl" else round_ms,
            "predict_ms": predict_ms, "errors_ms": errors_ms,
            "iteration_ms": round_ms + predict_ms + errors_ms + refit_share, "peak_rss_mb": peak,
            "rss_per_output_mb": (peak - baseline) / TASK.effect_dim}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", type=int, default=list(SIZES))
    parser.add_argument("--families", nargs="+", default=list(FAMILIES))
    parser.add_argument("--quick", action="store_true", help="sizes 100 and 500 only")
    parser.add_argument("--one", nargs=2, metavar=("FAMILY", "N"), help=argparse.SUPPRESS)
    parser.add_argument("--out", type=Path, default=REPO / "results" / "bench_family_cost.json")
    args = parser.parse_args(argv)
    if args.one:
        print(json.dumps(measure(args.one[0], int(args.one[1]))))
        return 0
    sizes = [100, 500] if args.quick else args.sizes
    results = []
    print(f"{'family':<9} {'n':>5} {'round':>9} {'refit':>9} {'predict':>9} {'errors':>9} {'per it.':>9} "
          f"{'MB/output':>9}")
    for family in args.families:
        for n in sizes:
            out = subprocess.run([sys.executable, __file__, "--one", family, str(n)], capture_output=True, text=True,
                                 check=True)
            r = json.loads(out.stdout.strip().splitlines()[-1])
            results.append(r)
            print(f"{family:<9} {n:>5} {r['round_ms']:>9.1f} {r['refit_ms']:>9.1f} {r['predict_ms']:>9.1f} "
                  f"{r['errors_ms']:>9.1f} {r['iteration_ms']:>9.1f} {r['rss_per_output_mb']:>9.1f}", flush=True)
    record = {"machine": platform.processor() or platform.machine(), "cpus": os.cpu_count(), "threads": 1,
              "load_1min": os.getloadavg()[0], "candidates": CANDIDATES, "results": results}
    args.out.write_text(json.dumps(record, indent=1) + "\n")
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
