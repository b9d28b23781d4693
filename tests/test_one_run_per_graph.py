"""One run per graph (musel_ros.lease on the learner): a second musel-run is refused with one line and touches
nothing, the first run is as if alone; a SIGKILLed holder blocks a new run only until its lease lapses, and its
--resume takes its own lease back at once."""
import os
import signal
import subprocess
import sys
import time

import pytest

from conftest import REPO, VENV_BIN, graph_domain
from logutil import wait_for_experiences
from runutil import musel_run_here
from musel_ros.run.folder import RunFolder

LEASE_S = 12.0  # longer than a musel-run takes to start on a loaded box (8 s was not), so "at once" is inside it
RUN = ["--n-iter", "30", "--grid", "2", "3", "3", "--eval-every", "10", "--no-progress", "--call-timeout", "10"]
TIMES = {"train_time", "select_time", "push_time"}


@pytest.fixture(scope="module")
def graph(tmp_path_factory):
    """The three nodes (the learner's lease lapses LEASE_S after the holder's last call); yields the environment
    of a caller on their domain."""
    logs = tmp_path_factory.mktemp("nodes")
    domain = graph_domain()
    env = {**os.environ, "ROS_DOMAIN_ID": domain, "ROS_AUTOMATIC_DISCOVERY_RANGE": "LOCALHOST"}
    nodes = subprocess.Popen(["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--log-dir",
                              str(logs), "--learner-args", f"-p lease_timeout:={LEASE_S}", "--", "sleep", "900"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, start_new_session=True)
    ready = subprocess.run([sys.executable, "-m", "musel_ros.ros.wait_for_services", "--timeout", "120", "--nodes",
                            "sim", "learner", "selector"], env=env, capture_output=True, text=True)
    assert ready.returncode == 0, ready.stderr
    yield env
    os.killpg(nodes.pid, signal.SIGTERM)
    nodes.wait(timeout=60)


def musel_run(env, *args, wait=True):
    command = [str(VENV_BIN / "musel-run"), *args]
    if not wait:
        return subprocess.Popen(command, env=env, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    return subprocess.run(command, env=env, capture_output=True, text=True, timeout=300)


def wait_for_run(run_dir, count: int):
    assert wait_for_experiences(run_dir / "experiences.mcap", count), f"{run_dir} never reached {count} experiences"


def experiences(run_dir):
    return [repr({k: v for k, v in e.items() if k not in TIMES}) for e in RunFolder(run_dir).experiences()]


def refusal(result) -> str:
    errors = [line for line in result.stderr.splitlines() if line.strip() and "pybullet build time" not in line]
    assert result.returncode == 1 and len(errors) == 1, result.stderr
    return errors[0]


def test_a_second_run_is_refused_in_one_line_and_the_first_is_as_if_alone(graph, tmp_path):
    first = musel_run(graph, *RUN, "--seed", "0", "--runs-dir", str(tmp_path), "--run-id", "first", wait=False)
    wait_for_run(tmp_path / "first", 5)
    first.send_signal(signal.SIGSTOP)  # hold it mid-run while the second starts (a few seconds of start-up)
    try:
        second = musel_run(graph, *RUN, "--seed", "1", "--runs-dir", str(tmp_path), "--run-id", "second")
    finally:
        first.send_signal(signal.SIGCONT)  # it goes on holding the graph (its next call renews or retakes the lease)
    line = refusal(second)
    assert line.startswith("musel-run: error:") and "in use by musel-run first (pid" in line and " since " in line
    assert not (tmp_path / "second").exists()  # it touched nothing
    assert first.wait(timeout=300) == 0, first.stderr.read()
    alone = musel_run_here("--in-process", *RUN, "--seed", "0", "--runs-dir", tmp_path, "--run-id", "alone")
    assert alone.returncode == 0, alone.stderr
    assert experiences(tmp_path / "first") == experiences(tmp_path / "alone")
    # The first run gave the graph back when it ended: a new run starts at once.
    assert musel_run(graph, *RUN, "--n-iter", "3", "--runs-dir", str(tmp_path), "--run-id", "after").returncode == 0


def test_a_killed_holder_blocks_until_its_lease_lapses_and_its_resume_takes_it_back(graph, tmp_path):
    killed = musel_run(graph, *RUN, "--seed", "2", "--runs-dir", str(tmp_path), "--run-id", "killed", wait=False)
    wait_for_run(tmp_path / "killed", 10)
    killed.send_signal(signal.SIGKILL)
    killed.wait()
    started = time.monotonic()
    line = refusal(musel_run(graph, *RUN, "--seed", "3", "--runs-dir", str(tmp_path), "--run-id", "other"))
    assert "in use by musel-run killed" in line
    assert time.monotonic() - started < LEASE_S + 5  # refused at once, not after a wait
    resumed = musel_run(graph, "--resume", str(tmp_path / "killed"), "--no-progress")  # its own lease: at once
    assert resumed.returncode == 0, resumed.stderr
    assert RunFolder(tmp_path / "killed").summary()["completed"]

    again = musel_run(graph, *RUN, "--seed", "4", "--runs-dir", str(tmp_path), "--run-id", "again", wait=False)
    wait_for_run(tmp_path / "again", 10)
    again.send_signal(signal.SIGKILL)
    again.wait()
    killed_at = time.monotonic()
    refusal(musel_run(graph, *RUN, "--n-iter", "3", "--runs-dir", str(tmp_path), "--run-id", "early"))
    time.sleep(max(0.0, killed_at + LEASE_S + 0.5 - time.monotonic()))  # it lapses LEASE_S after the last call
    late = musel_run(graph, *RUN, "--n-iter", "3", "--runs-dir", str(tmp_path), "--run-id", "late")
    assert late.returncode == 0, late.stderr
