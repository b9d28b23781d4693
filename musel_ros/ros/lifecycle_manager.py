"""lifecycle_manager: brings the managed graph (musel_ros.ros.lifecycle) up in dependency order, says when it
serves, and takes it down in reverse: nav2's lifecycle manager, for the MUSEL graph.

    ros2 run musel_ros lifecycle_manager --ros-args -p node_names:="[sim, learner, selector, experiment]"

with the nodes started `-p autostart:=false` (scripts/start_nodes.sh and launch/musel.launch.py do both). Each node
goes through configure and activate before the next one starts its own: the task node first (the learner and the
selector configure with its description), then the learner (the selector asks it for sigma), the selector, and
the experiment node last, so a goal it accepts finds the graph serving.

- /musel/graph_state (musel_msgs/GraphState, latched): the graph's state (unconfigured, coming up, active, inactive,
  going down, degraded, finalized, failed), each node's lifecycle state, and the last change or failure. It is
  published on every change; ~/get_graph_state answers the same.
- ~/manage_graph (musel_msgs/ManageGraph): startup, pause, resume, reset, shutdown (one command at a time).
- While the graph is meant to be active, every node's state is read every `watch_period` seconds: a node that does
  not answer makes the graph degraded, and one that came back unconfigured (restarted) is brought up again.
"""
from __future__ import annotations

import threading
from dataclasses import dataclass

from lifecycle_msgs.msg import Transition
from lifecycle_msgs.srv import ChangeState, GetState
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile

from musel_msgs.msg import GraphState
from musel_msgs.srv import GetGraphState, ManageGraph
from musel_ros import names
from musel_ros.ros.calls import ASK_AGAIN_AFTER_S, NO_ANSWER, Unanswered, ask_async
from musel_ros.ros.diagnostics import Diagnostics
from musel_ros.ros.lifecycle import ACTIVE, FINALIZED, INACTIVE, UNCONFIGURED
from musel_ros.ros.node_support import declare_settings, end_process, refuse_undeclared_parameters, run_node, serve
from musel_ros.settings import setting

UNKNOWN = "unknown"  # a node that did not answer
STATE_QOS = QoSProfile(depth=1, durability=DurabilityPolicy.TRANSIENT_LOCAL)  # latched: a late subscriber gets it
STATE_TIMEOUT_S = 2.0  # [s] a get_state answer within this, or the node counts as not answering

# command -> (the nodes' order, the state each node is driven to, the transition out of each state on the way)
UP = (1, ACTIVE, {UNCONFIGURED: Transition.TRANSITION_CONFIGURE, INACTIVE: Transition.TRANSITION_ACTIVATE})
PLANS = {
    ManageGraph.Request.STARTUP: UP,
    ManageGraph.Request.RESUME: UP,  # (nav2's name after a pause; from unconfigured, it configures too)
    ManageGraph.Request.PAUSE: (-1, INACTIVE, {ACTIVE: Transition.TRANSITION_DEACTIVATE}),
    ManageGraph.Request.RESET: (-1, UNCONFIGURED, {ACTIVE: Transition.TRANSITION_DEACTIVATE,
                                                   INACTIVE: Transition.TRANSITION_CLEANUP}),
    ManageGraph.Request.SHUTDOWN: (-1, FINALIZED, {ACTIVE: Transition.TRANSITION_DEACTIVATE,
                                                   INACTIVE: Transition.TRANSITION_CLEANUP,
                                                   UNCONFIGURED: Transition.TRANSITION_UNCONFIGURED_SHUTDOWN}),
}
COMMAND_NAMES = {ManageGraph.Request.STARTUP: "startup", ManageGraph.Request.PAUSE: "pause",
                 ManageGraph.Request.RESUME: "resume", ManageGraph.Request.RESET: "reset",
                 ManageGraph.Request.SHUTDOWN: "shutdown"}
GOAL_OF = {Transition.TRANSITION_CONFIGURE: INACTIVE, Transition.TRANSITION_ACTIVATE: ACTIVE,  # on success
           Transition.TRANSITION_DEACTIVATE: INACTIVE, Transition.TRANSITION_CLEANUP: UNCONFIGURED,
           Transition.TRANSITION_UNCONFIGURED_SHUTDOWN: FINALIZED}
REACHED = {ACTIVE: GraphState.ACTIVE, INACTIVE: GraphState.INACTIVE, UNCONFIGURED: GraphState.UNCONFIGURED,
           FINALIZED: GraphState.FINALIZED}


@dataclass(frozen=True)
class ManagerSettings:
    """The lifecycle manager's ROS parameters."""

    node_names: tuple = setting((names.SIM_NODE, names.LEARNER_NODE, names.SELECTOR_NODE),
                                "the managed nodes in bring-up order: graph names (sim, sim_1, learner, selector, "
                                "experiment) or full names (/musel/sim)")
    autostart: bool = setting(True, "bring the graph up as soon as the manager starts")
    transition_timeout: float = setting(60.0, "seconds one node may take for one transition (the learner's "
                                              "configure waits for the task and builds the model)")
    wait_timeout: float = setting(60.0, "seconds to wait for a managed node to appear")
    watch_period: float = setting(1.0, "seconds between two readings of every node's state while the graph is "
                                       "meant to be active (0: none)")

    def __post_init__(self):
        if not self.node_names:
            raise ValueError("node_names must name at least one node")
        for name in ("transition_timeout", "wait_timeout"):
            if getattr(self, name) <= 0:
                raise ValueError(f"{name} must be > 0, got {getattr(self, name)}")
        if self.watch_period < 0:
            raise ValueError(f"watch_period must be >= 0, got {self.watch_period}")


def full_name(node: str) -> str:
    """/musel/<node> for a graph name, a full name as it is."""
    return node if node.startswith("/") else names.node_path(node)


class LifecycleManager(Node):
    def __init__(self, overrides: dict | None = None, **node_kwargs):
        super().__init__(names.LIFECYCLE_MANAGER_NODE, namespace=names.NAMESPACE, **node_kwargs)
        self.settings = s = declare_settings(self, ManagerSettings, overrides)
        self.diagnostics = Diagnostics(self, lambda: {"nodes": " ".join(self.state.nodes)},
                                       lambda: self.state.state)
        refuse_undeclared_parameters(self)
        nodes = [full_name(n) for n in s.node_names]
        self.group = ReentrantCallbackGroup()  # calls await while other callbacks run
        self.change = {n: self.create_client(ChangeState, f"{n}/change_state", callback_group=self.group)
                       for n in nodes}
        self.get = {n: self.create_client(GetState, f"{n}/get_state", callback_group=self.group) for n in nodes}
        self.publisher = self.create_publisher(GraphState, names.GRAPH_STATE_TOPIC, STATE_QOS)
        self.state = GraphState(state=GraphState.UNCONFIGURED, nodes=nodes, node_states=[UNKNOWN] * len(nodes),
                                message="waiting for a command")
        self.busy, self.wanted = False, None  # a command in progress; the state the last command drives to
        self.commands, self._watching, self._lock = 0, False, threading.Lock()  # commands started; a watch reading
        self._publish()
        serve(self, ManageGraph, f"~/{names.MANAGE_GRAPH}", self.on_manage, callback_group=self.group)
        serve(self, GetGraphState, f"~/{names.GET_GRAPH_STATE}", self.on_get_state, callback_group=self.group)
        if s.autostart:
            self._start = self.create_timer(0.0, self._autostart, callback_group=self.group)
        if s.watch_period:
            self.create_timer(s.watch_period, self._watch, callback_group=self.group)

    async def _autostart(self):
        self.destroy_timer(self._start)
        await self.command(ManageGraph.Request.STARTUP)

    async def on_manage(self, request, response):
        if request.command not in PLANS:
            known = ", ".join(f"{c} ({n})" for c, n in COMMAND_NAMES.items())
            raise ValueError(f"unknown command {request.command}; known: {known}")
        ok = await self.command(request.command)
        response.state = self.state
        if not ok:
            raise RuntimeError(self.state.message)
        response.message = self.state.message

    def on_get_state(self, request, response):
        response.state = self.state

    async def command(self, command: int) -> bool:
        """Carry out one command (PLANS); False when it failed (the graph's state says why). The graph is meant
        to be in the command's state from its start (the watch then neither undoes a pause nor retries a startup
        that failed)."""
        order, target, steps = PLANS[command]
        name = COMMAND_NAMES[command]
        with self._lock:  # callbacks of a multi-threaded executor may ask at one moment
            if self.busy:
                raise RuntimeError(f"a command is in progress ({self.state.state}); try again when it ends")
            self.busy, self.wanted, self.commands = True, target, self.commands + 1
        try:
            self._set(GraphState.COMING_UP if target == ACTIVE else GraphState.GOING_DOWN, f"{name} in progress")
            for node in self.state.nodes[::order]:
                failure = await self._drive(node, target, steps)
                if failure:
                    self._set(GraphState.FAILED, f"{name}: {failure}")
                    self.get_logger().error(self.state.message)
                    return False
            self._set(REACHED[target], f"{name} done: every node {target}")
            self.get_logger().info(self.state.message)
            return True
        finally:
            self.busy = False

    async def _drive(self, node: str, target: str, steps: dict) -> str:
        """Drive one node to `target`; '' or what went wrong. Going down, a node that is gone (its get_state is
        no longer discovered) is passed over: it is down already."""
        if target != ACTIVE and not self.get[node].service_is_ready():
            self._record(node, UNKNOWN)
            return ""
        state = await self._state_of(node, self.settings.wait_timeout)
        while state != target:
            if state not in steps:
                return f"{node} is {state}, which does not lead to {target}"
            try:
                answer = await ask_async(self, self.change[node], ChangeState.Request(
                    transition=Transition(id=steps[state])), self.settings.transition_timeout, self.group,
                    again=False)
            except Unanswered as exc:
                return str(exc)
            if not answer.success:
                return f"{node} failed to leave {state} (its log and /diagnostics say why)"
            state = GOAL_OF[steps[state]]  # (a node shut down has ended: nothing would answer a get_state)
            self._record(node, state)
        return ""

    async def _state_of(self, node: str, patience: float, record: bool = True) -> str:
        """The node's lifecycle state label, recorded in the graph's state: answered within `patience` seconds
        (asked again while unanswered); UNKNOWN where it was not. A node that did not answer but is still on the
        graph (discovered) is busy, e.g. a single-threaded sim in a long batch: its last known state stands."""
        try:
            answer = await ask_async(self, self.get[node], GetState.Request(), patience, self.group,
                                     again_after=min(patience, ASK_AGAIN_AFTER_S))
            state = answer.current_state.label
        except Unanswered as exc:
            known = self.state.node_states[self.state.nodes.index(node)]
            state = known if exc.why == NO_ANSWER and self.get[node].service_is_ready() else UNKNOWN
        if record:
            self._record(node, state)
        return state

    def _record(self, node: str, state: str) -> None:
        """The node's state in the graph's (published when it changed)."""
        states = list(self.state.node_states)
        states[self.state.nodes.index(node)] = state
        if states != list(self.state.node_states):
            self.state.node_states = states
            self._publish()

    async def _watch(self):
        """While the graph is meant to be active: degraded when a node does not answer or left active; a node
        back as unconfigured (it restarted) is brought up again. One watch at a time, and its readings count only
        if no command started while it read them."""
        if self.busy or self.wanted != ACTIVE or self._watching:
            return
        self._watching, started = True, self.commands
        try:
            states = [await self._state_of(node, STATE_TIMEOUT_S, record=False) for node in self.state.nodes]
        finally:
            self._watching = False
        if self.busy or self.commands != started or self.wanted != ACTIVE:
            return
        for node, state in zip(self.state.nodes, states):
            self._record(node, state)
        if all(state == ACTIVE for state in states):
            if self.state.state != GraphState.ACTIVE:
                self._set(GraphState.ACTIVE, "every node active again")
            return
        lost = ", ".join(f"{n} {s}" for n, s in zip(self.state.nodes, states) if s != ACTIVE)
        if self.state.state != GraphState.DEGRADED:
            self._set(GraphState.DEGRADED, f"not active: {lost}")
            self.get_logger().warning(self.state.message)
        if UNCONFIGURED in states or INACTIVE in states:
            await self.command(ManageGraph.Request.STARTUP)

    def _set(self, state: str, message: str) -> None:
        self.state.state, self.state.message = state, message
        self._publish()

    def _publish(self) -> None:
        self.state.active = self.state.state == GraphState.ACTIVE
        self.state.stamp = self.get_clock().now().to_msg()
        self.publisher.publish(self.state)
        self.diagnostics.publish()


def main(args=None):
    end_process(run_node(LifecycleManager, args=args))


if __name__ == "__main__":
    main()
