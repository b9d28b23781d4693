#!/usr/bin/env python3
"""Soak test: thousands of push and predict calls against the three nodes running as separate processes.

Every call must succeed, and no node's resident memory may grow by more than --max-growth-mib between the end of
the warm-up and the end of the soak (default 30 MiB: allocator noise at this size is ~10 MiB; a leak of one 8 KiB
response per call would show up as 40 MiB over 5000 calls). Writes JSON with the counts and the memory of each node.

Usage: .venv/bin/python scripts/stress/soak.py [--pushes 2000] [--predicts 5000] [--out results/soak.json]
"""
from __future__ import annotations

import argparse
import json
import os
import sys
import time
from pathlib import Path

import numpy as np

from musel_ros import names
from musel_ros.ros.processes import rss_mib, start_graph, stop_graph

WARMUP_CALLS = 50
STARTUP_TIMEOUT = 60.0
PREDICT_ROWS = 500


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--pushes", type=int, default=2000)
    parser.add_argument("--predicts", type=int, default=5000)
    parser.add_argument("--max-growth-mib", type=float, default=30.0)
    parser.add_argument("--out", type=Path, default=Path("results/soak.json"))
    args = parser.parse_args(argv)
    os.environ.setdefault("ROS_DOMAIN_ID", str(150 + os.getpid() % 50))
    os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"
    import rclpy
    from rclpy.executors import SingleThreadedExecutor

    from musel_msgs.srv import AddExperiences, Predict, Push, Train
    from musel_ros.ros.calls import wait_for_future
    from musel_ros.world.config import WorldConfig

    processes = start_graph(os.environ.copy(), names=("sim_node", "learner_node"))
    failures, calls = [], {"push": 0, "predict": 0}
    try:
        rclpy.init()
        node = rclpy.create_node("soak")
        executor = SingleThreadedExecutor()
        executor.add_node(node)
        clients = {name: node.create_client(srv, service) for name, srv, service in [
            ("push", Push, names.PUSH_SERVICE), ("predict", Predict, names.PREDICT_SERVICE),
            ("add", AddExperiences, names.ADD_EXPERIENCES_SERVICE), ("train", Train, names.TRAIN_SERVICE)]}
        for name, client in clients.items():
            if not client.wait_for_service(timeout_sec=STARTUP_TIMEOUT):
                raise RuntimeError(f"{name} service did not come up")

        def call(name, request):
            future = clients[name].call_async(request)
            ok = wait_for_future(executor, future, STARTUP_TIMEOUT) and future.result().success
            if not ok:
                failures.append(f"{name}: {future.result().message if future.done() else 'no answer'}")
            return future.result() if future.done() else None

        space = WorldConfig().task_space()
        pushes = space.sample(args.pushes + WARMUP_CALLS, np.random.default_rng(0))
        candidates = space.sample(PREDICT_ROWS, np.random.default_rng(1)).ravel().tolist()
        call("add", AddExperiences.Request(rows=len(pushes), inputs=pushes.ravel().tolist(),
                                           effects=np.zeros(2 * len(pushes)).tolist()))
        call("train", Train.Request(rounds=1))
        for row in pushes[:WARMUP_CALLS]:
            call("push", Push.Request(alpha=row[0], pos_x=row[1], pos_y=row[2]))
            call("predict", Predict.Request(rows=PREDICT_ROWS, inputs=candidates))
        before = {name: rss_mib(p.pid) for name, p in processes.items()}
        started = time.perf_counter()
        ratio = max(1, args.predicts // max(1, args.pushes))
        for i in range(max(args.pushes, args.predicts)):
            if i < args.pushes:
                row = pushes[WARMUP_CALLS + i]
                call("push", Push.Request(alpha=row[0], pos_x=row[1], pos_y=row[2]))
                calls["push"] += 1
            for _ in range(ratio if calls["predict"] < args.predicts else 0):
                call("predict", Predict.Request(rows=PREDICT_ROWS, inputs=candidates))
                calls["predict"] += 1
        seconds = time.perf_counter() - started
        after = {name: rss_mib(p.pid) for name, p in processes.items()}
        node.destroy_node()
        rclpy.try_shutdown()
    finally:
        stop_graph(processes)
    growth = {name: after[name] - before[name] for name in before}
    report = {"calls": calls, "failed_calls": len(failures), "failures": failures[:10], "seconds": seconds,
              "rss_before_mib": before, "rss_after_mib": after, "rss_growth_mib": growth,
              "max_growth_mib": args.max_growth_mib}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"{calls['push']} pushes, {calls['predict']} predicts in {seconds:.0f} s, {len(failures)} failed; "
          f"RSS growth: " + ", ".join(f"{n} {g:+.1f} MiB" for n, g in growth.items()) + f"; wrote {args.out}")
    ok = not failures and max(growth.values()) <= args.max_growth_mib
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
