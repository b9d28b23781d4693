#!/usr/bin/env python3
"""Plug in your robot: a task of your own served to the MUSEL graph, here a planar two-link arm.

The "robot" moves its shoulder and elbow to (q1, q2) and reports where its hand went: (x, y) [m] and the hand's
orientation phi [rad]. Its forward kinematics stands in for the hardware; a real driver would command the joints
in `execute` and read the hand's pose from its sensors (docs/PLUG_IN.md). Two angles in, three effects out: another
shape than the push tasks' (alpha, pos_x, pos_y) -> (dx, dy), and learner_node, selector_node and musel-run take
it unchanged.

    python examples/planar_arm.py                  # serves /musel/sim/describe_task and /musel/sim/execute
    scripts/start_nodes.sh --only learner,selector -- .venv/bin/musel-run --task examples/planar_arm.py:TASK
    .venv/bin/musel-run --in-process --task examples/planar_arm.py:TASK
"""
from __future__ import annotations

import hashlib
import math

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.task import ANGLE, EffectDimension, InputDimension, TaskSpace

UPPER_ARM, FOREARM = 0.30, 0.25  # link lengths [m]


class PlanarArm:
    """The task (musel_ros.task.Task): its space, a configuration hash, and execute."""

    name = "planar_arm"
    task_space = TaskSpace(
        inputs=(InputDimension("q1", "rad", ANGLE, -math.pi / 2, math.pi / 2),    # shoulder
                InputDimension("q2", "rad", ANGLE, 0.2, 2.6)),                     # elbow, never straight
        effects=(EffectDimension("x", "m"), EffectDimension("y", "m"), EffectDimension("phi", "rad")))
    test_grid = (25, 25)  # points per input of the test grid

    def config_hash(self) -> str:
        """Equal hash, equal effects: it keys the cached test grid."""
        return hashlib.sha256(f"{UPPER_ARM} {FOREARM} v1".encode()).hexdigest()[:16]

    def execute(self, raw) -> ExecutionRecord:
        q1, q2 = self.task_space.validate(raw).T  # InvalidInputError names a bad row: the node refuses it
        x = UPPER_ARM * np.cos(q1) + FOREARM * np.cos(q1 + q2)
        y = UPPER_ARM * np.sin(q1) + FOREARM * np.sin(q1 + q2)
        return ExecutionRecord(np.column_stack([x, y, q1 + q2]), np.ones(len(q1), dtype=bool))

    def close(self) -> None:
        """Nothing to release (a driver would disconnect here)."""


TASK = PlanarArm()


def main(args=None) -> int:
    from musel_ros.ros.task_server import run_task_node

    return run_task_node(TASK, args=args)


if __name__ == "__main__":
    raise SystemExit(main())
