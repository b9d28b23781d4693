#!/usr/bin/env python3
"""Benchmark one iteration of Algorithm 1: train / select / push / add / log, graph vs. in-process.

The graph path needs the nodes running: run it under the start-nodes script (make bench does):
    bash scripts/start_nodes.sh --domain-id auto -- .venv/bin/python scripts/bench/bench_loop.py
With --in-process-only it needs no graph. For each training-set size n (pre-filled with synthetic effects: the
cost does not depend on their values) it times iterations with real pushes (full arm) and writes JSON.
"""
from __future__ import annotations

import argparse
import json
import os
import tempfile
import time
from pathlib import Path

import numpy as np

from musel_ros.log.writer import McapWriter
from musel_ros.names import NAMESPACE
from musel_ros.records import ExperienceRecord
from musel_ros.ros.convert import RecordCodec, to_message
from musel_ros.run.backend import stream_seed
from musel_ros.run.config import RunConfig
from musel_ros.run.in_process import InProcessBackend
from musel_ros.run.task_kinds import open_task

SIZES = (100, 1000, 2000)
PHASES = ("train", "select", "push", "add", "log")
STRATEGY, M_CAND, K, SEED = "musel", 500, 1, 0


def prefill(backend, n: int):
    backend.reset(SEED)
    raw = backend.task_space.sample(n, np.random.default_rng(n))
    effects = np.column_stack([0.1 * np.cos(raw[:, 0]) * raw[:, 1], 0.05 * np.sin(3 * raw[:, 2])])
    backend.add(raw, effects)
    backend.train()


def time_iterations(backend, log: McapWriter, iterations: int) -> dict:
    space, samples = backend.task_space, {phase: [] for phase in PHASES + ("total",)}
    for i in range(iterations + 1):
        t = [time.perf_counter()]
        backend.train()
        t.append(time.perf_counter())
        chosen = backend.select(STRATEGY, M_CAND, K, stream_seed(SEED, 1, i))
        t.append(time.perf_counter())
        outcomes = backend.execute(chosen.inputs)
        effects, settled = outcomes.effects, outcomes.settled
        t.append(time.perf_counter())
        backend.add(chosen.inputs, effects)
        t.append(time.perf_counter())
        record = ExperienceRecord(i, STRATEGY, chosen.inputs[0], space.encode(chosen.inputs[0])[0], effects[0],
                                  float(chosen.sigma[0]), float(chosen.min_distance[0]),
                                  float(chosen.learning_progress[0]), float(chosen.utility[0]), bool(settled[0]),
                                  t[1] - t[0], t[2] - t[1], t[3] - t[2])
        log.write(*to_message(record))
        t.append(time.perf_counter())
        if i == 0:
            continue  # warm-up
        for phase, start, stop in zip(PHASES, t[:-1], t[1:]):
            samples[phase].append(stop - start)
        samples["total"].append(t[-1] - t[0])
    return {f"{phase}_median_ms": 1e3 * float(np.median(v)) for phase, v in samples.items()}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--iterations", type=int, default=30)
    parser.add_argument("--quick", action="store_true", help="n = 100 only, 5 iterations")
    parser.add_argument("--in-process-only", action="store_true")
    parser.add_argument("--out", type=Path, default=Path("results/bench_loop.json"))
    args = parser.parse_args(argv)
    sizes, iterations = ((100,), 5) if args.quick else (SIZES, args.iterations)
    backends = {"in_process": InProcessBackend(open_task(RunConfig().task_ref()))}
    if not args.in_process_only:
        import rclpy
        from rclpy.executors import SingleThreadedExecutor

        from musel_ros.ros.graph_backend import GraphBackend

        rclpy.init()
        node = rclpy.create_node("bench_loop", namespace=NAMESPACE)
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        backends["graph"] = GraphBackend(node, executor)
        backends["graph"].acquire("bench-loop", "scripts/bench/bench_loop.py")
    report = {"iterations": iterations, "cpus": os.cpu_count(), "strategy": STRATEGY, "m_cand": M_CAND,
              "arm_mode": RunConfig().arm_mode, "sizes": {}}
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            row = {}
            for name, backend in backends.items():
                prefill(backend, n)
                with McapWriter(Path(tmp) / f"{name}-{n}.mcap", {"bench": name}, serialize=RecordCodec.serialize) as log:
                    row[name] = time_iterations(backend, log, iterations)
                print(f"n={n:5d} {name:10s} " + "  ".join(f"{k.replace('_median_ms', '')}={v:6.2f}"
                                                         for k, v in row[name].items()))
            if "graph" in row:
                row["graph_over_in_process"] = row["graph"]["total_median_ms"] / row["in_process"]["total_median_ms"]
                row["ros_overhead_median_ms"] = row["graph"]["total_median_ms"] - row["in_process"]["total_median_ms"]
                print(f"n={n:5d} graph / in-process = {row['graph_over_in_process']:.2f}, ROS overhead "
                      f"{row['ros_overhead_median_ms']:.1f} ms")
            report["sizes"][str(n)] = row
    backends["in_process"].close()
    if "graph" in backends:
        rclpy.try_shutdown()
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
