#!/usr/bin/env python3
"""rostest: costmap_node publishes its layers and objects from a synthetic labelled cloud and scan."""

import math
import threading
import unittest

import numpy as np
import rospy
import rostest
from geometry_msgs.msg import TransformStamped
from nav_msgs.msg import OccupancyGrid
from sensor_msgs.msg import LaserScan, PointCloud2, PointField
from std_srvs.srv import Trigger
from tf2_msgs.msg import TFMessage

from swipebot_msgs.msg import SemanticObject, SemanticObjectArray
from swipebot_msgs.srv import SetObjectState

BOX = (1.6, -0.2, 2.0, 0.2, 0.2)  # x0, y0, x1, y1, height (m, map frame); class box
WALL_X = 3.01
CAM_T = np.array([0.22, 0.0, 0.5])  # base_link -> camera_link (urdf), pitched 30 deg down
PITCH = math.radians(30.0)
LASER_T = (0.17, 0.0, 0.22)


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


# camera_color_optical_frame in map (the robot stands at the map origin).
R_LINK_OPT = np.array([[0, 0, 1], [-1, 0, 0], [0, -1, 0]], dtype=float)
R_MAP_OPT = rot_y(PITCH) @ R_LINK_OPT


def transform(parent, child, xyz, quat, stamp):
    t = TransformStamped()
    t.header.stamp = stamp
    t.header.frame_id = parent
    t.child_frame_id = child
    t.transform.translation.x, t.transform.translation.y, t.transform.translation.z = xyz
    t.transform.rotation.x, t.transform.rotation.y, t.transform.rotation.z, t.transform.rotation.w = quat
    return t


def static_tf():
    now = rospy.Time.now()
    s = math.sin(PITCH / 2.0)
    return TFMessage(
        [
            transform("map", "odom", (0, 0, 0), (0, 0, 0, 1), now),
            transform("odom", "base_link", (0, 0, 0), (0, 0, 0, 1), now),
            transform("base_link", "laser", LASER_T, (0, 0, 0, 1), now),
            transform("base_link", "camera_link", tuple(CAM_T), (0, s, 0, math.cos(PITCH / 2.0)), now),
            # rpy (-pi/2, 0, -pi/2): the REP-103 optical frame
            transform("camera_link", "camera_color_optical_frame", (0, 0, 0), (-0.5, 0.5, -0.5, 0.5), now),
        ]
    )


def scene_points():
    """Map-frame points with labels: the box's top and front faces (1), the floor around it and the wall's face (0)."""
    x0, y0, x1, y1, h = BOX
    xs, ys = np.meshgrid(np.arange(x0, x1, 0.01), np.arange(y0, y1, 0.01))
    top = np.stack([xs.ravel(), ys.ravel(), np.full(xs.size, h)], axis=1)
    zs, ys2 = np.meshgrid(np.arange(0.0, h, 0.01), np.arange(y0, y1, 0.01))
    front = np.stack([np.full(zs.size, x0), ys2.ravel(), zs.ravel()], axis=1)
    fx, fy = np.meshgrid(np.arange(0.6, 2.8, 0.02), np.arange(-1.0, 1.0, 0.02))
    floor = np.stack([fx.ravel(), fy.ravel(), np.zeros(fx.size)], axis=1)
    inside = (floor[:, 0] >= x0 - 0.02) & (floor[:, 0] <= x1 + 0.3) & (np.abs(floor[:, 1]) <= y1 + 0.02)
    floor = floor[~inside]  # hidden under and behind the box
    wz, wy = np.meshgrid(np.arange(0.05, 0.6, 0.02), np.arange(0.4, 1.0, 0.02))
    wall = np.stack([np.full(wz.size, WALL_X), wy.ravel(), wz.ravel()], axis=1)  # beside the box's shadow
    pts = np.concatenate([top, front, floor, wall])
    labels = np.concatenate([np.ones(len(top) + len(front), np.uint32), np.zeros(len(floor) + len(wall), np.uint32)])
    return pts, labels


def cloud_msg(stamp, with_label=True, frame="camera_color_optical_frame"):
    pts, labels = scene_points()
    opt = (pts - CAM_T) @ R_MAP_OPT  # = R_MAP_OPT^T (p - t), row-wise
    n = len(opt)
    rec = np.zeros(n, dtype=[("x", "<f4"), ("y", "<f4"), ("z", "<f4"), ("label", "<u4"), ("confidence", "<f4")])
    rec["x"], rec["y"], rec["z"] = opt[:, 0], opt[:, 1], opt[:, 2]
    rec["label"] = labels
    rec["confidence"] = 1.0
    msg = PointCloud2()
    msg.header.stamp = stamp
    msg.header.frame_id = frame
    msg.height, msg.width = 1, n
    names = ["x", "y", "z", "label", "confidence"] if with_label else ["x", "y", "z"]
    types = [PointField.FLOAT32] * 3 + [PointField.UINT32, PointField.FLOAT32]
    msg.fields = [PointField(nm, 4 * k, types[k], 1) for k, nm in enumerate(names)]
    msg.point_step = 20
    msg.row_step = 20 * n
    msg.is_dense = True
    msg.data = rec.tobytes()
    return msg


def scan_msg(stamp):
    msg = LaserScan()
    msg.header.stamp = stamp
    msg.header.frame_id = "laser"
    msg.angle_min, msg.angle_max = -math.radians(135), math.radians(135)
    msg.angle_increment = math.radians(0.25)
    msg.range_min, msg.range_max = 0.1, 30.0
    x0, y0, x1, y1, _ = BOX
    ranges = []
    for k in range(1081):
        a = msg.angle_min + k * msg.angle_increment
        r = float("inf")
        if math.cos(a) > 1e-6:
            t_box = (x0 - LASER_T[0]) / math.cos(a)
            if abs(t_box * math.sin(a)) <= y1:
                r = t_box
            else:
                t_wall = (WALL_X - LASER_T[0]) / math.cos(a)
                if abs(t_wall * math.sin(a)) <= 1.0:
                    r = t_wall
        ranges.append(r)
    msg.ranges = ranges
    return msg


def cell(grid, x, y):
    i = int(math.floor((x - grid.info.origin.position.x) / grid.info.resolution))
    j = int(math.floor((y - grid.info.origin.position.y) / grid.info.resolution))
    return grid.data[j * grid.info.width + i]


class TestCostmapNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_costmap_node")
        cls.latest = {}
        cls.lock = threading.Lock()
        cls.with_label = True
        cls.frame = "camera_color_optical_frame"
        cls.tf_pub = rospy.Publisher("/tf_static", TFMessage, queue_size=1, latch=True)
        cls.tf_pub.publish(static_tf())
        cls.cloud_pub = rospy.Publisher("/segmentation/points", PointCloud2, queue_size=1)
        cls.scan_pub = rospy.Publisher("/scan", LaserScan, queue_size=1)
        for name in ("static", "movable", "unmovable", "action_cost", "background", "combined"):
            rospy.Subscriber("/costmap/" + name, OccupancyGrid, cls.keep, callback_args=name)
        rospy.Subscriber("/costmap/objects", SemanticObjectArray, cls.keep, callback_args="objects")
        cls.timer = rospy.Timer(rospy.Duration(0.2), cls.feed)

    @classmethod
    def keep(cls, msg, name):
        with cls.lock:
            cls.latest[name] = msg

    @classmethod
    def feed(cls, _event):
        stamp = rospy.Time.now()
        cls.cloud_pub.publish(cloud_msg(stamp, cls.with_label, cls.frame))
        cls.scan_pub.publish(scan_msg(stamp))

    def wait_for(self, predicate, what, timeout=15.0):
        end = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            with self.lock:
                snapshot = dict(self.latest)
            if predicate(snapshot):
                return snapshot
            rospy.sleep(0.1)
        self.fail("timed out waiting for " + what)

    def box_seen(self, s):
        return "objects" in s and len(s["objects"].objects) == 1 and "combined" in s

    def test_1_layers_and_objects(self):
        layers = ("static", "movable", "action_cost", "background")
        # The cloud and the scan arrive on their own topics: wait for a costmap that has both (the box seen,
        # the wall's LIDAR hits marked), not just the first one with the box. Each layer's grid is its own topic
        # too: wait until the movable and action-cost grids have the box (a fresh clone's make test once held an
        # action-cost grid from an update before the box was confirmed: 0 where 8 was due).
        s = self.wait_for(
            lambda s: (
                self.box_seen(s)
                and all(k in s for k in layers)
                and cell(s["combined"], WALL_X + 0.01, 0.5) == 100
                and cell(s["movable"], 1.8, 0.0) > 0
                and cell(s["action_cost"], 1.8, 0.0) > 0
                and cell(s["background"], WALL_X + 0.01, 0.5) == 100
            ),
            "layers, the box in each and the wall's LIDAR hits",
        )
        obj = s["objects"].objects[0]
        self.assertEqual(s["objects"].header.frame_id, "map")
        self.assertEqual(obj.class_name, "box")
        self.assertEqual(obj.state, SemanticObject.STATE_MOVABLE)
        self.assertAlmostEqual(obj.centroid.x, 1.8, delta=0.05)
        self.assertAlmostEqual(obj.centroid.y, 0.0, delta=0.05)
        xs = [p.x for p in obj.footprint.points]
        self.assertAlmostEqual(min(xs), 1.6, delta=0.03)
        self.assertAlmostEqual(max(xs), 2.0, delta=0.03)
        area = 0.16
        self.assertAlmostEqual(obj.push_cost, 2.0 + 12.0 * area, delta=0.3)  # box push-cost model
        combined = s["combined"]
        self.assertEqual((combined.info.width, combined.info.height), (400, 400))
        self.assertAlmostEqual(combined.info.resolution, 0.05, places=5)
        self.assertEqual(combined.header.frame_id, "map")
        self.assertTrue(1 <= cell(combined, 1.8, 0.0) <= 98, "movable box: non-lethal")
        self.assertTrue(1 <= cell(combined, 1.61, 0.0) <= 98, "LIDAR hits on the box are explained")
        self.assertEqual(cell(combined, WALL_X + 0.01, 0.5), 100, "unexplained LIDAR hits are lethal")
        self.assertEqual(cell(s["static"], WALL_X + 0.01, 0.5), 100)
        # The camera saw the wall's face as background: a wall, no object (the planner's look recovery skips it).
        # The box and the wall's part in its shadow are not background; the master grid is the other layers'.
        self.assertEqual(cell(s["background"], WALL_X + 0.01, 0.5), 100)
        self.assertEqual(cell(s["background"], 1.61, 0.0), 0, "the box is an object")
        self.assertEqual(cell(s["background"], WALL_X + 0.01, 0.0), 0, "not seen by the camera")
        self.assertNotEqual(cell(combined, 0.0, 0.0), 100, "the robot's own cell")
        # The grids and the objects arrive separately (maybe from consecutive updates): +-1.
        self.assertAlmostEqual(cell(s["action_cost"], 1.8, 0.0), min(98, round(obj.push_cost * 2)), delta=1)
        self.assertAlmostEqual(cell(s["movable"], 1.8, 0.0), cell(combined, 1.8, 0.0), delta=1)

    def test_2_cloud_without_label_is_dropped_node_keeps_running(self):
        type(self).with_label = False
        rospy.sleep(0.6)
        with self.lock:
            self.latest.pop("combined", None)
        s = self.wait_for(lambda s: "combined" in s, "an update after a cloud without label field")
        self.assertEqual(cell(s["combined"], WALL_X + 0.01, 0.5), 100)
        type(self).with_label = True

    def test_2b_cloud_without_transform_is_dropped_node_keeps_running(self):
        type(self).frame = "no_such_frame"  # waits transform_timeout, then drops (throttled warning)
        rospy.sleep(0.6)
        with self.lock:
            self.latest.pop("combined", None)
        s = self.wait_for(lambda s: "combined" in s, "an update after clouds without a transform")
        self.assertEqual(cell(s["combined"], WALL_X + 0.01, 0.5), 100)
        type(self).frame = "camera_color_optical_frame"

    def test_3_too_heavy_becomes_lethal(self):
        s = self.wait_for(self.box_seen, "the box")
        oid = s["objects"].objects[0].id
        rospy.wait_for_service("/costmap/set_object_state", 5.0)
        set_state = rospy.ServiceProxy("/costmap/set_object_state", SetObjectState)
        bad = set_state(oid + 1000, SemanticObject.STATE_TOO_HEAVY, "test: unknown id")
        self.assertFalse(bad.success)
        res = set_state(oid, SemanticObject.STATE_TOO_HEAVY, "test: stalled")
        self.assertTrue(res.success, res.message)
        s = self.wait_for(
            lambda s: (
                self.box_seen(s)
                and s["objects"].objects[0].state == SemanticObject.STATE_TOO_HEAVY
                and cell(s["combined"], 1.8, 0.0) == 100
            ),
            "the too-heavy box to become lethal",
        )
        self.assertEqual(s["objects"].objects[0].id, oid)

    def test_4_clear(self):
        rospy.wait_for_service("/costmap/clear", 5.0)
        res = rospy.ServiceProxy("/costmap/clear", Trigger)()
        self.assertTrue(res.success)
        # Cleared: the too-heavy verdict is forgotten with the object; the next cloud finds a new box.
        s = self.wait_for(
            lambda s: self.box_seen(s) and s["objects"].objects[0].state == SemanticObject.STATE_MOVABLE,
            "the box to be found again, movable, after clear",
        )
        self.assertTrue(1 <= cell(s["combined"], 1.8, 0.0) <= 98)


if __name__ == "__main__":
    rostest.rosrun("swipebot_costmap_layers", "test_costmap_node", TestCostmapNode)
