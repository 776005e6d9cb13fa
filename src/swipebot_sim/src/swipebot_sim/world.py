"""The simulated world: one pybullet physics client with the robot, a scenario's floor, walls and
objects, the sensors, ground truth and contacts (ROS-free; sim_node is a thin ring around it).

Frames: the world frame is the map frame. ``odom`` starts at the robot's start pose; base_link is on
the floor under the robot's centre. Time is simulated seconds since the world was created (it never
goes back, also not on ``load``/``reset``). Object ids are the index in the scenario's object list
+ 1 (walls are not objects).
"""

from __future__ import annotations

import dataclasses
import math
import os
import sys

import numpy as np
import pybullet as pb

from . import models, render
from .robot import WHEEL_JOINTS, Robot, RobotParams
from .scenario import ROUND_KINDS, ObjectSpec, Pose2D, Scenario
from .sensors import CameraParams, Lidar, LidarParams

try:
    from swipebot_msgs.semantic_classes import load_semantic_classes
except ImportError:  # source tree without a built workspace: the sibling package's ROS-free loader
    sys.path.append(
        os.path.normpath(
            os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "swipebot_msgs", "src")
        )
    )
    from swipebot_msgs.semantic_classes import load_semantic_classes


@dataclasses.dataclass
class WorldParams:
    """Documented in config/sim_node.yaml."""

    physics_rate_hz: float = 200.0
    odom_rate_hz: float = 50.0
    objects_rate_hz: float = 5.0
    semantic_classes: str = ""  # path; "" = the shipped swipebot_msgs/config/semantic_classes.yaml
    gui: bool = False
    robot: RobotParams = dataclasses.field(default_factory=RobotParams)
    lidar: LidarParams = dataclasses.field(default_factory=LidarParams)
    camera: CameraParams = dataclasses.field(default_factory=CameraParams)

    def validate(self) -> None:
        for key in ("physics_rate_hz", "odom_rate_hz", "objects_rate_hz"):
            v = getattr(self, key)
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
                raise ValueError("%s: expected a number > 0, got %r" % (key, v))
        for key in ("odom_rate_hz", "objects_rate_hz"):
            if getattr(self, key) > self.physics_rate_hz:
                raise ValueError("%s: at most physics_rate_hz (%g)" % (key, self.physics_rate_hz))
        if self.lidar.rate_hz > self.physics_rate_hz or self.camera.rate_hz > self.physics_rate_hz:
            raise ValueError("lidar.rate_hz and camera.rate_hz: at most physics_rate_hz (%g)" % self.physics_rate_hz)
        self.robot.validate()
        self.lidar.validate()
        self.camera.validate()


@dataclasses.dataclass(frozen=True)
class GroundTruthObject:
    id: int
    name: str
    kind: str
    class_id: int
    class_name: str
    movable: bool
    fragile: bool
    footprint: list  # [(x, y)] convex hull, map frame, counter-clockwise
    centroid: tuple  # (x, y) area centroid of the footprint
    yaw: float


@dataclasses.dataclass(frozen=True)
class Contact:
    object_id: int  # 0 for walls
    name: str
    class_id: int
    fragile: bool
    normal_force: float  # N, the largest per-step sum over the contact points since the last poll


def convex_hull(points) -> list:
    """Counter-clockwise convex hull of 2D points (Andrew's monotone chain)."""
    pts = sorted(set((round(x, 6), round(y, 6)) for x, y in points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def polygon_centroid(poly) -> tuple:
    a = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(poly, poly[1:] + poly[:1], strict=True):
        c = x0 * y1 - x1 * y0
        a += c
        cx += (x0 + x1) * c
        cy += (y0 + y1) * c
    if abs(a) < 1e-12:
        return (sum(p[0] for p in poly) / len(poly), sum(p[1] for p in poly) / len(poly))
    return (cx / (3 * a), cy / (3 * a))


def _local_hull_points(spec: ObjectSpec) -> np.ndarray:
    """Points (N, 3) in the body frame whose projection bounds the object's footprint."""
    sx, sy, sz = spec.size
    if spec.kind in ROUND_KINDS:
        a = np.linspace(0, 2 * math.pi, 16, endpoint=False)
        ring = np.stack([0.5 * sx * np.cos(a), 0.5 * sx * np.sin(a)], axis=1)
    else:
        ring = np.array([[sx / 2, sy / 2], [-sx / 2, sy / 2], [-sx / 2, -sy / 2], [sx / 2, -sy / 2]])
    return np.concatenate([np.hstack([ring, np.full((len(ring), 1), z)]) for z in (-sz / 2, sz / 2)])


class World:
    """A headless (or --gui) pybullet world of one scenario; see the module docstring."""

    def __init__(self, scenario: Scenario, params: WorldParams | None = None, seed: int = 0):
        self.params = params or WorldParams()
        self.params.validate()
        if self.params.gui and not os.environ.get("DISPLAY"):
            raise ValueError("gui: no DISPLAY for the pybullet window (run headless without --gui)")
        self.classes = load_semantic_classes(self.params.semantic_classes or None)
        self.client = pb.connect(pb.GUI if self.params.gui else pb.DIRECT)
        if self.client < 0:
            raise RuntimeError("pybullet could not connect (gui=%s)" % self.params.gui)
        self.dt = 1.0 / self.params.physics_rate_hz
        pb.setGravity(0, 0, -9.81, physicsClientId=self.client)
        pb.setTimeStep(self.dt, physicsClientId=self.client)
        self.rng = np.random.default_rng(seed)
        self.bank = render.TextureBank(self.client)
        try:
            self.robot = Robot(self.client, self.params.robot, self.rng)
        except ValueError:
            pb.disconnect(physicsClientId=self.client)  # refused (the drive model against the URDF)
            raise
        self.lidar = Lidar(self.params.lidar, self.rng)
        self.time = 0.0
        self.step_count = 0
        self._bodies: list[models.Body] = []
        self._objects: list[tuple[ObjectSpec, models.Body]] = []
        self._walls: list[models.Body] = []
        self.load(scenario, seed)

    # -- scenario -----------------------------------------------------------------------------
    def load(self, scenario: Scenario, seed: int = 0) -> None:
        """Replace the floor, walls and objects by the scenario's; the robot restarts at its start."""
        for body in self._bodies:
            pb.removeBody(body.body_id, physicsClientId=self.client)
        self.scenario = scenario
        self.seed = seed
        floor = models.build_floor(self.client, scenario.extent())
        self._walls = [models.build_wall(self.client, w) for w in scenario.all_walls()]
        self._objects = [(spec, models.build_object(self.client, spec)) for spec in scenario.objects]
        self._bodies = floor + self._walls + [b for _, b in self._objects]
        self._info: dict[int, tuple] = {}  # body id -> (object id, name, class id, fragile)
        for i, body in enumerate(self._walls):
            self._info[body.body_id] = (0, "wall_%d" % i, 0, False)
        lut = np.zeros(max(self.robot.body, *(b.body_id for b in self._bodies)) + 2, np.uint8)  # body id + 1 -> class
        for i, (spec, body) in enumerate(self._objects):
            cls = self._class_of(spec.kind)
            class_id = cls.id if cls is not None else 0
            lut[body.body_id + 1] = class_id
            self._info[body.body_id] = (i + 1, spec.name, class_id, bool(cls is not None and cls.fragile))
        self._label_lut = lut
        self._contact_max: dict[int, float] = {}
        self.robot.reset(scenario.robot_start)
        self.randomize_appearance(seed)

    def reset(self) -> None:
        """Reload the current scenario (same appearance seed)."""
        self.load(self.scenario, self.seed)

    def _class_of(self, kind: str):
        return next((c for c in self.classes if c.name == kind), None)

    def randomize_appearance(self, seed: int) -> None:
        """New procedural colours/textures for all objects, walls and the floor (deterministic by seed)."""
        rng = np.random.default_rng(seed)
        floor: dict = {}  # one floor appearance over all its rows
        for body in self._bodies:
            render.apply_appearance(self.client, body, rng, self.bank, floor if body.kind == "floor" else None)

    # -- time ---------------------------------------------------------------------------------
    def step(self, n: int = 1) -> None:
        """Advance n physics steps (1 / physics_rate_hz each): drive, physics, odometry, contacts."""
        for _ in range(n):
            self.robot.apply(self.dt, self.time)
            pb.stepSimulation(physicsClientId=self.client)
            self.time += self.dt
            self.step_count += 1
            self.robot.update_odometry(self.dt)
            self._accumulate_contacts()

    def due(self, rate_hz: float) -> bool:
        """True on the physics steps where a stream of rate_hz is due (the step count is a multiple of
        round(physics_rate / rate))."""
        return self.step_count % max(1, int(round(self.params.physics_rate_hz / rate_hz))) == 0

    # -- robot --------------------------------------------------------------------------------
    def set_cmd_vel(self, linear: float, angular: float) -> None:
        self.robot.command(linear, angular, self.time)

    def set_robot_pose(self, x: float, y: float, yaw: float) -> None:
        """Teleport the robot (rendering, tests); odometry keeps integrating from where it was."""
        self.robot.set_pose(Pose2D(x, y, yaw))

    def robot_pose(self) -> Pose2D:
        """True base_link pose in map."""
        return self.robot.pose2d()

    def odometry(self) -> tuple[Pose2D, tuple[float, float]]:
        """Wheel odometry: base_link pose in odom, and (v m/s, w rad/s) in base_link."""
        x, y, yaw = self.robot.odom
        return Pose2D(float(x), float(y), float(yaw)), self.robot.odom_twist

    def attitude(self) -> tuple[float, float, float]:
        """True base_link height (m), roll and pitch (rad), as an IMU-aided state estimate has them: odom ->
        base_link carries them (the laser and camera frames tip with the body)."""
        return self.robot.attitude()

    def map_to_odom(self) -> Pose2D:
        """Ground-truth map -> odom (stands in for SLAM): true map->base composed with odom->base^-1."""
        t = self.robot_pose()
        o, _ = self.odometry()
        yaw = t.yaw - o.yaw
        c, s = math.cos(yaw), math.sin(yaw)
        return Pose2D(t.x - (c * o.x - s * o.y), t.y - (s * o.x + c * o.y), math.atan2(math.sin(yaw), math.cos(yaw)))

    def wheel_currents(self) -> tuple[float, float, float]:
        """(left A, right A, limit A)."""
        left, right = self.robot.currents()
        return left, right, self.params.robot.current_limit

    def joint_states(self) -> tuple[list[str], list[float], list[float], list[float]]:
        """Wheel joint names, positions (rad), velocities (rad/s), efforts (N·m)."""
        states = self.robot.wheel_states()
        return list(WHEEL_JOINTS), [s[0] for s in states], [s[1] for s in states], [s[2] for s in states]

    # -- sensors ------------------------------------------------------------------------------
    def scan(self) -> np.ndarray:
        pos, rot = self.robot.link_pose("laser")
        return self.lidar.scan(self.client, pos, rot, own_body=self.robot.body)

    def camera_intrinsics(self, width: int, height: int, fov_y_deg: float | None = None):
        """fx, fy, cx, cy of a render at width x height (default field of view: the camera's)."""
        return render.intrinsics(width, height, self.params.camera.fov_y_deg if fov_y_deg is None else fov_y_deg)

    def _render(self, position, rotation, width, height, fov_y_deg):
        c = self.params.camera
        view = render.view_matrix_from_optical(position, rotation)
        proj = render.projection_matrix(width, height, fov_y_deg, c.near, c.far)
        rgb, depth, labels = render.render(self.client, view, proj, width, height, c.near, c.far, self._label_lut)
        # A depth camera has a minimum range: a surface closer than that gives no depth (0), it does
        # not let the camera see through it (a render with the near plane there would).
        depth[depth < c.min_range] = 0.0
        return rgb, depth, labels

    def render_robot_camera(self, width: int | None = None, height: int | None = None):
        """rgb, depth_m, labels from camera_color_optical_frame (default resolution: the camera's)."""
        c = self.params.camera
        pos, rot = self.robot.link_pose("camera_color_optical_frame")
        return self._render(pos, rot, width or c.width, height or c.height, c.fov_y_deg)

    def render_camera(self, eye, target, width: int = 320, height: int = 240, fov_y_deg: float = 42.0):
        """rgb, depth_m, labels from a camera at eye looking at target (world z up)."""
        return self._render(
            np.asarray(eye, float), render.optical_rotation_look_at(eye, target), width, height, fov_y_deg
        )

    def camera_pose(self) -> tuple[np.ndarray, np.ndarray]:
        """World position and 3x3 rotation of camera_color_optical_frame."""
        return self.robot.link_pose("camera_color_optical_frame")

    def snapshot(self) -> list:
        """Poses of everything that moves (robot base, wheels, objects in scenario order): what a
        mirror world of the same scenario needs to render the same image (render_worker)."""
        c = self.client
        bodies = [self.robot.body] + [b.body_id for _, b in self._objects]
        poses = [pb.getBasePositionAndOrientation(b, physicsClientId=c) for b in bodies]
        return [poses, [s[0] for s in self.robot.wheel_states()]]

    def apply_snapshot(self, snapshot: list) -> None:
        poses, wheels = snapshot
        bodies = [self.robot.body] + [b.body_id for _, b in self._objects]
        for body, (pos, orn) in zip(bodies, poses, strict=True):
            pb.resetBasePositionAndOrientation(body, pos, orn, physicsClientId=self.client)
        for joint, angle in zip(self.robot.wheels, wheels, strict=True):
            pb.resetJointState(self.robot.body, joint, angle, physicsClientId=self.client)

    # -- ground truth -------------------------------------------------------------------------
    def objects_ground_truth(self) -> list[GroundTruthObject]:
        out = []
        for i, (spec, body) in enumerate(self._objects):
            pos, orn = pb.getBasePositionAndOrientation(body.body_id, physicsClientId=self.client)
            rot = np.asarray(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
            pts = _local_hull_points(spec) @ rot.T + np.asarray(pos)
            hull = convex_hull(pts[:, :2].tolist())
            cls = self._class_of(spec.kind)
            out.append(
                GroundTruthObject(
                    i + 1,
                    spec.name,
                    spec.kind,
                    cls.id if cls else 0,
                    cls.name if cls else spec.kind,
                    bool(cls and cls.movable),
                    bool(cls and cls.fragile),
                    hull,
                    polygon_centroid(hull),
                    math.atan2(rot[1, 0], rot[0, 0]),
                )
            )
        return out

    def object_body(self, object_id: int) -> int:
        """pybullet body id of object object_id (1-based)."""
        return self._objects[object_id - 1][1].body_id

    def _accumulate_contacts(self) -> None:
        forces: dict[int, float] = {}
        for c in pb.getContactPoints(bodyA=self.robot.body, physicsClientId=self.client):
            if c[2] in self._info:
                forces[c[2]] = forces.get(c[2], 0.0) + c[9]
        for body, f in forces.items():
            self._contact_max[body] = max(self._contact_max.get(body, 0.0), f)

    def pop_contacts(self) -> list[Contact]:
        """Robot contacts with objects and walls since the last call (one entry per body touched)."""
        out = [Contact(*self._info[b], f) for b, f in sorted(self._contact_max.items())]
        self._contact_max = {}
        return out

    def close(self) -> None:
        if self.client >= 0:
            pb.disconnect(physicsClientId=self.client)
            self.client = -1

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()
