"""Scenario schema validation, shipped scenarios and the generators."""

import math

import pytest

from swipebot_sim.scenario import (
    OBJECT_KINDS,
    ScenarioError,
    load_scenario,
    parse_scenario,
    random_scenario,
    shipped_scenarios,
    single_object_scenario,
)

GOOD = """\
name: t
robot_start: {x: 0.0, y: 0.0}
goal: {x: 5.0, y: 0.0, yaw: 0.0}
corridor: {length: 8.0, width: 2.2}
objects:
  - name: b
    class: box
    size: [0.5, 0.5, 0.4]
    mass: 3.0
    pose: {x: 2.0, y: 0.0, yaw: 0.0}
"""


def test_good_scenario_parses():
    sc = parse_scenario(GOOD, "t.yaml")
    assert sc.objects[0].kind == "box" and sc.objects[0].friction == 0.5
    assert len(sc.all_walls()) == 4


@pytest.mark.parametrize(
    "old, new, expected",
    [
        ("    mass: 3.0", "    mass: 3.0\n    colour: red", "t.yaml:10: objects[0].colour: unknown key"),
        ("    mass: 3.0", "    mass: heavy", "t.yaml:9: objects[0].mass: expected a number > 0, got 'heavy'"),
        ("    mass: 3.0", "    mass: -1", "t.yaml:9: objects[0].mass: expected a number > 0"),
        ("    class: box", "    class: sofa", "t.yaml:7: objects[0].class: unknown object class 'sofa'"),
        ("size: [0.5, 0.5, 0.4]", "size: [0.5, 0.5]", "t.yaml:8: objects[0].size: expected a list of 3"),
        ("{length: 8.0, width: 2.2}", "{length: 8.0, width: true}", "t.yaml:4: corridor.width: expected a number"),
        ("goal: {x: 5.0, y: 0.0, yaw: 0.0}", "goal: {x: 5.0, yaw: 0.0}", "t.yaml:3: goal.y: missing required key"),
        ("name: t\n", "name: t\nspeed: 3\n", "t.yaml:2: speed: unknown key"),
    ],
)
def test_malformed_scenario_names_file_line_and_key(old, new, expected):
    assert old in GOOD
    with pytest.raises(ScenarioError) as info:
        parse_scenario(GOOD.replace(old, new), "t.yaml")
    assert str(info.value).startswith(expected), str(info.value)


def test_malformed_file_on_disk(tmp_path):
    path = tmp_path / "bad.yaml"
    path.write_text(GOOD.replace("    mass: 3.0", "    mass: 3.0\n    weight: 2"))
    with pytest.raises(ScenarioError, match=r"bad\.yaml:10: objects\[0\]\.weight: unknown key"):
        load_scenario(str(path))
    with pytest.raises(ScenarioError, match="no such shipped scenario"):
        load_scenario("no_such_scenario")


def test_shipped_scenarios_load_and_are_sane():
    names = shipped_scenarios()
    for required in ("paper_1", "paper_2", "heavy_box", "vase_block", "vase_behind_box", "impassable"):
        assert required in names
    for name in names:
        sc = load_scenario(name)
        assert sc.name == name
        half = sc.corridor.width / 2
        for obj in sc.objects:  # inside the corridor, standing clear of the walls
            for x, y in obj.footprint():
                assert abs(y) < half and sc.corridor.x_start < x < sc.corridor.x_start + sc.corridor.length
        assert 4.0 <= sc.goal.x - sc.robot_start.x <= 7.0


def test_random_scenario_is_deterministic_and_clear():
    assert random_scenario(7) == random_scenario(7)
    assert random_scenario(7) != random_scenario(8)
    for seed in range(10):
        sc = random_scenario(seed)
        assert 3 <= len(sc.objects) <= 7 and sc == load_scenario("random:%d" % seed)
        for obj in sc.objects:
            for p in (sc.robot_start, sc.goal):
                assert math.hypot(obj.pose.x - p.x, obj.pose.y - p.y) > obj.radius + 0.5


def test_single_object_scenario():
    for kind in OBJECT_KINDS:
        sc = single_object_scenario(kind, seed=5)
        assert [o.kind for o in sc.objects] == [kind] and sc.corridor is None
    with pytest.raises(ScenarioError, match="unknown object class"):
        single_object_scenario("sofa", 1)
