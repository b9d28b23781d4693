"""Which code made a run, for its config.yaml: the package's version and, where the package runs from a git
checkout, the checkout's commit and whether tracked files differ from it (a run of uncommitted changes cannot be
made again from its commit alone). An installed package (a wheel, a colcon install) has a version and no commit.
It is the code of the process that writes the record (musel-run); on the graph the nodes' own code is not in it, and
a new file not yet added to git does not count as a difference.
"""
from __future__ import annotations

import functools
import subprocess
from importlib import metadata
from pathlib import Path

DISTRIBUTION = "musel_ros"
PACKAGE_ROOT = Path(__file__).resolve().parent.parent  # the checkout's root when the package runs from one
GIT_TIMEOUT_S = 5.0


def _git(root: Path, *args: str) -> str | None:
    try:
        done = subprocess.run(["git", "--no-optional-locks", "-C", str(root), *args], capture_output=True, text=True,
                              timeout=GIT_TIMEOUT_S)  # no index.lock: a user's git commit beside a run must not fail
    except (OSError, subprocess.TimeoutExpired):  # no git, or a git that hangs on a network file system
        return None
    return done.stdout.strip() if done.returncode == 0 else None


def code_record(root: Path = PACKAGE_ROOT) -> dict:
    """{version, commit, modified}: commit and modified are None unless root is the top of a git work tree (a venv
    inside a checkout must not give the checkout's commit to the package installed in it)."""
    try:
        version = metadata.version(DISTRIBUTION)
    except metadata.PackageNotFoundError:
        version = None
    record = {"version": version, "commit": None, "modified": None}
    top = _git(root, "rev-parse", "--show-toplevel")
    if top is not None and Path(top).resolve() == root.resolve():
        status = _git(root, "status", "--porcelain", "--untracked-files=no")
        record["commit"] = _git(root, "rev-parse", "HEAD")
        record["modified"] = None if status is None else bool(status)
    return record


@functools.cache
def this_process() -> dict:
    """code_record() of the package this process runs, asked once: a lockstep group records it for each of its runs."""
    return code_record()
