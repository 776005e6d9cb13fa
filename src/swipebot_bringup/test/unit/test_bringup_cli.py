"""bringup's options and its refusal of bad input (no master needed)."""

import pytest

from swipebot_bringup.launcher import (
    Bringup,
    costmap_geometry,
    node_overrides,
    shortest_path,
    solvable_at_end,
    solvable_clearance,
    way_open_at_end,
)
from swipebot_bringup.options import BringupOptions, parse


def test_defaults_validate_and_parse():
    opts = parse(["--scenario", "paper_2", "--perception", "cnn", "--camera", "640x480", "--seed", "3"])
    assert (opts.scenario, opts.perception, opts.camera_width, opts.camera_height, opts.seed) == (
        "paper_2",
        "cnn",
        640,
        480,
        3,
    )
    assert opts.host == "localhost"  # loopback unless told otherwise
    BringupOptions().validate()


@pytest.mark.parametrize(
    "argv",
    [
        ["--camera", "big"],
        ["--timeout", "0"],
        ["--wall-timeout", "-1"],
        ["--perception", "magic"],
        ["--port", "70000"],
        ["--param", "costmap_node"],
        ["--param", "costmap_node/=1"],
        ["--param", "costmap_node/tracker/"],
        ["--param", "map_server/resolution=0.1"],
        ["--param", "costmap_node/tracker/confirm_frames=[1"],
    ],
)
def test_bad_options_are_refused(argv, capsys):
    with pytest.raises(SystemExit) as err:
        parse(argv)
    assert err.value.code == 2


def test_the_goal_is_timed_on_the_clock_with_a_wall_limit_for_a_slow_one():
    assert parse(["--timeout", "200"]).goal_wall_limit() == 600.0  # 0: three times the simulated limit
    assert parse(["--timeout", "200", "--wall-timeout", "250"]).goal_wall_limit() == 250.0


def test_malformed_scenario_exits_2_naming_the_key(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nrobot_start: {x: 0, y: 0}\ngoal: {x: 1, y: 0}\nobjects:\n  - {name: b, class: box}\n")
    code = Bringup(BringupOptions(scenario=str(bad), out_dir=str(tmp_path / "out"))).run()
    assert code == 2
    err = capsys.readouterr().err
    assert "bad scenario" in err and "bad.yaml" in err and "objects[0]" in err


def test_overrides_follow_the_scenario():
    from swipebot_sim.scenario import load_scenario

    sc = load_scenario("paper_1")
    opts = BringupOptions(scenario="paper_1", perception="cnn", baseline="lethal")
    over = node_overrides(opts, sc)
    assert over["segmentation_node"]["perception"] == "network"
    assert over["planner_node"]["allow_push"] is False
    geo = costmap_geometry(sc)
    x0, x1, y0, y1 = sc.extent(margin=1.0)
    assert geo["origin_x"] == pytest.approx(x0, abs=1e-3) and geo["size_x"] == pytest.approx(x1 - x0, abs=1e-3)
    assert over["costmap_node"] == geo


def test_a_param_is_set_over_the_yaml_and_the_run_s_own_settings_with_its_yaml_type():
    from swipebot_bringup.launcher import NODES
    from swipebot_bringup.options import NODE_NAMES
    from swipebot_sim.scenario import load_scenario

    assert tuple(name for name, *_ in NODES) == NODE_NAMES
    opts = parse(
        [
            "--baseline",
            "lethal",
            "--param",
            "costmap_node/tracker/confirm_frames=1",
            "--param",
            "planner_node/allow_push=true",
            "--param",
            "planner_node/push_outcome_step=0.5",
            "--param",
            "sim_node/scenario_note=two words",
        ]
    )
    over = node_overrides(opts, load_scenario("paper_1"))
    assert over["costmap_node"]["tracker/confirm_frames"] == 1 and isinstance(
        over["costmap_node"]["tracker/confirm_frames"], int
    )
    assert over["planner_node"]["allow_push"] is True  # the user's word over --baseline lethal's
    assert over["planner_node"]["push_outcome_step"] == pytest.approx(0.5)
    assert over["sim_node"]["scenario_note"] == "two words"
    assert "origin_x" in over["costmap_node"]  # the run's own settings stay


def test_shortest_path_exists_for_paper_1():
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import load_scenario

    sc = load_scenario("paper_1")
    length = shortest_path(sc, load_semantic_classes())
    straight = ((sc.goal.x - sc.robot_start.x) ** 2 + (sc.goal.y - sc.robot_start.y) ** 2) ** 0.5
    assert length is not None and straight - 0.1 <= length <= straight * 1.5


def test_solvability_counts_only_pushable_objects():
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import load_scenario

    classes = load_semantic_classes()
    assert shortest_path(load_scenario("heavy_box"), classes, max_push_force=70.0) is not None  # box_light
    assert shortest_path(load_scenario("impassable"), classes, max_push_force=70.0) is None  # 150 kg box
    assert shortest_path(load_scenario("impassable"), classes) is not None  # L*: movable boxes removed


def test_solvability_keeps_the_fragile_keep_out():
    # A vase in the middle of a 1.6 m corridor leaves 0.7 m each side: room for the robot (0.5 m)
    # but not for the robot plus the vase's keep-out margin (0.3 m).
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import Corridor, ObjectSpec, Pose2D, Scenario

    classes = load_semantic_classes()
    vase = ObjectSpec("vase", "glass_vase", (0.2, 0.2, 0.4), 3.0, Pose2D(2.0, 0.0, 0.0))
    sc = Scenario("narrow_vase", Pose2D(0.0, 0.0, 0.0), Pose2D(4.0, 0.0, 0.0), (vase,), Corridor(6.0, 1.6))
    assert classes.by_name("glass_vase").keep_out_m == pytest.approx(0.3)
    assert shortest_path(sc, classes, max_push_force=70.0) is not None
    assert shortest_path(sc, classes, max_push_force=70.0, keep_out=True) is None


def test_the_clearance_of_the_way_is_what_it_leaves_beyond_the_robot():
    # The vase (0.1 m radius + 0.3 m keep-out) in the middle of the corridor: a 2.2 m corridor leaves
    # 0.7 m each side, 0.2 m beyond the robot's 0.5 m (less a cell or two of the grid); 1.6 m leaves no
    # way; 4 m leaves more than the most that is measured (0.2 m).
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import Corridor, ObjectSpec, Pose2D, Scenario

    classes = load_semantic_classes()
    vase = ObjectSpec("vase", "glass_vase", (0.2, 0.2, 0.4), 3.0, Pose2D(2.0, 0.0, 0.0))

    def corridor(width):
        return Scenario("vase", Pose2D(0.0, 0.0, 0.0), Pose2D(4.0, 0.0, 0.0), (vase,), Corridor(6.0, width))

    assert 0.05 <= solvable_clearance(corridor(2.2), classes) <= 0.15
    assert solvable_clearance(corridor(1.6), classes) is None
    assert solvable_clearance(corridor(4.0), classes) == pytest.approx(0.2)


def test_a_way_open_at_the_end_is_judged_where_the_objects_and_the_robot_ended_up():
    # A 1.8 m corridor with a 0.4 m box in the middle of it leaves 0.7 m each side: room for the robot (0.5 m)
    # with 5 cm to spare. Pushed against the wall (its end footprint), it leaves 1.3 m on the other side; pushed
    # across the corridor, turned, it closes it; and where the robot stopped, behind a wall, nothing is open.
    from swipebot_bringup import evaluation as ev
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import Corridor, ObjectSpec, Pose2D, Scenario, Wall

    classes = load_semantic_classes()
    box = ObjectSpec("box", "box", (0.4, 0.4, 0.4), 3.0, Pose2D(2.0, 0.0, 0.0))
    sc = Scenario("box", Pose2D(0.0, 0.0, 0.0), Pose2D(4.0, 0.0, 0.0), (box,), Corridor(6.0, 1.8))

    def square(x, y, hx, hy):
        return [(x - hx, y - hy), (x + hx, y - hy), (x + hx, y + hy), (x - hx, y + hy)]

    def end(poly):
        return {"box": ev.ObjectPose("box", "box", 2.0, 0.0, mass=3.0, footprint=poly)}

    assert way_open_at_end(sc, classes, end(square(2.0, 0.0, 0.2, 0.2)), (0.0, 0.0))
    assert way_open_at_end(sc, classes, end(square(2.0, 0.55, 0.2, 0.2)), (0.0, 0.0))
    assert not way_open_at_end(sc, classes, end(square(2.0, 0.0, 0.2, 0.65)), (0.0, 0.0)), "across the corridor"
    assert way_open_at_end(sc, classes, end(square(2.0, 0.0, 0.2, 0.65)), (3.0, 0.0)), "the robot got past it"
    walled = Scenario("walled", sc.robot_start, sc.goal, (box,), sc.corridor, walls=(Wall(1.0, 0.0, 1.6, 1.5708),))
    assert not way_open_at_end(walled, classes, end(square(2.0, 0.55, 0.2, 0.2)), (0.0, 0.0))


def test_solvable_at_the_end_removes_what_the_drive_can_push_from_the_final_world():
    # The 1.8 m corridor, its way closed at the end by a light box turned across it: still solvable (the drive can
    # push it); a heavy box there (more than the drive's 70 N of sliding friction) has closed the way; a light one
    # pressed against a heavy one across the corridor leaves the heavy one closing it; a fragile vase left in the
    # middle closes it by its keep-out.
    from swipebot_bringup import evaluation as ev
    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_sim.scenario import Corridor, ObjectSpec, Pose2D, Scenario

    classes = load_semantic_classes()

    def square(x, y, hx, hy):
        return [(x - hx, y - hy), (x + hx, y - hy), (x + hx, y + hy), (x - hx, y + hy)]

    def at_end(*objects, robot=(0.0, 0.0)):
        specs = tuple(o for o, _ in objects)
        sc = Scenario("w", Pose2D(0.0, 0.0, 0.0), Pose2D(4.0, 0.0, 0.0), specs, Corridor(6.0, 1.8))
        end = {o.name: ev.ObjectPose(o.name, o.kind, 2.0, 0.0, mass=o.mass, footprint=fp) for o, fp in objects}
        return solvable_at_end(sc, classes, end, robot)

    light = ObjectSpec("light", "box", (0.4, 0.4, 0.4), 3.0, Pose2D(2.0, 0.0, 0.0))
    heavy = ObjectSpec("heavy", "box", (0.4, 0.4, 0.4), 150.0, Pose2D(2.0, 0.0, 0.0))
    vase = ObjectSpec("vase", "glass_vase", (0.4, 0.4, 0.4), 3.0, Pose2D(2.0, 0.0, 0.0))  # 0.2 m + 0.3 m keep-out
    across = square(2.0, 0.0, 0.2, 0.65)
    assert at_end((light, across))
    assert not at_end((heavy, across))
    assert at_end((heavy, square(2.0, 0.55, 0.2, 0.2))), "the heavy box at the wall"
    assert not at_end((light, across), (heavy, square(2.5, 0.0, 0.2, 0.65)))
    assert not at_end((vase, square(2.0, 0.0, 0.2, 0.2)))
    assert at_end((heavy, across), robot=(3.0, 0.0)), "the robot got past it"


def test_a_free_port_taken_before_the_master_binds_it_gets_another(tmp_path, monkeypatch):
    """Batch runs pick a free port per run; another process can take it before roscore binds it (random:14 of
    a 50-corridor batch died so). bringup stops what is left of the failed roscore (an orphan rosmaster
    outlived the test now and then before) and starts the master again on another free port."""
    import os
    import socket

    from swipebot_bringup import launcher
    from swipebot_bringup.supervisor import Supervisor, _group_alive

    taken = socket.socket(socket.AF_INET, socket.SOCK_STREAM)
    taken.bind(("127.0.0.1", 0))  # bound, not listening: roscore's bind fails, a call to it is refused
    port = taken.getsockname()[1]
    picks = iter([port])
    real_free_port = launcher.free_port
    monkeypatch.setattr(launcher, "free_port", lambda: next(picks, None) or real_free_port())
    monkeypatch.setattr(os, "environ", dict(os.environ))  # bringup sets ROS_MASTER_URI & co. for its process
    run = Bringup(BringupOptions(port=0, out_dir=str(tmp_path)))
    env = run._environment()
    assert env["ROS_MASTER_URI"].endswith(":%d" % port)
    run.supervisor = Supervisor(log_dir=str(tmp_path / "logs"), env=env)
    # The first roscore dies the way a failed one can: its leader gone, a process of its group (a rosmaster still
    # starting, here a sleep) alive.
    started = []
    real_start = run.supervisor.start

    def start(name, cmd, **kw):
        started.append(real_start(name, ["sh", "-c", "sleep 60 & exit 1"] if not started else cmd, **kw))
        return started[-1]

    monkeypatch.setattr(run.supervisor, "start", start)
    try:
        run._start_master()
        uri = os.environ["ROS_MASTER_URI"]
        assert not uri.endswith(":%d" % port) and run.supervisor.env["ROS_MASTER_URI"] == uri
        assert run._master_online()
        assert [c.name for c in run.supervisor.children] == ["roscore"]
        assert len(started) == 2 and run.supervisor.children[0] is started[1]
        first = started[0].process.pid
        assert not _group_alive(first), "nothing of the first roscore's process group outlives the retry"
    finally:
        run.supervisor.stop_all()
        taken.close()
