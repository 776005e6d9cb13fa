"""The ground-truth push search: straight pushes that open a way, and the ways the deletion rule wrongly counts."""

import dataclasses
import json
import math

import pytest

from swipebot_bringup import solvability
from swipebot_bringup.launcher import shortest_path
from swipebot_bringup.push_search import PushSearchParams, push_directions, search_pushes
from swipebot_msgs.semantic_classes import load_semantic_classes
from swipebot_sim.scenario import Corridor, ObjectSpec, Pose2D, Scenario


@pytest.fixture(scope="module")
def classes():
    return load_semantic_classes()


def corridor(*objects, width=1.6):
    """A closed 6 m corridor from x = -1, the robot at the origin, the goal 5 m ahead."""
    return Scenario("test", Pose2D(0.0, 0.0, 0.0), Pose2D(4.5, 0.0, 0.0), tuple(objects), Corridor(6.0, width))


def box(x, y, yaw=0.0, mass=3.0, size=0.6, name="box"):
    return ObjectSpec(name, "box", (size, size, 0.5), mass, Pose2D(x, y, yaw))


def test_an_empty_corridor_needs_no_push(classes):
    result = search_pushes(corridor(), classes)
    assert result.solved and result.pushes == [] and result.complete
    assert result.region is not None and result.region.any()


def test_a_box_turned_across_the_corridor_is_pushed_along_its_face_normal_towards_the_wall(classes):
    # 0.6 m box at 45 degrees in a 1.6 m corridor: 0.38 m beside it each side, less than the robot's 0.5 m.
    # Pushing its lower-left face drives it up against the upper wall and opens the lower side.
    scene = corridor(box(2.5, 0.0, yaw=math.pi / 4))
    assert search_pushes(scene, classes, PushSearchParams(max_pushes=0)).solved is False
    result = search_pushes(scene, classes)
    assert result.solved and len(result.pushes) == 1
    push = result.pushes[0]
    assert push.object_name == "box" and abs(push.direction[1]) > 0.5  # towards a wall (either, by symmetry)
    dx, dy = result.moved["box"]
    assert abs(dy) > 0.1 and math.hypot(dx, dy) == pytest.approx(push.length, abs=0.08)


def test_a_box_filling_the_corridor_can_only_be_driven_along_it(classes):
    # A 0.5 m box square to the walls of a 1.4 m corridor, 0.45 m each side: the robot can stand only right
    # behind it (not beside it, nor diagonally behind it), and pushing it along the closed corridor never opens
    # a side. The deletion rule calls it solvable.
    scene = corridor(box(2.5, 0.0, size=0.5), width=1.4)
    assert shortest_path(scene, classes, max_push_force=70.0, keep_out=True) is not None
    result = search_pushes(scene, classes)
    assert not result.solved and result.complete and result.states > 1
    # In a 1.5 m corridor the robot stands diagonally behind it, and a push off its faces opens the way.
    wider = corridor(box(2.5, 0.0, size=0.5), width=1.5)
    assert search_pushes(wider, classes).solved
    assert not search_pushes(wider, classes, PushSearchParams(off_face=False)).solved


def test_an_object_too_heavy_for_the_drive_stays(classes):
    scene = corridor(box(2.5, 0.0, yaw=math.pi / 4, mass=150.0))
    result = search_pushes(scene, classes)
    assert not result.solved and result.complete and result.states == 1


def test_a_push_never_drives_the_object_near_a_vase(classes):
    # A vase by the upper wall: pushing the turned box down leaves the robot only the vase's side (inside its
    # keep-out); pushing it up opens the lower side but brings the box within 0.15 m of the vase.
    vase = ObjectSpec("vase", "glass_vase", (0.2, 0.2, 0.4), 2.0, Pose2D(2.8, 0.68, 0.0))
    scene = corridor(box(2.5, 0.0, yaw=math.pi / 4), vase)
    faces_only = PushSearchParams(off_face=False)
    careless = search_pushes(scene, classes, dataclasses.replace(faces_only, fragile_clearance=0.0))
    assert careless.solved and careless.pushes[0].direction[1] > 0.5
    assert not search_pushes(scene, classes, faces_only).solved


def test_push_directions_are_face_normals_of_a_box_and_eight_for_round_objects():
    square = [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)]  # counter-clockwise
    dirs = push_directions(square)
    assert sorted((round(x), round(y)) for x, y in dirs) == [(-1, 0), (0, -1), (0, 1), (1, 0)]
    assert dirs[0] == pytest.approx((0.0, -1.0))  # pushing the top face moves the box down
    assert len(push_directions(square, off_face=True)) == 12 and push_directions(square, off_face=True)[:4] == dirs
    disc = [(math.cos(a * math.pi / 8), math.sin(a * math.pi / 8)) for a in range(16)]
    assert len(push_directions(disc)) == 8


@pytest.mark.parametrize(
    "field,value", [("robot_radius", 0.0), ("max_pushes", -1), ("push_lengths", ()), ("push_lengths", (0.5, -1.0))]
)
def test_bad_parameters_are_named(field, value):
    with pytest.raises(ValueError, match=field):
        PushSearchParams(**{field: value}).validate()


def test_the_report_scores_a_batch_on_both_kinds_of_solvable(tmp_path, classes):
    rows = [
        {"scenario": "random:81", "success": False, "baseline": "none"},
        {"scenario": "random:81", "success": True, "baseline": "lethal"},  # the baseline is not scored
    ]
    (tmp_path / "runs.json").write_text(json.dumps(rows))
    outcomes = solvability.batch_outcomes(str(tmp_path))
    assert outcomes == {"random:81": [False]}
    params = PushSearchParams()
    verdict = solvability.judge("random:81", classes, params, str(tmp_path))
    assert verdict.solvable and verdict.push_solvable and len(verdict.pushes) == 1
    assert (tmp_path / "random_81.png").stat().st_size > 10000
    text = solvability.report([verdict], {str(tmp_path): outcomes}, params)
    assert (
        "reached 0 / 1 (0 %, 95 % interval 0–79 %) of the runs on the rule's solvable scenarios, 0 / 1 (0 %, 95 % "
        "interval 0–79 %) on those with a witness" in text
    )
