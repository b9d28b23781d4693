#!/usr/bin/env python3
"""Simulate (or find cached) the test grid of a task and print where it is.

Usage: .venv/bin/python scripts/tools/make_grid.py --task one_sphere [--shape 25 20 20] [--workers 2] [--arm-mode full]
The cache directory is $MUSEL_CACHE_DIR (default ~/.cache/musel); files are keyed by the world's config hash.
"""
from __future__ import annotations

import argparse
import sys

import numpy as np

from musel_ros.world import test_grid as grid
from musel_ros.world.config import ARM_MODES, TASKS, WorldConfig


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--task", choices=TASKS, default="one_sphere")
    parser.add_argument("--arm-mode", choices=ARM_MODES, default="full")
    parser.add_argument("--shape", type=int, nargs=3, metavar=("ALPHA", "X", "Y"),
                        help="points per axis (default: the paper's grid of the task)")
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    if args.shape and min(args.shape) < 1 or args.workers < 1:
        parser.error("--shape values and --workers must be positive")
    test_grid = grid.load_or_create(WorldConfig(task=args.task, arm_mode=args.arm_mode), args.shape,
                                    workers=args.workers)
    capped = int(np.sum(~test_grid.settled))
    print(f"{len(test_grid.inputs)} pushes, {capped} hit the settle cap: {test_grid.path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
