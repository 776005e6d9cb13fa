#!/usr/bin/env python3
"""rostest: push, stall on the current limit, report the object too heavy, back off, take the detour.

The test is the world: a kinematic diff-drive robot integrating /cmd_vel (tf map -> base_link, /odom), a
6 m x 3 m corridor whose box (object 7, movable, push cost 1 s) leaves only a narrow detour, and motor
currents that saturate when the robot presses on the box (which does not move: it is too heavy). When the
planner reports the box too heavy, the test does what the costmap does: the box becomes lethal; when it
withdraws the verdict (STATE_MOVABLE), the box is movable again.

Private parameter ~scenario: "detour" (the box leaves a detour above it: reported once, avoided, goal
reached), "wall_to_wall" (no detour: the verdict leaves no path, is withdrawn once and the box pushed
again, found too heavy again, and the goal aborts "no path" with the robot stopped), "goal_in_box", or
"unseen" (the detour's box with everything past its front face unknown, the goal in it: before pushing
the box the planner drives to the place beside its front face to look past it, push_peek, and from
there takes the way round, never pushing it), or "two_lanes" (an inner wall splits the corridor into two
lanes; the cheap box 7 fills the lower one wall to wall with a block right ahead of it, so no push of it
opens a way, and a dear box 8 fills the upper one, open ahead: the planner goes round box 7 through box 8,
push_outcome_other_route, and lines up behind box 8 first), or "doorway" (the box stands in front of the door
of a passage 0.8 m wide and 1.6 m long, in a room: pushed along the plan, through the passage, it opens a way only
once out of it, after 2.5 m; pushed onto its side, up or down in the room, after 0.75 m: push_outcome_soonest takes
that push, and the robot lines up beside the box), or "on_sight" (the unseen world, with push_peek off: the box is
pushed as planned, the goal unseen; once the robot pushes it, everything comes into view, and the push looked ahead
again, push_outcome_on_sight, finds the way above the box open: it is gone round before it stalls, never found too
heavy), or "look" (the wall_to_wall box, 1.5 m ahead of the robot, is only lethal cells in the costmap -- no object --
until the robot sees it from within LOOK_RANGE, facing it: the camera's view of a box the LIDAR alone had marked;
everything past its front face is unknown, the goal there. With no path, the look recovery drives the robot nearer
to look at it; classified, it is approached and pushed), or "look_goal" (look's box, wall to wall and hidden, the
goal in its middle, everything seen: a goal in an obstacle the LIDAR alone has marked, as a box beyond where the
camera classifies it; the look recovery drives the robot nearer to look at it; classified, it is approached to be
pushed off the goal), or "recheck" (the detour's box, a light one that slides
ahead of the robot, with a phantom -- lethal cells nothing stands in -- filling the detour above it and the corridor
on: no push of the box opens a way and there is no way round, so it is pushed as planned; once it has slid 0.1 m the
phantom is gone from the costmap, and the push looked at again, push_outcome_recheck, goes round the box long before
it slides into what stops it, 1 m on), or "tight" (the box stands in the mouth of a passage 0.6 m wide, a wall
block right ahead of it and 0.2 m of floor below it: pushed along the plan it meets the block at once, and a push down
opens the passage only with no room to spare -- 0.2 m, where the look-ahead's 0.25 m steps find no room and its 0.1 m
growth no way: the second look, push_outcome_tight_step, lines the robot up above the box), or "moved_then_held"
(the wall_to_wall box slides 0.3 m under the first push, then is held: found too heavy after it moved, the verdict is
in doubt, and once no path is left the goal starts over once), or "towards_wall" (the
tight passage and blocks with 0.35 m of floor below the box and the robot starting below its level: the plan crosses
the box up to the right, into the passage, and the one push that opens a way, 0.25 m down towards the wall, is onto
the face 107 degrees from that crossing -- looked at since push_outcome_other_faces_max_angle, 120 degrees; with
session 27's 96 it was not, and the box was pushed as planned, from its left, into the block ahead).
"""

import math
import threading
import unittest

import actionlib
import rospy
import rostest
import tf2_ros
from actionlib_msgs.msg import GoalStatus
from geometry_msgs.msg import Point32, TransformStamped, Twist
from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal
from nav_msgs.msg import OccupancyGrid, Odometry

from swipebot_msgs.msg import NavigationState, ObjectFeedback, SemanticObject, SemanticObjectArray, WheelCurrents

RES = 0.05
W, H = 120, 60  # 6 m x 3 m
BOXES = {
    "detour": (2.5, 0.2, 3.0, 1.9),
    "wall_to_wall": (2.5, 0.2, 3.0, 2.8),
    "moved_then_held": (2.5, 0.2, 3.0, 2.8),
    "goal_in_box": (2.5, 0.2, 3.0, 2.8),
    "unseen": (2.5, 0.2, 3.0, 1.9),
    "on_sight": (2.5, 0.2, 3.0, 1.9),
    "look": (2.5, 0.2, 3.0, 2.8),
    "look_goal": (2.5, 0.2, 3.0, 2.8),
    "two_lanes": (2.6, 0.2, 3.0, 1.4),
    "doorway": (2.5, 1.25, 3.0, 1.75),
    "recheck": (2.5, 0.2, 3.0, 1.9),
    "tight": (2.0, 0.4, 2.6, 1.2),
    "towards_wall": (2.0, 0.55, 2.6, 1.2),
}
# two_lanes: the inner wall and the block ahead of box 7 (x0, y0, x1, y1, lethal), and box 8 with its push cost (s).
# doorway: the walls of a passage 0.8 m wide from x 3.0 to 4.6, the box in front of its door.
WALLS = {
    "two_lanes": [(1.8, 1.4, 4.2, 1.6), (3.0, 0.2, 3.6, 0.7)],
    "doorway": [(3.0, 0.2, 4.6, 1.1), (3.0, 1.9, 4.6, 2.8)],
    "recheck": [(2.5, 1.9, 6.0, 2.8)],  # the phantom, until the box has slid PHANTOM_UNTIL
    # tight: the block right ahead of the box, the passage's upper wall (1.65: the passage 1.05-1.65), and a block
    # above the box leaving 0.65 m over it (a push up opens nothing; the robot stands there to push it down).
    "tight": [(2.6, 0.2, 3.2, 1.05), (2.6, 1.65, 3.2, 2.8), (2.0, 1.85, 2.6, 2.8)],
}
WALLS["towards_wall"] = WALLS["tight"]  # the same passage and blocks, the box higher above the wall
SLIDES = {"recheck": 1.0, "moved_then_held": 0.3}  # m the box slides ahead of the robot before it stops (x, along
# the corridor); moved_then_held: then held for good, as by something unseen beyond it
PHANTOM_UNTIL = 0.1  # m slid
SECOND_BOX = {"two_lanes": ((2.6, 1.6, 3.0, 2.8), 20.0)}
# s: box 7's push cost where it is not 1 s (tight: dear enough that the plan goes over it and crosses only its corner)
PUSH_COST = {"tight": 20.0, "towards_wall": 20.0}
STARTS = {"tight": (1.0, 1.5), "towards_wall": (1.0, 0.7)}  # the robot's start where it is not (1.0, 1.0)
# x (m) from which no sensor has looked: the costmap's unknown (-1)
UNSEEN_FROM = {"unseen": 3.0, "on_sight": 3.0, "look": 3.0}
BOX = BOXES["detour"]  # x0, y0, x1, y1 (m)
GOALS = {
    "goal_in_box": (2.9, 1.0),
    "look_goal": (2.75, 1.0),
    "two_lanes": (5.2, 1.0),
    "doorway": (5.4, 0.6),
    "recheck": (5.4, 1.0),  # where the box, pushed as far as it can go (to the end wall), would stand
}  # in the box's far half: lethal once the box is found too heavy
GOAL = (5.0, 1.0)
ROBOT_RADIUS = 0.25
LIMIT = 8.0
LOOK_RANGE = 1.2  # m from the box, facing it within LOOK_HALF_ANGLE (rad): "look" classifies it
LOOK_HALF_ANGLE = 0.5


def rect_distance(rect, x, y):
    dx = max(rect[0] - x, 0.0, x - rect[2])
    dy = max(rect[1] - y, 0.0, y - rect[3])
    return math.hypot(dx, dy)


def box_distance(x, y):
    return rect_distance(BOX, x, y)


def boxes_distance(scenario, x, y):
    """Distance to the nearest box (box 7, and in two_lanes box 8)."""
    second = SECOND_BOX.get(scenario)
    return min(box_distance(x, y), rect_distance(second[0], x, y) if second else math.inf)


def make_grid(box_lethal, unseen_from=None, scenario=None, walls=None):
    grid = OccupancyGrid()
    grid.header.frame_id = "map"
    grid.info.resolution = RES
    grid.info.width = W
    grid.info.height = H
    grid.info.origin.orientation.w = 1.0
    data = []
    for j in range(H):
        for i in range(W):
            x, y = (i + 0.5) * RES, (j + 0.5) * RES
            wall = min(y, 3.0 - y, x, 6.0 - x) - 0.2  # distance to the wall band
            for rect in WALLS.get(scenario, []) if walls is None else walls:
                wall = min(wall, rect_distance(rect, x, y) if rect_distance(rect, x, y) > 0.0 else -1.0)
            d = boxes_distance(scenario, x, y)
            obstacle = min(wall, d) if box_lethal else wall
            if unseen_from is not None and x > unseen_from and wall > 0.0:
                v = -1
            elif obstacle <= 0.0:
                v = 100
            elif obstacle < ROBOT_RADIUS:
                v = 99
            elif obstacle < ROBOT_RADIUS + 0.4:  # costmap_2d's exponential decay beyond the inscribed radius
                v = 1 + int(97 * (252 * math.exp(-8.0 * (obstacle - ROBOT_RADIUS)) - 1) / 251)
            elif d == 0.0:
                v = 10  # a movable object: its push cost, never lethal
            else:
                v = 0
            data.append(v)
    grid.data = data
    return grid


class TestPushSupervision(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        global BOX, GOAL
        rospy.init_node("test_push_supervision")
        cls.scenario = rospy.get_param("~scenario", "detour")
        BOX = BOXES[cls.scenario]
        GOAL = GOALS.get(cls.scenario, GOAL)
        cls.lock = threading.Lock()
        cls.x, cls.y = STARTS.get(cls.scenario, (1.0, 1.0))
        cls.yaw = 0.0
        cls.cmd = Twist()
        cls.feedback = []
        cls.modes = []
        cls.targets = []  # the objects approached or pushed (NavigationState.pushed_object_id), in order
        cls.heavy = False
        cls.max_y = 0.0
        cls.path = []  # the robot's positions, every 0.1 m
        cls.revealed = False  # on_sight: everything in view once the robot pushes
        cls.hidden = cls.scenario in ("look", "look_goal")  # the box not classified yet: lethal cells, no object
        cls.nearest = math.inf  # the robot's nearest approach to the box while it was hidden
        cls.slid = 0.0  # recheck: m the box has slid ahead of the robot
        cls.grid = cls.make_grid()
        cls.grid_pub = rospy.Publisher("/costmap/combined", OccupancyGrid, queue_size=1, latch=True)
        cls.objects_pub = rospy.Publisher("/costmap/objects", SemanticObjectArray, queue_size=1, latch=True)
        cls.odom_pub = rospy.Publisher("/odom", Odometry, queue_size=1)
        cls.currents_pub = rospy.Publisher("/wheel_currents", WheelCurrents, queue_size=1)
        cls.tf = tf2_ros.TransformBroadcaster()
        rospy.Subscriber("/cmd_vel", Twist, cls.on_cmd)
        rospy.Subscriber("/costmap/object_feedback", ObjectFeedback, cls.on_feedback)
        rospy.Subscriber("/planner/state", NavigationState, cls.on_state)
        cls.step_timer = rospy.Timer(rospy.Duration(0.02), cls.step)
        cls.map_timer = rospy.Timer(rospy.Duration(0.2), cls.publish_map)
        cls.client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        assert cls.client.wait_for_server(rospy.Duration(30.0)), "move_base action server did not come up"

    @staticmethod
    def box(object_id, rect, push_cost, state):
        box = SemanticObject()
        box.id = object_id
        box.class_id = 1
        box.class_name = "box"
        box.footprint.points = [
            Point32(x=rect[0], y=rect[1]),
            Point32(x=rect[2], y=rect[1]),
            Point32(x=rect[2], y=rect[3]),
            Point32(x=rect[0], y=rect[3]),
        ]
        box.centroid.x, box.centroid.y = (rect[0] + rect[2]) / 2, (rect[1] + rect[3]) / 2
        box.push_cost = push_cost
        box.state = state
        return box

    @classmethod
    def objects(cls):
        msg = SemanticObjectArray()
        msg.header.frame_id = "map"
        msg.header.stamp = rospy.Time.now()
        state = SemanticObject.STATE_TOO_HEAVY if cls.heavy else SemanticObject.STATE_MOVABLE
        msg.objects = [] if cls.hidden else [cls.box(7, BOX, PUSH_COST.get(cls.scenario, 1.0), state)]
        second = SECOND_BOX.get(cls.scenario)
        if second:
            msg.objects.append(cls.box(8, second[0], second[1], SemanticObject.STATE_MOVABLE))
        return msg

    @classmethod
    def publish_map(cls, _event):
        with cls.lock:
            cls.grid.header.stamp = rospy.Time.now()
            cls.grid_pub.publish(cls.grid)
            cls.objects_pub.publish(cls.objects())

    @classmethod
    def step(cls, _event):
        dt = 0.02
        with cls.lock:
            v, w = cls.cmd.linear.x, cls.cmd.angular.z
            nyaw = cls.yaw + w * dt
            nx = cls.x + v * dt * math.cos(nyaw)
            ny = cls.y + v * dt * math.sin(nyaw)
            # The box does not move (but in recheck, up to SLIDES): the robot stops where it would press further into
            # it, or slides along the (axis-aligned) face it would press into, as a real robot's rim slides off a
            # corner.
            pressing = cls.presses(nx, ny)
            if pressing and cls.slide(nx - cls.x, nyaw):
                pressing = False  # the box slid ahead of the robot (recheck)
            if not pressing:
                cls.x, cls.y = nx, ny
            elif not cls.presses(nx, cls.y) and abs(nx - cls.x) > 1e-4:
                cls.x = nx
            elif not cls.presses(cls.x, ny) and abs(ny - cls.y) > 1e-4:
                cls.y = ny
            cls.yaw = nyaw
            cls.max_y = max(cls.max_y, cls.y)
            if cls.hidden:
                cls.look_at_box()
            if not cls.path or math.hypot(cls.x - cls.path[-1][0], cls.y - cls.path[-1][1]) >= 0.1:
                cls.path.append((cls.x, cls.y))
            now = rospy.Time.now()
            t = TransformStamped()
            t.header.stamp = now
            t.header.frame_id = "map"
            t.child_frame_id = "base_link"
            t.transform.translation.x = cls.x
            t.transform.translation.y = cls.y
            t.transform.rotation.z = math.sin(cls.yaw / 2)
            t.transform.rotation.w = math.cos(cls.yaw / 2)
            cls.tf.sendTransform(t)
            odom = Odometry()
            odom.header.stamp = now
            odom.header.frame_id = "odom"
            odom.child_frame_id = "base_link"
            odom.pose.pose.orientation = t.transform.rotation
            odom.twist.twist.linear.x = v
            cls.odom_pub.publish(odom)
            currents = WheelCurrents()
            currents.header.stamp = now
            sliding = cls.slid > 0.0 and boxes_distance(cls.scenario, cls.x, cls.y) < ROBOT_RADIUS + 0.02
            currents.left = currents.right = LIMIT if pressing else 0.6 * LIMIT if sliding else 1.5
            currents.limit = LIMIT
            cls.currents_pub.publish(currents)

    @classmethod
    def make_grid(cls):
        slid = cls.slid >= PHANTOM_UNTIL
        return make_grid(cls.heavy or cls.hidden, cls.unseen_from(), cls.scenario, [] if slid else None)

    @classmethod
    def slide(cls, dx, yaw):
        """recheck: the robot pressing on the box's rear face along +x slides it ahead by dx, up to SLIDES m."""
        global BOX
        room = SLIDES.get(cls.scenario, 0.0) - cls.slid
        if room < dx or dx <= 0.0 or math.cos(yaw) < 0.7 or cls.x > BOX[0] or not BOX[1] <= cls.y <= BOX[3]:
            return False
        BOX = (BOX[0] + dx, BOX[1], BOX[2] + dx, BOX[3])
        cls.slid += dx
        cls.grid = cls.make_grid()
        return True

    @classmethod
    def unseen_from(cls):
        """x (m) from which the costmap is unknown in this scenario, None when it has seen everything."""
        return None if cls.revealed else UNSEEN_FROM.get(cls.scenario)

    @classmethod
    def look_at_box(cls):
        """look: the box is classified (an object, movable) once the robot is within LOOK_RANGE of it, facing it."""
        near = box_distance(cls.x, cls.y)
        cls.nearest = min(cls.nearest, near)
        nx, ny = min(max(cls.x, BOX[0]), BOX[2]), min(max(cls.y, BOX[1]), BOX[3])  # the box's nearest point
        bearing = math.atan2(ny - cls.y, nx - cls.x)
        if near <= LOOK_RANGE and abs(math.remainder(bearing - cls.yaw, 2.0 * math.pi)) <= LOOK_HALF_ANGLE:
            cls.hidden = False
            cls.grid = cls.make_grid()

    @classmethod
    def presses(cls, x, y):
        """Whether the robot's disc moved to (x, y) would press further into a box than it does now."""
        near = boxes_distance(cls.scenario, x, y)
        return near < ROBOT_RADIUS and near < boxes_distance(cls.scenario, cls.x, cls.y)

    @classmethod
    def on_cmd(cls, msg):
        with cls.lock:
            cls.cmd = msg

    @classmethod
    def on_feedback(cls, msg):
        with cls.lock:
            cls.feedback.append(msg)
            if msg.object_id == 7 and msg.state in (SemanticObject.STATE_TOO_HEAVY, SemanticObject.STATE_MOVABLE):
                cls.heavy = msg.state == SemanticObject.STATE_TOO_HEAVY  # the costmap's answer: lethal, or not
                cls.grid = cls.make_grid()

    @classmethod
    def on_state(cls, msg):
        with cls.lock:
            if not cls.modes or cls.modes[-1] != msg.mode_name:
                cls.modes.append(msg.mode_name)
                if cls.scenario == "on_sight" and msg.mode_name == "pushing" and not cls.revealed:
                    cls.revealed = True  # the goal comes into view
                    cls.grid = cls.make_grid()
            if msg.pushed_object_id >= 0 and (not cls.targets or cls.targets[-1] != msg.pushed_object_id):
                cls.targets.append(msg.pushed_object_id)

    def start_goal(self):
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        goal.target_pose.pose.position.x, goal.target_pose.pose.position.y = GOAL
        goal.target_pose.pose.orientation.w = 1.0
        self.client.send_goal(goal)

    def wait_until(self, predicate, seconds):
        """Polls predicate() (called under the lock) until it holds or seconds of ROS time have passed."""
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        while rospy.Time.now() < deadline:
            with self.lock:
                if predicate():
                    return
            rospy.sleep(0.05)

    def first_touch(self, seconds):
        """Sends the goal and cancels it once the robot first touches the box: where it did, and a description."""
        self.start_goal()
        deadline = rospy.Time.now() + rospy.Duration(seconds)
        touched = None
        while rospy.Time.now() < deadline and touched is None:
            with self.lock:
                if box_distance(self.x, self.y) < ROBOT_RADIUS + 0.05:
                    touched = (self.x, self.y)
                modes = list(self.modes)
            rospy.sleep(0.02)
        self.client.cancel_goal()
        self.assertIsNotNone(touched, "the box was not reached within %.0f s: modes %s" % (seconds, modes))
        return touched, "robot touched the box at (%.2f, %.2f), modes %s" % (touched + (modes,))

    def send_goal(self, timeout=90.0):
        self.start_goal()
        finished = self.client.wait_for_result(rospy.Duration(timeout))
        with self.lock:
            feedback, modes, max_y = list(self.feedback), list(self.modes), self.max_y
            where = "robot at (%.2f, %.2f, %.2f), modes %s, feedback %s" % (self.x, self.y, self.yaw, modes, feedback)
        self.assertTrue(finished, "goal did not finish: " + where)
        return feedback, modes, max_y

    def test_an_unseen_goal_is_looked_for_beside_the_box_before_it_is_pushed(self):
        if self.scenario != "unseen":
            self.skipTest("scenario " + self.scenario)
        feedback, modes, _ = self.send_goal()
        with self.lock:
            path = list(self.path)
        self.assertEqual(
            self.client.get_state(), GoalStatus.SUCCEEDED, "%s / modes %s" % (self.client.get_goal_status_text(), modes)
        )
        # The place to look from: level with the front face (x 3.0), the rim push_peek_clearance (0.15 m) above the
        # box's side (y 1.9). The straight way round the box runs along the detour's middle, below it.
        look_from = (BOX[2], BOX[3] + ROBOT_RADIUS + 0.15)
        nearest = min(math.hypot(x - look_from[0], y - look_from[1]) for x, y in path)
        where = "modes %s, robot at %s" % (modes, " ".join("(%.2f, %.2f)" % p for p in path))
        self.assertLess(nearest, 0.2, "never at (%.2f, %.2f) to look past the box: %s" % (look_from + (where,)))
        self.assertEqual(feedback, [], "the box was pushed: " + where)
        self.assertNotIn("pushing", modes)

    def test_a_box_no_push_of_which_opens_a_way_is_gone_round_through_the_next(self):
        if self.scenario != "two_lanes":
            self.skipTest("scenario " + self.scenario)
        self.start_goal()
        self.wait_until(lambda: self.targets, 30.0)
        self.client.cancel_goal()
        with self.lock:
            targets, modes = list(self.targets), list(self.modes)
            where = "robot at (%.2f, %.2f), modes %s, objects %s" % (self.x, self.y, modes, targets)
        self.assertTrue(targets, "no object approached within 30 s: " + where)
        self.assertEqual(targets[0], 8, "box 7 (no push of it opens a way) approached before box 8: " + where)

    def test_the_push_that_opens_a_way_soonest_is_taken(self):
        if self.scenario != "doorway":
            self.skipTest("scenario " + self.scenario)
        touched, where = self.first_touch(40.0)
        self.assertTrue(touched[1] < BOX[1] or touched[1] > BOX[3], "pushed through the passage: " + where)

    def test_a_push_that_opens_a_way_with_no_room_to_spare_is_taken(self):
        if self.scenario != "tight":
            self.skipTest("scenario " + self.scenario)
        touched, where = self.first_touch(40.0)
        # Without push_outcome_tight_step no push opens a way and the box is pushed as planned, from its left, into the
        # block ahead of it.
        self.assertGreater(touched[1], BOX[3], "not lined up above the box to push it down: " + where)

    def test_a_push_onto_a_face_far_back_from_the_plan_is_looked_at(self):
        if self.scenario != "towards_wall":
            self.skipTest("scenario " + self.scenario)
        touched, where = self.first_touch(40.0)
        # With the faces looked at only within 96 degrees of the plan's crossing no push opens a way and the box is
        # pushed as planned, from its left, into the block ahead of it.
        self.assertGreater(touched[1], BOX[3], "not lined up above the box to push it down: " + where)

    def test_heavy_box_is_reported_and_avoided(self):
        if self.scenario != "detour":
            self.skipTest("scenario " + self.scenario)
        feedback, modes, max_y = self.send_goal()
        self.assertEqual(
            self.client.get_state(), GoalStatus.SUCCEEDED, "%s / modes %s" % (self.client.get_goal_status_text(), modes)
        )
        self.assertEqual(len(feedback), 1, feedback)
        self.assertEqual(feedback[0].object_id, 7)
        self.assertEqual(feedback[0].state, SemanticObject.STATE_TOO_HEAVY)
        self.assertIn("current", feedback[0].reason)
        deadline = rospy.Time.now() + rospy.Duration(5.0)  # the state may arrive just after the result
        while "succeeded" not in modes and rospy.Time.now() < deadline:
            rospy.sleep(0.05)
            with self.lock:
                modes = list(self.modes)
        for expected in ("pushing", "backing_off", "replanning", "succeeded"):
            self.assertIn(expected, modes)
        self.assertLess(modes.index("pushing"), modes.index("backing_off"))
        self.assertGreater(max_y, BOX[3] + ROBOT_RADIUS - 0.05, "the robot never took the detour above the box")
        with self.lock:
            self.assertLess(math.hypot(self.x - GOAL[0], self.y - GOAL[1]), 0.25)

    def test_a_push_decided_blind_is_looked_at_again_once_the_goal_is_in_view(self):
        if self.scenario != "on_sight":
            self.skipTest("scenario " + self.scenario)
        feedback, modes, max_y = self.send_goal()
        self.assertEqual(
            self.client.get_state(), GoalStatus.SUCCEEDED, "%s / modes %s" % (self.client.get_goal_status_text(), modes)
        )
        self.assertIn("pushing", modes, "the box was never pushed (decided blind): the test world did not reveal")
        # Without push_outcome_on_sight the box is pushed on until it stalls, reported too heavy, and then gone round.
        self.assertEqual(feedback, [], "the push decided blind went on until the box stalled: modes %s" % modes)
        self.assertGreater(max_y, BOX[3] + ROBOT_RADIUS - 0.05, "the robot never took the way above the box")

    def test_a_push_released_as_planned_is_looked_at_again_as_the_object_goes(self):
        if self.scenario != "recheck":
            self.skipTest("scenario " + self.scenario)
        feedback, modes, max_y = self.send_goal()
        with self.lock:
            slid = self.slid
        where = "modes %s, the box slid %.2f m, feedback %s" % (modes, slid, feedback)
        self.assertEqual(
            self.client.get_state(), GoalStatus.SUCCEEDED, self.client.get_goal_status_text() + ": " + where
        )
        self.assertGreaterEqual(slid, PHANTOM_UNTIL, "the box was never pushed (as planned): " + where)
        # Without push_outcome_recheck the box is pushed on as planned until it stops, 1 m on, and stalls there.
        self.assertLess(slid, 0.6, "the push released as planned went on as if nothing had changed: " + where)
        self.assertGreater(max_y, BOX[3] + ROBOT_RADIUS - 0.05, "the robot never took the way above the box")

    def test_an_obstacle_that_closes_the_way_is_driven_to_and_looked_at(self):
        if self.scenario not in ("look", "look_goal"):
            self.skipTest("scenario " + self.scenario)
        self.start_goal()
        self.wait_until(lambda: 7 in self.targets, 60.0)
        self.client.cancel_goal()
        with self.lock:
            pose = "robot at (%.2f, %.2f, %.2f)" % (self.x, self.y, self.yaw)
            where = "%s, nearest %.2f m to the box while hidden, modes %s, status '%s'" % (
                pose,
                self.nearest,
                self.modes,
                self.client.get_goal_status_text(),
            )
            hidden, targets = self.hidden, list(self.targets)
        # Without the look recovery the robot turns in place where it starts, 1.5 m off, and the goal aborts "no path"
        # (look_goal: "goal in an obstacle", within failure_patience of the goal, the robot never moved).
        self.assertFalse(hidden, "never near enough, facing it, to classify the box: " + where)
        self.assertIn(7, targets, "the box, classified, was not approached to be pushed: " + where)

    def test_a_verdict_that_blocks_the_goal_is_withdrawn_once(self):
        # wall_to_wall: no way round the box. goal_in_box: the same box with the goal in its far half, lethal once
        # it is found too heavy ("goal in an obstacle", random:10 of session 10's batch: a trolley pressed against
        # the wall beside the goal).
        if self.scenario not in ("wall_to_wall", "goal_in_box"):
            self.skipTest("scenario " + self.scenario)
        failure = "no path" if self.scenario == "wall_to_wall" else "goal in an obstacle"
        feedback, modes, _ = self.send_goal()
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED, modes)
        self.assertIn(failure, self.client.get_goal_status_text())
        states = [(f.object_id, f.state) for f in feedback]
        heavy, movable = SemanticObject.STATE_TOO_HEAVY, SemanticObject.STATE_MOVABLE
        # Exactly these: a box that stalled the drive without moving is not in doubt, the goal never starts over.
        self.assertEqual(states, [(7, heavy), (7, movable), (7, heavy)], feedback)
        self.assertIn(failure + " with it lethal", feedback[1].reason)
        if self.scenario == "wall_to_wall":
            self.assertEqual(modes.count("pushing"), 2, "pushed once, then once more after the withdrawal: %s" % modes)
        else:  # the goal in the box: the pushes after the withdrawal come at it from other faces, jams first
            self.assertGreaterEqual(modes.count("pushing"), 2, "not pushed again after the withdrawal: %s" % modes)
        rospy.sleep(0.5)
        with self.lock:
            self.assertEqual((self.cmd.linear.x, self.cmd.angular.z), (0.0, 0.0), "the robot is not stopped")

    def test_a_verdict_in_doubt_starts_the_goal_over_once(self):
        # moved_then_held: the wall_to_wall box slides 0.3 m under the first push, then something unseen holds it.
        # Found too heavy after it moved, its verdict is in doubt: once the retry is spent and no path is left, the
        # goal starts over (STATE_MOVABLE, "starting over") and the box is pushed again. Held still, it never moves
        # again, so its next verdicts stand and the goal aborts "no path" with the robot stopped -- one start over of
        # the two allowed.
        if self.scenario != "moved_then_held":
            self.skipTest("scenario " + self.scenario)
        feedback, modes, _ = self.send_goal(timeout=200.0)
        where = "modes %s, feedback %s" % (modes, [(f.object_id, f.state, f.reason) for f in feedback])
        self.assertEqual(self.client.get_state(), GoalStatus.ABORTED, where)
        self.assertIn("no path", self.client.get_goal_status_text())
        with self.lock:
            slid = self.slid
        self.assertGreaterEqual(slid, 0.29, "the box did not slide first: " + where)
        movable, heavy = SemanticObject.STATE_MOVABLE, SemanticObject.STATE_TOO_HEAVY
        restarts = [i for i, f in enumerate(feedback) if f.state == movable and "starting over" in f.reason]
        self.assertEqual(len(restarts), 1, "not started over exactly once: " + where)
        before = [(f.object_id, f.state) for f in feedback[: restarts[0]]]
        after = [(f.object_id, f.state) for f in feedback[restarts[0] + 1 :]]
        self.assertIn((7, heavy), before, where)
        self.assertIn((7, heavy), after, "not pushed and found too heavy again after the start over: " + where)
        self.assertEqual(after[-1], (7, heavy), where)
        rospy.sleep(0.5)
        with self.lock:
            self.assertEqual((self.cmd.linear.x, self.cmd.angular.z), (0.0, 0.0), "the robot is not stopped")


if __name__ == "__main__":
    rostest.rosrun("swipebot_planner", "test_push_supervision", TestPushSupervision)
