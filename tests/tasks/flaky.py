#!/usr/bin/env python3
"""Tasks whose executions fail after they started, for tests of the failure policy (musel_ros/run/failures.py).

FLAKY fails the first execution of about 10 % of its inputs (which ones: a hash of the input row, so the same in
any process) and succeeds when such an input is executed again; BROKEN does so for 60 % of its inputs. A failed
row's effect is NaN, as a robot that measured nothing would report it.

    python tests/tasks/flaky.py [FLAKY|BROKEN]     # serves it as the graph's task node
"""
from __future__ import annotations

import hashlib
import sys

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.task import LINEAR, EffectDimension, InputDimension, TaskSpace

REASON = "the object left the table"


def fails(row: np.ndarray, percent: int) -> bool:
    """Whether this input is one of the `percent` % that fail (a hash of its bytes)."""
    return int(hashlib.sha256(np.ascontiguousarray(row, dtype=float).tobytes()).hexdigest(), 16) % 100 < percent


class Flaky:
    """A smooth two-input task; `percent` % of its inputs fail, on their first execution only (sticky=False) or on
    every one (sticky=True)."""

    task_space = TaskSpace((InputDimension("u", "m", LINEAR, 0.0, 1.0), InputDimension("v", "m", LINEAR, 0.0, 1.0)),
                           (EffectDimension("y", "m"),))
    test_grid = (8, 8)

    def __init__(self, name: str, percent: int, sticky: bool):
        self.name, self.percent, self.sticky = name, percent, sticky
        self.executed: set[bytes] = set()  # inputs executed before (a flaky input succeeds on its second try)

    def config_hash(self) -> str:
        return hashlib.sha256(f"{self.name} {self.percent} {self.sticky} v1".encode()).hexdigest()[:16]

    def execute(self, raw) -> ExecutionRecord:
        raw = self.task_space.validate(raw)
        effects = (np.sin(3 * raw[:, 0]) + raw[:, 1] ** 2)[:, None] * 0.1
        failures = []
        for row in raw:
            key = row.tobytes()
            retried = key in self.executed
            self.executed.add(key)
            failures.append(REASON if fails(row, self.percent) and (self.sticky or not retried) else "")
        effects[[bool(f) for f in failures]] = np.nan
        return ExecutionRecord(effects, np.ones(len(raw), dtype=bool), failures=tuple(failures))

    def close(self) -> None:
        """Nothing to release."""


FLAKY = Flaky("flaky", 10, sticky=False)
BROKEN = Flaky("broken", 60, sticky=False)


if __name__ == "__main__":
    from musel_ros.ros.task_server import run_task_node

    task = {"FLAKY": FLAKY, "BROKEN": BROKEN}[sys.argv[1] if len(sys.argv) > 1 else "FLAKY"]
    raise SystemExit(run_task_node(task, args=sys.argv[2:]))
