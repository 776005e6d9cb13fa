"""Rendering: pinhole camera matching pybullet's TinyRenderer, depth, labels, procedural appearance
(ROS-free).

Camera contract: ``render`` returns rgb (uint8 HxWx3), metric depth (float32 HxW, metres along the
optical axis as a RealSense reports it, 0 = no return beyond ``far``) and labels (uint8 HxW class
ids). ``intrinsics`` gives fx, fy, cx, cy such that back-projecting pixel (u, v) with depth z,
``X = (u - cx) z / fx, Y = (v - cy) z / fy``, lands on the rendered 3D point in the optical frame
(z forward, x right, y down). TinyRenderer samples pixel (u, v) half a pixel off its centre, which
puts the principal point at (W/2, H/2 - 1) rather than ((W-1)/2, (H-1)/2); the unit test
test_camera.py checks it at 640x480 and 320x240.

Textures: pybullet's ``loadTexture`` caches by file name and ``resetSimulation`` never frees
textures, so the appearance uses one fixed, small bank of generated texture files (deterministic
content per name, written once per machine) loaded once per physics client, tinted by random colours.
"""

from __future__ import annotations

import colorsys
import math
import os
import struct
import tempfile

import numpy as np
import pybullet as pb

TEXTURE_VERSION = 1
TEXTURE_SIZE = 64
TEXTURE_NAMES = tuple(
    "%s_%d" % (pattern, i)
    for pattern in ("cardboard", "noise", "stripes", "checker", "speckle", "planks")
    for i in range(3)
)


def intrinsics(width: int, height: int, fov_y_deg: float) -> tuple[float, float, float, float]:
    """fx, fy, cx, cy in pixels of a TinyRenderer image rendered with ``projection_matrix``."""
    fy = 0.5 * height / math.tan(math.radians(fov_y_deg) / 2)
    return fy, fy, 0.5 * width, 0.5 * height - 1.0


def projection_matrix(width: int, height: int, fov_y_deg: float, near: float, far: float):
    return pb.computeProjectionMatrixFOV(fov_y_deg, width / height, near, far)


def view_matrix_from_optical(position, rotation: np.ndarray):
    """View matrix of an optical frame (z forward, x right, y down) at position with 3x3 rotation."""
    eye = np.asarray(position, dtype=float)
    return pb.computeViewMatrix(eye.tolist(), (eye + rotation[:, 2]).tolist(), (-rotation[:, 1]).tolist())


def optical_rotation_look_at(eye, target, up=(0.0, 0.0, 1.0)) -> np.ndarray:
    """Rotation (columns x right, y down, z forward) of a camera at eye looking at target."""
    z = np.asarray(target, float) - np.asarray(eye, float)
    z /= np.linalg.norm(z)
    x = np.cross(z, np.asarray(up, float))
    if np.linalg.norm(x) < 1e-9:  # looking straight along up: pick any right vector
        x = np.cross(z, (1.0, 0.0, 0.0))
    x /= np.linalg.norm(x)
    return np.stack([x, np.cross(z, x), z], axis=1)


def render(client: int, view, proj, width: int, height: int, near: float, far: float, label_lut: np.ndarray):
    """rgb, metric depth and labels of the scene. label_lut maps body id + 1 -> class id (index 0 is
    "no body")."""
    _w, _h, rgba, zbuf, seg = pb.getCameraImage(
        width, height, view, proj, renderer=pb.ER_TINY_RENDERER, shadow=0, physicsClientId=client
    )
    rgb = np.ascontiguousarray(np.reshape(np.asarray(rgba, dtype=np.uint8), (height, width, 4))[:, :, :3])
    d = np.reshape(np.asarray(zbuf, dtype=np.float32), (height, width))
    depth = (far * near / (far - (far - near) * d)).astype(np.float32)
    depth[d >= 1.0 - 1e-7] = 0.0  # nothing before the far plane: no return
    seg = np.reshape(np.asarray(seg, dtype=np.int32), (height, width))  # body id, -1 = nothing
    labels = label_lut.take(seg + 1, mode="clip")
    return rgb, depth, labels


def depth_mm(depth_m: np.ndarray) -> np.ndarray:
    """Metres (0 = no return) -> uint16 millimetres (0 = no return), as the RealSense driver publishes."""
    return np.clip(np.round(depth_m * 1000.0), 0, 65535).astype(np.uint16)


# ---------------------------------------------------------------------------------------------
# Procedural textures


def _value_noise(rng: np.random.Generator, cells: int) -> np.ndarray:
    """Smooth noise in [0, 1] of TEXTURE_SIZE^2, periodic, from a cells x cells lattice."""
    lattice = rng.random((cells, cells))
    t = np.arange(TEXTURE_SIZE) * cells / TEXTURE_SIZE
    i0 = np.floor(t).astype(int)
    f = t - i0
    f = f * f * (3 - 2 * f)
    i1 = (i0 + 1) % cells
    rows = lattice[i0][:, i0] * (1 - f)[None, :] + lattice[i0][:, i1] * f[None, :]
    rows2 = lattice[i1][:, i0] * (1 - f)[None, :] + lattice[i1][:, i1] * f[None, :]
    return rows * (1 - f)[:, None] + rows2 * f[:, None]


def texture_image(name: str) -> np.ndarray:
    """The grey-level pattern of a bank texture (uint8 HxWx3, bright: a colour tint multiplies it)."""
    pattern, index = name.rsplit("_", 1)
    seed = TEXTURE_NAMES.index(name) + 1000 * TEXTURE_VERSION
    rng = np.random.default_rng(seed)
    k = int(index)
    yy, xx = np.mgrid[0:TEXTURE_SIZE, 0:TEXTURE_SIZE].astype(float)
    if pattern == "cardboard":  # corrugation lines + fibre noise
        g = 0.85 + 0.07 * np.sin(2 * math.pi * yy / (3 + k)) + 0.08 * (_value_noise(rng, 16) - 0.5)
    elif pattern == "noise":
        g = 0.65 + 0.35 * _value_noise(rng, 4 * (k + 1))
    elif pattern == "stripes":
        g = 0.7 + 0.3 * (((xx + yy) // (4 * (k + 1))) % 2)
    elif pattern == "checker":
        g = 0.7 + 0.3 * (((xx // (8 * (k + 1))) + (yy // (8 * (k + 1)))) % 2)
    elif pattern == "speckle":
        g = 0.8 + 0.2 * _value_noise(rng, 8) - 0.3 * (rng.random((TEXTURE_SIZE, TEXTURE_SIZE)) < 0.04 * (k + 1))
    elif pattern == "planks":
        g = 0.75 + 0.15 * np.sin(xx / (2 + k) + 3 * _value_noise(rng, 4)) + 0.1 * ((xx % 16) > 0)
    else:
        raise ValueError(name)
    g = np.clip(g, 0.0, 1.0)
    return np.repeat((255 * g).astype(np.uint8)[:, :, None], 3, axis=2)


def _write_tga(path: str, image: np.ndarray) -> None:
    h, w, _ = image.shape
    header = struct.pack("<BBBHHBHHHHBB", 0, 0, 2, 0, 0, 0, 0, 0, w, h, 24, 0x20)  # uncompressed, top-left origin
    tmp = "%s.%d.tmp" % (path, os.getpid())
    with open(tmp, "wb") as f:
        f.write(header)
        f.write(np.ascontiguousarray(image[:, :, ::-1]).tobytes())
    os.replace(tmp, path)  # atomic: concurrent processes never read a half-written file


def texture_dir() -> str:
    """Where the bank's files live: one directory per user and bank version, reused by every run."""
    path = os.path.join(tempfile.gettempdir(), "swipebot_sim_textures_%d_v%d" % (os.getuid(), TEXTURE_VERSION))
    os.makedirs(path, exist_ok=True)
    return path


class TextureBank:
    """The fixed texture bank of one physics client (each file loaded exactly once)."""

    def __init__(self, client: int):
        self.client = client
        self.ids: dict[str, int] = {}
        directory = texture_dir()
        for name in TEXTURE_NAMES:
            path = os.path.join(directory, name + ".tga")
            if not os.path.exists(path):
                _write_tga(path, texture_image(name))
            tex = pb.loadTexture(path, physicsClientId=client)
            if tex >= 0:
                self.ids[name] = tex


# ---------------------------------------------------------------------------------------------
# Appearance: per visual role a colour distribution and the textures it may wear.


def _hsv(rng, h, s, v, alpha=1.0):
    r, g, b = colorsys.hsv_to_rgb(float(rng.uniform(*h)) % 1.0, float(rng.uniform(*s)), float(rng.uniform(*v)))
    return [r, g, b, alpha]


_ANY = ("noise", "stripes", "checker", "speckle", "planks")


def role_appearance(role: str, rng: np.random.Generator):
    """(rgba, texture pattern or None) of one visual role."""
    if role == "body":  # box cardboard (tan/brown, sometimes white or grey) or trash can
        return _hsv(rng, (0.06, 0.12), (0.3, 0.7), (0.45, 0.9)), "cardboard"
    if role == "tape":
        return _hsv(rng, (0.0, 1.0), (0.0, 0.4), (0.6, 1.0)), None
    if role == "can":
        return _hsv(rng, (0.0, 1.0), (0.2, 0.9), (0.15, 0.8)), rng.choice(["noise", None])
    if role in ("rim", "lid"):
        return _hsv(rng, (0.0, 1.0), (0.0, 0.8), (0.1, 0.6)), None
    if role == "frame":  # metal tube
        return _hsv(rng, (0.5, 0.7), (0.0, 0.25), (0.5, 0.9)), None
    if role == "tray":
        return _hsv(rng, (0.0, 1.0), (0.0, 0.5), (0.5, 1.0)), rng.choice(["noise", "checker", None])
    if role == "wheel":
        return _hsv(rng, (0.0, 1.0), (0.0, 0.2), (0.05, 0.3)), None
    if role == "glass":  # pale, bluish/greenish, see-through-looking
        return _hsv(rng, (0.4, 0.65), (0.05, 0.35), (0.75, 1.0), float(rng.uniform(0.35, 0.6))), None
    if role == "lip":
        return _hsv(rng, (0.4, 0.65), (0.05, 0.3), (0.8, 1.0), float(rng.uniform(0.5, 0.8))), None
    if role == "drum":
        return _hsv(rng, (0.0, 1.0), (0.5, 1.0), (0.3, 0.9)), rng.choice(["noise", None])
    if role == "rib":
        return _hsv(rng, (0.0, 1.0), (0.3, 1.0), (0.2, 0.7)), None
    if role == "wall":
        return _hsv(rng, (0.0, 1.0), (0.0, 0.35), (0.55, 1.0)), rng.choice(_ANY + (None,))
    if role == "floor":
        return _hsv(rng, (0.0, 1.0), (0.0, 0.3), (0.3, 0.85)), rng.choice(("speckle", "checker", "planks", "noise"))
    raise ValueError("unknown visual role %r" % role)


def apply_appearance(
    client: int, body, rng: np.random.Generator, bank: TextureBank, chosen: dict | None = None
) -> None:
    """Random colours/textures for every visual sub-shape of a models.Body. Sub-shapes of the same
    role share one draw; pass the same chosen dict to share draws across bodies (the floor's rows)."""
    chosen = {} if chosen is None else chosen
    for index, role in enumerate(body.roles):
        if role not in chosen:
            rgba, pattern = role_appearance(role, rng)
            tex = -1
            if pattern is not None:
                name = "%s_%d" % (pattern, int(rng.integers(0, 3)))
                tex = bank.ids.get(name, -1)
            chosen[role] = (rgba, tex)
        rgba, tex = chosen[role]
        pb.changeVisualShape(
            body.body_id, -1, shapeIndex=index, rgbaColor=rgba, textureUniqueId=tex, physicsClientId=client
        )
