"""The run log: every message of a run in one MCAP file in the ROS 2 (rosbag2) layout, plus a ROS-free reader.

Writing (`ExperienceLog`) needs rclpy only for `rclpy.serialization.serialize_message`, imported on the first
`write()`; reading (`read_log`, `experiences_table`) needs neither rclpy nor a ROS environment.

File layout, as rosbag2's MCAP storage plugin writes it (so `ros2 bag`, Foxglove, the `mcap` CLI and `rosbags` read it):
profile ``ros2``; one Schema per message type named ``pkg/msg/Type`` with encoding ``ros2msg`` whose data is the type's
.msg text followed by every non-builtin dependency, each after a line of 80 ``=`` and a line ``MSG: pkg/msg/Type``
(rosbag2's order: the dependencies of a type sorted by name, depth first, each once); one Channel per topic with
message encoding ``cdr`` and metadata ``offered_qos_profiles`` (a YAML list of QoS profiles in the Jazzy, version 9,
spelling: ``history: keep_last`` ...) and ``topic_type_hash`` (the RIHS01 hash from the interface's .json, or "");
message data is ``rclpy.serialization.serialize_message(msg)``. The run configuration is a Metadata record named
``run_config`` at the start of the file (key ``config_yaml``: the whole configuration as YAML, plus flat copies of a
few top-level scalars such as ``seed``, ``task`` and ``strategy``).

Crash safety. The summary section (indexes, statistics) is written only by `close()`; a killed process leaves a file
without it, which seeking readers (``mcap info``, rosbags) refuse but `read_log` recovers by scanning records from the
start. Messages are grouped in small chunks: `DEFAULT_CHUNK_SIZE` = 1 KiB, and a chunk is closed by the first message
that takes it past that, so it holds at most `EXPERIENCES_PER_CHUNK` = 6 Experience records (~195 bytes each) when
nothing else is logged; the first chunk also carries the schemas, and a large message (a LearningProgressSnapshot of
many regions) closes a chunk by itself. A chunk is also closed by the first write more than `max_chunk_interval_s`
after the previous chunk was closed, and by `flush()`. Every closed chunk goes to the operating system at once, so a
SIGKILL loses only the chunk still in memory: at most 5 experiences (fewer when other topics share the chunk).
Pass ``fsync=True`` to survive power loss as well (each chunk then costs an fsync).

rosbags (0.11) opens the finished file directly, no rosbag2 directory or metadata.yaml needed:
``rosbags.highlevel.AnyReader([Path("run.mcap")])`` (the ``.mcap`` suffix selects its MCAP storage).
"""
from __future__ import annotations

import dataclasses
import enum
import importlib.util
import json
import os
import re
import sys
import threading
import time
from collections import Counter
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, NamedTuple, Sequence

import yaml

EXPERIENCE_TOPIC = "/musel/experience"
EVALUATION_TOPIC = "/musel/evaluation"
LEARNING_PROGRESS_TOPIC = "/musel/learning_progress"
TRAINING_STATUS_TOPIC = "/musel/training_status"

DEFAULT_LOG_NAME = "musel_log.mcap"  # file name used when ExperienceLog is given a directory
RUN_CONFIG_METADATA = "run_config"
CONFIG_YAML_KEY = "config_yaml"
FLAT_CONFIG_KEYS = ("seed", "task", "strategy", "run_id", "name")

DEFAULT_CHUNK_SIZE = 1024  # bytes of uncompressed records per chunk; see the module docstring
EXPERIENCE_RECORD_BYTES = 195  # approximate size of one Experience Message record (CDR + 31 bytes of record header)
EXPERIENCES_PER_CHUNK = DEFAULT_CHUNK_SIZE // EXPERIENCE_RECORD_BYTES + 1  # a chunk closes once it exceeds chunk_size
DEFAULT_MAX_CHUNK_INTERVAL_S = 5.0

LIBRARY_NAME = "musel_ros.mcap_log"
MSG_SEPARATOR = "=" * 80

# Jazzy's rosbag2 spells an infinite duration this way (RMW_DURATION_INFINITE split into sec/nsec).
_INFINITE_DURATION = {"sec": 9223372036, "nsec": 854775807}
DEFAULT_QOS = {
    "history": "keep_last",
    "depth": 10,
    "reliability": "reliable",
    "durability": "volatile",
    "deadline": dict(_INFINITE_DURATION),
    "lifespan": dict(_INFINITE_DURATION),
    "liveliness": "automatic",
    "liveliness_lease_duration": dict(_INFINITE_DURATION),
    "avoid_ros_namespace_conventions": False,
}

_PRIMITIVE_TYPES = frozenset({
    "bool", "byte", "char", "float32", "float64", "int8", "uint8", "int16", "uint16", "int32", "uint32",
    "int64", "uint64", "string", "wstring",
})
_REPO_MSG_DIR = Path(__file__).resolve().parents[1] / "musel_msgs_py" / "msg"


class LogError(Exception):
    """A file that cannot be read as an MCAP log at all (missing, unreadable, not MCAP)."""


# --------------------------------------------------------------------------------------------------------------------
# Message definitions


def normalize_type_name(type_name: str) -> str:
    """``pkg/Type`` or ``pkg/msg/Type`` -> ``pkg/msg/Type``."""
    parts = type_name.strip().split("/")
    if len(parts) == 2:
        return f"{parts[0]}/msg/{parts[1]}"
    if len(parts) == 3 and all(parts):
        return type_name.strip()
    raise ValueError(f"not a message type name: {type_name!r}")


def message_type_name(msg_or_type: Any) -> str:
    """``musel_msgs/msg/Experience`` for an rclpy message (or its class): package/interface kind/class name."""
    cls = msg_or_type if isinstance(msg_or_type, type) else type(msg_or_type)
    module = cls.__module__.split(".")
    if len(module) < 2 or module[1] not in ("msg", "srv", "action"):
        raise TypeError(f"{cls.__module__}.{cls.__qualname__} is not a generated ROS 2 interface class")
    return f"{module[0]}/{module[1]}/{cls.__name__}"


def _share_dirs(package: str) -> list[Path]:
    """Candidate ``share/<package>`` directories, most authoritative first."""
    dirs: list[Path] = []
    if os.environ.get("AMENT_PREFIX_PATH"):
        try:
            from ament_index_python.packages import get_package_share_directory

            dirs.append(Path(get_package_share_directory(package)))
        except Exception:  # not installed, or the package is not in the index
            pass
    try:
        spec = importlib.util.find_spec(package)  # locates the Python package without importing it
    except (ImportError, ValueError):
        spec = None
    if spec is not None and spec.origin:
        # <prefix>/lib/python3.X/site-packages/<package>/__init__.py -> <prefix>/share/<package>
        for ancestor in Path(spec.origin).resolve().parents:
            candidate = ancestor / "share" / package
            if candidate.is_dir():
                dirs.append(candidate)
                break
    dirs.append(Path(sys.prefix) / "share" / package)
    return dirs


def find_msg_file(type_name: str, search_dirs: Sequence[Path] | None = None) -> Path:
    """Path of the .msg file of ``pkg/msg/Type``.

    With ``search_dirs``, only ``<dir>/<pkg>/msg/<Type>.msg`` in those directories (share-like roots) is looked at;
    otherwise the package's installed share directory (ament index, the directory next to the Python package, the
    interpreter prefix) and, for musel_msgs, the repository's ``musel_msgs_py/msg``.
    """
    package, _, name = normalize_type_name(type_name).split("/")
    if search_dirs is not None:
        candidates = [Path(d) / package / "msg" / f"{name}.msg" for d in search_dirs]
    else:
        candidates = [d / "msg" / f"{name}.msg" for d in _share_dirs(package)]
        if package == "musel_msgs":
            candidates.append(_REPO_MSG_DIR / f"{name}.msg")
    for candidate in candidates:
        if candidate.is_file():
            return candidate
    raise FileNotFoundError(f"no .msg definition for {type_name} (looked in: {', '.join(map(str, candidates))})")


def msg_dependencies(text: str, package: str) -> list[str]:
    """Non-builtin field types of a .msg text as sorted ``pkg/msg/Type`` names (a bare ``Type`` is in ``package``)."""
    deps: set[str] = set()
    for line in text.splitlines():
        line = line.split("#", 1)[0].strip()
        if not line:
            continue
        field_type = line.split()[0]  # also for constants ("uint8 NAME=1"): their type is always primitive
        base = re.sub(r"\[.*?\]$", "", field_type)  # arrays: T[], T[3], T[<=3]
        base = base.split("<=", 1)[0]  # bounded strings: string<=10
        if base in _PRIMITIVE_TYPES:
            continue
        if "/" not in base:
            base = f"{package}/{base}"
        deps.add(normalize_type_name(base))
    return sorted(deps)


def full_msgdef(type_name: str, search_dirs: Sequence[Path] | None = None) -> str:
    """The ``ros2msg`` schema text of a type: its .msg text, then each dependency (recursively, once) as
    ``"\\n" + "=" * 80 + "\\nMSG: pkg/msg/Dep\\n" + <Dep.msg text>``, in rosbag2's order."""
    root = normalize_type_name(type_name)
    seen: set[str] = set()

    def append_recursive(name: str, depth: int) -> str:
        if depth > 50:
            raise RecursionError(f"message definition of {root} nests deeper than 50 levels")
        text = find_msg_file(name, search_dirs).read_text(encoding="utf-8")
        result = text
        for dep in msg_dependencies(text, name.split("/")[0]):
            if dep not in seen:
                seen.add(dep)
                result += f"\n{MSG_SEPARATOR}\nMSG: {dep}\n" + append_recursive(dep, depth + 1)
        return result

    return append_recursive(root, 0)


def type_description_hash(type_name: str, search_dirs: Sequence[Path] | None = None) -> str:
    """The RIHS01 type hash from the interface's generated .json next to its .msg, or "" where there is none."""
    name = normalize_type_name(type_name)
    try:
        data = json.loads(find_msg_file(name, search_dirs).with_suffix(".json").read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return ""
    for entry in data.get("type_hashes", []):
        if entry.get("type_name") == name:
            return str(entry.get("hash_string", ""))
    return ""


def qos_profiles_yaml(**overrides: Any) -> str:
    """``offered_qos_profiles`` channel metadata: a one-profile YAML list as Jazzy's rosbag2 writes it."""
    profile = {**DEFAULT_QOS, **overrides}
    return yaml.safe_dump([profile], sort_keys=False, default_flow_style=False).rstrip("\n")


# --------------------------------------------------------------------------------------------------------------------
# Writing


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


class ExperienceLog:
    """Writes any rclpy message on any topic to an MCAP file in the ROS 2 layout (see the module docstring).

    ``path``: the .mcap file (parents are created; an existing directory gets `DEFAULT_LOG_NAME` inside).
    ``run_config``: written at once as the ``run_config`` metadata record.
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
        self._serialize = None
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
    def __enter__(self) -> "ExperienceLog":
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
        if self._serialize is None:
            from rclpy.serialization import serialize_message

            self._serialize = serialize_message
        type_name = message_type_name(msg)
        data = self._serialize(msg)
        log_time = time.time_ns() if stamp_ns is None else int(stamp_ns)
        with self._lock:
            if self._closed:
                raise RuntimeError(f"ExperienceLog {self.path} is closed")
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


# --------------------------------------------------------------------------------------------------------------------
# Reading (no ROS needed)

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


EXPERIENCE_COLUMNS = (
    "iteration", "strategy", "alpha", "pos_x", "pos_y", "enc0", "enc1", "enc2", "enc3", "effect_dx", "effect_dy",
    "sigma", "min_distance", "learning_progress", "model_uncertainty", "settled", "train_time", "select_time",
    "push_time",
)


def experience_row(msg: Any) -> dict[str, Any]:
    """One Experience message (decoded or rclpy) as a flat dict with `EXPERIENCE_COLUMNS`."""
    raw, enc, effect = list(msg.input_raw), list(msg.input_encoded), list(msg.effect)
    row = {"iteration": int(msg.iteration), "strategy": str(msg.strategy),
           "alpha": float(raw[0]), "pos_x": float(raw[1]), "pos_y": float(raw[2])}
    row.update({f"enc{i}": float(enc[i]) for i in range(4)})
    row.update({"effect_dx": float(effect[0]), "effect_dy": float(effect[1])})
    for name in ("sigma", "min_distance", "learning_progress", "model_uncertainty"):
        row[name] = float(getattr(msg, name))
    row["settled"] = bool(msg.settled)
    for name in ("train_time", "select_time", "push_time"):
        row[name] = float(getattr(msg, name))
    return row


def experiences_table(contents: LogContents, topic: str = EXPERIENCE_TOPIC) -> list[dict[str, Any]]:
    """The Experience messages of a log as rows (dicts with `EXPERIENCE_COLUMNS`), in file order."""
    return [experience_row(msg) for msg in contents.on(topic)]


RUN_LOG_NAME = "experiences"  # a run's log: experiences.mcap, then experiences-2.mcap, ... for each resume


def run_log_segments(run_dir: str | os.PathLike) -> list[Path]:
    """The log files of a run folder in the order they were written."""
    run_dir = Path(run_dir)
    first = run_dir / f"{RUN_LOG_NAME}.mcap"
    rest = sorted(run_dir.glob(f"{RUN_LOG_NAME}-*.mcap"), key=lambda p: int(p.stem.rsplit("-", 1)[1]))
    return ([first] if first.exists() else []) + rest


def next_log_segment(run_dir: str | os.PathLike) -> Path:
    """Where a (resumed) run writes its log next."""
    segments = run_log_segments(run_dir)
    return Path(run_dir) / (f"{RUN_LOG_NAME}-{len(segments) + 1}.mcap" if segments else f"{RUN_LOG_NAME}.mcap")


def read_run_experiences(run_dir: str | os.PathLike) -> list[dict[str, Any]]:
    """Every experience of a run over all its log segments, as experiences_table rows.

    A resumed segment starts over at the iteration after the last complete one of the log before it, so rows of
    an earlier segment from that iteration on (an unfinished batch) are superseded."""
    rows: list[dict[str, Any]] = []
    for path in run_log_segments(run_dir):
        segment = experiences_table(read_log(path))
        if segment:
            first = segment[0]["iteration"]
            rows = [r for r in rows if r["iteration"] < first]
        rows.extend(segment)
    return rows
