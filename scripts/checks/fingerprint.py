#!/usr/bin/env python3
"""Fingerprint of a short default run: hashes of its test grid, its experiences and its RMSE checkpoints.

Runs `musel-run --in-process` (one sphere, musel, seed 0, 40 iterations, a 3 x 4 x 4 test grid) in a fresh process,
so that the environment it is given (and the numerics settings the entry point applies) take effect, and prints
the fingerprint as JSON. tests/test_fingerprint.py compares it with tests/fingerprint.json: the same commit must
give the same bits on any x86-64 Linux machine (docs/REPRODUCIBILITY.md). With --pushes (and --write) it also hashes
the effects of ORDERED_PUSHES random one-sphere pushes made in order in one world, which tests/test_push_memory.py
compares with the same pushes made in another order.

  scripts/checks/fingerprint.py [--pushes] [--write] [--wrapper CMD]    --write: store the result (and the pushes' hash)
                                                                  as tests/fingerprint.json
"""
from __future__ import annotations

import argparse
import hashlib
import json
import os
import platform
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[2]
EXPECTED = REPO / "tests" / "fingerprint.json"
RUN_ARGS = ("--task", "one_sphere", "--strategy", "musel", "--seed", "0", "--n-iter", "40", "--eval-every", "10",
            "--grid", "3", "4", "4", "--grid-workers", "1")
# Random one_sphere pushes for the push world's memory test (2 of the 2000 depended on the order before SIM_VERSION 2:
# docs/SIMULATION.md, "Determinism").
ORDERED_PUSHES, ORDERED_PUSHES_SEED = 2000, 1
# The values of every experience that the seed determines (no timings), in a fixed order.
EXPERIENCE_FIELDS = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy", "sigma", "min_distance",
                     "learning_progress", "utility")


def platform_tag() -> str:
    """What the bits hold for: the architecture, the C library (libm's code differs between glibc versions) and
    the ATen kernels pinned for this CPU (musel_ros.numerics: avx2 on x86-64-v3 CPUs, default before them)."""
    from musel_ros.numerics import PINNED_ENV

    libc, version = platform.libc_ver()
    return f"{platform.machine()}-{libc}{version}-aten_{PINNED_ENV['ATEN_CPU_CAPABILITY']}"


def digest(values) -> str:
    """sha256 of an array's float64 bytes (NaN included bit for bit), first 16 hex digits."""
    return hashlib.sha256(np.ascontiguousarray(values, dtype="<f8").tobytes()).hexdigest()[:16]


def fingerprint(env: dict | None = None, wrapper: tuple[str, ...] = ()) -> dict[str, str]:
    """Run the default short run in a subprocess with `env` (under the command `wrapper`, e.g. an emulator of
    another CPU) and hash what it recorded."""
    from musel_ros.run.folder import RunFolder

    with tempfile.TemporaryDirectory(prefix="musel-fingerprint-") as tmp:
        command = [*wrapper, sys.executable, "-m", "musel_ros.orchestrator", "--in-process", *RUN_ARGS,
                   "--no-progress", "--runs-dir", tmp, "--run-id", "fingerprint"]
        # A cache of its own: the test grid is simulated in this run's environment too.
        env = {**(os.environ if env is None else env), "MUSEL_CACHE_DIR": str(Path(tmp) / "cache")}
        if wrapper:  # ros-wheels-bootstrapper's re-exec of the interpreter would leave the emulator
            env["_ROS_WHEELS_BOOTSTRAP_COMPLETE"] = "1"
        done = subprocess.run(command, env=env, capture_output=True, text=True)
        if done.returncode:
            raise RuntimeError(f"musel-run failed ({done.returncode}): {done.stderr.strip()[-2000:]}")
        folder = RunFolder(Path(tmp) / "fingerprint")
        table = np.array([[row[f] for f in EXPERIENCE_FIELDS] for row in folder.experiences()], dtype=float)
        evaluations = [[e.iteration, e.rmse, *e.rmse_per_output] for e in folder.evaluations()]
        with np.load(folder.config()["test_grid"]) as grid:
            grid_effects = grid["effects"]
    return {"test_grid_effects": digest(grid_effects), "experiences": digest(table),
            "rmse_checkpoints": digest(evaluations),
            "n_experiences": str(len(table))}


def ordered_inputs() -> np.ndarray:
    from musel_ros.world.config import WorldConfig

    return WorldConfig().task_space().sample(ORDERED_PUSHES, np.random.default_rng(ORDERED_PUSHES_SEED))


def pushed(inputs: np.ndarray) -> np.ndarray:
    """The effects of pushing inputs in order, in a new one-sphere world."""
    from musel_ros.world.config import WorldConfig
    from musel_ros.world.push import PushWorld

    with PushWorld(WorldConfig()) as world:
        return world.execute(inputs).effects


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--write", action="store_true", help=f"store the fingerprint in {EXPECTED}")
    parser.add_argument("--pushes", action="store_true",
                        help=f"also hash {ORDERED_PUSHES} pushes made in order in one world (about a minute)")
    parser.add_argument("--wrapper", default="", help="a command to run the run under, e.g. 'qemu-x86_64 -cpu "
                        "Haswell' (an emulated CPU of another vendor; docs/REPRODUCIBILITY.md)")
    args = parser.parse_args(argv)
    result = {"platform": platform_tag(), **fingerprint(wrapper=tuple(args.wrapper.split()))}
    if args.pushes or args.write:
        result["ordered_pushes"] = digest(pushed(ordered_inputs()))
    print(json.dumps(result, indent=2))
    if args.write:
        EXPECTED.write_text(json.dumps(result, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
