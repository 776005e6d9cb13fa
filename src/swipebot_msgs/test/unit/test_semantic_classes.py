"""The Python semantic classes loader: shipped file, and clear errors naming the key."""

import os
import textwrap

import pytest
import yaml

from swipebot_msgs.semantic_classes import (
    SemanticClassesError,
    load_semantic_classes,
    parse_semantic_classes,
)

SHIPPED = os.path.join(os.path.dirname(__file__), "..", "..", "config", "semantic_classes.yaml")

BACKGROUND = {
    "id": 0,
    "name": "background",
    "movable": False,
    "fragile": False,
    "push_cost": {"base_s": 0.0, "per_m2_s": 0.0},
    "color": "#000000",
}


def box(**overrides):
    entry = {
        "id": 1,
        "name": "box",
        "movable": True,
        "fragile": False,
        "push_cost": {"base_s": 2.0, "per_m2_s": 10.0},
        "color": "#ff8000",
    }
    entry.update(overrides)
    return entry


def parse(*entries):
    return parse_semantic_classes({"classes": [BACKGROUND, *entries]}, "test.yaml")


def test_shipped_file_loads():
    classes = load_semantic_classes(SHIPPED)
    assert classes.names == ["background", "box", "trash_can", "food_trolley", "glass_vase"]
    assert classes.by_name("box").movable and not classes.by_name("box").fragile
    vase = classes.by_name("glass_vase")
    assert vase.fragile and not vase.movable and vase.keep_out_m > 0
    assert classes.by_name("food_trolley").lidar_transparent and not vase.lidar_transparent
    assert 0 < vase.max_size_m < classes.by_name("food_trolley").max_size_m
    assert classes.by_name("background").max_size_m == 0  # no limit
    assert classes.num_classes == 5
    assert classes.by_id(vase.id) is vase


def test_python_and_cpp_agree_on_the_default_path():
    from swipebot_msgs.semantic_classes import default_path

    assert os.path.samefile(default_path(), SHIPPED)


def test_push_cost_and_colour():
    classes = parse(box())
    crate = classes.by_id(1)
    assert crate.push_cost.seconds(0.25) == pytest.approx(4.5)
    assert crate.push_cost.seconds(-1) == pytest.approx(2.0)
    assert crate.color == (255, 128, 0)
    assert crate.color_hex == "#ff8000"
    assert classes.palette()[1] == (255, 128, 0)


@pytest.mark.parametrize(
    "entry, message",
    [
        (box(id=0), "classes[1].id: duplicate id 0"),
        (box(name="background"), "classes[1].name: duplicate name"),
        (box(color="red"), 'classes[1].color: expected "#rrggbb"'),
        (box(color="#12345"), 'classes[1].color: expected "#rrggbb"'),
        (box(color=[1, 2, 3]), 'classes[1].color: expected "#rrggbb"'),
        (box(movable="yes"), "classes[1].movable: expected true or false"),
        (box(id=255), "classes[1].id: expected an integer 0..254"),
        (box(id=True), "classes[1].id: expected an integer 0..254"),
        (box(name="Box"), "classes[1].name: expected a lower_snake_case string"),
        (box(push_cost={"base_s": -1, "per_m2_s": 0}), "classes[1].push_cost.base_s: expected a number >= 0"),
        (box(push_cost={"base_s": 1}), "classes[1].push_cost.per_m2_s: missing required key"),
        (box(push_cost={"base_s": 1, "per_m2_s": 1, "x": 1}), "classes[1].push_cost.x: unknown key"),
        (box(colour="#ffffff"), "classes[1].colour: unknown key"),
        (box(fragile=True), "classes[1].fragile: a fragile class cannot be movable"),
        (box(keep_out_m=-0.1), "classes[1].keep_out_m: expected a number >= 0"),
        (box(lidar_transparent=1), "classes[1].lidar_transparent: expected true or false"),
        (box(max_size_m=-1), "classes[1].max_size_m: expected a number >= 0"),
        (box(max_size_m="1 m"), "classes[1].max_size_m: expected a number >= 0"),
    ],
)
def test_errors_name_the_key(entry, message):
    with pytest.raises(SemanticClassesError) as err:
        parse(entry)
    assert message in str(err.value)
    assert str(err.value).startswith("test.yaml: ")


def test_missing_field_names_the_key():
    entry = box()
    del entry["fragile"]
    with pytest.raises(SemanticClassesError, match=r"classes\[1\]\.fragile: missing required key"):
        parse(entry)


def test_structural_errors():
    with pytest.raises(SemanticClassesError, match="classes: missing required top-level key"):
        parse_semantic_classes({}, "x.yaml")
    with pytest.raises(SemanticClassesError, match="classes: expected a non-empty list"):
        parse_semantic_classes({"classes": []}, "x.yaml")
    with pytest.raises(SemanticClassesError, match=r"id 0 \(background\) is required"):
        parse_semantic_classes({"classes": [box()]}, "x.yaml")
    with pytest.raises(SemanticClassesError, match="extra: unknown top-level key"):
        parse_semantic_classes({"classes": [BACKGROUND], "extra": 1}, "x.yaml")


def test_file_errors(tmp_path):
    broken = tmp_path / "broken.yaml"
    broken.write_text("classes: [")
    with pytest.raises(SemanticClassesError, match="invalid YAML"):
        load_semantic_classes(str(broken))
    with pytest.raises(SemanticClassesError, match="cannot read"):
        load_semantic_classes(str(tmp_path / "missing.yaml"))
    good = tmp_path / "good.yaml"
    good.write_text(textwrap.dedent(yaml.safe_dump({"classes": [BACKGROUND, box()]})))
    assert len(load_semantic_classes(str(good))) == 2
