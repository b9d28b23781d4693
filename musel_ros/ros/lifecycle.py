"""Managed (lifecycle) nodes: sim, learner, selector and experiment node are rclpy LifecycleNodes, so a lifecycle
manager (musel_ros.ros.lifecycle_manager, nav2's pattern) brings the graph up in order and knows when it serves.

The transitions (REP/design "Managed nodes"; the services are rclpy's: ~/change_state, ~/get_state, ...):
- configure: read the settings, load the task, build the model, create the services. A bad parameter (or no task
  description in time) fails the transition with one line in the node's log and its /diagnostics; the node stays
  unconfigured.
- activate: serve. Until then, and after deactivate, every request is refused with a message that says the
  node's state (marked names.UNAVAILABLE: a run treats the node as away and waits for it, as for a restart).
- deactivate: refuse new requests. A request in flight finishes first: transitions and requests run in the node's
  default callback group, one at a time.
- cleanup, shutdown: destroy the services and release what configure built; after shutdown the process ends.

With `autostart` (default true) a node drives itself to active as soon as it can (the sim at once, the learner and
the selector once the task's description arrives), so `sim_node` etc. started by hand serve as plain nodes did;
a bad parameter then ends the node with its line (exit 2). The lifecycle manager starts them with autostart false.
"""
from __future__ import annotations

import os
import traceback
import weakref

from rcl_interfaces.msg import ParameterDescriptor
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.exceptions import ParameterException
from rclpy.executors import MultiThreadedExecutor
from rclpy.impl.implementation_singleton import rclpy_implementation as _rclpy
from rclpy.lifecycle import LifecycleNode, LifecycleState, TransitionCallbackReturn
from rclpy.lifecycle.node import LifecycleNodeMixin

from musel_ros import names
from musel_ros.ros.node_support import serve

ACTIVE, UNCONFIGURED, INACTIVE, FINALIZED = "active", "unconfigured", "inactive", "finalized"
WAITING_THREADS = 2  # executor threads of a node whose configure waits for the task: the wait, and the fetch


def waiting_executor() -> MultiThreadedExecutor:
    """The executor of a node whose configure waits for the task's description: at least WAITING_THREADS threads
    (rclpy's default is one per CPU, and on one CPU the wait would hold the only one)."""
    return MultiThreadedExecutor(num_threads=max(WAITING_THREADS, os.cpu_count() or 1))


SETUP_ERRORS = (ValueError, ParameterException, RuntimeError, OSError)  # a line for the user, not a traceback


class ManagedNode(LifecycleNode):
    """A graph node with the lifecycle above. Subclasses declare their parameters in __init__ (a wrong type ends
    the node at once) and implement configure() (create services with self.serve) and release()."""

    def __init__(self, node_name: str, **node_kwargs):
        super().__init__(node_name, namespace=names.NAMESPACE, **node_kwargs)
        self.autostart = self.declare_parameter("autostart", True, ParameterDescriptor(
            description="drive this node to active by itself (false: a lifecycle manager or `ros2 lifecycle set` "
                        "does)", read_only=True)).value
        self.failure = ""  # the last failed transition, as one line
        self._served: list = []
        self._autostarted = False
        self.ended = False  # shut down, and the answer to the shutdown sent: the process may end
        # get_state answers beside a long request (rclpy puts it in the default group, behind the request): it only
        # reads, and a lifecycle manager must tell a busy node from a gone one.
        state_service = self._service_get_state
        self.default_callback_group.entities.discard(weakref.ref(state_service))
        state_service.callback_group = ReentrantCallbackGroup()
        state_service.callback_group.add_entity(state_service)

    # -- what a node does in its transitions ---------------------------------------------------------------------
    def configure(self) -> None:
        """Read the settings, build what the node serves, create its services (self.serve); raise on failure."""

    def release(self) -> None:
        """Give back what configure built (its services are destroyed by the caller)."""

    # -- state ---------------------------------------------------------------------------------------------------
    @property
    def lifecycle_state(self) -> str:
        """The lifecycle state's label: unconfigured, inactive, active, finalized (or a transition's)."""
        return self._state_machine.current_state[1]

    def describe_state(self) -> str:
        """The state for /diagnostics, with the last failure while unconfigured."""
        state = self.lifecycle_state
        return f"{state} ({self.failure})" if self.failure and state == UNCONFIGURED else state

    def check_active(self) -> None:
        """Refuse a request unless active (node_support.serve calls this before every callback)."""
        state = self.lifecycle_state
        if state != ACTIVE:
            raise RuntimeError(f"{names.UNAVAILABLE} {self.get_fully_qualified_name()} is {state}: it serves only "
                               "when active (its lifecycle manager, or `ros2 lifecycle set "
                               f"{self.get_fully_qualified_name()} activate`)")

    def serve(self, srv_type, name: str, callback, **kwargs):
        """node_support.serve, kept for release on cleanup and shutdown."""
        service = serve(self, srv_type, name, callback, **kwargs)
        self._served.append(service)
        return service

    def bring_up(self) -> None:
        """autostart (once, from unconfigured): configure and activate now; ValueError with the failure's line when
        configure fails."""
        if self._autostarted or self.lifecycle_state != UNCONFIGURED:
            return
        self._autostarted = True
        if self.trigger_configure() != TransitionCallbackReturn.SUCCESS:
            raise ValueError(self.failure or "configure failed")
        self.trigger_activate()

    def bring_up_soon(self) -> None:
        """bring_up from the node's default callback group, where its services run: no request can come between
        configure and activate (a callback of another group, e.g. a fetch's, calls this)."""
        if self._autostarted:
            return

        def once():
            self.destroy_timer(timer)
            self.bring_up()
        timer = self.create_timer(0.0, once, callback_group=self.default_callback_group)

    def _LifecycleNodeMixin__change_state(self, transition_id: int) -> TransitionCallbackReturn:
        """rclpy's change of state (the ChangeState service and trigger_*), answering FAILURE for a transition the
        current state does not have: rclpy raises there, out of the service callback, and the node would end."""
        try:
            return LifecycleNodeMixin._LifecycleNodeMixin__change_state(self, transition_id)
        except _rclpy.RCLError as exc:
            self.get_logger().warning(f"transition {transition_id} refused in state {self.lifecycle_state}: {exc}")
            return TransitionCallbackReturn.FAILURE

    # -- rclpy's transition callbacks ------------------------------------------------------------------------------
    def on_configure(self, state: LifecycleState) -> TransitionCallbackReturn:
        try:
            self.configure()
        except Exception as exc:  # noqa: BLE001: a failed transition is reported, the node keeps running
            if not isinstance(exc, SETUP_ERRORS):
                self.get_logger().error(traceback.format_exc())
            self.failure = f"configure failed: {exc}"
            try:
                self._release_served()
            except Exception:  # noqa: BLE001: the configure's failure is what the user must see
                self.get_logger().error(traceback.format_exc())
            if not self.autostart:  # autostart: bring_up raises it, and the node ends with it as its one line
                self.get_logger().error(self.failure)
            return TransitionCallbackReturn.FAILURE
        self.failure = ""
        self.get_logger().info("configured")
        return TransitionCallbackReturn.SUCCESS

    def on_activate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.get_logger().info("active: serving")
        return super().on_activate(state)

    def on_deactivate(self, state: LifecycleState) -> TransitionCallbackReturn:
        self.get_logger().info("inactive: refusing requests")
        return super().on_deactivate(state)

    def on_cleanup(self, state: LifecycleState) -> TransitionCallbackReturn:
        return self._released("cleaned up")

    def on_shutdown(self, state: LifecycleState) -> TransitionCallbackReturn:
        # The process ends once the answer to this transition is out: a timer of the default group runs only after
        # this callback (and the executor's response) is done.
        def end():
            self.destroy_timer(timer)
            self.ended = True
        timer = self.create_timer(0.0, end, callback_group=self.default_callback_group)
        return self._released("shut down: the node ends")

    def on_error(self, state: LifecycleState) -> TransitionCallbackReturn:
        return self._released("an error: back to unconfigured")

    def _released(self, what: str) -> TransitionCallbackReturn:
        """Release and log `what`; an exception is logged with its traceback (rclpy would swallow it)."""
        try:
            self._release_served()
        except Exception:  # noqa: BLE001
            self.get_logger().error(traceback.format_exc())
            return TransitionCallbackReturn.ERROR
        self.get_logger().info(what)
        return TransitionCallbackReturn.SUCCESS

    def _release_served(self) -> None:
        for service in self._served:
            self.destroy_service(service)
        self._served.clear()
        self.release()
