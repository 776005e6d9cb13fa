#!/usr/bin/env python3
"""rostest: segmentation_node in oracle mode turns ground-truth labels + depth into the cloud."""

import os
import sys
import threading
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frames  # noqa: E402

from swipebot_segmentation.ros_conversions import msg_to_cloud  # noqa: E402


class OracleTest(unittest.TestCase):
    def setUp(self):
        self.clouds, self.labels = [], []
        self.lock = threading.Lock()
        rospy.Subscriber("/segmentation/points", PointCloud2, self._store, self.clouds)
        rospy.Subscriber("/segmentation/labels", Image, self._store, self.labels)
        self.pubs = [
            rospy.Publisher("/camera/color/image_raw", Image, queue_size=5),
            rospy.Publisher("/camera/aligned_depth_to_color/image_raw", Image, queue_size=5),
            rospy.Publisher("/camera/color/camera_info", CameraInfo, queue_size=5),
            rospy.Publisher("/camera/ground_truth/labels", Image, queue_size=5),
        ]
        self.assertTrue(frames.wait_for_subscribers(self.pubs), "segmentation_node did not subscribe")

    def _store(self, msg, store):
        with self.lock:
            store.append(msg)

    def publish(self, stamp, depth_encoding="16UC1", depth=None):
        rgb = np.full((frames.H, frames.W, 3), 128, np.uint8)
        depth = frames.depth_mm() if depth is None else depth
        self.pubs[0].publish(frames.image(rgb, "rgb8", stamp))
        self.pubs[1].publish(frames.image(depth, depth_encoding, stamp))
        self.pubs[2].publish(frames.camera_info(stamp))
        self.pubs[3].publish(frames.image(frames.ground_truth(), "mono8", stamp))

    def wait_for(self, stamp, timeout=20.0):
        """Publish the good frame `stamp` until its cloud and labels come back."""
        end = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            self.publish(stamp)
            rospy.sleep(0.2)
            with self.lock:
                cloud = [m for m in self.clouds if m.header.stamp == stamp]
                labels = [m for m in self.labels if m.header.stamp == stamp]
            if cloud and labels:
                return cloud[0], labels[0]
        self.fail("no output for the frame stamped %s" % stamp.to_sec())

    def test_cloud_and_labels_from_ground_truth(self):
        self.wait_for(rospy.Time(1000, 0))
        # Bad inputs: the node logs the reason, publishes nothing for them and keeps running.
        bad_stamp = rospy.Time(1001, 0)
        self.publish(bad_stamp, depth_encoding="rgb8", depth=np.zeros((frames.H, frames.W, 3), np.uint8))
        rospy.sleep(0.3)
        small = rospy.Time(1002, 0)
        self.publish(small, depth=np.full((10, 10), 1000, np.uint16))  # depth/colour size mismatch
        rospy.sleep(0.3)
        cloud_msg, labels_msg = self.wait_for(rospy.Time(1003, 0))
        with self.lock:
            self.assertFalse([m for m in self.clouds if m.header.stamp in (bad_stamp, small)])

        self.assertEqual(labels_msg.encoding, "mono8")
        self.assertEqual(labels_msg.header.frame_id, frames.FRAME)
        labels = np.frombuffer(labels_msg.data, np.uint8).reshape(frames.H, frames.W)
        np.testing.assert_array_equal(labels, frames.ground_truth())

        self.assertEqual(cloud_msg.header.frame_id, frames.FRAME)
        self.assertEqual(cloud_msg.point_step, 20)
        self.assertEqual(
            [(f.name, f.offset) for f in cloud_msg.fields],
            [("x", 0), ("y", 4), ("z", 8), ("label", 12), ("confidence", 16)],
        )
        cloud = msg_to_cloud(cloud_msg)
        # stride 2 over 64x48 = 32x24 rays, minus the 2 strided columns without depth.
        self.assertEqual(cloud.size, 24 * 30)
        np.testing.assert_allclose(cloud["z"], frames.DEPTH_MM / 1000.0, atol=1e-6)
        np.testing.assert_array_equal(cloud["confidence"], 1.0)
        gt = frames.ground_truth()[::2, ::2][:, 2:].reshape(-1)
        np.testing.assert_array_equal(cloud["label"], gt)
        self.assertEqual(set(np.unique(cloud["label"]).tolist()), {0, 1, 2})  # background kept
        # The ray of pixel (u, v) = (40, 20): x = (40 - 32) * 2 / 50.
        u, v = 40, 20
        k = (v // 2) * 30 + (u // 2 - 2)
        self.assertAlmostEqual(float(cloud["x"][k]), (u - frames.CX) * 2.0 / frames.FX, places=5)
        self.assertAlmostEqual(float(cloud["y"][k]), (v - frames.CY) * 2.0 / frames.FY, places=5)


if __name__ == "__main__":
    rospy.init_node("test_segmentation_oracle")
    rostest.rosrun("swipebot_segmentation", "segmentation_oracle", OracleTest)
