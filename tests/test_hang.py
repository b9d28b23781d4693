"""A node that exists but never answers (SIGSTOP) must not hang a run: the call timeout fires, the run waits for
the graph and goes on when the node continues (SIGCONT), or reports it in one line when it never does."""
import os
import signal
import subprocess
import threading
import time

import numpy as np

from conftest import REPO, VENV_BIN, graph_domain
from logutil import wait_for_experiences
from runutil import musel_run_here
from musel_ros.run.folder import RunFolder

N_ITER = 40
RUN = ["--n-iter", str(N_ITER), "--grid", "2", "3", "3", "--eval-every", "20", "--seed", "6", "--no-progress",
       "--call-timeout", "3"]


def stop_learner(log, pid_file, resume_after: float | None, done: list):
    """SIGSTOP the learner once the log holds 10 experiences; SIGCONT it after resume_after seconds (None: never)."""
    if wait_for_experiences(log, 10):
        pid = int(pid_file.read_text())
        os.kill(pid, signal.SIGSTOP)
        done.append(pid)
        if resume_after is not None:
            time.sleep(resume_after)
            os.kill(pid, signal.SIGCONT)


def run_with_a_stopped_learner(tmp_path, resume_after, reconnect_timeout):
    logs, runs = tmp_path / "nodes", tmp_path / "runs"
    domain = graph_domain()
    process = subprocess.Popen(
        ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--log-dir", str(logs), "--",
         str(VENV_BIN / "musel-run"), *RUN, "--runs-dir", str(runs), "--run-id", "stopped",
         "--reconnect-timeout", str(reconnect_timeout)], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    stopped = []
    injector = threading.Thread(target=stop_learner, args=(runs / "stopped" / "experiences.mcap",
                                                           logs / "learner_node.pid", resume_after, stopped))
    injector.start()
    try:
        out, err = process.communicate(timeout=300)
    finally:
        injector.join()
        for pid in stopped:  # never leave a stopped process behind
            try:
                os.kill(pid, signal.SIGCONT)
            except ProcessLookupError:
                pass
    assert stopped, "the learner was stopped while the run was going"
    return process.returncode, out, err, runs


def test_a_learner_that_stops_answering_and_continues_costs_nothing(tmp_path):
    status, out, err, runs = run_with_a_stopped_learner(tmp_path, resume_after=5.0, reconnect_timeout=60)
    assert status == 0, err
    assert "did not answer within 3 s" in err and "reconnected, state rebuilt from the log" in err
    reference = musel_run_here("--in-process", *RUN, "--runs-dir", runs, "--run-id", "reference")
    assert reference.returncode == 0, reference.stderr
    columns = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy")
    stopped, expected = (np.array([[r[c] for c in columns] for r in RunFolder(runs / name).experiences()])
                         for name in ("stopped", "reference"))
    assert np.array_equal(stopped, expected)
    assert [e.iteration for e in RunFolder(runs / "stopped").evaluations()] == [20, 40]


def test_a_learner_that_never_answers_again_is_reported_in_one_line(tmp_path):
    status, out, err, runs = run_with_a_stopped_learner(tmp_path, resume_after=None, reconnect_timeout=6)
    errors = [line for line in err.splitlines() if line.startswith("musel-run: error")]
    assert status != 0 and len(errors) == 1 and "/musel/learner/" in errors[0], err
    summary = RunFolder(runs / "stopped").summary()
    assert summary["completed"] is False and summary["experiences"] >= 10  # what was recorded is kept
