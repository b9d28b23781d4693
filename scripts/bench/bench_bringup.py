#!/usr/bin/env python3
"""Benchmark the graph's bring-up: scripts/start_nodes.sh from its start to "graph ready", managed (the lifecycle
manager brings sim, learner, selector and, with --experiment, the experiment node up in order; ready = the graph
state says active) and --unmanaged (each node brings itself up; ready = its services are visible), alternating,
side by side in one run (ratios: this box is noisy). Each start gets a free ROS domain of its own.

Usage: .venv/bin/python scripts/bench/bench_bringup.py [--repeats 5] [--experiment] [--out results/bench_bringup.json]
"""
from __future__ import annotations

import argparse
import json
import statistics
import subprocess
import time
from pathlib import Path

from musel_ros.ros.domains import free_domain

ROOT = Path(__file__).resolve().parents[2]
MODES = {"managed": [], "unmanaged": ["--unmanaged"]}


def bring_up(extra: list[str], experiment: bool) -> float:
    """Seconds from start_nodes.sh's start to its "graph ready" line (it then runs `true` and stops the graph)."""
    command = ["bash", str(ROOT / "scripts" / "start_nodes.sh"), "--domain-id", str(free_domain(range(10, 100))), *extra,
               *(["--experiment"] if experiment else []), "--", "true"]
    started = time.monotonic()
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    ready = None
    for line in process.stderr:
        if "graph ready" in line and ready is None:
            ready = time.monotonic() - started
    if process.wait() != 0 or ready is None:
        raise SystemExit(f"bench_bringup: start_nodes.sh {' '.join(extra)} failed (exit {process.returncode})")
    return ready


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--experiment", action="store_true", help="also the experiment node")
    parser.add_argument("--out", type=Path, default=Path("results/bench_bringup.json"))
    args = parser.parse_args(argv)
    seconds = {mode: [] for mode in MODES}
    for i in range(args.repeats):
        for mode, extra in (MODES.items() if i % 2 == 0 else reversed(MODES.items())):
            seconds[mode].append(round(bring_up(extra, args.experiment), 3))
            print(f"{i + 1}/{args.repeats} {mode}: ready after {seconds[mode][-1]:.2f} s", flush=True)
    medians = {mode: statistics.median(values) for mode, values in seconds.items()}
    result = {"what": "seconds from scripts/start_nodes.sh's start to its 'graph ready' line",
              "nodes": "sim, learner, selector" + (", experiment" if args.experiment else ""),
              "repeats": args.repeats, "seconds": seconds, "median_s": medians,
              "managed_over_unmanaged": round(medians["managed"] / medians["unmanaged"], 3)}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(json.dumps(result, indent=1) + "\n")
    print(f"median: managed {medians['managed']:.2f} s, unmanaged {medians['unmanaged']:.2f} s "
          f"(x{result['managed_over_unmanaged']}); {args.out}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
