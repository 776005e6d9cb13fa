"""Loader and validator for ``semantic_classes.yaml`` (ROS-free).

The file format is documented at the top of ``config/semantic_classes.yaml``.
Every error is a :class:`SemanticClassesError` whose message names the file and
the offending key, e.g. ``semantic_classes.yaml: classes[2].color: expected
"#rrggbb", got 'red'``.
"""

from __future__ import annotations

import dataclasses
import os
import re
from collections.abc import Iterator, Sequence
from typing import Any

import yaml

IGNORE_LABEL = 255
"""Label value reserved for "ignore" in training masks; no class may use it."""

_NAME_RE = re.compile(r"^[a-z][a-z0-9_]*$")
_COLOR_RE = re.compile(r"^#[0-9a-fA-F]{6}$")
_REQUIRED = ("id", "name", "movable", "fragile", "push_cost", "color")
_OPTIONAL = ("keep_out_m", "lidar_transparent", "max_size_m")
_PUSH_COST_KEYS = ("base_s", "per_m2_s")


class SemanticClassesError(ValueError):
    """A semantic classes file is malformed; the message names file and key."""


@dataclasses.dataclass(frozen=True)
class PushCostModel:
    """Seconds to push one object clear: ``base_s + per_m2_s * footprint area``."""

    base_s: float = 0.0
    per_m2_s: float = 0.0

    def seconds(self, footprint_area_m2: float) -> float:
        return self.base_s + self.per_m2_s * max(0.0, footprint_area_m2)


@dataclasses.dataclass(frozen=True)
class SemanticClass:
    id: int
    name: str
    movable: bool
    fragile: bool
    push_cost: PushCostModel
    color: tuple[int, int, int]
    keep_out_m: float = 0.0
    lidar_transparent: bool = False  # an open frame: LIDAR rays through it prove none of its cells free
    max_size_m: float = 0.0  # the longest extent an object of the class can have (0 = no limit)

    @property
    def color_hex(self) -> str:
        return "#%02x%02x%02x" % self.color


class SemanticClasses(Sequence[SemanticClass]):
    """The classes of one file, ordered by id, looked up by id or name."""

    def __init__(self, classes: list[SemanticClass], source: str = "<memory>"):
        self._classes = sorted(classes, key=lambda c: c.id)
        self._by_id = {c.id: c for c in self._classes}
        self._by_name = {c.name: c for c in self._classes}
        self.source = source

    def __getitem__(self, index):  # type: ignore[override]
        return self._classes[index]

    def __len__(self) -> int:
        return len(self._classes)

    def __iter__(self) -> Iterator[SemanticClass]:
        return iter(self._classes)

    def by_id(self, class_id: int) -> SemanticClass:
        try:
            return self._by_id[int(class_id)]
        except KeyError:
            raise KeyError("unknown class id %r in %s" % (class_id, self.source)) from None

    def by_name(self, name: str) -> SemanticClass:
        try:
            return self._by_name[name]
        except KeyError:
            raise KeyError("unknown class name %r in %s" % (name, self.source)) from None

    def get(self, class_id: int) -> SemanticClass | None:
        return self._by_id.get(int(class_id))

    @property
    def ids(self) -> list[int]:
        return [c.id for c in self._classes]

    @property
    def names(self) -> list[str]:
        return [c.name for c in self._classes]

    @property
    def num_classes(self) -> int:
        """Number of network outputs: highest id + 1 (ids need not be dense)."""
        return max(self._by_id) + 1

    def palette(self) -> list[tuple[int, int, int]]:
        """RGB colour per label value 0..255 (unused values black), for overlays."""
        table = [(0, 0, 0)] * 256
        for c in self._classes:
            table[c.id] = c.color
        return table


def _fail(source: str, key: str, what: str) -> SemanticClassesError:
    return SemanticClassesError("%s: %s: %s" % (source, key, what))


def _expect(source: str, key: str, value: Any, types: tuple, what: str) -> Any:
    # bool is an int subclass: reject it where a number is wanted, and vice versa.
    if isinstance(value, bool) and bool not in types:
        raise _fail(source, key, "expected %s, got %r" % (what, value))
    if not isinstance(value, types):
        raise _fail(source, key, "expected %s, got %r" % (what, value))
    return value


def _non_negative(source: str, key: str, value: Any) -> float:
    _expect(source, key, value, (int, float), "a number >= 0")
    if not value >= 0:  # also rejects NaN
        raise _fail(source, key, "expected a number >= 0, got %r" % value)
    return float(value)


def _parse_color(source: str, key: str, value: Any) -> tuple[int, int, int]:
    if not isinstance(value, str) or not _COLOR_RE.match(value):
        raise _fail(source, key, 'expected "#rrggbb", got %r' % (value,))
    return (int(value[1:3], 16), int(value[3:5], 16), int(value[5:7], 16))


def _parse_class(source: str, index: int, entry: Any) -> SemanticClass:
    prefix = "classes[%d]" % index
    if not isinstance(entry, dict):
        raise _fail(source, prefix, "expected a mapping, got %r" % (entry,))
    for key in entry:
        if key not in _REQUIRED and key not in _OPTIONAL:
            raise _fail(source, "%s.%s" % (prefix, key), "unknown key (allowed: %s)" % ", ".join(_REQUIRED + _OPTIONAL))
    for key in _REQUIRED:
        if key not in entry:
            raise _fail(source, "%s.%s" % (prefix, key), "missing required key")
    class_id = _expect(source, prefix + ".id", entry["id"], (int,), "an integer 0..254")
    if not 0 <= class_id < IGNORE_LABEL:
        raise _fail(source, prefix + ".id", "expected an integer 0..254, got %r" % class_id)
    name = _expect(source, prefix + ".name", entry["name"], (str,), "a lower_snake_case string")
    if not _NAME_RE.match(name):
        raise _fail(source, prefix + ".name", "expected a lower_snake_case string, got %r" % name)
    movable = _expect(source, prefix + ".movable", entry["movable"], (bool,), "true or false")
    fragile = _expect(source, prefix + ".fragile", entry["fragile"], (bool,), "true or false")
    if movable and fragile:
        raise _fail(source, prefix + ".fragile", "a fragile class cannot be movable (fragile objects are never pushed)")
    pc = entry["push_cost"]
    if not isinstance(pc, dict):
        raise _fail(source, prefix + ".push_cost", "expected a mapping with base_s and per_m2_s, got %r" % (pc,))
    for key in pc:
        if key not in _PUSH_COST_KEYS:
            raise _fail(source, "%s.push_cost.%s" % (prefix, key), "unknown key (allowed: base_s, per_m2_s)")
    values = {}
    for key in _PUSH_COST_KEYS:
        full = "%s.push_cost.%s" % (prefix, key)
        if key not in pc:
            raise _fail(source, full, "missing required key")
        values[key] = _non_negative(source, full, pc[key])
    keep_out = _non_negative(source, prefix + ".keep_out_m", entry.get("keep_out_m", 0.0))
    transparent = _expect(
        source, prefix + ".lidar_transparent", entry.get("lidar_transparent", False), (bool,), "true or false"
    )
    max_size = _non_negative(source, prefix + ".max_size_m", entry.get("max_size_m", 0.0))
    color = _parse_color(source, prefix + ".color", entry["color"])
    return SemanticClass(
        class_id, name, movable, fragile, PushCostModel(**values), color, keep_out, transparent, max_size
    )


def parse_semantic_classes(data: Any, source: str = "<memory>") -> SemanticClasses:
    """Validate an already-parsed YAML document and build the classes."""
    if not isinstance(data, dict) or "classes" not in data:
        raise _fail(source, "classes", "missing required top-level key")
    for key in data:
        if key != "classes":
            raise _fail(source, str(key), "unknown top-level key (allowed: classes)")
    entries = data["classes"]
    if not isinstance(entries, list) or not entries:
        raise _fail(source, "classes", "expected a non-empty list")
    classes: list[SemanticClass] = []
    seen_ids: dict[int, int] = {}
    seen_names: dict[str, int] = {}
    for index, entry in enumerate(entries):
        cls = _parse_class(source, index, entry)
        if cls.id in seen_ids:
            raise _fail(
                source, "classes[%d].id" % index, "duplicate id %d (also classes[%d])" % (cls.id, seen_ids[cls.id])
            )
        if cls.name in seen_names:
            raise _fail(
                source,
                "classes[%d].name" % index,
                "duplicate name %r (also classes[%d])" % (cls.name, seen_names[cls.name]),
            )
        seen_ids[cls.id] = index
        seen_names[cls.name] = index
        classes.append(cls)
    if 0 not in seen_ids:
        raise _fail(source, "classes", "id 0 (background) is required")
    if classes[seen_ids[0]].movable or classes[seen_ids[0]].fragile:
        raise _fail(source, "classes[%d]" % seen_ids[0], "id 0 is background: it cannot be movable or fragile")
    return SemanticClasses(classes, source)


def load_semantic_classes(path: str | None = None) -> SemanticClasses:
    """Load and validate a classes file; ``None`` loads the shipped default."""
    path = path or default_path()
    source = os.path.basename(path)
    try:
        with open(path, encoding="utf-8") as stream:
            data = yaml.safe_load(stream)
    except OSError as exc:
        raise SemanticClassesError("%s: cannot read: %s" % (path, exc.strerror)) from exc
    except yaml.YAMLError as exc:
        raise SemanticClassesError("%s: invalid YAML: %s" % (path, exc)) from exc
    return parse_semantic_classes(data, source)


def default_path() -> str:
    """The shipped ``config/semantic_classes.yaml`` of the swipebot_msgs package."""
    try:
        import rospkg  # not rospy: available without a master

        return os.path.join(rospkg.RosPack().get_path("swipebot_msgs"), "config", "semantic_classes.yaml")
    except Exception:  # rospkg missing or package not on ROS_PACKAGE_PATH
        here = os.path.dirname(os.path.abspath(__file__))
        return os.path.normpath(os.path.join(here, "..", "..", "config", "semantic_classes.yaml"))
