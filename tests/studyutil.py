"""The tiny real study that the study tests share (tests/test_study.py, tests/test_study_ray.py), made once per test
session, and the CLI's own code path to run it: musel-study's main(argv) in this process."""
import contextlib
import csv
import fcntl
import io
import os
import shutil

import numpy as np

from musel_ros.study import cli as study_cli

TINY = ["--preset", "quick", "--tasks", "one_sphere", "--strategies", "random", "musel", "--seeds", "2",
        "--n-iter", "6", "--eval-every", "3", "--grid", "2", "3", "3", "--lp-log-every", "1", "--workers", "2",
        "--no-progress"]
RUN_IDS = [f"one_sphere-{s}-s{seed}" for s in ("random", "musel") for seed in (0, 1)]


def cli(*argv) -> tuple[int, str]:
    """musel-study's main(argv) in this process: (exit status, stdout)."""
    buffer = io.StringIO()
    with contextlib.redirect_stdout(buffer):
        status = study_cli.main([str(a) for a in argv])
    return status, buffer.getvalue()


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def metrics(run_dir):
    rows = read_csv(run_dir / "metrics.csv")
    return np.array([int(r["iteration"]) for r in rows]), np.array([float(r["rmse"]) for r in rows])


def run_tiny_study(study_dir):
    """4 runs (random, musel x seeds 0, 1), 6 iterations each, on a 2x3x3 test grid, 2 workers: (study_dir, the
    CLI's output)."""
    status, output = cli("run", *TINY, "--study-dir", study_dir)
    assert status == 0, output
    return study_dir, output


def shared_tiny_study(tmp_path_factory, copy_to=None):
    """The tiny study of this test session: (its folder, the CLI's output). The first test file to ask makes it
    (run_tiny_study), under a lock that the session's other workers wait on, in the folder they share (pytest-xdist's
    workers: their basetemp's parent; a session without workers: its basetemp); the others read it. Read-only: a
    test that changes it asks for a copy of its own (copy_to, a folder that does not exist yet)."""
    base = tmp_path_factory.getbasetemp()
    shared = base.parent if "PYTEST_XDIST_WORKER" in os.environ else base
    study_dir, output = shared / "tiny-study", shared / "tiny-study-output.txt"
    with open(shared / "tiny-study.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)
        if not output.exists():
            output.write_text(run_tiny_study(study_dir)[1])
    if copy_to is None:
        return study_dir, output.read_text()
    shutil.copytree(study_dir, copy_to, symlinks=True)
    return copy_to, output.read_text()
