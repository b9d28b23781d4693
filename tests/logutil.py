"""Waiting on a run's log while the run writes it (to kill or stop a node at a known point of the run).

A poll reads the growing MCAP file from its start, decoding only the experience topic: on a run of a few dozen
experiences, a read decoding every topic (scene, markers, evaluations) took about 40 ms of CPU, this one about 15,
and at 20 polls a second the waiting test took most of a core from the run it was waiting for.
"""
from __future__ import annotations

import os
import signal
import time

from musel_ros.log.reader import read_log
from musel_ros.names import EXPERIENCE_TOPIC

POLL_S = 0.2
TIMEOUT_S = 120.0


def logged_experiences(log) -> int:
    return len(read_log(log, topics=[EXPERIENCE_TOPIC]).on(EXPERIENCE_TOPIC)) if log.exists() else 0


def wait_for_experiences(log, count: int, timeout: float = TIMEOUT_S) -> bool:
    """Whether the log came to hold `count` experiences within `timeout` seconds."""
    deadline = time.monotonic() + timeout
    while logged_experiences(log) < count:
        if time.monotonic() > deadline:
            return False
        time.sleep(POLL_S)
    return True


def kill_when(log, count, pid_file, done: list):
    """SIGKILL the node in pid_file once the run's log holds `count` experiences."""
    if wait_for_experiences(log, count):
        os.kill(int(pid_file.read_text()), signal.SIGKILL)
        done.append(count)
