"""Experiment studies (paper Sec. 4): many isolated runs of Algorithm 1, their aggregate, and the paper's figures.

ROS-free logic behind `scripts/study.py` (docs/STUDIES.md):

* **Presets** (`PRESETS`): which tasks x strategies x seeds to run, for how many iterations, on which test grid.
  `customize` overrides any of it (the CLI's --tasks --strategies --seeds --n-iter --eval-every --grid).
* **Running** (`run_study`): every run is its own `python -m musel_ros.orchestrator --in-process` process (exactly
  `musel-run --in-process`), `workers` at a time, into ``<study>/runs/<task>-<strategy>-s<seed>/``; its output goes
  to ``<study>/logs/<run id>.log``. Each run process gets one torch/BLAS thread (``OMP_NUM_THREADS=1``): with the
  default two threads on this 2-core machine, busy processes oversubscribe the cores: measured, a training round
  took ~270 ms instead of 2.5 ms and a 100-iteration run 48 s instead of 4.8 s. The thread count also changes the
  last bits of the results (another RMSE after 100 iterations), so every run of a study uses the same one. Resumable: a run whose folder holds summary.yaml with ``completed: true`` (and the same run
  settings) is skipped, any other folder of a planned run is removed and the run starts again. Every test grid is
  simulated (or found in the cache) before the first worker starts, so two workers never simulate it twice.
* **Aggregation** (`aggregate`): ``summary.csv`` (test RMSE mean, SEM, std per task x strategy x checkpoint
  iteration, with n_seeds) and ``auc.csv`` (RMSE-AUC per task x strategy: trapezoid area under RMSE [m] vs
  iteration over each run's checkpoints, mean and SEM over seeds). SEM = sample std (ddof=1) / sqrt(n), NaN for
  n = 1. Only completed runs count.
* **Figures** (`make_figures`): RMSE curves (Fig. 3 left/right, Fig. 5), sampling histograms (Fig. 4), boundary
  counts (Table 1) and LP profiles (Fig. 2), each PNG with the CSV of its numbers next to it.

Boundary band (`boundary_distance`, `BOUNDARY_BAND_M`): an initial position is *at the boundary* when it lies
within 0.06 m (two sphere radii) of an edge of the allowed region: the region polygon's edges (each a fixed
clearance, push distance + pusher radius + 10 mm = 0.092 m, inside a wall, see docs/SIMULATION.md) and, in
two_sphere, the circle of the keep-out disk around the second sphere. The boundary count at iteration c is the
number of samples selected in iterations 1..c whose position is in the band (mean and SEM over seeds); a uniform
sampler's expectation, c x k x (band area / region area), is given with it (the area fraction is estimated from
200 000 uniform samples of the task space, seed 0).

LP profiles (`LP_PROFILE_REGIONS`): regions of the 7 x 7 x 7 LP grid over (alpha, pos_x, pos_y), indexed
(alpha bin, x bin, y bin). Both use the middle alpha bin (|alpha| < 60/7 = 8.57 deg, as the paper's Fig. 2), so the
push points along +x: the *boundary* region is the last x bin (next to the far end wall that such a push drives
the sphere into) in the middle y bin, (3, 6, 3); the *centre* region is the middle bin of every axis, (3, 3, 3).
"""
from __future__ import annotations

import concurrent.futures
import csv
import dataclasses
import math
import os
import shutil
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Callable, Iterable, Sequence

import numpy as np
import yaml

from musel_ros.selection import STRATEGIES
from musel_ros.settings import from_dict, to_dict
from musel_ros.world import TASKS, WorldConfig

if TYPE_CHECKING:  # the loop imports torch: only `run` needs it, so aggregate and figures start fast
    from musel_ros.loop import RunConfig

RUNS_DIR, LOGS_DIR, FIGURES_DIR = "runs", "logs", "figures"
STUDY_FILE, SUMMARY_CSV, AUC_CSV = "study.yaml", "summary.csv", "auc.csv"
RUN_ENV = {"OMP_NUM_THREADS": "1", "MKL_NUM_THREADS": "1", "OPENBLAS_NUM_THREADS": "1"}

# Figure panels (paper Sec. 4.2-4.3).
SINGLE_MEASURE = ("random", "sigma", "lp", "md", "musel")          # Fig. 3 left
ABLATIONS = ("musel-no-sigma", "musel-no-lp", "musel-no-md", "musel")  # Fig. 3 right
TWO_SPHERE_COMPARISON = ("random", "md", "musel")                    # Fig. 5
HISTOGRAM_STRATEGIES = ("random", "musel")                           # Fig. 4
BOUNDARY_STRATEGIES = ("random", "md", "musel")                      # Table 1 (random as the reference)
HISTOGRAM_BINS = 50
LP_BINS_PER_AXIS = 7
BOUNDARY_BAND_M = 0.06      # two sphere radii
BOUNDARY_STEP = 500         # boundary counts at 500, 1000, ..., n_iter
BAND_FRACTION_SAMPLES = 200_000
LP_PROFILE_STRATEGY = "lp"
LP_PROFILE_REGIONS = {"boundary": (3, 6, 3), "centre": (3, 3, 3)}
COLORS = {"musel": "black", "random": "tab:gray", "sigma": "tab:red", "lp": "tab:green", "md": "tab:blue",
          "musel-no-sigma": "tab:orange", "musel-no-lp": "tab:purple", "musel-no-md": "tab:cyan"}

# Cost model of one in-process run (seconds), measured on this 2-core machine with one thread per run
# (docs/STUDIES.md): a 100-iteration run (4.7 s of loop: ~34 ms push, ~6 ms select/log/eval, training
# 2.4e-5 s per sample up to m_train = 2000 samples, 45 ms beyond), checked against a 1000-iteration run
# (measured 49.6 s of loop + 3.7 s start, model 51 s + 4 s), and two runs side by side under the usual background
# load took 1.37x as long as one alone.
COST_PUSH_S = {"one_sphere": 0.034, "two_sphere": 0.036}
COST_STEP_S = 0.006
COST_TRAIN_PER_SAMPLE_S = 2.4e-5
COST_TRAIN_CAP_SAMPLES = 2000
COST_START_S = 4.0
COST_CONTENTION = 1.37


class StudyError(Exception):
    """Bad input or a study folder that cannot be used; the CLI prints it as one line."""


# --------------------------------------------------------------------------------------------------------------------
# Presets


@dataclass(frozen=True)
class Preset:
    """What a study runs: plan[task][strategy] = number of seeds (seeds 0..n-1), shared run settings.

    grid: test-grid points per axis (alpha x y) for every task; () = the paper's grid of each task.
    """

    name: str
    plan: dict
    n_iter: int
    eval_every: int
    grid: tuple[int, ...] = ()
    lp_log_every: int = 10
    description: str = ""

    def runs(self) -> list[RunConfig]:
        """One RunConfig per run, in plan order (tasks, then strategies, then seeds)."""
        configs = []
        for task, strategies in self.plan.items():
            for strategy, n_seeds in strategies.items():
                for seed in range(n_seeds):
                    configs.append(run_config(self, task, strategy, seed))
        return configs

    def to_dict(self) -> dict:
        return {"name": self.name, "description": self.description, "n_iter": self.n_iter,
                "eval_every": self.eval_every, "grid": list(self.grid), "lp_log_every": self.lp_log_every,
                "plan": {t: dict(s) for t, s in self.plan.items()}}


def run_config(preset: Preset, task: str, strategy: str, seed: int) -> RunConfig:
    from musel_ros.loop import RunConfig

    try:
        return RunConfig(task=task, strategy=strategy, seed=seed, n_iter=preset.n_iter,
                         eval_every=preset.eval_every, grid=tuple(preset.grid), grid_workers=1,
                         lp_log_every=preset.lp_log_every)
    except ValueError as exc:
        raise StudyError(str(exc)) from None


def run_id(config: RunConfig) -> str:
    return f"{config.task}-{config.strategy}-s{config.seed}"


def preset_paper() -> Preset:
    """The paper's study (Sec. 4.1): both tasks, all eight strategies, 10 seeds, 3000 iterations, paper grids.

    160 runs. Estimate on this 2-core machine with 2 workers (cost model above): ~300 s a run side by side, about
    6.8 h in all, plus ~3 min per paper test grid that is not cached yet.
    """
    return Preset("paper", {task: {s: 10 for s in STRATEGIES} for task in TASKS}, n_iter=3000, eval_every=100,
                  description=_first_line(preset_paper))


def preset_quick() -> Preset:
    """The paper's comparisons in under an hour on this 2-core machine: 1000 iterations, eval every 50, paper grids.

    one_sphere: random, md, musel x 5 seeds; sigma, lp, musel-no-sigma, musel-no-lp, musel-no-md x 3 seeds.
    two_sphere: random, md, musel x 5 seeds. 45 runs.

    Budget, with 2 workers (cost model above). Measured with OMP_NUM_THREADS=1: a 100-iteration one_sphere run
    took 4.7 s of loop (push 34 ms, training 2-3 ms, selection 4 ms an iteration) + 3.7 s start, alone on one core;
    a round's training time grows with the samples (25.6 ms at 1000, 45 ms from 2000 on, measured per round); a
    1000-iteration run took 53 s alone (model: 56 s); two runs side by side each took 1.37x as long as one alone.
    So ~77 s per one_sphere run and ~80 s per two_sphere run side by side: 45 runs / 2 workers = ~29 min, plus
    ~3 min for the two_sphere paper grid (6900 pushes) when it is not cached (and ~3.5 min more for the one_sphere
    grid, 9000 pushes): ~33 min, ~36 min with no grid cached. `study.py run --preset quick --dry-run` prints the
    estimate for what is left to run.
    """
    core = ("random", "md", "musel")
    others = ("sigma", "lp", "musel-no-sigma", "musel-no-lp", "musel-no-md")
    one = {s: 5 for s in core}
    one.update({s: 3 for s in others})
    plan = {"one_sphere": {s: one[s] for s in STRATEGIES}, "two_sphere": {s: 5 for s in core}}
    return Preset("quick", plan, n_iter=1000, eval_every=50, description=_first_line(preset_quick))


PRESETS: dict[str, Callable[[], Preset]] = {"quick": preset_quick, "paper": preset_paper}


def _first_line(fn) -> str:
    return fn.__doc__.strip().splitlines()[0]


def get_preset(name: str) -> Preset:
    try:
        return PRESETS[name]()
    except KeyError:
        raise StudyError(f"unknown preset {name!r}; valid: {', '.join(PRESETS)}") from None


def customize(preset: Preset, tasks: Sequence[str] | None = None, strategies: Sequence[str] | None = None,
              seeds: int | None = None, n_iter: int | None = None, eval_every: int | None = None,
              grid: Sequence[int] | None = None, lp_log_every: int | None = None) -> Preset:
    """The preset with overrides. tasks: run only these (a task not in the preset needs strategies); strategies:
    every task runs exactly these (seeds as in the preset for that task and strategy, else its largest count);
    seeds: every (task, strategy) runs seeds 0..seeds-1; the rest replace the shared settings."""
    for task in tasks or ():
        if task not in TASKS:
            raise StudyError(f"unknown task {task!r}; valid: {', '.join(TASKS)}")
    for strategy in strategies or ():
        if strategy not in STRATEGIES:
            raise StudyError(f"unknown strategy {strategy!r}; valid: {', '.join(STRATEGIES)}")
    if seeds is not None and seeds < 1:
        raise StudyError(f"seeds must be at least 1, got {seeds}")
    default_seeds = max((n for s in preset.plan.values() for n in s.values()), default=1)
    plan = {}
    for task in (tasks or list(preset.plan)):
        base = preset.plan.get(task)
        if base is None and not strategies:
            raise StudyError(f"task {task} is not in preset {preset.name}: name its strategies with --strategies")
        base = base or {}
        chosen = {s: base.get(s, default_seeds) for s in strategies} if strategies else dict(base)
        if seeds is not None:
            chosen = {s: seeds for s in chosen}
        plan[task] = chosen
    changed = dataclasses.replace(
        preset, plan=plan,
        n_iter=preset.n_iter if n_iter is None else n_iter,
        eval_every=preset.eval_every if eval_every is None else eval_every,
        grid=preset.grid if grid is None else tuple(grid),
        lp_log_every=preset.lp_log_every if lp_log_every is None else lp_log_every)
    if changed.n_iter < 1:
        raise StudyError(f"n_iter must be at least 1, got {changed.n_iter}")
    changed.runs()  # validates every run's settings
    return changed


# --------------------------------------------------------------------------------------------------------------------
# Time estimate


def estimate_run_s(config: RunConfig) -> float:
    """Wall time of one run alone on one core (cost model above)."""
    n = np.arange(config.m_init, config.m_init + config.n_iter * config.k, config.k, dtype=float)
    train = COST_TRAIN_PER_SAMPLE_S * np.minimum(n, COST_TRAIN_CAP_SAMPLES).sum()
    per_iteration = COST_PUSH_S.get(config.task, 0.036) * config.k + COST_STEP_S
    return COST_START_S + config.n_iter * per_iteration + float(train)


def estimate_study_s(configs: Sequence[RunConfig], workers: int, grid_pushes: int = 0) -> float:
    """Wall time of runs on `workers` processes (longest first onto the least busy worker) plus grid pushes."""
    contention = COST_CONTENTION if workers > 1 else 1.0
    busy = [0.0] * max(1, workers)
    for cost in sorted((estimate_run_s(c) for c in configs), reverse=True):
        busy[busy.index(min(busy))] += cost * contention
    grid_s = grid_pushes * COST_PUSH_S["two_sphere"] * contention / max(1, workers)
    return max(busy) + grid_s


def format_duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    hours, rest = divmod(seconds, 3600)
    return f"{hours}:{rest // 60:02d}:{rest % 60:02d}" if hours else f"{rest // 60}:{rest % 60:02d}"


# --------------------------------------------------------------------------------------------------------------------
# Running


def run_record(config: RunConfig) -> dict:
    """The run settings a finished run must match to be reused (grid_workers does not change results)."""
    record = to_dict(config)
    record.pop("grid_workers")
    return record


def run_status(run_dir: Path) -> str:
    """'missing', 'completed' (summary.yaml says completed: true) or 'unfinished'."""
    if not run_dir.exists():
        return "missing"
    try:
        summary = yaml.safe_load((run_dir / "summary.yaml").read_text())
    except (OSError, yaml.YAMLError):
        return "unfinished"
    return "completed" if isinstance(summary, dict) and summary.get("completed") is True else "unfinished"


def _recorded_run(run_dir: Path) -> dict:
    try:
        record = yaml.safe_load((run_dir / "config.yaml").read_text())
        return dict(record["run"])
    except (OSError, yaml.YAMLError, KeyError, TypeError) as exc:
        raise StudyError(f"{run_dir}: unreadable config.yaml ({type(exc).__name__})") from None


def check_finished(run_dir: Path, config: RunConfig) -> None:
    """StudyError when a finished run was made with other settings than this study asks for."""
    recorded = _recorded_run(run_dir)
    recorded.pop("grid_workers", None)
    expected = run_record(config)
    diff = [f"{k}={recorded.get(k)!r} (study: {v!r})" for k, v in expected.items() if recorded.get(k) != v]
    if diff:
        raise StudyError(f"{run_dir} was run with {', '.join(diff)}; use another --study-dir or remove it")


def musel_run_command(config: RunConfig, runs_dir: Path, python: str = sys.executable) -> list[str]:
    """`musel-run --in-process` for one run, with every run setting spelled out."""
    from musel_ros.loop import RunConfig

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
    from musel_ros import grid as test_grids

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
    from musel_ros import grid as test_grids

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
        if run_status(run_dir) == "completed":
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
            status = run_status(runs_dir / name)
            if rc == 0 and status == "completed":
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
    try:
        return float(yaml.safe_load((run_dir / "summary.yaml").read_text())["final_rmse"])
    except Exception:
        return float("nan")


def _last_line(logs_dir: Path, name: str) -> str:
    try:
        lines = [line for line in (logs_dir / f"{name}.log").read_text().splitlines() if line.strip()]
        return lines[-1][:200] if lines else "empty log"
    except OSError:
        return "no log"


# --------------------------------------------------------------------------------------------------------------------
# Run discovery and aggregation


@dataclass(frozen=True)
class RunInfo:
    """A completed run of a study folder."""

    run_id: str
    path: Path
    task: str
    strategy: str
    seed: int
    n_iter: int
    k: int
    world: dict

    def world_config(self) -> WorldConfig:
        return from_dict(WorldConfig, self.world)

    def metrics(self) -> tuple[np.ndarray, np.ndarray]:
        """(iterations, rmse [m]) of metrics.csv."""
        return read_metrics(self.path / "metrics.csv")


def require_study(study_dir: Path) -> Path:
    study_dir = Path(study_dir)
    if not (study_dir / RUNS_DIR).is_dir():
        raise StudyError(f"no study at {study_dir} (no {RUNS_DIR}/ folder in it)")
    return study_dir


def discover_runs(study_dir: Path) -> tuple[list[RunInfo], list[str]]:
    """(completed runs sorted by task, strategy, seed; names of run folders that are not completed)."""
    study_dir = require_study(study_dir)
    runs, unfinished = [], []
    for path in sorted(p for p in (study_dir / RUNS_DIR).iterdir() if p.is_dir()):
        if run_status(path) != "completed":
            unfinished.append(path.name)
            continue
        try:
            record = yaml.safe_load((path / "config.yaml").read_text())
            run = record["run"]
            runs.append(RunInfo(path.name, path, run["task"], run["strategy"], int(run["seed"]), int(run["n_iter"]),
                                int(run.get("k", 1)), record.get("world") or to_dict(WorldConfig(task=run["task"]))))
        except (OSError, yaml.YAMLError, KeyError, TypeError):
            unfinished.append(path.name)
    order = {name: i for i, name in enumerate(STRATEGIES)}
    runs.sort(key=lambda r: (TASKS.index(r.task) if r.task in TASKS else 99, order.get(r.strategy, 99), r.seed))
    return runs, unfinished


def read_metrics(path: Path) -> tuple[np.ndarray, np.ndarray]:
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return (np.array([int(r["iteration"]) for r in rows], dtype=int),
            np.array([float(r["rmse"]) for r in rows], dtype=float))


def mean_sem(values: Sequence[float]) -> tuple[float, float, float]:
    """(mean, SEM, std) with the sample std (ddof=1); SEM and std are NaN for a single value."""
    values = np.asarray(values, dtype=float)
    if len(values) == 0:
        return math.nan, math.nan, math.nan
    if len(values) == 1:
        return float(values[0]), math.nan, math.nan
    std = float(np.std(values, ddof=1))
    return float(np.mean(values)), std / math.sqrt(len(values)), std


def rmse_auc(iterations: np.ndarray, rmse: np.ndarray) -> float:
    """Trapezoid area under RMSE [m] vs iteration over the run's checkpoints [m x iterations]."""
    return float(np.trapezoid(rmse, iterations)) if len(rmse) > 1 else 0.0


def _groups(runs: Sequence[RunInfo]) -> dict[tuple[str, str], list[RunInfo]]:
    groups: dict[tuple[str, str], list[RunInfo]] = {}
    for run in runs:
        groups.setdefault((run.task, run.strategy), []).append(run)
    return groups


SUMMARY_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "rmse_mean", "rmse_sem", "rmse_std")
AUC_COLUMNS = ("task", "strategy", "n_seeds", "iteration_first", "iteration_last", "auc_mean", "auc_sem", "auc_std")


def summarize(runs: Sequence[RunInfo]) -> tuple[list[dict], list[dict]]:
    """(summary rows, AUC rows) with SUMMARY_COLUMNS and AUC_COLUMNS; RMSE in m, AUC in m x iterations."""
    summary, aucs = [], []
    for (task, strategy), group in _groups(runs).items():
        per_iteration: dict[int, list[float]] = {}
        areas, firsts, lasts = [], [], []
        for run in group:
            iterations, rmse = run.metrics()
            for i, value in zip(iterations, rmse):
                per_iteration.setdefault(int(i), []).append(float(value))
            areas.append(rmse_auc(iterations, rmse))
            firsts.append(int(iterations[0]) if len(iterations) else 0)
            lasts.append(int(iterations[-1]) if len(iterations) else 0)
        for iteration in sorted(per_iteration):
            mean, sem, std = mean_sem(per_iteration[iteration])
            summary.append({"task": task, "strategy": strategy, "iteration": iteration,
                            "n_seeds": len(per_iteration[iteration]), "rmse_mean": mean, "rmse_sem": sem,
                            "rmse_std": std})
        mean, sem, std = mean_sem(areas)
        aucs.append({"task": task, "strategy": strategy, "n_seeds": len(group), "iteration_first": min(firsts),
                     "iteration_last": max(lasts), "auc_mean": mean, "auc_sem": sem, "auc_std": std})
    return summary, aucs


def write_csv(path: Path, rows: Sequence[dict], columns: Sequence[str]) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(columns))
        writer.writeheader()
        for row in rows:
            writer.writerow({c: row[c] for c in columns})
    return path


def aggregate(study_dir: Path, out: Callable[[str], None] = print) -> tuple[Path, Path]:
    """Write summary.csv and auc.csv of a study folder; returns their paths."""
    study_dir = require_study(study_dir)
    runs, unfinished = discover_runs(study_dir)
    if not runs:
        raise StudyError(f"no completed runs in {study_dir / RUNS_DIR}")
    if unfinished:
        out(f"aggregate: {len(unfinished)} run folders not completed, left out: {', '.join(unfinished)}")
    summary, aucs = summarize(runs)
    paths = (write_csv(study_dir / SUMMARY_CSV, summary, SUMMARY_COLUMNS),
             write_csv(study_dir / AUC_CSV, aucs, AUC_COLUMNS))
    out(f"aggregate: {len(runs)} runs in {len(aucs)} task x strategy groups -> {paths[0]}, {paths[1]}")
    return paths


# --------------------------------------------------------------------------------------------------------------------
# Boundary band, sampling histograms, LP profiles


def boundary_distance(task_space, xy: np.ndarray) -> np.ndarray:
    """N x 2 positions -> distance [m] to the nearest edge of the allowed region: the polygon's edges (segments)
    and the circles of the keep-out disks."""
    xy = np.asarray(xy, dtype=float).reshape(-1, 2)
    a = task_space.polygon
    b = np.roll(a, -1, axis=0)
    ab = b - a                                                           # V x 2
    t = np.einsum("nvk,vk->nv", xy[:, None, :] - a[None], ab) / np.einsum("vk,vk->v", ab, ab)
    foot = a[None] + np.clip(t, 0.0, 1.0)[..., None] * ab[None]          # N x V x 2
    distance = np.linalg.norm(xy[:, None, :] - foot, axis=-1).min(axis=1)
    for cx, cy, radius in task_space.excluded_disks:
        distance = np.minimum(distance, np.abs(np.hypot(xy[:, 0] - cx, xy[:, 1] - cy) - radius))
    return distance


def in_boundary_band(task_space, xy: np.ndarray, band: float = BOUNDARY_BAND_M) -> np.ndarray:
    return boundary_distance(task_space, xy) <= band


def band_fraction(task_space, band: float = BOUNDARY_BAND_M, samples: int = BAND_FRACTION_SAMPLES) -> float:
    """Share of the allowed region (by area) within the boundary band: a uniform sampler's expected share."""
    xy = task_space.sample(samples, np.random.default_rng(0))[:, 1:]
    return float(np.mean(in_boundary_band(task_space, xy, band)))


def selected_positions(run: RunInfo) -> tuple[np.ndarray, np.ndarray]:
    """(iterations, N x 2 initial positions) of the samples selected in iterations >= 1 of a run."""
    from musel_ros.mcap_log import EXPERIENCE_TOPIC, experiences_table, read_log

    rows = [r for r in experiences_table(read_log(run.path / "experiences.mcap", topics=[EXPERIENCE_TOPIC]))
            if r["iteration"] >= 1]
    return (np.array([r["iteration"] for r in rows], dtype=int),
            np.array([[r["pos_x"], r["pos_y"]] for r in rows], dtype=float).reshape(-1, 2))


def boundary_checkpoints(n_iter: int, step: int = BOUNDARY_STEP) -> list[int]:
    """step, 2 step, ..., up to n_iter, and n_iter itself (alone when n_iter < step)."""
    points = list(range(step, n_iter + 1, step))
    return points if points and points[-1] == n_iter else points + [n_iter]


BOUNDARY_COLUMNS = ("task", "strategy", "iteration", "n_seeds", "count_mean", "count_sem", "uniform_expected",
                    "band_m")


def boundary_counts(runs: Sequence[RunInfo], strategies: Sequence[str] = BOUNDARY_STRATEGIES,
                    band: float = BOUNDARY_BAND_M, step: int = BOUNDARY_STEP) -> list[dict]:
    """Rows (BOUNDARY_COLUMNS): selected samples in the boundary band up to each checkpoint, per task x strategy."""
    rows = []
    fractions: dict[str, float] = {}
    for (task, strategy), group in _groups(runs).items():
        if strategy not in strategies:
            continue
        space = group[0].world_config().task_space()
        if task not in fractions:
            fractions[task] = band_fraction(space, band)
        n_iter = min(r.n_iter for r in group)
        per_seed = []
        for run in group:
            iterations, xy = selected_positions(run)
            inside = in_boundary_band(space, xy, band)
            per_seed.append([int(np.sum(inside & (iterations <= c))) for c in boundary_checkpoints(n_iter, step)])
        for j, c in enumerate(boundary_checkpoints(n_iter, step)):
            mean, sem, _ = mean_sem([counts[j] for counts in per_seed])
            rows.append({"task": task, "strategy": strategy, "iteration": c, "n_seeds": len(group),
                         "count_mean": mean, "count_sem": sem,
                         "uniform_expected": c * group[0].k * fractions[task], "band_m": band})
    return rows


def sampling_histogram(runs: Sequence[RunInfo], bins: int = HISTOGRAM_BINS) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(H, x_edges, y_edges): positions selected in iterations >= 1, pooled over runs, bins x bins over the
    region's bounding box, normalized to sum 1 (H[i, j]: x bin i, y bin j)."""
    space = runs[0].world_config().task_space()
    x0, x1, y0, y1 = space.bounds
    xy = np.concatenate([selected_positions(run)[1] for run in runs])
    counts, x_edges, y_edges = np.histogram2d(xy[:, 0], xy[:, 1], bins=bins, range=[[x0, x1], [y0, y1]])
    return counts / max(counts.sum(), 1), x_edges, y_edges


def lp_region_bounds(task_space, region: tuple[int, int, int], bins: int = LP_BINS_PER_AXIS) -> np.ndarray:
    """3 x 2 (low, high) of one LP region over raw (alpha [rad], x [m], y [m])."""
    lower, upper = task_space.lower, task_space.upper
    width = (upper - lower) / bins
    return np.array([[lower[a] + region[a] * width[a], lower[a] + (region[a] + 1) * width[a]] for a in range(3)])


LP_PROFILE_COLUMNS = ("region", "alpha_bin", "x_bin", "y_bin", "seed", "iteration", "learning_progress")


def lp_profiles(runs: Sequence[RunInfo], regions: dict = LP_PROFILE_REGIONS) -> list[dict]:
    """Rows (LP_PROFILE_COLUMNS): LP of each region in every /musel/learning_progress snapshot of each run."""
    from musel_ros.mcap_log import LEARNING_PROGRESS_TOPIC, read_log

    rows = []
    for run in runs:
        for msg in read_log(run.path / "experiences.mcap", topics=[LEARNING_PROGRESS_TOPIC]).on(
                LEARNING_PROGRESS_TOPIC):
            bins = tuple(int(b) for b in msg.bins)
            values = np.asarray(msg.learning_progress, dtype=float)
            for name, region in regions.items():
                rows.append({"region": name, "alpha_bin": region[0], "x_bin": region[1], "y_bin": region[2],
                             "seed": run.seed, "iteration": int(msg.iteration),
                             "learning_progress": float(values[np.ravel_multi_index(region, bins)])})
    return rows


# --------------------------------------------------------------------------------------------------------------------
# Figures


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _rmse_panel(study_dir: Path, summary: list[dict], task: str, strategies: Sequence[str], stem: str, title: str,
                out) -> Path | None:
    present = [s for s in strategies if any(r["task"] == task and r["strategy"] == s for r in summary)]
    missing = [s for s in strategies if s not in present]
    if not present:
        out(f"figures: {stem} skipped: no {task} runs of {', '.join(strategies)}")
        return None
    if missing:
        out(f"figures: {stem}: {', '.join(missing)} missing on {task}, plotted without")
    plt = _pyplot()
    rows = [dict(r, rmse_mean_mm=1e3 * r["rmse_mean"], rmse_sem_mm=1e3 * r["rmse_sem"])
            for s in present for r in summary if r["task"] == task and r["strategy"] == s]
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    for s in present:
        mine = [r for r in rows if r["strategy"] == s]
        n = max(r["n_seeds"] for r in mine)
        sem = np.nan_to_num([r["rmse_sem_mm"] for r in mine])
        ax.errorbar([r["iteration"] for r in mine], [r["rmse_mean_mm"] for r in mine], yerr=sem, label=f"{s} (n={n})",
                    color=COLORS.get(s), marker="o", ms=2.5, lw=1.2, capsize=2, elinewidth=0.8)
    ax.set_xlabel("iteration")
    ax.set_ylabel("test RMSE [mm] (mean ± SEM over seeds)")
    ax.set_title(title, fontsize=10)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, ("task", "strategy", "iteration", "n_seeds", "rmse_mean_mm",
                                               "rmse_sem_mm"))
    return path


def _histogram_figure(study_dir: Path, runs: Sequence[RunInfo], out) -> Path | None:
    task, stem = "one_sphere", "sampling_histogram_one_sphere"
    groups = {s: [r for r in runs if r.task == task and r.strategy == s] for s in HISTOGRAM_STRATEGIES}
    missing = [s for s, g in groups.items() if not g]
    if missing:
        out(f"figures: {stem} skipped: no {task} runs of {', '.join(missing)}")
        return None
    from matplotlib.colors import LogNorm

    plt = _pyplot()
    space = groups[HISTOGRAM_STRATEGIES[0]][0].world_config().task_space()
    histograms = {s: sampling_histogram(g) for s, g in groups.items()}
    positive = np.concatenate([h[0][h[0] > 0] for h in histograms.values()])
    norm = LogNorm(vmin=positive.min(), vmax=positive.max())
    cmap = plt.get_cmap("viridis").with_extremes(bad="black")
    x0, x1, y0, y1 = space.bounds
    fig, axes = plt.subplots(1, len(groups), figsize=(5.2 * len(groups), 5.0), squeeze=False)
    rows = []
    for ax, (s, (h, xe, ye)) in zip(axes[0], histograms.items()):
        image = ax.pcolormesh(xe, ye, np.ma.masked_equal(h, 0).T, norm=norm, cmap=cmap, shading="flat")
        for x in np.linspace(x0, x1, LP_BINS_PER_AXIS + 1):
            ax.axvline(x, color="white", lw=0.8)
        for y in np.linspace(y0, y1, LP_BINS_PER_AXIS + 1):
            ax.axhline(y, color="white", lw=0.8)
        polygon = np.vstack([space.polygon, space.polygon[:1]])
        ax.plot(polygon[:, 0], polygon[:, 1], color="tab:red", lw=1.0, ls="--")
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal")
        ax.set_xlabel("pos_x [m]")
        ax.set_ylabel("pos_y [m]")
        ax.set_title(f"{s}: {len(groups[s])} seeds, iterations >= 1", fontsize=10)
        for i in range(len(xe) - 1):
            for j in range(len(ye) - 1):
                rows.append({"strategy": s, "x_low": xe[i], "x_high": xe[i + 1], "y_low": ye[j], "y_high": ye[j + 1],
                             "fraction": h[i, j]})
    fig.colorbar(image, ax=axes[0].tolist(), shrink=0.8, label="share of selected samples (log)")
    fig.suptitle(f"{task}: sampling histogram {HISTOGRAM_BINS}x{HISTOGRAM_BINS}; white: LP regions "
                 f"({LP_BINS_PER_AXIS} per axis); red dashed: allowed region", fontsize=9)
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, ("strategy", "x_low", "x_high", "y_low", "y_high", "fraction"))
    return path


def _boundary_figure(study_dir: Path, runs: Sequence[RunInfo], out, band: float = BOUNDARY_BAND_M) -> Path | None:
    stem = "boundary_counts"
    rows = boundary_counts(runs, band=band)
    if not rows:
        out(f"figures: {stem} skipped: no runs of {', '.join(BOUNDARY_STRATEGIES)}")
        return None
    plt = _pyplot()
    tasks = [t for t in TASKS if any(r["task"] == t for r in rows)]
    fig, axes = plt.subplots(1, len(tasks), figsize=(6.0 * len(tasks), 4.0), squeeze=False)
    for ax, task in zip(axes[0], tasks):
        mine = [r for r in rows if r["task"] == task]
        checkpoints = sorted({r["iteration"] for r in mine})
        strategies = [s for s in BOUNDARY_STRATEGIES if any(r["strategy"] == s for r in mine)]
        width = 0.8 / len(strategies)
        x = np.arange(len(checkpoints))
        for j, s in enumerate(strategies):
            by = {r["iteration"]: r for r in mine if r["strategy"] == s}
            missing = {"count_mean": math.nan, "count_sem": math.nan}
            ax.bar(x + (j - (len(strategies) - 1) / 2) * width,
                   [by.get(c, missing)["count_mean"] for c in checkpoints], width,
                   yerr=np.nan_to_num([by.get(c, missing)["count_sem"] for c in checkpoints]), capsize=2,
                   color=COLORS.get(s), label=f"{s} (n={max(r['n_seeds'] for r in by.values())})")
        uniform = {r["iteration"]: r["uniform_expected"] for r in mine}
        ax.plot(x, [uniform[c] for c in checkpoints], "k_", ms=18, mew=1.5, label="uniform expectation")
        ax.set_xticks(x, [str(c) for c in checkpoints])
        ax.set_xlabel("iteration")
        ax.set_ylabel(f"selected samples within {1e3 * band:.0f} mm of the region edge")
        ax.set_title(task, fontsize=10)
        ax.grid(alpha=0.3, axis="y")
        ax.legend(fontsize=8)
    fig.tight_layout()
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, BOUNDARY_COLUMNS)
    return path


def _lp_figure(study_dir: Path, runs: Sequence[RunInfo], out) -> Path | None:
    task, stem = "one_sphere", "lp_profiles_one_sphere"
    group = [r for r in runs if r.task == task and r.strategy == LP_PROFILE_STRATEGY]
    if not group:
        out(f"figures: {stem} skipped: no {task} runs of {LP_PROFILE_STRATEGY}")
        return None
    rows = lp_profiles(group)
    if not rows:
        out(f"figures: {stem} skipped: the {LP_PROFILE_STRATEGY} runs logged no LP snapshots")
        return None
    plt = _pyplot()
    space = group[0].world_config().task_space()
    fig, axes = plt.subplots(1, 2, figsize=(12.0, 4.4))
    seeds = sorted({r["seed"] for r in rows})
    for color, (name, region) in zip(("tab:blue", "tab:orange", "tab:green", "tab:red"), LP_PROFILE_REGIONS.items()):
        b = lp_region_bounds(space, region)
        label = (f"{name} {region}: alpha [{math.degrees(b[0, 0]):.1f}, {math.degrees(b[0, 1]):.1f}] deg, "
                 f"x [{b[1, 0]:.3f}, {b[1, 1]:.3f}), y [{b[2, 0]:.3f}, {b[2, 1]:.3f}) m")
        series = {}
        for seed in seeds:
            mine = [r for r in rows if r["region"] == name and r["seed"] == seed]
            series[seed] = {r["iteration"]: r["learning_progress"] for r in mine}
        common = sorted(set.intersection(*(set(v) for v in series.values())))
        for ax in axes:
            for values in series.values():
                ax.plot(list(values), list(values.values()), color=color, lw=0.6, alpha=0.45)
            ax.plot(common, [np.mean([v[i] for v in series.values()]) for i in common], color=color, lw=2.0,
                    label=label)
    axes[1].set_yscale("log")
    for ax, scale in zip(axes, ("linear", "log")):
        ax.set_xlabel("iteration (training round of the snapshot)")
        ax.set_ylabel(f"learning progress LP ({scale} scale)")
        ax.grid(alpha=0.3)
    axes[0].legend(fontsize=7)
    fig.suptitle(f"{task}, strategy {LP_PROFILE_STRATEGY}: LP of two regions, thin lines one per seed "
                 f"({len(group)}), thick their mean", fontsize=9)
    fig.tight_layout()
    path = study_dir / FIGURES_DIR / f"{stem}.png"
    fig.savefig(path, dpi=130)
    plt.close(fig)
    write_csv(path.with_suffix(".csv"), rows, LP_PROFILE_COLUMNS)
    return path


def make_figures(study_dir: Path, out: Callable[[str], None] = print, band: float = BOUNDARY_BAND_M) -> list[Path]:
    """Every figure the study's runs allow, into <study>/figures/ (PNG + CSV each); returns the PNG paths.

    band: width [m] of the boundary band of the boundary counts."""
    if not band > 0:
        raise StudyError(f"the boundary band must be positive, got {band}")
    study_dir = require_study(study_dir)
    runs, unfinished = discover_runs(study_dir)
    if not runs:
        raise StudyError(f"no completed runs in {study_dir / RUNS_DIR}")
    if unfinished:
        out(f"figures: {len(unfinished)} run folders not completed, left out: {', '.join(unfinished)}")
    (study_dir / FIGURES_DIR).mkdir(parents=True, exist_ok=True)
    summary, _ = summarize(runs)
    made = [
        _rmse_panel(study_dir, summary, "one_sphere", SINGLE_MEASURE, "rmse_one_sphere_single",
                    "one sphere: single-measure strategies vs MUSEL (Fig. 3 left)", out),
        _rmse_panel(study_dir, summary, "one_sphere", ABLATIONS, "rmse_one_sphere_ablations",
                    "one sphere: MUSEL ablations (Fig. 3 right)", out),
        _rmse_panel(study_dir, summary, "two_sphere", TWO_SPHERE_COMPARISON, "rmse_two_sphere",
                    "two spheres: MUSEL vs MD and random (Fig. 5)", out),
        _histogram_figure(study_dir, runs, out),
        _boundary_figure(study_dir, runs, out, band),
        _lp_figure(study_dir, runs, out),
    ]
    made = [p for p in made if p is not None]
    out(f"figures: {len(made)} figures in {study_dir / FIGURES_DIR}: {', '.join(p.name for p in made)}")
    return made
