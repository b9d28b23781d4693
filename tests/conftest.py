"""Test isolation: ROS domains of our own on loopback, and a private cache directory for test grids; the order the
workers take the test files in; and the suite's CPU accounting (tests/cpu_accounting.py, registered here).

The suite runs in pytest-xdist workers (gw0, gw1, ...; pyproject.toml), each a process with its own block of
DOMAINS_PER_WORKER domain ids: the first free one for the nodes a test spins in this process, the others, in turn, for
the graphs tests start in subprocesses (`graph_domain()`), so that no two workers' graphs ever meet. A session's
blocks start at an offset drawn from its run id, so two sessions on one host most likely differ too; and as that is
not sure, nor is an offset any use against another graph on the machine (a `make run`, a node left serving), a
domain is taken only when musel_ros.ros.domains finds no port of it bound, and held by a claim (a bound port of its
own) from then on: the process's own domain for the whole session, a graph's until the next `graph_domain()`.

The workers take the files costliest first (longest processing time first, `--no-loadscope-reorder` in
pyproject.toml): by the seconds each file took when tests/file_seconds.json was last recorded (`pytest
--record-file-seconds`), a file not in it first of all. xdist's own order (files with the most tests first) left
the few long single-test files (sigterm, push memory) to the end, one worker running them while the other idled.
"""
import hashlib
import itertools
import json
import os
import signal
import sys
from collections import defaultdict
from pathlib import Path

import pytest

import cpu_accounting
from musel_ros.ros.domains import claim_free

DOMAINS_PER_WORKER = 8
MAX_WORKERS = 4            # workers of one session with blocks of their own (-n 3 in pyproject.toml)
SESSION_OFFSETS = 3        # x MAX_WORKERS x DOMAINS_PER_WORKER + 1 <= 101, the ROS docs' safe ids on Linux


def _block() -> range:
    """This process's block of domain ids: by its xdist worker and its session's run id."""
    worker = int(os.environ.get("PYTEST_XDIST_WORKER", "gw0").removeprefix("gw")) % MAX_WORKERS
    session = os.environ.get("PYTEST_XDIST_TESTRUNUID") or str(os.getpid())
    offset = int(hashlib.sha256(session.encode()).hexdigest(), 16) % SESSION_OFFSETS
    first = 1 + (offset * MAX_WORKERS + worker) * DOMAINS_PER_WORKER
    return range(first, first + DOMAINS_PER_WORKER)


BLOCK = _block()
# The domain of the nodes this process spins: the block's first id, or the next free one where another graph (or
# another session's worker, by its claim) is on it; claimed for the whole session. The controller process, which
# imports this file too, claims one as well (it spins no node, and costs a worker at most one id of its block).
FIRST_DOMAIN, _own_claim = claim_free(BLOCK)
_graph_domains = itertools.cycle([domain for domain in BLOCK if domain != FIRST_DOMAIN])
_graph_claim = None


def graph_domain() -> str:
    """A ROS domain id of this worker's block for a graph a test starts in subprocesses (start_nodes.sh): the next
    one that no process on this machine is on (the graph of an earlier test still stopping, another session's, any
    other), claimed until the next call; the test fails when none of the block is free."""
    global _graph_claim
    if _graph_claim is not None:
        _graph_claim.close()
        _graph_claim = None
    try:
        domain, _graph_claim = claim_free(next(_graph_domains) for _ in range(DOMAINS_PER_WORKER - 1))
    except ValueError as exc:
        pytest.fail(f"no ROS domain for a graph: {exc} (graph_domain, tests/conftest.py)", pytrace=False)
    return str(domain)


# A test process started with SIGINT ignored (a background job of a non-interactive shell) would hand that on to
# every run and node it starts, and the tests that stop them with SIGINT (Ctrl-C) would wait in vain.
if signal.getsignal(signal.SIGINT) is signal.SIG_IGN:
    signal.signal(signal.SIGINT, signal.default_int_handler)

# Before rclpy loads: this process's domain and loopback discovery, so that concurrent workers, test sessions and
# other graphs on this machine never see each other. A worker always takes its own block's: it inherits the
# environment of the controller, which imported this file too and set its own.
if "PYTEST_XDIST_WORKER" in os.environ:
    os.environ["ROS_DOMAIN_ID"] = str(FIRST_DOMAIN)
else:
    os.environ.setdefault("ROS_DOMAIN_ID", str(FIRST_DOMAIN))
os.environ["ROS_AUTOMATIC_DISCOVERY_RANGE"] = "LOCALHOST"

REPO = Path(__file__).resolve().parents[1]
VENV_BIN = Path(sys.executable).parent
FILE_SECONDS = Path(__file__).with_name("file_seconds.json")


def pytest_addoption(parser):
    parser.addoption("--record-file-seconds", action="store_true",
                     help=f"write each test file's seconds (setup, call, teardown) to {FILE_SECONDS.name}")
    parser.addoption("--record-suite", metavar="FILE", default=None,
                     help="append the session's wall time, outcomes and machine CPU to FILE as JSON "
                          "(tests/cpu_accounting.py; this project's record: results/suite_runs.json)")
    parser.addoption("--record-cpu", metavar="FILE", default=None,
                     help="write each test's and each file's CPU (its process's and its children's) to FILE as JSON "
                          "(tests/cpu_accounting.py)")


def pytest_configure(config):
    if not config.pluginmanager.has_plugin("cpu_accounting"):  # also given as -p cpu_accounting
        config.pluginmanager.register(cpu_accounting, "cpu_accounting")


def test_file(nodeid: str) -> str:
    return nodeid.split("::")[0]


def pytest_collection_modifyitems(config, items):
    """Costliest files first; within a file, its own order (the sort is stable and a file has one cost)."""
    seconds = json.loads(FILE_SECONDS.read_text()) if FILE_SECONDS.exists() else {}
    unknown = max(seconds.values(), default=0.0) + 1.0
    items.sort(key=lambda item: -seconds.get(test_file(item.nodeid), unknown))


_file_seconds: dict[str, float] = defaultdict(float)


def pytest_runtest_logreport(report):
    _file_seconds[test_file(report.nodeid)] += report.duration


def pytest_sessionfinish(session):
    """With --record-file-seconds, the controller (or a run without workers) writes what every file took."""
    if session.config.getoption("record_file_seconds") and not hasattr(session.config, "workerinput"):
        costs = {name: round(s, 1) for name, s in sorted(_file_seconds.items(), key=lambda kv: -kv[1])}
        FILE_SECONDS.write_text(json.dumps(costs, indent=1) + "\n")


@pytest.fixture(scope="session", autouse=True)
def private_cache(tmp_path_factory):
    os.environ["MUSEL_CACHE_DIR"] = str(tmp_path_factory.mktemp("musel-cache"))
    yield


@pytest.fixture
def ros_context():
    """An rclpy context of the test's own (Jazzy has no `with rclpy.init()`)."""
    import rclpy

    context = rclpy.context.Context()
    rclpy.init(context=context)
    yield context
    rclpy.shutdown(context=context)
