"""The ROS ring: sensor_msgs <-> numpy for the segmentation core.

Images are converted with ``numpy.frombuffer`` (no copy beyond the row padding), which handles
``step`` padding and big-endian data explicitly; every unusable message raises
:class:`ConversionError` with a message that names the topic's problem.
"""

from __future__ import annotations

import numpy as np
from sensor_msgs.msg import CameraInfo, Image, PointCloud2, PointField

from .projection import POINT_DTYPE, Intrinsics, ProjectionError

# encoding -> (dtype, channels)
_ENCODINGS = {
    "rgb8": (np.uint8, 3),
    "bgr8": (np.uint8, 3),
    "mono8": (np.uint8, 1),
    "8UC1": (np.uint8, 1),
    "16UC1": (np.uint16, 1),
    "mono16": (np.uint16, 1),
    "32FC1": (np.float32, 1),
}
COLOR_ENCODINGS = ("rgb8", "bgr8")
DEPTH_ENCODINGS = ("16UC1", "mono16", "32FC1")
LABEL_ENCODINGS = ("mono8", "8UC1")

CLOUD_FIELDS = [
    PointField(name="x", offset=0, datatype=PointField.FLOAT32, count=1),
    PointField(name="y", offset=4, datatype=PointField.FLOAT32, count=1),
    PointField(name="z", offset=8, datatype=PointField.FLOAT32, count=1),
    PointField(name="label", offset=12, datatype=PointField.UINT32, count=1),
    PointField(name="confidence", offset=16, datatype=PointField.FLOAT32, count=1),
]


class ConversionError(ValueError):
    """A message that cannot be converted; the text says why."""


def image_to_numpy(msg: Image, allowed: tuple[str, ...], what: str) -> np.ndarray:
    """Image -> HxW or HxWxC array; ``bgr8`` is returned as RGB. ``what`` names the input in errors."""
    if msg.encoding not in allowed:
        raise ConversionError(
            "%s: encoding %r not supported (expected %s)" % (what, msg.encoding, " or ".join(allowed))
        )
    dtype, channels = _ENCODINGS[msg.encoding]
    dtype = np.dtype(dtype).newbyteorder(">" if msg.is_bigendian else "<")
    row_bytes = msg.width * channels * dtype.itemsize
    if msg.height == 0 or msg.width == 0:
        raise ConversionError("%s: empty image (%dx%d)" % (what, msg.width, msg.height))
    if msg.step < row_bytes or len(msg.data) < msg.step * msg.height:
        raise ConversionError(
            "%s: %d data bytes / step %d too small for %dx%d %s"
            % (what, len(msg.data), msg.step, msg.width, msg.height, msg.encoding)
        )
    raw = np.frombuffer(msg.data, dtype=np.uint8, count=msg.step * msg.height).reshape(msg.height, msg.step)
    arr = raw[:, :row_bytes].view(dtype).reshape(msg.height, msg.width, channels)
    arr = arr.astype(dtype.newbyteorder("="), copy=False)
    if channels == 1:
        arr = arr[:, :, 0]
    if msg.encoding == "bgr8":
        arr = arr[:, :, ::-1]
    return np.ascontiguousarray(arr)


def numpy_to_image(arr: np.ndarray, encoding: str, header) -> Image:
    """A contiguous uint8 HxW (mono8) or HxWx3 (rgb8) array -> Image with ``header``."""
    arr = np.ascontiguousarray(arr)
    msg = Image()
    msg.header = header
    msg.height, msg.width = arr.shape[:2]
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = arr.strides[0]
    msg.data = arr.tobytes()
    return msg


def camera_info_to_intrinsics(msg: CameraInfo, width: int, height: int) -> Intrinsics:
    """K of a CameraInfo for an image of ``width`` x ``height``; a size mismatch is an error.

    A CameraInfo with width/height 0 (size unknown) is accepted as is.
    """
    if (msg.width, msg.height) != (0, 0) and (msg.width, msg.height) != (width, height):
        raise ConversionError(
            "camera_info is for %dx%d but the images are %dx%d" % (msg.width, msg.height, width, height)
        )
    try:
        return Intrinsics.from_k(msg.K)
    except ProjectionError as exc:
        raise ConversionError("camera_info: %s" % exc) from exc


def cloud_to_msg(cloud: np.ndarray, header) -> PointCloud2:
    """``POINT_DTYPE`` records -> the dense, little-endian ``/segmentation/points`` message."""
    if cloud.dtype != POINT_DTYPE:
        raise ConversionError("cloud must have POINT_DTYPE, got %s" % cloud.dtype)
    msg = PointCloud2()
    msg.header = header
    msg.height = 1
    msg.width = cloud.shape[0]
    msg.fields = CLOUD_FIELDS
    msg.is_bigendian = False
    msg.point_step = POINT_DTYPE.itemsize
    msg.row_step = msg.point_step * msg.width
    msg.is_dense = True
    msg.data = cloud.tobytes()
    return msg


def msg_to_cloud(msg: PointCloud2) -> np.ndarray:
    """The inverse of :func:`cloud_to_msg` (for tests and tools): records of ``POINT_DTYPE``."""
    layout = [(f.name, f.offset, f.datatype) for f in msg.fields]
    expected = [(f.name, f.offset, f.datatype) for f in CLOUD_FIELDS]
    if layout != expected or msg.point_step != POINT_DTYPE.itemsize:
        raise ConversionError("not a /segmentation/points layout: %s, point_step %d" % (layout, msg.point_step))
    return np.frombuffer(msg.data, dtype=POINT_DTYPE, count=msg.width * msg.height)
