"""The simulated push task of the paper (Sec. 4.1, Fig. 2): a 7-DOF arm pushes a sphere on a walled table.

The table is confined by four walls and a diagonal wall across the (x_max, y_max) corner, which breaks the
symmetry. push(alpha) at the sphere's initial position (x, y) moves the pusher to
p_start = (x - r cos a, y - r sin a), strikes along the line to p_end = (x + r cos a, y + r sin a) (paper Eq. 9),
withdraws, and waits until every sphere rests. The effect is the pushed sphere's displacement (dx, dy).

Determinism: the same (alpha, x, y) gives a bitwise-identical effect whatever was pushed before and in any process.
That needs deterministicOverlappingPairs, restoring one saved state before every push, a collision pass after the
restore and re-issued motor targets (measured: without them 1-2 of 40 pushes depended on earlier pushes).
"""
from __future__ import annotations

import math
import os
import tempfile
from dataclasses import dataclass

import numpy as np
import pybullet
import pybullet_data

from musel_ros.settings import setting, settings_hash
from musel_ros.task import EFFECT_DIM, TaskSpace

SIM_VERSION = 1  # bump when a code change alters effects: it is part of the config hash that keys cached grids
TASKS = ("one_sphere", "two_sphere")
ARM_MODES = ("full", "fast")
ARM_URDF = "kuka_iiwa/model.urdf"
ARM_FLANGE_LINK = "lbr_iiwa_link_7"
TOOL_DOWN = (0.0, math.pi, 0.0)          # roll, pitch, yaw of the flange with the pusher pointing down
ARM_HOME = (0.0, 0.5, 0.0, -1.6, 0.0, 1.0, 0.0)  # joint angles [rad]: tool above the table, clear of it
TABLE_HALF_Z = 0.02   # half thickness of the table box [m]; its top is z = 0
PARKING_DISTANCE = 50.0  # [m]: far beyond every other body's bounding box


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
            raise ValueError(f"task must be one of {TASKS}, got {self.task!r}")
        if self.arm_mode not in ARM_MODES:
            raise ValueError(f"arm_mode must be one of {ARM_MODES}, got {self.arm_mode!r}")
        if self.push_distance <= self.sphere_radius + self.pusher_radius:
            raise ValueError("push_distance must exceed sphere_radius + pusher_radius (the pusher starts clear)")
        if not 0 < self.time_step <= 0.01:
            raise ValueError(f"time_step must be in (0, 0.01] s, got {self.time_step}")

    @property
    def has_second_sphere(self) -> bool:
        return self.task == "two_sphere"

    @property
    def pusher_clearance(self) -> float:
        """Distance from the sphere's centre that the pusher sweeps during a push, plus the clearance."""
        return self.push_distance + self.pusher_radius + self.wall_clearance

    def task_space(self) -> TaskSpace:
        """Positions from which p_start and p_end, for every alpha, keep the pusher clear of every wall."""
        d = self.pusher_clearance
        x0, x1 = self.arena_x[0] + d, self.arena_x[1] - d
        y0, y1 = self.arena_y[0] + d, self.arena_y[1] - d
        # The diagonal wall's face lies on x + y = c; keep the pusher circle d away from it.
        c = self.arena_x[1] + self.arena_y[1] - self.diagonal_leg - d * math.sqrt(2)
        polygon = np.array([[x0, y0], [x1, y0], [x1, c - x1], [c - y1, y1], [x0, y1]])
        disks = np.zeros((0, 3))
        if self.has_second_sphere:
            disks = np.array([[*self.second_sphere_xy, d + self.sphere_radius]])
        return TaskSpace(alpha_range=self.alpha_range, polygon=polygon, excluded_disks=disks)

    def config_hash(self) -> str:
        """Short content hash: equal configurations give equal effects, so they share cached grids."""
        return settings_hash(self, salt=f"sim-v{SIM_VERSION}")


@dataclass(frozen=True)
class PushOutcome:
    """Result of one push. Lengths in m, times in s."""

    effect: np.ndarray          # (dx, dy) of the pushed sphere
    second_effect: np.ndarray   # (dx, dy) of the second sphere; zeros in one_sphere
    settled: bool               # False: max_settle_time ended the settle phase before the rest rule held
    sim_time: float             # simulated time from the strike's start to rest (or the cap)


def _pusher_urdf(config: WorldConfig) -> str:
    """The iiwa URDF with a capsule pusher fixed to its flange and a tip link at the capsule's lower end."""
    data = pybullet_data.getDataPath()
    with open(os.path.join(data, ARM_URDF)) as f:
        text = f.read()
    text = text.replace('filename="meshes/', f'filename="{os.path.join(data, "kuka_iiwa", "meshes")}/')
    half = config.pusher_length / 2
    base = 0.045  # flange face along link_7's z axis
    tool = f"""
  <joint name="pusher_joint" type="fixed">
    <parent link="{ARM_FLANGE_LINK}"/><child link="pusher"/><origin xyz="0 0 {base + half}"/>
  </joint>
  <link name="pusher">
    <inertial><mass value="0.05"/><inertia ixx="1e-5" ixy="0" ixz="0" iyy="1e-5" iyz="0" izz="1e-5"/></inertial>
    <visual><geometry><capsule radius="{config.pusher_radius}" length="{config.pusher_length}"/></geometry>
      <material name="Pusher"><color rgba="0.95 0.85 0.2 1"/></material></visual>
    <collision><geometry><capsule radius="{config.pusher_radius}" length="{config.pusher_length}"/></geometry>
      </collision>
  </link>
  <joint name="pusher_tip_joint" type="fixed">
    <parent link="pusher"/><child link="pusher_tip"/><origin xyz="0 0 {half}"/>
  </joint>
  <link name="pusher_tip">
    <inertial><mass value="0.001"/><inertia ixx="1e-7" ixy="0" ixz="0" iyy="1e-7" iyz="0" izz="1e-7"/></inertial>
  </link>
</robot>"""
    return text.replace("</robot>", tool)


class _Scene:
    """One pybullet client holding the table, the walls and the spheres (and optionally the arm)."""

    def __init__(self, config: WorldConfig, with_arm: bool, gui: bool = False):
        self.config = config
        self.client = pybullet.connect(pybullet.GUI if gui else pybullet.DIRECT)
        self._setup(with_arm)
        self.state = pybullet.saveState(physicsClientId=self.client)

    def _call(self, fn, *args, **kwargs):
        return fn(*args, physicsClientId=self.client, **kwargs)

    def _setup(self, with_arm: bool):
        c = self.config
        self._call(pybullet.setAdditionalSearchPath, pybullet_data.getDataPath())
        self._call(pybullet.setGravity, 0, 0, -9.81)
        self._call(pybullet.setPhysicsEngineParameter, fixedTimeStep=c.time_step,
                   numSolverIterations=c.solver_iterations, deterministicOverlappingPairs=1)
        self.table = self._add_table()
        self.walls = [self._add_wall(*w) for w in self._wall_boxes()]
        self.sphere = self._add_sphere((0.9, 0.25, 0.1, 1))
        self.second = self._add_sphere((0.2, 0.4, 0.9, 1)) if c.has_second_sphere else None
        self.arm = None
        if with_arm:
            with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
                f.write(_pusher_urdf(c))
            try:
                self.arm = self._call(pybullet.loadURDF, f.name, useFixedBase=True)
            finally:
                os.unlink(f.name)
            joints = [self._call(pybullet.getJointInfo, self.arm, j) for j in
                      range(self._call(pybullet.getNumJoints, self.arm))]
            self.arm_joints = [j[0] for j in joints if j[2] == pybullet.JOINT_REVOLUTE]
            self.tip_link = next(j[0] for j in joints if j[12].decode() == "pusher_tip")
            self.joint_lower = [j[8] for j in joints if j[2] == pybullet.JOINT_REVOLUTE]
            self.joint_upper = [j[9] for j in joints if j[2] == pybullet.JOINT_REVOLUTE]
            pusher_link = next(j[0] for j in joints if j[12].decode() == "pusher")
            self._call(pybullet.changeDynamics, self.arm, pusher_link, restitution=c.sphere_restitution,
                       lateralFriction=c.lateral_friction)
            for joint, angle in zip(self.arm_joints, ARM_HOME):
                self._call(pybullet.resetJointState, self.arm, joint, angle)
        # Save/restore is not compatible with Bullet's sleeping (bullet3 issue #3993): keep every body awake.
        for body in self.spheres() + ([self.arm] if self.arm is not None else []):
            self._call(pybullet.changeDynamics, body, -1,
                       activationState=pybullet.ACTIVATION_STATE_DISABLE_SLEEPING)
        self.park_spheres()

    def _wall_boxes(self):
        """(centre xy, half extents xy, yaw) of the four walls and the diagonal wall."""
        c = self.config
        (x0, x1), (y0, y1), t = c.arena_x, c.arena_y, c.wall_thickness
        cx, cy, hx, hy = (x0 + x1) / 2, (y0 + y1) / 2, (x1 - x0) / 2 + t, (y1 - y0) / 2 + t
        boxes = [((cx, y0 - t / 2), (hx, t / 2), 0.0), ((cx, y1 + t / 2), (hx, t / 2), 0.0),
                 ((x0 - t / 2, cy), (t / 2, hy), 0.0), ((x1 + t / 2, cy), (t / 2, hy), 0.0)]
        leg = c.diagonal_leg
        # The face on x + y = x1 + y1 - leg; the box sits behind it, towards the corner.
        normal = np.array([1.0, 1.0]) / math.sqrt(2)
        mid = np.array([x1 - leg / 2, y1 - leg / 2]) + normal * t / 2
        boxes.append((tuple(mid), (leg / math.sqrt(2), t / 2), -math.pi / 4))
        return boxes

    def _add_table(self):
        """A finite box (not an infinite plane), so that parking the bodies far away drops every contact pair."""
        c = self.config
        margin = 2 * c.wall_thickness
        half = [(c.arena_x[1] - c.arena_x[0]) / 2 + margin, (c.arena_y[1] - c.arena_y[0]) / 2 + margin, TABLE_HALF_Z]
        centre = [np.mean(c.arena_x), np.mean(c.arena_y), -TABLE_HALF_Z]
        shape = self._call(pybullet.createCollisionShape, pybullet.GEOM_BOX, halfExtents=half)
        visual = self._call(pybullet.createVisualShape, pybullet.GEOM_BOX, halfExtents=half,
                            rgbaColor=(0.85, 0.85, 0.8, 1))
        body = self._call(pybullet.createMultiBody, 0, shape, visual, centre)
        self._call(pybullet.changeDynamics, body, -1, lateralFriction=c.lateral_friction,
                   restitution=c.sphere_restitution)
        return body

    def _add_wall(self, centre, half_xy, yaw):
        c = self.config
        half = [half_xy[0], half_xy[1], c.wall_height / 2]
        shape = self._call(pybullet.createCollisionShape, pybullet.GEOM_BOX, halfExtents=half)
        visual = self._call(pybullet.createVisualShape, pybullet.GEOM_BOX, halfExtents=half,
                            rgbaColor=(0.55, 0.45, 0.35, 1))
        body = self._call(pybullet.createMultiBody, 0, shape, visual, [centre[0], centre[1], c.wall_height / 2],
                          pybullet.getQuaternionFromEuler((0, 0, yaw)))
        self._call(pybullet.changeDynamics, body, -1, restitution=c.wall_restitution,
                   lateralFriction=c.lateral_friction)
        return body

    def _add_sphere(self, rgba):
        c = self.config
        shape = self._call(pybullet.createCollisionShape, pybullet.GEOM_SPHERE, radius=c.sphere_radius)
        visual = self._call(pybullet.createVisualShape, pybullet.GEOM_SPHERE, radius=c.sphere_radius,
                            rgbaColor=rgba)
        body = self._call(pybullet.createMultiBody, c.sphere_mass, shape, visual, [0, 0, c.sphere_radius])
        self._call(pybullet.changeDynamics, body, -1, lateralFriction=c.lateral_friction,
                   rollingFriction=c.rolling_friction, spinningFriction=c.spinning_friction,
                   restitution=c.sphere_restitution)
        return body

    def park_spheres(self):
        """Put the spheres where a saved state expects them: pushed sphere at the arena centre, second at home."""
        c = self.config
        self.place(self.sphere, (np.mean(c.arena_x), np.mean(c.arena_y)))
        if self.second is not None:
            self.place(self.second, c.second_sphere_xy)

    def place(self, body, xy, velocity=((0, 0, 0), (0, 0, 0)), orientation=(0, 0, 0, 1), z=None):
        z = self.config.sphere_radius if z is None else z
        self._call(pybullet.resetBasePositionAndOrientation, body, [xy[0], xy[1], z], orientation)
        self._call(pybullet.resetBaseVelocity, body, velocity[0], velocity[1])

    def restore(self):
        """Back to the saved state, with contact manifolds rebuilt in a history-free order.

        restoreState keeps Bullet's contact manifolds, and the solver visits them in creation order, so a push
        would depend (in the last bits) on earlier pushes. Parking every moving body far apart first drops all
        pairs; the collision pass after the restore recreates them in sorted order (deterministicOverlappingPairs).
        """
        for i, body in enumerate(self.spheres() + ([self.arm] if self.arm is not None else [])):
            self._call(pybullet.resetBasePositionAndOrientation, body, [PARKING_DISTANCE * (i + 1), 0, 0],
                       [0, 0, 0, 1])
        self._call(pybullet.performCollisionDetection)
        self._call(pybullet.restoreState, self.state)
        self._call(pybullet.performCollisionDetection)

    def spheres(self):
        return [b for b in (self.sphere, self.second) if b is not None]

    def xy(self, body) -> np.ndarray:
        return np.array(self._call(pybullet.getBasePositionAndOrientation, body)[0][:2])

    def max_speed(self) -> float:
        return max(math.hypot(*self._call(pybullet.getBaseVelocity, b)[0]) for b in self.spheres())

    def step(self):
        self._call(pybullet.stepSimulation)

    def close(self):
        if pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)


class PushWorld:
    """The push task: validates inputs against the task space and executes pushes deterministically.

    Args:
        config: the world; its hash keys cached test grids.
        gui: open pybullet's window (needs a display) instead of DIRECT.
    """

    def __init__(self, config: WorldConfig = WorldConfig(), gui: bool = False):
        self.config = config
        self.task_space = config.task_space()
        self.scene = _Scene(config, with_arm=True, gui=gui)
        # The fast mode settles the spheres in a second, arm-less world: stepping the 7-link arm dominates otherwise.
        self.settle_scene = _Scene(config, with_arm=False) if config.arm_mode == "fast" else None
        self._tool_down = pybullet.getQuaternionFromEuler(TOOL_DOWN)

    def close(self):
        self.scene.close()
        if self.settle_scene is not None:
            self.settle_scene.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # --- kinematics -------------------------------------------------------------------------------------------
    def _tip_target(self, xy, height=0.0) -> list[float]:
        return [float(xy[0]), float(xy[1]), self.config.sphere_radius + height]

    def _ik(self, target, iterations: int, posture: bool = False) -> list[float]:
        """IK for the tip, seeded with the current joint state; posture pulls the null space towards ARM_HOME."""
        s, c = self.scene, self.config
        null_space = {}
        if posture:
            null_space = dict(lowerLimits=s.joint_lower, upperLimits=s.joint_upper, restPoses=list(ARM_HOME),
                              jointRanges=[u - l for l, u in zip(s.joint_lower, s.joint_upper)])
        return list(pybullet.calculateInverseKinematics(
            s.arm, s.tip_link, target, self._tool_down, maxNumIterations=iterations,
            residualThreshold=c.ik_residual, physicsClientId=s.client, **null_space))

    def _teleport_arm(self, target, refinements: int = 2) -> float:
        """Place the arm at the IK solution for target and return the tip's position error [m].

        The first solve keeps the elbow posture near ARM_HOME; the null-space term costs accuracy (mm), so plain
        solves seeded with that pose refine it."""
        s, c = self.scene, self.config
        for i in range(1 + refinements):
            for joint, angle in zip(s.arm_joints, self._ik(target, c.ik_iterations, posture=i == 0)):
                pybullet.resetJointState(s.arm, joint, angle, physicsClientId=s.client)
        tip = pybullet.getLinkState(s.arm, s.tip_link, computeForwardKinematics=True, physicsClientId=s.client)[4]
        return float(np.linalg.norm(np.subtract(tip, target)))

    def _command(self, joint_targets):
        s, c = self.scene, self.config
        n = len(s.arm_joints)
        pybullet.setJointMotorControlArray(s.arm, s.arm_joints, pybullet.POSITION_CONTROL,
                                           targetPositions=joint_targets, forces=[c.motor_force] * n,
                                           positionGains=[c.position_gain] * n, physicsClientId=s.client)

    def ik_errors(self, raw: np.ndarray) -> np.ndarray:
        """N x 3 raw inputs -> N x 2 tip position errors [m] of the IK solutions at p_start and p_end."""
        raw = self.task_space.validate(raw)
        errors = np.empty((len(raw), 2))
        for i, (alpha, x, y) in enumerate(raw):
            start, end = self._push_line(alpha, x, y)
            self.scene.restore()
            errors[i] = [self._teleport_arm(self._tip_target(start)), self._teleport_arm(self._tip_target(end))]
        return errors

    def _push_line(self, alpha, x, y):
        r, d = self.config.push_distance, np.array([math.cos(alpha), math.sin(alpha)])
        return np.array([x, y]) - r * d, np.array([x, y]) + r * d

    # --- pushing ----------------------------------------------------------------------------------------------
    def push(self, alpha: float, x: float, y: float) -> PushOutcome:
        """Execute push(alpha) with the sphere placed at (x, y); raises InvalidInputError for a bad input."""
        alpha, x, y = self.task_space.validate([alpha, x, y])[0]
        return self._push(alpha, x, y)

    def push_batch(self, raw: np.ndarray) -> list[PushOutcome]:
        """Execute every row of an N x 3 raw input array; all rows are validated before the first push."""
        return [self._push(*row) for row in self.task_space.validate(raw)]

    def stage(self, alpha: float, x: float, y: float) -> tuple[np.ndarray, np.ndarray]:
        """Restore the saved state, place the sphere at (x, y) and the pusher at p_start; return (p_start, p_end)."""
        s = self.scene
        start, end = self._push_line(alpha, x, y)
        s.restore()
        s.place(s.sphere, (x, y))
        self._teleport_arm(self._tip_target(start))
        pybullet.performCollisionDetection(physicsClientId=s.client)
        return start, end

    def _push(self, alpha, x, y) -> PushOutcome:
        c, s = self.config, self.scene
        start, end = self.stage(alpha, x, y)
        initial = [s.xy(b) for b in s.spheres()]

        waypoints = self._waypoints(start, end)
        stride = c.fast_ik_stride if c.arm_mode == "fast" else 1
        targets = self._joint_targets(waypoints, stride)
        steps = 0
        for target in targets:
            self._command(target)
            s.step()
            steps += 1
        hold_steps = round(c.hold_time / c.time_step)
        settle_world = s if self.settle_scene is None else self._handover()
        settled, settle_steps = self._settle(settle_world)
        final = [settle_world.xy(b) for b in settle_world.spheres()]
        effects = [f - i for f, i in zip(final, initial)]
        return PushOutcome(
            effect=effects[0],
            second_effect=effects[1] if len(effects) > 1 else np.zeros(EFFECT_DIM),
            settled=settled,
            sim_time=(steps - hold_steps + settle_steps) * c.time_step)

    def _waypoints(self, start, end) -> list[list[float]]:
        """Tip targets for every control step: hold at p_start, strike to p_end, lift."""
        c = self.config
        hold = [self._tip_target(start)] * round(c.hold_time / c.time_step)
        n_strike = round(c.strike_time / c.time_step)
        strike = [self._tip_target(start + (end - start) * (i + 1) / n_strike) for i in range(n_strike)]
        n_lift = round(c.withdraw_time / c.time_step)
        lift = [self._tip_target(end, c.withdraw_height * (i + 1) / n_lift) for i in range(n_lift)]
        return hold + strike + lift

    def _joint_targets(self, waypoints, stride: int):
        """Joint targets per control step; with stride > 1, IK only every stride-th waypoint, interpolated between.

        IK is seeded with the arm's current joint state, so targets are computed as the arm moves."""
        iterations = self.config.motion_ik_iterations
        previous = None
        for i, waypoint in enumerate(waypoints):
            if stride == 1:
                yield self._ik(waypoint, iterations)
                continue
            if i % stride == 0:
                anchor = np.array(self._ik(waypoints[min(i + stride, len(waypoints) - 1)], iterations))
                base = np.array(previous if previous is not None else self._ik(waypoint, iterations))
            fraction = (i % stride + 1) / stride
            previous = list(base + (anchor - base) * fraction)
            yield previous

    def _handover(self) -> _Scene:
        """Copy the spheres' states into the arm-less world (fast mode) and return it."""
        src, dst = self.scene, self.settle_scene
        dst.restore()
        for a, b in zip(src.spheres(), dst.spheres()):
            pos, orn = pybullet.getBasePositionAndOrientation(a, physicsClientId=src.client)
            vel = pybullet.getBaseVelocity(a, physicsClientId=src.client)
            dst.place(b, pos[:2], velocity=vel, orientation=orn, z=pos[2])
        pybullet.performCollisionDetection(physicsClientId=dst.client)
        return dst

    def _settle(self, scene: _Scene) -> tuple[bool, int]:
        """Step until every sphere is slower than rest_speed for rest_steps steps; (settled, steps taken)."""
        c = self.config
        quiet = 0
        max_steps = round(c.max_settle_time / c.time_step)
        for step in range(1, max_steps + 1):
            scene.step()
            quiet = quiet + 1 if scene.max_speed() < c.rest_speed else 0
            if quiet >= c.rest_steps:
                return True, step
        return False, max_steps
