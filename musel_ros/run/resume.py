"""Resume a run from its log: rebuild the learner's and selector's state by replaying the logged experiences.

Used by `musel-run --resume` (a stopped or killed run) and after a node of the graph went away (reconnect).
"""
from __future__ import annotations

import dataclasses
import time
from dataclasses import dataclass

import numpy as np
from tqdm import tqdm

from musel_ros.run.backend import SELECT_STREAM, Backend, ServiceError, stream_seed
from musel_ros.run.config import RunConfig
from musel_ros.run.failures import FailureCount

RECONNECT_PAUSE = 1.0  # [s] between attempts to rebuild the state in a graph that is coming back


@dataclass(frozen=True)
class Resumption:
    """Where a resumed run picks up: the last complete iteration, the experiences learned up to it and its count of
    failed executions. evaluate_first: that iteration was due an evaluation that the interruption lost (redo it
    before going on). stop_mean: the stop set's predictions as the run had them at its last logged evaluation (the
    next evaluation's prediction change is measured from them; musel_ros.run.measures), None if none was asked."""

    iteration: int
    experiences: int
    failures: FailureCount
    evaluate_first: bool = False
    stop_mean: np.ndarray | None = None


@dataclass(frozen=True)
class LoggedIteration:
    """One complete iteration of a log: the inputs chosen (first attempts, in pick order), the inputs and effects
    learned (attempts that did not fail, in log order) and every attempt's row."""

    picks: np.ndarray
    inputs: np.ndarray
    effects: np.ndarray
    rows: list


def with_lost_evaluation(resumption: Resumption | None, config: RunConfig, evaluated: set[int]) -> Resumption | None:
    """The resumption, marked to evaluate first when its iteration was due an evaluation not among `evaluated`."""
    if resumption is None or resumption.iteration == 0:
        return resumption
    lost = config.evaluates_at(resumption.iteration) and resumption.iteration not in evaluated
    return dataclasses.replace(resumption, evaluate_first=lost)


class ReplayMismatch(RuntimeError):
    """A replayed selection differs from the logged one: the log is not from this configuration or code."""


def logged_iterations(rows: list[dict], config: RunConfig) -> dict[int, LoggedIteration]:
    """Experience rows (run log order) -> iteration -> LoggedIteration for the complete iterations 0..J.

    Iteration 0 is complete with m_init learned experiences; another with k picks that each ended: learned, or
    failed on its last allowed attempt (musel_ros.run.failures). Everything after the first incomplete or missing
    iteration is dropped (it is redone on resume)."""
    by_iteration: dict[int, list[dict]] = {}
    for row in rows:
        by_iteration.setdefault(int(row["iteration"]), []).append(row)
    logged = {}
    for iteration in range(len(by_iteration)):
        group = by_iteration.get(iteration, [])
        kept = [r for r in group if not r["failed"]]
        ended = [r for r in group if not r["failed"] or r["attempt"] >= config.execution_retries]
        if (len(kept) != config.m_init) if iteration == 0 else (len(ended) != config.k):
            break
        logged[iteration] = LoggedIteration(np.array([r["input"] for r in group if r["attempt"] == 0]),
                                            np.array([r["input"] for r in kept]),
                                            np.array([r["effect"] for r in kept]), group)
    return logged


def replay(backend: Backend, config: RunConfig, logged: dict[int, LoggedIteration],
           progress: bool = True, stop_set: tuple[int, np.ndarray] | None = None) -> Resumption:
    """Rebuild the learner's and selector's state from logged experiences by redoing the run with the logged
    effects.

    logged maps iteration -> LoggedIteration for iterations 0..J (0: the m_init random ones). Every
    training round and selection is repeated in the original order (training and selection are deterministic), so
    the state after the replay equals the one the interrupted run had; each replayed selection is checked against
    the logged inputs. The effects come from the log and nothing is executed again: a push's effect depends on its
    input alone (docs/SIMULATION.md, "Determinism"), so the pushes after the resume are the uninterrupted run's.
    stop_set: (iteration, inputs): predict the inputs as the run did when it evaluated after that iteration."""
    backend.reset(config.seed)
    backend.add(logged[0].inputs, logged[0].effects)
    count = len(logged[0].inputs)
    last = max(logged)
    stop_mean = None
    for iteration in tqdm(range(1, last + 1), desc="replaying the log", unit="it", disable=not progress):
        backend.train()
        chosen = backend.select(config.strategy, config.m_cand, config.k,
                                stream_seed(config.seed, SELECT_STREAM, iteration))
        done = logged[iteration]
        if not np.array_equal(chosen.inputs, done.picks):
            raise ReplayMismatch(f"iteration {iteration}: the replay selects {chosen.inputs.tolist()}, the log "
                                 f"holds {done.picks.tolist()}; was the run made with other settings or code?")
        if len(done.inputs):
            backend.add(done.inputs, done.effects)
        count += len(done.inputs)
        if stop_set is not None and iteration == stop_set[0]:
            stop_mean = backend.predict(stop_set[1])[0]
    return Resumption(last, count, FailureCount.from_log(logged_rows(logged), config.max_failure_share),
                      stop_mean=stop_mean)


def logged_rows(logged: dict[int, LoggedIteration]) -> list[dict]:
    """Every logged attempt of the complete iterations, in order: what a resumed run has spent and failed."""
    return [row for iteration in sorted(logged) for row in logged[iteration].rows]


def rebuild(backend: Backend, config: RunConfig, logged: dict, timeout: float, progress: bool = True,
            stop_set: tuple[int, np.ndarray] | None = None):
    """After a node went away: wait for the graph, then replay the log into it, retrying while nodes are still
    coming up (a dead node can look available until DDS drops it) or late requests disturb the replay, for at
    most `timeout` seconds. Returns the Resumption, or None when nothing was logged yet (the run starts over)."""
    deadline = time.monotonic() + timeout
    while True:
        try:
            backend.wait_until_ready(max(deadline - time.monotonic(), 0.0))
            return replay(backend, config, logged, progress=progress, stop_set=stop_set) if logged else None
        except ServiceError as exc:
            if not exc.unavailable or time.monotonic() > deadline:
                raise
        except ReplayMismatch:
            # This run wrote the log, so a replay can only differ when a request sent before the outage reached
            # a node late, after the replay's reset; replay again (a lasting mismatch still ends the run).
            if time.monotonic() > deadline:
                raise
        time.sleep(RECONNECT_PAUSE)
