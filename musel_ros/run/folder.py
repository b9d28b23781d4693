"""RunFolder: the one owner of a run folder's layout. Nothing else knows the file names inside it.

    <run>/config.yaml                 the full resolved configuration, written before the first push
    <run>/config-resumed-<J>.yaml     the configuration of each resume after iteration J
    <run>/experiences.mcap            the log (musel_ros.log), then experiences-2.mcap, ... one segment per resume
    <run>/metrics.csv                 test RMSE per evaluation
    <run>/rmse.png                    RMSE vs. iteration
    <run>/summary.yaml                experiences, final RMSE, completed or not
    <run>/model.pt                    the model the run learned, as at its end or its last stop (a checkpoint)
    <run>/holdout.npz                 a run's held-out set, when it has one (musel_ros.run.measures)
    <run>/metadata.yaml               rosbag2's description of the segments: the folder is a bag (musel_ros.log.bag)

The run's *record* is the small part (configuration, summary, metrics, some kB): what a study aggregates, kept in
git when the logs (tens of MB) cannot be (`copy_record`).

A resumed segment starts over at the iteration after the last complete one of the log before it, so reading a run
means reading every segment and letting later ones supersede the unfinished tail of earlier ones (`experiences`).
"""
from __future__ import annotations

import csv
import re
import shutil
import time
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from musel_ros.log import bag
from musel_ros.log.reader import experiences_table, read_log
from musel_ros.names import EXPERIENCE_TOPIC
from musel_ros.records import EvaluationRecord

LOG_STEM = "experiences"
CONFIG, SUMMARY, METRICS, RMSE_PLOT, MODEL = "config.yaml", "summary.yaml", "metrics.csv", "rmse.png", "model.pt"
HOLDOUT = "holdout.npz"
NRMSE = "nrmse"  # absent from the metrics of runs made before it was recorded
QUALITY_COLUMNS = ("nll", "within_1_sigma", "within_2_sigma", "sigma_error_spearman")  # absent from the metrics of
# runs made before they were recorded, like the measure's columns (musel_ros.run.measures: a run of before measured
# by its test grid, NaN for the rest)
MEASURE = "measure"
SIGNAL_COLUMNS = ("holdout_rmse", "prequential_rmse", "n_prequential", "max_sigma", "prediction_change")


def metrics_columns(effects: tuple[str, ...] = ("dx", "dy")) -> tuple[str, ...]:
    """The header of metrics.csv: the RMSE overall, per effect dimension (rmse_<name>, in its unit) and units-free
    (nrmse, musel_ros.task.units), then the rest."""
    return ("iteration", "n_train", "n_test", "rmse", *(f"rmse_{name}" for name in effects), NRMSE, "elapsed_s",
            *QUALITY_COLUMNS, MEASURE, *SIGNAL_COLUMNS)
MISSING, COMPLETED, UNFINISHED = "missing", "completed", "unfinished"


class RunFolder:
    """The files of one run folder (see the module docstring)."""

    def __init__(self, path: str | Path):
        self.path = Path(path)

    @classmethod
    def create(cls, runs_dir: Path, run_id: str) -> RunFolder:
        """A new, empty folder runs_dir/run_id (with -2, -3, ... appended while the name is taken)."""
        path, n = Path(runs_dir) / run_id, 1
        while path.exists():
            n += 1
            path = Path(runs_dir) / f"{run_id}-{n}"
        path.mkdir(parents=True)
        return cls(path)

    @property
    def name(self) -> str:
        return self.path.name

    @property
    def rmse_plot(self) -> Path:
        return self.path / RMSE_PLOT

    @property
    def holdout_path(self) -> Path:
        return self.path / HOLDOUT

    @property
    def model_path(self) -> Path:
        """The learned model's checkpoint (musel_ros.model.checkpoints), written at the run's end and each stop."""
        return self.path / MODEL

    # --- configuration and summary ---------------------------------------------------------------------------
    def config(self) -> dict:
        """The recorded configuration; OSError, yaml.YAMLError or ValueError when there is no readable one."""
        record = yaml.safe_load((self.path / CONFIG).read_text())
        if not isinstance(record, dict):
            raise ValueError(f"{self.path / CONFIG} holds no configuration mapping")
        return record

    def has_config(self) -> bool:
        """Whether the run got as far as recording its configuration (a run stopped while it made its held-out set
        did not: it starts again)."""
        return (self.path / CONFIG).exists()

    def write_config(self, record: dict) -> None:
        (self.path / CONFIG).write_text(yaml.safe_dump(record, sort_keys=False))

    def write_resumed_config(self, record: dict, iteration: int) -> None:
        (self.path / f"config-resumed-{iteration}.yaml").write_text(yaml.safe_dump(record))

    def summary(self) -> dict | None:
        """summary.yaml, or None when it is missing or unreadable."""
        try:
            summary = yaml.safe_load((self.path / SUMMARY).read_text())
        except (OSError, yaml.YAMLError):
            return None
        return summary if isinstance(summary, dict) else None

    def write_summary(self, summary: dict) -> None:
        (self.path / SUMMARY).write_text(yaml.safe_dump(summary, sort_keys=False))

    def status(self) -> str:
        """MISSING, COMPLETED (summary.yaml says completed: true) or UNFINISHED."""
        if not self.path.exists():
            return MISSING
        summary = self.summary()
        return COMPLETED if summary is not None and summary.get("completed") is True else UNFINISHED

    def copy_record(self, to: Path) -> RunFolder:
        """The run's record (every config*.yaml, summary.yaml, metrics.csv; no log) copied into the folder `to`,
        which a study reads as a completed run without its log (has_log: False)."""
        to = Path(to)
        to.mkdir(parents=True, exist_ok=True)
        for path in [*sorted(self.path.glob("config*.yaml")), self.path / SUMMARY, self.path / METRICS]:
            if path.exists():
                shutil.copy2(path, to / path.name)
        return RunFolder(to)

    # --- log segments ----------------------------------------------------------------------------------------
    def has_log(self) -> bool:
        """The folder holds the run's log (a record copied by copy_record holds none)."""
        return bool(self.log_segments())

    def log_segments(self) -> list[Path]:
        """The log files of the run in the order they were written."""
        first = self.path / f"{LOG_STEM}.mcap"
        rest = sorted(self.path.glob(f"{LOG_STEM}-*.mcap"), key=lambda p: int(p.stem.rsplit("-", 1)[1]))
        return ([first] if first.exists() else []) + rest

    def next_log_segment(self) -> Path:
        """Where a (resumed) run writes its log next."""
        segments = self.log_segments()
        return self.path / (f"{LOG_STEM}-{len(segments) + 1}.mcap" if segments else f"{LOG_STEM}.mcap")

    def reindex(self) -> list[Path]:
        """metadata.yaml over every segment, so that rosbag2 tools open the folder as a bag; segments a killed run
        left without their summary are repaired first (returned)."""
        return bag.reindex(self.path, self.log_segments())

    def experiences(self) -> list[dict[str, Any]]:
        """Every experience of the run over all its log segments, as musel_ros.log.reader rows; rows of an earlier
        segment from the first iteration of a later one on (an unfinished batch) are superseded."""
        rows: list[dict[str, Any]] = []
        for path in self.log_segments():
            segment = experiences_table(read_log(path, topics=[EXPERIENCE_TOPIC]))
            if segment:
                first = segment[0]["iteration"]
                rows = [r for r in rows if r["iteration"] < first]
            rows.extend(segment)
        return rows

    def messages(self, topic: str) -> list[Any]:
        """The decoded messages of one topic over all log segments, in the order they were written."""
        return [msg for path in self.log_segments() for msg in read_log(path, topics=[topic]).on(topic)]

    # --- metrics ---------------------------------------------------------------------------------------------
    def start_metrics(self, effects: tuple[str, ...] = ("dx", "dy")) -> None:
        """An empty metrics.csv with its header (an RMSE column per effect dimension)."""
        with open(self.path / METRICS, "w", newline="") as f:
            csv.writer(f).writerow(metrics_columns(effects))

    def append_metrics(self, record: EvaluationRecord, elapsed_s: float) -> None:
        with open(self.path / METRICS, "a", newline="") as f:
            csv.writer(f).writerow([record.iteration, record.n_train, record.n_test, record.rmse,
                                    *record.rmse_per_output, record.nrmse, round(elapsed_s, 3),
                                    *(getattr(record, name) for name in QUALITY_COLUMNS), record.measure,
                                    *(getattr(record, name) for name in SIGNAL_COLUMNS)])

    def evaluations(self) -> list[EvaluationRecord]:
        """The evaluations of metrics.csv (empty when there is none)."""
        try:
            with open(self.path / METRICS, newline="") as f:
                rows = list(csv.DictReader(f))
        except FileNotFoundError:
            return []
        per_output = [name for name in (rows[0] if rows else ()) if name.startswith("rmse_")]
        return [EvaluationRecord(int(r["iteration"]), int(r["n_train"]), int(r["n_test"]), float(r["rmse"]),
                                 np.array([float(r[name]) for name in per_output]), float(r.get(NRMSE) or "nan"),
                                 **{name: float(r.get(name) or "nan") for name in QUALITY_COLUMNS},
                                 measure=r.get(MEASURE) or "grid", n_prequential=int(r.get("n_prequential") or 0),
                                 **{name: float(r.get(name) or "nan") for name in SIGNAL_COLUMNS
                                    if name != "n_prequential"}) for r in rows]

    def metrics(self) -> tuple[np.ndarray, np.ndarray]:
        """(iterations, rmse [m]) of metrics.csv."""
        evaluations = self.evaluations()
        return (np.array([e.iteration for e in evaluations], dtype=int),
                np.array([e.rmse for e in evaluations], dtype=float))


UNSAFE = re.compile(r"[^A-Za-z0-9._-]+")  # what a folder name of a run keeps: no separators, colons or spaces


def default_run_id(task_name: str, strategy: str, seed: int) -> str:
    """<time>-<task>-<strategy>-s<seed> from the task's name (never its spec: a path with a colon), every run of
    unsafe characters replaced by one '_'."""
    return f"{time.strftime('%Y%m%d-%H%M%S')}-{safe_name(task_name)}-{UNSAFE.sub('_', strategy)}-s{seed}"


def safe_name(task_name: str) -> str:
    """A task's name as part of a folder name: every run of unsafe characters replaced by one '_'."""
    return UNSAFE.sub("_", task_name).strip("._") or "task"
