"""One whole run on any Backend: write its folder, run (or resume) Algorithm 1, survive a node that goes away, and
close everything whatever happens. The CLI (musel_ros.orchestrator) only parses options and builds the backend.

Exit statuses: 0 done, 1 failed (one line on stderr, or to RunOptions.report, says why), 130 stopped by Ctrl-C
(the log stays complete).
"""
from __future__ import annotations

import math
import os
import socket
import sys
import uuid
from dataclasses import dataclass
from pathlib import Path
from typing import Callable

import numpy as np

from musel_ros.model.config import ModelConfig
from musel_ros.model.scales import SCALE_SETTINGS, EffectScales, grid_spread
from musel_ros.model.scales import resolve as resolve_scales
from musel_ros.run.backend import Backend, ServiceError
from musel_ros.run.budget import Budget
from musel_ros.run.config import RunConfig
from musel_ros.run.failures import TooManyFailures
from musel_ros.run.folder import RunFolder, default_run_id
from musel_ros.run.loop import measured_text, run_loop
from musel_ros.run.measures import GRID, HOLDOUT, Holdout, Measures, make_holdout
from musel_ros.run.resume import (ReplayMismatch, logged_iterations, logged_rows, rebuild, replay,
                                  with_lost_evaluation)
from musel_ros.run.stopping import NO_RULE, StopRule
from musel_ros.run.writer import Codec, RunWriter
from musel_ros.task import TaskSpace
from musel_ros.task.test_grid import TestGrid

EXIT_DONE, EXIT_FAILED, EXIT_INTERRUPTED = 0, 1, 130
PROGRAM = "musel-run"


@dataclass(frozen=True)
class RunOptions:
    """How a run is carried out, beyond its RunConfig: where it goes, resume, reconnects, progress.

    report: where the run's lines go (default: stderr as `musel-run: ...`). watch: called with the RunWriter once
    it exists (the experiment action follows the run's records through it). client: who runs it, in the lease's
    holder line that a refused run sees. command: what started the run, for config.yaml (default: the process's
    command line)."""

    runs_dir: Path = Path("runs")
    run_id: str | None = None
    resume: Path | None = None
    max_reconnects: int = 3
    reconnect_timeout: float = 120.0
    progress: bool = True
    report: Callable[[str], None] | None = None
    watch: Callable[[RunWriter], None] | None = None
    client: str = PROGRAM
    command: list | None = None


def say(line: str) -> None:
    print(f"{PROGRAM}: {line}", file=sys.stderr)


def execute(backend: Backend, config: RunConfig, grid: TestGrid | None, record: dict, codec: Codec,
            options: RunOptions) -> int:
    """Run (or resume) `config` on `backend` into a run folder; `record` is the configuration to write there; grid:
    the run's test grid, None for a run without one (musel_ros.run.measures). Returns the exit status."""
    report = options.report or say
    if backend.world_hash != record["world_hash"]:
        report(f"error: the backend's world has configuration {backend.world_hash}, this run expects "
            f"{record['world_hash']} (task {config.task}, arm_mode {config.arm_mode}); start sim_node with the "
            "same settings")
        return EXIT_FAILED
    record.update(backend.configuration())
    record["task_space"] = backend.task_space.description()  # what the log's rows mean (musel_ros.log.reader)
    settings = backend.settings()
    mismatch = settings_mismatch(config, settings)
    if mismatch:
        report(f"error: the graph's nodes run {mismatch}; start them with these settings (-p NAME:=VALUE) or "
            "run without the overrides")
        return EXIT_FAILED
    try:
        record["effect_scales"] = effect_scales(backend, grid, settings).record(backend.task_space)
        rule = config.stopping(grid is not None)
    except ValueError as exc:
        report(f"error: {exc}")
        return EXIT_FAILED
    record["stopping"] = rule.describe()
    # The graph's lease first (musel_ros.lease), so that a run refused because another run holds the graph touches
    # nothing: no folder, no call that changes state. A resumed run takes its own lease back with its run_uuid.
    resumed = RunFolder(options.resume) if options.resume is not None else None
    run_uuid = (resumed.config().get("run_uuid") if resumed is not None else None) or uuid.uuid4().hex
    name = resumed.name if resumed is not None else (options.run_id or default_run_id(record["task_name"],
                                                                                        config.strategy, config.seed))
    try:
        backend.acquire(run_uuid, f"{options.client} {name} (pid {os.getpid()} on {socket.gethostname()})")
    except ServiceError as exc:
        report(f"error: {exc}")
        return EXIT_FAILED
    record["run_uuid"] = run_uuid
    # Whatever ends the run, an exception nobody expected too (the context shut down under a node's run), the log
    # is closed and the summary written; until the loop returns, the status is "failed".
    status, folder, writer, budget, measures = EXIT_FAILED, None, None, None, None
    try:
        resumption = None
        if resumed is not None:
            logged = logged_iterations(resumed.experiences(), config)
            if not logged:
                report(f"error: {resumed.path} holds no complete experience to resume from")
                return EXIT_FAILED
            folder = resumed
        else:
            folder = RunFolder.create(options.runs_dir, name)
        measures, holdout = open_measures(backend, config, grid, folder, report)
        if holdout is not None:
            if grid is None:  # the held-out set's spread scales effects of no declared scale
                record["effect_scales"] = effect_scales(backend, holdout.set, settings).record(backend.task_space)
            record["holdout"] = {"points": len(holdout.set.inputs), "executions": holdout.executions}
        record["measure"] = measures.measure
        if resumed is not None:
            resumption = with_lost_evaluation(_replay(backend, config, logged, measures, folder.evaluations(),
                                                      options.progress), config,
                                              {e.iteration for e in folder.evaluations()})
            record["resumed"] = record.pop("started")
            folder.write_resumed_config(record, resumption.iteration)
        else:
            folder.write_config(record)
        writer = RunWriter(folder, record, codec, config.lp_log_every, resumed=resumption is not None)
        if resumption is not None:
            writer.experiences, writer.failed = resumption.experiences, resumption.failures.failures
        if options.watch is not None:
            options.watch(writer)
        backend.attach(writer)
        scene = config.task_ref().scene()
        if scene is not None:
            writer(scene)  # the static world, for viewers (each log segment has it)
        what = f"resumed after iteration {resumption.iteration}" if resumption else f"{config.n_iter} iterations"
        report(f"{record['mode']} run {folder.name}, {what}, {measured_by(measures)}"
               + (f", {rule.describe()}" if rule.name != NO_RULE else ""))
        budget = Budget.of(config, logged_rows(logged) if resumption is not None else (), holdout)
        budget = _run_with_reconnects(backend, config, measures, rule, writer, folder, resumption, budget, holdout,
                                      options, report)
        status = EXIT_DONE
    except KeyboardInterrupt:
        status = EXIT_INTERRUPTED
    except (ServiceError, ReplayMismatch, TooManyFailures, ValueError) as exc:  # one line; the log is closed below
        report(f"error: {exc}")
    finally:
        if writer is not None:
            writer.close()
        if folder is not None and folder.has_config():
            _summarize(folder, writer, status, backend.task_space, ended_by(budget, rule, measures),
                       measures.measure if measures else "")
        if writer is not None:  # after the record: a process told to end may be gone before the model is
            _keep_model(backend, folder, report)
        backend.release()
    return status


def _keep_model(backend: Backend, folder: RunFolder, report: Callable[[str], None]) -> None:
    """The model as the run left it, in the run folder (musel_ros.run.trained_model loads it): written beside and
    renamed, so that a process ended while writing leaves the model before or none, never half a file. A run whose
    graph is gone keeps none, and says so."""
    partial = folder.model_path.with_name(folder.model_path.name + ".partial")
    try:
        backend.save_model(partial)
        os.replace(partial, folder.model_path)
    except (ServiceError, OSError) as exc:
        report(f"the run's model was not kept in {folder.model_path}: {exc}")


def effect_scales(backend: Backend, grid: TestGrid | None, settings: dict) -> EffectScales:
    """The scale of each effect in the run's models (musel_ros.model.scales): the backend is told the test set's
    spread (the grid's, or the held-out set's; none: empty), which its models use for effects of no declared
    scale; the same rules here give the run record."""
    spread = grid_spread(grid.effects) if grid is not None else None
    backend.set_effect_spread(spread if spread is not None else np.zeros(0))
    model = {name: settings[name] for name in SCALE_SETTINGS}
    return resolve_scales(backend.task_space, ModelConfig(**model), spread)


def settings_mismatch(config: RunConfig, effective: dict) -> str:
    """'' when the backend runs every setting the run overrides, else 'NAME=VALUE (run: VALUE), ...'."""
    def plain(value):
        return list(value) if isinstance(value, (list, tuple)) else value
    wrong = [f"{name}={effective.get(name)!r} (run: {value!r})" for name, value in config.overrides().items()
             if plain(effective.get(name)) != plain(value)]
    return ", ".join(wrong)


def open_measures(backend: Backend, config: RunConfig, grid: TestGrid | None, folder: RunFolder,
                  report: Callable[[str], None]) -> tuple[Measures, Holdout | None]:
    """What the run measures by (musel_ros.run.measures), its held-out set made (or read back) in the folder."""
    holdout = None
    if config.holdout:
        if not folder.holdout_path.exists():
            report(f"making the held-out set: {config.holdout} executions, never learned")
        holdout = make_holdout(backend, config, folder.holdout_path)
    return Measures.of(config, backend.task_space, grid, holdout.set if holdout is not None else None), holdout


def measured_by(measures: Measures) -> str:
    """'test grid of 9000 points', 'held-out set of 50 executions', 'the prequential error (no test grid)'."""
    if measures.measure == GRID:
        return f"test grid of {len(measures.test.inputs)} points"
    if measures.measure == HOLDOUT:
        return f"held-out set of {len(measures.test.inputs)} executions (no test grid)"
    return "the prequential error (no test grid, no held-out set)"


def ended_by(budget: Budget | None, rule: StopRule, measures: Measures | None) -> str:
    """What ended the run early, in words: a spent budget or the stopping rule ('' otherwise)."""
    spent = budget.spent() if budget else ""
    return spent or (rule.reason(measures.history) if measures else "")


def _replay(backend, config, logged, measures: Measures, evaluations, progress, timeout=None):
    """The learner's and selector's state rebuilt from the log (resume.replay, or resume.rebuild after an outage
    with a timeout), the measures' state taken up as the log left it."""
    prior = measures.resume(logged_rows(logged), evaluations, max(logged),
                            tuple(d.name for d in backend.task_space.effects))
    stop_set = (prior, measures.stop_inputs) if prior else None
    resumption = replay(backend, config, logged, progress=progress, stop_set=stop_set) if timeout is None else \
        rebuild(backend, config, logged, timeout, progress, stop_set=stop_set)
    if resumption is not None:
        measures.last_stop_mean = resumption.stop_mean
    return resumption


def _run_with_reconnects(backend, config, measures, rule, writer, folder, resumption, budget, holdout, options,
                         report) -> Budget:
    """The loop; a node of the graph that went away is waited for, the state rebuilt from the log, and the loop
    goes on, at most options.max_reconnects times. Returns the budget as the run left it."""
    reconnects = 0
    while True:
        try:
            run_loop(backend, config, measures, writer, progress=options.progress, resume=resumption,
                     budget=budget, rule=rule)
            return budget
        except ServiceError as exc:
            if not exc.unavailable or reconnects >= options.max_reconnects:
                raise
            reconnects += 1
            report(f"{exc}; waiting up to {options.reconnect_timeout:g} s for the graph "
                f"(reconnect {reconnects} of {options.max_reconnects})")
            writer.log.flush()
            logged = logged_iterations(folder.experiences(), config)
            if logged:
                resumption = with_lost_evaluation(
                    _replay(backend, config, logged, measures, writer.evaluations, options.progress,
                            options.reconnect_timeout), config, {e.iteration for e in writer.evaluations})
            else:
                resumption = rebuild(backend, config, logged, options.reconnect_timeout, options.progress)
                measures.resume([], [], 0, ())
            budget = Budget.of(config, logged_rows(logged), holdout)  # spent: what the log holds
            where = f"after iteration {resumption.iteration}" if resumption else "from the start"
            report(f"reconnected, state rebuilt from the log; continuing {where}")


def _summarize(folder: RunFolder, writer: RunWriter | None, status: int, space: TaskSpace, spent: str,
               measure: str) -> None:
    """summary.yaml: the final RMSE of the run's measure (musel_ros.run.measures) over all effects (in their unit,
    where they share one), units-free and per effect with its unit (musel_ros.task.units), and the same in words;
    the model that served the last round and auto's last decision; what ended the run."""
    evaluations = writer.evaluations if writer else []
    n_experiences, n_failed = (writer.experiences, writer.failed) if writer else (0, 0)
    last = evaluations[-1] if evaluations else None
    final = last.rmse if last else math.nan
    words = measured_text(space, last) if last else "RMSE not measured"
    folder.write_summary({"experiences": n_experiences, "failed_executions": n_failed,
                          "completed": status == EXIT_DONE, "measure": measure, "final_rmse": final,
                          "final_nrmse": last.nrmse if last else math.nan,
                          "final_rmse_per_effect": {d.name: {"rmse": float(r), "unit": d.unit} for d, r in
                                                    zip(space.effects, last.rmse_per_output)} if last else {},
                          "final": words, "evaluations": len(evaluations),
                          "model": writer.serving if writer else "",
                          "model_choice": writer.last_choice if writer else "",
                          "ended_by": spent or ("n_iter" if status == EXIT_DONE else "")})
    print(f"{PROGRAM}: {outcome(status, n_experiences, words, n_failed)}; results in {folder.path}")


def outcome(status: int, experiences: int, final: str, failed: int = 0) -> str:
    """A finished run in words: 'done after N experiences (M executions failed), final RMSE X mm' (or stopped,
    failed); final: the test RMSE in words (musel_ros.task.units.rmse_text)."""
    word = "stopped" if status == EXIT_INTERRUPTED else ("failed" if status else "done")
    failures = f" ({failed} execution{'s' * (failed != 1)} failed)" if failed else ""
    return f"{word} after {experiences} experiences{failures}, final {final}"
