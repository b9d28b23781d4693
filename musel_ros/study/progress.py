"""A study's progress lines: one per finished run, one per finished group, and one every PROGRESS_INTERVAL_S
from the running groups' own lines (runs done, run-iterations per second, elapsed, ETA)."""
from __future__ import annotations

import math
import threading
import time
from typing import Callable

from musel_ros.study.estimate import format_duration

PROGRESS_INTERVAL_S = 60.0


class Progress:
    """The study's progress lines: one per finished run (runs done, its RMSE) and one per finished group (run
    iterations per second so far, elapsed, ETA)."""

    def __init__(self, planned: int, done: int, iterations: int, out: Callable[[str], None]):
        self.planned, self.finished, self.iterations_total, self.iterations = planned, done, iterations, 0
        self.out, self.started = out, time.monotonic()

    def elapsed(self) -> float:
        return time.monotonic() - self.started

    def run_done(self, name: str, n_iter: int, what: str) -> None:
        self.finished += 1
        self.iterations += n_iter
        self.out(f"[{self.finished}/{self.planned}] {name} {what}")

    def _rate_and_eta(self, running_iterations: int = 0) -> tuple[float, float]:
        """Run-iterations per second so far (finished runs and the running groups' iterations) and the ETA."""
        done = self.iterations + running_iterations
        rate = done / max(self.elapsed(), 1e-9)
        return rate, (self.iterations_total - done) / rate if rate > 0 else math.inf

    def group_done(self, index: int, size: int, seconds: float, running: dict | None = None) -> None:
        """running: {group: (iteration, n_iter, runs)} of the groups still going (their iterations count too)."""
        rate, eta = self._rate_and_eta(sum(i * n for i, _, n in (running or {}).values()))
        self.out(f"group {index} ({size} runs) done in {format_duration(seconds)} | {self.finished}/{self.planned} "
                 f"runs, {rate:.1f} run-iterations/s, elapsed {format_duration(self.elapsed())}, "
                 f"ETA {format_duration(eta)}")

    def report_every(self, interval: float, finished: threading.Event, running: Callable[[], dict]) -> None:
        """Every `interval` seconds until finished: runs done, the running groups' iterations, rate and ETA."""
        while not finished.wait(interval):
            groups = running()  # {group: (iteration, n_iter, runs)}
            if not groups:
                continue
            rate, eta = self._rate_and_eta(sum(i * size for i, _, size in groups.values()))
            where = ", ".join(f"group {g} at {i}/{n}" for g, (i, n, _) in sorted(groups.items()))
            self.out(f"study: {self.finished}/{self.planned} runs done; {where}; {rate:.1f} run-iterations/s, "
                     f"elapsed {format_duration(self.elapsed())}, ETA {format_duration(eta)}")
