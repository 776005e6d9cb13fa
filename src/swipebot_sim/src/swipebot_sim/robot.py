"""The SwipeBot robot in pybullet: differential drive, motor model, wheel odometry (ROS-free).

Motor model (per driven wheel): the wheel runs under velocity control whose torque is capped at the
torque the driver's current limit allows,
    wheel_torque_limit = (current_limit - no_load_current) * torque_constant * gear_ratio,
and the reported current is
    current = |wheel torque| / (torque_constant * gear_ratio) + no_load_current, at most current_limit.
So a push against an object the robot cannot move saturates the current exactly at the limit. The
wheels carry the robot's weight (the casters clear the floor) and their friction is chosen so that the
traction exceeds the torque limit's force: the motors stall rather than the wheels slipping.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pybullet as pb

from .paths import data_path
from .scenario import Pose2D

URDF_PATH = data_path("urdf", "swipebot.urdf")
WHEEL_JOINTS = ("left_wheel_joint", "right_wheel_joint")


@dataclasses.dataclass
class RobotParams:
    """Documented in config/sim_node.yaml (the robot: keys)."""

    radius: float = 0.25
    wheel_radius: float = 0.08
    wheel_separation: float = 0.32
    gear_ratio: float = 20.0
    torque_constant: float = 0.05
    no_load_current: float = 0.2
    current_limit: float = 3.0
    max_linear_vel: float = 0.6
    max_angular_vel: float = 1.5
    max_linear_acc: float = 1.0
    max_angular_acc: float = 3.0
    cmd_vel_timeout: float = 0.5
    wheel_friction: float = 1.5
    body_friction: float = 0.4
    odom_noise: float = 0.0

    @property
    def wheel_torque_limit(self) -> float:
        """N·m at the wheel that the current limit allows."""
        return (self.current_limit - self.no_load_current) * self.torque_constant * self.gear_ratio

    def motor_current(self, wheel_torque: float) -> float:
        """Amperes drawn by a motor delivering wheel_torque (N·m at the wheel)."""
        return min(
            self.current_limit, abs(wheel_torque) / (self.torque_constant * self.gear_ratio) + self.no_load_current
        )

    def validate(self) -> None:
        for f in dataclasses.fields(self):
            v = getattr(self, f.name)
            if not isinstance(v, (int, float)) or isinstance(v, bool) or not math.isfinite(v):
                raise ValueError("robot.%s: expected a finite number, got %r" % (f.name, v))
            if f.name == "odom_noise":
                if v < 0:
                    raise ValueError("robot.odom_noise: expected >= 0, got %r" % v)
            elif v <= 0 and f.name not in ("body_friction",):
                raise ValueError("robot.%s: expected > 0, got %r" % (f.name, v))
        if self.no_load_current >= self.current_limit:
            raise ValueError("robot.no_load_current must be below robot.current_limit")


def _ramp(current: float, target: float, max_step: float) -> float:
    return current + max(-max_step, min(max_step, target - current))


def yaw_of(quat) -> float:
    x, y, z, w = quat
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


class Robot:
    """The robot body in one physics client: drive, watchdog, odometry, currents."""

    def __init__(self, client: int, params: RobotParams, rng: np.random.Generator):
        self.client = client
        self.params = params
        self.rng = rng
        self.body = pb.loadURDF(URDF_PATH, flags=pb.URDF_USE_INERTIA_FROM_FILE, physicsClientId=client)
        self.joint_index: dict[str, int] = {}
        self.link_index: dict[str, int] = {"base_link": -1}
        for j in range(pb.getNumJoints(self.body, physicsClientId=client)):
            info = pb.getJointInfo(self.body, j, physicsClientId=client)
            self.joint_index[info[1].decode()] = j
            self.link_index[info[12].decode()] = j
        self.wheels = [self.joint_index[n] for n in WHEEL_JOINTS]
        self._check_wheels()
        self._inertial_offset = np.asarray(pb.getDynamicsInfo(self.body, -1, physicsClientId=client)[3])
        for link in range(-1, pb.getNumJoints(self.body, physicsClientId=client)):
            pb.changeDynamics(
                self.body,
                link,
                lateralFriction=params.body_friction,
                rollingFriction=0.0,
                spinningFriction=0.0,
                linearDamping=0.0,
                angularDamping=0.0,
                physicsClientId=client,
            )
        for link in ("front_caster_link", "rear_caster_link"):  # frictionless ball casters
            pb.changeDynamics(self.body, self.link_index[link], lateralFriction=0.0, physicsClientId=client)
        for j in self.wheels:
            pb.changeDynamics(self.body, j, lateralFriction=params.wheel_friction, physicsClientId=client)
        self.reset(Pose2D())

    def _check_wheels(self) -> None:
        """The drive model's wheel_radius and wheel_separation are the URDF's: odometry and the wheel speeds
        follow from them, so a mismatch is refused with both values. The track is the distance between the wheel
        joints; a wheel's radius half the height of its collision shape's bounding box, as loaded (whatever the
        shape: pybullet loads a URDF cylinder as a mesh, with a collision margin of a few mm)."""
        frames = [np.asarray(pb.getJointInfo(self.body, j, physicsClientId=self.client)[14]) for j in self.wheels]
        track = float(np.linalg.norm(frames[0] - frames[1]))
        radius = max(
            0.5 * (hi[2] - lo[2])
            for lo, hi in (pb.getAABB(self.body, j, physicsClientId=self.client) for j in self.wheels)
        )
        for name, model, urdf, tolerance in (
            ("wheel_separation", self.params.wheel_separation, track, 1e-6),
            ("wheel_radius", self.params.wheel_radius, radius, 0.005),
        ):
            if abs(model - urdf) > tolerance:
                raise ValueError("robot.%s: %.3f m, but the URDF (%s) has %.3f m" % (name, model, URDF_PATH, urdf))

    # -- pose ---------------------------------------------------------------------------------
    def reset(self, pose: Pose2D) -> None:
        """Place base_link at pose (on the floor), stop, zero odometry and the command."""
        self.set_pose(pose)
        for j in self.wheels:
            pb.resetJointState(self.body, j, 0.0, 0.0, physicsClientId=self.client)
        self.cmd = (0.0, 0.0)
        self.cmd_time = -math.inf
        self.vel = (0.0, 0.0)  # the ramped command actually applied
        self._hold = None  # wheel angles held while stopped
        self.odom = np.zeros(3)  # x, y, yaw of base_link in odom
        self.odom_twist = (0.0, 0.0)

    def set_pose(self, pose: Pose2D) -> None:
        orn = pb.getQuaternionFromEuler((0.0, 0.0, pose.yaw))
        rot = np.asarray(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        pos = np.array([pose.x, pose.y, 0.0]) + rot @ self._inertial_offset
        pb.resetBasePositionAndOrientation(self.body, pos.tolist(), orn, physicsClientId=self.client)
        pb.resetBaseVelocity(self.body, [0, 0, 0], [0, 0, 0], physicsClientId=self.client)

    def base_pose(self) -> tuple[np.ndarray, tuple]:
        """base_link position (3,) and quaternion (x, y, z, w) in the world (= map) frame."""
        pos, orn = pb.getBasePositionAndOrientation(self.body, physicsClientId=self.client)
        rot = np.asarray(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
        return np.asarray(pos) - rot @ self._inertial_offset, orn

    def pose2d(self) -> Pose2D:
        pos, orn = self.base_pose()
        return Pose2D(float(pos[0]), float(pos[1]), yaw_of(orn))

    def attitude(self) -> tuple[float, float, float]:
        """base_link's height above the floor (m), roll and pitch (rad, ZYX Euler angles under the yaw): 0, 0, 0
        on level floor; the body tips when it drives onto an object or is wedged against one."""
        pos, orn = self.base_pose()
        roll, pitch, _ = pb.getEulerFromQuaternion(orn, physicsClientId=self.client)
        return float(pos[2]), float(roll), float(pitch)

    def link_pose(self, name: str) -> tuple[np.ndarray, np.ndarray]:
        """World position and 3x3 rotation of a URDF link frame."""
        if self.link_index[name] < 0:
            pos, orn = self.base_pose()
        else:
            state = pb.getLinkState(
                self.body, self.link_index[name], computeForwardKinematics=True, physicsClientId=self.client
            )
            pos, orn = np.asarray(state[4]), state[5]
        return pos, np.asarray(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)

    # -- drive --------------------------------------------------------------------------------
    def command(self, linear: float, angular: float, now: float) -> None:
        """A cmd_vel (m/s, rad/s in base_link) at sim time now; clipped to the velocity limits."""
        p = self.params
        if not (math.isfinite(linear) and math.isfinite(angular)):
            raise ValueError("cmd_vel must be finite, got (%r, %r)" % (linear, angular))
        self.cmd = (
            max(-p.max_linear_vel, min(p.max_linear_vel, linear)),
            max(-p.max_angular_vel, min(p.max_angular_vel, angular)),
        )
        self.cmd_time = now

    def watchdog_expired(self, now: float) -> bool:
        return now - self.cmd_time > self.params.cmd_vel_timeout

    def apply(self, dt: float, now: float) -> None:
        """Before a physics step: watchdog, acceleration ramp, wheel velocity targets with torque cap."""
        p = self.params
        target = (0.0, 0.0) if self.watchdog_expired(now) else self.cmd
        self.vel = (
            _ramp(self.vel[0], target[0], p.max_linear_acc * dt),
            _ramp(self.vel[1], target[1], p.max_angular_acc * dt),
        )
        v, w = self.vel
        if v == 0.0 and w == 0.0:  # stopped: the driver holds the wheel angles (no creep), same torque cap
            if self._hold is None:
                self._hold = [s[0] for s in self.wheel_states()]
                pb.setJointMotorControlArray(
                    self.body,
                    self.wheels,
                    pb.POSITION_CONTROL,
                    targetPositions=self._hold,
                    targetVelocities=[0.0, 0.0],
                    forces=[p.wheel_torque_limit] * 2,
                    positionGains=[0.5, 0.5],
                    velocityGains=[1.0, 1.0],
                    physicsClientId=self.client,
                )
            return
        self._hold = None
        half = 0.5 * p.wheel_separation
        targets = [(v - w * half) / p.wheel_radius, (v + w * half) / p.wheel_radius]
        pb.setJointMotorControlArray(
            self.body,
            self.wheels,
            pb.VELOCITY_CONTROL,
            targetVelocities=targets,
            forces=[p.wheel_torque_limit] * 2,
            physicsClientId=self.client,
        )

    def wheel_states(self) -> list[tuple[float, float, float]]:
        """(position rad, velocity rad/s, applied torque N·m) of the left and right wheel."""
        return [s[:2] + (s[3],) for s in pb.getJointStates(self.body, self.wheels, physicsClientId=self.client)]

    def update_odometry(self, dt: float) -> None:
        """After a physics step: integrate the wheel speeds (with optional multiplicative noise)."""
        p = self.params
        (_, wl, _), (_, wr, _) = self.wheel_states()
        if p.odom_noise > 0:
            wl *= 1.0 + p.odom_noise * self.rng.standard_normal()
            wr *= 1.0 + p.odom_noise * self.rng.standard_normal()
        v = 0.5 * p.wheel_radius * (wl + wr)
        w = p.wheel_radius * (wr - wl) / p.wheel_separation
        yaw_mid = self.odom[2] + 0.5 * w * dt
        self.odom += (v * math.cos(yaw_mid) * dt, v * math.sin(yaw_mid) * dt, w * dt)
        self.odom[2] = math.atan2(math.sin(self.odom[2]), math.cos(self.odom[2]))
        self.odom_twist = (v, w)

    def currents(self) -> tuple[float, float]:
        """Amperes of the left and right motor."""
        (_, _, tl), (_, _, tr) = self.wheel_states()
        return self.params.motor_current(tl), self.params.motor_current(tr)
