"""sim_node: serves the pybullet push task over ROS 2 (push, batch push, task description).

The work happens in musel_ros.world.push; this node maps requests to it. A refused request (InvalidInputError is a ValueError) answers
success=false with the reason and the node keeps serving (musel_ros.ros.node_support.serve).
"""
from __future__ import annotations

import sys

import numpy as np
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node

from musel_msgs.msg import PushResult
from musel_msgs.srv import DescribeTask, Push, PushBatch
from musel_ros import names
from musel_ros.ros.node_support import (check_limit, declare_limit, declare_settings, flat,
                                        refuse_undeclared_parameters, rows, run_node, serve)
from musel_ros.task import EFFECT_DIM, INPUT_DIM
from musel_ros.world.config import WorldConfig
from musel_ros.world.push import PushWorld

MAX_BATCH_ROWS = 1000


class SimNode(Node):
    """node_name: sim, or sim_<i> for one of several sims (musel_ros.names.sim_node; from a shell, the same
    executable with `--ros-args -r __node:=sim_1`)."""

    def __init__(self, overrides: dict | None = None, node_name: str = names.SIM_NODE, **node_kwargs):
        super().__init__(node_name, namespace=names.NAMESPACE, **node_kwargs)
        self.config = declare_settings(self, WorldConfig, overrides)
        gui = self.declare_parameter("gui", False, ParameterDescriptor(
            description="open pybullet's window (needs a display)", read_only=True)).value
        self.max_batch_rows = declare_limit(self, "max_batch_rows", MAX_BATCH_ROWS,
                                            "most pushes one PushBatch call may ask for (each takes ~30 ms)")
        refuse_undeclared_parameters(self)
        self.world = PushWorld(self.config, gui=gui)
        self.pushes_served = 0  # pushes executed for callers (logged at shutdown: how a batch was spread over sims)
        serve(self, Push, f"~/{names.PUSH}", self.on_push)
        serve(self, PushBatch, f"~/{names.PUSH_BATCH}", self.on_push_batch)
        serve(self, DescribeTask, f"~/{names.DESCRIBE_TASK}", self.on_describe_task)
        self.get_logger().info(f"serving task {self.config.task} ({self.config.arm_mode} arm), "
                               f"config hash {self.config.config_hash()}")

    def destroy_node(self):
        self.get_logger().info(f"served {self.pushes_served} pushes")
        self.world.close()
        super().destroy_node()

    def on_push(self, request, response):
        outcome = self.world.push(request.alpha, request.pos_x, request.pos_y)
        self.pushes_served += 1
        response.result = PushResult(
            alpha=request.alpha, pos_x=request.pos_x, pos_y=request.pos_y,
            effect_dx=float(outcome.effect[0]), effect_dy=float(outcome.effect[1]),
            second_dx=float(outcome.second_effect[0]), second_dy=float(outcome.second_effect[1]),
            settled=outcome.settled, sim_time=outcome.sim_time)
        response.message = "" if outcome.settled else "push hit the settle time cap"

    def on_push_batch(self, request, response):
        check_limit(request.rows, self.max_batch_rows, "rows", "max_batch_rows")
        outcomes = self.world.push_batch(rows(request.inputs, request.rows, INPUT_DIM, "inputs"))
        self.pushes_served += len(outcomes)
        response.effects = flat([o.effect for o in outcomes])
        response.second_effects = flat([o.second_effect for o in outcomes])
        response.settled = [o.settled for o in outcomes]
        response.sim_times = [o.sim_time for o in outcomes]
        capped = response.settled.count(False)
        response.message = f"{capped} pushes hit the settle time cap" if capped else ""

    def on_describe_task(self, request, response):
        space, config = self.world.task_space, self.config
        response.task = config.task
        response.alpha_min, response.alpha_max = space.alpha_range
        response.region_polygon = flat(space.polygon)
        response.excluded_disks = flat(space.excluded_disks)
        response.region_bounds = flat(space.bounds)
        response.sphere_radius = config.sphere_radius
        response.push_distance = config.push_distance
        response.second_sphere_xy = flat(config.second_sphere_xy if config.has_second_sphere
                                         else (np.nan,) * EFFECT_DIM)
        response.config_hash = config.config_hash()


def main(args=None):
    sys.exit(run_node(SimNode, args=args))


if __name__ == "__main__":
    main()
