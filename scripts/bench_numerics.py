#!/usr/bin/env python3
"""What the pinned numerics cost: the same in-process run with the pins and with the CPU's own kernels, side by side.

Each mode runs `musel-run --in-process` (one sphere, musel, seed 0, --n-iter iterations, a 3 x 4 x 4 test grid)
--repeats times, interleaved, in fresh processes; per mode it reports the median train / select / push time per
iteration (from the logged experiences) and their sum per iteration, and the ratios pinned / native.
Then it runs scripts/bench_loop.py --in-process-only (one iteration at n = 100, 1000, 2000 training samples) in both
modes and adds its medians and ratios. Writes results/bench_numerics.json. docs/REPRODUCIBILITY.md explains the pins.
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

from musel_ros.numerics import OPT_OUT, PINNED_ENV
from musel_ros.run.folder import RunFolder

PHASES = ("train_time", "select_time", "push_time")


def environment(mode: str) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in PINNED_ENV and k != OPT_OUT}
    return {**env, **PINNED_ENV} if mode == "pinned" else {**env, OPT_OUT: "1"}


def one_run(mode: str, n_iter: int, tmp: Path, index: int) -> dict:
    run_id = f"{mode}-{index}"
    command = [sys.executable, "-m", "musel_ros.orchestrator", "--in-process", "--n-iter", str(n_iter),
               "--eval-every", str(n_iter), "--grid", "3", "4", "4", "--grid-workers", "1", "--no-progress",
               "--runs-dir", str(tmp), "--run-id", run_id]
    env = {**environment(mode), "MUSEL_CACHE_DIR": str(tmp / f"cache-{mode}")}
    subprocess.run(command, env=env, check=True, capture_output=True)
    folder = RunFolder(tmp / run_id)
    rows = [r for r in folder.experiences() if r["iteration"] >= 1]
    result = {phase: 1e3 * float(np.median([r[phase] for r in rows])) for phase in PHASES}
    result["loop_per_iteration"] = 1e3 * float(np.sum([sum(r[p] for p in PHASES) for r in rows])) / len(rows)
    return result


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-iter", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="60 iterations, one repeat")
    parser.add_argument("--out", type=Path, default=Path("results/bench_numerics.json"))
    args = parser.parse_args(argv)
    n_iter, repeats = (60, 1) if args.quick else (args.n_iter, args.repeats)
    samples: dict[str, list[dict]] = {"pinned": [], "native": []}
    with tempfile.TemporaryDirectory(prefix="musel-bench-numerics-") as tmp:
        for index in range(repeats):
            for mode in samples:  # interleaved, so that background load hits both alike
                samples[mode].append(one_run(mode, n_iter, Path(tmp), index))
                print(f"{mode:6s} #{index}: " + "  ".join(f"{k}={v:.2f} ms" for k, v in samples[mode][-1].items()),
                      flush=True)
    keys = (*PHASES, "loop_per_iteration")
    medians = {mode: {f"{k}_ms": float(np.median([s[k] for s in runs])) for k in keys} for mode, runs in samples.items()}
    ratios = {f"{k}_pinned_over_native": medians["pinned"][f"{k}_ms"] / medians["native"][f"{k}_ms"] for k in keys}
    loop = {}
    with tempfile.TemporaryDirectory(prefix="musel-bench-loop-") as tmp:
        for mode in samples:
            out = Path(tmp) / f"{mode}.json"
            quick = ["--quick"] if args.quick else []
            subprocess.run([sys.executable, str(Path(__file__).with_name("bench_loop.py")), "--in-process-only",
                            "--out", str(out), *quick], env=environment(mode), check=True, capture_output=True)
            loop[mode] = {n: row["in_process"] for n, row in json.loads(out.read_text())["sizes"].items()}
    loop["total_pinned_over_native"] = {n: loop["pinned"][n]["total_median_ms"] / loop["native"][n]["total_median_ms"]
                                        for n in loop["pinned"]}
    loop["train_pinned_over_native"] = {n: loop["pinned"][n]["train_median_ms"] / loop["native"][n]["train_median_ms"]
                                        for n in loop["pinned"]}
    report = {"n_iter": n_iter, "repeats": repeats, "cpus": os.cpu_count(), "processor": platform.processor(),
              "pins": PINNED_ENV, "median_per_iteration": medians, "ratios": ratios,
              "bench_loop": loop}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps({**ratios, "bench_loop_total": loop["total_pinned_over_native"],
                      "bench_loop_train": loop["train_pinned_over_native"]}, indent=2))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
