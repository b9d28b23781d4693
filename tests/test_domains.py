"""A ROS domain is taken only when no process on this machine is on it (musel_ros.ros.domains): the RTPS port formula
against the numbers the spec gives, the kernel's UDP table against sockets bound here, a real sim_node making its
domain busy until it ends, and the tests (tests/conftest.py) and `start_nodes.sh --domain-id auto` choosing around
a busy domain (issue 37: a one_sphere sim_node left serving on domain 76 met a test's graph)."""
import itertools
import os
import signal
import socket
import subprocess
import sys
import time

import pytest

import conftest
from conftest import BLOCK, DOMAINS_PER_WORKER, FIRST_DOMAIN, REPO, VENV_BIN, graph_domain
from musel_ros.ros.domains import (LAST_DOMAIN, bound_udp_ports, claim, claim_free, domain_in_use, free_domain,
                                   ports_of, well_known_port)

NODE_UP_S = 30  # a sim_node binds its ports at rclpy.init, under a second here; generous for a loaded machine
POLL_S = 0.05


def cli(*args) -> subprocess.CompletedProcess:
    return subprocess.run([str(VENV_BIN / "python"), "-m", "musel_ros.ros.domains", *args], capture_output=True,
                          text=True, timeout=30)


def wait_until(condition, timeout: float, what: str, process=None):
    deadline = time.monotonic() + timeout
    while not condition():
        assert process is None or process.poll() is None, f"the process exited ({process.returncode}) before {what}"
        assert time.monotonic() < deadline, f"not {what} after {timeout} s"
        time.sleep(POLL_S)


@pytest.mark.parametrize("domain, traffic, participant, port", [
    # DDSI-RTPS 2.2 9.6.1.1 with PB 7400, DG 250, PG 2, d0..d3 = 0, 10, 1, 11, worked by hand
    (0, "discovery multicast", 0, 7400), (0, "discovery unicast", 0, 7410), (0, "user multicast", 0, 7401),
    (0, "user unicast", 0, 7411), (0, "discovery unicast", 1, 7412), (0, "user unicast", 1, 7413),
    (0, "discovery multicast", 5, 7400),  # multicast: one port for every participant of the domain
    (76, "discovery multicast", 0, 26400), (76, "discovery unicast", 0, 26410), (76, "user unicast", 0, 26411),
    (76, "user unicast", 2, 26415), (232, "user unicast", 0, 65411),
])
def test_the_port_formula_gives_the_specs_numbers(domain, traffic, participant, port):
    assert well_known_port(domain, traffic, participant) == port
    assert port in ports_of(domain)


def test_a_domain_spans_its_250_ports_and_ids_stop_where_ports_do():
    assert ports_of(0) == range(7400, 7650) and ports_of(76) == range(26400, 26650)
    assert ports_of(75).stop == ports_of(76).start  # the spans tile: a port tells its one domain
    assert LAST_DOMAIN == 232 and ports_of(232) == range(65400, 65536)  # the ROS docs: 232 is the highest
    for domain in (-1, 233):
        with pytest.raises(ValueError, match="0..232"):
            ports_of(domain)


def test_the_bound_ports_are_the_kernels(tmp_path):
    table = tmp_path / "udp"
    table.write_text("  sl  local_address rem_address   st tx_queue rx_queue tr tm->when retrnsmt   uid\n"
                     " 9660: 00000000:672B 00000000:0000 07 00000000:00000000 00:00000000 00000000     0\n"
                     "15916: 020200C0:BF9B 00000000:0000 07 00000000:00000000 00:00000000 00000000     0\n")
    assert bound_udp_ports([table, tmp_path / "udp6"]) == {0x672B, 0xBF9B} == {26411, 49051}
    with pytest.raises(OSError, match="no way to tell"):
        bound_udp_ports([tmp_path / "none"])
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as sock:
        sock.bind(("127.0.0.1", 0))
        assert sock.getsockname()[1] in bound_udp_ports()


def test_a_claim_makes_a_domain_busy_to_everyone_else_until_it_is_closed():
    domain, held = claim_free(d for d in BLOCK if d != FIRST_DOMAIN)
    try:
        assert domain_in_use(domain) and claim(domain) is None  # binding is atomic: one claim per domain
        with pytest.raises(ValueError, match=f"every ROS domain of {domain} is in use on this machine"):
            free_domain([domain, domain])
        result = cli("--from", str(domain), "--to", str(domain))
        assert result.returncode == 1 and result.stdout == "", result
        assert result.stderr == f"domains: every ROS domain of {domain} is in use on this machine\n"
    finally:
        held.close()
    assert not domain_in_use(domain)


def test_a_node_makes_its_domain_busy_while_it_runs_and_the_tests_go_around_it():
    domain = free_domain(d for d in BLOCK if d != FIRST_DOMAIN)
    node = subprocess.Popen([str(VENV_BIN / "sim_node")], env=dict(os.environ, ROS_DOMAIN_ID=str(domain),
                            ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST"), stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    try:
        wait_until(lambda: domain_in_use(domain), NODE_UP_S, f"in use on domain {domain}", node)

        def participants() -> list[int]:  # those with both unicast ports of the formula bound (one after the other)
            ports = bound_udp_ports() & set(ports_of(domain))
            return [p for p in range(3) if {well_known_port(domain, "discovery unicast", p),
                                            well_known_port(domain, "user unicast", p)} <= ports]

        wait_until(participants, NODE_UP_S, f"a participant's two unicast ports of the formula on domain {domain}",
                   node)
        assert free_domain([domain, *(d for d in BLOCK if d not in (domain, FIRST_DOMAIN))]) != domain
        taken = [int(graph_domain()) for _ in range(DOMAINS_PER_WORKER)]  # every id of the block's cycle, once
        assert domain not in taken and FIRST_DOMAIN not in taken, taken
    finally:
        node.send_signal(signal.SIGINT)
        node.wait(timeout=30)
    assert not domain_in_use(domain)


def test_graph_domain_fails_clearly_when_its_whole_block_is_busy(monkeypatch):
    domain, held = claim_free(d for d in BLOCK if d != FIRST_DOMAIN)
    try:
        monkeypatch.setattr(conftest, "_graph_domains", itertools.cycle([domain]))
        with pytest.raises(pytest.fail.Exception, match=f"no ROS domain for a graph: every ROS domain of {domain} "):
            graph_domain()
    finally:
        held.close()


def test_a_worker_whose_first_domain_is_busy_takes_the_next_free_one_of_its_block(monkeypatch):
    monkeypatch.setenv("PYTEST_XDIST_WORKER", "gw2")
    monkeypatch.setenv("PYTEST_XDIST_TESTRUNUID", "test-domains")
    block = conftest._block()
    held = claim(block.start)  # None: another process is on it already, which does as well
    try:
        assert domain_in_use(block.start)
        result = subprocess.run([sys.executable, "-c", "import os, conftest; "
                                 "print(conftest.FIRST_DOMAIN, os.environ['ROS_DOMAIN_ID'])"],
                                cwd=REPO / "tests", capture_output=True, text=True, timeout=60)
    finally:
        if held is not None:
            held.close()
    assert result.returncode == 0, result.stderr
    first, environment = map(int, result.stdout.split())
    assert first in block and first != block.start and environment == first


def test_start_nodes_auto_does_not_take_a_busy_domain():
    """The script tries from 10 + its PID % 90 on: a launcher claims exactly that domain and execs the script in
    its own process (same PID, the claim inherited), so the script's first choice is busy."""
    launcher = ("import os, sys; from musel_ros.ros.domains import claim; "
                "held = claim(10 + os.getpid() % 90); held and held.set_inheritable(True); "
                "print(10 + os.getpid() % 90, held is not None, file=sys.stderr, flush=True); "
                "os.execv('/bin/bash', ['bash', *sys.argv[1:]])")
    result = subprocess.run([sys.executable, "-c", launcher, str(REPO / "scripts" / "start_nodes.sh"),
                             "--domain-id", "auto", "--only", "sim", "--wait-timeout", "30", "--",
                             "printenv", "ROS_DOMAIN_ID"], capture_output=True, text=True, timeout=90)
    assert result.returncode == 0, result.stderr
    busy = int(result.stderr.split()[0])
    chosen = int(result.stdout)
    assert chosen != busy and 10 <= chosen <= 99, result.stderr
    assert f"start_nodes: --domain-id auto: {chosen}, a domain no process on this machine is on" in result.stderr
    assert f"graph ready in ROS_DOMAIN_ID={chosen}" in result.stderr
