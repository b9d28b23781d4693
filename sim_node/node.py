"""sim_node: serves the pybullet push task over ROS 2 (the task's description and execute, which every task's node
serves: musel_ros.ros.task_server; and push, batch push as the push tasks' conveniences).

The work happens in musel_ros.world.push; this node maps requests to it. A refused request (InvalidInputError is a ValueError) answers
success=false with the reason and the node keeps serving (musel_ros.ros.node_support.serve).
"""
from __future__ import annotations


import numpy as np
from rcl_interfaces.msg import ParameterDescriptor

from musel_msgs.msg import PushResult
from musel_msgs.srv import Push, PushBatch
from musel_ros import names
from musel_ros.ros.diagnostics import Diagnostics, executions
from musel_ros.ros.lifecycle import ManagedNode
from musel_ros.ros.node_support import (check_limit, declare_limit, declare_parameters_of, end_process, flat,
                                        read_settings, refuse_undeclared_parameters, rows, run_node)
from musel_ros.ros.task_server import TaskServer
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld
from musel_ros.world.test_grid import PAPER_GRID_SHAPES

MAX_BATCH_ROWS = 1000


class SimNode(ManagedNode):
    """node_name: sim, or sim_<i> for one of several sims (musel_ros.names.sim_node; from a shell, the same
    executable with `--ros-args -r __node:=sim_1`). A managed node (musel_ros.ros.lifecycle): configure builds the
    world and its services; with autostart (the default) that happens here."""

    def __init__(self, overrides: dict | None = None, node_name: str = names.SIM_NODE, **node_kwargs):
        super().__init__(node_name, **node_kwargs)
        declare_parameters_of(self, WorldConfig, overrides)
        self.gui = self.declare_parameter("gui", False, ParameterDescriptor(
            description="open pybullet's window (needs a display)", read_only=True)).value
        self.max_batch_rows = declare_limit(self, "max_batch_rows", MAX_BATCH_ROWS,
                                            "most pushes one Execute or PushBatch call may ask for (each takes "
                                            "~15 ms)")
        self.world = self.task_server = self.config = None
        self._pushes = 0  # by push and push_batch (the task server counts its own)
        rate = executions(lambda: self.pushes_served)
        self.diagnostics = Diagnostics(self, lambda: {"task": self.config.task if self.config else "-", **rate()},
                                       self.describe_state)
        refuse_undeclared_parameters(self)
        if self.autostart:
            self.bring_up()

    def configure(self):
        self.config = c = read_settings(self, WorldConfig)
        self.world = PushWorld(c, gui=self.gui)
        self.serve(Push, f"~/{names.PUSH}", self.on_push)
        self.serve(PushBatch, f"~/{names.PUSH_BATCH}", self.on_push_batch)
        second = c.second_sphere_xy if c.has_second_sphere else (np.nan, np.nan)
        self.task_server = TaskServer(self, self.world, PAPER_GRID_SHAPES[c.task], {
            "sphere_radius": c.sphere_radius, "push_distance": c.push_distance, "second_sphere_x": second[0],
            "second_sphere_y": second[1], "arm_mode": c.arm_mode}, self.max_batch_rows)
        self.get_logger().info(f"task {c.task} ({c.arm_mode} arm), config hash {c.config_hash()}")

    def release(self):
        if self.world is not None:
            self.get_logger().info(f"served {self.pushes_served} pushes")
            self.world.close()
        self.world = self.task_server = self.config = None

    def destroy_node(self):
        self.release()
        super().destroy_node()

    def _sphere_task_only(self, service: str):
        """push and push_batch carry the sphere tasks' (alpha, pos_x, pos_y) -> (dx, dy); other tasks use execute."""
        if self.config.has_box:
            raise ValueError(f"{service} serves the sphere tasks; the box task (4 inputs, 3 effects) is executed "
                             f"through ~/{names.EXECUTE}")

    def on_push(self, request, response):
        self._sphere_task_only(names.PUSH)
        outcome = self.world.push(request.alpha, request.pos_x, request.pos_y)
        self._pushes += 1
        response.result = PushResult(
            alpha=request.alpha, pos_x=request.pos_x, pos_y=request.pos_y,
            effect_dx=float(outcome.effect[0]), effect_dy=float(outcome.effect[1]),
            second_dx=float(outcome.second_effect[0]), second_dy=float(outcome.second_effect[1]),
            settled=outcome.settled, sim_time=outcome.sim_time)
        response.message = "" if outcome.settled else "push hit the settle time cap"

    def on_push_batch(self, request, response):
        self._sphere_task_only(names.PUSH_BATCH)
        check_limit(request.rows, self.max_batch_rows, "rows", "max_batch_rows")
        outcomes = self.world.push_batch(rows(request.inputs, request.rows, self.world.task_space.input_dim, "inputs"))
        self._pushes += len(outcomes)
        response.effects = flat([o.effect for o in outcomes])
        response.second_effects = flat([o.second_effect for o in outcomes])
        response.settled = [o.settled for o in outcomes]
        response.sim_times = [o.sim_time for o in outcomes]
        capped = response.settled.count(False)
        response.message = f"{capped} pushes hit the settle time cap" if capped else ""

    @property
    def pushes_served(self) -> int:
        """Pushes executed for callers (logged at shutdown: how a batch was spread over sims)."""
        return self._pushes + (self.task_server.executed if self.task_server else 0)


def main(args=None):
    end_process(run_node(SimNode, args=args))


if __name__ == "__main__":
    main()
