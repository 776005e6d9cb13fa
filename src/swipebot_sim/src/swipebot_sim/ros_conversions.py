"""ROS ring: core data -> ROS messages (no node state; stamps are passed in)."""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET

import numpy as np
from geometry_msgs.msg import Point32, Quaternion, TransformStamped
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan

from swipebot_msgs.msg import ContactEvent, SemanticObject, SemanticObjectArray, WheelCurrents

_ENCODINGS = {"rgb8": (np.uint8, 3), "mono8": (np.uint8, 1), "16UC1": (np.uint16, 1)}


def yaw_quaternion(yaw: float) -> Quaternion:
    return Quaternion(0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def rpy_quaternion(roll: float, pitch: float, yaw: float) -> Quaternion:
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return Quaternion(
        sr * cp * cy - cr * sp * sy,
        cr * sp * cy + sr * cp * sy,
        cr * cp * sy - sr * sp * cy,
        cr * cp * cy + sr * sp * sy,
    )


def image_msg(array: np.ndarray, encoding: str, stamp, frame_id: str) -> Image:
    dtype, channels = _ENCODINGS[encoding]
    array = np.ascontiguousarray(array, dtype=dtype)
    msg = Image()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.height, msg.width = array.shape[:2]
    msg.encoding = encoding
    msg.is_bigendian = 0
    msg.step = msg.width * channels * array.itemsize
    msg.data = array.tobytes()
    return msg


def camera_info_msg(width: int, height: int, intrinsics, stamp, frame_id: str) -> CameraInfo:
    fx, fy, cx, cy = intrinsics
    msg = CameraInfo()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.width, msg.height = width, height
    msg.distortion_model = "plumb_bob"
    msg.D = [0.0] * 5
    msg.K = [fx, 0.0, cx, 0.0, fy, cy, 0.0, 0.0, 1.0]
    msg.R = [1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0]
    msg.P = [fx, 0.0, cx, 0.0, 0.0, fy, cy, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def scan_msg(ranges: np.ndarray, lidar, stamp, frame_id: str = "laser") -> LaserScan:
    msg = LaserScan()
    msg.header.stamp = stamp
    msg.header.frame_id = frame_id
    msg.angle_min = lidar.angle_min
    msg.angle_max = lidar.angle_min + lidar.angle_increment * (lidar.count - 1)
    msg.angle_increment = lidar.angle_increment
    msg.time_increment = 0.0  # all rays are cast at the same instant
    msg.scan_time = 1.0 / lidar.rate_hz
    msg.range_min = lidar.range_min
    msg.range_max = lidar.range_max
    msg.ranges = ranges.tolist()
    return msg


def odom_msg(pose, twist, stamp) -> Odometry:
    msg = Odometry()
    msg.header.stamp = stamp
    msg.header.frame_id = "odom"
    msg.child_frame_id = "base_link"
    msg.pose.pose.position.x, msg.pose.pose.position.y = pose.x, pose.y
    msg.pose.pose.orientation = yaw_quaternion(pose.yaw)
    msg.twist.twist.linear.x, msg.twist.twist.angular.z = twist
    cov = [0.0] * 36
    for i, v in zip((0, 7, 14, 21, 28, 35), (1e-4, 1e-4, 1e6, 1e6, 1e6, 1e-3), strict=True):
        cov[i] = v  # z, roll, pitch unobserved by wheel odometry
    msg.pose.covariance = cov
    msg.twist.covariance = cov
    return msg


def transform_msg(parent: str, child: str, xyz, quaternion: Quaternion, stamp) -> TransformStamped:
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    t.transform.rotation = quaternion
    return t


def pose2d_transform(parent: str, child: str, pose, stamp) -> TransformStamped:
    return transform_msg(parent, child, (pose.x, pose.y, 0.0), yaw_quaternion(pose.yaw), stamp)


def pose3d_transform(parent: str, child: str, pose, attitude, stamp) -> TransformStamped:
    """pose (x, y, yaw) with attitude (z, roll, pitch): a tipped body's frame, the yaw applied last (ZYX)."""
    z, roll, pitch = attitude
    return transform_msg(parent, child, (pose.x, pose.y, z), rpy_quaternion(roll, pitch, pose.yaw), stamp)


def urdf_fixed_transforms(urdf_path: str, stamp) -> list[TransformStamped]:
    """The fixed joints of the URDF (sensor frames, casters) as static transforms."""
    out = []
    for joint in ET.parse(urdf_path).getroot().iter("joint"):
        if joint.get("type") != "fixed":
            continue
        origin = joint.find("origin")
        xyz = [float(v) for v in (origin.get("xyz", "0 0 0") if origin is not None else "0 0 0").split()]
        rpy = [float(v) for v in (origin.get("rpy", "0 0 0") if origin is not None else "0 0 0").split()]
        out.append(
            transform_msg(
                joint.find("parent").get("link"), joint.find("child").get("link"), xyz, rpy_quaternion(*rpy), stamp
            )
        )
    return out


def joint_state_msg(names, positions, velocities, efforts, stamp) -> JointState:
    msg = JointState()
    msg.header.stamp = stamp
    msg.name, msg.position, msg.velocity, msg.effort = list(names), list(positions), list(velocities), list(efforts)
    return msg


def wheel_currents_msg(left: float, right: float, limit: float, stamp) -> WheelCurrents:
    msg = WheelCurrents()
    msg.header.stamp = stamp
    msg.left, msg.right, msg.limit = left, right, limit
    return msg


def objects_msg(objects, classes, max_push_force: float, masses: dict, stamp) -> SemanticObjectArray:
    """Ground truth: state TOO_HEAVY where the object's sliding friction exceeds the robot's push force."""
    msg = SemanticObjectArray()
    msg.header.stamp = stamp
    msg.header.frame_id = "map"
    for o in objects:
        s = SemanticObject()
        s.id = o.id
        s.class_id = o.class_id
        s.class_name = o.class_name
        s.footprint.points = [Point32(x, y, 0.0) for x, y in o.footprint]
        s.centroid.x, s.centroid.y = o.centroid
        area = 0.5 * abs(
            sum(
                x0 * y1 - x1 * y0
                for (x0, y0), (x1, y1) in zip(o.footprint, o.footprint[1:] + o.footprint[:1], strict=True)
            )
        )
        cls = classes.get(o.class_id)
        s.push_cost = cls.push_cost.seconds(area) if cls is not None and o.movable else 0.0
        mass, friction = masses[o.id]
        if o.fragile:
            s.state = SemanticObject.STATE_FRAGILE
        elif not o.movable:
            s.state = SemanticObject.STATE_UNMOVABLE
        elif mass * 9.81 * friction > max_push_force:
            s.state = SemanticObject.STATE_TOO_HEAVY
        else:
            s.state = SemanticObject.STATE_MOVABLE
        msg.objects.append(s)
    return msg


def contact_msg(contact, stamp) -> ContactEvent:
    msg = ContactEvent()
    msg.header.stamp = stamp
    msg.object_name = contact.name
    msg.class_id = contact.class_id
    msg.fragile = contact.fragile
    msg.normal_force = contact.normal_force
    return msg
