"""Executions that fail after they started: which rows are learned, which are tried again, when a run gives up.

A real robot's execution can fail once it has begun (the object left the table, a protective stop, a lost tracker):
its task reports a reason for the row (musel_ros.records.ExecutionRecord.failures), and such a row's "effect" was
never measured. Every attempt is logged (with its reason and attempt number); only rows that did not fail are
learned. The run's policy (RunConfig):

- `execution_retries` = 0 skips a failed input (the iteration learns fewer than k experiences); N > 0 executes the
  failed inputs of an iteration again, up to N more times each, before skipping them;
- `unsettled` decides a push that hit its settle cap (settled = false): `learn` (the default, as the paper's
  protocol: the object's position when the cap stopped the wait is the measured effect) or `fail` (treated as a
  failed execution, with UNSETTLED_REASON);
- `max_failure_share`: once MIN_ATTEMPTS executions were attempted, a run whose attempts failed more often than this
  share stops with one line (TooManyFailures) and a complete log.

The m_init random experiences are m_init learned ones: an initial input that still fails after its retries is
replaced by the next draw of the run's initial stream (the model needs data before the first iteration).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from musel_ros.records import ExecutionRecord

UNSETTLED_LEARN, UNSETTLED_FAIL = "learn", "fail"
UNSETTLED_CHOICES = (UNSETTLED_LEARN, UNSETTLED_FAIL)
UNSETTLED_REASON = "did not come to rest within the settle cap"
MIN_ATTEMPTS = 20  # a share of failures is judged once this many executions were attempted (one early failure
# of a run's first few is no sign that the robot is broken)


class TooManyFailures(RuntimeError):
    """The run's executions fail more often than its max_failure_share: the message says how often and why."""


@dataclass(frozen=True)
class Attempt:
    """One execution of one input: its pick (row of the iteration's inputs), attempt number, outcome and reason."""

    pick: int
    attempt: int
    effect: np.ndarray
    settled: bool
    failure: str
    push_time: float


@dataclass
class FailureCount:
    """Attempts and failures of a run so far (from its log on resume), and the policy's stop rule."""

    max_share: float
    attempts: int = 0
    failures: int = 0
    last_reason: str = ""

    def count(self, attempts: list[Attempt]) -> None:
        self.attempts += len(attempts)
        failed = [a.failure for a in attempts if a.failure]
        self.failures += len(failed)
        if failed:
            self.last_reason = failed[-1]

    def check(self) -> None:
        """TooManyFailures when at least MIN_ATTEMPTS were made and more than max_share of them failed."""
        if self.attempts >= MIN_ATTEMPTS and self.failures > self.max_share * self.attempts:
            raise TooManyFailures(
                f"{self.failures} of {self.attempts} executions failed ({100 * self.failures / self.attempts:.0f} % "
                f"> max_failure_share {100 * self.max_share:.0f} %), the last because: {self.last_reason}")

    @classmethod
    def from_log(cls, rows: list[dict], max_share: float) -> FailureCount:
        """The count of a logged run (experience rows of musel_ros.log.reader)."""
        count = cls(max_share, attempts=len(rows), failures=sum(bool(r["failed"]) for r in rows))
        count.last_reason = next((r["failure"] for r in reversed(rows) if r["failed"]), "")
        return count


def reasons(outcome: ExecutionRecord, unsettled: str) -> list[str]:
    """Per row why it is not learned ("" where it is): the task's reason, or UNSETTLED_REASON for a capped push
    under unsettled = fail."""
    capped = ~np.asarray(outcome.settled, dtype=bool) if unsettled == UNSETTLED_FAIL else \
        np.zeros(len(outcome.effects), dtype=bool)
    return [reason or (UNSETTLED_REASON if cap else "") for reason, cap in zip(outcome.reasons, capped)]


def execute_with_retries(execute, inputs: np.ndarray, retries: int, unsettled: str, clock) -> \
        tuple[list[Attempt], ExecutionRecord]:
    """Execute the inputs, then the ones that failed again, up to `retries` more times: (every attempt in order,
    the first attempt's ExecutionRecord). execute: raw rows -> ExecutionRecord; clock: seconds (time.perf_counter)."""
    attempts: list[Attempt] = []
    pending, first = np.arange(len(inputs)), None
    for attempt in range(retries + 1):
        started = clock()
        outcome = execute(inputs[pending])
        per_row = (clock() - started) / len(pending)
        first = first or outcome
        why = reasons(outcome, unsettled)
        attempts += [Attempt(int(pick), attempt, outcome.effects[j], bool(outcome.settled[j]), why[j], per_row)
                     for j, pick in enumerate(pending)]
        pending = pending[[bool(w) for w in why]]
        if not len(pending):
            break
    return attempts, first


def learned(inputs: np.ndarray, attempts: list[Attempt]) -> tuple[np.ndarray, np.ndarray]:
    """The inputs and effects of the attempts that did not fail, in attempt order: what the model is given."""
    kept = [a for a in attempts if not a.failure]
    return inputs[np.array([a.pick for a in kept], dtype=int)], np.array([a.effect for a in kept])
