"""Back-projection of an aligned depth image into a labelled point cloud (ROS-free).

Contract (docs/architecture.md, ``/segmentation/points``): points are in the camera's optical
frame (REP-103: z forward, x right, y down), metres; every record is ``POINT_DTYPE`` (x y z
float32, label uint32 at byte 12, confidence float32 at byte 16, 20 bytes, little-endian).
Pixels without a depth return (0, NaN, inf, or outside ``[min_depth_m, max_depth_m]``) are
dropped, so the cloud is dense. Background pixels (label 0) are kept: they are rays that prove
cells free.

The pinhole model is the one of ``sensor_msgs/CameraInfo.K``: pixel (u, v) at depth z is
``x = (u - cx) z / fx``, ``y = (v - cy) z / fy``. u, v are the pixel indices of the full-size
image (also when the cloud is subsampled with a stride).
"""

from __future__ import annotations

import dataclasses

import numpy as np

POINT_DTYPE = np.dtype(
    {
        "names": ["x", "y", "z", "label", "confidence"],
        "formats": ["<f4", "<f4", "<f4", "<u4", "<f4"],
        "offsets": [0, 4, 8, 12, 16],
        "itemsize": 20,
    }
)
"""One point of ``/segmentation/points``; ``POINT_DTYPE.itemsize`` is the cloud's point_step."""


class ProjectionError(ValueError):
    """Inputs that cannot be back-projected (bad intrinsics, mismatched sizes)."""


@dataclasses.dataclass(frozen=True)
class Intrinsics:
    """Pinhole intrinsics in pixels (``K = [fx 0 cx; 0 fy cy; 0 0 1]``)."""

    fx: float
    fy: float
    cx: float
    cy: float

    @classmethod
    def from_k(cls, k) -> Intrinsics:
        """From the 9 row-major values of ``CameraInfo.K``; rejects an uncalibrated (zero) K."""
        k = np.asarray(k, dtype=np.float64).reshape(-1)
        if k.size != 9:
            raise ProjectionError("camera matrix K must have 9 values, got %d" % k.size)
        intr = cls(float(k[0]), float(k[4]), float(k[2]), float(k[5]))
        intr.validate()
        return intr

    def validate(self) -> None:
        if not (np.isfinite([self.fx, self.fy, self.cx, self.cy]).all() and self.fx > 0 and self.fy > 0):
            raise ProjectionError(
                "invalid camera intrinsics fx=%r fy=%r cx=%r cy=%r (uncalibrated camera_info? K must have fx, fy > 0)"
                % (self.fx, self.fy, self.cx, self.cy)
            )


def depth_to_metres(depth: np.ndarray) -> np.ndarray:
    """uint16 millimetres (0 = no return) or float metres -> float32 metres (invalid -> 0)."""
    if depth.dtype == np.uint16:
        return depth.astype(np.float32) * np.float32(0.001)
    if depth.dtype in (np.float32, np.float64):
        out = depth.astype(np.float32, copy=True)
        out[~np.isfinite(out)] = 0.0
        return out
    raise ProjectionError("depth must be uint16 millimetres or float metres, got dtype %s" % depth.dtype)


class BackProjector:
    """Vectorised back-projection with cached per-pixel ray factors.

    The rays ``(u - cx) / fx`` and ``(v - cy) / fy`` of the strided pixel grid are computed once
    per (image size, intrinsics, stride) and reused, so a frame costs a few array operations.
    """

    def __init__(self, stride: int = 1, min_depth_m: float = 0.0, max_depth_m: float = float("inf")):
        if int(stride) < 1:
            raise ProjectionError("stride must be >= 1, got %r" % stride)
        if not (0.0 <= min_depth_m < max_depth_m):
            raise ProjectionError("need 0 <= min_depth_m < max_depth_m, got %r, %r" % (min_depth_m, max_depth_m))
        self.stride = int(stride)
        self.min_depth_m = float(min_depth_m)
        self.max_depth_m = float(max_depth_m)
        self._key = None
        self._rays = None

    def _rays_for(self, shape: tuple[int, int], intr: Intrinsics):
        key = (shape, intr, self.stride)
        if key != self._key:
            h, w = shape
            s = self.stride
            u = np.arange(0, w, s, dtype=np.float32)
            v = np.arange(0, h, s, dtype=np.float32)
            rx = (u - np.float32(intr.cx)) / np.float32(intr.fx)
            ry = (v - np.float32(intr.cy)) / np.float32(intr.fy)
            self._rays = (rx[None, :], ry[:, None])
            self._key = key
        return self._rays

    def points(self, depth: np.ndarray, intr: Intrinsics) -> tuple[np.ndarray, np.ndarray]:
        """Back-project every valid strided pixel.

        Returns ``(xyz, valid)``: ``xyz`` float32 (N, 3) in metres, and ``valid`` the boolean
        mask over the strided grid ``depth[::stride, ::stride]`` that selected them (row-major).
        """
        if depth.ndim != 2:
            raise ProjectionError("depth must be a 2-D image, got shape %s" % (depth.shape,))
        intr.validate()
        s = self.stride
        z = depth_to_metres(depth[::s, ::s])
        valid = (z > self.min_depth_m) & (z <= self.max_depth_m)
        rx, ry = self._rays_for(depth.shape, intr)
        zv = z[valid]
        xyz = np.empty((zv.size, 3), dtype=np.float32)
        xyz[:, 0] = np.broadcast_to(rx, z.shape)[valid] * zv
        xyz[:, 1] = np.broadcast_to(ry, z.shape)[valid] * zv
        xyz[:, 2] = zv
        return xyz, valid

    def labelled_cloud(
        self, depth: np.ndarray, labels: np.ndarray, intr: Intrinsics, confidence: np.ndarray | None = None
    ) -> np.ndarray:
        """The ``/segmentation/points`` records (``POINT_DTYPE`` array) of one frame.

        ``labels`` (uint8 class ids) and ``confidence`` (float, softmax probability of the label;
        ``None`` = 1.0) must have the depth image's size: they are sampled at the same pixels.
        """
        if labels.shape != depth.shape:
            raise ProjectionError("labels %s and depth %s differ in size" % (labels.shape, depth.shape))
        if confidence is not None and confidence.shape != depth.shape:
            raise ProjectionError("confidence %s and depth %s differ in size" % (confidence.shape, depth.shape))
        xyz, valid = self.points(depth, intr)
        s = self.stride
        cloud = np.empty(xyz.shape[0], dtype=POINT_DTYPE)
        cloud["x"] = xyz[:, 0]
        cloud["y"] = xyz[:, 1]
        cloud["z"] = xyz[:, 2]
        cloud["label"] = labels[::s, ::s][valid]
        cloud["confidence"] = 1.0 if confidence is None else confidence[::s, ::s][valid]
        return cloud
