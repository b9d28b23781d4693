"""musel-graph: the managed graph's state, and its lifecycle manager's commands, from a shell (what `ros2 lifecycle`
does node by node, for the whole graph, without a full ROS install).

    musel-graph state                 the graph's state and each node's (one line per node)
    musel-graph wait [--timeout S]    until the graph is active: exit 0; failed or not active in time: exit 1
    musel-graph startup|pause|resume|reset|shutdown [--timeout S]

Exit 1 with one line when the manager is not there, refuses or fails (the line says why).
"""
from __future__ import annotations

import argparse
import sys
import time

from musel_ros import names

COMMANDS = ("startup", "pause", "resume", "reset", "shutdown")
STEP_S = 0.1


def describe(state) -> str:
    lines = [f"graph {state.state}: {state.message}"]
    lines += [f"  {node}: {node_state}" for node, node_state in zip(state.nodes, state.node_states)]
    return "\n".join(lines)


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="musel-graph", description=__doc__.splitlines()[0])
    parser.add_argument("action", choices=("state", "wait", *COMMANDS))
    parser.add_argument("--timeout", type=float, default=60.0, help="seconds (default 60)")
    args = parser.parse_args(argv)
    import rclpy
    from musel_msgs.msg import GraphState
    from musel_msgs.srv import GetGraphState, ManageGraph
    from musel_ros.ros.calls import Unanswered, ask
    from musel_ros.ros.lifecycle_manager import STATE_QOS

    rclpy.init()
    try:
        node = rclpy.create_node("musel_graph")
        executor = rclpy.executors.SingleThreadedExecutor()
        executor.add_node(node)
        try:
            if args.action == "wait":
                return wait_active(node, executor, GraphState, STATE_QOS, args.timeout)
            if args.action == "state":
                client, request = node.create_client(GetGraphState, names.GET_GRAPH_STATE_SERVICE), \
                    GetGraphState.Request()
                answer = ask(executor, client, request, args.timeout)
            else:
                client = node.create_client(ManageGraph, names.MANAGE_GRAPH_SERVICE)
                command = getattr(ManageGraph.Request, args.action.upper())
                answer = ask(executor, client, ManageGraph.Request(command=command), args.timeout, again=False)
        except Unanswered as exc:
            print(f"musel-graph: error: {exc} (is lifecycle_manager running in this ROS_DOMAIN_ID?)",
                  file=sys.stderr)
            return 1
        print(describe(answer.state))
        if not answer.success:
            print(f"musel-graph: error: {answer.message}", file=sys.stderr)
            return 1
        return 0
    finally:
        rclpy.try_shutdown()


def wait_active(node, executor, state_type, qos, timeout: float) -> int:
    """Until the latched graph state says active (0), failed or `timeout` passed (1)."""
    latest = []
    node.create_subscription(state_type, names.GRAPH_STATE_TOPIC, latest.append, qos)
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        executor.spin_once(timeout_sec=STEP_S)
        if latest and latest[-1].state in (state_type.ACTIVE, state_type.FAILED):
            break
    if latest:
        print(describe(latest[-1]), file=sys.stderr)
    if latest and latest[-1].active:
        return 0
    if latest and latest[-1].state == state_type.FAILED:
        print(f"musel-graph: error: the graph failed: {latest[-1].message}", file=sys.stderr)
    else:
        why = latest[-1].message if latest else f"no graph state on {names.GRAPH_STATE_TOPIC} (is " \
                                                "lifecycle_manager running in this ROS_DOMAIN_ID?)"
        print(f"musel-graph: error: the graph is not active after {timeout:g} s: {why}", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
