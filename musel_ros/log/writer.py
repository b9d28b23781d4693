"""Writes a run's messages to one MCAP file in the ROS 2 (rosbag2) layout, so that ``ros2 bag``, Foxglove, the
``mcap`` CLI and ``rosbags`` read it.

Profile ``ros2``; schemas and channel metadata as musel_ros.log.schema describes; message encoding ``cdr``; message
data is the CDR serialization of the message, made by the ``serialize`` callable the writer is given
(``rclpy.serialization.serialize_message``: the ROS wing, musel_ros.ros.convert, passes it), so that this module
needs no ROS. The run configuration is a Metadata record named ``run_config`` at the start of the file (key
``config_yaml``: the whole configuration as YAML, plus flat copies of a few top-level scalars such as ``seed``,
``task`` and ``strategy``).

Crash safety. The summary section (indexes, statistics) is written only by `close()`; a killed process leaves a file
without it, which seeking readers (``mcap info``, rosbags) refuse but musel_ros.log.reader recovers by scanning
records from the start. Messages are grouped in small chunks: `DEFAULT_CHUNK_SIZE` = 1 KiB, and a chunk is closed by
the first message that takes it past that, so it holds at most `EXPERIENCES_PER_CHUNK` = 6 Experience records (~195
bytes each) when nothing else is logged; the first chunk also carries the schemas, and a large message (a
LearningProgressSnapshot of many regions) closes a chunk by itself. A chunk is also closed by the first write more
than `max_chunk_interval_s` after the previous chunk was closed, and by `flush()`. Every closed chunk goes to the
operating system at once, so a SIGKILL loses only the chunk still in memory: at most 5 experiences (fewer when other
topics share the chunk). Pass ``fsync=True`` to survive power loss as well (each chunk then costs an fsync).

rosbags (0.11) opens the finished file directly, no rosbag2 directory or metadata.yaml needed:
``rosbags.highlevel.AnyReader([Path("run.mcap")])`` (the ``.mcap`` suffix selects its MCAP storage).
"""
from __future__ import annotations

import dataclasses
import enum
import os
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any, Callable, Mapping

import yaml

from musel_ros.log.schema import full_msgdef, message_type_name, qos_profiles_yaml, type_description_hash

DEFAULT_LOG_NAME = "musel_log.mcap"  # file name used when McapWriter is given a directory
RUN_CONFIG_METADATA = "run_config"
CONFIG_YAML_KEY = "config_yaml"
FLAT_CONFIG_KEYS = ("seed", "task", "strategy", "run_id", "name")

DEFAULT_CHUNK_SIZE = 1024  # bytes of uncompressed records per chunk; see the module docstring
EXPERIENCE_RECORD_BYTES = 195  # approximate size of one Experience Message record (CDR + 31 bytes of record header)
EXPERIENCES_PER_CHUNK = DEFAULT_CHUNK_SIZE // EXPERIENCE_RECORD_BYTES + 1  # a chunk closes once it exceeds chunk_size
DEFAULT_MAX_CHUNK_INTERVAL_S = 5.0

LIBRARY_NAME = "musel_ros.log"


def _plain(value: Any) -> Any:
    """A YAML-safe copy of a configuration value (numpy, Path, Enum, dataclass, tuple, set become plain types)."""
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    if isinstance(value, Mapping):
        return {str(k): _plain(v) for k, v in value.items()}
    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        return _plain(dataclasses.asdict(value))
    if isinstance(value, enum.Enum):
        return _plain(value.value)
    if isinstance(value, os.PathLike):
        return os.fspath(value)
    if hasattr(value, "tolist"):  # numpy arrays and scalars
        return _plain(value.tolist())
    if isinstance(value, (list, tuple, set, frozenset)):
        return [_plain(v) for v in value]
    if isinstance(value, bytes):
        return value.decode("utf-8", "replace")
    return str(value)


def run_config_metadata(run_config: Mapping[str, Any]) -> dict[str, str]:
    """The str -> str metadata of the ``run_config`` record."""
    plain = _plain(dict(run_config))
    data = {CONFIG_YAML_KEY: yaml.safe_dump(plain, sort_keys=False, default_flow_style=False)}
    for key in FLAT_CONFIG_KEYS:
        value = plain.get(key)
        if value is not None and not isinstance(value, (dict, list)):
            data[key] = str(value)
    return data


def _library_string() -> str:
    try:
        from importlib.metadata import version

        mcap_version = version("mcap")
    except Exception:
        mcap_version = "?"
    return f"{LIBRARY_NAME} (MUSEL active learning, musel_ros); python mcap {mcap_version}"


class McapWriter:
    """Writes ROS 2 messages of any type on any topic to an MCAP file in the ROS 2 layout (see the module docstring).

    ``path``: the .mcap file (parents are created; an existing directory gets `DEFAULT_LOG_NAME` inside).
    ``run_config``: written at once as the ``run_config`` metadata record.
    ``serialize``: message -> CDR bytes (rclpy.serialization.serialize_message).
    ``chunk_size``: bytes per chunk before it is closed and flushed; ``max_chunk_interval_s``: also close the chunk on
    the first write after this many seconds (None: never by time). ``compression``: "none" (default: chunks this small
    hardly compress), "zstd" or "lz4". ``qos``: topic -> overrides of `DEFAULT_QOS` for that channel's
    ``offered_qos_profiles``. ``fsync``: fsync after every chunk.
    Thread-safe; use as a context manager or call `close()` (in ``finally``), which writes the summary.
    """

    def __init__(
        self,
        path: str | os.PathLike,
        run_config: Mapping[str, Any] | None = None,
        chunk_size: int = DEFAULT_CHUNK_SIZE,
        *,
        serialize: Callable[[Any], bytes],
        max_chunk_interval_s: float | None = DEFAULT_MAX_CHUNK_INTERVAL_S,
        compression: str = "none",
        qos: Mapping[str, Mapping[str, Any]] | None = None,
        fsync: bool = False,
    ):
        from mcap.writer import CompressionType, Writer

        path = Path(path)
        if path.is_dir():
            path = path / DEFAULT_LOG_NAME
        path.parent.mkdir(parents=True, exist_ok=True)
        self.path = path
        self.chunk_size = int(chunk_size)
        self.max_chunk_interval_s = max_chunk_interval_s
        self._fsync = fsync
        self._qos = {topic: dict(values) for topic, values in (qos or {}).items()}
        self._lock = threading.Lock()
        self._closed = False
        self._schemas: dict[str, int] = {}  # type name -> schema id
        self._channels: dict[str, tuple[int, str]] = {}  # topic -> (channel id, type name)
        self._sequence: Counter[str] = Counter()
        self._serialize = serialize
        self.message_count = 0
        compressions = {"none": CompressionType.NONE, "": CompressionType.NONE, "zstd": CompressionType.ZSTD,
                        "lz4": CompressionType.LZ4}
        if compression not in compressions:
            raise ValueError(f"compression must be one of none, zstd, lz4, not {compression!r}")
        self._file = open(path, "wb")
        try:
            self._writer = Writer(self._file, chunk_size=self.chunk_size, compression=compressions[compression])
            self._writer.start(profile="ros2", library=_library_string())
            self._writer.add_metadata(RUN_CONFIG_METADATA, run_config_metadata(run_config or {}))
            self._file.flush()
        except BaseException:
            self._file.close()
            raise
        self._written = self._file.tell()
        self._last_chunk_time = time.monotonic()

    # -- context manager -------------------------------------------------------------------------------------------
    def __enter__(self) -> "McapWriter":
        return self

    def __exit__(self, *exc_info) -> None:
        self.close()

    @property
    def closed(self) -> bool:
        return self._closed

    def _channel_for(self, topic: str, type_name: str) -> int:
        known = self._channels.get(topic)
        if known is not None:
            if known[1] != type_name:
                raise ValueError(f"topic {topic} carries {known[1]}, not {type_name}")
            return known[0]
        schema_id = self._schemas.get(type_name)
        if schema_id is None:
            schema_id = self._writer.register_schema(type_name, "ros2msg", full_msgdef(type_name).encode("utf-8"))
            self._schemas[type_name] = schema_id
        metadata = {
            "offered_qos_profiles": qos_profiles_yaml(**self._qos.get(topic, {})),
            "topic_type_hash": type_description_hash(type_name),
        }
        channel_id = self._writer.register_channel(topic, "cdr", schema_id, metadata)
        self._channels[topic] = (channel_id, type_name)
        return channel_id

    def write(self, topic: str, msg: Any, stamp_ns: int | None = None) -> None:
        """Serialize ``msg`` (any rclpy message) to CDR and log it on ``topic`` at ``stamp_ns`` (default: now)."""
        type_name = message_type_name(msg)
        data = self._serialize(msg)
        log_time = time.time_ns() if stamp_ns is None else int(stamp_ns)
        with self._lock:
            if self._closed:
                raise RuntimeError(f"McapWriter {self.path} is closed")
            channel_id = self._channel_for(topic, type_name)
            self._writer.add_message(channel_id=channel_id, log_time=log_time, data=data, publish_time=log_time,
                                     sequence=self._sequence[topic])
            self._sequence[topic] += 1
            self.message_count += 1
            if self._file.tell() != self._written:  # the writer closed a chunk: get it to the OS now
                self._sync()
            elif (self.max_chunk_interval_s is not None
                  and time.monotonic() - self._last_chunk_time > self.max_chunk_interval_s):
                self._writer.flush()  # closes the chunk in progress (mcap >= 1.6)
                self._sync()

    def flush(self) -> None:
        """Close the chunk in progress and hand everything to the OS (a SIGKILL after this loses nothing)."""
        with self._lock:
            if not self._closed:
                self._writer.flush()
                self._sync()

    def _sync(self) -> None:
        self._file.flush()
        if self._fsync:
            os.fsync(self._file.fileno())
        self._written = self._file.tell()
        self._last_chunk_time = time.monotonic()

    def close(self) -> None:
        """Write the last chunk and the summary (``finish()``, exactly once) and close the file. Idempotent."""
        with self._lock:
            if self._closed:
                return
            self._closed = True
            try:
                self._writer.finish()
                self._file.flush()
                if self._fsync:
                    os.fsync(self._file.fileno())
            finally:
                self._file.close()
