"""Lockstep groups: R in-process runs in one process, whose models train and predict as one batched computation.

Each run executes exactly the code of a run alone (musel_ros.run.execute on an InProcessBackend) in a thread of
its own, with its own world (its own pybullet client, so its pushes see the same history as alone), selector, seed
streams, model and run folder. Only the three model computations of its backend meet: a training round, the
training errors and a prediction go to a `Rendezvous`, and when every live member asks for the same one, it is
computed once for all of them by a musel_ros.model.group.ModelGroup. The runs must therefore stay in step: the
same iterations, m_init, k, evaluation schedule and model sizes; strategies, seeds and the
settings that do not change those may differ (RunConfig.lockstep_key). A run that ends (or fails) leaves the
group; the others go on.
"""
from __future__ import annotations

import contextlib
import dataclasses
import sys
import threading
import time
import traceback
from pathlib import Path
from typing import Callable, Sequence

from musel_ros.model import families
from musel_ros.run.config import RunConfig
from musel_ros.run.execute import EXIT_FAILED, RunOptions, execute
from musel_ros.run.group_timing import PROGRESS_EVERY, TimingWriter
from musel_ros.run.in_process import InProcessBackend
from musel_ros.run.task_kinds import open_task
from musel_ros.task.test_grid import TestGrid
from musel_ros.world.process import WorldProcess



class Rendezvous:
    """Where R member threads meet: `call` blocks until every live member has made the same call, then one of them
    computes it for all (compute: {member: payload} -> {member: result}) and each gets its own result."""

    def __init__(self, size: int):
        self._condition = threading.Condition()
        self._live = set(range(size))
        self._posted: dict[int, object] = {}
        self._kind: str | None = None
        self._compute: Callable | None = None
        self._generation = 0
        self._outcomes: dict[int, tuple[dict | None, BaseException | None]] = {}
        self._stopped = False

    def call(self, member: int, kind: str, payload, compute: Callable[[dict], dict]):
        with self._condition:
            if self._stopped:
                raise KeyboardInterrupt
            if self._posted and kind != self._kind:
                raise RuntimeError(f"lockstep group out of step: run {member} asks for {kind} while the others "
                                   f"wait for {self._kind}")
            self._kind, self._compute = kind, compute
            self._posted[member] = payload
            generation = self._generation
            self._complete_if_all_posted()
            while self._generation == generation and not self._stopped:
                self._condition.wait()
            if self._generation == generation:  # stopped while waiting
                raise KeyboardInterrupt
            results, error = self._outcomes[generation]
            if error is not None:
                raise RuntimeError(f"the group's {kind} failed: {type(error).__name__}: {error}") from error
            return results[member]

    def leave(self, member: int) -> None:
        """The member's run ended; the others no longer wait for it."""
        with self._condition:
            self._live.discard(member)
            self._posted.pop(member, None)
            self._complete_if_all_posted()

    def stop(self) -> None:
        """Every waiting and later call raises KeyboardInterrupt (the runs then stop as on Ctrl-C)."""
        with self._condition:
            self._stopped = True
            self._condition.notify_all()

    def _complete_if_all_posted(self) -> None:
        if not self._posted or set(self._posted) != self._live:
            return
        posted, compute = dict(sorted(self._posted.items())), self._compute
        try:
            outcome = (compute(posted), None)
        except Exception as exc:  # noqa: BLE001: handed to every member, each of which raises it
            outcome = (None, exc)
        self._outcomes = {self._generation: outcome}
        self._posted, self._kind = {}, None
        self._generation += 1
        self._condition.notify_all()


class Turns:
    """The members run their own code one at a time, each holding its turn until it waits.

    Python runs one thread at a time anyway (the GIL), but threads that share it op by op pay for every handover:
    each torch or numpy call releases the GIL and takes it back, and with several threads runnable every handover
    is a context switch. Small torch ops in 4-10 threads cost 1.6-1.9x the CPU all at once that they cost taking
    turns (results/bench_turns.json). So a member holds its turn while it computes and gives it up only while it
    waits: for the others at the rendezvous, and for its push in its world process. What each member computes is
    unchanged, so a group still gives bitwise the runs alone (tests/test_lockstep.py)."""

    def __init__(self):
        self._lock = threading.Lock()

    def take(self) -> None:
        """Wait for the turn (a member starts its run with it)."""
        self._lock.acquire()

    def give(self) -> None:
        self._lock.release()

    @contextlib.contextmanager
    def given_up(self):
        """Around a wait for others or for a world process: another member runs meanwhile."""
        self.give()
        try:
            yield
        finally:
            self.take()


class MemberBackend(InProcessBackend):
    """An InProcessBackend whose model computations go through its group's rendezvous, and which gives up its
    turn while it waits (Turns)."""

    def __init__(self, group: LockstepGroup, member: int, config: RunConfig, world_process: bool):
        self._group, self._member = group, member
        super().__init__(open_task(config.task_ref(), own=True, world_process=world_process), config.model_config(),
                         config.selector_config())
        self._pushes_elsewhere = isinstance(self.world, WorldProcess)  # a task of your own executes here

    def execute(self, raw):
        if not self._pushes_elsewhere:
            return super().execute(raw)
        with self._group.turns.given_up():
            return super().execute(raw)

    def _meet(self, kind: str, payload, compute: Callable[[dict], dict]):
        with self._group.turns.given_up():
            return self._group.rendezvous.call(self._member, kind, payload, compute)

    def _train_round(self):
        return self._meet("train", None, self._group.train)

    def _training_errors(self):
        return self._meet("training errors", None, self._group.training_errors)

    def _predict(self, raw):
        return self._meet("predict", raw, self._group.predict)


class LockstepGroup:
    """The member backends of R runs and the batched computations their rendezvous performs.

    world_processes: each push world in a process of its own (musel_ros.world.process), so that on two cores the
    members' pushes overlap the others' work; the same effects, bitwise (a task of your own runs in this process).
    timing: a CSV file of the group's timing rows (musel_ros.run.group_timing), every PROGRESS_EVERY rounds and
    at its end."""

    def __init__(self, configs: Sequence[RunConfig], out: Callable[[str], None] = print,
                 world_processes: bool = True, timing: Path | None = None):
        keys = {c.lockstep_key() for c in configs}
        if len(keys) != 1:
            raise ValueError("runs of one lockstep group must share task, arm_mode, n_iter, m_init, k, eval_every, "
                             "grid and the model's settings (all but its seed)")
        self.configs = list(configs)
        self.rendezvous = Rendezvous(len(configs))
        self.turns = Turns()
        self.backends: list[MemberBackend] = []
        self._out = out
        self._model_group = None
        for member, config in enumerate(configs):
            self.backends.append(MemberBackend(self, member, config, world_processes))
        self._rounds, self._batched_cpu_s = 0, 0.0
        self._started, self._started_cpu = time.monotonic(), time.process_time()
        self._timing = TimingWriter(timing) if timing is not None else None

    def close(self) -> None:
        if self._timing is not None:  # the last row: every run ended (their last evaluations, logs and plots)
            self._write_timing(max(b.model.n_samples for b in self.backends), 0)
            self._timing.close()
        for backend in self.backends:
            backend.close()

    def _batched(self, compute: Callable[[], dict]) -> dict:
        """A batched computation, its CPU counted apart (it runs while every other member waits)."""
        started = time.thread_time()
        try:
            return compute()
        finally:
            self._batched_cpu_s += time.thread_time() - started

    def _write_timing(self, samples: int, members: int) -> None:
        worlds_cpu_s = sum(getattr(backend.world, "cpu_s", 0.0) for backend in self.backends)
        self._timing.write(self._rounds, samples, members, time.monotonic() - self._started,
                           time.process_time() - self._started_cpu, self._batched_cpu_s, worlds_cpu_s)

    def _group_of(self, members: Sequence[int]):
        """The group of these members' current models (musel_ros.model.families.group: SVDKL models batched),
        formed anew when a model was replaced (reset) or a member left (forming moves parameters and Adam state as
        they are, so results do not change)."""
        models = [self.backends[m].model for m in members]
        if self._model_group is None or [id(m) for m in self._model_group.models] != [id(m) for m in models]:
            self._model_group = families.group(models)
        return self._model_group

    def train(self, posted: dict) -> dict:
        """One training round of every member; members whose models hold different numbers of samples (a task
        whose executions failed in some runs: musel_ros.run.failures) train as one group per size."""
        if self._timing is not None and self._rounds % PROGRESS_EVERY == 0:
            self._write_timing(max(self.backends[m].model.n_samples for m in posted), len(posted))
        return self._batched(lambda: self._train(list(posted)))

    def _train(self, members: list[int]) -> dict:
        by_size: dict[int, list[int]] = {}
        for member in members:
            by_size.setdefault(self.backends[member].model.n_samples, []).append(member)
        results = {}
        for same_size in by_size.values():
            results.update(zip(same_size, self._group_of(same_size).train_round()))
        self._rounds += 1
        if self._rounds % PROGRESS_EVERY == 0:
            elapsed = time.monotonic() - self._started
            total = self.configs[0].n_iter
            rate = self._rounds / elapsed
            self._out(f"lockstep group of {len(members)}: iteration {self._rounds}/{total}, {rate:.1f} it/s "
                      f"({rate * len(members):.1f} run-it/s), ETA {(total - self._rounds) / rate:.0f} s")
        return results

    def training_errors(self, posted: dict) -> dict:
        members = list(posted)
        return self._batched(lambda: dict(zip(members, self._group_of(members).training_errors(range(len(members))))))

    def predict(self, posted: dict) -> dict:
        members = list(posted)
        return self._batched(lambda: dict(zip(members, self._group_of(members).predict(range(len(members)),
                                                                                       list(posted.values())))))


def run_group(configs: Sequence[RunConfig], grid: TestGrid | None, records: Sequence[dict], codec,
              options: Sequence[RunOptions], out: Callable[[str], None] = print,
              world_processes: bool = True, timing: Path | None = None) -> list[int]:
    """Execute the runs as one lockstep group; their exit statuses (musel_ros.run.execute), in order.

    records: each run's configuration record (what config.yaml holds); the group is added to it; world_processes,
    timing: LockstepGroup's. Ctrl-C stops
    every run as it stops a run alone (each log stays complete and resumable alone)."""
    names = [o.run_id for o in options]
    group = LockstepGroup(configs, out, world_processes, timing)
    statuses = [EXIT_FAILED] * len(configs)

    def member(index: int) -> None:
        group.turns.take()
        try:
            record = {**records[index], "lockstep_group": {"size": len(configs), "runs": names,
                                                           "world_processes": world_processes}}
            statuses[index] = execute(group.backends[index], configs[index], grid, record, codec,
                                      dataclasses.replace(options[index], progress=False))
        except BaseException:  # noqa: BLE001: the run fails alone; its traceback goes to the log
            print(f"run {names[index]} failed:\n{traceback.format_exc()}", file=sys.stderr)
        finally:
            group.turns.give()
            group.rendezvous.leave(index)
            with lock:
                finished.append(index)
                if len(finished) == len(configs):
                    all_finished.set()

    # The main thread waits on an Event, not in Thread.join: a Ctrl-C that interrupts join() can leave CPython
    # believing a running thread has ended (it then dies unfinished at exit, its log not closed).
    lock, finished, all_finished = threading.Lock(), [], threading.Event()
    threads = [threading.Thread(target=member, args=(i,), name=f"run-{names[i]}") for i in range(len(configs))]
    for thread in threads:
        thread.start()
    try:
        while not all_finished.wait(0.2):
            pass
    except KeyboardInterrupt:
        group.rendezvous.stop()
        while not all_finished.wait(0.2):
            pass
    finally:
        for thread in threads:
            thread.join()
        group.close()
    return statuses
