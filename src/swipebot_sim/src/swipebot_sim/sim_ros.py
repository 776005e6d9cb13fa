"""ROS ring of sim_node: owns a World, publishes every sensor topic on sim time, serves reset /
load_scenario, paces the physics at ~real_time_factor. Topic table: docs/architecture.md."""

from __future__ import annotations

import math
import queue
import threading
import time

import rospy
import tf2_ros
from geometry_msgs.msg import Twist
from nav_msgs.msg import Odometry
from rosgraph_msgs.msg import Clock
from sensor_msgs.msg import CameraInfo, Image, JointState, LaserScan
from std_srvs.srv import Trigger, TriggerResponse

from swipebot_msgs.msg import ContactEvent, SemanticObjectArray, WheelCurrents
from swipebot_msgs.srv import LoadScenario, LoadScenarioResponse

from . import render
from . import ros_conversions as conv
from .config import NodeParams, node_params_from_dict
from .render_worker import CameraWorker
from .robot import URDF_PATH
from .scenario import ScenarioError, load_scenario
from .world import World

OPTICAL_FRAME = "camera_color_optical_frame"


class SimNode:
    def __init__(self, params: NodeParams):
        self.params = params
        scenario = load_scenario(params.scenario)  # ScenarioError: nothing starts
        self.world = World(scenario, params.world, seed=params.seed)
        self.camera = CameraWorker(self.world, params.seed, params.camera_workers) if params.camera_workers else None
        # Callbacks hand their work to the physics loop, which runs it between two steps. (A lock
        # shared with the loop starves them: the loop takes it again right after each step, and at
        # real_time_factor 0 a /cmd_vel waited for seconds while the robot drove on.)
        self.calls: queue.SimpleQueue = queue.SimpleQueue()
        self.max_push_force = 2 * params.world.robot.wheel_torque_limit / params.world.robot.wheel_radius
        self._masses()
        pub = rospy.Publisher
        self.clock_pub = pub("/clock", Clock, queue_size=10)
        self.color_pub = pub("/camera/color/image_raw", Image, queue_size=2)
        self.color_info_pub = pub("/camera/color/camera_info", CameraInfo, queue_size=2)
        self.depth_pub = pub("/camera/aligned_depth_to_color/image_raw", Image, queue_size=2)
        self.depth_info_pub = pub("/camera/aligned_depth_to_color/camera_info", CameraInfo, queue_size=2)
        self.labels_pub = pub("/camera/ground_truth/labels", Image, queue_size=2) if params.publish_labels else None
        self.scan_pub = pub("/scan", LaserScan, queue_size=5)
        self.odom_pub = pub("/odom", Odometry, queue_size=10)
        self.joint_pub = pub("/joint_states", JointState, queue_size=10)
        self.currents_pub = pub("/wheel_currents", WheelCurrents, queue_size=10)
        self.objects_pub = pub("/sim/ground_truth/objects", SemanticObjectArray, queue_size=2)
        self.contacts_pub = pub("/sim/contacts", ContactEvent, queue_size=50)
        self.tf = tf2_ros.TransformBroadcaster()
        self.static_tf = tf2_ros.StaticTransformBroadcaster()
        self.static_tf.sendTransform(conv.urdf_fixed_transforms(URDF_PATH, rospy.Time(0)))
        rospy.Subscriber("/cmd_vel", Twist, self.on_cmd_vel, queue_size=1)
        rospy.Service("/sim/reset", Trigger, self.on_reset)
        rospy.Service("/sim/load_scenario", LoadScenario, self.on_load)
        rospy.loginfo(
            "sim_node: scenario %s, %dx%d camera, real_time_factor %g",
            scenario.name,
            params.world.camera.width,
            params.world.camera.height,
            params.real_time_factor,
        )

    def _masses(self):
        self.masses = {i + 1: (o.mass, o.friction) for i, o in enumerate(self.world.scenario.objects)}

    # -- callbacks (rospy threads) --------------------------------------------------------------
    def on_cmd_vel(self, msg: Twist) -> None:
        if not (math.isfinite(msg.linear.x) and math.isfinite(msg.angular.z)):
            rospy.logwarn_throttle(5.0, "sim_node: ignoring non-finite /cmd_vel (%r, %r)", msg.linear.x, msg.angular.z)
            return
        self.calls.put(lambda: self.world.set_cmd_vel(msg.linear.x, msg.angular.z))

    def in_loop(self, work) -> bool:
        """Run work() on the physics loop between two steps and wait for it (service threads); False
        when the node shut down first. An exception of work() is raised here, not in the loop."""
        done = threading.Event()
        failure = []

        def call():
            try:
                work()
            except Exception as exc:  # handed to the caller's thread
                failure.append(exc)
            finally:
                done.set()

        self.calls.put(call)
        while not done.wait(0.1):
            if rospy.is_shutdown():
                return False
        if failure:
            raise failure[0]
        return True

    def _reset(self) -> None:
        self.world.reset()
        if self.camera is not None:
            self.camera.load(self.world.scenario, self.world.seed)

    def on_reset(self, _req) -> TriggerResponse:
        if not self.in_loop(self._reset):
            return TriggerResponse(False, "sim_node is shutting down")
        return TriggerResponse(True, "reloaded scenario %s" % self.world.scenario.name)

    def on_load(self, req) -> LoadScenarioResponse:
        try:
            scenario = load_scenario(req.scenario)
        except ScenarioError as exc:
            rospy.logerr("sim_node: %s", exc)
            return LoadScenarioResponse(False, str(exc))

        def load():
            self.world.load(scenario, self.params.seed)
            if self.camera is not None:
                self.camera.load(scenario, self.params.seed)
            self._masses()

        if not self.in_loop(load):
            return LoadScenarioResponse(False, "sim_node is shutting down")
        return LoadScenarioResponse(True, "loaded scenario %s" % scenario.name)

    # -- main loop ------------------------------------------------------------------------------
    def publish_due(self) -> None:
        w = self.world
        stamp = rospy.Time.from_sec(w.time)
        self.clock_pub.publish(Clock(stamp))
        p = w.params
        if w.due(p.odom_rate_hz):
            pose, twist = w.odometry()
            self.odom_pub.publish(conv.odom_msg(pose, twist, stamp))
            self.tf.sendTransform(
                [
                    conv.pose2d_transform("map", "odom", w.map_to_odom(), stamp),
                    # Wheel odometry's x, y, yaw with the body's height, roll and pitch (an IMU's part of the
                    # estimate): a body tipped onto an object tips its laser, whose rays then meet the floor.
                    conv.pose3d_transform("odom", "base_link", pose, w.attitude(), stamp),
                ]
            )
            self.joint_pub.publish(conv.joint_state_msg(*w.joint_states(), stamp))
            self.currents_pub.publish(conv.wheel_currents_msg(*w.wheel_currents(), stamp))
            for contact in w.pop_contacts():
                self.contacts_pub.publish(conv.contact_msg(contact, stamp))
        if w.due(p.lidar.rate_hz):
            self.scan_pub.publish(conv.scan_msg(w.scan(), p.lidar, stamp))
        if w.due(p.objects_rate_hz):
            self.objects_pub.publish(
                conv.objects_msg(w.objects_ground_truth(), w.classes, self.max_push_force, self.masses, stamp)
            )
        frame = self.camera.poll() if self.camera is not None else None
        if frame is not None:
            self.publish_camera(*frame)
        if w.due(p.camera.rate_hz):
            if self.camera is None:
                self.publish_camera(w.time, *w.render_robot_camera())
            else:
                if self.camera.full:  # keep the rate: wait for the oldest frame in flight
                    self.publish_camera(*self.camera.poll(block=True))
                self.camera.request()

    def publish_camera(self, sim_time, rgb, depth, labels) -> None:
        """One camera frame rendered from the world at sim_time (its stamp)."""
        stamp = rospy.Time.from_sec(sim_time)
        c = self.world.params.camera
        info = conv.camera_info_msg(
            c.width, c.height, self.world.camera_intrinsics(c.width, c.height), stamp, OPTICAL_FRAME
        )
        self.color_pub.publish(conv.image_msg(rgb, "rgb8", stamp, OPTICAL_FRAME))
        self.color_info_pub.publish(info)
        self.depth_pub.publish(conv.image_msg(render.depth_mm(depth), "16UC1", stamp, OPTICAL_FRAME))
        self.depth_info_pub.publish(info)
        if self.labels_pub is not None:
            self.labels_pub.publish(conv.image_msg(labels, "mono8", stamp, OPTICAL_FRAME))

    def spin(self) -> None:
        rtf = self.params.real_time_factor
        wall0, sim0 = time.monotonic(), self.world.time
        while not rospy.is_shutdown():
            while not self.calls.empty():
                self.calls.get_nowait()()
            self.world.step(1)
            try:
                self.publish_due()
            except (EOFError, OSError) as exc:  # a camera worker process is gone
                if rospy.is_shutdown():
                    break
                rospy.logfatal("sim_node: camera worker failed: %r", exc)
                raise
            sim = self.world.time
            if rtf > 0:
                ahead = (sim - sim0) / rtf - (time.monotonic() - wall0)
                if ahead > 0:
                    time.sleep(ahead)
                elif ahead < -0.25:  # behind (slow renders): do not burst to catch up
                    wall0, sim0 = time.monotonic(), sim
        if self.camera is not None:
            self.camera.close()
        self.world.close()


def main(argv) -> int:
    gui = "--gui" in argv
    rospy.init_node("sim_node")
    try:
        raw = dict(rospy.get_param("~", {}))  # the keys of config/sim_node.yaml
        if gui:
            raw["gui"] = True
        params = node_params_from_dict(raw)
        node = SimNode(params)
    except (ValueError, ScenarioError) as exc:
        rospy.logfatal("sim_node: %s", exc)
        return 2
    node.spin()
    return 0
