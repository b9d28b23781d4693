"""Small ROS 2 helpers shared by the nodes: settings as parameters, flat-array conversions, the main loop.

The only module of musel_ros that imports rclpy; the core stays usable without ROS.
"""
from __future__ import annotations

import dataclasses
import sys
from typing import Callable

import numpy as np
import rclpy
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from musel_ros.settings import DOC_KEY, from_dict

NAMESPACE = "musel"


def declare_settings(node: Node, cls, overrides: dict | None = None):
    """Declare every field of a settings dataclass as a read-only ROS parameter and build the settings from them.

    Tuple fields become double arrays. overrides replace defaults (e.g. from tests) without touching types."""
    values = {}
    for f in dataclasses.fields(cls):
        default = (overrides or {}).get(f.name, f.default)
        if isinstance(default, tuple):
            default = [float(v) for v in default]
        descriptor = ParameterDescriptor(description=f.metadata.get(DOC_KEY, ""), read_only=True)
        values[f.name] = node.declare_parameter(f.name, default, descriptor).value
    return from_dict(cls, values)


def rows(flat, n_rows: int, n_cols: int, name: str) -> np.ndarray:
    """Reshape a flat row-major array to n_rows x n_cols, or raise ValueError saying what is off."""
    arr = np.asarray(flat, dtype=float)
    if arr.size != n_rows * n_cols:
        raise ValueError(f"{name} has {arr.size} values, but rows={n_rows} x {n_cols} columns needs "
                         f"{n_rows * n_cols}")
    return arr.reshape(n_rows, n_cols)


def flat(values) -> list[float]:
    return np.asarray(values, dtype=float).ravel().tolist()


def refuse_undeclared_parameters(node: Node):
    """Call after declaring every parameter: ROS ignores a -p that no node declares, so a typo would silently
    run the default."""
    # rclpy keeps the command-line overrides only in this attribute (no public accessor in Jazzy).
    unknown = sorted(set(node._parameter_overrides) - set(node._parameters))
    if unknown:
        raise ValueError(f"unknown parameter(s) for node {node.get_name()}: {', '.join(unknown)} "
                         f"(known: {', '.join(sorted(node._parameters))})")


def run_node(make_node: Callable[[], Node], executor_factory=SingleThreadedExecutor, args=None) -> int:
    """rclpy.init, build the node, spin until SIGINT or shutdown, clean up. Bad settings: one line, exit 2."""
    rclpy.init(args=args)
    node = None
    try:
        node = make_node()
        executor = executor_factory()
        executor.add_node(node)
        executor.spin()
    except (ValueError, ParameterException) as exc:  # invalid parameter values or types
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        pass
    except ExternalShutdownException:
        return 1
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()
    return 0
