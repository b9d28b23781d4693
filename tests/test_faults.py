"""Node faults mid-run: with start_nodes.sh --supervise, killed nodes come back, musel-run reconnects, rebuilds the
learner's and selector's state from the log, and the run ends with the dataset of an uninterrupted run."""
import subprocess
import threading

import numpy as np

from conftest import REPO, VENV_BIN, graph_domain
from logutil import kill_when
from runutil import musel_run_here
from musel_ros.run.folder import RunFolder

N_ITER = 80
RUN = ["--n-iter", str(N_ITER), "--grid", "2", "3", "3", "--eval-every", "40", "--seed", "5", "--no-progress"]
COLUMNS = ("iteration", "alpha", "pos_x", "pos_y", "effect_dx", "effect_dy")


def dataset(run_dir):
    return np.array([[row[c] for c in COLUMNS] for row in RunFolder(run_dir).experiences()])


def test_killed_learner_and_sim_are_restarted_and_the_run_loses_nothing(tmp_path):
    logs, runs = tmp_path / "nodes", tmp_path / "runs"
    domain = graph_domain()
    process = subprocess.Popen(
        ["bash", str(REPO / "scripts" / "start_nodes.sh"), "--domain-id", domain, "--supervise", "2",
         "--log-dir", str(logs), "--", str(VENV_BIN / "musel-run"), *RUN, "--runs-dir", str(runs),
         "--run-id", "faulty", "--call-timeout", "5", "--reconnect-timeout", "90"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    log, kills = runs / "faulty" / "experiences.mcap", []

    def inject():
        kill_when(log, 15, logs / "learner_node.pid", kills)
        kill_when(log, 50, logs / "sim_node.pid", kills)

    injector = threading.Thread(target=inject)
    injector.start()
    out, err = process.communicate(timeout=600)
    injector.join()
    assert process.returncode == 0, err
    assert kills == [15, 50], "both faults were injected while the run was going"
    assert err.count("reconnected, state rebuilt from the log") == 2, err
    assert "learner_node exited; restarted" in err and "sim_node exited; restarted" in err

    reference = musel_run_here("--in-process", *RUN, "--runs-dir", runs, "--run-id", "reference")
    assert reference.returncode == 0, reference.stderr
    faulty = dataset(runs / "faulty")
    assert faulty.shape == (N_ITER + 1, len(COLUMNS)), "no experience lost or duplicated"
    assert np.array_equal(faulty, dataset(runs / "reference"))
