"""Synthetic camera frames for the node's rostests (shared by the test scripts)."""

import numpy as np
import rospy
from sensor_msgs.msg import CameraInfo, Image

W, H = 64, 48
FX = FY = 50.0
CX, CY = 32.0, 24.0
FRAME = "camera_color_optical_frame"
DEPTH_MM = 2000


def ground_truth():
    labels = np.zeros((H, W), np.uint8)
    labels[10:30, 8:24] = 1  # box
    labels[20:40, 40:56] = 2  # trash_can
    return labels


def depth_mm():
    depth = np.full((H, W), DEPTH_MM, np.uint16)
    depth[:, 0:4] = 0  # no return: dropped from the cloud
    return depth


def image(arr, encoding, stamp, frame=FRAME):
    msg = Image()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.height, msg.width = arr.shape[:2]
    msg.encoding = encoding
    msg.step = arr.strides[0]
    msg.data = np.ascontiguousarray(arr).tobytes()
    return msg


def camera_info(stamp, width=W, height=H):
    msg = CameraInfo()
    msg.header.stamp = stamp
    msg.header.frame_id = FRAME
    msg.width, msg.height = width, height
    msg.K = [FX, 0.0, CX, 0.0, FY, CY, 0.0, 0.0, 1.0]
    msg.P = [FX, 0.0, CX, 0.0, 0.0, FY, CY, 0.0, 0.0, 0.0, 1.0, 0.0]
    return msg


def wait_for_subscribers(publishers, timeout=30.0):
    end = rospy.Time.now() + rospy.Duration(timeout)
    while not rospy.is_shutdown() and rospy.Time.now() < end:
        if all(p.get_num_connections() > 0 for p in publishers):
            return True
        rospy.sleep(0.05)
    return False
