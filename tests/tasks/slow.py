#!/usr/bin/env python3
"""Tasks that take their time, for tests of the Execute timeout (musel_ros.task.space.execute_timeout).

SLOW takes 2 s per execution and says so (execution_time_s 2.5); UNSAID is SLOW not saying it; HANGING says it
but its third execution never ends (it sleeps for an hour), as a robot that lost its controller would.

    python tests/tasks/slow.py [SLOW|UNSAID|HANGING]   # serves it as the graph's task node
"""
from __future__ import annotations

import hashlib
import sys
import time

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace

SECONDS_PER_EXECUTION = 2.0
HANG_S = 3600.0


class Slow:
    """A smooth one-input task that sleeps SECONDS_PER_EXECUTION per row (HANG_S from execution hang_at on)."""

    task_space = TaskSpace((InputDimension("u", "m", LINEAR, 0.0, 1.0),), (EffectDimension("y", "m"),))
    test_grid = (2,)

    def __init__(self, name: str, execution_time_s: float = 2.5, hang_at: int | None = None):
        self.name, self.execution_time_s, self.hang_at, self.executions = name, execution_time_s, hang_at, 0

    def config_hash(self) -> str:
        return hashlib.sha256(f"slow {SECONDS_PER_EXECUTION} v1".encode()).hexdigest()[:16]

    def execute(self, raw) -> ExecutionRecord:
        raw = self.task_space.validate(raw)
        for _ in raw:
            self.executions += 1
            time.sleep(HANG_S if self.hang_at is not None and self.executions >= self.hang_at else SECONDS_PER_EXECUTION)
        return ExecutionRecord(np.sin(3 * raw) * 0.1, np.ones(len(raw), dtype=bool))

    def close(self) -> None:
        """Nothing to release."""


SLOW = Slow("slow")
UNSAID = Slow("slow", execution_time_s=0.0)  # the same task (name and hash) as SLOW: they share its cached grid
HANGING = Slow("slow", hang_at=3)


if __name__ == "__main__":
    from musel_ros.ros.task_server import run_task_node

    task = {"SLOW": SLOW, "UNSAID": UNSAID, "HANGING": HANGING}[sys.argv[1] if len(sys.argv) > 1 else "SLOW"]
    raise SystemExit(run_task_node(task, args=sys.argv[2:]))
