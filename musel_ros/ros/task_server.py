"""Serve any task (musel_ros.task.Task: a task space and an execute) over ROS, so that the learner, the selector and
musel-run work with it unchanged: DescribeTask (the TaskDescription) and Execute (rows of inputs -> rows of effects,
all rows checked before the first runs) under the task node's name. sim_node serves the push tasks with it, and
examples/planar_arm.py a task of your own."""
from __future__ import annotations

from rclpy.node import Node

from musel_msgs.srv import DescribeTask, Execute
from musel_ros import names
from musel_ros.ros.diagnostics import Diagnostics, executions
from musel_ros.ros.lifecycle import ManagedNode
from musel_ros.ros.node_support import check_limit, flat, refuse_undeclared_parameters, rows, run_node, serve
from musel_ros.ros.task_client import description_message


class TaskServer:
    """Args:
        node: the task's node (named names.SIM_NODE, or sim_<i> as one of several).  task: what executes inputs.
        test_grid: points per input dimension of the task's test grid.  metadata: task-specific facts (str -> text).
        max_rows: the most rows one Execute may ask for (a huge request would block the node)."""

    def __init__(self, node: Node, task, test_grid=(), metadata=None, max_rows: int = 1000,
                 limit_parameter: str = "max_batch_rows"):
        self.task, self.max_rows, self.limit_parameter = task, max_rows, limit_parameter
        self.executed = 0  # rows executed
        self.description = description_message(task.name, task.config_hash(), task.task_space, test_grid, metadata,
                                               getattr(task, "execution_time_s", 0.0))
        # A managed node's own serve: its services go at cleanup.
        serving = node.serve if isinstance(node, ManagedNode) else lambda *args: serve(node, *args)
        serving(DescribeTask, f"~/{names.DESCRIBE_TASK}", self.on_describe_task)
        serving(Execute, f"~/{names.EXECUTE}", self.on_execute)

    def on_describe_task(self, request, response):
        response.description = self.description

    def on_execute(self, request, response):
        check_limit(request.rows, self.max_rows, "rows", self.limit_parameter)
        raw = rows(request.inputs, request.rows, self.task.task_space.input_dim, "inputs")
        response.valid = [bool(ok) for ok in self.task.task_space.contains(raw)]  # kept when the batch is refused
        outcome = self.task.execute(raw)  # validates every row first (InvalidInputError: the batch is refused)
        self.executed += len(raw)
        response.effects, response.settled = flat(outcome.effects), [bool(s) for s in outcome.settled]
        response.extra_names = list(outcome.extra_names)
        if outcome.extra_names:
            response.extras = flat(outcome.extras)
        response.failures = list(outcome.failures)
        capped, failed = response.settled.count(False), int(outcome.failed.sum())
        response.message = "; ".join(part for part in (
            f"{capped} of {len(raw)} did not come to rest in time" if capped else "",
            f"{failed} of {len(raw)} failed ({next(f for f in outcome.failures if f)})" if failed else "") if part)


class TaskNode(ManagedNode):
    """The graph's task node for a task of your own: a managed node (musel_ros.ros.lifecycle) whose configure serves
    the task; with autostart (the default) at once."""

    def __init__(self, task, node_name: str = names.SIM_NODE, **node_kwargs):
        super().__init__(node_name, **node_kwargs)
        self.task, self.task_server = task, None
        rate = executions(lambda: self.task_server.executed if self.task_server else 0)
        self.diagnostics = Diagnostics(self, lambda: {"task": task.name, **rate()}, self.describe_state)
        refuse_undeclared_parameters(self)
        if self.autostart:
            self.bring_up()

    def configure(self):
        self.task_server = TaskServer(self, self.task, getattr(self.task, "test_grid", ()))
        self.get_logger().info(f"task {self.task.name} (config hash {self.task.config_hash()})")

    def release(self):
        self.task_server = None


def run_task_node(task, args=None, node_name: str = names.SIM_NODE) -> int:
    """Serve `task` as the graph's task node (/musel/sim by default) until Ctrl-C: what a node of your own runs
    (examples/planar_arm.py). The learner and the selector take the task's description from it."""
    return run_node(lambda: TaskNode(task, node_name), args=args)
