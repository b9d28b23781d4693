#!/usr/bin/env python3
"""A task of mixed units and effect sizes 100x apart: a ball thrown with spin, from a launcher of adjustable height.

The launcher sets the elevation e [rad], the speed v [m/s] and the release height h [m]; the ball flies without
drag until it lands on the floor, and its backspin's Magnus force pushes it sideways. Three effects: where it lands
(range, metres: 0 to about 3 m), when (flight_time, seconds) and how far it drifted sideways (drift, metres, but only
millimetres: about 150x less spread than the range). None declares a scale, so the model measures each effect's
spread on the test grid (musel_ros.model.scales) and reports a normalised RMSE next to each effect's own.

    python examples/throw.py                       # serves /musel/sim/describe_task and /musel/sim/execute
    scripts/start_nodes.sh --only learner,selector -- .venv/bin/musel-run --task examples/throw.py:TASK
    .venv/bin/musel-run --in-process --task examples/throw.py:TASK
"""
from __future__ import annotations

import hashlib

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace

GRAVITY = 9.81        # [m/s^2]
MAGNUS_PER_SPEED = 0.01  # sideways acceleration per unit of speed [1/s]: a = MAGNUS_PER_SPEED * v


class Throw:
    """The task (musel_ros.task.Task): its space, a configuration hash, and execute."""

    name = "throw"
    task_space = TaskSpace(
        inputs=(InputDimension("elevation", "rad", LINEAR, 0.1, 1.4),
                InputDimension("speed", "m/s", LINEAR, 1.0, 5.0),
                InputDimension("height", "m", LINEAR, 0.0, 0.5)),
        effects=(EffectDimension("range", "m"), EffectDimension("flight_time", "s"), EffectDimension("drift", "m")))
    test_grid = (10, 10, 6)  # points per input of the test grid

    def config_hash(self) -> str:
        """Equal hash, equal effects: it keys the cached test grid."""
        return hashlib.sha256(f"{GRAVITY} {MAGNUS_PER_SPEED} v1".encode()).hexdigest()[:16]

    def execute(self, raw) -> ExecutionRecord:
        elevation, speed, height = self.task_space.validate(raw).T
        up = speed * np.sin(elevation)
        flight_time = (up + np.sqrt(up ** 2 + 2 * GRAVITY * height)) / GRAVITY  # lands at height 0
        landing = speed * np.cos(elevation) * flight_time
        drift = 0.5 * MAGNUS_PER_SPEED * speed * flight_time ** 2
        return ExecutionRecord(np.column_stack([landing, flight_time, drift]), np.ones(len(speed), dtype=bool))

    def close(self) -> None:
        """Nothing to release."""


TASK = Throw()


def main(args=None) -> int:
    from musel_ros.ros.task_server import run_task_node

    return run_task_node(TASK, args=args)


if __name__ == "__main__":
    raise SystemExit(main())
