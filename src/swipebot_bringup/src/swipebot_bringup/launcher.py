"""The ROS ring of ``bringup``: master, parameters, nodes, the goal, the verdict.

roslaunch-free on purpose: one Python process starts a loopback master when none
runs, uploads each node's parameter file (``<package>/config/<node>.yaml``) plus
this run's overrides, starts the nodes with ``rosrun`` under a Supervisor,
sends the scenario's goal through the move_base action, records the run
(ground-truth trajectory, objects, contacts, final costmap) and stops
everything on exit, Ctrl-C included.
"""

from __future__ import annotations

import json
import math
import os
import signal
import socket
import sys
import threading
import time

import rospkg

from swipebot_bringup import evaluation as ev
from swipebot_bringup.options import BringupOptions, parse_param
from swipebot_bringup.supervisor import ChildDied, Supervisor

EXIT_SUCCESS, EXIT_GOAL_FAILED, EXIT_BAD_INPUT, EXIT_CHILD_DIED, EXIT_INTERRUPTED = 0, 1, 2, 3, 130

# (process name, package, executable, restart-safe): the stack, in start order.
NODES = [
    ("sim_node", "swipebot_sim", "sim_node", False),
    ("segmentation_node", "swipebot_segmentation", "segmentation_node", True),
    ("costmap_node", "swipebot_costmap_layers", "costmap_node", False),
    ("planner_node", "swipebot_planner", "planner_node", False),
]
MAX_RESTARTS = 2
ROBOT_MASS_KG = 20.0
ROBOT_PUSH_FORCE_N = ev.ROBOT_PUSH_FORCE_N
SETTLE_TIME_S = 2.0  # sim seconds between the first labelled cloud and the goal
STOP_SETTLE_S = 1.0  # sim seconds after the verdict by which the robot must be at rest
STOP_CHECK_S = 1.0  # sim seconds it is then watched (it must not move)


class RunFailed(RuntimeError):
    def __init__(self, code: int, reason: str):
        super().__init__(reason)
        self.code = code
        self.reason = reason


MASTER_ATTEMPTS = 3
"""Masters started on a port picked free (--port 0) before bringup gives up."""


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def resolve_scenario(spec: str):
    """The Scenario for a shipped name, a YAML path or random:<seed> (ScenarioError if malformed)."""
    from swipebot_sim.scenario import load_scenario, random_scenario

    if spec.startswith("random:"):
        return random_scenario(int(spec.split(":", 1)[1]))
    return load_scenario(spec)


def costmap_geometry(scenario, resolution: float = 0.05, margin: float = 1.0) -> dict[str, float]:
    x0, x1, y0, y1 = scenario.extent(margin=margin)
    return {
        "origin_x": round(x0, 3),
        "origin_y": round(y0, 3),
        "size_x": round(x1 - x0, 3),
        "size_y": round(y1 - y0, 3),
        "resolution": resolution,
    }


def node_overrides(opts: BringupOptions, scenario) -> dict[str, dict]:
    """This run's parameters on top of each node's YAML file, the user's --param last."""
    overrides = {
        "sim_node": {
            "scenario": opts.scenario,
            "seed": opts.seed,
            "real_time_factor": opts.real_time_factor,
            "gui": opts.gui,
            "camera/width": opts.camera_width,
            "camera/height": opts.camera_height,
        },
        "segmentation_node": {"perception": "network" if opts.perception == "cnn" else "oracle"},
        "costmap_node": costmap_geometry(scenario),
        "planner_node": {"allow_push": opts.baseline != "lethal"},
    }
    for text in opts.params:
        node, key, value = parse_param(text)
        overrides[node][key] = value
    return overrides


class Recorder:
    """Subscribes to ground truth and the stack's outputs; builds the RunRecord."""

    def __init__(self, scenario, classes):
        import rospy
        import tf2_ros
        from nav_msgs.msg import OccupancyGrid

        from swipebot_msgs.msg import ContactEvent, NavigationState, ObjectFeedback, SemanticObjectArray

        self.rospy = rospy
        self.scenario = scenario
        self.classes = classes
        self.lock = threading.Lock()
        self.trajectory: list[tuple] = []
        self.max_tilt_deg = 0.0  # the body's largest tilt from upright (tf carries roll and pitch)
        self.max_tilt_at: tuple[float, float, float] | None = None  # (stamp, x, y) of it
        self.contacts: list[ev.Contact] = []
        self.first_objects = None
        self.last_objects = None
        self.costmap = None
        self.background = None  # /costmap/background: what the camera saw as background (walls, oil barrels)
        self.cost_objects = None
        self.tracked_ids: set[int] = set()  # every object id /costmap/objects published (phantoms, relabels)
        self.clouds = 0
        self.states: list[str] = []
        self.feedback: list[str] = []
        self.last_state = None
        self.tf_buffer = tf2_ros.Buffer(cache_time=rospy.Duration(30))
        self.tf_listener = tf2_ros.TransformListener(self.tf_buffer)
        self.subs = [
            rospy.Subscriber("/sim/ground_truth/objects", SemanticObjectArray, self._on_objects, queue_size=2),
            rospy.Subscriber("/sim/contacts", ContactEvent, self._on_contact, queue_size=100),
            rospy.Subscriber("/costmap/combined", OccupancyGrid, self._on_costmap, queue_size=1),
            rospy.Subscriber("/costmap/background", OccupancyGrid, self._on_background, queue_size=1),
            # AnyMsg: only counted, never deserialised (perception is up once clouds flow)
            rospy.Subscriber("/segmentation/points", rospy.AnyMsg, self._on_cloud, queue_size=1),
            rospy.Subscriber("/costmap/objects", SemanticObjectArray, self._on_cost_objects, queue_size=1),
            rospy.Subscriber("/planner/state", NavigationState, self._on_state, queue_size=10),
            rospy.Subscriber("/costmap/object_feedback", ObjectFeedback, self._on_feedback, queue_size=10),
        ]
        self.timer = None

    def start_sampling(self):
        self.timer = self.rospy.Timer(self.rospy.Duration(0.2), self._sample)

    def _sample(self, _event):
        try:
            t = self.tf_buffer.lookup_transform("map", "base_link", self.rospy.Time(0))
        except Exception:  # tf not yet available: nothing to sample
            return
        q = t.transform.rotation
        yaw = math.atan2(2 * (q.w * q.z + q.x * q.y), 1 - 2 * (q.y * q.y + q.z * q.z))
        up = 1 - 2 * (q.x * q.x + q.y * q.y)  # the z component of the body's z axis
        tilt = math.degrees(math.acos(max(-1.0, min(1.0, up))))
        with self.lock:
            stamp = t.header.stamp.to_sec()
            if tilt > self.max_tilt_deg:
                self.max_tilt_deg = tilt
                self.max_tilt_at = (stamp, t.transform.translation.x, t.transform.translation.y)
            if not self.trajectory or stamp > self.trajectory[-1][0]:
                self.trajectory.append((stamp, t.transform.translation.x, t.transform.translation.y, yaw))

    def _on_objects(self, msg):
        with self.lock:
            if self.first_objects is None:
                self.first_objects = msg
            self.last_objects = msg

    def _on_contact(self, msg):
        with self.lock:
            self.contacts.append(
                ev.Contact(msg.header.stamp.to_sec(), msg.object_name, msg.class_id, msg.fragile, msg.normal_force)
            )

    def _on_cloud(self, _msg):
        self.clouds += 1

    def _on_costmap(self, msg):
        self.costmap = msg

    def _on_background(self, msg):
        self.background = msg

    def _on_cost_objects(self, msg):
        self.cost_objects = msg
        with self.lock:
            self.tracked_ids.update(o.id for o in msg.objects)

    def _on_state(self, msg):
        with self.lock:
            self.last_state = msg
            if not self.states or self.states[-1] != msg.mode_name:
                self.states.append(msg.mode_name)

    def _on_feedback(self, msg):
        names = {0: "movable", 1: "too_heavy", 2: "unmovable", 3: "fragile"}
        with self.lock:
            self.feedback.append("object %d %s: %s" % (msg.object_id, names.get(msg.state, msg.state), msg.reason))

    def poses(self, msg) -> dict[str, ev.ObjectPose]:
        """Ground-truth object poses keyed by scenario name (id = index + 1)."""
        out = {}
        if msg is None:
            return out
        for obj in msg.objects:
            index = obj.id - 1
            if not 0 <= index < len(self.scenario.objects):
                continue
            spec = self.scenario.objects[index]
            cls = self.classes.get(obj.class_id)
            movable = bool(cls.movable) if cls is not None and obj.class_id != 0 else False
            fragile = bool(cls.fragile) if cls is not None else False
            out[spec.name] = ev.ObjectPose(
                spec.name,
                spec.kind,
                obj.centroid.x,
                obj.centroid.y,
                spec.mass,
                fragile=fragile,
                movable=movable,
                footprint=[(p.x, p.y) for p in obj.footprint.points],
            )
        return out


def solvable_clearance(
    scenario, classes, robot_radius: float = 0.25, step: float = 0.05, most: float = 0.2
) -> float | None:
    """The widest clearance (m, a multiple of ``step`` up to ``most``) the way pushing only what the
    drive can move leaves the robot beyond its radius (fragile objects with their keep-out), or None
    when there is no such way. 0 means solvable only with less than ``step`` to spare on some side:
    a way a real controller passes only by luck."""
    clearance = None
    for k in range(int(round(most / step)) + 1):
        radius = robot_radius + k * step
        if (
            shortest_path(scenario, classes, robot_radius=radius, max_push_force=ROBOT_PUSH_FORCE_N, keep_out=True)
            is None
        ):
            break
        clearance = round(k * step, 3)
    return clearance


def way_open_at_end(scenario, classes, objects_end: dict, robot_end: tuple[float, float]) -> bool:
    """Whether, in the true world a run left behind, a way led from where the robot stopped to the goal
    without pushing anything, with ``ev.MIN_CLEARANCE_M`` to spare beyond the robot radius (fragile
    objects with their keep-out): a failed run with one gave up on a passable world (what the costmap or
    the planner believed), one without was blocked (a jam, an object pushed into the only gap)."""
    footprints = {name: pose.footprint for name, pose in objects_end.items() if pose.footprint}
    return (
        shortest_path(
            scenario,
            classes,
            robot_radius=0.25 + ev.MIN_CLEARANCE_M,
            max_push_force=0.0,
            keep_out=True,
            footprints=footprints,
            start=robot_end,
        )
        is not None
    )


def solvable_at_end(scenario, classes, objects_end: dict, robot_end: tuple[float, float]) -> bool:
    """Whether the true world a failed run left behind was still solvable from where the robot stopped, by the
    same rule as ``solvable`` (every object the drive can push removed, the rest where it ended up, fragile
    ones with their keep-out): True means the stack gave up while pushes could still have opened a way (a
    light object declared too heavy or jammed, a face never tried); False means its pushes had closed every
    way (a light object pushed into the only gap or against a heavy one): the irreversible kind of failure.
    The rule ignores where an object can be pushed to (one in a wall's corner may have nowhere to go), so True
    is an upper bound on what more pushing could have done."""
    footprints = {name: pose.footprint for name, pose in objects_end.items() if pose.footprint}
    return (
        shortest_path(
            scenario,
            classes,
            max_push_force=ROBOT_PUSH_FORCE_N,
            keep_out=True,
            footprints=footprints,
            start=robot_end,
        )
        is not None
    )


def shortest_path(
    scenario,
    classes,
    resolution: float = 0.05,
    robot_radius: float = 0.25,
    max_push_force: float | None = None,
    keep_out: bool = False,
    footprints: dict | None = None,
    start: tuple[float, float] | None = None,
) -> float | None:
    """L* for INS: walls and non-movable objects stay, movable objects are removed.

    With ``max_push_force`` (N), movable objects whose sliding friction (mass * g * friction)
    exceeds it stay too: then a length means the scenario is solvable by pushing (0: every object
    stays, nothing is pushed). With ``keep_out``, fragile objects also keep their class's
    ``keep_out_m`` margin (the clearance the stack never gives up), so that a length means solvable
    without passing closer. ``footprints`` (object name -> polygon) puts objects where they are at
    the end of a run instead of where the scenario starts them, ``start`` the robot.
    """
    from swipebot_bringup.push_search import Grid

    x0, x1, y0, y1 = scenario.extent(margin=1.0)
    grid = Grid((x0, x1, y0, y1), resolution)
    blocked = grid.empty()
    fill_polygon = grid.fill_polygon

    def footprint(obj):
        return footprints[obj.name] if footprints and obj.name in footprints else obj.footprint()

    for wall in scenario.all_walls():
        blocked |= fill_polygon(ev.wall_polygon(wall))
    for obj in scenario.objects:
        try:
            cls = classes.by_name(obj.kind)
        except KeyError:
            cls = None
        too_heavy = max_push_force is not None and obj.mass * 9.81 * obj.friction > max_push_force
        if keep_out and cls is not None and cls.fragile and cls.keep_out_m > 0:
            blocked |= ev.inflate(fill_polygon(footprint(obj)), int(round(cls.keep_out_m / resolution)))
        elif cls is None or not cls.movable or too_heavy:
            blocked |= fill_polygon(footprint(obj))
    blocked = ev.inflate(blocked, int(math.ceil(robot_radius / resolution)))
    start = start if start is not None else (scenario.robot_start.x, scenario.robot_start.y)
    goal = (scenario.goal.x, scenario.goal.y)
    return ev.shortest_path_length(blocked, resolution, (x0, y0), start, goal)


def occupancy_to_array(msg) -> dict:
    """nav_msgs/OccupancyGrid -> {data (rows = y), resolution, origin_x, origin_y} for plots."""
    import numpy as np

    info = msg.info
    data = np.asarray(msg.data, dtype=np.int8).reshape(info.height, info.width)
    return {
        "data": data,
        "resolution": np.float64(info.resolution),
        "origin_x": np.float64(info.origin.position.x),
        "origin_y": np.float64(info.origin.position.y),
    }


class Bringup:
    def __init__(self, opts: BringupOptions):
        self.opts = opts
        self.rospack = rospkg.RosPack()
        self.scenario = None
        self.supervisor: Supervisor | None = None
        self.restart_counts: dict[str, int] = {}
        self.interrupted = False
        self.recorder: Recorder | None = None
        self._reference: tuple | None = None
        self.out_dir = opts.out_dir or os.path.join(
            os.environ.get("SWIPEBOT_ROOT", os.getcwd()), "runs", "%s-%d" % (opts.scenario.replace(":", "_"), opts.seed)
        )

    # -- set-up ------------------------------------------------------------------------------
    def _environment(self) -> dict[str, str]:
        port = self.opts.port or free_port()
        env = dict(os.environ)
        env["ROS_MASTER_URI"] = self._master_uri(port)
        if self.opts.host in ("localhost", "127.0.0.1"):
            env.pop("ROS_IP", None)
            env["ROS_HOSTNAME"] = "localhost"
        else:
            env["ROS_HOSTNAME"] = self.opts.host
        env["ROS_LOG_DIR"] = os.path.join(self.out_dir, "logs", "ros")
        env.setdefault("PYTHONUNBUFFERED", "1")
        os.environ.update(env)  # rospy, rosparam and rosgraph in this process use the same master
        return env

    def _master_uri(self, port: int) -> str:
        return "http://%s:%d" % (self.opts.host, port)

    def _master_online(self) -> bool:
        import rosgraph

        return rosgraph.Master("/bringup").is_online()

    def _start_master(self) -> None:
        if self._master_online():
            print("bringup: using the running master at %s" % os.environ["ROS_MASTER_URI"], flush=True)
            return
        for attempt in range(1, MASTER_ATTEMPTS + 1):
            port = int(os.environ["ROS_MASTER_URI"].rsplit(":", 1)[1])
            roscore = self.supervisor.start("roscore", ["roscore", "-p", str(port)])
            deadline = time.monotonic() + 30
            try:
                while not self._master_online():
                    self.supervisor.check()
                    if time.monotonic() > deadline:
                        raise RunFailed(EXIT_CHILD_DIED, "the ROS master did not come up within 30 s")
                    time.sleep(0.2)
                return
            except ChildDied as exc:
                # A port picked free (--port 0) can be taken by another process before roscore binds it (batch
                # runs start masters back to back): try another one. A port the user chose is theirs to free.
                if self.opts.port or attempt == MASTER_ATTEMPTS:
                    raise
                # roscore can die with its rosmaster or rosout still starting in its process group: stop the
                # group before the next try, or they outlive the run.
                self.supervisor.stop(roscore)
                self.supervisor.children.remove(roscore)
                uri = self._master_uri(free_port())
                os.environ["ROS_MASTER_URI"] = self.supervisor.env["ROS_MASTER_URI"] = uri
                print(
                    "bringup: the master on port %d died while starting (%s); retrying at %s"
                    % (port, str(exc).splitlines()[0], uri),
                    flush=True,
                )

    def _upload_parameters(self) -> None:
        import rosparam

        rosparam.set_param_raw("/use_sim_time", True)
        overrides = node_overrides(self.opts, self.scenario)
        for name, package, _exe, _restart in NODES:
            path = os.path.join(self.rospack.get_path(package), "config", name + ".yaml")
            if os.path.exists(path):
                for params, ns in rosparam.load_file(path, default_namespace="/" + name):
                    rosparam.upload_params(ns, params)
            for key, value in overrides.get(name, {}).items():
                rosparam.set_param_raw("/%s/%s" % (name, key), value)
        urdf = os.path.join(self.rospack.get_path("swipebot_sim"), "urdf", "swipebot.urdf")
        with open(urdf) as f:
            rosparam.set_param_raw("/robot_description", f.read())

    def _start_nodes(self) -> None:
        for name, package, exe, _restart in NODES:
            self.supervisor.start(name, ["rosrun", package, exe, "__name:=" + name])
        if self.opts.rviz:
            self.supervisor.start(
                "robot_state_publisher",
                ["rosrun", "robot_state_publisher", "robot_state_publisher", "__name:=robot_state_publisher"],
                required=False,
            )
            rviz_cfg = os.path.join(self.rospack.get_path("swipebot_bringup"), "rviz", "swipebot.rviz")
            self.supervisor.start("rviz", ["rosrun", "rviz", "rviz", "-d", rviz_cfg], required=False)
        if self.opts.record:
            bag = os.path.join(self.out_dir, "run.bag")
            self.supervisor.start("rosbag", ["rosbag", "record", "-a", "-x", "/camera/(.*)", "-O", bag], required=False)

    # -- supervision -------------------------------------------------------------------------
    def _check_children(self) -> None:
        for child in list(self.supervisor.children):
            if not child.required or child.returncode is None:
                continue
            restartable = next((r for n, _p, _e, r in NODES if n == child.name), False)
            count = self.restart_counts.get(child.name, 0)
            if restartable and count < MAX_RESTARTS:
                print("bringup: %s died (code %s); restarting it" % (child.name, child.returncode), flush=True)
                self.restart_counts[child.name] = count + 1
                self.supervisor.children.remove(child)
                self.supervisor.start(child.name, child.cmd)
                continue
            raise RunFailed(EXIT_CHILD_DIED, str(ChildDied(child)))

    def _wait(self, predicate, timeout: float, what) -> None:
        """Polls predicate until it holds; RunFailed after timeout wall seconds with what (text, or a callable
        that returns it then)."""
        deadline = time.monotonic() + timeout
        while not predicate():
            if self.interrupted:
                raise RunFailed(EXIT_INTERRUPTED, "interrupted")
            self._check_children()
            if time.monotonic() > deadline:
                raise RunFailed(EXIT_GOAL_FAILED, "%s within %.0f s" % (what() if callable(what) else what, timeout))
            time.sleep(0.2)

    # -- the run -----------------------------------------------------------------------------
    def run(self) -> int:
        from swipebot_sim.scenario import ScenarioError

        try:
            self.scenario = resolve_scenario(self.opts.scenario)
        except (ScenarioError, ValueError) as exc:
            print("bringup: bad scenario: %s" % exc, file=sys.stderr, flush=True)
            return EXIT_BAD_INPUT
        os.makedirs(self.out_dir, exist_ok=True)
        env = self._environment()
        self.supervisor = Supervisor(log_dir=os.path.join(self.out_dir, "logs"), env=env)
        old_handlers = {s: signal.signal(s, self._on_signal) for s in (signal.SIGINT, signal.SIGTERM)}
        wall_start = time.monotonic()
        record = None
        try:
            self._start_master()
            self._upload_parameters()
            self._start_nodes()
            record = self._drive(wall_start)
            code = EXIT_SUCCESS if record.success else EXIT_GOAL_FAILED
        except RunFailed as exc:
            code = exc.code
            print("bringup: FAILED: %s" % exc.reason, file=sys.stderr, flush=True)
            record = getattr(self, "partial_record", None)
            if record is not None:
                record.reason = exc.reason
        finally:
            self._shutdown()
            for s, h in old_handlers.items():
                signal.signal(s, h)
        if record is not None:
            self._write(record)
        return code

    def _on_signal(self, signum, _frame):
        self.interrupted = True

    def _drive(self, wall_start: float) -> ev.RunRecord:
        import actionlib
        import rospy
        from actionlib_msgs.msg import GoalStatus
        from move_base_msgs.msg import MoveBaseAction, MoveBaseGoal

        from swipebot_msgs.semantic_classes import load_semantic_classes

        rospy.init_node("bringup", anonymous=False, disable_signals=True)
        classes = load_semantic_classes()
        recorder = self.recorder = Recorder(self.scenario, classes)
        client = actionlib.SimpleActionClient("move_base", MoveBaseAction)
        self._wait(
            lambda: client.wait_for_server(rospy.Duration(0.5)), self.opts.startup_timeout, "move_base came not up"
        )
        self._wait(lambda: recorder.costmap is not None, self.opts.startup_timeout, "no costmap was published")
        self._wait(lambda: recorder.clouds > 0, self.opts.startup_timeout, "perception published no cloud")
        # Let the costmap take in a few frames (objects recognised, walls seen) before the goal.
        settle_until = rospy.Time.now() + rospy.Duration(SETTLE_TIME_S)
        self._wait(lambda: rospy.Time.now() >= settle_until, self.opts.startup_timeout, "the clock did not run")
        recorder.start_sampling()
        goal = MoveBaseGoal()
        goal.target_pose.header.frame_id = "map"
        goal.target_pose.header.stamp = rospy.Time.now()
        g = self.scenario.goal
        goal.target_pose.pose.position.x = g.x
        goal.target_pose.pose.position.y = g.y
        goal.target_pose.pose.orientation.z = math.sin(g.yaw / 2)
        goal.target_pose.pose.orientation.w = math.cos(g.yaw / 2)
        sim_start = rospy.Time.now().to_sec()
        print("bringup: %s: goal (%.2f, %.2f) sent" % (self.scenario.name, g.x, g.y), flush=True)
        client.send_goal(goal)
        self.partial_record = self._record(recorder, False, "interrupted", None, wall_start, classes)
        # The goal's time is the clock's (at real-time factor 0 the simulator runs as fast as the CPU lets it: on a
        # loaded machine a wall-clock limit cut runs short at 135 s of simulated time); the wall limit only stops a
        # run whose clock has all but stopped.
        sim_deadline = sim_start + self.opts.timeout
        try:
            self._wait(
                lambda: (
                    client.get_state() not in (GoalStatus.PENDING, GoalStatus.ACTIVE)
                    or rospy.Time.now().to_sec() >= sim_deadline
                ),
                self.opts.goal_wall_limit(),
                lambda: (
                    "the clock ran slow (%.0f of %.0f s simulated): the goal was not reached"
                    % (rospy.Time.now().to_sec() - sim_start, self.opts.timeout)
                ),
            )
            if client.get_state() in (GoalStatus.PENDING, GoalStatus.ACTIVE):
                raise RunFailed(EXIT_GOAL_FAILED, "the goal was not reached within %.0f s" % self.opts.timeout)
        except RunFailed:
            client.cancel_goal()
            self.partial_record = self._record(recorder, False, "", None, wall_start, classes)
            raise
        state = client.get_state()
        text = client.get_goal_status_text()
        success = state == GoalStatus.SUCCEEDED
        elapsed = rospy.Time.now().to_sec() - sim_start
        # The robot must be at rest STOP_SETTLE_S (sim) after the verdict: watch it for STOP_CHECK_S
        # from then. (At real-time factor 0 the last non-zero command can act for a few hundred
        # sim milliseconds after the verdict, so the stopping distance itself is not judged here.)
        settle = rospy.Time.now() + rospy.Duration(STOP_SETTLE_S)
        self._wait(lambda: rospy.Time.now() >= settle, 30.0, "the clock stopped after the verdict")
        recorder._sample(None)
        before = recorder.trajectory[-1] if recorder.trajectory else None
        until = rospy.Time.now() + rospy.Duration(STOP_CHECK_S)
        self._wait(lambda: rospy.Time.now() >= until, 30.0, "the clock stopped after the verdict")
        recorder._sample(None)
        after = recorder.trajectory[-1] if recorder.trajectory else None
        reason = "" if success else "%s: %s" % (GoalStatus.to_string(state), text or "no reason given")
        record = self._record(recorder, success, reason, elapsed if success else None, wall_start, classes)
        if not success and record.trajectory:
            robot_end = (record.trajectory[-1][1], record.trajectory[-1][2])
            record.way_open_at_end = way_open_at_end(self.scenario, classes, record.objects_end, robot_end)
            record.solvable_at_end = solvable_at_end(self.scenario, classes, record.objects_end, robot_end)
        if before is not None and after is not None:
            record.motion_after_end_m = math.hypot(after[1] - before[1], after[2] - before[2])
        return record

    def _reference_paths(self, classes) -> tuple:
        """(L* in metres or None, solvable by pushing, the clearance of that way in metres or None, solvable by
        at most two straight pushes): ground-truth geometry, computed once per run."""
        if self._reference is None:
            from swipebot_bringup.push_search import search_pushes

            clearance = solvable_clearance(self.scenario, classes)
            self._reference = (
                shortest_path(self.scenario, classes),
                clearance is not None,
                clearance,
                search_pushes(self.scenario, classes).solved,
            )
        return self._reference

    def _record(self, recorder, success, reason, time_to_goal, wall_start, classes) -> ev.RunRecord:
        with recorder.lock:
            return ev.RunRecord(
                scenario=self.opts.scenario,
                seed=self.opts.seed,
                perception=self.opts.perception,
                baseline=self.opts.baseline,
                success=success,
                reason=reason,
                time_to_goal_s=time_to_goal,
                wall_time_s=time.monotonic() - wall_start,
                robot_mass=ROBOT_MASS_KG,
                trajectory=list(recorder.trajectory),
                objects_start=recorder.poses(recorder.first_objects),
                objects_end=recorder.poses(recorder.last_objects),
                contacts=list(recorder.contacts),
                shortest_path_m=self._reference_paths(classes)[0],
                solvable=self._reference_paths(classes)[1],
                clearance_m=self._reference_paths(classes)[2],
                push_solvable=self._reference_paths(classes)[3],
                modes=list(recorder.states),
                feedback=list(recorder.feedback),
                tracked_objects=len(recorder.tracked_ids),
                max_tilt_deg=round(recorder.max_tilt_deg, 1),
                max_tilt_at=None if recorder.max_tilt_at is None else tuple(round(v, 2) for v in recorder.max_tilt_at),
            )

    def _shutdown(self) -> None:
        try:
            import rospy

            if rospy.core.is_initialized():
                rospy.signal_shutdown("bringup done")
        except Exception:  # shutting down anyway
            pass
        if self.supervisor is not None:
            self.supervisor.stop_all()

    def _write(self, record: ev.RunRecord) -> None:
        path = os.path.join(self.out_dir, "run.json")
        with open(path, "w") as f:
            json.dump(record.to_dict(), f, indent=1)
        m = ev.metrics(record)
        picture = os.path.join(self.out_dir, "trajectory.png")
        grid = None
        if self.recorder is not None and self.recorder.costmap is not None:
            grid = occupancy_to_array(self.recorder.costmap)
            if self.recorder.background is not None:
                background = occupancy_to_array(self.recorder.background)["data"]
                if background.shape == grid["data"].shape:
                    grid["background"] = background  # the costmap's geometry: drawn over it
            import numpy as np

            np.savez_compressed(os.path.join(self.out_dir, "costmap.npz"), **grid)
        try:
            from swipebot_bringup.plots import plot_run

            plot_run(record, self.scenario, picture, grid)
        except Exception as exc:  # a missing picture must not hide the outcome
            print("bringup: could not draw %s: %s" % (picture, exc), file=sys.stderr)
            picture = None
        outcome = "SUCCEEDED" if record.success else "FAILED"
        print(
            "bringup: %s %s: %s; time to goal %s s, path %.2f m, pushed [%s], fragile contacts %d, fragile moved %d,"
            " max tilt %s°%s, INS %.3f"
            % (
                outcome,
                self.opts.scenario,
                record.reason or "goal reached",
                "%.1f" % record.time_to_goal_s if record.time_to_goal_s is not None else "—",
                m.path_length_m,
                m.pushed,
                m.fragile_contacts,
                m.fragile_moved,
                "—" if record.max_tilt_deg is None else "%.0f" % record.max_tilt_deg,
                " at %.1f s, (%.2f, %.2f)" % record.max_tilt_at
                if record.max_tilt_at is not None and ev.tipped(record.max_tilt_deg)
                else "",
                m.ins,
            ),
            flush=True,
        )
        print("bringup: run record %s" % path, flush=True)
        if picture:
            print("bringup: trajectory picture %s" % picture, flush=True)
