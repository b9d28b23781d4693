"""Run records (musel_ros.records) <-> musel_msgs messages and viewer markers, for the MCAP log and the live topics."""
from __future__ import annotations

import numpy as np
from rclpy.serialization import serialize_message

from musel_msgs.msg import Evaluation, Experience, LearningProgressSnapshot, TrainingStatus
from musel_ros.names import (EVALUATION_TOPIC, EXPERIENCE_TOPIC, LEARNING_PROGRESS_TOPIC, LP_MARKERS_TOPIC,
                             MARKERS_TOPIC, SCENE_TOPIC, TRAINING_STATUS_TOPIC)
from musel_ros.records import (EvaluationRecord, ExperienceRecord, IterationRecord, LearningProgressRecord,
                               SceneRecord, TrainingRecord)
from musel_ros.ros import markers
from musel_ros.ros.node_support import flat
from musel_ros.run.writer import Encoded


def to_message(record) -> Encoded:
    """(topic, message) of a run record: the topic it is published and logged on."""
    if isinstance(record, ExperienceRecord):
        return Encoded(EXPERIENCE_TOPIC, Experience(
            iteration=record.iteration, strategy=record.strategy, input_raw=np.asarray(record.input_raw),
            input_encoded=np.asarray(record.input_encoded), effect=np.asarray(record.effect), sigma=record.sigma,
            min_distance=record.min_distance, learning_progress=record.learning_progress,
            utility=record.utility, settled=record.settled, train_time=record.train_time,
            select_time=record.select_time, push_time=record.push_time, failed=record.failed,
            failure=record.failure, attempt=record.attempt, predicted=np.asarray(record.predicted, dtype=float)))
    if isinstance(record, EvaluationRecord):
        return Encoded(EVALUATION_TOPIC, Evaluation(iteration=record.iteration, n_train=record.n_train,
                                                    n_test=record.n_test, rmse=record.rmse,
                                                    rmse_per_output=np.asarray(record.rmse_per_output),
                                                    nrmse=record.nrmse,
                                                    nll=record.nll, within_1_sigma=record.within_1_sigma,
                                                    within_2_sigma=record.within_2_sigma,
                                                    sigma_error_spearman=record.sigma_error_spearman,
                                                    measure=record.measure, holdout_rmse=record.holdout_rmse,
                                                    prequential_rmse=record.prequential_rmse,
                                                    n_prequential=record.n_prequential, max_sigma=record.max_sigma,
                                                    prediction_change=record.prediction_change))
    if isinstance(record, TrainingRecord):
        return Encoded(TRAINING_STATUS_TOPIC, TrainingStatus(
            round=record.round, n_samples=record.n_samples, samples_trained=record.samples_trained,
            loss=record.loss, wall_time=record.wall_time, incident=record.incident, family=record.family,
            choice=record.choice))
    if isinstance(record, LearningProgressRecord):
        return Encoded(LEARNING_PROGRESS_TOPIC, LearningProgressSnapshot(
            iteration=record.round, bins=list(record.bins), learning_progress=flat(record.learning_progress),
            mean_error=flat(record.mean_error), history_length=[int(n) for n in record.history_length]))
    raise TypeError(f"no message for {type(record).__name__}")


def from_training_status(msg: TrainingStatus) -> TrainingRecord:
    return TrainingRecord(msg.round, msg.n_samples, msg.samples_trained, msg.loss, msg.wall_time, msg.incident,
                          getattr(msg, "family", ""), getattr(msg, "choice", ""))  # absent in older logs


def from_snapshot_message(msg: LearningProgressSnapshot) -> LearningProgressRecord:
    return LearningProgressRecord(msg.iteration, tuple(msg.bins), np.asarray(msg.learning_progress),
                                  np.asarray(msg.mean_error), np.asarray(msg.history_length))


def to_messages(record, scene: SceneRecord | None, stamp_ns: int) -> list[Encoded]:
    """Every (topic, message) of a run record: its musel_msgs message and/or its viewer markers
    (musel_ros.ros.markers), stamped stamp_ns. Markers need the run's scene; without one there are none."""
    header = markers.header_at(stamp_ns)
    if isinstance(record, SceneRecord):
        return [Encoded(SCENE_TOPIC, markers.scene_markers(record, header))]
    if isinstance(record, IterationRecord):
        return [Encoded(MARKERS_TOPIC, markers.iteration_markers(record, scene, header))] if scene else []
    encoded = [to_message(record)]
    if isinstance(record, LearningProgressRecord) and scene is not None:
        encoded.append(Encoded(LP_MARKERS_TOPIC, markers.learning_progress_markers(record, scene, header)))
    return encoded


class RecordCodec:
    """The run writer's codec (musel_ros.run.writer.Codec): records to messages, messages to CDR."""

    encode = staticmethod(to_messages)
    serialize = staticmethod(serialize_message)
