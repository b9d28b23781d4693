#!/usr/bin/env python3
"""Benchmark the learner and selector services through ROS: sim_node, learner_node and selector_node run as
separate processes, as in a real graph, and a client in this process calls them.

For training sets of n = 100 ... 3000 (synthetic effects; the cost does not depend on their values) it times a
Train round and a Predict of 500 candidates through the learner's services, and a Select end to end, split into the
phases the selector reports (learner errors, LP update, sampling, sigma through ROS, LP lookup, MD and ranking).
Prints a table and writes JSON. The in-process (no ROS) model timings are in scripts/bench/bench_learner.py.

Usage: .venv/bin/python scripts/bench/bench_services.py [--quick] [--out results/bench_services.json]
"""
from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import numpy as np

from musel_ros import names

from musel_ros.ros.processes import start_graph, stop_graph

SIZES = (100, 500, 1000, 2000, 3000)
M_CAND = 500
STARTUP_TIMEOUT = 60.0


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="two sizes, few repeats")
    parser.add_argument("--repeats", type=int, default=30)
    parser.add_argument("--out", type=Path, default=Path("results/bench_services.json"))
    args = parser.parse_args(argv)
    sizes, repeats = ((100, 1000), 5) if args.quick else (SIZES, args.repeats)

    os.environ.setdefault("ROS_DOMAIN_ID", str(150 + os.getpid() % 50))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    import rclpy
    from musel_ros.ros.calls import wait_for_future
    from rclpy.executors import SingleThreadedExecutor

    from musel_msgs.srv import AddExperiences, Predict, Reset, Select, Train
    from musel_ros.world.config import WorldConfig

    processes = start_graph(os.environ.copy())
    report = {"m_cand": M_CAND, "repeats": repeats, "cpus": os.cpu_count(), "sizes": {}}
    try:
        context = rclpy.context.Context()
        rclpy.init(context=context)
        node = rclpy.create_node("bench_services", context=context)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)

        clients = {}

        def call(srv, name, request):
            if name not in clients:
                clients[name] = node.create_client(srv, name)
                if not clients[name].wait_for_service(timeout_sec=STARTUP_TIMEOUT):
                    raise RuntimeError(f"{name} did not come up")
            future = clients[name].call_async(request)
            wait_for_future(executor, future)
            response = future.result()
            if not response.success:
                raise RuntimeError(f"{name}: {response.message}")
            return response

        def timed(srv, name, request, times: list):
            start = time.perf_counter()
            call(srv, name, request)
            times.append(time.perf_counter() - start)

        select_client = node.create_client(Select, names.SELECT_SERVICE)
        if not select_client.wait_for_service(timeout_sec=STARTUP_TIMEOUT):
            raise RuntimeError(f"{names.SELECT_SERVICE} did not come up")
        space = WorldConfig().task_space()
        for n in sizes:
            call(Reset, names.RESET_SERVICE, Reset.Request(seed=0))
            raw = space.sample(n, np.random.default_rng(n))
            effects = np.column_stack([0.1 * np.cos(raw[:, 0]) * raw[:, 1], 0.05 * np.sin(3 * raw[:, 2])])
            call(AddExperiences, names.ADD_EXPERIENCES_SERVICE, AddExperiences.Request(
                rows=n, inputs=raw.ravel().tolist(), effects=effects.ravel().tolist()))
            call(Train, names.TRAIN_SERVICE, Train.Request(rounds=1))
            totals, phases, train_times, predict_times = [], [], [], []
            probe = space.sample(M_CAND, np.random.default_rng(0))
            predict_request = Predict.Request(rows=M_CAND, inputs=probe.ravel().tolist())
            for i in range(repeats + 1):
                if i % 2 == 1:  # every other select follows a training round, so LP updates are timed too
                    timed(Train, names.TRAIN_SERVICE, Train.Request(rounds=1), train_times)
                timed(Predict, names.PREDICT_SERVICE, predict_request, predict_times)
                start = time.perf_counter()
                future = select_client.call_async(Select.Request(strategy="musel", m_cand=M_CAND, k=1, seed=i,
                                                                 run_id="bench"))
                wait_for_future(executor, future)
                elapsed = time.perf_counter() - start
                response = future.result()
                if not response.success:
                    raise RuntimeError(response.message)
                if i:  # the first call warms up caches and connections
                    totals.append(elapsed)
                    phases.append(dict(zip(response.timing_names, response.timing_seconds)))
            row = {"train_round_ros_median_ms": 1e3 * float(np.median(train_times)),
                   "predict500_ros_median_ms": 1e3 * float(np.median(predict_times[1:])),
                   "end_to_end_median_ms": 1e3 * float(np.median(totals)),
                   "end_to_end_p90_ms": 1e3 * float(np.percentile(totals, 90))}
            for phase in phases[0]:
                row[f"{phase}_median_ms"] = 1e3 * float(np.median([p[phase] for p in phases]))
            row["select_ros_overhead_median_ms"] = row["end_to_end_median_ms"] - sum(
                row[f"{p}_median_ms"] for p in phases[0])
            report["sizes"][str(n)] = row
            print(f"n={n:5d} " + "  ".join(f"{k.replace('_median_ms', '')}={v:.2f}" for k, v in row.items()))
        node.destroy_node()
        rclpy.shutdown(context=context)
    finally:
        stop_graph(processes)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
