"""The MCAP run log: round trip, ROS 2 layout (schemas, channels) read by mcap and rosbags, crash recovery, CLI."""
from __future__ import annotations

import csv
import inspect
import math
import os
import signal
import subprocess
import sys
import textwrap
from pathlib import Path

import numpy as np
import pytest

from musel_ros.log import reader, writer
from musel_ros.log import schema as log_schema
from musel_ros.log.reader import read_log
from musel_ros.names import EVALUATION_TOPIC, EXPERIENCE_TOPIC, LEARNING_PROGRESS_TOPIC, TRAINING_STATUS_TOPIC


def ExperienceLog(path, run_config=None, **kwargs):  # noqa: N802: the writer with rclpy's CDR serializer
    from rclpy.serialization import serialize_message

    return writer.McapWriter(path, run_config, serialize=serialize_message, **kwargs)

REPO = Path(__file__).resolve().parents[1]
INSPECT = Path(sys.executable).parent / "musel-inspect"  # the console script, as a user runs it
SEPARATOR = "=" * 80
CONFIG = {"seed": 7, "task": "one_sphere", "strategy": "musel", "model": {"m_train": 50, "lr": 0.01},
          "bounds": (0.1, 0.2), "out_dir": Path("/tmp/run")}
T0 = 1_700_000_000_000_000_000


def _experience(i: int):
    from musel_msgs.msg import Experience

    return Experience(iteration=i, strategy="musel" if i % 2 else "random", input_raw=[0.1 * i, -0.3, 0.25 + i],
                      input_encoded=[math.sin(i), math.cos(i), 0.5, -0.5], effect=[0.01 * i, -0.02],
                      sigma=0.3 + i, min_distance=0.7, learning_progress=1e-4 * (i + 1), utility=0.02,
                      settled=bool(i % 3), train_time=1.5, select_time=0.01 * i, push_time=0.02)


def _messages():
    """(topic, message, stamp) of a small run: experiences, evaluations, LP snapshots, training statuses."""
    from musel_msgs.msg import Evaluation, LearningProgressSnapshot, TrainingStatus

    out = []
    for i in range(12):
        stamp = T0 + i * 1_000_000_000
        out.append((EXPERIENCE_TOPIC, _experience(i), stamp))
        if i % 4 == 3:
            out.append((TRAINING_STATUS_TOPIC, TrainingStatus(round=i, n_samples=i + 1, samples_trained=5, loss=0.5,
                                                              wall_time=1.25, incident="" if i < 7 else "jitter"),
                        stamp + 1))
            out.append((EVALUATION_TOPIC, Evaluation(iteration=i, n_train=i + 1, n_test=400, rmse=0.03,
                                                     rmse_per_output=[0.02, 0.04]), stamp + 2))
            out.append((LEARNING_PROGRESS_TOPIC, LearningProgressSnapshot(
                iteration=i, bins=[2, 1, 3], learning_progress=[1e-4, 0.5, 1.0, 0.2, 0.3, 0.4],
                mean_error=[float("nan"), 0.1, 0.2, 0.3, 0.4, 0.5], history_length=[0, 1, 2, 3, 4, 5]), stamp + 3))
    return out


def assert_same_message(original, decoded):
    """Every field of an rclpy message equals the decoded one's (NaN equals NaN, arrays by value)."""
    for name in original.get_fields_and_field_types():
        a, b = getattr(original, name), getattr(decoded, name)
        if isinstance(a, str):
            assert b == a, (name, a, b)
        elif isinstance(a, bool):
            assert bool(b) is a, (name, a, b)
        elif isinstance(a, int):
            assert int(b) == a, (name, a, b)
        else:
            np.testing.assert_array_equal(np.asarray(a, dtype=float), np.asarray(b, dtype=float), err_msg=name)


@pytest.fixture(scope="module")
def written(tmp_path_factory):
    path = tmp_path_factory.mktemp("log") / "run.mcap"
    messages = _messages()
    with ExperienceLog(path, CONFIG) as log:
        for topic, msg, stamp in messages:
            log.write(topic, msg, stamp)
    return path, messages


def test_round_trip(written):
    path, messages = written
    contents = read_log(path)
    assert contents.complete and not contents.recovered and contents.error is None
    assert contents.undecodable == 0 and contents.valid_bytes == contents.file_size == path.stat().st_size
    assert contents.profile == "ros2" and "musel" in contents.library
    assert contents.config == {**CONFIG, "bounds": [0.1, 0.2], "out_dir": "/tmp/run"}
    flat = contents.metadata["run_config"]
    assert (flat["seed"], flat["task"], flat["strategy"]) == ("7", "one_sphere", "musel")
    assert len(contents.messages) == len(messages)
    for (topic, msg, stamp), (read_topic, log_time, decoded) in zip(messages, contents.messages):
        assert (read_topic, log_time) == (topic, stamp)
        assert_same_message(msg, decoded)
    assert contents.topics[EXPERIENCE_TOPIC] == ("musel_msgs/msg/Experience", 12)
    assert contents.topics[LEARNING_PROGRESS_TOPIC] == ("musel_msgs/msg/LearningProgressSnapshot", 3)
    assert (contents.start_ns, contents.end_ns) == (T0, messages[-1][2])


def test_experiences_table(written):
    path, messages = written
    rows = reader.experiences_table(read_log(path))
    assert len(rows) == 12
    assert all(tuple(row) == (*reader.EXPERIENCE_COLUMNS, "input", "effect") for row in rows)  # a log without a task
    # description is a push task's
    expected = reader.experience_row(_experience(5))
    assert rows[5] == expected
    assert (expected["alpha"], expected["pos_y"], expected["enc1"], expected["effect_dx"]) == (
        pytest.approx(0.5), 5.25, math.cos(5), pytest.approx(0.05))
    assert rows[5]["settled"] is True and rows[3]["settled"] is False and rows[5]["strategy"] == "musel"
    assert rows[5]["input"] == [rows[5]["alpha"], rows[5]["pos_x"], rows[5]["pos_y"]]


def test_rows_name_the_dimensions_of_the_recorded_task(tmp_path):
    from musel_msgs.msg import Experience

    space = {"inputs": [{"name": "q1"}, {"name": "q2"}], "effects": [{"name": "x"}, {"name": "y"}, {"name": "phi"}]}
    with ExperienceLog(tmp_path / "arm.mcap", {"task_space": space}) as log:
        log.write(EXPERIENCE_TOPIC, Experience(iteration=1, strategy="md", input_raw=[0.1, 0.2],
                                               input_encoded=[0.0, 1.0, 0.5, 0.5], effect=[1.0, 2.0, 3.0]))
    (row,) = reader.experiences_table(read_log(tmp_path / "arm.mcap"))
    assert (row["q1"], row["q2"], row["effect_x"], row["effect_phi"], row["enc3"]) == (0.1, 0.2, 1.0, 3.0, 0.5)
    assert "alpha" not in row and row["effect"] == [1.0, 2.0, 3.0]


def test_readable_by_mcap_reader(written):
    from mcap.reader import make_reader
    from mcap_ros2.decoder import DecoderFactory

    path, messages = written
    with open(path, "rb") as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        header = reader.get_header()
        summary = reader.get_summary()
        decoded = list(reader.iter_decoded_messages(log_time_order=False))
    assert header.profile == "ros2"
    assert summary.statistics.message_count == len(messages)
    assert summary.statistics.chunk_count > 3  # small chunks
    assert {c.message_encoding for c in summary.channels.values()} == {"cdr"}
    assert {s.encoding for s in summary.schemas.values()} == {"ros2msg"}
    assert len(decoded) == len(messages)
    for (topic, msg, stamp), (schema, channel, message, value) in zip(messages, decoded):
        assert (channel.topic, message.log_time, schema.name) == (topic, stamp, log_schema.message_type_name(msg))
        assert_same_message(msg, value)


def test_readable_by_rosbags(written):
    from rosbags.highlevel import AnyReader
    from rosbags.interfaces import QosDurability, QosHistory, QosReliability

    path, messages = written
    with AnyReader([path]) as reader:  # a bare .mcap file: rosbags needs no metadata.yaml
        assert reader.message_count == len(messages)
        by_topic = {c.topic: c for c in reader.connections}
        assert by_topic[EXPERIENCE_TOPIC].msgtype == "musel_msgs/msg/Experience"
        qos = by_topic[EXPERIENCE_TOPIC].ext.offered_qos_profiles
        assert len(qos) == 1 and qos[0].history == QosHistory.KEEP_LAST and qos[0].depth == 10
        assert (qos[0].reliability, qos[0].durability) == (QosReliability.RELIABLE, QosDurability.VOLATILE)
        read = [(c.topic, t, reader.deserialize(raw, c.msgtype)) for c, t, raw in reader.messages()]
    assert len(read) == len(messages)
    for (topic, msg, stamp), (read_topic, t, value) in zip(sorted(messages, key=lambda m: m[2]), read):
        assert (read_topic, t) == (topic, stamp)
        assert_same_message(msg, value)


def test_channel_metadata_like_rosbag2(written):
    import yaml
    from mcap.reader import make_reader

    path, _ = written
    with open(path, "rb") as f:
        summary = make_reader(f).get_summary()
    channel = next(c for c in summary.channels.values() if c.topic == EXPERIENCE_TOPIC)
    profiles = yaml.safe_load(channel.metadata["offered_qos_profiles"])
    assert profiles[0]["history"] == "keep_last" and profiles[0]["deadline"] == {"sec": 9223372036,
                                                                                   "nsec": 854775807}
    assert channel.metadata["topic_type_hash"].startswith("RIHS01_")


def test_schema_text_is_the_msg_file(written):
    from mcap.reader import make_reader
    from musel_msgs.msg import Experience

    path, _ = written
    with open(path, "rb") as f:
        schemas = {s.name: s for s in make_reader(f).get_summary().schemas.values()}
    assert set(schemas) == {"musel_msgs/msg/Experience", "musel_msgs/msg/Evaluation",
                            "musel_msgs/msg/LearningProgressSnapshot", "musel_msgs/msg/TrainingStatus"}
    for name, schema in schemas.items():
        text = (REPO / "musel_msgs_py" / "msg" / f"{name.split('/')[-1]}.msg").read_text()
        assert schema.data.decode() == text  # no project message nests another: no dependency blocks
    assert log_schema.find_msg_file(log_schema.message_type_name(Experience())).read_text() == \
        (REPO / "musel_msgs_py" / "msg" / "Experience.msg").read_text()


def test_dependency_blocks_of_a_standard_message(tmp_path):
    from mcap.reader import make_reader
    from std_msgs.msg import Header

    header_dir = log_schema.find_msg_file("std_msgs/msg/Header").parent
    time_text = log_schema.find_msg_file("builtin_interfaces/Time").read_text()
    expected = ((header_dir / "Header.msg").read_text() + f"\n{SEPARATOR}\nMSG: builtin_interfaces/msg/Time\n"
                + time_text)
    assert log_schema.full_msgdef("std_msgs/msg/Header") == expected
    with ExperienceLog(tmp_path / "h.mcap", {}) as log:
        log.write("/header", Header(frame_id="base"), T0)
    with open(tmp_path / "h.mcap", "rb") as f:
        (schema,) = make_reader(f).get_summary().schemas.values()
    assert schema.name == "std_msgs/msg/Header" and schema.data.decode() == expected
    ((topic, _, decoded),) = read_log(tmp_path / "h.mcap").messages
    assert (topic, decoded.frame_id, decoded.stamp.sec) == ("/header", "base", 0)


def test_dependency_blocks_nested_synthetic(tmp_path):
    """Nested custom types: each dependency once, rosbag2's order; readers resolve them; dropping a block breaks."""
    from mcap_ros2._dynamic import generate_dynamic, serialize_dynamic
    from rosbags.typesys import Stores, get_types_from_msg, get_typestore

    share = tmp_path / "share"
    texts = {
        "pkg_a/Outer": "# outer\npkg_b/Leaf[] leaves  # a list\nInner inner\nuint8 K=3\nstring<=5 tag\nfloat64[2] xy\n",
        "pkg_a/Inner": "pkg_b/Leaf leaf\nfloat64 x\n",
        "pkg_b/Leaf": "int32 v\n",
    }
    for name, text in texts.items():
        pkg, msg = name.split("/")
        (share / pkg / "msg").mkdir(parents=True, exist_ok=True)
        (share / pkg / "msg" / f"{msg}.msg").write_text(text)
    assert log_schema.msg_dependencies(texts["pkg_a/Outer"], "pkg_a") == ["pkg_a/msg/Inner", "pkg_b/msg/Leaf"]
    full = log_schema.full_msgdef("pkg_a/msg/Outer", search_dirs=[share])
    assert full == (texts["pkg_a/Outer"] + f"\n{SEPARATOR}\nMSG: pkg_a/msg/Inner\n" + texts["pkg_a/Inner"]
                    + f"\n{SEPARATOR}\nMSG: pkg_b/msg/Leaf\n" + texts["pkg_b/Leaf"])

    value = {"leaves": [{"v": 1}, {"v": -2}], "inner": {"leaf": {"v": 5}, "x": 2.5}, "tag": "ab", "xy": [1.0, 2.0]}
    data = serialize_dynamic("pkg_a/msg/Outer", full)["pkg_a/msg/Outer"](value)
    decoded = generate_dynamic("pkg_a/msg/Outer", full)["pkg_a/msg/Outer"](data)
    assert [leaf.v for leaf in decoded.leaves] == [1, -2] and decoded.inner.leaf.v == 5
    store = get_typestore(Stores.EMPTY)
    store.register(get_types_from_msg(full, "pkg_a/msg/Outer"))
    msg = store.deserialize_cdr(data, "pkg_a/msg/Outer")
    assert [leaf.v for leaf in msg.leaves] == [1, -2] and msg.inner.x == 2.5 and msg.tag == "ab"

    truncated = full[:full.rindex(f"\n{SEPARATOR}")]  # without the Leaf block
    broken = get_typestore(Stores.EMPTY)
    with pytest.raises(Exception):
        broken.register(get_types_from_msg(truncated, "pkg_a/msg/Outer"))
        broken.deserialize_cdr(data, "pkg_a/msg/Outer")


def test_writer_api(tmp_path):
    from musel_msgs.msg import Evaluation

    log = ExperienceLog(tmp_path, {"seed": 1})  # a directory: the default file name inside
    assert log.path == tmp_path / writer.DEFAULT_LOG_NAME
    log.write(EXPERIENCE_TOPIC, _experience(0))
    with pytest.raises(ValueError, match="carries"):
        log.write(EXPERIENCE_TOPIC, Evaluation())
    log.close()
    log.close()  # idempotent
    assert log.closed
    with pytest.raises(RuntimeError, match="closed"):
        log.write(EXPERIENCE_TOPIC, _experience(1))
    contents = read_log(log.path)
    assert contents.complete and len(contents.messages) == 1 and contents.config == {"seed": 1}
    with pytest.raises(reader.LogError, match="no such file"):
        read_log(tmp_path / "missing.mcap")
    (tmp_path / "text.mcap").write_text("hello")
    with pytest.raises(reader.LogError, match="not an MCAP"):
        read_log(tmp_path / "text.mcap")


CHILD = textwrap.dedent("""
    import os, signal, sys
    sys.path.insert(0, {repo!r})
    from rclpy.serialization import serialize_message
    from musel_ros.log.writer import McapWriter
    from musel_ros.names import EXPERIENCE_TOPIC
    import math
    {experience_src}
    log = McapWriter({path!r}, {{"seed": 3, "task": "one_sphere"}}, serialize=serialize_message,
                     max_chunk_interval_s={interval})
    for i in range({n}):
        log.write(EXPERIENCE_TOPIC, _experience(i), 1_700_000_000_000_000_000 + i)
    if {mode!r} == "flush":
        log.flush()
    os.kill(os.getpid(), signal.SIGKILL)
""")


@pytest.mark.parametrize("mode", ["chunks", "flush", "interval"])
def test_recovers_after_sigkill(tmp_path, mode):
    """Killed before close(): everything up to the last closed chunk comes back (chunks: by size only; flush: after
    flush(); interval: max_chunk_interval_s=0 closes a chunk at every write)."""
    n, path = 40, tmp_path / "killed.mcap"
    code = CHILD.format(repo=str(REPO), path=str(path), n=n, mode=mode, interval=0.0 if mode == "interval" else None,
                        experience_src=inspect.getsource(_experience))
    child = subprocess.run([sys.executable, "-c", code], cwd=REPO, capture_output=True, text=True, timeout=60)
    assert child.returncode == -signal.SIGKILL, child.stderr
    contents = read_log(path)
    assert contents.recovered and not contents.complete and contents.error
    assert contents.config == {"seed": 3, "task": "one_sphere"}
    rows = reader.experiences_table(contents)
    if mode == "chunks":  # the chunk in memory holds at most EXPERIENCES_PER_CHUNK - 1 experiences
        assert n - (writer.EXPERIENCES_PER_CHUNK - 1) <= len(rows) < n
    else:
        assert len(rows) == n
    assert [r["iteration"] for r in rows] == list(range(len(rows)))
    assert rows[-1] == reader.experience_row(_experience(len(rows) - 1))


def test_truncation_at_any_offset_never_raises(written, tmp_path):
    path, messages = written
    data = path.read_bytes()
    full = [(t, ts) for t, ts, _ in read_log(path).messages]
    offsets = sorted(set(range(0, 40)) | set(range(40, len(data), max(1, len(data) // 60))) | {len(data) - 1})
    config, previous, seen_config = read_log(path).config, -1, False
    for offset in offsets:
        cut = tmp_path / "cut.mcap"
        cut.write_bytes(data[:offset])
        contents = read_log(cut)
        assert contents.recovered and not contents.complete
        got = [(t, ts) for t, ts, _ in contents.messages]
        assert got == full[:len(got)]  # a prefix of the full log
        assert len(got) >= previous
        previous = len(got)
        if contents.config or got:  # once the run_config record is complete it stays readable
            assert contents.config == config
            seen_config = True
        assert not seen_config or contents.config == config
    assert seen_config and previous == len(full)  # cut inside the summary: every message is still there
    assert read_log(path).complete


def test_corrupt_chunk_stops_cleanly(written, tmp_path):
    from mcap.reader import make_reader

    path, messages = written
    with open(path, "rb") as f:
        chunks = make_reader(f).get_summary().chunk_indexes
    chunk = chunks[len(chunks) // 2]
    data = bytearray(path.read_bytes())
    data[chunk.chunk_start_offset + chunk.chunk_length - 20] ^= 0xFF  # a byte of a message inside that chunk
    bad = tmp_path / "bad.mcap"
    bad.write_bytes(bytes(data))
    contents = read_log(bad)
    assert contents.recovered and not contents.complete and "CRC" in contents.error.upper()
    assert contents.valid_bytes < chunk.chunk_start_offset + chunk.chunk_length
    assert 0 < len(contents.messages) < len(messages)
    assert [t for t, _, _ in contents.messages] == [t for t, _, _ in read_log(path).messages][:len(contents.messages)]


def _inspect(*args, cwd=REPO):
    return subprocess.run([str(INSPECT), *map(str, args)], cwd=cwd, capture_output=True, text=True,
                          timeout=60)


def test_inspect_complete_and_csv(written, tmp_path):
    path, messages = written
    out = tmp_path / "exp.csv"
    result = _inspect(path.parent, "--csv", out)
    assert result.returncode == 0, result.stderr
    text = result.stdout
    assert "status:      complete" in text and str(path) in text
    assert "/musel/experience" in text and "musel_msgs/msg/Experience" in text and "experiences: 12" in text
    assert "seed: 7" in text and "task: one_sphere" in text and "(11.000 s)" in text
    with open(out, newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 12 and tuple(rows[0]) == reader.EXPERIENCE_COLUMNS
    expected = reader.experience_row(_experience(4))
    assert rows[4] == {k: "" if v is None else str(v) for k, v in expected.items() if k not in ("input", "effect")}


def test_inspect_truncated(written, tmp_path):
    path, _ = written
    data = path.read_bytes()
    cut = tmp_path / "cut.mcap"
    cut.write_bytes(data[:len(data) * 2 // 3])
    result = _inspect(cut)
    assert result.returncode == 0, result.stderr
    assert "status:      recovered" in result.stdout and "experiences: " in result.stdout
    assert "seed: 7" in result.stdout


def test_inspect_missing_and_unreadable(tmp_path):
    for target, expect in ((tmp_path / "nope.mcap", "no such file"), (tmp_path, "no .mcap file")):
        result = _inspect(target)
        assert result.returncode != 0 and result.stdout == ""
        assert len(result.stderr.strip().splitlines()) == 1 and expect in result.stderr
    (tmp_path / "junk.mcap").write_bytes(b"not an mcap at all")
    result = _inspect(tmp_path / "junk.mcap")
    assert result.returncode != 0 and len(result.stderr.strip().splitlines()) == 1
    assert "not an MCAP" in result.stderr


def test_inspect_needs_no_rclpy(written):
    path, _ = written
    code = textwrap.dedent(f"""
        import runpy, sys
        sys.argv = ["musel-inspect", {str(path)!r}]
        try:
            runpy.run_module("musel_ros.run.inspect_log", run_name="__main__")
        except SystemExit as exc:
            assert not exc.code, exc.code
        print("RCLPY_LOADED" if "rclpy" in sys.modules else "NO_RCLPY")
    """)
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=60,
                            env={**os.environ, "PYTHONPATH": str(REPO)})
    assert result.returncode == 0, result.stderr
    assert result.stdout.strip().endswith("NO_RCLPY")
