"""What every node of the graph shares: settings as read-only ROS parameters, the service guard, request-size
limits, flat-array conversions and the main loop (calls to other nodes: musel_ros.ros.calls)."""
from __future__ import annotations

import array
import dataclasses
import faulthandler
import inspect
import os
import sys
import threading
import time
import traceback
from typing import Callable

import numpy as np
import rclpy
from diagnostic_msgs.msg import DiagnosticStatus
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node

from musel_ros import names, numerics
from musel_ros.ros.diagnostics import requests_of
from musel_ros.settings import DOC_KEY, from_dict


def declare_settings(node: Node, cls, overrides: dict | None = None):
    """Declare every field of a settings dataclass as a read-only ROS parameter and build the settings from them."""
    declare_parameters_of(node, cls, overrides)
    return read_settings(node, cls)


def declare_parameters_of(node: Node, cls, overrides: dict | None = None) -> None:
    """Declare every field of a settings dataclass as a read-only ROS parameter (a value of the wrong type raises
    here; the values are checked by read_settings, a managed node's configure).

    Tuple fields become integer, double or string arrays. overrides replace defaults (e.g. from tests) without
    touching types."""
    for f in dataclasses.fields(cls):
        default = (overrides or {}).get(f.name, f.default)
        if isinstance(default, tuple):  # INTEGER_ARRAY, STRING_ARRAY where every element is one, else DOUBLE_ARRAY
            kept = all(isinstance(e, int) for e in default) or all(isinstance(e, str) for e in default)
            default = [v if kept else float(v) for v in default]
        descriptor = ParameterDescriptor(description=f.metadata.get(DOC_KEY, ""), read_only=True)
        node.declare_parameter(f.name, default, descriptor)


def read_settings(node: Node, cls):
    """The settings dataclass from the node's parameters (ValueError, one line, for a value it refuses)."""
    return from_dict(cls, {f.name: node.get_parameter(f.name).value for f in dataclasses.fields(cls)})


REFUSED = (ValueError, RuntimeError, OSError)  # a bad request, no data yet, a file that cannot be read


def serve(node: Node, srv_type, name: str, callback, **kwargs):
    """Create a service whose callback can never take the node down (anyone on the DDS domain may call it).

    callback(request, response) fills the response (sync or async). It answers success=true when the callback
    returns; a refusal (REFUSED) answers success=false with its message; any other exception answers success=false
    with "internal error: ..." and its traceback goes to the node's log. Either way the node keeps serving. Every
    outcome is counted for the node's /diagnostics (musel_ros.ros.diagnostics). A managed node
    (musel_ros.ros.lifecycle) refuses every request unless it is active (its check_active)."""
    counts, full_name = requests_of(node), node.resolve_service_name(name)
    check_active = getattr(node, "check_active", lambda: None)

    def answer_error(response, exc: BaseException):
        if isinstance(exc, REFUSED):
            node.get_logger().warning(f"refused {name}: {exc}")
            response.success, response.message = False, str(exc)
            counts.count(DiagnosticStatus.WARN, f"refused {full_name}: {exc}")
        else:
            node.get_logger().error(f"internal error in {name}: {traceback.format_exc()}")
            response.success, response.message = False, f"{names.INTERNAL_ERROR} {type(exc).__name__}: {exc}"
            counts.count(DiagnosticStatus.ERROR, f"{full_name}: {response.message}")
        return response

    def answered(response):
        counts.count(DiagnosticStatus.OK)
        response.success = True
        return response

    if inspect.iscoroutinefunction(callback):
        async def guarded(request, response):
            try:
                check_active()
                await callback(request, response)
            except Exception as exc:  # noqa: BLE001: every exception becomes an answer (see the docstring)
                return answer_error(response, exc)
            return answered(response)
    else:
        def guarded(request, response):
            try:
                check_active()
                callback(request, response)
            except Exception as exc:  # noqa: BLE001
                return answer_error(response, exc)
            return answered(response)
    return node.create_service(srv_type, name, guarded, **kwargs)


def rows(flat, n_rows: int, n_cols: int, name: str) -> np.ndarray:
    """Reshape a flat row-major array to n_rows x n_cols, or raise ValueError saying what is off."""
    arr = np.asarray(flat, dtype=float)
    if arr.size != n_rows * n_cols:
        raise ValueError(f"{name} has {arr.size} values, but rows={n_rows} x {n_cols} columns needs "
                         f"{n_rows * n_cols}")
    return arr.reshape(n_rows, n_cols)


def check_limit(value: int, limit: int, name: str, parameter: str):
    """Refuse a request size above a node's limit (a huge request would block the node for minutes)."""
    if value > limit:
        raise ValueError(f"{name}={value} exceeds this node's limit of {limit} (parameter {parameter})")


def declare_limit(node: Node, name: str, default: int, description: str) -> int:
    """A read-only integer parameter bounding one request size."""
    return node.declare_parameter(name, default, ParameterDescriptor(description=description,
                                                                     read_only=True)).value


def flat(values) -> array.array:
    """Any array-like as the array.array('d') that rclpy stores float64[] fields in (one memory copy)."""
    return array.array("d", np.ascontiguousarray(values, dtype=np.float64).tobytes())


def refuse_undeclared_parameters(node: Node):
    """Call after declaring every parameter: ROS ignores a -p that no node declares, so a typo would silently
    run the default."""
    # rclpy keeps the command-line overrides only in this attribute (no public accessor in Jazzy).
    unknown = sorted(set(node._parameter_overrides) - set(node._parameters))
    if unknown:
        raise ValueError(f"unknown parameter(s) for node {node.get_name()}: {', '.join(unknown)} "
                         f"(known: {', '.join(sorted(node._parameters))})")


SPIN_STEP_S = 0.25  # [s] longest an idle node waits before it looks again whether it was shut down


def spin_until_shutdown(executor, context, ended: Callable[[], bool] = lambda: False) -> None:
    """Spin until the context is shut down (or `ended()`: a managed node that was shut down), never waiting longer
    than SPIN_STEP_S at a time.

    Not executor.spin(): on SIGTERM, rclpy's deferred signal handler wakes the executors (their signal guard
    condition) and shuts the contexts down, from its own thread. When the executor wakes before the context is
    down, it finds the context still ok, takes the guard condition and goes back to wait, with nothing left to
    wake it: the node outlives its SIGTERM until some other event arrives (a second SIGTERM, a request). Waiting
    in steps bounds that to one step."""
    while context.ok() and not ended():
        executor.spin_once(timeout_sec=SPIN_STEP_S)


# [s] how long after its context went down (SIGTERM, SIGINT) a node may still take to end before EndBound ends the
# process (run_node's end_within_s: the experiment node's is longer, it waits for its run to close its log), so that
# a node ends within 2 s of its first SIGTERM whatever it was doing. Seen (issue 37, the whole graph started and
# SIGTERMed together, 918 nodes): a learner spinning, GIL held, in rclpy's destruction of its node handle
# (Node.destroy_node -> destroy_when_not_in_use) for over 4 s; learners still building their model (torch importing
# sympy) for 2.5 s on a loaded machine.
END_WITHIN_S = 1.25
WATCH_STEP_S = 0.1  # [s] how often EndBound's watcher looks whether the context went down


class EndBound:
    """Ends the process (_exit(1), every thread's stack written to stderr: the node's log) END_WITHIN_S after it
    is armed, unless disarmed first. The timer is faulthandler's watchdog, a C thread that needs no GIL, so it
    fires even where the main thread hangs in native code that holds it (a Python timer would wait for it).

    Armed by a watcher thread as soon as the context is down (rclpy's signal handler shuts it down from its own
    thread, while the main thread may still be inside a callback: the single-threaded executor runs them there),
    and by run_node before its clean-up, in case the watcher has not looked since."""

    def __init__(self, seconds: float = END_WITHIN_S):
        self._seconds, self._lock = seconds, threading.Lock()
        self._state = "idle"  # -> "armed" -> "done"

    def arm(self) -> None:
        """Start the countdown (once)."""
        with self._lock:
            if self._state == "idle":
                self._state = "armed"
                faulthandler.dump_traceback_later(self._seconds, exit=True)

    def disarm(self) -> None:
        """For good: the process ends now (or goes on in-process), a later shutdown arms nothing."""
        with self._lock:
            if self._state == "armed":
                faulthandler.cancel_dump_traceback_later()
            self._state = "done"

    def watch(self, context) -> None:
        """Arm as soon as `context` is down, from a daemon thread of its own."""
        def run():
            while self._state == "idle" and context.ok():
                time.sleep(WATCH_STEP_S)
            self.arm()
        threading.Thread(target=run, name="end_bound", daemon=True).start()


def end_process(code: int):
    """Leave now with `code`, once run_node has closed what the node held (the node, its context, ROS logging).

    What Python's finalization would still do is tear modules down, and torch's teardown alone takes 0.9 s here
    (1.5 s with the learner's model loaded, over 2 s on a loaded machine): enough to break a node's promise to end
    within 2 s of its SIGTERM (scripts/stress/sigterm_stress.py measured 4 learners of 20 past it)."""
    sys.stdout.flush()
    sys.stderr.flush()
    os._exit(code)


def run_node(make_node: Callable[[], Node], executor_factory=SingleThreadedExecutor, args=None,
             end_within_s: float = END_WITHIN_S) -> int:
    """rclpy.init, build the node, spin until SIGINT, SIGTERM, rclpy's shutdown or (a managed node) its shutdown
    transition, clean up: exit 0. Bad settings: one
    line, exit 2. Still going end_within_s after a SIGINT or SIGTERM: exit 1 (EndBound)."""
    numerics.pin_process()
    rclpy.init(args=args)
    bound = EndBound(end_within_s)
    bound.watch(rclpy.get_default_context())
    node, ending = None, False
    try:
        node = make_node()
        executor = executor_factory()
        executor.add_node(node)
        spin_until_shutdown(executor, node.context, lambda: getattr(node, "ended", False))
    except (ValueError, ParameterException) as exc:  # invalid parameter values or types
        print(f"error: {exc}", file=sys.stderr)
        return 2
    except (KeyboardInterrupt, ExternalShutdownException):  # SIGINT; SIGTERM (rclpy shut the context down)
        ending = True
    except Exception:
        if rclpy.ok():
            raise
        # A SIGTERM during the set-up: the context went down under make_node, whose next ROS call then failed.
    finally:
        if ending or not rclpy.ok():  # a signal: the clean-up is bounded too
            bound.arm()
        try:
            if node is not None:
                node.destroy_node()
            rclpy.try_shutdown()
        finally:
            bound.disarm()
    return 0
