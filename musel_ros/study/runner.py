"""Running a study: every run is its own `python -m musel_ros.orchestrator --in-process` process (exactly
`musel-run --in-process`), `workers` at a time, into ``<study>/runs/<task>-<strategy>-s<seed>/``; its output goes
to ``<study>/logs/<run id>.log``.

Each run process gets one torch/BLAS thread (``OMP_NUM_THREADS=1``): with the default two threads on this 2-core
machine, busy processes oversubscribe the cores: measured, a training round took ~270 ms instead of 2.5 ms and a
100-iteration run 48 s instead of 4.8 s. The thread count also changes the last bits of the results (another RMSE
after 100 iterations), so every run of a study uses the same one. Resumable: a run whose folder holds summary.yaml
with ``completed: true`` (and the same run settings) is skipped, any other folder of a planned run is removed and
the run starts again. Every test grid is simulated (or found in the cache) before the first worker starts, so two
workers never simulate it twice.
"""
from __future__ import annotations

import concurrent.futures
import dataclasses
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Iterable

import yaml

from musel_ros.run.config import RunConfig
from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.settings import to_dict
from musel_ros.study import StudyError
from musel_ros.study.estimate import estimate_study_s, format_duration
from musel_ros.study.aggregate import RUNS_DIR
from musel_ros.study.presets import Preset, run_id
from musel_ros.world import test_grid as test_grids

LOGS_DIR, STUDY_FILE = "logs", "study.yaml"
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


def check_finished(run_dir: Path, config: RunConfig) -> None:
    """StudyError when a finished run was made with other settings than this study asks for."""
    recorded = _recorded_run(run_dir)
    recorded.setdefault("settings", [])  # runs recorded before settings existed ran with none
    recorded.pop("grid_workers", None)
    expected = run_record(config)
    diff = [f"{k}={recorded.get(k)!r} (study: {v!r})" for k, v in expected.items() if recorded.get(k) != v]
    if diff:
        raise StudyError(f"{run_dir} was run with {', '.join(diff)}; use another --study-dir or remove it")


def musel_run_command(config: RunConfig, runs_dir: Path, python: str = sys.executable) -> list[str]:
    """`musel-run --in-process` for one run, with every run setting spelled out."""
    command = [python, "-m", "musel_ros.orchestrator", "--in-process", "--runs-dir", str(runs_dir),
               "--run-id", run_id(config), "--no-progress"]
    for field in dataclasses.fields(RunConfig):
        value = getattr(config, field.name)
        flag = "--" + field.name.replace("_", "-")
        if isinstance(value, tuple):
            if value:
                command += [flag, *map(str, value)]
        else:
            command += [flag, str(value)]
    return command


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
        world = config.world_config()
        shape = tuple(config.grid) or test_grids.PAPER_GRID_SHAPES[config.task]
        path = test_grids.grid_path(world, shape)
        if path in seen:
            continue
        seen.add(path)
        cached = path.exists()
        # A grid of a few chunks is quicker in this process than through a pool of freshly spawned workers.
        small = len(world.task_space().grid(shape)) <= 4 * test_grids.CHUNK_ROWS
        grid = test_grids.load_or_create(world, shape, workers=1 if small else workers, progress=progress)
        pushes += 0 if cached else len(grid.inputs)
    return pushes


def grid_pushes_needed(configs: Iterable[RunConfig]) -> int:
    """Pushes still to simulate for the test grids of these runs (0 when all are cached)."""
    needed = {}
    for config in configs:
        world = config.world_config()
        shape = tuple(config.grid) or test_grids.PAPER_GRID_SHAPES[config.task]
        path = test_grids.grid_path(world, shape)
        if not path.exists():
            needed[path] = len(world.task_space().grid(shape))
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
              python: str = sys.executable, progress: bool = True, dry_run: bool = False) -> StudyResult:
    """Run every planned run that is not completed yet, `workers` at a time (see the module docstring)."""
    if workers < 1:
        raise StudyError(f"workers must be at least 1, got {workers}")
    study_dir = Path(study_dir)
    configs, done, todo = plan_study(study_dir, preset)
    result = StudyResult([run_id(c) for c in configs], skipped=[run_id(c) for c in done])
    estimate = estimate_study_s(todo, workers, grid_pushes_needed(todo))
    out(f"study {study_dir} (preset {preset.name}): {len(configs)} runs, {len(done)} completed before, "
        f"{len(todo)} to run with {workers} workers, estimated {format_duration(estimate)}")
    if dry_run or not todo:
        return result
    runs_dir, logs_dir = (study_dir / RUNS_DIR).resolve(), (study_dir / LOGS_DIR).resolve()
    runs_dir.mkdir(parents=True, exist_ok=True)
    logs_dir.mkdir(parents=True, exist_ok=True)
    (study_dir / STUDY_FILE).write_text(yaml.safe_dump(
        {"preset": preset.to_dict(), "workers": workers, "started": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
         "runs": result.planned}, sort_keys=False))
    for config in todo:  # an unfinished folder: musel-run would otherwise pick a new name beside it
        shutil.rmtree(runs_dir / run_id(config), ignore_errors=True)
    try:
        prepare_grids(todo, workers, progress)
    except KeyboardInterrupt:
        result.interrupted = True
        out("study interrupted while simulating a test grid (nothing cached from it); run the same command again")
        return result

    started = time.monotonic()
    env = {**os.environ, **RUN_ENV}
    lock, stopping, processes = threading.Lock(), threading.Event(), {}
    iterations_total = sum(c.n_iter for c in todo)
    counters = {"finished": len(done), "iterations": 0}

    def execute(config: RunConfig) -> tuple[RunConfig, int, float]:
        if stopping.is_set():
            return config, -1, 0.0
        t0 = time.monotonic()
        with open(logs_dir / f"{run_id(config)}.log", "w") as log:
            # A session of its own: Ctrl-C reaches only this process, which passes one SIGINT on to each run.
            proc = subprocess.Popen(musel_run_command(config, runs_dir, python), stdout=log,
                                    stderr=subprocess.STDOUT, env=env, start_new_session=True)
            with lock:
                processes[run_id(config)] = proc
            rc = proc.wait()
            with lock:
                processes.pop(run_id(config), None)
        return config, rc, time.monotonic() - t0

    def signal_all(signum):
        with lock:
            for proc in processes.values():
                proc.send_signal(signum)

    pool = concurrent.futures.ThreadPoolExecutor(max_workers=workers)
    previous_handlers = _sigterm_as_interrupt()
    try:
        futures = [pool.submit(execute, config) for config in todo]
        for future in concurrent.futures.as_completed(futures):
            config, rc, seconds = future.result()
            if rc == -1:
                continue
            name = run_id(config)
            counters["finished"] += 1
            counters["iterations"] += config.n_iter
            elapsed = time.monotonic() - started
            remaining = iterations_total - counters["iterations"]
            eta = elapsed / counters["iterations"] * remaining
            status = RunFolder(runs_dir / name).status()
            if rc == 0 and status == COMPLETED:
                result.ran.append(name)
                what = f"done in {seconds:.0f} s, final RMSE {1e3 * _final_rmse(runs_dir / name):.2f} mm"
            else:
                result.failed.append(name)
                what = f"FAILED (exit {rc}; log {logs_dir / (name + '.log')}: {_last_line(logs_dir, name)})"
            out(f"[{counters['finished']}/{len(configs)}] {name} {what} | elapsed {format_duration(elapsed)}, "
                f"ETA {format_duration(eta)}")
    except KeyboardInterrupt:  # Ctrl-C or SIGTERM
        result.interrupted = True
        stopping.set()
        signal_all(signal.SIGINT)  # musel-run stops after the current step and closes its log
        out("study: stopping the running runs (Ctrl-C again kills them)")
        while True:
            try:
                pool.shutdown(wait=True, cancel_futures=True)
                break
            except KeyboardInterrupt:
                signal_all(signal.SIGKILL)
        out(f"study interrupted: {len(result.ran)} runs finished this time; run the same command to resume")
    finally:
        pool.shutdown(wait=True, cancel_futures=True)
        if previous_handlers is not None:
            signal.signal(signal.SIGTERM, previous_handlers[0])
            signal.signal(signal.SIGINT, previous_handlers[1])
    result.elapsed_s = time.monotonic() - started
    if not result.interrupted:
        out(f"study {study_dir}: {len(result.ran)} ran, {len(result.skipped)} skipped (completed before), "
            f"{len(result.failed)} failed, in {format_duration(result.elapsed_s)}")
    return result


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


def _final_rmse(run_dir: Path) -> float:
    summary = RunFolder(run_dir).summary() or {}
    try:
        return float(summary["final_rmse"])
    except (KeyError, TypeError, ValueError):
        return float("nan")


def _last_line(logs_dir: Path, name: str) -> str:
    try:
        lines = [line for line in (logs_dir / f"{name}.log").read_text().splitlines() if line.strip()]
        return lines[-1][:200] if lines else "empty log"
    except OSError:
        return "no log"
