"""Object, wall and floor models built in code (ROS-free).

Each builder creates one pybullet multibody in the given client and returns a :class:`Body`: its id
and the role of each visual sub-shape (what ``render.Appearance`` colours and textures). The body's
base frame is the centre of the object's bounding box; it stands on the floor (z = 0).

Visual identity per kind (the segmentation network must tell them apart by shape):
  box           cardboard cuboid with a tape strip over the top seam
  trash_can     cylinder with a wider rim and a lid
  food_trolley  open frame on four thin legs with small wheels and two trays, a push handle
  glass_vase    slender translucent body with a narrow neck and a flared lip
  oil_barrel    steel drum with two rolling ribs and a lid ring (unclassified: label 0)
"""

from __future__ import annotations

import dataclasses
import math

import pybullet as pb

from .scenario import ObjectSpec, Wall

_QX90 = pb.getQuaternionFromEuler((0.0, math.pi / 2, 0.0))  # turns a z-aligned cylinder onto x
_QY90 = pb.getQuaternionFromEuler((math.pi / 2, 0.0, 0.0))  # turns a z-aligned cylinder onto y
_Q0 = (0.0, 0.0, 0.0, 1.0)


@dataclasses.dataclass
class Body:
    body_id: int
    kind: str  # an object kind, "wall" or "floor"
    roles: list[str]  # visual role per visual sub-shape index


@dataclasses.dataclass
class _Part:
    """One primitive: shape is "box" (half extents), "cylinder" (radius, length along z) or "sphere"."""

    shape: str
    dims: tuple
    pos: tuple[float, float, float]
    role: str
    orn: tuple = _Q0
    collide: bool = True
    visual: bool = True


def _arrays(client: int, parts: list[_Part], collide: bool):
    kinds = {"box": pb.GEOM_BOX, "cylinder": pb.GEOM_CYLINDER, "sphere": pb.GEOM_SPHERE}
    chosen = [p for p in parts if (p.collide if collide else p.visual)]
    args = dict(
        shapeTypes=[kinds[p.shape] for p in chosen],
        halfExtents=[list(p.dims) if p.shape == "box" else [0, 0, 0] for p in chosen],
        radii=[p.dims[0] if p.shape != "box" else 0.0 for p in chosen],
        lengths=[p.dims[1] if p.shape == "cylinder" else 0.0 for p in chosen],
        physicsClientId=client,
    )
    positions = [list(p.pos) for p in chosen]
    orientations = [list(p.orn) for p in chosen]
    if collide:
        return pb.createCollisionShapeArray(
            collisionFramePositions=positions, collisionFrameOrientations=orientations, **args
        )
    return pb.createVisualShapeArray(visualFramePositions=positions, visualFrameOrientations=orientations, **args)


def _make(client: int, kind: str, parts: list[_Part], mass: float, pos, yaw: float, friction: float) -> Body:
    col = _arrays(client, parts, True)
    vis = _arrays(client, parts, False)
    orn = pb.getQuaternionFromEuler((0.0, 0.0, yaw))
    body = pb.createMultiBody(mass, col, vis, pos, orn, physicsClientId=client)
    pb.changeDynamics(
        body,
        -1,
        lateralFriction=friction,
        rollingFriction=0.0,
        spinningFriction=0.0,
        linearDamping=0.0,
        angularDamping=0.0,
        physicsClientId=client,
    )
    return Body(body, kind, [p.role for p in parts if p.visual])


def _box_parts(sx: float, sy: float, sz: float) -> list[_Part]:
    return [
        _Part("box", (sx / 2, sy / 2, sz / 2), (0, 0, 0), "body"),
        _Part("box", (sx / 2 + 0.002, min(0.04, sy / 6), 0.002), (0, 0, sz / 2 + 0.001), "tape", collide=False),
    ]


def _trash_can_parts(d: float, h: float) -> list[_Part]:
    r = d / 2
    return [
        _Part("cylinder", (0.92 * r, 0.9 * h), (0, 0, -0.05 * h), "can", collide=False),
        _Part("cylinder", (r, 0.05 * h), (0, 0, 0.4 * h), "rim", collide=False),
        _Part("cylinder", (0.95 * r, 0.06 * h), (0, 0, 0.47 * h), "lid", collide=False),
        _Part("sphere", (0.12 * r,), (0, 0, 0.5 * h), "lid", collide=False),
        _Part("cylinder", (r, h), (0, 0, 0), "can", visual=False),
    ]


def _trolley_parts(sx: float, sy: float, h: float) -> list[_Part]:
    wheel_r = 0.04
    leg_h = h - 2 * wheel_r - 0.08
    leg_z = -h / 2 + 2 * wheel_r + leg_h / 2
    ix, iy = sx / 2 - 0.03, sy / 2 - 0.03
    parts: list[_Part] = []
    for x in (ix, -ix):
        for y in (iy, -iy):
            parts.append(_Part("box", (0.012, 0.012, leg_h / 2), (x, y, leg_z), "frame"))
            parts.append(_Part("sphere", (wheel_r,), (x, y, -h / 2 + wheel_r), "wheel"))
    for z in (-h / 2 + 2 * wheel_r + 0.12, -h / 2 + 2 * wheel_r + leg_h):
        parts.append(_Part("box", (sx / 2, sy / 2, 0.012), (0, 0, z), "tray"))
    handle_z = h / 2 - 0.03
    parts.append(_Part("cylinder", (0.015, sy - 0.06), (-sx / 2 + 0.03, 0, handle_z), "frame", _QY90))
    for y in (iy, -iy):
        parts.append(
            _Part(
                "box",
                (0.012, 0.012, (handle_z - leg_z - leg_h / 2) / 2),
                (-ix, y, (handle_z + leg_z + leg_h / 2) / 2),
                "frame",
            )
        )
    return parts


def _vase_parts(d: float, h: float) -> list[_Part]:
    r = d / 2  # widest at the belly; narrow neck; flared lip
    return [
        _Part("cylinder", (0.8 * r, 0.05 * h), (0, 0, -0.475 * h), "glass", collide=False),
        _Part("cylinder", (r, 0.55 * h), (0, 0, -0.175 * h), "glass", collide=False),
        _Part("cylinder", (0.7 * r, 0.08 * h), (0, 0, 0.14 * h), "glass", collide=False),
        _Part("cylinder", (0.45 * r, 0.22 * h), (0, 0, 0.29 * h), "glass", collide=False),
        _Part("cylinder", (0.75 * r, 0.1 * h), (0, 0, 0.45 * h), "lip", collide=False),
        _Part("cylinder", (r, h), (0, 0, 0), "glass", visual=False),
    ]


def _barrel_parts(d: float, h: float) -> list[_Part]:
    r = d / 2
    return [
        _Part("cylinder", (0.97 * r, h), (0, 0, 0), "drum", collide=False),
        _Part("cylinder", (r, 0.03 * h), (0, 0, h / 6), "rib", collide=False),
        _Part("cylinder", (r, 0.03 * h), (0, 0, -h / 6), "rib", collide=False),
        _Part("cylinder", (r, 0.02 * h), (0, 0, 0.49 * h), "lid", collide=False),
        _Part("cylinder", (r, h), (0, 0, 0), "drum", visual=False),
    ]


def object_parts(spec: ObjectSpec) -> list[_Part]:
    sx, sy, sz = spec.size
    if spec.kind == "box":
        return _box_parts(sx, sy, sz)
    if spec.kind == "trash_can":
        return _trash_can_parts(sx, sz)
    if spec.kind == "food_trolley":
        return _trolley_parts(sx, sy, sz)
    if spec.kind == "glass_vase":
        return _vase_parts(sx, sz)
    if spec.kind == "oil_barrel":
        return _barrel_parts(sx, sz)
    raise ValueError("unknown object kind %r" % spec.kind)


def build_object(client: int, spec: ObjectSpec) -> Body:
    """The object standing on the floor at its pose, with its mass and floor friction."""
    return _make(
        client,
        spec.kind,
        object_parts(spec),
        spec.mass,
        (spec.pose.x, spec.pose.y, spec.size[2] / 2),
        spec.pose.yaw,
        spec.friction,
    )


def _tiles(length: float, tile: float) -> list[tuple[float, float]]:
    """(centre offset, half length) of the segments that split [-length/2, length/2] into tiles."""
    n = max(1, math.ceil(length / tile - 1e-9))
    half = length / n / 2
    return [(-length / 2 + (2 * i + 1) * half, half) for i in range(n)]


# TinyRenderer's cost grows with triangles that reach behind the camera: large walls and the floor
# are drawn as tiles of about this size. pybullet keeps at most MAX_VISUAL_SHAPES per visual array.
VISUAL_TILE_M = 1.0
MAX_VISUAL_SHAPES = 16


def build_wall(client: int, wall: Wall) -> Body:
    parts = [_Part("box", (wall.length / 2, wall.thickness / 2, wall.height / 2), (0, 0, 0), "wall", visual=False)]
    tile = max(VISUAL_TILE_M, wall.length / MAX_VISUAL_SHAPES)
    for x, half in _tiles(wall.length, tile):
        parts.append(_Part("box", (half, wall.thickness / 2, wall.height / 2), (x, 0, 0), "wall", collide=False))
    return _make(client, "wall", parts, 0.0, (wall.x, wall.y, wall.height / 2), wall.yaw, 0.5)


def build_floor(client: int, extent: tuple[float, float, float, float], friction: float = 1.0) -> list[Body]:
    """A static plane (collision, in the first body) and visible tiled slabs (top at z = 0) over the
    scenario's extent: one body per row of at most MAX_VISUAL_SHAPES tiles."""
    x0, x1, y0, y1 = extent
    tile = max(VISUAL_TILE_M, (x1 - x0) / MAX_VISUAL_SHAPES, (y1 - y0) / 24)  # at most 16 x 24 tiles
    bodies = []
    for y, hy in _tiles(y1 - y0, tile):
        parts = [
            _Part("box", (hx, hy, 0.005), (x, 0, -0.005), "floor", collide=False) for x, hx in _tiles(x1 - x0, tile)
        ]
        col = pb.createCollisionShape(pb.GEOM_PLANE, physicsClientId=client) if not bodies else -1
        vis = _arrays(client, parts, False)
        body = pb.createMultiBody(0.0, col, vis, ((x0 + x1) / 2, (y0 + y1) / 2 + y, 0.0), physicsClientId=client)
        pb.changeDynamics(body, -1, lateralFriction=friction, physicsClientId=client)
        bodies.append(Body(body, "floor", [p.role for p in parts]))
    return bodies
