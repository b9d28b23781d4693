"""Running a study: its runs go in lockstep groups (musel_ros.study.groups) of up to `group_size` runs that share
task and schedule, `workers` groups at a time on this machine (musel_ros.study.local_pool) or one Ray task per
group on a Ray cluster (musel_ros.study.ray_cluster). Run folders go to ``<study>/runs/<task>-<strategy>-s<seed>/``;
a group's output to ``<study>/logs/group-<n>.log``. What is already done is skipped (musel_ros.study.plan)."""
from __future__ import annotations

import concurrent.futures
import contextlib
import dataclasses
import shutil
import signal
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Callable, Sequence

from musel_ros.run.config import RunConfig
from musel_ros.run.folder import COMPLETED, RunFolder
from musel_ros.study import StudyError
from musel_ros.study.estimate import cost_model, estimate_study_s, format_duration, study_floor
from musel_ros.study.groups import RUN_ENV, form_groups
from musel_ros.study.local_pool import LocalGroups
from musel_ros.study.plan import execution_s, grid_pushes_needed, plan_study, prepare_grids
from musel_ros.study.presets import DEFAULT_GROUP_SIZE, Preset, run_id
from musel_ros.study.progress import PROGRESS_INTERVAL_S, Progress
from musel_ros.study.tables import RUNS_DIR, read_study_file, write_study_file

LOGS_DIR = "logs"


@dataclass
class StudyResult:
    planned: list[str]
    skipped: list[str] = dataclasses.field(default_factory=list)
    ran: list[str] = dataclasses.field(default_factory=list)
    failed: list[str] = dataclasses.field(default_factory=list)
    interrupted: bool = False
    elapsed_s: float = 0.0
    estimated_s: float = 0.0  # what the estimate said before it ran (musel_ros.study.estimate)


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
    grids, executions = grid_pushes_needed(todo), execution_s(todo, cost_model()["execute_cpu_s"])
    estimate = result.estimated_s = estimate_study_s(groups, workers, grids, execute_s=executions)
    floor = study_floor(groups, grids, execute_s=executions)
    where = f"on Ray ({ray_address})" if ray_address else f"with {workers} workers"
    out(f"study {study_dir} (preset {preset.name}): {len(configs)} runs, {len(done)} completed before, "
        f"{len(todo)} to run in {len(groups)} lockstep groups of up to {group_size} {where}, "
        f"estimated {format_duration(estimate)}; its CPU alone takes {format_duration(floor.cpu_s)} on "
        f"{cost_model()['cores']} cores, its executions alone {format_duration(floor.executions_s)}")
    if dry_run or not todo:
        return result
    began = time.monotonic()
    runs_dir, logs_dir = _start_folders(study_dir, preset, todo, result.planned,
                                        {"workers": workers, "group_size": group_size, "ray": ray_address},
                                        estimate)
    try:
        prepare_grids(todo, workers, progress)
    except KeyboardInterrupt:
        result.interrupted = True
        out("study interrupted while simulating a test grid (nothing cached from it); run the same command again")
        return result
    if ray_address:
        from musel_ros.study.ray_cluster import RayGroups  # ray loads only for a study on Ray
        executor = RayGroups(ray_address, workers, runs_dir, logs_dir, RUN_ENV)
    else:
        executor = LocalGroups(runs_dir, logs_dir, python)
    tracker = Progress(len(configs), len(done), sum(c.n_iter for c in todo), out)
    _run_groups(groups, executor, len(groups) if ray_address else workers, tracker, result, runs_dir, out)
    result.elapsed_s = tracker.elapsed()
    wall_s = time.monotonic() - began
    _finish_record(study_dir, result, wall_s)
    if not result.interrupted:  # the wall time as the estimate prices it: test grids included
        out(f"study {study_dir}: {len(result.ran)} ran, {len(result.skipped)} skipped (completed before), "
            f"{len(result.failed)} failed, in {format_duration(wall_s)} (the groups {format_duration(result.elapsed_s)},"
            f" estimated {format_duration(estimate)})")
    return result


def _start_folders(study_dir: Path, preset: Preset, todo: Sequence[RunConfig], planned: list[str],
                   how: dict, estimated_s: float) -> tuple[Path, Path]:
    """(runs/, logs/) of the study, made; study.yaml written (its earlier parts kept); the unfinished folders of
    runs to do removed."""
    runs_dir, logs_dir = (study_dir / RUNS_DIR).resolve(), (study_dir / LOGS_DIR).resolve()
    runs_dir.mkdir(parents=True, exist_ok=True)
    logs_dir.mkdir(parents=True, exist_ok=True)
    part = {"started": time.strftime("%Y-%m-%dT%H:%M:%S%z"), **how, "to_run": len(todo),
            "estimated_s": round(estimated_s, 1)}
    write_study_file(study_dir, {"preset": preset.to_dict(), **how, "runs": planned,
                              "parts": [*read_study_file(study_dir).get("parts", []), part]})
    for config in todo:  # an unfinished folder: musel-run would otherwise pick a new name beside it
        shutil.rmtree(runs_dir / run_id(config), ignore_errors=True)
    return runs_dir, logs_dir


def _finish_record(study_dir: Path, result: StudyResult, elapsed_s: float) -> None:
    """The part of study.yaml this invocation started, completed with its wall time (test grids included) and what
    it ran: a study's timings are its own record (docs/STUDIES.md)."""
    record = read_study_file(study_dir)
    record["parts"][-1].update({"finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"),
                                "elapsed_s": round(elapsed_s, 1), "ran": len(result.ran),
                                "failed": len(result.failed), "interrupted": result.interrupted})
    write_study_file(study_dir, record)


def _run_groups(groups: list[list[RunConfig]], executor, pool_size: int, tracker: Progress, result: StudyResult,
                runs_dir: Path, out: Callable[[str], None]) -> None:
    """Every group through the executor, `pool_size` at a time, with the progress monitor; Ctrl-C or SIGTERM
    stops the running groups (a second Ctrl-C kills them)."""
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=pool_size)
    finished = threading.Event()
    monitor = threading.Thread(target=tracker.report_every, args=(PROGRESS_INTERVAL_S, finished, executor.running),
                               daemon=True)
    monitor.start()
    with _sigterm_as_interrupt():
        try:
            futures = {pool.submit(executor.run, index, group): group for index, group in enumerate(groups)}
            for future in concurrent.futures.as_completed(futures):
                index, rc, seconds = future.result()
                if rc is not None:  # None: cancelled, the study is stopping
                    _group_finished(futures[future], index, rc, seconds, executor, tracker, result, runs_dir)
        except KeyboardInterrupt:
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


def _group_finished(group: Sequence[RunConfig], index: int, rc: int, seconds: float, executor, tracker: Progress,
                    result: StudyResult, runs_dir: Path) -> None:
    """Each run of a finished group counted as ran or failed, with its line."""
    for config in group:
        name = run_id(config)
        ok = rc == 0 and RunFolder(runs_dir / name).status() == COMPLETED
        (result.ran if ok else result.failed).append(name)
        what = (f"final {_final_words(runs_dir / name)}" if ok else
                f"FAILED (group exit {rc}; log {executor.log_path(index)}: {_last_line(executor.log_path(index))})")
        tracker.run_done(name, config.n_iter, what)
    tracker.group_done(index, len(group), seconds, executor.running())


@contextlib.contextmanager
def _sigterm_as_interrupt():
    """Make SIGTERM stop a study like Ctrl-C (the runs live in sessions of their own and would outlive it), and
    make sure the runs can be stopped with SIGINT: a process started in the background by a non-interactive shell
    has SIGINT ignored, and an ignored signal stays ignored in every child, so musel-run would never see the
    SIGINT passed on to it. Python's own handler instead (handlers are reset to the default in a child). The
    previous handlers come back at the end; off the main thread (where none can be set) nothing changes."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return

    def interrupt(signum, frame):
        raise KeyboardInterrupt

    previous_int = signal.getsignal(signal.SIGINT)
    if previous_int == signal.SIG_IGN:
        signal.signal(signal.SIGINT, signal.default_int_handler)
    previous_term = signal.signal(signal.SIGTERM, interrupt)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous_term)
        signal.signal(signal.SIGINT, previous_int)


def _final_words(run_dir: Path) -> str:
    """The run's final test RMSE in words, as its summary.yaml says it (musel_ros.task.units.rmse_text)."""
    return str((RunFolder(run_dir).summary() or {}).get("final", "RMSE not recorded"))


def _last_line(log: Path) -> str:
    try:
        lines = [line for line in log.read_text().splitlines() if line.strip()]
        return lines[-1][:200] if lines else "empty log"
    except OSError:
        return "no log"
