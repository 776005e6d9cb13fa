"""Options of one bringup run (ROS-free): defaults, validation, command-line parsing."""

from __future__ import annotations

import argparse
import dataclasses

PERCEPTION = ("cnn", "oracle")
BASELINES = ("none", "lethal")
NODE_NAMES = ("sim_node", "segmentation_node", "costmap_node", "planner_node")


def parse_param(text: str) -> tuple[str, str, object]:
    """``NODE/KEY=VALUE`` (e.g. ``costmap_node/tracker/confirm_frames=1``) -> (node, key, value); the value is
    read as YAML (``yaml.safe_load``: 1 is an int, 0.5 a float, true a bool, anything else a string), as the
    node's parameter file would give it. ValueError naming what is wrong."""
    import yaml

    name, sep, value = text.partition("=")
    node, _, key = name.partition("/")
    if not sep or not key or key.endswith("/"):
        raise ValueError("--param must be NODE/KEY=VALUE, e.g. costmap_node/tracker/confirm_frames=1, got %r" % text)
    if node not in NODE_NAMES:
        raise ValueError("--param %r: no node %r (one of %s)" % (text, node, ", ".join(NODE_NAMES)))
    try:
        return node, key, yaml.safe_load(value) if value else ""
    except yaml.YAMLError as exc:
        raise ValueError("--param %r: the value is not YAML (%s)" % (text, exc)) from None


@dataclasses.dataclass
class BringupOptions:
    scenario: str = "paper_1"  # shipped name, path to a YAML file, or random:<seed>
    perception: str = "oracle"  # cnn: the shipped network; oracle: the simulator's label image
    rviz: bool = False
    gui: bool = False  # pybullet's own window (needs a display)
    timeout: float = 300.0  # seconds of simulated time (the clock) for the goal, after the stack is up
    # wall seconds for the goal before a run whose clock runs slow (a loaded machine) is stopped; 0 = 3 x timeout
    wall_timeout: float = 0.0
    record: bool = False  # rosbag of the run into out_dir
    seed: int = 0
    out_dir: str | None = None  # run.json, trajectory.png, logs/ (default: runs/<scenario>-<seed>)
    port: int = 11311  # ROS master port; 0 = pick a free one (batch evaluation)
    host: str = "localhost"  # the address the master and nodes advertise; loopback unless told
    real_time_factor: float = 0.0  # 1.0 = wall clock; 0 = as fast as possible
    camera_width: int = 320
    camera_height: int = 240
    baseline: str = "none"  # lethal: every obstacle is lethal (classic navigation)
    startup_timeout: float = 120.0  # wall seconds for every node to come up
    # NODE/KEY=VALUE: a node's parameter set on top of its YAML file and this run's own settings (--param)
    params: tuple[str, ...] = ()

    def goal_wall_limit(self) -> float:
        """Wall seconds the goal may take before the run is stopped whatever the clock says."""
        return self.wall_timeout if self.wall_timeout > 0 else 3.0 * self.timeout

    def validate(self) -> None:
        if self.perception not in PERCEPTION:
            raise ValueError("perception must be one of %s, got %r" % ("|".join(PERCEPTION), self.perception))
        if self.baseline not in BASELINES:
            raise ValueError("baseline must be one of %s, got %r" % ("|".join(BASELINES), self.baseline))
        if not self.timeout > 0:
            raise ValueError("timeout must be > 0 seconds, got %r" % self.timeout)
        if not self.wall_timeout >= 0:
            raise ValueError("wall_timeout must be >= 0 seconds (0 = 3 x timeout), got %r" % self.wall_timeout)
        if not 0 <= self.port < 65536:
            raise ValueError("port must be 0..65535, got %r" % self.port)
        if self.real_time_factor < 0:
            raise ValueError("real_time_factor must be >= 0, got %r" % self.real_time_factor)
        if self.camera_width < 16 or self.camera_height < 16:
            raise ValueError("camera size must be at least 16x16, got %dx%d" % (self.camera_width, self.camera_height))
        for text in self.params:
            parse_param(text)


def add_param_argument(parser: argparse.ArgumentParser, what: str = "") -> None:
    """--param NODE/KEY=VALUE (repeatable, into args.params); what: where it goes, for the help text."""
    parser.add_argument(
        "--param",
        dest="params",
        action="append",
        default=[],
        metavar="NODE/KEY=VALUE",
        help="set a node's parameter over its YAML file (repeatable), e.g. costmap_node/tracker/confirm_frames=1"
        + what,
    )


def add_arguments(parser: argparse.ArgumentParser) -> None:
    d = BringupOptions()
    parser.add_argument("--scenario", default=d.scenario, help="shipped name, YAML path or random:<seed>")
    parser.add_argument("--perception", default=d.perception, choices=PERCEPTION)
    parser.add_argument("--rviz", action="store_true", help="start rviz with the SwipeBot configuration")
    parser.add_argument("--gui", action="store_true", help="open pybullet's window")
    parser.add_argument(
        "--timeout", type=float, default=d.timeout, help="seconds of simulated time allowed to reach the goal"
    )
    parser.add_argument(
        "--wall-timeout",
        type=float,
        default=d.wall_timeout,
        help="wall seconds before a run whose clock runs slow is stopped (0 = 3 x --timeout)",
    )
    parser.add_argument("--record", action="store_true", help="record a rosbag of the run")
    parser.add_argument("--seed", type=int, default=d.seed)
    parser.add_argument("--out", dest="out_dir", default=None, help="folder for run.json, the picture, logs")
    parser.add_argument("--port", type=int, default=d.port, help="ROS master port (0 = any free port)")
    parser.add_argument("--host", default=d.host, help="address to advertise (default loopback)")
    parser.add_argument("--real-time-factor", type=float, default=d.real_time_factor, help="1 = wall clock, 0 = max")
    parser.add_argument("--camera", default="%dx%d" % (d.camera_width, d.camera_height), help="WxH")
    parser.add_argument("--baseline", default=d.baseline, choices=BASELINES)
    add_param_argument(parser)


def from_args(args: argparse.Namespace) -> BringupOptions:
    try:
        w, h = (int(v) for v in args.camera.lower().split("x"))
    except ValueError:
        raise ValueError("--camera must be WxH, e.g. 320x240, got %r" % args.camera) from None
    opts = BringupOptions(
        scenario=args.scenario,
        perception=args.perception,
        rviz=args.rviz,
        gui=args.gui,
        timeout=args.timeout,
        wall_timeout=args.wall_timeout,
        record=args.record,
        seed=args.seed,
        out_dir=args.out_dir,
        port=args.port,
        host=args.host,
        real_time_factor=args.real_time_factor,
        camera_width=w,
        camera_height=h,
        baseline=args.baseline,
        params=tuple(args.params),
    )
    opts.validate()
    return opts


def parse(argv: list[str] | None = None) -> BringupOptions:
    parser = argparse.ArgumentParser(prog="bringup", description="Run the SwipeBot stack on a scenario.")
    add_arguments(parser)
    args = parser.parse_args(argv)
    try:
        return from_args(args)
    except ValueError as exc:
        parser.error(str(exc))
        raise  # unreachable: parser.error exits
