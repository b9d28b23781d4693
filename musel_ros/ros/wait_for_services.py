"""Wait until the named ROS services are available; exit 1 with one line naming those that are not.

Usage: python -m musel_ros.ros.wait_for_services [--timeout S] [--nodes NODE ...] [SERVICE ...]
--nodes names graph nodes (sim, sim_1, ..., learner, selector): each stands for every service that node serves
(musel_ros.names), so scripts/start_nodes.sh spells no service name.
"""
from __future__ import annotations

import argparse
import sys
import time

from musel_ros import names

WAIT_STEP = 0.1


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--timeout", type=float, default=60.0)
    parser.add_argument("--nodes", nargs="+", default=[], metavar="NODE")
    parser.add_argument("services", nargs="*")
    args = parser.parse_args(argv)
    try:
        wanted = list(args.services) + [s for node in args.nodes for s in names.services_of_node(node)]
    except ValueError as exc:
        parser.error(str(exc))
    if not wanted:
        parser.error("name at least one service or node")
    import rclpy

    rclpy.init()
    try:
        node = rclpy.create_node("wait_for_services")
        deadline = time.monotonic() + args.timeout
        missing = wanted
        while missing and time.monotonic() < deadline:
            rclpy.spin_once(node, timeout_sec=WAIT_STEP)
            available = {name for name, _ in node.get_service_names_and_types()}
            missing = [s for s in missing if s not in available]
        if missing:
            print(f"not available after {args.timeout:g} s: {', '.join(missing)}", file=sys.stderr)
            return 1
        return 0
    finally:
        rclpy.try_shutdown()


if __name__ == "__main__":
    sys.exit(main())
