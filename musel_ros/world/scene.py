"""One pybullet client holding the push task's bodies: the table, the walls, the pushed object (a sphere, or the
box task's cube), the second sphere and (optionally) the 7-DOF arm with its capsule pusher, with a history-free
restore of one saved state (see `Scene.restore`) and one constraint solve per step (see `ONE_SOLVE_PER_STEP`)."""
from __future__ import annotations

import math
import os
import tempfile

import numpy as np
import pybullet
import pybullet_data

from musel_ros.world.config import WorldConfig

ARM_URDF = "kuka_iiwa/model.urdf"
ARM_FLANGE_LINK = "lbr_iiwa_link_7"
ARM_HOME = (0.0, 0.5, 0.0, -1.6, 0.0, 1.0, 0.0)  # joint angles [rad]: tool above the table, clear of it
PARKING_DISTANCE = 50.0  # [m]: far beyond every other body's bounding box
# pybullet's minimumSolverIslandSize: islands go into one constraint solve until it holds more constraints and contact
# manifolds than this. With pybullet's 0 each island is solved alone and stops iterating at its own residual; but
# islands come from broadphase pairs, which Bullet drops lazily, a history-dependent number of steps after two bodies
# part, so a sphere iterated with the arm's island or alone depending on earlier pushes (docs/SIMULATION.md,
# Determinism). No solve ever holds this many: every step is one solve of all islands, however they are grouped.
ONE_SOLVE_PER_STEP = 2**31 - 1


def pusher_urdf(config: WorldConfig) -> str:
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


class Scene:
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
                   numSolverIterations=c.solver_iterations, deterministicOverlappingPairs=1,
                   minimumSolverIslandSize=ONE_SOLVE_PER_STEP)
        self.table = self._add_table()
        self.walls = [self._add_wall(*w) for w in c.wall_boxes()]
        self.pushed = self._add_box((0.9, 0.25, 0.1, 1)) if c.has_box else self._add_sphere((0.9, 0.25, 0.1, 1))
        self.second = self._add_sphere((0.2, 0.4, 0.9, 1)) if c.has_second_sphere else None
        self.arm = None
        if with_arm:
            with tempfile.NamedTemporaryFile("w", suffix=".urdf", delete=False) as f:
                f.write(pusher_urdf(c))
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
        for body in self.objects() + ([self.arm] if self.arm is not None else []):
            self._call(pybullet.changeDynamics, body, -1,
                       activationState=pybullet.ACTIVATION_STATE_DISABLE_SLEEPING)
        self.park_objects()

    def _add_table(self):
        """A finite box (not an infinite plane), so that parking the bodies far away drops every contact pair."""
        c = self.config
        centre, half = c.table_box()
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

    def _add_box(self, rgba):
        """The box task's cube: the spheres' friction and restitution, its own size and mass."""
        c = self.config
        half = [c.box_half_size] * 3
        shape = self._call(pybullet.createCollisionShape, pybullet.GEOM_BOX, halfExtents=half)
        visual = self._call(pybullet.createVisualShape, pybullet.GEOM_BOX, halfExtents=half, rgbaColor=rgba)
        body = self._call(pybullet.createMultiBody, c.box_mass, shape, visual, [0, 0, c.box_half_size])
        self._call(pybullet.changeDynamics, body, -1, lateralFriction=c.lateral_friction,
                   spinningFriction=c.spinning_friction, restitution=c.sphere_restitution)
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

    def park_objects(self):
        """Put the objects where a saved state expects them: the pushed one at the arena centre, second at home."""
        c = self.config
        self.place(self.pushed, (np.mean(c.arena_x), np.mean(c.arena_y)))
        if self.second is not None:
            self.place(self.second, c.second_sphere_xy)

    def place(self, body, xy, velocity=((0, 0, 0), (0, 0, 0)), orientation=(0, 0, 0, 1), z=None):
        z = self.config.object_half_height if z is None else z
        self._call(pybullet.resetBasePositionAndOrientation, body, [xy[0], xy[1], z], orientation)
        self._call(pybullet.resetBaseVelocity, body, velocity[0], velocity[1])

    def restore(self):
        """Back to the saved state, with contact manifolds rebuilt in a history-free order.

        restoreState keeps Bullet's contact manifolds, and the solver visits them in creation order, so a push
        would depend (in the last bits) on earlier pushes. Parking every moving body far apart first drops all
        pairs; the collision pass after the restore recreates them in sorted order (deterministicOverlappingPairs).
        """
        for i, body in enumerate(self.objects() + ([self.arm] if self.arm is not None else [])):
            self._call(pybullet.resetBasePositionAndOrientation, body, [PARKING_DISTANCE * (i + 1), 0, 0],
                       [0, 0, 0, 1])
        self._call(pybullet.performCollisionDetection)
        self._call(pybullet.restoreState, self.state)
        self._call(pybullet.performCollisionDetection)

    def objects(self):
        """The bodies a push moves: the pushed object and the second sphere (if any)."""
        return [b for b in (self.pushed, self.second) if b is not None]

    def xy(self, body) -> np.ndarray:
        return np.array(self._call(pybullet.getBasePositionAndOrientation, body)[0][:2])

    def yaw(self, body) -> float:
        orientation = self._call(pybullet.getBasePositionAndOrientation, body)[1]
        return float(self._call(pybullet.getEulerFromQuaternion, orientation)[2])

    def max_speed(self) -> float:
        return max(math.hypot(*self._call(pybullet.getBaseVelocity, b)[0]) for b in self.objects())

    def step(self):
        self._call(pybullet.stepSimulation)

    def close(self):
        if pybullet.isConnected(self.client):
            pybullet.disconnect(self.client)
