"""Scenarios: corridor geometry, objects, robot start and goal (ROS-free).

A scenario is a YAML file validated strictly against the schema documented in the package README
(and in ``SCHEMA`` below): an unknown key, a missing key or a wrong type raises
:class:`ScenarioError` whose message names the file, the line and the key path, e.g.
``paper_1.yaml:12: objects[0].mass: expected a number > 0, got 'heavy'``.

All poses are in the map frame (= the simulator's world frame): x, y in metres, yaw in radians.
``size`` is ``[length_x, width_y, height_z]`` in metres in the object's own frame; for the round
classes (trash_can, glass_vase, oil_barrel) length_x = width_y = the diameter.
"""

from __future__ import annotations

import dataclasses
import math
import os

import numpy as np
import yaml

from .paths import data_path

OBJECT_KINDS = ("box", "trash_can", "food_trolley", "glass_vase", "oil_barrel")
"""Object models the simulator can build. The label of a kind is the semantic class of the same
name (semantic_classes.yaml); a kind without a class (oil_barrel) is unclassified: label 0."""

ROUND_KINDS = ("trash_can", "glass_vase", "oil_barrel")

SCENARIO_DIR = data_path("scenarios")


class ScenarioError(ValueError):
    """A scenario is malformed; the message names the file, the line and the key."""


@dataclasses.dataclass(frozen=True)
class Pose2D:
    x: float = 0.0
    y: float = 0.0
    yaw: float = 0.0


@dataclasses.dataclass(frozen=True)
class Corridor:
    """A straight corridor along +x: side walls at y = ±width/2 from x_start to x_start + length,
    closed at both ends when closed_ends."""

    length: float
    width: float
    x_start: float = -1.0
    wall_height: float = 0.8
    wall_thickness: float = 0.1
    closed_ends: bool = True


@dataclasses.dataclass(frozen=True)
class Wall:
    """A wall segment centred at (x, y), its length along yaw. Walls are static and labelled 0."""

    x: float
    y: float
    length: float
    yaw: float = 0.0
    thickness: float = 0.1
    height: float = 0.8


@dataclasses.dataclass(frozen=True)
class ObjectSpec:
    name: str
    kind: str  # one of OBJECT_KINDS (YAML key "class")
    size: tuple[float, float, float]
    mass: float  # kg
    pose: Pose2D
    friction: float = 0.5  # Coulomb coefficient against the floor (the floor's own is 1.0)

    def footprint(self) -> list[tuple[float, float]]:
        """The true footprint polygon in the map frame, counter-clockwise (16-gon for round kinds)."""
        c, s = math.cos(self.pose.yaw), math.sin(self.pose.yaw)
        if self.kind in ROUND_KINDS:
            r = 0.5 * self.size[0]
            local = [(r * math.cos(2 * math.pi * i / 16), r * math.sin(2 * math.pi * i / 16)) for i in range(16)]
        else:
            hx, hy = 0.5 * self.size[0], 0.5 * self.size[1]
            local = [(hx, hy), (-hx, hy), (-hx, -hy), (hx, -hy)]
        return [(self.pose.x + c * u - s * v, self.pose.y + s * u + c * v) for u, v in local]

    @property
    def radius(self) -> float:
        """Radius of the bounding circle of the footprint."""
        return 0.5 * math.hypot(self.size[0], self.size[1]) if self.kind not in ROUND_KINDS else 0.5 * self.size[0]


@dataclasses.dataclass(frozen=True)
class Scenario:
    name: str
    robot_start: Pose2D
    goal: Pose2D
    objects: tuple[ObjectSpec, ...] = ()
    corridor: Corridor | None = None
    walls: tuple[Wall, ...] = ()
    description: str = ""
    source: str = "<memory>"

    def all_walls(self) -> list[Wall]:
        """The corridor's walls followed by the extra walls."""
        walls: list[Wall] = []
        c = self.corridor
        if c is not None:
            xm = c.x_start + 0.5 * c.length
            half = 0.5 * (c.width + c.wall_thickness)
            for side in (1.0, -1.0):
                walls.append(
                    Wall(xm, side * half, c.length + 2 * c.wall_thickness, 0.0, c.wall_thickness, c.wall_height)
                )
            if c.closed_ends:
                for x in (c.x_start - 0.5 * c.wall_thickness, c.x_start + c.length + 0.5 * c.wall_thickness):
                    walls.append(Wall(x, 0.0, c.width, math.pi / 2, c.wall_thickness, c.wall_height))
        walls.extend(self.walls)
        return walls

    def extent(self, margin: float = 2.0) -> tuple[float, float, float, float]:
        """(x_min, x_max, y_min, y_max) covering everything plus margin: the floor's size."""
        xs = [self.robot_start.x, self.goal.x]
        ys = [self.robot_start.y, self.goal.y]
        for o in self.objects:
            xs += [o.pose.x - o.radius, o.pose.x + o.radius]
            ys += [o.pose.y - o.radius, o.pose.y + o.radius]
        for w in self.all_walls():
            r = 0.5 * w.length + w.thickness
            xs += [w.x - r, w.x + r]
            ys += [w.y - r, w.y + r]
        return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


# ---------------------------------------------------------------------------------------------
# Schema: key -> (type, required, default). Types: "number", "positive", "nonneg", "string",
# "bool", "pose", "size", "corridor", "walls", "objects", "kind".
SCHEMA = {
    "scenario": {
        "name": ("string", True, None),
        "description": ("string", False, ""),
        "corridor": ("corridor", False, None),
        "walls": ("walls", False, ()),
        "robot_start": ("pose", True, None),
        "goal": ("pose", True, None),
        "objects": ("objects", False, ()),
    },
    "corridor": {
        "length": ("positive", True, None),
        "width": ("positive", True, None),
        "x_start": ("number", False, -1.0),
        "wall_height": ("positive", False, 0.8),
        "wall_thickness": ("positive", False, 0.1),
        "closed_ends": ("bool", False, True),
    },
    "wall": {
        "x": ("number", True, None),
        "y": ("number", True, None),
        "length": ("positive", True, None),
        "yaw": ("number", False, 0.0),
        "thickness": ("positive", False, 0.1),
        "height": ("positive", False, 0.8),
    },
    "pose": {"x": ("number", True, None), "y": ("number", True, None), "yaw": ("number", False, 0.0)},
    "object": {
        "name": ("string", True, None),
        "class": ("kind", True, None),
        "size": ("size", True, None),
        "mass": ("positive", True, None),
        "friction": ("nonneg", False, 0.5),
        "pose": ("pose", True, None),
    },
}


class _Checker:
    """Walks a composed YAML node tree (which keeps line marks) and builds the dataclasses."""

    def __init__(self, source: str):
        self.source = source
        self._loader = yaml.SafeLoader("")  # constructs scalars; one per document (it caches nodes)

    def fail(self, node, key: str, what: str) -> ScenarioError:
        line = node.start_mark.line + 1 if node is not None else 0
        return ScenarioError("%s:%d: %s: %s" % (self.source, line, key or "<top level>", what))

    def scalar(self, node):
        return self._loader.construct_object(node, deep=True)

    def mapping(self, node, key: str, schema_name: str) -> dict:
        if not isinstance(node, yaml.MappingNode):
            raise self.fail(node, key, "expected a mapping, got %s" % self.describe(node))
        schema = SCHEMA[schema_name]
        out = {}
        seen = {}
        for knode, vnode in node.value:
            name = self.scalar(knode)
            full = "%s.%s" % (key, name) if key else str(name)
            if name not in schema:
                raise self.fail(knode, full, "unknown key (allowed: %s)" % ", ".join(schema))
            if name in seen:
                raise self.fail(knode, full, "duplicate key")
            seen[name] = knode
            out[name] = self.value(vnode, full, schema[name][0])
        for name, (_type, required, default) in schema.items():
            if name not in out:
                if required:
                    raise self.fail(node, "%s.%s" % (key, name) if key else name, "missing required key")
                out[name] = default
        return out

    def describe(self, node) -> str:
        if isinstance(node, yaml.ScalarNode):
            return repr(self.scalar(node))
        return "a mapping" if isinstance(node, yaml.MappingNode) else "a list"

    def number(self, node, key: str, what: str, ok) -> float:
        value = self.scalar(node) if isinstance(node, yaml.ScalarNode) else None
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or not ok(value):
            raise self.fail(node, key, "expected %s, got %s" % (what, self.describe(node)))
        return float(value)

    def value(self, node, key: str, kind: str):
        if kind == "number":
            return self.number(node, key, "a number", lambda v: True)
        if kind == "positive":
            return self.number(node, key, "a number > 0", lambda v: v > 0)
        if kind == "nonneg":
            return self.number(node, key, "a number >= 0", lambda v: v >= 0)
        if kind in ("string", "kind"):
            value = self.scalar(node) if isinstance(node, yaml.ScalarNode) else None
            if not isinstance(value, str) or not value:
                raise self.fail(node, key, "expected a non-empty string, got %s" % self.describe(node))
            if kind == "kind" and value not in OBJECT_KINDS:
                raise self.fail(node, key, "unknown object class %r (allowed: %s)" % (value, ", ".join(OBJECT_KINDS)))
            return value
        if kind == "bool":
            value = self.scalar(node) if isinstance(node, yaml.ScalarNode) else None
            if not isinstance(value, bool):
                raise self.fail(node, key, "expected true or false, got %s" % self.describe(node))
            return value
        if kind == "pose":
            return Pose2D(**self.mapping(node, key, "pose"))
        if kind == "corridor":
            return Corridor(**self.mapping(node, key, "corridor"))
        if kind == "size":
            if not isinstance(node, yaml.SequenceNode) or len(node.value) != 3:
                raise self.fail(node, key, "expected a list of 3 numbers > 0 [x, y, z], got %s" % self.describe(node))
            return tuple(
                self.number(n, "%s[%d]" % (key, i), "a number > 0", lambda v: v > 0) for i, n in enumerate(node.value)
            )
        if kind in ("walls", "objects"):
            if not isinstance(node, yaml.SequenceNode):
                raise self.fail(node, key, "expected a list, got %s" % self.describe(node))
            items = []
            for i, item in enumerate(node.value):
                fields = self.mapping(item, "%s[%d]" % (key, i), "wall" if kind == "walls" else "object")
                if kind == "walls":
                    items.append(Wall(**fields))
                else:
                    fields["kind"] = fields.pop("class")
                    items.append((item, ObjectSpec(**fields)))
            return tuple(items)
        raise AssertionError(kind)

    def scenario(self, root) -> Scenario:
        if root is None:
            raise ScenarioError("%s:1: <top level>: empty document" % self.source)
        fields = self.mapping(root, "", "scenario")
        objects = fields["objects"]
        names = {}
        for i, (node, obj) in enumerate(objects):
            if obj.name in names:
                raise self.fail(
                    node,
                    "objects[%d].name" % i,
                    "duplicate object name %r (also objects[%d])" % (obj.name, names[obj.name]),
                )
            names[obj.name] = i
            if obj.kind in ROUND_KINDS and abs(obj.size[0] - obj.size[1]) > 1e-9:
                raise self.fail(
                    node, "objects[%d].size" % i, "a %s is round: size[0] (diameter) must equal size[1]" % obj.kind
                )
        fields["objects"] = tuple(obj for _node, obj in objects)
        return Scenario(source=self.source, **fields)


def parse_scenario(text: str, source: str = "<memory>") -> Scenario:
    """Validate YAML text and build the scenario."""
    try:
        root = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.YAMLError as exc:
        raise ScenarioError("%s: invalid YAML: %s" % (source, exc)) from exc
    return _Checker(source).scenario(root)


def shipped_scenarios() -> list[str]:
    """Names of the scenarios shipped in the package's scenarios/ directory."""
    return sorted(f[:-5] for f in os.listdir(SCENARIO_DIR) if f.endswith(".yaml"))


def load_scenario(name_or_path: str) -> Scenario:
    """A shipped scenario by name (``paper_1``), a path to a YAML file, or ``random:<seed>``."""
    if name_or_path.startswith("random:"):
        try:
            seed = int(name_or_path[len("random:") :])
        except ValueError:
            raise ScenarioError("%s: expected random:<integer seed>" % name_or_path) from None
        return random_scenario(seed)
    path = name_or_path
    if os.path.sep not in path and not path.endswith(".yaml"):
        path = os.path.join(SCENARIO_DIR, path + ".yaml")
        if not os.path.exists(path):
            raise ScenarioError(
                "%s: no such shipped scenario (shipped: %s)" % (name_or_path, ", ".join(shipped_scenarios()))
            )
    try:
        with open(path, encoding="utf-8") as stream:
            text = stream.read()
    except OSError as exc:
        raise ScenarioError("%s: cannot read: %s" % (path, exc.strerror)) from exc
    return parse_scenario(text, os.path.basename(path))


# ---------------------------------------------------------------------------------------------
# Generators

_SIZE_RANGES = {  # per kind: (length_x, width_y, height_z) ranges in metres; round kinds use x for both
    "box": ((0.3, 0.8), (0.3, 0.8), (0.3, 0.7)),
    "trash_can": ((0.35, 0.5), None, (0.5, 0.8)),
    "food_trolley": ((0.6, 0.9), (0.4, 0.55), (0.8, 1.0)),
    "glass_vase": ((0.12, 0.25), None, (0.35, 0.6)),
    "oil_barrel": ((0.56, 0.6), None, (0.85, 0.9)),
}
_MASS_RANGES = {
    "box": (2.0, 8.0),
    "trash_can": (3.0, 10.0),
    "food_trolley": (10.0, 20.0),
    "glass_vase": (2.0, 4.0),
    "oil_barrel": (150.0, 250.0),
}
_FRICTION = {
    "box": (0.35, 0.6),
    "trash_can": (0.4, 0.6),
    "food_trolley": (0.1, 0.2),
    "glass_vase": (0.5, 0.7),
    "oil_barrel": (0.5, 0.7),
}


def random_object(kind: str, rng: np.random.Generator, name: str, pose: Pose2D) -> ObjectSpec:
    """One object of a kind with size, mass and friction drawn from the kind's ranges."""
    sx, sy, sz = _SIZE_RANGES[kind]
    x = float(rng.uniform(*sx))
    y = x if sy is None else float(rng.uniform(*sy))
    mass = float(rng.uniform(*_MASS_RANGES[kind]))
    if kind == "box" and rng.random() < 0.2:
        mass = float(rng.uniform(80.0, 120.0))  # a loaded box: looks like the others, stalls a push
    return ObjectSpec(name, kind, (x, y, float(rng.uniform(*sz))), mass, pose, float(rng.uniform(*_FRICTION[kind])))


def random_scenario(seed: int) -> Scenario:
    """A random cluttered corridor, deterministic by seed: 3-7 objects of random classes between the
    robot start and the goal, none overlapping each other, the start or the goal."""
    rng = np.random.default_rng(seed)
    width = float(rng.uniform(2.0, 2.4))
    length = float(rng.uniform(8.0, 10.0))
    corridor = Corridor(length=length, width=width, x_start=-1.0)
    start = Pose2D(0.0, float(rng.uniform(-0.3, 0.3)), 0.0)
    goal = Pose2D(float(rng.uniform(4.5, 7.0)), float(rng.uniform(-0.5, 0.5)), 0.0)
    kinds = rng.choice(OBJECT_KINDS, size=int(rng.integers(3, 8)), p=[0.4, 0.2, 0.15, 0.1, 0.15])
    objects: list[ObjectSpec] = []
    for i, kind in enumerate(kinds):
        for _attempt in range(50):
            obj = random_object(str(kind), rng, "%s_%d" % (kind, i), Pose2D(0, 0, 0))
            half_w = 0.5 * width - obj.radius - 0.03
            if half_w <= 0:
                continue
            pose = Pose2D(
                float(rng.uniform(1.0, goal.x - 0.5)),
                float(rng.uniform(-half_w, half_w)),
                float(rng.uniform(-math.pi, math.pi)),
            )
            obj = dataclasses.replace(obj, pose=pose)
            clear_of_robot = all(math.hypot(pose.x - p.x, pose.y - p.y) > obj.radius + 0.6 for p in (start, goal))
            clear_of_objects = all(
                math.hypot(pose.x - o.pose.x, pose.y - o.pose.y) > obj.radius + o.radius + 0.05 for o in objects
            )
            if clear_of_robot and clear_of_objects:
                objects.append(obj)
                break
    return Scenario(
        "random_%d" % seed,
        start,
        goal,
        tuple(objects),
        corridor,
        (),
        "random cluttered corridor, seed %d" % seed,
        "random:%d" % seed,
    )


def single_object_scenario(kind: str, seed: int) -> Scenario:
    """One object of a kind (random size, colour is set by World.randomize_appearance) at the origin
    with a random yaw, no walls; the robot is parked 6 m away. For rendering cut-outs."""
    if kind not in OBJECT_KINDS:
        raise ScenarioError(
            "single_object_scenario: unknown object class %r (allowed: %s)" % (kind, ", ".join(OBJECT_KINDS))
        )
    rng = np.random.default_rng(seed)
    obj = random_object(kind, rng, kind, Pose2D(0.0, 0.0, float(rng.uniform(-math.pi, math.pi))))
    return Scenario(
        "single_%s_%d" % (kind, seed),
        Pose2D(-6.0, 0.0, 0.0),
        Pose2D(-5.0, 0.0, 0.0),
        (obj,),
        None,
        (),
        "single %s" % kind,
        "single:%s:%d" % (kind, seed),
    )
