#!/usr/bin/env python3
"""The cmd_vel watchdog: the robot drives while /cmd_vel comes, and stops 0.5 s (sim time) after the
last command (plus the deceleration ramp). Driving into paper_1's front box reports a contact."""

import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

from swipebot_msgs.msg import ContactEvent


class Watchdog(unittest.TestCase):
    def test_watchdog_stops_robot(self):
        rospy.init_node("test_watchdog")
        odom = []
        contacts = []
        rospy.Subscriber("/odom", Odometry, lambda m: odom.append((m.header.stamp.to_sec(), m.twist.twist.linear.x)))
        rospy.Subscriber("/sim/contacts", ContactEvent, contacts.append)
        pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        rospy.wait_for_message("/odom", Odometry, timeout=30.0)
        cmd = Twist()
        cmd.linear.x = 0.3
        start = rospy.get_time()
        rate = rospy.Rate(20.0)
        while rospy.get_time() - start < 2.0 and not rospy.is_shutdown():
            pub.publish(cmd)
            rate.sleep()
        last_cmd = rospy.get_time()
        moving = [v for t, v in odom if start + 0.8 < t < last_cmd]
        self.assertTrue(moving and max(moving) > 0.2, "the robot should drive: %s" % moving[-5:])
        while rospy.get_time() - last_cmd < 1.5 and not rospy.is_shutdown():
            rospy.sleep(0.05)
        stopped = [abs(v) for t, v in odom if t > last_cmd + 1.0]
        self.assertTrue(stopped, "no odometry after the watchdog")
        self.assertLess(max(stopped), 0.01)
        self.assertIn("box_front", [c.object_name for c in contacts])


if __name__ == "__main__":
    rostest.rosrun("swipebot_sim", "watchdog", Watchdog)
