#!/usr/bin/env python3
"""Start graph nodes many times and send each one SIGTERM at a varied time; report every node still alive
DEADLINE_S after its SIGTERM (and what it was doing). A ROS 2 node must end on the first SIGTERM (start_nodes.sh,
systemd and launch send one, then wait).

The nodes' tries run side by side, each node's in turn, alternating two kinds. Alone, in a ROS domain of its own:
the learner and the selector then wait for a task description, the sim idles. Busy, in a domain where the nodes it
needs run (the learner: a sim; the selector: a sim and a learner), with a client that keeps calling it (the sim:
push; the learner: predict 500 rows; the selector: select from 500 candidates), so that the SIGTERM lands
mid-request. One client serves all of a node's busy tries (told of each new instance on its stdin, it gives a new
learner its data again): 3 client starts instead of 30. The SIGTERM comes a random 0.3 .. 4 s after the node's start
(alone: during its imports and set-up, the wait for its task, or idle) or after the client is first served (busy).

The experiment node (`--nodes experiment`, not in the default set) is busy with a run in progress: a client's goal,
the SIGTERM after its first feedback; alone, it has no graph to run on.

With --graph, each start is the whole graph as start_nodes.sh starts it: GRAPH_NODES (sim, learner, selector as
managed nodes, and the lifecycle manager that brings them up) started
together in a ROS domain of the start's own, all SIGTERMed at once a random --earliest .. --latest (1 .. 10) s after
the start; --parallel graphs side by side, one domain each. Each node's stderr goes to a log under --log-dir (a
survivor's: every thread's stack, EndBound's dump or, if a second SIGTERM does not end it either, its SIGABRT's).

Usage: .venv/bin/python scripts/stress/sigterm_stress.py [--tries 20] [--nodes sim learner selector [experiment]]
       [--earliest 0.3] [--latest 4.0] [--domains ID ...] [--out results/sigterm_stress.json]
   or: .venv/bin/python scripts/stress/sigterm_stress.py --graph [--starts 30] [--parallel 3] [--earliest 1]
       [--latest 10] [--domains ID ...] [--log-dir DIR] [--out FILE]
Exits 1 if a node outlived its SIGTERM, 2 if a busy node never served its client.
"""
from __future__ import annotations

import argparse
import concurrent.futures
import json
import os
import queue
import random
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path

DEADLINE_S = 2.0                      # what the issue asks: ended within 2 s of the first SIGTERM
READY_TIMEOUT_S = 120.0               # a busy try's node serves its client within this, or the stress run fails
SIGTERM_AFTER_S = (0.3, 4.0)          # the spread of SIGTERM times after the node's start
GRAPH_SIGTERM_AFTER_S = (1.0, 10.0)   # --graph: after the graph's start
FIRST_DOMAIN = 98                     # default domains: 98 + 2 i (alone) and 99 + 2 i (busy) for the i-th node;
                                      # --graph: 98 + i for the i-th parallel slot
EXECUTABLES = {"sim": "sim_node", "learner": "learner_node", "selector": "selector_node",
               "experiment": "experiment_node", "manager": "lifecycle_manager"}
DEFAULT_NODES = ("sim", "learner", "selector")
GRAPH_NODES = ("sim", "learner", "selector", "manager")  # --graph: the nodes of one start, keys of EXECUTABLES
SERVICE_CLIENT = r"""
import select, sys
import numpy as np
import rclpy
from musel_msgs.srv import AddExperiences, Predict, Push, Select, Train
from musel_ros.world.config import WorldConfig
node_name = sys.argv[1]
rclpy.init()
node = rclpy.create_node("sigterm_client")
clients = {}
def call(srv, name, request, timeout=5.0):
    if name not in clients:
        clients[name] = node.create_client(srv, name)
    client = clients[name]
    if not client.wait_for_service(timeout_sec=30):
        return False
    future = client.call_async(request)
    rclpy.spin_until_future_complete(node, future, timeout_sec=timeout)
    if not future.done():  # the node ended mid-call
        client.remove_pending_request(future)
        return False
    return future.result().success
raw = WorldConfig().task_space().sample(8, np.random.default_rng(0))
effects = np.column_stack([0.1 * np.cos(raw[:, 0]), 0.05 * raw[:, 2]])
def give_data():  # the learner serves the learner's and the selector's requests once it has data
    return call(AddExperiences, "/musel/learner/add_experiences", AddExperiences.Request(
        rows=len(raw), inputs=raw.ravel().tolist(), effects=effects.ravel().tolist())) and \
        call(Train, "/musel/learner/train", Train.Request(rounds=1))
def request_once():  # whether the node answered with success
    if node_name == "sim":
        return call(Push, "/musel/sim/push", Push.Request(alpha=0.1, pos_x=0.6, pos_y=0.0))
    if node_name == "learner":
        return call(Predict, "/musel/learner/predict", Predict.Request(rows=500, inputs=np.tile(raw[0], 500).tolist()))
    return call(Select, "/musel/selector/select", Select.Request(strategy="musel", m_cand=500, k=1, seed=1,
                                                                  run_id="sigterm"))
# Each line on stdin: a new instance of the node has started. "ready" once a request made after it is answered.
new_instance, has_data = False, node_name == "sim"
while True:
    if select.select([sys.stdin], [], [], 0)[0]:
        sys.stdin.readline()
        new_instance = True
        has_data = has_data and node_name != "learner"  # a new learner has none
    if not has_data:
        has_data = give_data()
    elif request_once() and new_instance:
        print("ready", flush=True)
        new_instance = False
"""
RUN_CLIENT = r"""
import sys, time
import rclpy
from rclpy.action import ActionClient
from musel_msgs.action import RunExperiment
rclpy.init()
node = rclpy.create_node("sigterm_client")
action = ActionClient(node, RunExperiment, "/musel/run_experiment")  # a goal far too long to end
action.wait_for_server()
fed = []
while not fed:  # refused while the graph is still coming up (no learner yet)
    sent = action.send_goal_async(RunExperiment.Goal(n_iter=100000, grid=[2, 3, 3], eval_every=1000,
                                                     run_id=sys.argv[1]), feedback_callback=fed.append)
    rclpy.spin_until_future_complete(node, sent)
    while sent.result().accepted and not fed:
        rclpy.spin_once(node, timeout_sec=0.1)
    if not fed:
        time.sleep(1.0)
print("ready", flush=True)
rclpy.spin(node)
"""


NEEDS = {"sim": (), "learner": ("sim",), "selector": ("sim", "learner"),  # what a busy node's client needs up
         "experiment": ("sim", "learner", "selector")}


RUNS_DIR_ARGS = ("--ros-args", "-p", f"runs_dir:={Path(tempfile.gettempdir()) / 'musel-sigterm-runs'}")


def graph_args(node: str) -> tuple:
    """--graph: the extra command-line arguments of the node: managed nodes, brought up by the manager in order
    (as start_nodes.sh starts them)."""
    if node == "manager":
        return ("--ros-args", "-p", f"node_names:=[{','.join(n for n in GRAPH_NODES if n != 'manager')}]")
    return ("--ros-args", "-p", "autostart:=false")


def graph_commands(bin_dir: Path) -> dict[str, tuple[Path, tuple]]:
    """--graph: what one start runs, node key -> (executable, arguments)."""
    return {node: (bin_dir / EXECUTABLES[node], graph_args(node)) for node in GRAPH_NODES}


def node_env(domain: int) -> dict:
    # PYTHONFAULTHANDLER: a survivor's SIGABRT (end_all) writes every thread's stack to its stderr
    return dict(os.environ, ROS_DOMAIN_ID=str(domain), ROS_AUTOMATIC_DISCOVERY_RANGE="LOCALHOST",
                PYTHONFAULTHANDLER="1")


def start(executable: Path, env: dict, args=(), stderr=subprocess.DEVNULL, **kwargs) -> subprocess.Popen:
    return subprocess.Popen([str(executable), *args], env=env, stdout=subprocess.DEVNULL, stderr=stderr, **kwargs)


def stop(processes) -> None:
    for process in processes:
        process.kill()
        process.wait()


def end_all(processes: list[subprocess.Popen]) -> list[float | None]:
    """SIGTERM them all at once; per process, the seconds it took to end, None where it outlived DEADLINE_S. Those
    get a second SIGTERM (as start_nodes.sh would not send), 3 s later SIGABRT (their stacks, to their stderr), 3 s
    later SIGKILL."""
    for process in processes:
        process.send_signal(signal.SIGTERM)
    sent = time.monotonic()
    ended: list[float | None] = [None] * len(processes)
    while (now := time.monotonic()) - sent < DEADLINE_S and None in ended:
        for i, process in enumerate(processes):
            if ended[i] is None and process.poll() is not None:
                ended[i] = round(now - sent, 3)
        time.sleep(0.01)
    survivors = [p for i, p in enumerate(processes) if ended[i] is None and p.poll() is None]
    for sig in (signal.SIGTERM, signal.SIGABRT):
        for process in survivors:
            process.send_signal(sig)
        for process in survivors:
            try:
                process.wait(timeout=3)
            except subprocess.TimeoutExpired:
                pass
    stop([p for p in survivors if p.poll() is None])
    return ended


class NotServed(Exception):
    """A busy try's node never served its client: the try cannot show what a SIGTERM mid-request does."""


class Client:
    """A client process and the lines it prints, read by a thread of their own (a readline with a deadline)."""

    def __init__(self, script: str, env: dict, *args: str):
        self.process = subprocess.Popen([sys.executable, "-c", script, *args], env=env, stdin=subprocess.PIPE,
                                        stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        self.lines: queue.Queue = queue.Queue()
        threading.Thread(target=self._read, daemon=True).start()

    def _read(self) -> None:
        for line in self.process.stdout:
            self.lines.put(line.strip())
        self.lines.put(None)  # it ended

    def announce(self, node: str) -> None:
        """Tell it that a new instance of the node has started."""
        try:
            self.process.stdin.write("new instance\n")
            self.process.stdin.flush()
        except OSError:
            raise NotServed(f"{node}: its client ended (exit status {self.process.poll()})") from None

    def wait_ready(self, node: str) -> None:
        """Until it says "ready" (the node has served it); NotServed after READY_TIMEOUT_S or when it ended."""
        deadline = time.monotonic() + READY_TIMEOUT_S
        while (left := deadline - time.monotonic()) > 0:
            try:
                line = self.lines.get(timeout=left)
            except queue.Empty:
                break
            if line is None:
                raise NotServed(f"{node}: its client ended (exit status {self.process.wait()})")
            if line == "ready":
                return
        raise NotServed(f"{node}: it did not serve its client within {READY_TIMEOUT_S:.0f} s")

    def stop(self) -> None:
        stop([self.process])


def one_try(node: str, busy: bool, env: dict, bin_dir: Path, rng: random.Random, earliest: float, latest: float,
            client: Client | None) -> dict:
    """Start the node (busy: once the client, given or started here, is served by it), SIGTERM it after a random
    delay, and watch it end."""
    run_id = f"sigterm-{os.getpid()}-{rng.randrange(1 << 30)}"
    target = start(bin_dir / EXECUTABLES[node], env, RUNS_DIR_ARGS if node == "experiment" else ())
    own_client = None
    try:
        started = time.monotonic()
        if busy:
            if client is None:  # the experiment node: a client of this try's own, with this try's goal
                client = own_client = Client(RUN_CLIENT, env, run_id)
            else:
                client.announce(node)
            client.wait_ready(node)  # the node serves; the client now calls it in a loop
            started = time.monotonic()
        delay = rng.uniform(earliest, latest)
        time.sleep(max(0.0, started + delay - time.monotonic()))
        exited_before = target.poll() is not None
        ended_after, = end_all([target])
    finally:
        if target.poll() is None:  # the try failed before its SIGTERM
            stop([target])
        if own_client:
            own_client.stop()
    kind = "busy" if busy else "alone"
    print(f"{node} {kind}: SIGTERM after {delay:.2f} s, " +
          ("outlived it" if ended_after is None else f"ended {ended_after:.2f} s later"), flush=True)
    return {"node": node, "busy": busy, "sigterm_after_s": round(delay, 3), "exited_before_sigterm": exited_before,
            "ended_after_s": ended_after, "survived": ended_after is None, "returncode": target.returncode}


def tries_of(node: str, tries: int, index: int, domains: list[int], bin_dir: Path, seed: int, earliest: float,
             latest: float) -> list[dict]:
    """A node's tries in turn, alternating alone (a domain of its own) and busy (a domain where the nodes its
    client needs, and a service node's client, run for all of its busy tries)."""
    rng = random.Random(seed * 100 + index)
    alone, busy = node_env(domains[2 * index]), node_env(domains[2 * index + 1])
    others = [start(bin_dir / EXECUTABLES[n], busy) for n in NEEDS[node]]
    client = None if node == "experiment" else Client(SERVICE_CLIENT, busy, node)
    try:
        return [one_try(node, i % 2 == 1, busy if i % 2 else alone, bin_dir, rng, earliest, latest, client)
                for i in range(tries)]
    finally:
        stop(others)
        if client is not None:
            client.stop()


def one_graph(index: int, domain: int, bin_dir: Path, seed: int, earliest: float, latest: float,
              log_dir: Path) -> list[dict]:
    """Start the graph's nodes together (start_nodes.sh), SIGTERM them all at once after a random delay, and watch
    each end."""
    delay = random.Random(seed * 100000 + index).uniform(earliest, latest)
    env, nodes, processes, logs = node_env(domain), [], [], {}
    try:
        started = time.monotonic()
        for node, (executable, args) in graph_commands(bin_dir).items():
            logs[node] = log_dir / f"start{index:03d}-{node}.log"
            with open(logs[node], "wb") as log:
                processes.append(start(executable, env, args, stderr=log))
            nodes.append(node)
        time.sleep(max(0.0, started + delay - time.monotonic()))
        exited_before = [p.poll() is not None for p in processes]
        ended = end_all(processes)
    finally:
        stop([p for p in processes if p.poll() is None])  # the start failed before its SIGTERM
    print(f"start {index}: SIGTERM after {delay:.2f} s, " + ", ".join(
        f"{node} " + ("outlived it" if e is None else f"ended {e:.2f} s later") for node, e in zip(nodes, ended)),
        flush=True)
    return [{"node": node, "start": index, "sigterm_after_s": round(delay, 3), "exited_before_sigterm": before,
             "ended_after_s": e, "survived": e is None, "returncode": p.returncode, "log": str(logs[node])}
            for node, p, before, e in zip(nodes, processes, exited_before, ended)]


def graph_starts(starts: int, domains: list[int], bin_dir: Path, seed: int, earliest: float, latest: float,
                 log_dir: Path) -> list[dict]:
    """The starts, len(domains) graphs side by side: the i-th slot runs starts i, i + P, ... in domains[i]."""
    slots = len(domains)
    with concurrent.futures.ThreadPoolExecutor(slots) as pool:
        per_slot = pool.map(lambda slot: [r for i in range(slot, starts, slots)
                                          for r in one_graph(i, domains[slot], bin_dir, seed, earliest, latest,
                                                             log_dir)], range(slots))
        results = [r for rs in per_slot for r in rs]
    return sorted(results, key=lambda r: r["start"])


def report(results: list[dict], nodes, unit: str, out: Path | None) -> int:
    """A line per node, the survivors, the JSON; exit status 1 on a survivor."""
    survivors = [r for r in results if r["survived"]]
    for node in nodes:
        mine = [r for r in results if r["node"] == node]
        times = sorted(r["ended_after_s"] for r in mine if r["ended_after_s"] is not None)
        slowest = f"{times[-1]:.2f} s" if times else "-"
        print(f"{node:9} {len(mine)} {unit}, {sum(r['survived'] for r in mine)} outlived SIGTERM by {DEADLINE_S} s, "
              f"slowest end {slowest}")
    for r in survivors:
        print(f"  survivor: {r}")
    if out:
        out.write_text(json.dumps({"deadline_s": DEADLINE_S, "results": results}, indent=2) + "\n")
    return 1 if survivors else 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--graph", action="store_true",
                        help="start the whole graph (GRAPH_NODES) together and SIGTERM all of it at once")
    parser.add_argument("--tries", type=int, default=20, help="tries per node")
    parser.add_argument("--nodes", nargs="+", default=list(DEFAULT_NODES), choices=list(EXECUTABLES),
                        help="experiment: busy means a run in progress (its log must then be closed)")
    parser.add_argument("--starts", type=int, default=30, help="--graph: graph starts")
    parser.add_argument("--parallel", type=int, default=3, help="--graph: graphs at a time, a domain each")
    parser.add_argument("--log-dir", type=Path, default=None,
                        help="--graph: the nodes' stderr logs (default: a new temporary folder)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--earliest", type=float, default=None,
                        help=f"earliest SIGTERM after the start [s] (default {SIGTERM_AFTER_S[0]}, "
                             f"--graph {GRAPH_SIGTERM_AFTER_S[0]})")
    parser.add_argument("--latest", type=float, default=None,
                        help=f"latest SIGTERM after the start [s] (default {SIGTERM_AFTER_S[1]}, "
                             f"--graph {GRAPH_SIGTERM_AFTER_S[1]})")
    parser.add_argument("--domains", type=int, nargs="+", default=None,
                        help="ROS domain ids none used by anything else: two per node, --graph one per parallel "
                             "graph (default: 98, 99, ...)")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args()
    bin_dir = Path(sys.executable).parent
    spread = GRAPH_SIGTERM_AFTER_S if args.graph else SIGTERM_AFTER_S
    earliest = spread[0] if args.earliest is None else args.earliest
    latest = spread[1] if args.latest is None else args.latest
    needed = args.parallel if args.graph else 2 * len(args.nodes)
    domains = args.domains or list(range(FIRST_DOMAIN, FIRST_DOMAIN + needed))
    if len(set(domains)) < needed:
        parser.error(f"--domains needs {needed} distinct ids, " +
                     ("one per parallel graph" if args.graph else "two per node"))
    if args.graph:
        log_dir = args.log_dir or Path(tempfile.mkdtemp(prefix="musel-sigterm-"))
        log_dir.mkdir(parents=True, exist_ok=True)
        print(f"node logs in {log_dir}", flush=True)
        results = graph_starts(args.starts, list(dict.fromkeys(domains))[:needed], bin_dir, args.seed, earliest, latest,
                               log_dir)
        return report(results, GRAPH_NODES, "starts", args.out)
    with concurrent.futures.ThreadPoolExecutor(len(args.nodes)) as pool:  # the nodes side by side
        per_node = pool.map(lambda pair: tries_of(pair[1], args.tries, pair[0], domains, bin_dir, args.seed,
                                                  earliest, latest), enumerate(args.nodes))
        try:
            results = [r for rs in per_node for r in rs]
        except NotServed as exc:
            print(f"sigterm_stress: error: {exc}", file=sys.stderr)
            return 2
    return report(results, args.nodes, "tries", args.out)


if __name__ == "__main__":
    sys.exit(main())
