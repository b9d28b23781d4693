"""A push world in a process of its own, so that its pushes run beside the work of the process that asks for them.

Why: pybullet holds the GIL while it steps, so the runs of a lockstep group (musel_ros.run.lockstep: one thread per
run, one process) push one at a time, and nothing else of the group runs while one pushes: a group uses one core
(results/profile_group_10x3000_in_group_process.json). A WorldProcess executes the same pushes in a spawned
process; the asking thread waits in a pipe's recv, which releases the GIL, so on two cores the pushes of some runs
overlap the selection, the logging and the other pushes of the others (results/profile_group_10x3000.json).

Bitwise the same effects: a PushWorld gives the same effect for the same input in any process, whatever it pushed
before (musel_ros.world.push, Determinism), and the child builds its world from the same WorldConfig.

The child ignores SIGINT and SIGTERM (a Ctrl-C or a supervisor's SIGTERM reaches the whole process group): the
process that owns it decides when the push it asked for ends, and an interrupted run stops after it, as a run with
its world in-process does. The child ends when it is told to (close), or when its pipe closes because the owner ended.
"""
from __future__ import annotations

import multiprocessing
import signal
import time

import numpy as np

from musel_ros.records import ExecutionRecord
from musel_ros.world.config import ConfiguredTask, WorldConfig

CLOSE_TIMEOUT_S = 10.0  # how long close() waits for the child to end before it kills it


def _serve(config: WorldConfig, connection) -> None:
    """The child: build the world, then answer ("execute", raw) requests with ("ok", record) or ("error", exc),
    each answer with the child's CPU seconds so far (what a study's cost model prices a push at)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(signal.SIGTERM, signal.SIG_IGN)
    from musel_ros.world.push import PushWorld

    with PushWorld(config) as world:
        connection.send(("ready", None, time.process_time()))
        while True:
            try:
                request, raw = connection.recv()
            except EOFError:  # the owner is gone
                return
            if request == "close":
                return
            try:
                answer = ("ok", world.execute(raw))
            except Exception as exc:  # noqa: BLE001: handed to the owner, which raises it (InvalidInputError...)
                answer = ("error", exc)
            connection.send((*answer, time.process_time()))


class WorldProcess(ConfiguredTask):
    """A musel_ros.task.Task: the push world of `config`, executed in a spawned process."""

    def __init__(self, config: WorldConfig):
        super().__init__(config)
        context = multiprocessing.get_context("spawn")  # a fresh interpreter: no state of this process
        self._connection, child_end = context.Pipe()
        self._process = context.Process(target=_serve, args=(config, child_end), daemon=True,
                                        name=f"world-{config.task}")
        self._process.start()
        child_end.close()
        self._ready = False  # the child's "ready" is read at the first execute: R worlds start side by side
        self.cpu_s = 0.0     # the child's CPU seconds, as of its last answer

    def execute(self, raw: np.ndarray) -> ExecutionRecord:
        if not self._ready:
            self._answer()  # the world is built (or its error raised here)
            self._ready = True
        try:
            self._connection.send(("execute", np.asarray(raw, dtype=float)))
        except OSError:  # BrokenPipeError: it is gone
            raise self._ended() from None
        return self._answer()

    def _answer(self):
        try:
            kind, value, self.cpu_s = self._connection.recv()
        except EOFError:
            raise self._ended() from None
        if kind == "error":
            raise value
        return value

    def _ended(self) -> RuntimeError:
        self._process.join(CLOSE_TIMEOUT_S)  # its exit code, once it is reaped
        return RuntimeError(f"the {self.name} world's process ended (exit code {self._process.exitcode})")

    def close(self) -> None:
        if self._process.is_alive():
            try:
                self._connection.send(("close", None))
            except OSError:  # already gone
                pass
            self._process.join(CLOSE_TIMEOUT_S)
            if self._process.is_alive():
                self._process.kill()
                self._process.join()
        self._connection.close()
