"""RunWriter: the loop's sink. Every record goes into the run's MCAP log (and onto its live topics, where the
backend has live topics) as its messages and viewer markers, every evaluation into metrics.csv; closing writes the
folder's rosbag2 metadata.yaml and draws rmse.png.

Records become ROS messages through a codec the caller passes (musel_ros.ros.convert.RecordCodec), so this module
needs no ROS. The first SceneRecord the writer receives (musel_ros.run.execute sends one first) is the scene
that every later record's markers are drawn in."""
from __future__ import annotations

import time
from typing import Any, Callable, NamedTuple, Protocol

from musel_ros.log.reader import dimension_names
from musel_ros.log.writer import McapWriter
from musel_ros.names import SCENE_TOPIC
from musel_ros.records import EvaluationRecord, ExperienceRecord, LearningProgressRecord, SceneRecord, TrainingRecord
from musel_ros.run.folder import RunFolder
from musel_ros.task import TaskSpace
from musel_ros.task.units import headline
from musel_ros.world.config import WorldConfig


class Encoded(NamedTuple):
    topic: str
    message: Any


class Codec(Protocol):
    def encode(self, record, scene: SceneRecord | None, stamp_ns: int) -> list[Encoded]: ...  # a record's messages
    def serialize(self, message) -> bytes: ...     # CDR bytes of a ROS message


LATCHED = {SCENE_TOPIC: {"durability": "transient_local", "depth": 1}}  # offered QoS of topics sent once


class RunWriter:
    """Args:
        folder: the run folder.  record: the run's configuration (the log's run_config metadata).
        codec: records -> messages -> CDR.  lp_log_every: log every n-th LP snapshot (by training round).
        resumed: continue the folder: the log goes to the next segment, metrics.csv is appended to."""

    def __init__(self, folder: RunFolder, record: dict, codec: Codec, lp_log_every: int = 1, resumed: bool = False):
        self.folder, self.codec, self.started = folder, codec, time.monotonic()
        # A record without its task's space (written by hand, or before runs recorded it) is a push task's.
        self.task_space = TaskSpace.from_description(record["task_space"]) if record.get("task_space") else \
            WorldConfig().task_space()
        if resumed:
            folder.reindex()  # a killed segment gets its summary back before the next one starts
        self.log = McapWriter(folder.next_log_segment(), record, serialize=codec.serialize, qos=LATCHED)
        if resumed:
            self.evaluations: list[EvaluationRecord] = folder.evaluations()
        else:
            self.evaluations = []
            folder.start_metrics(dimension_names(record)[1])
        self.publish: Callable[[str, Any], None] | None = None  # set by a backend with live topics
        self.experiences = 0  # learned: the executions that did not fail
        self.failed = 0       # executions that failed (logged, not learned; musel_ros.run.failures)
        self.lp_log_every = lp_log_every
        self.scene: SceneRecord | None = None
        self.observers: list[Callable[[Any], None]] = []  # called with every record once it is written
        self.serving, self.last_choice = "", ""  # the model that served the last round; auto's last decision

    def __call__(self, record):
        if isinstance(record, Encoded):  # a message of the graph's own (its nodes' /diagnostics): logged as it
            if not self.log.closed:      # came, while the log is open (they arrive until the run's node is gone)
                self.log.write(record.topic, record.message)
            return
        if isinstance(record, LearningProgressRecord) and record.round % self.lp_log_every:
            return
        if isinstance(record, SceneRecord) and self.scene is None:
            self.scene = record
        stamp = time.time_ns()
        for topic, message in self.codec.encode(record, self.scene, stamp):
            self.log.write(topic, message, stamp)
            if self.publish is not None:
                self.publish(topic, message)
        if isinstance(record, ExperienceRecord):
            self.failed += record.failed
            self.experiences += not record.failed
        if isinstance(record, TrainingRecord):
            self.serving = record.family or self.serving
            self.last_choice = record.choice or self.last_choice
        if isinstance(record, EvaluationRecord):
            self.evaluations.append(record)
            self.folder.append_metrics(record, time.monotonic() - self.started)
            self.log.flush()
        for observer in self.observers:
            observer(record)

    def close(self):
        self.log.close()
        self.folder.reindex()
        if self.evaluations:
            plot_rmse(self.evaluations, self.folder.name, self.folder.rmse_plot, self.task_space)


MEASURE_LABELS = {"grid": "test", "holdout": "held-out", "prequential": "prequential"}  # musel_ros.run.measures


def plot_rmse(evaluations: list[EvaluationRecord], title: str, path, space: TaskSpace) -> None:
    """The RMSE of the run's measure (test grid, held-out set or prequential error) vs iteration: in the effects'
    unit (metres as mm), or units-free for mixed units (musel_ros.task.units).
    Drawn on a bare Figure (Agg by the file's suffix): no pyplot, whose import and global state every run would pay
    for (matplotlib's "Embedding in a web application server")."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6, 4))
    ax = fig.subplots()
    values = [headline(space, e.rmse, e.nrmse) for e in evaluations]
    ax.plot([e.iteration for e in evaluations], [v for v, _ in values], "o-")
    ax.set_xlabel("iteration")
    ax.set_ylabel(f"{MEASURE_LABELS.get(evaluations[-1].measure, evaluations[-1].measure)} {values[0][1]}")
    ax.set_title(title, fontsize=9)
    ax.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
