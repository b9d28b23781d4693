"""The study's groups on this machine: each a `musel-run --group` process in a session of its own, `workers` at a
time (the interface musel_ros.study.ray_cluster.RayGroups has too)."""
from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
from pathlib import Path
from typing import Sequence

from musel_ros.run.config import RunConfig
from musel_ros.study.groups import RUN_ENV, group_command, group_spec, last_progress


class LocalGroups:
    """Each group a `musel-run --group` process on this machine, in a session of its own (Ctrl-C reaches only the
    study, which passes one SIGINT on to each group)."""

    def __init__(self, runs_dir: Path, logs_dir: Path, python: str):
        self.runs_dir, self.logs_dir, self.python = runs_dir, logs_dir, python
        self._lock, self._stopping, self._processes, self._sizes = threading.Lock(), threading.Event(), {}, {}

    def log_path(self, index: int) -> Path:
        return self.logs_dir / f"group-{index}.log"

    def running(self) -> dict[int, tuple[int, int, int]]:
        """{group: (iteration, n_iter, runs)} of the running groups, from the progress lines in their logs."""
        with self._lock:
            sizes = dict(self._sizes)
        return {index: (*progress, size) for index, size in sizes.items()
                if (progress := last_progress(self.log_path(index))) is not None}

    def run(self, index: int, group: Sequence[RunConfig]) -> tuple[int, int | None, float]:
        if self._stopping.is_set():
            return index, None, 0.0
        started = time.monotonic()
        with self._lock:
            self._sizes[index] = len(group)
        spec = self.logs_dir / f"group-{index}.yaml"
        spec.write_text(group_spec(group))
        with open(self.log_path(index), "w") as log:
            proc = subprocess.Popen(group_command(spec, self.runs_dir, self.python), stdout=log,
                                    stderr=subprocess.STDOUT, env={**os.environ, **RUN_ENV}, start_new_session=True)
            with self._lock:
                self._processes[index] = proc
            rc = proc.wait()
            with self._lock:
                self._processes.pop(index, None)
                self._sizes.pop(index, None)
        return index, rc, time.monotonic() - started

    def _signal(self, signum) -> None:
        with self._lock:
            for proc in self._processes.values():
                proc.send_signal(signum)

    def stop(self) -> None:
        self._stopping.set()
        self._signal(signal.SIGINT)  # each run stops after its current step and closes its log

    def kill(self) -> None:
        self._signal(signal.SIGKILL)

    def close(self) -> None:
        pass
