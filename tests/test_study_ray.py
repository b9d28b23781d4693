"""Studies on Ray (musel_ros/study/ray_cluster.py, docs/STUDIES.md): a local Ray instance and a cluster started apart
with `ray start --head` give bitwise the runs of the local process pool; a driver without the cluster's token is
told so in one line. A file of its own, so that its Ray instances run beside the rest of the study tests."""
import os
import socket
import subprocess
import time
from pathlib import Path

import pytest

from conftest import VENV_BIN
from musel_ros.run.folder import RunFolder
from musel_ros.study import ray_cluster
from studyutil import RUN_IDS, TINY, cli, metrics, shared_tiny_study

RAY_AUTH_ENV = ("RAY_AUTH_MODE", "RAY_AUTH_TOKEN", "RAY_AUTH_TOKEN_PATH")  # a local Ray instance sets RAY_AUTH_MODE
RAY_START_TIMEOUT_S, STUDY_TIMEOUT_S, POLL_S = 60, 300, 0.2


@pytest.fixture(scope="module")
def tiny_study(tmp_path_factory):
    """The session's tiny study, which these tests only read."""
    return shared_tiny_study(tmp_path_factory)


def assert_same_runs(study_dir, local_dir):
    """study_dir holds the tiny study's runs, completed, with bitwise the experiences (timings aside) and test RMSEs
    of local_dir's."""
    assert sorted(p.name for p in (study_dir / "runs").iterdir()) == sorted(RUN_IDS)
    times = {"train_time", "select_time", "push_time"}
    for name in RUN_IDS:
        ours, local = RunFolder(study_dir / "runs" / name), RunFolder(local_dir / "runs" / name)
        assert ours.status() == "completed"
        assert [repr({k: v for k, v in e.items() if k not in times}) for e in ours.experiences()] == \
            [repr({k: v for k, v in e.items() if k not in times}) for e in local.experiences()]
        assert metrics(study_dir / "runs" / name)[1].tolist() == metrics(local_dir / "runs" / name)[1].tolist()
    assert len(list((study_dir / "logs").glob("group-*.log"))) == 2


def test_the_study_on_a_local_ray_instance_gives_the_runs_of_the_local_path(tiny_study, tmp_path, monkeypatch):
    """`--ray local` (a real Ray instance of 2 CPUs, each group a Ray task whose run folders come back as an
    archive): the same runs, bitwise, as the local process pool."""
    study_dir, _ = tiny_study
    monkeypatch.setenv("HOME", str(tmp_path / "home"))  # ray.init writes ~/.ray/auth_token: not the user's
    status, output = cli("run", *TINY, "--study-dir", tmp_path, "--ray", "local")
    assert status == 0, output
    assert "on Ray (local)" in output and "4 ran, 0 skipped (completed before), 0 failed" in output
    assert_same_runs(tmp_path, study_dir)


@pytest.fixture(scope="module")
def ray_head(tmp_path_factory):
    """A cluster started apart as docs/STUDIES.md says, `ray start --head`, which turns token authentication on with
    the token `ray get-auth-token --generate` put in ~/.ray/auth_token (a HOME of its own); (its address, the
    environment of a driver on the head node). Stopped through its `--block` process: `ray stop` would stop every
    Ray process on this machine."""
    home, session = tmp_path_factory.mktemp("home"), tmp_path_factory.mktemp("ray")
    env = {k: v for k, v in os.environ.items() if k not in RAY_AUTH_ENV} | {"HOME": str(home)}
    subprocess.run([VENV_BIN / "ray", "get-auth-token", "--generate"], env=env, check=True, capture_output=True)
    with socket.socket() as probe:
        probe.bind(("127.0.0.1", 0))
        port = probe.getsockname()[1]
    log = session / "head.log"
    with open(log, "w") as out:
        head = subprocess.Popen([VENV_BIN / "ray", "start", "--head", f"--port={port}", "--num-cpus=2",
                                 "--disable-usage-stats", "--include-dashboard=false", f"--temp-dir={session}",
                                 "--block"], env=env, stdout=out, stderr=subprocess.STDOUT)
    try:
        deadline = time.monotonic() + RAY_START_TIMEOUT_S
        while "Ray runtime started" not in log.read_text():
            assert head.poll() is None and time.monotonic() < deadline, log.read_text()
            time.sleep(POLL_S)
        assert "Token authentication is enabled" in log.read_text()
        yield f"127.0.0.1:{port}", env
    finally:
        head.terminate()
        head.wait(timeout=RAY_START_TIMEOUT_S)


def study_on(address, env, study_dir):
    """musel-study run of the tiny study on the Ray cluster at address, as a user runs it (a process of its
    own, so that no Ray state of this one comes along)."""
    return subprocess.run([VENV_BIN / "musel-study", "run", *TINY, "--study-dir", study_dir,
                           "--ray", address], env=env, capture_output=True, text=True, timeout=STUDY_TIMEOUT_S)


def test_the_study_on_a_cluster_started_apart_gives_the_runs_of_the_local_path(tiny_study, ray_head, tmp_path):
    """`--ray HEAD:PORT` on a cluster that `ray start --head` set up with token authentication: the driver uses the
    same token, and the runs are bitwise those of the local process pool."""
    address, env = ray_head
    result = study_on(address, env, tmp_path)
    assert result.returncode == 0, result.stdout + result.stderr
    assert "4 ran, 0 skipped (completed before), 0 failed" in result.stdout
    assert_same_runs(tmp_path, tiny_study[0])


def test_a_missing_or_wrong_token_is_one_line_and_nonzero(ray_head, tmp_path):
    address, env = ray_head
    token = (Path(env["HOME"]) / ".ray" / "auth_token").read_text()
    for name, driver_env, cause in (
            ("wrong", env | {"RAY_AUTH_TOKEN": "0" * len(token)},
             "refused this driver's authentication token (from RAY_AUTH_TOKEN)"),
            ("missing", env | {"HOME": str(tmp_path)}, "requires an authentication token and this driver has none")):
        result = study_on(address, driver_env, tmp_path / name)
        assert result.returncode == 2, result.stdout + result.stderr
        assert result.stderr.splitlines() == [
            f"musel-study: error: the Ray cluster at {address!r} {cause}: {ray_cluster.TOKEN_HOW}"]
