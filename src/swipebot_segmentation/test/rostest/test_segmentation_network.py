#!/usr/bin/env python3
"""rostest: segmentation_node with the shipped model labels a published image pair; a corrupt
model file makes a second instance refuse to start with the reason."""

import os
import subprocess
import sys
import tempfile
import threading
import unittest

import numpy as np
import rospy
import rostest
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import frames  # noqa: E402

from swipebot_segmentation.ros_conversions import msg_to_cloud  # noqa: E402


class NetworkTest(unittest.TestCase):
    def test_labels_and_cloud_for_an_image_pair(self):
        lock = threading.Lock()
        clouds, labels, overlays = [], [], []

        def store(msg, box):
            with lock:
                box.append(msg)

        rospy.Subscriber("/segmentation/points", PointCloud2, store, clouds)
        rospy.Subscriber("/segmentation/labels", Image, store, labels)
        rospy.Subscriber("/segmentation/overlay", Image, store, overlays)
        pubs = [
            rospy.Publisher("/camera/color/image_raw", Image, queue_size=5),
            rospy.Publisher("/camera/aligned_depth_to_color/image_raw", Image, queue_size=5),
            rospy.Publisher("/camera/color/camera_info", CameraInfo, queue_size=5),
        ]
        self.assertTrue(frames.wait_for_subscribers(pubs, 60.0), "segmentation_node did not subscribe")
        rng = np.random.default_rng(0)
        rgb = rng.integers(0, 255, (frames.H, frames.W, 3), dtype=np.uint8)
        stamp = rospy.Time(2000, 0)
        end = rospy.Time.now() + rospy.Duration(60.0)
        while not rospy.is_shutdown() and rospy.Time.now() < end:
            pubs[0].publish(frames.image(rgb, "rgb8", stamp))
            pubs[1].publish(frames.image(frames.depth_mm(), "16UC1", stamp))
            pubs[2].publish(frames.camera_info(stamp))
            rospy.sleep(0.3)
            with lock:
                if clouds and labels and overlays:
                    break
        with lock:
            self.assertTrue(clouds and labels and overlays, "no outputs from the network path")
            cloud_msg, labels_msg, overlay_msg = clouds[0], labels[0], overlays[0]
        self.assertEqual((labels_msg.width, labels_msg.height, labels_msg.encoding), (frames.W, frames.H, "mono8"))
        self.assertEqual((overlay_msg.width, overlay_msg.height, overlay_msg.encoding), (frames.W, frames.H, "rgb8"))
        self.assertEqual(cloud_msg.header.frame_id, frames.FRAME)
        cloud = msg_to_cloud(cloud_msg)
        self.assertEqual(cloud.size, 24 * 30)  # default cloud_stride 2, two strided columns without depth
        self.assertTrue(np.isin(cloud["label"], [0, 1, 2, 3, 4]).all())
        self.assertTrue(((cloud["confidence"] > 0.0) & (cloud["confidence"] <= 1.0 + 1e-6)).all())
        image_labels = np.frombuffer(labels_msg.data, np.uint8).reshape(frames.H, frames.W)
        np.testing.assert_array_equal(cloud["label"], image_labels[::2, ::2][:, 2:].reshape(-1))

    def test_corrupt_model_refuses_to_start(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "corrupt.pt")
            with open(bad, "wb") as f:
                f.write(b"not a torch file")
            proc = subprocess.run(
                [
                    "rosrun",
                    "swipebot_segmentation",
                    "segmentation_node",
                    "__name:=corrupt_model_node",
                    "_model_path:=" + bad,
                ],
                capture_output=True,
                text=True,
                timeout=60,
            )
        self.assertEqual(proc.returncode, 1, proc.stdout + proc.stderr)
        self.assertIn("refuses to start", proc.stdout + proc.stderr)
        self.assertIn("corrupt.pt", proc.stdout + proc.stderr)


if __name__ == "__main__":
    rospy.init_node("test_segmentation_network")
    rostest.rosrun("swipebot_segmentation", "segmentation_network", NetworkTest)
