"""Whether a ROS domain is in use on this machine, told from the UDP ports bound, without joining it.

Two graphs in one ROS domain on one machine see each other (one run per graph: musel-run refuses a graph another run
holds), so the tests and `scripts/start_nodes.sh --domain-id auto` take a domain only when nothing is on it. Asking
DDS would mean starting a participant and waiting seconds for discovery; instead, a DDS participant of domain d
binds the UDP ports of the RTPS well-known-port formula (DDSI-RTPS 2.2, 9.6.1.1; Fast DDS, "Well Known Ports"):

    discovery multicast  PB + DG*d + d0                         user multicast  PB + DG*d + d2
    discovery unicast    PB + DG*d + d1 + PG*participant_id     user unicast    PB + DG*d + d3 + PG*participant_id

so a bound UDP port in domain d's span [PB + DG*d, PB + DG*(d+1)) says someone is on d. Measured with Fast DDS 2.14
(rmw_fastrtps_cpp, Jazzy), ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST: a sim_node on domain 76 binds UDP 26410 and
26411 (participant 0; a second process on the domain takes 26412 and 26413), SUBNET adds 26400; besides these, a
port from 7000 up whatever the domain, and ephemeral ones (Linux: 32768 and up, in no span of domains 0..100; the ROS
docs, "About Domain ID", call 0..101 safe), no TCP. Its shared-memory files (/dev/shm/fastrtps_port*) outlive the
process, so they prove nothing.

A claim (`claim`) is a socket of our own on the span's last port (participant 119's user port, which no graph of
ours reaches): while it is bound, the domain looks in use to every other check, and binding is atomic, so of two
processes claiming one domain, one gets it (the ROS package domain_coordinator reserves ids by a bound port too).

    python -m musel_ros.ros.domains [--from N] [--to M] [--start S]   -> a free domain id of N..M, tried from S on
"""
from __future__ import annotations

import argparse
import socket
import sys
from collections.abc import Iterable
from pathlib import Path

# The RTPS port parameters, at the defaults of DDSI-RTPS 2.2 9.6.1.1 (Fast DDS: PortParameters, the same defaults).
PORT_BASE = 7400              # PB
DOMAIN_GAIN = 250             # DG: each domain's span of ports
PARTICIPANT_GAIN = 2          # PG
OFFSETS = {"discovery multicast": 0, "discovery unicast": 10, "user multicast": 1, "user unicast": 11}  # d0..d3
LAST_PORT = 65535             # UDP ports are 16 bits
LAST_DOMAIN = (LAST_PORT - PORT_BASE - OFFSETS["user unicast"]) // DOMAIN_GAIN  # 232: participant 0 under 65536
UDP_TABLES = (Path("/proc/net/udp"), Path("/proc/net/udp6"))  # every socket of this network namespace
DEFAULT_FIRST, DEFAULT_LAST = 10, 99  # the ids `start_nodes.sh --domain-id auto` chooses from (as before)


def ports_of(domain: int) -> range:
    """The UDP ports participants of `domain` bind, by the RTPS formula (the span of DG ports, below 65536)."""
    if not 0 <= domain <= LAST_DOMAIN:
        raise ValueError(f"a ROS domain id is 0..{LAST_DOMAIN} (RTPS ports below {LAST_PORT + 1}), got {domain}")
    first = PORT_BASE + DOMAIN_GAIN * domain
    return range(first, min(first + DOMAIN_GAIN, LAST_PORT + 1))


def well_known_port(domain: int, traffic: str, participant_id: int = 0) -> int:
    """The port of one kind of traffic (a key of OFFSETS) of participant `participant_id` in `domain`."""
    unicast = traffic.endswith("unicast")
    return ports_of(domain).start + OFFSETS[traffic] + (PARTICIPANT_GAIN * participant_id if unicast else 0)


def bound_udp_ports(tables: Iterable[Path] = UDP_TABLES) -> set[int]:
    """The local ports of the UDP sockets of every process in this network namespace (IPv4 and IPv6)."""
    ports: set[int] = set()
    read = 0
    for table in tables:
        try:
            lines = table.read_text().splitlines()[1:]  # under a header line: "sl local_address:port ..."
        except FileNotFoundError:  # udp6 without IPv6
            continue
        read += 1
        ports.update(int(line.split()[1].rsplit(":", 1)[1], 16) for line in lines if line.strip())
    if not read:
        raise OSError(f"none of {', '.join(map(str, tables))}: no way to tell which UDP ports are bound (Linux only)")
    return ports


def domain_in_use(domain: int, bound: set[int] | None = None) -> bool:
    """Whether a process on this machine has a port of `domain`'s span: a participant, or another's claim."""
    ports = ports_of(domain)
    return any(port in ports for port in (bound_udp_ports() if bound is None else bound))


def free_domain(candidates: Iterable[int]) -> int:
    """The first of `candidates` no process on this machine is on; ValueError naming them when none is free."""
    return _first_free(candidates, lambda domain: True)[0]


def claim(domain: int) -> socket.socket | None:
    """A socket bound on the last port of `domain`'s span, which keeps other checks off the domain while it is open;
    None when another process holds that port. The caller closes it (it is not inherited by child processes)."""
    sock = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    try:
        sock.bind(("", ports_of(domain)[-1]))
    except OSError:
        sock.close()
        return None
    return sock


def claim_free(candidates: Iterable[int]) -> tuple[int, socket.socket]:
    """The first of `candidates` that is free and that this process could claim, with its claim; ValueError when
    none is. Takes `candidates` one by one, no further than the one it returns."""
    return _first_free(candidates, claim)


def _first_free(candidates: Iterable[int], take) -> tuple:
    """(domain, what take(domain) gave) for the first candidate not in use whose take() is not None; ValueError
    naming the candidates tried when there is none."""
    bound = bound_udp_ports()
    tried = []
    for domain in candidates:
        tried.append(domain)
        if not domain_in_use(domain, bound) and (taken := take(domain)) is not None:
            return domain, taken
    raise ValueError(f"every ROS domain of {describe(tried)} is in use on this machine")


def describe(domains: list[int]) -> str:
    """`domains` in a few words: 10..99 for a run of ids (in any order), else the ids, each once."""
    ordered = sorted(set(domains))
    if len(ordered) > 2 and ordered == list(range(ordered[0], ordered[-1] + 1)):
        return f"{ordered[0]}..{ordered[-1]}"
    return ", ".join(map(str, dict.fromkeys(domains)))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--from", dest="first", type=int, default=DEFAULT_FIRST,
                        help="the first id (default %(default)s)")
    parser.add_argument("--to", dest="last", type=int, default=DEFAULT_LAST, help="the last id (default %(default)s)")
    parser.add_argument("--start", type=int, default=None,
                        help="try from this id of the range on, wrapping around (two scripts started at one moment "
                             "choose before either's nodes bind: starting elsewhere, they most likely differ)")
    args = parser.parse_args(argv)
    if not 0 <= args.first <= args.last <= LAST_DOMAIN:
        parser.error(f"--from and --to take 0 <= N <= M <= {LAST_DOMAIN}")
    domains = list(range(args.first, args.last + 1))
    shift = 0 if args.start is None else (args.start - args.first) % len(domains)
    try:
        print(free_domain(domains[shift:] + domains[:shift]))
    except (ValueError, OSError) as exc:
        print(f"domains: {exc}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
