"""A run's budget: on a robot an execution costs seconds to minutes, so a researcher plans in executions or robot
time, not iterations. `budget_executions` counts every attempt (the m_init random ones and retries too; the test
grid's executions do not count: they are no part of learning; a held-out set's do, made on the robot by the run,
musel_ros.run.measures); `budget_s` sums each execution's wall time as the loop
measures it (an Experience's push_time). The run ends cleanly after the iteration that spends a budget: its last
iteration is evaluated and its log is complete, and a resume with a larger budget goes on (what was spent is read
back from the log).
"""
from __future__ import annotations

from dataclasses import dataclass

from musel_ros.run.config import RunConfig
from musel_ros.run.failures import Attempt


@dataclass
class Budget:
    """The budgets (0: none) and what the run spent of them so far."""

    executions: int = 0
    seconds: float = 0.0
    spent_executions: int = 0
    spent_seconds: float = 0.0

    def spend(self, attempts: list[Attempt]) -> None:
        self.spent_executions += len(attempts)
        self.spent_seconds += sum(a.push_time for a in attempts)

    def spent(self) -> str:
        """'' while a budget is left, else which one was spent, in words."""
        if self.executions and self.spent_executions >= self.executions:
            return f"its budget of {self.executions} executions is spent ({self.spent_executions} made)"
        if self.seconds and self.spent_seconds >= self.seconds:
            return f"its budget of {self.seconds:g} s of execution time is spent ({self.spent_seconds:.1f} s)"
        return ""

    @classmethod
    def of(cls, config: RunConfig, logged_rows: list[dict] = (), holdout=None) -> Budget:
        """The run's budgets, with every attempt of its log (experience rows of musel_ros.log.reader) and of its
        held-out set (musel_ros.run.measures.Holdout, or None) spent."""
        made, seconds = (holdout.executions, holdout.seconds) if holdout is not None else (0, 0.0)
        return cls(config.budget_executions, config.budget_s, made + len(logged_rows),
                   seconds + sum(float(r["push_time"]) for r in logged_rows))
