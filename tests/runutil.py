"""musel-run's own code in the test's process, for the reference runs a test compares a graph run, a lockstep group
or a resumed run with, and for in-process resumes.

`musel_run_here(*argv)` calls musel_ros.orchestrator.main(argv): the options, the run and the folder of
`musel-run ARGV`, without a new interpreter importing torch, gpytorch, pybullet and matplotlib for each run (about
3 s of CPU, most of a short reference run's cost). The test processes carry the pinned numerics as every musel-run
does (the venv's site hook), so the run is the one a `musel-run` process gives, as the tests that compare it with
one (graph, group, resume) check. Tests of the command itself (its exit codes and lines, signals, SIGKILL) start it
as a process, and so do runs of a task with state of its own loaded from a file (tests/tasks/flaky.py): a process
loads a task file once (musel_ros.tasks.load_task), so two runs here would share that state.
"""
from __future__ import annotations

import contextlib
import io
import subprocess

import torch

from musel_ros import orchestrator


def musel_run_here(*argv) -> subprocess.CompletedProcess:
    """main(argv) with its output captured, as subprocess.run would give it (returncode, stdout, stderr); the torch
    thread count it sets (one, as learner_node) is given back afterwards."""
    args = [str(a) for a in argv]
    out, err = io.StringIO(), io.StringIO()
    threads = torch.get_num_threads()
    try:
        with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
            try:
                status = orchestrator.main(args)
            except SystemExit as exc:  # a usage error: argparse exits
                status = exc.code if isinstance(exc.code, int) else 1
    finally:
        torch.set_num_threads(threads)
    return subprocess.CompletedProcess(["musel-run", *args], status, out.getvalue(), err.getvalue())
