"""Running a study: its runs go in lockstep groups (musel_ros.run.lockstep) of up to `group_size` runs that
share task and schedule; each group is one `python -m musel_ros.orchestrator --group SPEC` process (the runs
inside are exactly `musel-run --in-process` runs, and give bitwise the same results), `workers` groups at a time
on this machine, or one Ray task per group on a Ray cluster (musel_ros.study.ray_cluster). Run folders go to
``<study>/runs/<task>-<strategy>-s<seed>/``; a group's output to ``<study>/logs/group-<n>.log``.

Each group process gets one torch/BLAS thread (``OMP_NUM_THREADS=1``): with the default two threads on this 2-core
machine, busy processes oversubscribe the cores: measured, a training round took ~270 ms instead of 2.5 ms and a
100-iteration run 48 s instead of 4.8 s. The thread count also changes the last bits of the results (another RMSE
after 100 iterations), so every run of a study uses the same one. Resumable: a run whose folder holds summary.yaml
with ``completed: true`` (and the same run settings) is skipped, any other folder of a planned run is removed and
the run starts again. Every test grid is simulated (or found in the cache) before the first group starts, so two
groups never simulate it twice.
"""
from __future__ import annotations

import concurrent.futures
import dataclasses
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable, Sequence

import numpy as np
import yaml

from musel_ros.run.config import RunConfig
from musel_ros.run.failures import UNSETTLED_LEARN
from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.settings import to_dict
from musel_ros.study import StudyError
from musel_ros.study.estimate import estimate_study_s, format_duration
from musel_ros.study.aggregate import RUNS_DIR
from musel_ros.study.presets import DEFAULT_GROUP_SIZE, Preset, run_id
from musel_ros import test_grid as test_grids
from musel_ros.run.task_kinds import grid_source

LOGS_DIR, STUDY_FILE = "logs", "study.yaml"
PROGRESS_INTERVAL_S = 60.0   # a study-wide progress line this often, from the running groups' own lines
RUN_ENV = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}


def run_record(config: RunConfig) -> dict:
    """The run settings a finished run must match to be reused (grid_workers does not change results)."""
    record = to_dict(config)
    record.pop("grid_workers")
    return record


def _recorded_run(run_dir: Path) -> dict:
    try:
        return dict(RunFolder(run_dir).config()["run"])
    except (OSError, yaml.YAMLError, ValueError, KeyError, TypeError) as exc:
        raise StudyError(f"{run_dir}: unreadable config.yaml ({type(exc).__name__})") from None


# Run fields added after runs had been recorded, with the value that does what the code before them did: a run
# recorded without one ran as with this value (settings: none; no execution could fail before execution_retries,
# max_failure_share and unsettled existed, and a push that hit its settle cap was learned as it is). The values are
# history, not today's defaults: a later change of a default must not make old records count as made with it.
FORMER_BEHAVIOUR = {"settings": [], "execution_retries": 0, "max_failure_share": 0.5, "unsettled": UNSETTLED_LEARN}


def check_finished(run_dir: Path, config: RunConfig) -> None:
    """StudyError when a finished run was made with other settings than this study asks for."""
    recorded = _recorded_run(run_dir)
    for name, value in FORMER_BEHAVIOUR.items():
        recorded.setdefault(name, value)
    recorded.pop("grid_workers", None)
    expected = run_record(config)
    diff = [f"{k}={recorded.get(k)!r} (study: {v!r})" for k, v in expected.items() if recorded.get(k) != v]
    if diff:
        raise StudyError(f"{run_dir} was run with {', '.join(diff)}; use another --study-dir or remove it")


def group_command(spec: Path, runs_dir: Path, python: str = sys.executable) -> list[str]:
    """`musel-run --group SPEC` into runs_dir."""
    return [python, "-m", "musel_ros.orchestrator", "--group", str(spec), "--runs-dir", str(runs_dir), "--no-progress"]


def group_spec(configs: Sequence[RunConfig]) -> str:
    """The --group SPEC file of these runs (YAML): every run setting spelled out."""
    return yaml.safe_dump({"runs": [{"run_id": run_id(c), "run": to_dict(c)} for c in configs]}, sort_keys=False)


def form_groups(configs: Sequence[RunConfig], group_size: int, workers: int) -> list[list[RunConfig]]:
    """Lockstep groups of at most group_size runs with the same RunConfig.lockstep_key, near-equal in size, and
    (where there are enough runs) a multiple of `workers` groups per key, so that the workers end together."""
    by_key: dict[tuple, list[RunConfig]] = {}
    for config in configs:
        by_key.setdefault(config.lockstep_key(), []).append(config)
    groups = []
    for members in by_key.values():
        count = math.ceil(len(members) / group_size)
        if count % workers:
            count = min(len(members), count + workers - count % workers)
        bounds = np.linspace(0, len(members), count + 1).round().astype(int)
        groups += [members[a:b] for a, b in zip(bounds[:-1], bounds[1:])]
    return sorted(groups, key=len, reverse=True)


@dataclass
class StudyResult:
    planned: list[str]
    skipped: list[str] = dataclasses.field(default_factory=list)
    ran: list[str] = dataclasses.field(default_factory=list)
    failed: list[str] = dataclasses.field(default_factory=list)
    interrupted: bool = False
    elapsed_s: float = 0.0


def prepare_grids(configs: Iterable[RunConfig], workers: int, progress: bool = True) -> int:
    """Simulate (or load) the test grid of every configuration once; returns the pushes that were simulated."""
    pushes, seen = 0, set()
    for config in configs:
        source = grid_source(config.task_ref())
        shape = source.grid_shape(config.grid or None)
        path = test_grids.grid_path(source.name, source.config_hash(), shape)  # no need to build the grid's inputs
        if path in seen:
            continue
        seen.add(path)
        cached = path.exists()
        grid = test_grids.load(source, config.grid or None, workers=workers, progress=progress)
        pushes += 0 if cached else len(grid.inputs)
    return pushes


def grid_pushes_needed(configs: Iterable[RunConfig]) -> int:
    """Pushes still to simulate for the test grids of these runs (0 when all are cached)."""
    needed = {}
    for config in configs:
        path, points = test_grids.planned(grid_source(config.task_ref()), config.grid or None)
        if not path.exists():
            needed[path] = points
    return sum(needed.values())


def plan_study(study_dir: Path, preset: Preset) -> tuple[list[RunConfig], list[RunConfig], list[RunConfig]]:
    """(all runs, completed runs, runs to do) of a study folder; checks that completed runs match."""
    configs = preset.runs()
    done, todo = [], []
    for config in configs:
        run_dir = study_dir / RUNS_DIR / run_id(config)
        if RunFolder(run_dir).status() == COMPLETED:
            check_finished(run_dir, config)
            done.append(config)
        else:
            todo.append(config)
    return configs, done, todo


def run_study(study_dir: Path, preset: Preset, workers: int = 2, out: Callable[[str], None] = print,
              python: str = sys.executable, progress: bool = True, dry_run: bool = False,
              group_size: int = DEFAULT_GROUP_SIZE, ray_address: str | None = None) -> StudyResult:
    """Run every planned run that is not completed yet, in lockstep groups, `workers` groups at a time here, or on
    the Ray cluster at ray_address ('local': a Ray instance of `workers` CPUs on this machine); see the module
    docstring."""
    if workers < 1:
        raise StudyError(f"workers must be at least 1, got {workers}")
    if group_size < 1:
        raise StudyError(f"group size must be at least 1, got {group_size}")
    study_dir = Path(study_dir)
    configs, done, todo = plan_study(study_dir, preset)
    result = StudyResult([run_id(c) for c in configs], skipped=[run_id(c) for c in done])
    groups = form_groups(todo, group_size, workers)
    estimate = estimate_study_s(groups, workers, grid_pushes_needed(todo))
    where = f"on Ray ({ray_address})" if ray_address else f"with {workers} workers"
    out(f"study {study_dir} (preset {preset.name}): {len(configs)} runs, {len(done)} completed before, "
        f"{len(todo)} to run in {len(groups)} lockstep groups of up to {group_size} {where}, "
        f"estimated {format_duration(estimate)}")
    if dry_run or not todo:
        return result
    runs_dir, logs_dir = (study_dir / RUNS_DIR).resolve(), (study_dir / LOGS_DIR).resolve()
    runs_dir.mkdir(parents=True, exist_ok=True)
    logs_dir.mkdir(parents=True, exist_ok=True)
    (study_dir / STUDY_FILE).write_text(yaml.safe_dump(
        {"preset": preset.to_dict(), "workers": workers, "group_size": group_size, "ray": ray_address,
         "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "runs": result.planned}, sort_keys=False))
    for config in todo:  # an unfinished folder: musel-run would otherwise pick a new name beside it
        shutil.rmtree(runs_dir / run_id(config), ignore_errors=True)
    try:
        prepare_grids(todo, workers, progress)
    except KeyboardInterrupt:
        result.interrupted = True
        out("study interrupted while simulating a test grid (nothing cached from it); run the same command again")
        return result

    if ray_address:
        from musel_ros.study.ray_cluster import RayGroups
        executor = RayGroups(ray_address, workers, runs_dir, logs_dir, RUN_ENV)
    else:
        executor = LocalGroups(runs_dir, logs_dir, python)
    tracker = Progress(len(configs), len(done), sum(c.n_iter for c in todo), out)
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=len(groups) if ray_address else workers)
    previous_handlers = _sigterm_as_interrupt()
    finished = threading.Event()
    monitor = threading.Thread(target=tracker.report_every, args=(PROGRESS_INTERVAL_S, finished, executor.running),
                               daemon=True)
    monitor.start()
    try:
        futures = {pool.submit(executor.run, index, group): group for index, group in enumerate(groups)}
        for future in concurrent.futures.as_completed(futures):
            group = futures[future]
            index, rc, seconds = future.result()
            if rc is None:
                continue  # cancelled: the study is stopping
            for config in group:
                name = run_id(config)
                ok = rc == 0 and RunFolder(runs_dir / name).status() == COMPLETED
                (result.ran if ok else result.failed).append(name)
                what = (f"final {_final_words(runs_dir / name)}" if ok else
                        f"FAILED (group exit {rc}; log {executor.log_path(index)}: "
                        f"{_last_line(executor.log_path(index))})")
                tracker.run_done(name, config.n_iter, what)
            tracker.group_done(index, len(group), seconds, executor.running())
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM
        result.interrupted = True
        out("study: stopping the running groups (Ctrl-C again kills them)")
        executor.stop()
        while True:
            try:
                pool.shutdown(wait=True, cancel_futures=True)
                break
            except KeyboardInterrupt:
                executor.kill()
        out(f"study interrupted: {len(result.ran)} runs finished this time; run the same command to resume")
    finally:
        finished.set()
        pool.shutdown(wait=True, cancel_futures=True)
        executor.close()
        if previous_handlers is not None:
            signal.signal(signal.SIGTERM, previous_handlers[0])
            signal.signal(signal.SIGINT, previous_handlers[1])
    result.elapsed_s = tracker.elapsed()
    if not result.interrupted:
        out(f"study {study_dir}: {len(result.ran)} ran, {len(result.skipped)} skipped (completed before), "
            f"{len(result.failed)} failed, in {format_duration(result.elapsed_s)}")
    return result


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


def _sigterm_as_interrupt():
    """Make SIGTERM stop a study like Ctrl-C (the runs live in sessions of their own and would outlive it), and
    make sure the runs can be stopped with SIGINT: a process started in the background by a non-interactive shell
    has SIGINT ignored, and an ignored signal stays ignored in every child, so musel-run would never see the
    SIGINT passed on to it. Python's own handler instead (handlers are reset to the default in a child).
    Returns the previous (SIGTERM, SIGINT) handlers, or None off the main thread (where none can be set)."""
    if threading.current_thread() is not threading.main_thread():
        return None

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    previous_int = signal.getsignal(signal.SIGINT)
    if previous_int == signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    return signal.signal(signal.SIGTERM, interrupt), previous_int


PROGRESS_LINE = re.compile(r"lockstep group of \d+: iteration (\d+)/(\d+)")


def last_progress(log: Path) -> tuple[int, int] | None:
    """(iteration, n_iter) of the last progress line a group wrote (musel_ros.run.lockstep), if any yet."""
    try:
        with open(log, "rb") as f:
            f.seek(max(0, f.seek(0, os.SEEK_END) - 4096))
            tail = f.read().decode(errors="replace")
    except OSError:
        return None
    found = PROGRESS_LINE.findall(tail)
    return (int(found[-1][0]), int(found[-1][1])) if found else None


def _final_words(run_dir: Path) -> str:
    """The run's final test RMSE in words, as its summary.yaml says it (musel_ros.units.rmse_text)."""
    return str((RunFolder(run_dir).summary() or {}).get("final", "RMSE not recorded"))


def _last_line(log: Path) -> str:
    try:
        lines = [line for line in log.read_text().splitlines() if line.strip()]
        return lines[-1][:200] if lines else "empty log"
    except OSError:
        return "no log"
