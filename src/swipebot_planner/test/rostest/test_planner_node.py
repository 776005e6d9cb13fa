#!/usr/bin/env python3
"""rostest: planner_node serves move_base on a static grid, plans, drives, and aborts with a reason."""

import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Point32, PoseStamped, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry, Path

from swipebot_msgs.msg import NavigationState, SemanticObject, SemanticObjectArray, WheelCurrents

RESOLUTION = 0.05
SIZE = 100  # cells: 5 m x 5 m, origin (0, 0)
ENCLOSED = (1.0, 4.0)  # a free spot walled in all round


def make_grid():
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.resolution = RESOLUTION
    grid.info.width = SIZE
    grid.info.height = SIZE
    grid.info.origin.orientation.w = 1.0
    data = [0] * (SIZE * SIZE)
    for y in range(SIZE):
        for x in range(SIZE):
            wx, wy = (x + 0.5) * RESOLUTION, (y + 0.5) * RESOLUTION
            ring = max(abs(wx - ENCLOSED[0]), abs(wy - ENCLOSED[1]))  # Chebyshev distance from the enclosure's centre
            if 3.5 <= wx <= 4.0 and 3.5 <= wy <= 4.0:
                data[y * SIZE + x] = 100  # lethal block
            elif 0.4 <= ring <= 0.5:
                data[y * SIZE + x] = 100  # a closed wall round ENCLOSED: no path in
            elif 0.15 <= ring <= 0.75:
                data[y * SIZE + x] = 99  # its inscribed band
            elif 3.25 <= wx <= 4.25 and 3.25 <= wy <= 4.25:
                data[y * SIZE + x] = 99  # inscribed ring
    grid.data = data
    return grid


class TestPlannerNode(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        rospy.init_node("test_planner_node")
        cls.lock = threading.Lock()
        cls.plans = []
        cls.cmds = []
        cls.states = []
        cls.grid = make_grid()
        cls.publish_odom = True
        cls.grid_pub = rospy.Publisher("/costmap/combined", OccupancyGrid, queue_size=1, latch=True)
        cls.objects_pub = rospy.Publisher("/costmap/objects", SemanticObjectArray, queue_size=1, latch=True)
        cls.odom_pub = rospy.Publisher("/odom", Odometry, queue_size=1)
        cls.currents_pub = rospy.Publisher("/wheel_currents", WheelCurrents, queue_size=1)
        cls.simple_goal_pub = rospy.Publisher("/move_base_simple/goal", PoseStamped, queue_size=1, latch=True)
        rospy.Subscriber("/plan", Path, cls.on_plan)
        rospy.Subscriber("/cmd_vel", Twist, cls.on_cmd)
        rospy.Subscriber("/planner/state", NavigationState, cls.on_state)
        cls.tf = tf2_ros.StaticTransformBroadcaster()
        t = TransformStamped()
        t.header.stamp = rospy.Time.now()
        t.header.frame_id = "map"
        t.child_frame_id = "base_link"
        t.transform.translation.x = 1.0
        t.transform.translation.y = 1.0
        t.transform.rotation.w = 1.0
        cls.tf.sendTransform(t)
        cls.objects_pub.publish(SemanticObjectArray())
        cls.timer = rospy.Timer(rospy.Duration(0.05), cls.publish_inputs)
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "move_base action server did not come up"

    @classmethod
    def publish_inputs(cls, _event):
        now = rospy.Time.now()
        cls.grid.header.stamp = now
        cls.grid_pub.publish(cls.grid)
        odom = Odometry()
        odom.header.stamp = now
        odom.header.frame_id = "odom"
        odom.child_frame_id = "base_link"
        odom.pose.pose.orientation.w = 1.0
        if cls.publish_odom:
            cls.odom_pub.publish(odom)
        currents = WheelCurrents()
        currents.header.stamp = now
        currents.left = currents.right = 1.0
        currents.limit = 8.0
        cls.currents_pub.publish(currents)

    @classmethod
    def on_plan(cls, msg):
        with cls.lock:
            cls.plans.append(msg)

    @classmethod
    def on_cmd(cls, msg):
        with cls.lock:
            cls.cmds.append(msg)

    @classmethod
    def on_state(cls, msg):
        with cls.lock:
            cls.states.append(msg)

    def goal(self, x, y):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x = x
        goal.target_pose.pose.position.y = y
        goal.target_pose.pose.orientation.w = 1.0
        return goal

    def wait_for(self, predicate, timeout=15.0):
        deadline = rospy.Time.now() + rospy.Duration(timeout)
        while not rospy.is_shutdown() and rospy.Time.now() < deadline:
            with self.lock:
                if predicate():
                    return True
            rospy.sleep(0.05)
        return False

    def test_accepts_goal_publishes_plan_and_cmd_vel(self):
        with self.lock:
            del self.plans[:]
            del self.cmds[:]
        self.client.send_goal(self.goal(3.0, 1.5))
        self.assertTrue(self.wait_for(lambda: any(len(p.poses) >= 2 for p in self.plans)), "no /plan")
        with self.lock:
            plan = [p for p in self.plans if len(p.poses) >= 2][-1]
        self.assertEqual(plan.header.frame_id, "map")
        self.assertAlmostEqual(plan.poses[0].pose.position.x, 1.0, delta=0.1)
        self.assertAlmostEqual(plan.poses[-1].pose.position.x, 3.0, delta=0.1)
        self.assertAlmostEqual(plan.poses[-1].pose.position.y, 1.5, delta=0.1)
        self.assertTrue(
            self.wait_for(lambda: any(abs(c.linear.x) > 1e-3 or abs(c.angular.z) > 1e-3 for c in self.cmds)),
            "no non-zero /cmd_vel",
        )
        self.assertTrue(
            self.wait_for(lambda: self.states and self.states[-1].has_goal and self.states[-1].mode_name == "following")
        )
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)
        self.client.cancel_goal()
        self.assertTrue(self.client.wait_for_result(rospy.Duration(10.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.PREEMPTED)
        # After the preempt the robot is stopped.
        self.assertTrue(
            self.wait_for(lambda: self.cmds and self.cmds[-1].linear.x == 0.0 and self.cmds[-1].angular.z == 0.0)
        )

    def test_a_fragile_object_is_kept_its_keep_out_away(self):
        # A glass vase (class 4, keep_out_m 0.3 in semantic_classes.yaml) right on the straight line to the goal, on
        # a grid with no lethal cell of it: the planner blocks its footprint with the keep-out on top of the robot's
        # radius, so no plan pose comes nearer than 0.55 m (the robot's radius alone would allow 0.25 m).
        lo, hi = (1.95, 1.2), (2.05, 1.3)
        vase = SemanticObject(id=40, class_id=4, class_name="glass_vase", state=SemanticObject.STATE_FRAGILE)
        vase.footprint.points = [Point32(x=x, y=y) for x, y in ((lo[0], lo[1]), (hi[0], lo[1]), hi, (lo[0], hi[1]))]
        vase.centroid.x, vase.centroid.y = 2.0, 1.25
        objects = SemanticObjectArray(objects=[vase])
        objects.header.frame_id = "map"
        self.objects_pub.publish(objects)
        try:
            rospy.sleep(0.5)
            with self.lock:
                del self.plans[:]
            self.client.send_goal(self.goal(3.0, 1.5))
            self.assertTrue(self.wait_for(lambda: any(len(p.poses) >= 2 for p in self.plans)), "no /plan")
            with self.lock:
                plan = [p for p in self.plans if len(p.poses) >= 2][-1]

            def gap(pose):
                dx = max(lo[0] - pose.pose.position.x, 0.0, pose.pose.position.x - hi[0])
                dy = max(lo[1] - pose.pose.position.y, 0.0, pose.pose.position.y - hi[1])
                return (dx * dx + dy * dy) ** 0.5

            self.assertAlmostEqual(plan.poses[-1].pose.position.x, 3.0, delta=0.1)
            self.assertGreater(min(gap(p) for p in plan.poses), 0.5)
        finally:
            self.client.cancel_goal()
            self.client.wait_for_result(rospy.Duration(10.0))
            self.objects_pub.publish(SemanticObjectArray())
            rospy.sleep(0.5)

    def test_goal_in_obstacle_aborts_with_reason(self):
        self.client.send_goal(self.goal(3.75, 3.75))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(15.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("goal in an obstacle", self.client.get_goal_status_text())
        self.assertTrue(self.wait_for(lambda: self.states and self.states[-1].mode_name == "failed"))

    def test_no_path_turns_in_place_once_then_aborts_with_the_robot_stopped(self):
        # The rotate recovery: before "no path" aborts, the robot turns in place (angular only) to look round. The
        # test's robot never turns (its tf is static), so the recovery ends on its timeout, twice the time of a turn
        # at rotate_recovery_speed (3 rad/s in the launch file: about 4 s), and the goal aborts.
        with self.lock:
            del self.cmds[:]
            del self.states[:]
        self.client.send_goal(self.goal(*ENCLOSED))
        self.assertTrue(
            self.wait_for(lambda: any(c.angular.z > 1.0 and c.linear.x == 0.0 for c in self.cmds)),
            "no turn in place",
        )
        self.assertTrue(self.wait_for(lambda: any("turning in place" in s.last_failure for s in self.states)))
        self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE, "aborted while looking round")
        self.assertTrue(self.client.wait_for_result(rospy.Duration(20.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("no path", self.client.get_goal_status_text())
        with self.lock:
            turns = [c for c in self.cmds if c.angular.z > 1.0]
            self.assertTrue(all(c.linear.x == 0.0 for c in turns), "moved while turning")
        self.assertTrue(
            self.wait_for(lambda: self.cmds and self.cmds[-1].linear.x == 0.0 and self.cmds[-1].angular.z == 0.0)
        )

    def test_goal_off_the_map_aborts_with_reason(self):
        self.client.send_goal(self.goal(12.0, 1.0))
        self.assertTrue(self.client.wait_for_result(rospy.Duration(15.0)))
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED)
        self.assertIn("goal off the map", self.client.get_goal_status_text())

    def test_stale_odometry_stops_the_robot(self):
        self.client.send_goal(self.goal(3.0, 2.0))
        self.assertTrue(
            self.wait_for(lambda: self.cmds and abs(self.cmds[-1].linear.x) + abs(self.cmds[-1].angular.z) > 0)
        )
        type(self).publish_odom = False
        try:
            # odom_timeout is 1 s: within a few seconds the commands are zero while the goal stays active.
            self.assertTrue(
                self.wait_for(lambda: self.cmds and self.cmds[-1].linear.x == 0.0 and self.cmds[-1].angular.z == 0.0)
            )
            self.assertEqual(self.client.get_state(), GoalStatus.ACTIVE)
        finally:
            type(self).publish_odom = True
        self.assertTrue(
            self.wait_for(lambda: self.cmds and abs(self.cmds[-1].linear.x) + abs(self.cmds[-1].angular.z) > 0)
        )
        self.client.cancel_goal()
        self.client.wait_for_result(rospy.Duration(10.0))

    def test_simple_goal_becomes_an_action_goal(self):
        with self.lock:
            del self.states[:]
        goal = PoseStamped()
        goal.header.frame_id = "map"
        goal.header.stamp = rospy.Time.now()
        goal.pose.position.x = 2.0
        goal.pose.position.y = 2.5
        goal.pose.orientation.w = 1.0
        self.simple_goal_pub.publish(goal)
        self.assertTrue(
            self.wait_for(lambda: any(s.has_goal and abs(s.goal.pose.position.y - 2.5) < 1e-6 for s in self.states)),
            "the simple goal was not taken",
        )
        self.client.send_goal(self.goal(12.0, 1.0))  # preempts it and ends in an abort
        self.client.wait_for_result(rospy.Duration(15.0))


if __name__ == "__main__":
    rostest.rosrun("swipebot_planner", "test_planner_node", TestPlannerNode)
