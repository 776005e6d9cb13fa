"""Sensor models: 2D LIDAR by ray casting and the RGB-D camera's parameters (ROS-free)."""

from __future__ import annotations

import dataclasses
import math

import numpy as np
import pybullet as pb


def _check_positive(prefix: str, obj) -> None:
    for f in dataclasses.fields(obj):
        v = getattr(obj, f.name)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0:
            raise ValueError("%s.%s: expected a number > 0, got %r" % (prefix, f.name, v))


@dataclasses.dataclass
class LidarParams:
    """Hokuyo UTM-30LX; documented in config/sim_node.yaml (lidar: keys)."""

    fov_deg: float = 270.0
    step_deg: float = 0.25
    range_min: float = 0.1
    range_max: float = 30.0
    rate_hz: float = 20.0
    noise_std: float = 0.0

    def validate(self) -> None:
        _check_positive("lidar", dataclasses.replace(self, noise_std=self.noise_std + 1.0))
        if self.range_min >= self.range_max:
            raise ValueError("lidar.range_min must be below lidar.range_max")
        if self.fov_deg > 360.0:
            raise ValueError("lidar.fov_deg: at most 360, got %r" % self.fov_deg)

    @property
    def count(self) -> int:
        return int(round(self.fov_deg / self.step_deg)) + 1

    @property
    def angle_min(self) -> float:
        return -math.radians(self.fov_deg) / 2

    @property
    def angle_increment(self) -> float:
        return math.radians(self.step_deg)


@dataclasses.dataclass
class CameraParams:
    """RealSense D435 colour + aligned depth; documented in config/sim_node.yaml (camera: keys)."""

    width: int = 640
    height: int = 480
    fov_y_deg: float = 42.0
    near: float = 0.01
    min_range: float = 0.17
    far: float = 10.0
    rate_hz: float = 10.0

    def validate(self) -> None:
        _check_positive("camera", self)
        for key in ("width", "height"):
            if not isinstance(getattr(self, key), int) or getattr(self, key) < 16:
                raise ValueError("camera.%s: expected an integer >= 16, got %r" % (key, getattr(self, key)))
        if not self.near < self.min_range < self.far:
            raise ValueError(
                "camera: expected near < min_range < far, got %r, %r, %r" % (self.near, self.min_range, self.far)
            )
        if self.fov_y_deg >= 170:
            raise ValueError("camera.fov_y_deg: expected < 170, got %r" % self.fov_y_deg)


class Lidar:
    """Ray-cast scans in the laser frame's x-y plane."""

    def __init__(self, params: LidarParams, rng: np.random.Generator):
        self.params = params
        self.rng = rng
        angles = params.angle_min + params.angle_increment * np.arange(params.count)
        self.local_dirs = np.stack([np.cos(angles), np.sin(angles), np.zeros_like(angles)], axis=1)

    def scan(self, client: int, position: np.ndarray, rotation: np.ndarray, own_body: int = -1) -> np.ndarray:
        """Ranges (float32, metres) from a laser at position with 3x3 rotation (world frame), as
        REP 117 says: +inf = no return within range_max, -inf = a surface closer than range_min (no
        measurement; the ray must not be taken through it). own_body (the robot, which the laser sits
        inside) is never a return."""
        p = self.params
        dirs = self.local_dirs @ rotation.T
        starts = position[None, :] + dirs * p.range_min
        ends = position[None, :] + dirs * p.range_max
        hits = pb.rayTestBatch(starts.tolist(), ends.tolist(), numThreads=1, physicsClientId=client)
        fraction = np.array([h[2] if h[0] >= 0 else np.inf for h in hits])
        ranges = p.range_min + fraction * (p.range_max - p.range_min)
        # A ray that starts inside an object (one pressed against the robot) passes through it: the
        # short stretch from the laser to range_min says whether something other than the robot is there.
        near = pb.rayTestBatch(
            np.repeat(position[None, :], len(dirs), axis=0).tolist(),
            starts.tolist(),
            numThreads=1,
            physicsClientId=client,
        )
        ranges[np.array([h[0] >= 0 and h[0] != own_body for h in near])] = -np.inf
        if p.noise_std > 0:
            ranges = ranges + p.noise_std * self.rng.standard_normal(ranges.shape)
        return ranges.astype(np.float32)
