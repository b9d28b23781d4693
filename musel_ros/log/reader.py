"""Reads a run log, complete or truncated by a killed writer, with neither rclpy nor a ROS environment.

Messages are decoded with mcap_ros2's decoder from the schemas in the file. Topics written under the names of
older versions (musel_ros.names.LEGACY_TOPICS) are read under today's names.
"""
from __future__ import annotations

import dataclasses
import os
from collections import Counter
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, NamedTuple

import yaml

from musel_ros.log.writer import CONFIG_YAML_KEY, RUN_CONFIG_METADATA
from musel_ros.names import EXPERIENCE_TOPIC, LEGACY_TOPICS


class LogError(Exception):
    """A file that cannot be read as an MCAP log at all (missing, unreadable, not MCAP)."""


_MCAP_MAGIC = b"\x89MCAP0\r\n"


class TopicInfo(NamedTuple):
    type: str
    count: int


@dataclasses.dataclass
class LogContents:
    """What `read_log` found. ``messages``: (topic, log_time_ns, decoded message) in file order.

    ``complete``: the file ended with a valid footer and magic (it was closed properly). ``recovered``: it did not,
    and everything up to the first truncated or corrupt record was recovered by scanning (``error`` says where it
    stopped, ``valid_bytes`` how far it got).
    """

    path: Path
    config: dict[str, Any]
    messages: list[tuple[str, int, Any]]
    recovered: bool
    complete: bool
    error: str | None = None
    valid_bytes: int = 0
    file_size: int = 0
    profile: str = ""
    library: str = ""
    metadata: dict[str, dict[str, str]] = dataclasses.field(default_factory=dict)
    channel_types: dict[str, str] = dataclasses.field(default_factory=dict)  # topic -> type, all channels seen
    undecodable: int = 0

    @property
    def topics(self) -> dict[str, TopicInfo]:
        counts = Counter(topic for topic, _, _ in self.messages)
        return {topic: TopicInfo(type_name, counts.get(topic, 0))
                for topic, type_name in sorted(self.channel_types.items())}

    @property
    def start_ns(self) -> int | None:
        return min((t for _, t, _ in self.messages), default=None)

    @property
    def end_ns(self) -> int | None:
        return max((t for _, t, _ in self.messages), default=None)

    def on(self, topic: str) -> list[Any]:
        """The decoded messages of one topic, in file order."""
        return [msg for t, _, msg in self.messages if t == topic]


def _parse_config(metadata: Mapping[str, str]) -> dict[str, Any]:
    text = metadata.get(CONFIG_YAML_KEY)
    if text is None:
        return dict(metadata)
    try:
        config = yaml.safe_load(text)
    except yaml.YAMLError:
        return dict(metadata)
    return config if isinstance(config, dict) else {"value": config}


def _scan(stream, file_size: int) -> Iterator[Any]:
    from mcap.stream_reader import StreamReader

    reader = StreamReader(stream, validate_crcs=True, record_size_limit=max(file_size, 1))
    return iter(reader.records)


def read_log(path: str | os.PathLike, topics: Iterable[str] | None = None) -> LogContents:
    """Read a run log, complete or truncated (killed writer), without ROS.

    Records are scanned from the start with mcap's non-seeking `StreamReader`; reading stops cleanly at the first
    truncated or corrupt record (a chunk is all-or-nothing: its CRC is checked) and returns everything before it.
    Messages are decoded with ``mcap_ros2.decoder.DecoderFactory`` from the schemas in the file; ``topics`` limits
    which are decoded. Raises `LogError` for a missing or unreadable file, or one that is not MCAP (a file holding
    only a prefix of the MCAP magic, e.g. empty, counts as a truncated log and reads as empty).
    """
    from mcap.records import Channel, DataEnd, Footer, Header, Message, Metadata, Schema
    from mcap_ros2.decoder import DecoderFactory

    path = Path(path)
    wanted = None if topics is None else set(topics)
    try:
        file_size = path.stat().st_size
        stream = open(path, "rb")
    except FileNotFoundError:
        raise LogError(f"{path}: no such file") from None
    except IsADirectoryError:
        raise LogError(f"{path}: is a directory") from None
    except OSError as exc:
        raise LogError(f"{path}: cannot open: {exc.strerror or exc}") from None

    contents = LogContents(path=path, config={}, messages=[], recovered=True, complete=False, file_size=file_size)
    with stream:
        head = stream.read(len(_MCAP_MAGIC))
        if head != _MCAP_MAGIC[:len(head)]:
            raise LogError(f"{path}: not an MCAP file (bad magic)")
        if len(head) < len(_MCAP_MAGIC):
            contents.error = f"file ends inside the MCAP magic ({len(head)} bytes)"
            contents.valid_bytes = 0
            return contents
        stream.seek(0)
        factory = DecoderFactory()
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        decoders: dict[int, Any] = {}
        seen_data_end = False
        contents.valid_bytes = len(_MCAP_MAGIC)
        try:
            for record in _scan(stream, file_size):
                if isinstance(record, Message):
                    channel = channels.get(record.channel_id)
                    if channel is None:
                        contents.undecodable += 1
                    elif wanted is None or channel.topic in wanted:
                        try:
                            decoder = decoders.get(channel.id)
                            if decoder is None:
                                decoder = factory.decoder_for(channel.message_encoding,
                                                              schemas.get(channel.schema_id))
                                if decoder is None:
                                    raise ValueError(f"no decoder for channel {channel.topic}")
                                decoders[channel.id] = decoder
                            contents.messages.append((channel.topic, record.log_time, decoder(record.data)))
                        except Exception:
                            contents.undecodable += 1
                elif isinstance(record, Schema):
                    schemas[record.id] = record
                elif isinstance(record, Channel):
                    record.topic = LEGACY_TOPICS.get(record.topic, record.topic)
                    channels[record.id] = record
                    schema = schemas.get(record.schema_id)
                    contents.channel_types.setdefault(record.topic, schema.name if schema else "")
                elif isinstance(record, Metadata):
                    contents.metadata[record.name] = dict(record.metadata)
                elif isinstance(record, Header):
                    contents.profile, contents.library = record.profile, record.library
                elif isinstance(record, DataEnd):
                    seen_data_end = True
                elif isinstance(record, Footer):
                    contents.complete = seen_data_end
                contents.valid_bytes = stream.tell()
        except Exception as exc:  # truncated or corrupt: keep what came before
            from mcap.exceptions import EndOfFile

            if isinstance(exc, EndOfFile):
                contents.error = f"file truncated after byte {contents.valid_bytes} of {file_size}"
            else:
                contents.error = (f"corrupt record after byte {contents.valid_bytes} of {file_size}: "
                                  f"{type(exc).__name__}: {exc}")
            contents.complete = False
        else:
            contents.valid_bytes = stream.tell()  # includes the closing magic, read after the footer
            if not contents.complete:
                contents.error = "no data end / footer record"
        if contents.complete and stream.read(1):
            contents.complete = False
            contents.error = "trailing bytes after the closing magic"
    contents.recovered = not contents.complete
    contents.config = _parse_config(contents.metadata.get(RUN_CONFIG_METADATA, {}))
    return contents


LEGACY_INPUTS, LEGACY_EFFECTS = ("alpha", "pos_x", "pos_y"), ("dx", "dy")  # logs made before the task description
EXPERIENCE_COLUMNS = (  # of the push tasks; another task's rows name its own input and effect dimensions
    "iteration", "strategy", "alpha", "pos_x", "pos_y", "enc0", "enc1", "enc2", "enc3", "effect_dx", "effect_dy",
    "sigma", "min_distance", "learning_progress", "utility", "settled", "train_time", "select_time",
    "push_time", "failed", "failure", "attempt", "predicted_dx", "predicted_dy",
)


def dimension_names(config: Mapping[str, Any]) -> tuple[tuple[str, ...], tuple[str, ...]]:
    """(input names, effect names) of a run from its recorded task_space, or the push tasks' for older logs."""
    space = config.get("task_space") if isinstance(config, Mapping) else None
    if not space:
        return LEGACY_INPUTS, LEGACY_EFFECTS
    return tuple(d["name"] for d in space["inputs"]), tuple(d["name"] for d in space["effects"])


def experience_row(msg: Any, inputs: tuple[str, ...] = LEGACY_INPUTS,
                   effects: tuple[str, ...] = LEGACY_EFFECTS) -> dict[str, Any]:
    """One Experience message (decoded or rclpy) as a flat dict: iteration, strategy, each input by name, enc<i>,
    effect_<name> for each effect, the factors, settled, the times, failed, failure, attempt, predicted_<name> for
    each effect, and `input` /
    `effect` as lists."""
    raw, enc, effect = [float(v) for v in msg.input_raw], [float(v) for v in msg.input_encoded], [
        float(v) for v in msg.effect]
    row = {"iteration": int(msg.iteration), "strategy": str(msg.strategy)}
    row.update(zip(inputs, raw))
    row.update({f"enc{i}": v for i, v in enumerate(enc)})
    row.update({f"effect_{name}": v for name, v in zip(effects, effect)})
    for name in ("sigma", "min_distance", "learning_progress"):
        row[name] = float(getattr(msg, name))
    # Logs of older versions name the strategy's score model_uncertainty.
    row["utility"] = float(msg.utility if hasattr(msg, "utility") else msg.model_uncertainty)
    row["settled"] = bool(msg.settled)
    for name in ("train_time", "select_time", "push_time"):
        row[name] = float(getattr(msg, name))
    # Logs of older versions have no failed executions.
    row["failed"], row["failure"] = bool(getattr(msg, "failed", False)), str(getattr(msg, "failure", ""))
    row["attempt"] = int(getattr(msg, "attempt", 0))
    # The prediction before learning (the prequential error is effect - predicted): None for the m_init random
    # experiences and in logs of older versions (an empty CSV cell, NaN in a float array).
    predicted = [float(v) for v in getattr(msg, "predicted", ())] or [None] * len(effects)
    row.update({f"predicted_{name}": v for name, v in zip(effects, predicted)})
    row["input"], row["effect"] = raw, effect
    return row


def experiences_table(contents: LogContents, topic: str = EXPERIENCE_TOPIC) -> list[dict[str, Any]]:
    """The Experience messages of a log as rows (experience_row, named by the run's task), in file order."""
    inputs, effects = dimension_names(contents.config)
    return [experience_row(msg, inputs, effects) for msg in contents.on(topic)]
