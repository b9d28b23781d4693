#!/usr/bin/env python3
"""What the pinned numerics cost: the same work with the pins, with the pins before issue 20 and with the CPU's own
kernels, side by side.

Modes: `pinned` (musel_ros/numerics.py's PINNED_ENV), `previous` (PREVIOUS_PINS: MKL and numpy only, as pinned
before ATen and glibc's libm were; with --baseline-tree, that checkout's code too, e.g. aca2c48's, whose model
used torch's VML functions) and `native` (the opt-out). Each mode runs `musel-run --in-process` (one
sphere, musel, seed 0, --n-iter iterations, a 3 x 4 x 4 test grid) --repeats times, interleaved, in fresh
processes, and reports the median train / select / push time per iteration (from the logged experiences) and
their sum per iteration. Then, in each mode, scripts/bench/bench_loop.py --in-process-only (one iteration at n = 100,
1000, 2000 training samples) and a lockstep group's round (R = LOCKSTEP_RUNS runs: one batched training round and
one batched selection, at LOCKSTEP_SIZES training samples, scripts/bench/bench_study.py's measurement). Ratios are
pinned / previous and pinned / native. Writes results/bench_numerics.json. docs/REPRODUCIBILITY.md explains the pins.
"""
from __future__ import annotations

import argparse
import functools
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
PREVIOUS_PINS = {k: PINNED_ENV[k] for k in ("MKL_CBWR", "NPY_DISABLE_CPU_FEATURES")}  # up to aca2c48
PREVIOUS_PINS["GLIBC_TUNABLES"] = ""  # libm's own pick (set, so that the venv's site hook does not pin it)
LOCKSTEP_RUNS = 10
LOCKSTEP_SIZES = (1000, 3000)
LOCKSTEP_REPEATS = 5


def native_capability() -> str:
    """The ATen kernels torch picks on this CPU by itself (what the previous pins left it to)."""
    env = {**{k: v for k, v in os.environ.items() if k not in PINNED_ENV}, OPT_OUT: "1"}
    return subprocess.run([sys.executable, "-c", "import torch; print(torch.backends.cpu.get_cpu_capability())"],
                          env=env, check=True, capture_output=True, text=True).stdout.strip().lower()


@functools.cache
def modes() -> dict[str, dict]:
    """Each mode's settings."""
    return {"pinned": PINNED_ENV, "previous": {**PREVIOUS_PINS, "ATEN_CPU_CAPABILITY": native_capability()},
            "native": {OPT_OUT: "1"}}


BASELINE_TREE: Path | None = None  # --baseline-tree: the previous mode runs that checkout's code


def environment(mode: str) -> dict:
    env = {k: v for k, v in os.environ.items() if k not in PINNED_ENV and k != OPT_OUT}
    if mode == "previous" and BASELINE_TREE is not None:
        env["PYTHONPATH"] = str(BASELINE_TREE)
    return {**env, **modes()[mode]}


def lockstep_round(quick: bool) -> dict:
    """In this process (started in one mode): median seconds of a group's training round and selection."""
    import torch

    sys.path.insert(0, str(Path(__file__).parent))
    from bench_study import prefilled, select_all, timed

    torch.set_num_threads(1)
    result = {}
    for n in LOCKSTEP_SIZES[:1] if quick else LOCKSTEP_SIZES:
        group = prefilled(LOCKSTEP_RUNS, n)
        members = {m: None for m in range(LOCKSTEP_RUNS)}
        train = timed(lambda i: group.train(members), LOCKSTEP_REPEATS)
        select = timed(lambda i: select_all(group, i), LOCKSTEP_REPEATS)
        group.close()
        result[str(n)] = {"train_ms": 1e3 * train, "select_ms": 1e3 * select, "round_ms": 1e3 * (train + select)}
    return result


def ratios_over(values: dict, key: str) -> dict:
    """pinned / previous and pinned / native of values[mode][...][key], for every entry of the pinned mode."""
    return {f"pinned_over_{base}": {n: values["pinned"][n][key] / values[base][n][key] for n in values["pinned"]}
            for base in ("previous", "native")}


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


def processor_name() -> str:
    """The CPU's model name (platform.processor() is empty on Linux)."""
    for line in Path("/proc/cpuinfo").read_text().splitlines():
        if line.startswith("model name"):
            return line.split(":", 1)[1].strip()
    return platform.machine()


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n-iter", type=int, default=300)
    parser.add_argument("--repeats", type=int, default=2)
    parser.add_argument("--quick", action="store_true", help="60 iterations, one repeat")
    parser.add_argument("--out", type=Path, default=Path("results/bench_numerics.json"))
    parser.add_argument("--baseline-tree", type=Path, help="a checkout of the commit to compare with (git worktree "
                        "add DIR aca2c48): the previous mode runs its code, not only its pins")
    parser.add_argument("--lockstep-round-only", action="store_true", help=argparse.SUPPRESS)  # one mode's process
    args = parser.parse_args(argv)
    global BASELINE_TREE
    BASELINE_TREE = args.baseline_tree.resolve() if args.baseline_tree else None
    if args.lockstep_round_only:
        print(json.dumps(lockstep_round(args.quick)))
        return 0
    n_iter, repeats = (60, 1) if args.quick else (args.n_iter, args.repeats)
    samples: dict[str, list[dict]] = {mode: [] for mode in modes()}
    with tempfile.TemporaryDirectory(prefix="musel-bench-numerics-") as tmp:
        for index in range(repeats):
            for mode in samples:  # interleaved, so that background load hits both alike
                samples[mode].append(one_run(mode, n_iter, Path(tmp), index))
                print(f"{mode:8s} #{index}: " + "  ".join(f"{k}={v:.2f} ms" for k, v in samples[mode][-1].items()),
                      flush=True)
    keys = (*PHASES, "loop_per_iteration")
    medians = {mode: {f"{k}_ms": float(np.median([s[k] for s in runs])) for k in keys} for mode, runs in samples.items()}
    ratios = {f"{k}_pinned_over_{base}": medians["pinned"][f"{k}_ms"] / medians[base][f"{k}_ms"]
              for base in ("previous", "native") for k in keys}
    loop = {}
    with tempfile.TemporaryDirectory(prefix="musel-bench-loop-") as tmp:
        for mode in samples:
            out = Path(tmp) / f"{mode}.json"
            quick = ["--quick"] if args.quick else []
            subprocess.run([sys.executable, str(Path(__file__).with_name("bench_loop.py")), "--in-process-only",
                            "--out", str(out), *quick], env=environment(mode), check=True, capture_output=True)
            loop[mode] = {n: row["in_process"] for n, row in json.loads(out.read_text())["sizes"].items()}
    loop_ratios = {"total": ratios_over(loop, "total_median_ms"), "train": ratios_over(loop, "train_median_ms")}
    rounds = {}
    for mode in modes():
        done = subprocess.run([sys.executable, __file__, "--lockstep-round-only", *(["--quick"] if args.quick else [])],
                              env=environment(mode), check=True, capture_output=True, text=True)
        rounds[mode] = json.loads(done.stdout.strip().splitlines()[-1])
        print(f"{mode:8s} lockstep round (R = {LOCKSTEP_RUNS}): " + "  ".join(
            f"n={n}: {r['round_ms']:.1f} ms" for n, r in rounds[mode].items()), flush=True)
    round_ratios = ratios_over(rounds, "round_ms")
    report = {"n_iter": n_iter, "repeats": repeats, "baseline_tree": str(BASELINE_TREE or ""), "cpus": os.cpu_count(), "processor": processor_name(),
              "modes": modes(), "median_per_iteration": medians, "ratios": ratios,
              "bench_loop": {**loop, "ratios": loop_ratios},
              "lockstep_round": {"runs": LOCKSTEP_RUNS, **rounds, "ratios": round_ratios}}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2) + "\n")
    print(json.dumps({**ratios, "bench_loop": loop_ratios, "lockstep_round": round_ratios}, indent=2))
    print(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
