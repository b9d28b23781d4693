"""The push world's settings (paper Sec. 4.1, Fig. 2): everything that shapes an effect, and the task space it
implies. No pybullet: the run configuration, the CLI and the study read this without loading the simulator.

The table is confined by four walls and a diagonal wall across the (x_max, y_max) corner, which breaks the
symmetry. push(alpha) at the sphere's initial position (x, y) moves the pusher to
p_start = (x - r cos a, y - r sin a), strikes along the line to p_end = (x + r cos a, y + r sin a) (paper Eq. 9),
withdraws, and waits until every sphere rests (musel_ros.world.push).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from musel_ros.records import SceneRecord
from musel_ros.settings import setting, settings_hash
from musel_ros.task import ANGLE, LINEAR, EffectDimension, InputDimension, Region, TaskSpace

TABLE_HALF_Z = 0.02   # half thickness of the table box [m]; its top is z = 0
SIM_VERSION = 2  # bump when a code change alters effects: it is part of the config hash that keys cached grids
TASKS = ("one_sphere", "two_sphere", "box")
BOX_ONLY = ("box_half_size", "box_mass", "max_contact_offset")  # settings that shape only the box task's effects
DIAGONAL_NOTE = "minus the corner cut off by the diagonal wall"


# The typical size of a push's effect [m] (a sphere travels up to a few decimetres): the model's one effect scale
# before each task declared its own, kept so that the push tasks learn bitwise as before (musel_ros.model.scales).
PUSH_EFFECT_SCALE = 0.1


def push_task_space(alpha_range, polygon, excluded_disks=np.zeros((0, 3)), note: str = DIAGONAL_NOTE,
                    keep_out_note: str = "the second sphere") -> TaskSpace:
    """The push tasks' input space: push angle alpha [rad] x the sphere's start (pos_x, pos_y) [m] in a convex
    polygon minus keep-out disks; effect: the sphere's displacement (dx, dy) [m]."""
    polygon = np.asarray(polygon, dtype=float).reshape(-1, 2)
    lo, hi = polygon.min(axis=0), polygon.max(axis=0)
    inputs = (InputDimension("alpha", "rad", ANGLE, *alpha_range),
              InputDimension("pos_x", "m", LINEAR, lo[0], hi[0]),
              InputDimension("pos_y", "m", LINEAR, lo[1], hi[1]))
    effects = (EffectDimension("dx", "m", PUSH_EFFECT_SCALE), EffectDimension("dy", "m", PUSH_EFFECT_SCALE))
    region = Region(("pos_x", "pos_y"), polygon, excluded_disks, note=note, keep_out_note=keep_out_note)
    return TaskSpace(inputs, effects, region)
ARM_MODES = ("full", "fast")


@dataclass(frozen=True)
class WorldConfig:
    """Everything that shapes an effect; its hash keys cached test grids. Lengths in m, times in s, angles in rad."""

    task: str = setting("one_sphere", "one_sphere, or two_sphere (a second, fixed-start sphere moves under physics)")
    arm_mode: str = setting("full", "full: IK every control step; fast: sparse IK and an arm-less settle phase")
    # The arm reaches p_start and p_end with the tool pointing down at 0.36-0.80 m from its base (measured), so the
    # arena sits in that band.
    arena_x: tuple[float, float] = setting((0.34, 0.80), "x of the inner faces of the end walls [m]")
    arena_y: tuple[float, float] = setting((-0.26, 0.26), "y of the inner faces of the side walls [m]")
    diagonal_leg: float = setting(0.18, "length the diagonal wall cuts off both edges at the (x_max, y_max) corner [m]")
    wall_height: float = setting(0.08, "wall height [m]")
    wall_thickness: float = setting(0.02, "wall thickness [m]")
    sphere_radius: float = setting(0.03, "radius of both spheres [m]")
    sphere_mass: float = setting(0.1, "mass of each sphere [kg]")
    second_sphere_xy: tuple[float, float] = setting((0.66, -0.06), "start of the second sphere (two_sphere) [m]")
    box_half_size: float = setting(0.03, "box task: half the edge of the pushed cube [m]")
    box_mass: float = setting(0.2, "box task: mass of the cube [kg]")
    max_contact_offset: float = setting(0.02, "box task: the push line's offset along the pushed face ranges over "
                                              "+- this [m] (off-centre pushes turn the box)")
    pusher_radius: float = setting(0.012, "radius of the capsule pusher on the flange [m]")
    pusher_length: float = setting(0.08, "length of the pusher's cylinder part [m]")
    push_distance: float = setting(0.07, "r of Eq. 9: p_start/p_end = pos -/+ r (cos a, sin a) [m]")
    wall_clearance: float = setting(0.01, "gap kept between the pusher's sweep and any wall or the second sphere [m]")
    alpha_range: tuple[float, float] = setting((-math.pi / 3, math.pi / 3), "push angle range [rad]")
    time_step: float = setting(1.0 / 240.0, "physics time step [s]")
    solver_iterations: int = setting(50, "constraint solver iterations per step")
    lateral_friction: float = setting(0.3, "sliding friction of table, walls, spheres and pusher")
    rolling_friction: float = setting(2e-3, "rolling friction of the spheres (without it they roll for > 15 s)")
    spinning_friction: float = setting(1e-3, "spinning friction of the spheres")
    sphere_restitution: float = setting(0.6, "restitution of spheres, table and pusher")
    wall_restitution: float = setting(0.8, "restitution of the walls")
    hold_time: float = setting(0.05, "time the arm holds at p_start before the strike [s]")
    strike_time: float = setting(0.50, "p_start -> p_end duration [s] (0.28 m/s: 1.2 mm per step, << radius)")
    withdraw_height: float = setting(0.08, "lift of the pusher after the strike [m]")
    withdraw_time: float = setting(0.10, "duration of the lift [s]")
    motor_force: float = setting(300.0, "joint motor force limit [N m] (the iiwa's effort limit)")
    position_gain: float = setting(0.3, "joint position-control gain")
    ik_iterations: int = setting(100, "IK iterations per solve when placing the arm at p_start")
    ik_residual: float = setting(1e-6, "IK residual threshold [m]")
    motion_ik_iterations: int = setting(3, "IK iterations per control step (targets move < 3 mm from a seeded pose)")
    fast_ik_stride: int = setting(8, "fast mode: IK at every n-th waypoint, joint targets interpolated between")
    rest_speed: float = setting(1e-3, "rest rule: every sphere slower than this [m/s] ...")
    rest_steps: int = setting(10, "... for this many consecutive steps")
    max_settle_time: float = setting(10.0, "cap of the settle phase [s]; a capped push reports settled=false")

    def __post_init__(self):
        if self.task not in TASKS:
            raise ValueError(f"task must be one of {', '.join(TASKS)}, got {self.task!r}")
        if self.arm_mode not in ARM_MODES:
            raise ValueError(f"arm_mode must be one of {', '.join(ARM_MODES)}, got {self.arm_mode!r}")
        if self.push_distance <= self.object_half_height + self.pusher_radius:
            raise ValueError("push_distance must exceed the pushed object's half size + pusher_radius (the pusher "
                             "starts clear)")
        if self.has_box and not 0 < self.max_contact_offset < self.box_half_size:
            raise ValueError(f"max_contact_offset must be in (0, box_half_size = {self.box_half_size}) m (the push "
                             f"line must meet the face), got {self.max_contact_offset}")
        if not 0 < self.time_step <= 0.01:
            raise ValueError(f"time_step must be in (0, 0.01] s, got {self.time_step}")

    @property
    def has_second_sphere(self) -> bool:
        return self.task == "two_sphere"

    @property
    def has_box(self) -> bool:
        return self.task == "box"

    @property
    def object_half_height(self) -> float:
        """Half the height of the pushed object: the pusher's tip strikes at this height [m]."""
        return self.box_half_size if self.has_box else self.sphere_radius

    @property
    def pusher_clearance(self) -> float:
        """Distance from the sphere's centre that the pusher sweeps during a push, plus the clearance."""
        return self.push_distance + self.pusher_radius + self.wall_clearance

    def task_space(self) -> TaskSpace:
        """Positions from which p_start and p_end, for every alpha (and contact offset), keep the pusher clear of
        every wall. The box task adds the contact offset [m] to the inputs and the box's turn to the effects, as
        the arc its face centres move, turn = box_half_size * dyaw [m]: in metres like dx and dy, so that one
        test RMSE and one effect scale fit all three (a turn in radians would be ten times the displacements)."""
        d = self.pusher_clearance + (self.max_contact_offset if self.has_box else 0.0)
        x0, x1 = self.arena_x[0] + d, self.arena_x[1] - d
        y0, y1 = self.arena_y[0] + d, self.arena_y[1] - d
        # The diagonal wall's face lies on x + y = c; keep the pusher circle d away from it.
        c = self.arena_x[1] + self.arena_y[1] - self.diagonal_leg - d * math.sqrt(2)
        polygon = np.array([[x0, y0], [x1, y0], [x1, c - x1], [c - y1, y1], [x0, y1]])
        disks = np.zeros((0, 3))
        if self.has_second_sphere:
            disks = np.array([[*self.second_sphere_xy, d + self.sphere_radius]])
        space = push_task_space(self.alpha_range, polygon, disks)
        if not self.has_box:
            return space
        offset = InputDimension("offset", "m", LINEAR, -self.max_contact_offset, self.max_contact_offset)
        return TaskSpace((*space.inputs, offset), (*space.effects, EffectDimension("turn", "m", PUSH_EFFECT_SCALE)),
                         space.region)

    def wall_boxes(self) -> list[tuple[tuple[float, float], tuple[float, float], float]]:
        """(centre xy, half extents xy, yaw) of the four walls and the diagonal wall [m, rad]; z from wall_height."""
        (x0, x1), (y0, y1), t = self.arena_x, self.arena_y, self.wall_thickness
        cx, cy, hx, hy = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2 + t, (y1 - y0) / 2 + t
        boxes = [((cx, y0 - t / 2), (hx, t / 2), 0.0), ((cx, y1 + t / 2), (hx, t / 2), 0.0),
                 ((x0 - t / 2, cy), (t / 2, hy), 0.0), ((x1 + t / 2, cy), (t / 2, hy), 0.0)]
        leg = self.diagonal_leg
        # The face on x + y = x1 + y1 - leg; the box sits behind it, towards the corner.
        normal = np.array([1.0, 1.0]) / math.sqrt(2)
        mid = np.array([x1 - leg / 2, y1 - leg / 2]) + normal * t / 2
        boxes.append((tuple(mid), (leg / math.sqrt(2), t / 2), -math.pi / 4))
        return boxes

    def table_box(self) -> tuple[tuple[float, float, float], tuple[float, float, float]]:
        """(centre xyz, half extents xyz) of the table: a finite box under the arena whose top is z = 0 [m]."""
        margin = 2 * self.wall_thickness
        half = ((self.arena_x[1] - self.arena_x[0]) / 2 + margin, (self.arena_y[1] - self.arena_y[0]) / 2 + margin,
                TABLE_HALF_Z)
        return (float(np.mean(self.arena_x)), float(np.mean(self.arena_y)), -TABLE_HALF_Z), half

    def scene_record(self) -> SceneRecord:
        """The table, the walls, the allowed region and the spheres, for the run's viewer markers."""
        space = self.task_space()
        h = self.wall_height / 2
        boxes = [("table", *self.table_box(), 0.0)] + [
            (f"wall_{i}", (x, y, h), (hx, hy, h), yaw) for i, ((x, y), (hx, hy), yaw) in enumerate(self.wall_boxes())]
        return SceneRecord(self.task, tuple(boxes), space.region.polygon, space.region.excluded_disks, self.alpha_range,
                           self.object_half_height, self.push_distance,
                           tuple(self.second_sphere_xy) if self.has_second_sphere else None)

    def config_hash(self) -> str:
        """Short content hash: equal configurations give equal effects, so they share cached grids."""
        return settings_hash(self, salt=f"sim-v{SIM_VERSION}", exclude=() if self.has_box else BOX_ONLY)


class ConfiguredTask:
    """What a push world shows as a musel_ros.task.Task, wherever it steps (this process: musel_ros.world.push,
    a process of its own: musel_ros.world.process): the name, space and hash of its WorldConfig; close() on exit."""

    def __init__(self, config: WorldConfig):
        self.config = config
        self.task_space = config.task_space()

    @property
    def name(self) -> str:
        return self.config.task

    def config_hash(self) -> str:
        return self.config.config_hash()

    def close(self) -> None:
        raise NotImplementedError

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
