#!/usr/bin/env python3
"""Why the members of a lockstep group take turns (musel_ros.run.lockstep.Turns): the CPU that T threads spend on
the same small torch operations, all at once (they share the GIL op by op) and taking turns (one lock, held for a
chunk of operations), side by side in one run. The operations are of a member's size: a 64 x 32 by 32 x 64 product,
its exp and a column sum, with one torch thread (the study's environment, RUN_ENV).

Usage: .venv/bin/python scripts/bench/bench_turns.py [--threads 1 4 7 10] [--ops 20000] [--chunk 100]
       [--out results/bench_turns.json]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import threading
import time
from pathlib import Path

import torch

REPO = Path(__file__).resolve().parents[2]


def small_ops(count: int, a: torch.Tensor, b: torch.Tensor) -> None:
    for _ in range(count):
        (a @ b).exp().sum(0)


def cpu_per_op_us(threads: int, ops: int, chunk: int | None) -> dict:
    """CPU and wall of `threads` threads doing `ops` operations each; chunk: take turns for every `chunk` ops."""
    a, b = torch.randn(64, 32), torch.randn(32, 64)
    lock = threading.Lock()

    def work():
        if chunk is None:
            small_ops(ops, a, b)
            return
        for _ in range(ops // chunk):
            with lock:
                small_ops(chunk, a, b)

    workers = [threading.Thread(target=work) for _ in range(threads)]
    wall, cpu = time.perf_counter(), time.process_time()
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join()
    cpu, wall = time.process_time() - cpu, time.perf_counter() - wall
    return {"cpu_us_per_op": cpu / (threads * ops) * 1e6, "wall_s": wall}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--threads", type=int, nargs="+", default=[1, 4, 7, 10])
    parser.add_argument("--ops", type=int, default=20000, help="operations per thread")
    parser.add_argument("--chunk", type=int, default=100, help="operations per turn")
    parser.add_argument("--out", type=Path, default=REPO / "results" / "bench_turns.json")
    args = parser.parse_args()
    torch.set_num_threads(1)
    small_ops(1000, torch.randn(64, 32), torch.randn(32, 64))  # warm-up
    rows = {}
    for threads in args.threads:
        shared = cpu_per_op_us(threads, args.ops, None)
        turns = cpu_per_op_us(threads, args.ops, args.chunk)
        rows[str(threads)] = {"all_at_once": shared, "taking_turns": turns,
                              "cpu_ratio": shared["cpu_us_per_op"] / turns["cpu_us_per_op"]}
        print(f"{threads} threads: {shared['cpu_us_per_op']:.1f} us of CPU per op all at once, "
              f"{turns['cpu_us_per_op']:.1f} taking turns (x{rows[str(threads)]['cpu_ratio']:.2f}); wall "
              f"{shared['wall_s']:.2f} s and {turns['wall_s']:.2f} s", flush=True)
    args.out.write_text(json.dumps({
        "what": "CPU per small torch op of T threads, all at once and taking turns (scripts/bench/bench_turns.py)",
        "command": " ".join(["scripts/bench/bench_turns.py", "--threads", *map(str, args.threads), "--ops",
                             str(args.ops), "--chunk", str(args.chunk)]),
        "machine": {"cpus": os.cpu_count(), "platform": platform.platform(), "python": platform.python_version(),
                    "torch": torch.__version__},
        "threads": rows}, indent=1) + "\n")
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
