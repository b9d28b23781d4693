"""Makes a run folder a rosbag2 bag: its log segments, described by a ``metadata.yaml`` as Jazzy's rosbag2 writes it.

rosbag2 opens a bag through that file, not through the storage files: ``ros2 bag info DIR``, ``ros2 bag play DIR``
and rosbags' ``rosbags.rosbag2.Reader(DIR)`` read it to learn the storage plugin (``mcap``), the files in order,
and each topic's type, serialization format, offered QoS and message count. rosbag2 writes it when a bag closes;
`reindex` does the same for a run folder when its log closes, over every segment (a resumed run has one per
resume; a bag may hold several files, read in the order listed).

A killed run leaves a segment without its MCAP summary, which seeking readers (rosbag2, rosbags) refuse. `repair`
rewrites such a segment as a complete MCAP holding every record that survived (what musel_ros.log.reader recovers
by scanning); `reindex` repairs every such segment before it writes the metadata, the counterpart of
``ros2 bag reindex``.
"""
from __future__ import annotations

import os
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable

import yaml

from musel_ros.log.writer import LIBRARY_NAME

METADATA_FILE = "metadata.yaml"
BAG_VERSION = 9  # rosbag2's metadata version in Jazzy (QoS profiles as a YAML list, enums by name)
ROS_DISTRO = "jazzy"
STORAGE_ID = "mcap"


@dataclass
class Topic:
    name: str
    type: str
    serialization_format: str
    offered_qos_profiles: list
    type_description_hash: str
    message_count: int = 0


@dataclass
class Segment:
    """What the MCAP summary of one complete log file says."""

    path: Path
    message_count: int
    start_ns: int
    end_ns: int
    topics: dict[str, Topic] = field(default_factory=dict)


def read_segment(path: Path) -> Segment:
    """The summary of a complete MCAP file (channels, their schemas and counts, first and last log time)."""
    from mcap.reader import make_reader

    with open(path, "rb") as stream:
        summary = make_reader(stream).get_summary()
    if summary is None or summary.statistics is None:
        raise ValueError(f"{path}: no MCAP summary (a killed run's segment: repair it first)")
    stats = summary.statistics
    topics: dict[str, Topic] = {}
    for channel_id, channel in sorted(summary.channels.items()):
        schema = summary.schemas.get(channel.schema_id)
        qos = yaml.safe_load(channel.metadata.get("offered_qos_profiles", "") or "[]") or []
        topic = topics.setdefault(channel.topic, Topic(channel.topic, schema.name if schema else "",
                                                       channel.message_encoding, qos,
                                                       channel.metadata.get("topic_type_hash", "")))
        topic.message_count += stats.channel_message_counts.get(channel_id, 0)
    return Segment(path, stats.message_count, stats.message_start_time, stats.message_end_time, topics)


def repair(path: Path) -> None:
    """Rewrite a segment that a killed writer left without its summary as a complete MCAP of the same records.

    Every schema, channel, metadata record and message that reading by scanning recovers is copied with its log
    time, publish time and sequence; what follows the first truncated or corrupt record was never readable and
    is dropped. The file is replaced atomically, so an interruption leaves the old one. Returns whether the file
    was rewritten (False: it was complete)."""
    from mcap.records import Channel, Header, Message, Metadata, Schema
    from mcap.stream_reader import StreamReader
    from mcap.writer import Writer

    size = path.stat().st_size
    tmp = path.with_name(path.name + ".repairing")
    with open(path, "rb") as source, open(tmp, "wb") as target:
        writer = Writer(target)
        schemas: dict[int, int] = {}
        channels: dict[int, int] = {}
        started = False
        try:
            for record in StreamReader(source, validate_crcs=True, record_size_limit=max(size, 1)).records:
                if isinstance(record, Header):
                    writer.start(profile=record.profile, library=record.library or LIBRARY_NAME)
                    started = True
                elif isinstance(record, Schema):
                    schemas[record.id] = writer.register_schema(record.name, record.encoding, record.data)
                elif isinstance(record, Channel):
                    channels[record.id] = writer.register_channel(record.topic, record.message_encoding,
                                                                  schemas.get(record.schema_id, 0),
                                                                  dict(record.metadata))
                elif isinstance(record, Metadata):
                    writer.add_metadata(record.name, dict(record.metadata))
                elif isinstance(record, Message) and record.channel_id in channels:
                    writer.add_message(channels[record.channel_id], record.log_time, record.data,
                                       record.publish_time, record.sequence)
        except Exception:  # the truncated or corrupt tail: everything before it is kept
            pass
        if not started:
            writer.start(profile="ros2", library=LIBRARY_NAME)
        writer.finish()
    os.replace(tmp, path)


def metadata(segments: Iterable[Segment]) -> dict:
    """The ``rosbag2_bagfile_information`` of a bag made of these files, as rosbag2 (Jazzy) writes it."""
    segments = list(segments)
    topics: dict[str, Topic] = {}
    for segment in segments:
        for name, topic in segment.topics.items():
            merged = topics.setdefault(name, Topic(topic.name, topic.type, topic.serialization_format,
                                                   topic.offered_qos_profiles, topic.type_description_hash))
            merged.message_count += topic.message_count
    filled = [s for s in segments if s.message_count]
    start = min((s.start_ns for s in filled), default=0)
    end = max((s.end_ns for s in filled), default=0)
    return {"rosbag2_bagfile_information": {
        "version": BAG_VERSION,
        "storage_identifier": STORAGE_ID,
        "duration": {"nanoseconds": end - start},
        "starting_time": {"nanoseconds_since_epoch": start},
        "message_count": sum(s.message_count for s in segments),
        "topics_with_message_count": [
            {"topic_metadata": {"name": t.name, "type": t.type, "serialization_format": t.serialization_format,
                                "offered_qos_profiles": t.offered_qos_profiles,
                                "type_description_hash": t.type_description_hash},
             "message_count": t.message_count} for t in topics.values()],
        "compression_format": "",
        "compression_mode": "",
        "relative_file_paths": [s.path.name for s in segments],
        "files": [{"path": s.path.name,
                   "starting_time": {"nanoseconds_since_epoch": s.start_ns if s.message_count else 0},
                   "duration": {"nanoseconds": s.end_ns - s.start_ns if s.message_count else 0},
                   "message_count": s.message_count} for s in segments],
        "custom_data": {"written_by": LIBRARY_NAME},
        "ros_distro": ROS_DISTRO,
    }}


def reindex(folder: Path, segments: Iterable[Path]) -> list[Path]:
    """Write folder/metadata.yaml (atomically) for these log files, in the order they were written, first repairing
    each that a killed run left without its summary. Returns the repaired ones."""
    described, repaired = [], []
    for path in map(Path, segments):
        try:
            described.append(read_segment(path))
        except Exception:  # no summary, or not one that parses: a killed writer's file
            repair(path)
            repaired.append(path)
            described.append(read_segment(path))
    target = Path(folder) / METADATA_FILE
    tmp = target.with_name(METADATA_FILE + ".tmp")
    tmp.write_text(yaml.safe_dump(metadata(described), sort_keys=False, default_flow_style=False))
    os.replace(tmp, target)
    return repaired
