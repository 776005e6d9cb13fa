#!/usr/bin/env python3
"""/cmd_vel reaches the wheels promptly with the simulator running as fast as it can (real_time_factor 0,
full-size camera): each start and each stop shows in the odometry within MAX_LATENCY_S of sim time.
(The physics loop used to take the world's lock again right after each step, so a /cmd_vel callback
waiting on that lock could starve and the robot drove on with the previous command.)"""

import unittest

import rospy
import rostest
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry

MAX_LATENCY_S = 0.25  # sim seconds, publish to odometry; odometry runs at 50 Hz, the ramp at 1 m/s²
SPEED = 0.3
TRIALS = 8


class CmdLatency(unittest.TestCase):
    def test_commands_applied_promptly(self):
        rospy.init_node("test_cmd_latency")
        odom = []
        rospy.Subscriber(
            "/odom", Odometry, lambda m: odom.append((m.header.stamp.to_sec(), m.twist.twist.linear.x)), queue_size=100
        )
        pub = rospy.Publisher("/cmd_vel", Twist, queue_size=1)
        rospy.wait_for_message("/odom", Odometry, timeout=30.0)
        rospy.sleep(1.0)
        late = []
        for trial in range(TRIALS):
            for speed in (SPEED, 0.0):
                cmd = Twist()
                cmd.linear.x = speed
                sent = rospy.get_time()
                before = len(odom)
                pub.publish(cmd)
                while rospy.get_time() - sent < 2 * MAX_LATENCY_S and not rospy.is_shutdown():
                    rospy.sleep(0.01)
                after = [o for o in odom[max(0, before - 5) :] if o[0] >= sent]
                self.assertTrue(after, "no odometry after the command")
                changed = [t for t, v in after if abs(v - after[0][1]) > 0.01]
                latency = changed[0] - sent if changed else float("inf")
                if latency > MAX_LATENCY_S:
                    late.append("trial %d, %.1f m/s: %.3f s" % (trial, speed, latency))
        self.assertEqual(late, [], "commands applied late (sim time): %s" % late)


if __name__ == "__main__":
    rostest.rosrun("swipebot_sim", "cmd_latency", CmdLatency)
