"""Where the suite's CPU goes. On two cores the suite is CPU-bound, so its time is its CPU (issue 20, item 6).

- Every session ends with the machine's CPU over it, from /proc/stat (busy, idle, steal): a slow run then says
  whether it needed more CPU or got less of it (other load, a slow hour of the machine).
- `pytest --record-suite=FILE` appends the session's wall time, outcome counts and machine CPU to FILE (JSON, the
  last SUITE_RECORDS sessions): the suite's timings as data (results/suite_runs.json), not sentences in a README.
  FILE goes with `=`: an existing FILE given apart is taken for a test path, and then pytest does not load
  tests/conftest.py, whose options these are.
- `pytest --record-cpu=FILE` writes each test's CPU as JSON: its process's (every thread of the worker) and its
  children's (getrusage: the nodes, runs and groups reaped while it ran, nearly always its own), setup, call and
  teardown summed, per test and per file, costliest first. Workers hand their numbers to the controller in the
  reports' user_properties. A process that no ancestor of the test waited for is not counted (start_nodes.sh's
  nodes often are not), so for the graph tests the record is a lower bound; the machine line counts everything.

tests/conftest.py registers this module as a plugin.
"""
from __future__ import annotations

import json
import os
import resource
import subprocess
import time
from collections import defaultdict
from pathlib import Path

import pytest

PROPERTY = "cpu_s"  # (own, children) seconds of one test phase, in report.user_properties
MACHINE_AT_START = pytest.StashKey[dict | None]()
PHASE_START = pytest.StashKey[tuple[float, float]]()
SESSION_START = pytest.StashKey[float]()
SESSION_COMMIT = pytest.StashKey[str]()
SUITE_RECORDS = 30


def machine_cpu_seconds() -> dict[str, float] | None:
    """The whole machine's CPU time so far by state, from /proc/stat's first line (None where there is none)."""
    try:
        fields = Path("/proc/stat").read_text().split("\n", 1)[0].split()[1:9]
        user, nice, system, idle, iowait, irq, softirq, steal = (int(f) / os.sysconf("SC_CLK_TCK") for f in fields)
    except (OSError, ValueError):  # no /proc, or a first line of another form
        return None
    return {"busy": user + nice + system + irq + softirq, "idle": idle + iowait, "steal": steal}


def process_cpu_seconds() -> tuple[float, float]:
    """(this process's CPU, its waited-for children's CPU) so far."""
    own, children = resource.getrusage(resource.RUSAGE_SELF), resource.getrusage(resource.RUSAGE_CHILDREN)
    return own.ru_utime + own.ru_stime, children.ru_utime + children.ru_stime


def recording(config) -> bool:
    return config.getoption("record_cpu") is not None


def is_controller(config) -> bool:
    return not hasattr(config, "workerinput")


def pytest_sessionstart(session):
    session.config.stash[MACHINE_AT_START] = machine_cpu_seconds()
    session.config.stash[SESSION_START] = time.monotonic()
    if session.config.getoption("record_suite"):  # the code under test, before the session writes its records
        session.config.stash[SESSION_COMMIT] = _commit(session.config.rootpath)


@pytest.hookimpl(tryfirst=True)
def pytest_runtest_setup(item):
    if recording(item.config):
        item.stash[PHASE_START] = process_cpu_seconds()


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_makereport(item, call):
    """Each phase's CPU, from the end of the last phase (or the start of setup) to the end of this one."""
    outcome = yield
    if recording(item.config) and PHASE_START in item.stash:
        now = process_cpu_seconds()
        start = item.stash[PHASE_START]
        item.stash[PHASE_START] = now
        outcome.get_result().user_properties.append((PROPERTY, (now[0] - start[0], now[1] - start[1])))


_tests: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])


def pytest_runtest_logreport(report):
    for name, value in report.user_properties:
        if name == PROPERTY:
            _tests[report.nodeid][0] += value[0]
            _tests[report.nodeid][1] += value[1]


def pytest_sessionfinish(session):
    config = session.config
    if not (recording(config) and is_controller(config)):
        return
    files: dict[str, list[float]] = defaultdict(lambda: [0.0, 0.0])
    for nodeid, (own, children) in _tests.items():
        files[nodeid.split("::")[0]][0] += own
        files[nodeid.split("::")[0]][1] += children

    def table(costs):
        ranked = sorted(costs.items(), key=lambda kv: -sum(kv[1]))
        return {name: {"own_s": round(own, 2), "children_s": round(children, 2)} for name, (own, children) in ranked}

    Path(config.getoption("record_cpu")).write_text(json.dumps({
        "what": "CPU seconds per test and per file: the test process's own and its waited-for children's "
                "(getrusage), setup + call + teardown",
        "total_s": round(sum(own + children for own, children in _tests.values()), 1),
        "files": table(files), "tests": table(_tests)}, indent=1) + "\n")


def pytest_terminal_summary(terminalreporter, config):
    start, end = config.stash.get(MACHINE_AT_START, None), machine_cpu_seconds()
    if not is_controller(config):
        return
    used = {state: round(end[state] - start[state], 1) for state in end} if start and end else None
    if used:
        terminalreporter.write_line(f"machine CPU during the session ({os.cpu_count()} cores): "
                                    + ", ".join(f"{state} {seconds:.0f} s" for state, seconds in used.items()))
    if config.getoption("record_suite"):
        counts = {outcome: len(terminalreporter.stats.get(outcome, [])) for outcome in ("passed", "failed", "skipped",
                                                                                         "error")}
        record_suite(Path(config.getoption("record_suite")), {
            "finished": time.strftime("%Y-%m-%dT%H:%M:%S%z"), "commit": config.stash[SESSION_COMMIT],
            "wall_s": round(time.monotonic() - config.stash[SESSION_START], 1), **counts,
            "workers": getattr(config.option, "numprocesses", None), "cores": os.cpu_count(), "machine_cpu_s": used})


def record_suite(path: Path, session: dict) -> None:
    """Append one session to the record at path (the last SUITE_RECORDS kept)."""
    try:
        runs = json.loads(path.read_text())["sessions"]
    except (OSError, ValueError, KeyError):
        runs = []
    path.write_text(json.dumps({"what": "test-suite sessions recorded with pytest --record-suite: wall time, "
                                        "outcomes, the machine's CPU over the session (busy, idle, steal)",
                                "sessions": [*runs, session][-SUITE_RECORDS:]}, indent=1) + "\n")


def _commit(root: Path) -> str:
    done = subprocess.run(["git", "-C", str(root), "describe", "--always", "--dirty"], capture_output=True, text=True)
    return done.stdout.strip() or "unknown"
