#!/usr/bin/env python3
"""sim_node's contract beyond the rates: encodings, frames, camera_info, TF tree, ground truth,
services (a bad scenario is refused naming the key; the node keeps running)."""

import os
import tempfile
import unittest

import rospy
import rostest
import tf2_ros
from nav_msgs.msg import Odometry
from sensor_msgs.msg import CameraInfo, Image, LaserScan
from std_srvs.srv import Trigger

from swipebot_msgs.msg import SemanticObjectArray
from swipebot_msgs.srv import LoadScenario


class SimNodeContract(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_sim_node")

    def wait(self, topic, msg_type):
        return rospy.wait_for_message(topic, msg_type, timeout=30.0)

    def test_images_and_camera_info(self):
        color = self.wait("/camera/color/image_raw", Image)
        depth = self.wait("/camera/aligned_depth_to_color/image_raw", Image)
        labels = self.wait("/camera/ground_truth/labels", Image)
        info = self.wait("/camera/color/camera_info", CameraInfo)
        for img, enc, step in ((color, "rgb8", 960), (depth, "16UC1", 640), (labels, "mono8", 320)):
            self.assertEqual((img.encoding, img.width, img.height, img.step), (enc, 320, 240, step))
            self.assertEqual(img.header.frame_id, "camera_color_optical_frame")
            self.assertEqual(len(img.data), step * 240)
        self.assertEqual(info.header.frame_id, "camera_color_optical_frame")
        self.assertEqual((info.K[2], info.K[5]), (160.0, 119.0))
        self.assertGreater(color.header.stamp.to_sec(), 0.0)

    def test_scan_odom_tf_and_ground_truth(self):
        scan = self.wait("/scan", LaserScan)
        self.assertEqual((scan.header.frame_id, len(scan.ranges)), ("laser", 1081))
        self.assertAlmostEqual(scan.angle_max - scan.angle_min, 4.712389, places=4)
        odom = self.wait("/odom", Odometry)
        self.assertEqual((odom.header.frame_id, odom.child_frame_id), ("odom", "base_link"))
        objects = self.wait("/sim/ground_truth/objects", SemanticObjectArray)
        self.assertEqual(objects.header.frame_id, "map")
        self.assertEqual([o.id for o in objects.objects], [1, 2, 3])  # paper_2: index + 1
        self.assertEqual([o.class_name for o in objects.objects], ["box", "oil_barrel", "box"])
        self.assertEqual(objects.objects[1].class_id, 0)  # the barrel is unclassified
        self.assertAlmostEqual(objects.objects[2].centroid.y, -0.78, delta=0.02)
        buffer = tf2_ros.Buffer()
        tf2_ros.TransformListener(buffer)
        for child in ("base_link", "laser", "camera_link", "camera_color_optical_frame"):
            t = buffer.lookup_transform("map", child, rospy.Time(0), rospy.Duration(10.0))
            self.assertEqual(t.header.frame_id, "map")
        cam = buffer.lookup_transform("base_link", "camera_color_optical_frame", rospy.Time(0), rospy.Duration(5.0))
        self.assertAlmostEqual(cam.transform.translation.z, 0.50, places=3)

    def test_services(self):
        rospy.wait_for_service("/sim/load_scenario", 30.0)
        load = rospy.ServiceProxy("/sim/load_scenario", LoadScenario)
        path = os.path.join(tempfile.mkdtemp(), "bad.yaml")
        with open(path, "w") as f:
            f.write("name: bad\nrobot_start: {x: 0, y: 0}\ngoal: {x: 5, y: 0}\nobstacles: []\n")
        reply = load(path)
        self.assertFalse(reply.success)
        self.assertIn("bad.yaml:4: obstacles: unknown key", reply.message)
        self.assertFalse(load("no_such_scenario").success)
        self.assertTrue(load("paper_2").success)
        reset = rospy.ServiceProxy("/sim/reset", Trigger)
        self.assertTrue(reset().success)
        self.wait("/odom", Odometry)  # still running


if __name__ == "__main__":
    rostest.rosrun("swipebot_sim", "sim_node_contract", SimNodeContract)
