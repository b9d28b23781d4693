"""--resume: a run killed mid-way continues from its log and ends with the dataset of an uninterrupted run, in-process
and on the graph."""
import os
import signal
import subprocess
from collections import Counter

import numpy as np
import pytest
import yaml

from conftest import REPO, VENV_BIN, graph_domain
from logutil import wait_for_experiences
from runutil import musel_run, musel_run_here
from musel_ros.log.reader import read_log
from musel_ros.run.folder import RunFolder

N_ITER = 50
RUN = ["--in-process", "--n-iter", str(N_ITER), "--grid", "2", "3", "3", "--eval-every", "25", "--seed", "4",
       "--no-progress"]
COLUMNS = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy")
LOGGED_BEFORE_KILL = 12  # experiences a run has logged when it is SIGKILLed


def dataset(run_dir):
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()])


@pytest.fixture(scope="module")
def uninterrupted(tmp_path_factory):
    runs = tmp_path_factory.mktemp("uninterrupted")
    assert musel_run_here(*RUN, "--runs-dir", runs, "--run-id", "ref").returncode == 0
    return runs / "ref"


def sigkill_mid_run(command: list[str], run_dir, env=None):
    """Start a run and SIGKILL it once it has logged LOGGED_BEFORE_KILL experiences: its log has no summary, only
    recoverable chunks."""
    process = subprocess.Popen(command, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, env=env)
    log = run_dir / "experiences.mcap"
    assert wait_for_experiences(log, LOGGED_BEFORE_KILL), f"{log} never held {LOGGED_BEFORE_KILL} experiences"
    process.send_signal(signal.SIGKILL)
    process.wait()
    contents = read_log(log)
    assert not contents.complete and LOGGED_BEFORE_KILL <= len(contents.on("/musel/experience")) < N_ITER + 1


@pytest.fixture(scope="module")
def killed(tmp_path_factory):
    runs = tmp_path_factory.mktemp("killed")
    sigkill_mid_run([str(VENV_BIN / "musel-run"), *RUN, "--runs-dir", str(runs), "--run-id", "run"], runs / "run")
    return runs / "run"


def test_resume_after_sigkill_gives_the_uninterrupted_dataset(uninterrupted, killed):
    result = musel_run_here("--resume", killed)
    assert result.returncode == 0, result.stderr
    assert "resumed after iteration" in result.stderr
    assert len(RunFolder(killed).log_segments()) == 2
    resumed, reference = dataset(killed), dataset(uninterrupted)
    assert resumed.shape == (N_ITER + 1, len(COLUMNS))
    assert np.array_equal(resumed, reference)
    summary = yaml.safe_load((killed / "summary.yaml").read_text())
    assert summary["completed"] and summary["experiences"] == N_ITER + 1
    reference_metrics = (uninterrupted / "metrics.csv").read_text().splitlines()
    resumed_metrics = (killed / "metrics.csv").read_text().splitlines()
    assert [line.split(",")[:4] for line in resumed_metrics] == [line.split(",")[:4] for line in reference_metrics]
    assert_a_bag_of_every_segment(killed)


def assert_a_bag_of_every_segment(run_dir):
    """rosbags' rosbag2 Reader opens the folder through its metadata.yaml and reads, from both segments (the killed
    one repaired), every message that reading the files by scanning finds."""
    from rosbags.rosbag2 import Reader

    segments = RunFolder(run_dir).log_segments()
    scanned = Counter(topic for path in segments for topic, _, _ in read_log(path).messages)
    with Reader(run_dir) as bag:
        assert Counter(c.topic for c, _, _ in bag.messages()) == scanned
        assert {c.topic: c.msgcount for c in bag.connections} == scanned
        assert bag.message_count == sum(scanned.values())
    info = yaml.safe_load((run_dir / "metadata.yaml").read_text())["rosbag2_bagfile_information"]
    assert info["relative_file_paths"] == [p.name for p in segments]


def test_resume_refuses_a_log_that_does_not_match_its_configuration(uninterrupted, tmp_path):
    tampered = tmp_path / "tampered"
    tampered.mkdir()
    for name in ("experiences.mcap", "metrics.csv"):
        (tampered / name).write_bytes((uninterrupted / name).read_bytes())
    config = yaml.safe_load((uninterrupted / "config.yaml").read_text())
    config["run"]["strategy"] = "md"
    (tampered / "config.yaml").write_text(yaml.safe_dump(config))
    result = musel_run("--resume", str(tampered), "--no-progress")
    lines = [line for line in result.stderr.splitlines() if line.startswith("musel-run: error")]
    assert result.returncode == 1 and len(lines) == 1 and "the replay selects" in lines[0]


def test_resume_of_a_folder_that_is_not_a_run_exits_with_one_line(tmp_path):
    result = musel_run("--resume", str(tmp_path / "nothing"))
    lines = [line for line in result.stderr.splitlines() if line.strip() and "pybullet" not in line]
    assert result.returncode == 2 and len(lines) == 1 and "cannot resume" in lines[0]


def test_the_study_reads_every_log_segment_of_a_resumed_run(uninterrupted, killed, tmp_path):
    """Histograms, boundary counts and LP profiles read a resumed run through RunFolder: all its segments, with the
    same selections as the uninterrupted run (its first segment alone holds only the iterations before the kill)."""
    from musel_ros.study.tables import discover_runs
    from musel_ros.study.analysis import lp_profiles, selected_positions

    if len(RunFolder(killed).log_segments()) < 2:
        assert musel_run_here("--resume", killed).returncode == 0
    study = tmp_path / "study"
    (study / "runs").mkdir(parents=True)
    for name, run in (("resumed", killed), ("reference", uninterrupted)):
        (study / "runs" / name).symlink_to(run)
    runs = {run.run_id: run for run in discover_runs(study)[0]}
    resumed, reference = selected_positions(runs["resumed"]), selected_positions(runs["reference"])
    assert len(resumed[0]) == N_ITER and np.array_equal(resumed[1], reference[1])
    first_segment = read_log(RunFolder(killed).log_segments()[0]).on("/musel/experience")
    assert len(first_segment) < N_ITER  # so the equality above needed the later segment
    profiles = lp_profiles([runs["resumed"]])
    assert max(row["iteration"] for row in profiles) > max((m.iteration for m in read_log(
        RunFolder(killed).log_segments()[0]).on("/musel/selector/learning_progress")), default=0)


def test_an_evaluation_lost_to_the_interruption_is_redone(tmp_path):
    """A run stopped between an evaluation iteration's push and its evaluation: --resume evaluates it first, and
    gives the evaluation the run had made."""
    cut = tmp_path / "runs" / "cut"
    assert musel_run_here("--in-process", "--n-iter", "20", "--grid", "2", "3", "3", "--eval-every", "10", "--seed",
                          "2", "--no-progress", "--runs-dir", cut.parent, "--run-id", cut.name).returncode == 0
    lost = RunFolder(cut).evaluations()[-1]
    metrics = (cut / "metrics.csv").read_text().splitlines()
    (cut / "metrics.csv").write_text("\n".join(metrics[:-1]) + "\n")  # the evaluation at 20 was lost
    result = musel_run_here("--resume", cut)
    assert result.returncode == 0, result.stderr
    redone = RunFolder(cut).evaluations()
    assert [e.iteration for e in redone] == [10, 20] and lost.iteration == 20
    assert redone[-1].rmse == lost.rmse  # the same model, evaluated after the replay


def test_a_graph_run_sigkilled_and_resumed_on_the_same_graph_gives_the_uninterrupted_dataset(uninterrupted, tmp_path):
    """The same run on the graph (start_nodes.sh), SIGKILLed mid-run and resumed with --resume on the same nodes:
    every row equals the uninterrupted in-process run, the ones after the stop too, although the sim has pushed
    other inputs (the killed run's) in between: a push's effect depends on its input alone."""
    env = {**os.environ, "ROS_DOMAIN_ID": graph_domain()}
    graph = subprocess.Popen(["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", env["ROS_DOMAIN_ID"],
                              "--log-dir", str(tmp_path / "nodes")], stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, env=env)
    on_graph = [arg for arg in RUN if arg != "--in-process"]
    try:
        sigkill_mid_run([str(VENV_BIN / "musel-run"), *on_graph, "--runs-dir", str(tmp_path), "--run-id", "graph"],
                        tmp_path / "graph", env=env)
        result = musel_run("--resume", str(tmp_path / "graph"), env=env)
    finally:
        graph.terminate()
        graph.wait(timeout=60)
    assert result.returncode == 0, result.stderr
    assert "resumed after iteration" in result.stderr
    assert RunFolder(tmp_path / "graph").config()["mode"] == "graph"
    assert np.array_equal(dataset(tmp_path / "graph"), dataset(uninterrupted))
