"""The simulated push task of the paper (Sec. 4.1, Fig. 2): a 7-DOF arm pushes a sphere on a walled table.

push(alpha) at the sphere's initial position (x, y) moves the pusher to p_start = (x - r cos a, y - r sin a),
strikes along the line to p_end = (x + r cos a, y + r sin a) (paper Eq. 9), withdraws, and waits until every sphere
rests. The effect is the pushed sphere's displacement (dx, dy). The world's settings are musel_ros.world.config.

The box task (beyond the paper) pushes a cube placed at (x, y) with its face square to the push (yaw = alpha), along
the same line shifted by a contact offset o along the face (p -/+ r d + o n, n the face direction): four inputs
(alpha, x, y, o), three effects (dx, dy, turn), since an off-centre push turns the box; turn = box_half_size * dyaw
[m], the arc the face centres move (WorldConfig.task_space says why in metres).

Determinism: the same input gives a bitwise-identical effect whatever was pushed before and in any process. That
needs deterministicOverlappingPairs, restoring one saved state before every push (the moving bodies parked apart
first), a collision pass after the restore, re-issued motor targets, and one constraint solve per step for all
islands (scene.ONE_SOLVE_PER_STEP; without it about 1 push in 1000 depended on earlier ones, and chaotic inputs most
of the time): docs/SIMULATION.md, Determinism.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pybullet

from musel_ros.records import ExecutionRecord
from musel_ros.world.config import ConfiguredTask, WorldConfig
from musel_ros.world.scene import ARM_HOME, Scene

TOOL_DOWN = (0.0, math.pi, 0.0)          # roll, pitch, yaw of the flange with the pusher pointing down
SECOND_SPHERE = ("second_dx", "second_dy")  # the extra observations of a push: the second sphere's displacement [m]


@dataclass(frozen=True)
class PushOutcome:
    """Result of one push. Lengths in m, times in s."""

    effect: np.ndarray          # (dx, dy) of the pushed sphere; (dx, dy, turn) of the box
    second_effect: np.ndarray   # (dx, dy) of the second sphere; zeros in one_sphere
    settled: bool               # False: max_settle_time ended the settle phase before the rest rule held
    sim_time: float             # simulated time from the strike's start to rest (or the cap)


class PushWorld(ConfiguredTask):
    """The push task (a musel_ros.task.Task): validates inputs against the task space and executes pushes
    deterministically.

    Args:
        config: the world; its hash keys cached test grids.
        gui: open pybullet's window (needs a display) instead of DIRECT.
    """

    def __init__(self, config: WorldConfig = WorldConfig(), gui: bool = False):
        super().__init__(config)
        self.scene = Scene(config, with_arm=True, gui=gui)
        # The fast mode settles the spheres in a second, arm-less world: stepping the 7-link arm dominates otherwise.
        self.settle_scene = Scene(config, with_arm=False) if config.arm_mode == "fast" else None
        self._tool_down = pybullet.getQuaternionFromEuler(TOOL_DOWN)

    def execute(self, raw: np.ndarray) -> ExecutionRecord:
        """Push every row (all validated first); the second sphere's displacement comes as extras."""
        outcomes = self.push_batch(raw)
        return ExecutionRecord(np.array([o.effect for o in outcomes]), np.array([o.settled for o in outcomes]),
                               SECOND_SPHERE, np.array([o.second_effect for o in outcomes]))

    def close(self):
        self.scene.close()
        if self.settle_scene is not None:
            self.settle_scene.close()

    # --- kinematics -------------------------------------------------------------------------------------------
    def _tip_target(self, xy, height=0.0) -> list[float]:
        return [float(xy[0]), float(xy[1]), self.config.object_half_height + height]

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
        """N raw input rows -> N x 2 tip position errors [m] of the IK solutions at p_start and p_end."""
        raw = self.task_space.validate(raw)
        errors = np.empty((len(raw), 2))
        for i, row in enumerate(raw):
            start, end = self._push_line(*row)
            self.scene.restore()
            errors[i] = [self._teleport_arm(self._tip_target(start)), self._teleport_arm(self._tip_target(end))]
        return errors

    def _push_line(self, alpha, x, y, offset=0.0):
        r, d = self.config.push_distance, np.array([math.cos(alpha), math.sin(alpha)])
        if not offset:
            return np.array([x, y]) - r * d, np.array([x, y]) + r * d
        shift = offset * np.array([-math.sin(alpha), math.cos(alpha)])
        return np.array([x, y]) - r * d + shift, np.array([x, y]) + r * d + shift

    # --- pushing ----------------------------------------------------------------------------------------------
    def push(self, alpha: float, x: float, y: float) -> PushOutcome:
        """Execute push(alpha) with the sphere placed at (x, y); raises InvalidInputError for a bad input."""
        alpha, x, y = self.task_space.validate([alpha, x, y])[0]
        return self._push(alpha, x, y)

    def push_batch(self, raw: np.ndarray) -> list[PushOutcome]:
        """Execute every row of a raw input array; all rows are validated before the first push."""
        return [self._push(*row) for row in self.task_space.validate(raw)]

    def stage(self, alpha: float, x: float, y: float, offset: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Restore the saved state, place the pushed object at (x, y) (the box square to the push) and the pusher
        at p_start; return (p_start, p_end)."""
        s = self.scene
        start, end = self._push_line(alpha, x, y, offset)
        s.restore()
        if self.config.has_box:
            s.place(s.pushed, (x, y), orientation=pybullet.getQuaternionFromEuler((0.0, 0.0, alpha)))
        else:
            s.place(s.pushed, (x, y))
        self._teleport_arm(self._tip_target(start))
        pybullet.performCollisionDetection(physicsClientId=s.client)
        return start, end

    def _push(self, alpha, x, y, offset=0.0) -> PushOutcome:
        c, s = self.config, self.scene
        start, end = self.stage(alpha, x, y, offset)
        initial = [s.xy(b) for b in s.objects()]
        initial_yaw = s.yaw(s.pushed) if c.has_box else 0.0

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
        final = [settle_world.xy(b) for b in settle_world.objects()]
        effects = [f - i for f, i in zip(final, initial)]
        if c.has_box:  # the turn (yaw wrapped to [-pi, pi)) as the arc of the face centres
            dyaw = (settle_world.yaw(settle_world.pushed) - initial_yaw + math.pi) % (2 * math.pi) - math.pi
            effects[0] = np.append(effects[0], c.box_half_size * dyaw)
        return PushOutcome(
            effect=effects[0],
            second_effect=effects[1] if len(effects) > 1 else np.zeros(2),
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

    def _handover(self) -> Scene:
        """Copy the spheres' states into the arm-less world (fast mode) and return it."""
        src, dst = self.scene, self.settle_scene
        dst.restore()
        for a, b in zip(src.objects(), dst.objects()):
            pos, orn = pybullet.getBasePositionAndOrientation(a, physicsClientId=src.client)
            vel = pybullet.getBaseVelocity(a, physicsClientId=src.client)
            dst.place(b, pos[:2], velocity=vel, orientation=orn, z=pos[2])
        pybullet.performCollisionDetection(physicsClientId=dst.client)
        return dst

    def _settle(self, scene: Scene) -> tuple[bool, int]:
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
