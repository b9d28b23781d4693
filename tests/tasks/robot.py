#!/usr/bin/env python3
"""A robot as the tests know one: every execution takes its time and there is no test grid (a grid would cost
days on a real one), so a run measures itself by a held-out set or the prequential error (musel_ros.run.measures).

ROBOT takes SECONDS_PER_EXECUTION per execution and says so; QUICK is the same task without the wait, for runs
in-process. The effect is smooth in the inputs plus a sensor's noise that depends on the input alone (a pushed
object's repeatable slip), so that learning flattens at the noise and a stopping rule has a plateau to find.

    python tests/tasks/robot.py [ROBOT|QUICK]   # serves it as the graph's task node
"""
from __future__ import annotations

import hashlib
import sys
import time

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace

SECONDS_PER_EXECUTION = 1.0
NOISE_M = 0.004  # [m] amplitude of the input-dependent noise


class Robot:
    """Two inputs in [0, 1], two effects in metres; no test_grid."""

    task_space = TaskSpace((InputDimension("u", "m", LINEAR, 0.0, 1.0), InputDimension("v", "m", LINEAR, 0.0, 1.0)),
                           (EffectDimension("dx", "m", scale=0.05), EffectDimension("dy", "m", scale=0.05)))

    def __init__(self, seconds: float):
        self.name, self.seconds = "robot", seconds
        self.execution_time_s = 1.5 * seconds

    def config_hash(self) -> str:
        return hashlib.sha256(f"robot {NOISE_M} v1".encode()).hexdigest()[:16]

    def execute(self, raw) -> ExecutionRecord:
        raw = self.task_space.validate(raw)
        time.sleep(self.seconds * len(raw))
        u, v = raw[:, 0], raw[:, 1]
        noise = NOISE_M * np.stack([np.sin(997.0 * u + 613.0 * v), np.cos(787.0 * u - 911.0 * v)], axis=1)
        smooth = np.stack([0.05 * np.sin(2.0 * u) + 0.02 * v, 0.04 * u * v - 0.03 * v], axis=1)
        return ExecutionRecord(smooth + noise, np.ones(len(raw), dtype=bool))

    def close(self) -> None:
        """Nothing to release."""


ROBOT = Robot(SECONDS_PER_EXECUTION)
QUICK = Robot(0.0)


if __name__ == "__main__":
    from musel_ros.ros.task_server import run_task_node

    task = {"ROBOT": ROBOT, "QUICK": QUICK}[sys.argv[1] if len(sys.argv) > 1 else "ROBOT"]
    raise SystemExit(run_task_node(task, args=sys.argv[2:]))
