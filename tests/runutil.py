"""musel-run in a test: as a process of its own (`musel_run`, as a user runs it), or its own code in the test's
process (`musel_run_here`), for the in-process reference runs a test compares a graph run, a lockstep group or a
resumed run with, and for in-process resumes.

`musel_run_here(*argv)` calls musel_ros.orchestrator.main(argv), the code of `musel-run ARGV`, without a new
interpreter importing torch, gpytorch, pybullet and matplotlib for each run (about 3 s of CPU, most of a short
reference run's cost). The test processes carry the pinned numerics as every musel-run does (the venv's site hook).
The tests that compare such a run with one made in a process of its own (graph nodes, groups, a SIGKILLed run's
first rows) would fail if a run depended on its process's history.

Not for: tests of the command itself (its exit codes and lines, signals, SIGKILL), graph runs (they would init
rclpy in the test's process), and runs of a task with state of its own loaded from a file (tests/tasks/flaky.py): a
process loads a task file once (musel_ros.run.task_refs.load_task), so two runs here would share that state. Those start
musel_run.
"""
from __future__ import annotations

import contextlib
import csv
import io
import subprocess
import sys

import torch

from conftest import VENV_BIN
from musel_ros import orchestrator
from musel_ros.run.execute import EXIT_INTERRUPTED


RUN_TIMEOUT_S = 300


def musel_run(*args, timeout: float = RUN_TIMEOUT_S, **kwargs) -> subprocess.CompletedProcess:
    """`musel-run ARGS` as a process of its own, its output captured (kwargs: subprocess.run's, e.g. env)."""
    return subprocess.run([str(VENV_BIN / "musel-run"), *map(str, args)], capture_output=True, text=True,
                          timeout=timeout, **kwargs)


def musel_run_here(*argv) -> subprocess.CompletedProcess:
    """main(argv) with its Python output captured (returncode, stdout, stderr, as subprocess.run gives them; what C
    libraries write to the file descriptors is not captured). sys.argv is musel-run's for the call, as config.yaml
    records it; the torch thread count main sets (one, as learner_node) is given back afterwards. A Ctrl-C during
    the run stops the test session, as it would with the run in a process of its own."""
    args = [str(a) for a in argv]
    out, err = io.StringIO(), io.StringIO()
    threads, saved_argv = torch.get_num_threads(), sys.argv
    sys.argv = ["musel-run", *args]
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = orchestrator.main(args)
            except SystemExit as exc:  # a usage error: argparse exits with its status and has written its line
                status = exc.code if isinstance(exc.code, int) else 0 if exc.code is None else 1
    except BaseException as exc:
        exc.add_note(f"musel-run {' '.join(args)} wrote:\n{err.getvalue()}")
        raise
    finally:
        sys.argv = saved_argv
        torch.set_num_threads(threads)
    if status == EXIT_INTERRUPTED:
        raise KeyboardInterrupt
    return subprocess.CompletedProcess(["musel-run", *args], status, out.getvalue(), err.getvalue())


def musel_model_predict(folder, inputs, out) -> list[dict]:
    """`musel-model predict FOLDER --inputs INPUTS --out OUT` as a user runs it: OUT's rows (the test fails with
    the command's line when it refuses)."""
    done = subprocess.run([str(VENV_BIN / "musel-model"), "predict", str(folder), "--inputs", str(inputs), "--out",
                           str(out)], capture_output=True, text=True, timeout=RUN_TIMEOUT_S)
    assert done.returncode == 0, done.stderr
    with open(out, newline="") as f:
        return list(csv.DictReader(f))
