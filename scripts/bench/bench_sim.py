#!/usr/bin/env python3
"""Benchmark the push world and sim_node; prints a table and writes JSON.

Measures: ms per push (each task and arm mode), how far fast-mode effects are from full-mode ones, the effect
map's sensitivity to a 0.1 mm / 0.1 mrad input change (the noise floor any model faces), what one constraint solve
per step costs against pybullet's island-by-island solves (the push before SIM_VERSION 2, which depended on earlier
pushes), test-grid throughput with 1 and 2 workers, and the ROS service overhead (sim_node in its own process vs. a
direct call).

Usage: .venv/bin/python scripts/bench/bench_sim.py [--quick] [--paper-grid] [--out results/bench_sim.json]
"""
from __future__ import annotations

import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pybullet

from musel_ros import names

from musel_ros.world import test_grid as grid
from musel_ros.world.config import ARM_MODES, TASKS, WorldConfig
from musel_ros.world.push import PushWorld

SEED = 0
PERTURBATION = 1e-4  # added to every input: rad or m
ISLANDS_ONE_BY_ONE = 0  # pybullet's default minimumSolverIslandSize: each island solved alone (before SIM_VERSION 2)


def stats_ms(seconds) -> dict:
    ms = np.asarray(seconds) * 1e3
    return {"median_ms": float(np.median(ms)), "p90_ms": float(np.percentile(ms, 90)), "n": len(ms)}


def stats_mm(metres) -> dict:
    mm = np.asarray(metres) * 1e3
    return {"median_mm": float(np.median(mm)), "p90_mm": float(np.percentile(mm, 90)), "max_mm": float(mm.max())}


def timed_pushes(world: PushWorld, inputs: np.ndarray):
    times, effects = [], []
    for row in inputs:
        start = time.perf_counter()
        effects.append(world.execute(row[None]).effects[0])
        times.append(time.perf_counter() - start)
    return np.array(times), np.array(effects)


def bench_push_latency(n: int) -> dict:
    results = {}
    for task in TASKS:
        inputs = WorldConfig(task=task).task_space().sample(n, np.random.default_rng(SEED))
        by_mode = {}
        for mode in ARM_MODES:
            with PushWorld(WorldConfig(task=task, arm_mode=mode)) as world:
                world.execute(inputs[:1])  # warm-up
                times, effects = timed_pushes(world, inputs)
                by_mode[mode] = effects
                results[f"{task}/{mode}"] = stats_ms(times)
                if mode == "full":
                    shifted = world.execute(inputs + PERTURBATION).effects
                    results[f"{task}/sensitivity_0.1mm"] = stats_mm(np.linalg.norm(shifted - effects, axis=1))
        results[f"{task}/fast_vs_full"] = stats_mm(np.linalg.norm(by_mode["fast"] - by_mode["full"], axis=1))
    return results


def solve_islands_one_by_one(world: PushWorld) -> PushWorld:
    """Turn world back into the push before SIM_VERSION 2 (bitwise: same effects as that code)."""
    for scene in (world.scene, world.settle_scene):
        if scene is not None:
            pybullet.setPhysicsEngineParameter(minimumSolverIslandSize=ISLANDS_ONE_BY_ONE,
                                               physicsClientId=scene.client)
    return world


def bench_one_solve_per_step(n: int) -> dict:
    """ms per push with one solve per step (now) and with islands solved one by one (before), the same inputs pushed
    alternately in the two worlds, which comes first alternating too, so that load on the machine hits both alike."""
    results = {}
    for task in TASKS:
        inputs = WorldConfig(task=task).task_space().sample(n, np.random.default_rng(SEED))
        for mode in ARM_MODES:
            config = WorldConfig(task=task, arm_mode=mode)
            with PushWorld(config) as now, solve_islands_one_by_one(PushWorld(config)) as before:
                now.execute(inputs[:1])  # warm-up
                before.execute(inputs[:1])
                times = {"now": [], "before": []}
                for i, row in enumerate(inputs):
                    pair = [("now", now), ("before", before)]
                    for name, world in pair if i % 2 else pair[::-1]:
                        start = time.perf_counter()
                        world.execute(row[None])
                        times[name].append(time.perf_counter() - start)
            now_ms, before_ms = stats_ms(times["now"]), stats_ms(times["before"])
            results[f"{task}/{mode}"] = {
                "before_median_ms": before_ms["median_ms"], "now_median_ms": now_ms["median_ms"],
                "ratio_median": now_ms["median_ms"] / before_ms["median_ms"],
                "ratio_total": sum(times["now"]) / sum(times["before"]), "n": n}
    return results


def bench_grid_throughput(shape) -> dict:
    config = WorldConfig()
    inputs = config.task_space().grid(shape)
    out = {"grid_shape": list(shape), "points": len(inputs)}
    reference = None
    for workers in (1, 2):
        start = time.perf_counter()
        effects, _ = grid.simulate(config, inputs, workers=workers, progress=False)
        seconds = time.perf_counter() - start
        out[f"pushes_per_s_{workers}_workers"] = len(inputs) / seconds
        reference = effects if reference is None else reference
        out["workers_agree_bitwise"] = bool(np.array_equal(reference, effects))
    out["speedup_2_vs_1"] = out["pushes_per_s_2_workers"] / out["pushes_per_s_1_workers"]
    return out


def bench_paper_grid() -> dict:
    config = WorldConfig()
    with tempfile.TemporaryDirectory() as cache:
        start = time.perf_counter()
        test_grid = grid.load_or_create(config, workers=2, cache_dir=Path(cache))
        seconds = time.perf_counter() - start
    return {"shape": list(grid.PAPER_GRID_SHAPES["one_sphere"]), "points": len(test_grid.inputs),
            "seconds_2_workers": seconds, "unsettled": int((~test_grid.settled).sum())}


def bench_service_overhead(n: int) -> dict:
    """Same push through sim_node (own process, DDS on loopback) and directly; the difference is the overhead."""
    import rclpy
    from musel_ros.ros.calls import wait_for_future

    from musel_msgs.srv import Push

    env = dict(os.environ, ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
               ROS_DOMAIN_ID=os.environ.get("ROS_DOMAIN_ID", str(150 + os.getpid() % 50)))
    os.environ.update(env)
    node_process = subprocess.Popen([str(Path(sys.executable).parent / "sim_node")], env=env,
                                    stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    row = WorldConfig().task_space().sample(1, np.random.default_rng(SEED))[0]
    try:
        context = rclpy.context.Context()
        rclpy.init(context=context)
        node = rclpy.create_node("bench_client", context=context)
        client = node.create_client(Push, names.PUSH_SERVICE)
        if not client.wait_for_service(timeout_sec=30):
            raise RuntimeError("sim_node did not come up")
        executor = rclpy.executors.SingleThreadedExecutor(context=context)
        executor.add_node(node)
        request = Push.Request(alpha=row[0], pos_x=row[1], pos_y=row[2])
        service_times = []
        for _ in range(n + 1):
            start = time.perf_counter()
            future = client.call_async(request)
            wait_for_future(executor, future)
            service_times.append(time.perf_counter() - start)
        node.destroy_node()
        rclpy.shutdown(context=context)
    finally:
        node_process.terminate()
        node_process.wait()
    with PushWorld(WorldConfig()) as world:
        world.push(*row)
        direct_times, _ = timed_pushes(world, np.repeat(row[None], n, axis=0))
    service = stats_ms(service_times[1:])
    direct = stats_ms(direct_times)
    return {"service": service, "direct": direct, "overhead_median_ms": service["median_ms"] - direct["median_ms"]}


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="few pushes: a smoke run")
    parser.add_argument("--paper-grid", action="store_true", help="also time the one-sphere paper grid (minutes)")
    parser.add_argument("--out", type=Path, default=Path("results/bench_sim.json"))
    args = parser.parse_args(argv)
    n = 10 if args.quick else 100
    report = {
        "machine": {"cpus": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()},
        "push": bench_push_latency(n),
        "one_solve_per_step": bench_one_solve_per_step(n),
        "grid": bench_grid_throughput((3, 5, 5) if args.quick else (8, 12, 12)),
        "ros": bench_service_overhead(n),
    }
    if args.paper_grid:
        report["paper_grid"] = bench_paper_grid()
    print(f"{'measure':40s} value")
    for section in ("push", "one_solve_per_step", "grid", "ros", "paper_grid"):
        for key, value in report.get(section, {}).items():
            text = ", ".join(f"{k}={v:.2f}" if isinstance(v, float) else f"{k}={v}" for k, v in value.items()) \
                if isinstance(value, dict) else (f"{value:.2f}" if isinstance(value, float) else str(value))
            print(f"{section + '/' + key:40s} {text}")
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(report, indent=2))
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
