"""A run folder is a rosbag2 bag: rosbags' rosbag2 Reader (an independent reader that goes through metadata.yaml)
opens it, over every segment, and a segment a killed run left without its summary is repaired with every message
that survived."""
from __future__ import annotations

import subprocess
from collections import Counter

import pytest
import yaml
from rosbags.rosbag2 import Reader

from musel_ros.log.bag import METADATA_FILE
from musel_ros.log.reader import read_log
from musel_ros.run.folder import RunFolder
from test_mcap_log import CONFIG, INSPECT, ExperienceLog, _messages, assert_same_message

SPLIT = 6  # of the 21 messages, in the first segment of the two-segment folder


def write_segment(path, messages):
    with ExperienceLog(path, CONFIG) as log:
        for topic, msg, stamp in messages:
            log.write(topic, msg, stamp)


def read_bag(folder):
    """(reader's message count, per-topic counts of the connections, [(topic, time, decoded)]) through the bag."""
    from rosbags.highlevel import AnyReader

    with Reader(folder) as bag:
        listed = bag.message_count, {c.topic: c.msgcount for c in bag.connections}
    with AnyReader([folder]) as bag:
        read = [(c.topic, t, bag.deserialize(raw, c.msgtype)) for c, t, raw in bag.messages()]
    return listed[0], listed[1], read


@pytest.fixture
def two_segments(tmp_path):
    messages = _messages()
    write_segment(tmp_path / "experiences.mcap", messages[:SPLIT])
    write_segment(tmp_path / "experiences-2.mcap", messages[SPLIT:])
    return RunFolder(tmp_path), messages


def test_a_folder_of_two_segments_opens_as_one_bag(two_segments):
    folder, messages = two_segments
    assert folder.reindex() == []  # both complete: nothing rewritten
    count, per_topic, read = read_bag(folder.path)
    assert count == len(read) == len(messages)
    assert per_topic == Counter(topic for topic, _, _ in messages)
    for (topic, msg, stamp), (read_topic, t, value) in zip(messages, read):
        assert (read_topic, t) == (topic, stamp)
        assert_same_message(msg, value)
    info = yaml.safe_load((folder.path / METADATA_FILE).read_text())["rosbag2_bagfile_information"]
    assert info["relative_file_paths"] == ["experiences.mcap", "experiences-2.mcap"]
    assert [f["message_count"] for f in info["files"]] == [SPLIT, len(messages) - SPLIT]
    stamps = [stamp for _, _, stamp in messages]
    assert info["starting_time"]["nanoseconds_since_epoch"] == min(stamps)
    assert info["duration"]["nanoseconds"] == max(stamps) - min(stamps)


@pytest.mark.parametrize("kept", [0.35, 0.6, 0.9])
def test_a_killed_segment_is_repaired_with_every_message_that_survived(two_segments, kept):
    """The second segment cut at a share of its bytes (what a SIGKILL leaves): the bag then holds exactly what
    reading by scanning recovered from the cut file, and the complete first segment is left byte for byte."""
    folder, messages = two_segments
    first, second = folder.log_segments()
    original_first = first.read_bytes()
    data = second.read_bytes()
    second.write_bytes(data[:int(len(data) * kept)])
    recovered = read_log(second)
    assert not recovered.complete
    with pytest.raises(Exception):
        Reader(folder.path).open()  # no metadata.yaml yet; and rosbags refuses the cut file itself
    assert folder.reindex() == [second]
    assert first.read_bytes() == original_first
    assert read_log(second).complete
    count, per_topic, read = read_bag(folder.path)
    survivors = messages[:SPLIT] + [m for m in messages[SPLIT:]
                                    if (m[0], m[2]) in {(t, s) for t, s, _ in recovered.messages}]
    assert len(recovered.messages) == len(survivors) - SPLIT
    assert kept > 0.5 or len(survivors) < len(messages)  # a cut that deep loses messages (at 0.9: the summary)
    assert count == len(read) == len(survivors)
    for (topic, msg, stamp), (read_topic, t, value) in zip(survivors, read):
        assert (read_topic, t) == (topic, stamp)
        assert_same_message(msg, value)
    assert folder.reindex() == []  # idempotent


def test_inspect_log_reindex(two_segments, tmp_path):
    folder, _ = two_segments
    second = folder.log_segments()[1]
    second.write_bytes(second.read_bytes()[:-200])
    result = subprocess.run([str(INSPECT), str(folder.path), "--reindex"], capture_output=True,
                            text=True, timeout=60)
    assert result.returncode == 0, result.stderr
    assert "2 segment(s), 1 repaired" in result.stdout and "status:      complete" in result.stdout
    Reader(folder.path).open()
    refused = subprocess.run([str(INSPECT), str(second), "--reindex"], capture_output=True,
                             text=True, timeout=60)
    assert refused.returncode == 1 and len(refused.stderr.strip().splitlines()) == 1
    assert "--reindex needs a run folder" in refused.stderr
