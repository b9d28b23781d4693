#!/usr/bin/env python3
"""Benchmark k pushes across N sim nodes: the same musel-run with k = 4 on a graph of one sim and of two.

Each repetition starts the graph with scripts/start_nodes.sh --sims N (separate processes, as a user runs it),
runs `musel-run --sims N --k 4` for a few iterations and reads the phase times from the run's log (train, select,
and the push phase: the wall time of the iteration's concurrent Execute calls). N = 1 and N = 2 alternate, so a
noisy box slows both alike; the JSON reports medians per N and the ratios N=2 / N=1.

Usage: .venv/bin/python scripts/bench/bench_sims.py [--iterations 40] [--repeats 2] [--out results/bench_sims.json]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
BIN = Path(sys.executable).parent
K, GRID = 4, ("2", "3", "3")


def one_run(sims: int, iterations: int, runs: Path, tag: str) -> dict:
    """Phase medians [ms] of one run on a fresh graph of `sims` sim nodes."""
    from musel_ros.run.folder import RunFolder

    run_id = f"sims{sims}-{tag}"
    command = ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", "auto", "--sims", str(sims), "--",
               str(BIN / "musel-run"), "--sims", str(sims), "--k", str(K), "--n-iter", str(iterations),
               "--eval-every", str(iterations), "--grid", *GRID, "--runs-dir", str(runs), "--run-id", run_id,
               "--no-progress"]
    result = subprocess.run(command, capture_output=True, text=True, timeout=1200)
    if result.returncode:
        raise SystemExit(f"bench_sims: the run with --sims {sims} failed:\n{result.stderr[-2000:]}")
    rows = [r for r in RunFolder(runs / run_id).experiences() if r["iteration"] > 1]  # iteration 1: warm-up
    per_iteration = {}
    for r in rows:
        per_iteration[r["iteration"]] = (r["train_time"], r["select_time"], K * r["push_time"])
    train, select, push = (np.array(v) for v in zip(*per_iteration.values()))
    return {"train_ms": 1e3 * float(np.median(train)), "select_ms": 1e3 * float(np.median(select)),
            "push_phase_ms": 1e3 * float(np.median(push)),
            "iteration_ms": 1e3 * float(np.median(train + select + push))}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=40)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--out", type=Path, default=REPO / "results" / "bench_sims.json")
    args = parser.parse_args(argv)
    samples = {1: [], 2: []}
    with tempfile.TemporaryDirectory(prefix="bench-sims-") as tmp:
        for repeat in range(args.repeats):
            for sims in samples:
                samples[sims].append(one_run(sims, args.iterations, Path(tmp), str(repeat)))
                print(f"N={sims} repeat {repeat}: {samples[sims][-1]}", flush=True)
    medians = {f"N={sims}": {key: float(np.median([s[key] for s in runs])) for key in runs[0]}
               for sims, runs in samples.items()}
    ratios = {key: medians["N=2"][key] / medians["N=1"][key] for key in medians["N=1"]}
    report = {"k": K, "iterations_per_run": args.iterations, "repeats": args.repeats, "cpus": os.cpu_count(),
              "machine": platform.processor() or platform.machine(), "medians": medians,
              "ratio_two_sims_over_one": ratios, "runs": {f"N={s}": v for s, v in samples.items()}}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    for name, values in medians.items():
        print(f"{name}: " + ", ".join(f"{key} {value:.1f}" for key, value in values.items()))
    print("N=2 / N=1: " + ", ".join(f"{key} {value:.2f}" for key, value in ratios.items()))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
