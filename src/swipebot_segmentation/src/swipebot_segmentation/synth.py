"""Synthetic training data, deterministic by seed (ROS-free).

Two generators, both written in the ``dataset`` layout:

* **composite** -- the paper's method: 1-7 RGBA cut-outs pasted per image at random positions,
  scales and rotations onto background images. Cut-outs are pasted far-to-near (small to large),
  so nearer ones occlude farther ones, and the label mask is exactly the visible part of each
  pasted (binarised) alpha. Cut-outs and backgrounds are folders (``<cutouts>/<class_name>/*.png``
  RGBA, ``<backgrounds>/*.{png,jpg}``), so users can bring real photos; by default they are
  rendered from the simulator (``render_cutouts``, ``render_backgrounds``) and saved in that same
  layout under the output folder.
* **scenes** -- renders from the robot's own camera in random corridors (``random_scenario``) with
  randomised appearance, the robot at random poses looking at objects: the distribution the robot
  sees, with exact labels and aligned depth (``render_scenes``).

The simulator (``swipebot_sim``, pybullet) is imported only by the render functions.
"""

from __future__ import annotations

import dataclasses
import glob
import math
import os

import cv2
import numpy as np
from tqdm import tqdm

SCENE_KINDS_SEEN = ("box", "trash_can", "food_trolley", "glass_vase")


@dataclasses.dataclass
class Cutout:
    rgba: np.ndarray  # uint8 (h, w, 4); alpha > 127 is the object (after warping: > 0.5)
    class_id: int


@dataclasses.dataclass
class CompositeParams:
    min_objects: int = 1
    max_objects: int = 7
    min_height_frac: float = 0.12  # pasted cut-out height as a fraction of the image height
    max_height_frac: float = 0.65
    max_rotation_deg: float = 15.0
    max_outside_frac: float = 0.3  # how far (fraction of its size) a cut-out may leave the image

    def validate(self) -> CompositeParams:
        if not 1 <= self.min_objects <= self.max_objects:
            raise ValueError("need 1 <= min_objects <= max_objects")
        if not 0 < self.min_height_frac <= self.max_height_frac:
            raise ValueError("need 0 < min_height_frac <= max_height_frac")
        return self


def paste(image: np.ndarray, labels: np.ndarray, cutout: Cutout, matrix: np.ndarray) -> np.ndarray:
    """Warp ``cutout`` by the 2x3 affine ``matrix`` and paste it over ``image`` / ``labels`` in place.

    Returns the boolean mask of the pasted pixels (its warped alpha > 127): those pixels now hold
    the cut-out's colour and class id.
    """
    h, w = labels.shape
    # Premultiplied alpha: the warped colour is an average of object pixels only, so edges never
    # take on the colour hidden under the cut-out's transparent pixels.
    alpha = cutout.rgba[:, :, 3].astype(np.float32) * np.float32(1.0 / 255.0)
    premult = np.dstack([cutout.rgba[:, :, :3].astype(np.float32) * alpha[:, :, None], alpha])
    warped = cv2.warpAffine(premult, matrix, (w, h), flags=cv2.INTER_LINEAR, borderMode=cv2.BORDER_CONSTANT)
    mask = warped[:, :, 3] > 0.5
    colour = warped[:, :, :3][mask] / warped[:, :, 3][mask][:, None]
    image[mask] = np.clip(np.rint(colour), 0, 255).astype(np.uint8)
    labels[mask] = cutout.class_id
    return mask


def placement(cutout_hw, image_hw, rng: np.random.Generator, params: CompositeParams) -> tuple[np.ndarray, float]:
    """A random similarity transform (scale, rotation, position) for one cut-out; returns (matrix, scale)."""
    ch, cw = cutout_hw
    h, w = image_hw
    target_h = rng.uniform(params.min_height_frac, params.max_height_frac) * h
    scale = target_h / ch
    angle = rng.uniform(-params.max_rotation_deg, params.max_rotation_deg)
    out = params.max_outside_frac
    half_w, half_h = 0.5 * cw * scale, 0.5 * ch * scale
    px = rng.uniform(half_w * (1 - 2 * out), w - half_w * (1 - 2 * out)) if w > half_w else w / 2
    py = rng.uniform(half_h * (1 - 2 * out), h - half_h * (1 - 2 * out)) if h > half_h else h / 2
    m = cv2.getRotationMatrix2D((cw / 2.0, ch / 2.0), angle, scale)
    m[0, 2] += px - cw / 2.0
    m[1, 2] += py - ch / 2.0
    return m, scale


def composite(
    background: np.ndarray,
    cutouts: list[Cutout],
    rng: np.random.Generator,
    params: CompositeParams | None = None,
    background_depth: np.ndarray | None = None,
):
    """One composite image: ``(rgb, labels, depth_m, instances)``.

    ``instances`` is an int32 map: 0 background, k = the k-th pasted cut-out (paste order) that is
    visible at the pixel. ``depth_m`` is the background's depth with 0 (unknown) under cut-outs.
    """
    params = (params or CompositeParams()).validate()
    if not cutouts:
        raise ValueError("no cut-outs to paste")
    image = np.ascontiguousarray(background[:, :, :3]).copy()
    labels = np.zeros(image.shape[:2], np.uint8)
    instances = np.zeros(image.shape[:2], np.int32)
    n = int(rng.integers(params.min_objects, params.max_objects + 1))
    chosen = [cutouts[int(i)] for i in rng.integers(0, len(cutouts), size=n)]
    placed = [(c, *placement(c.rgba.shape[:2], image.shape[:2], rng, params)) for c in chosen]
    placed.sort(key=lambda item: item[2] * item[0].rgba.shape[0])  # small (far) first, large (near) on top
    for k, (cut, matrix, _scale) in enumerate(placed, start=1):
        mask = paste(image, labels, cut, matrix)
        instances[mask] = k
    depth = np.zeros(labels.shape, np.float32) if background_depth is None else background_depth.astype(np.float32)
    depth = np.where(instances > 0, 0.0, depth).astype(np.float32)
    return image, labels, depth, instances


def cutout_from_render(rgb: np.ndarray, labels: np.ndarray, min_pixels: int = 150) -> Cutout | None:
    """The object of a single-object render as an RGBA cut-out (alpha = labels > 0), cropped to it.

    ``None`` when the object is too small or touches the image border (it would be cut off).
    """
    fg = labels > 0
    if fg.sum() < min_pixels:
        return None
    ys, xs = np.nonzero(fg)
    y0, y1, x0, x1 = ys.min(), ys.max() + 1, xs.min(), xs.max() + 1
    if y0 == 0 or x0 == 0 or y1 == labels.shape[0] or x1 == labels.shape[1]:
        return None
    rgba = np.dstack([rgb[y0:y1, x0:x1], np.where(fg[y0:y1, x0:x1], 255, 0).astype(np.uint8)])
    class_id = int(np.bincount(labels[fg]).argmax())
    return Cutout(np.ascontiguousarray(rgba), class_id)


def save_cutout(folder: str, class_name: str, index: int, cutout: Cutout) -> str:
    path = os.path.join(folder, class_name, "%05d.png" % index)
    os.makedirs(os.path.dirname(path), exist_ok=True)
    cv2.imwrite(path, cv2.cvtColor(cutout.rgba, cv2.COLOR_RGBA2BGRA))
    return path


def load_cutouts(folder: str, classes) -> list[Cutout]:
    """``<folder>/<class_name>/*.png`` RGBA images (alpha > 127 = object) of the named classes."""
    cutouts = []
    for c in classes:
        for path in sorted(glob.glob(os.path.join(folder, c.name, "*.png"))):
            img = cv2.imread(path, cv2.IMREAD_UNCHANGED)
            if img is None or img.ndim != 3 or img.shape[2] != 4:
                raise ValueError("%s: not an RGBA PNG (cut-outs need an alpha channel)" % path)
            cutouts.append(Cutout(cv2.cvtColor(img, cv2.COLOR_BGRA2RGBA), c.id))
    if not cutouts:
        raise ValueError("%s: no cut-outs found (expected <class_name>/*.png)" % folder)
    return cutouts


def load_backgrounds(folder: str, size: tuple[int, int]) -> list[np.ndarray]:
    """Every image of ``folder`` as RGB resized to ``size`` = (width, height)."""
    images = []
    for path in sorted(glob.glob(os.path.join(folder, "*"))):
        if not path.lower().endswith((".png", ".jpg", ".jpeg", ".bmp")):
            continue
        img = cv2.imread(path, cv2.IMREAD_COLOR)
        if img is None:
            raise ValueError("%s: unreadable image" % path)
        images.append(cv2.resize(cv2.cvtColor(img, cv2.COLOR_BGR2RGB), size, interpolation=cv2.INTER_AREA))
    if not images:
        raise ValueError("%s: no background images found" % folder)
    return images


# ---- rendering with the simulator (swipebot_sim) -------------------------------------------------


def _world(scenario, seed):
    from swipebot_sim.world import World, WorldParams

    return World(scenario, params=WorldParams(), seed=seed)


def render_cutouts(classes, per_class: int, seed: int, size=(320, 240), progress=True) -> list[tuple[str, Cutout]]:
    """``per_class`` cut-outs of every class that the simulator has objects of, from single-object
    scenes with random size, appearance and view (azimuth, elevation 5-50 deg, distance 1-3.5 m)."""
    from swipebot_sim.scenario import single_object_scenario

    out = []
    names = [c.name for c in classes if c.name in SCENE_KINDS_SEEN]
    bar = tqdm(total=per_class * len(names), desc="cut-outs", disable=not progress)
    for k, name in enumerate(names):
        made, attempt = 0, 0
        while made < per_class and attempt < 4 * per_class:
            s = seed * 100003 + k * 10007 + attempt
            attempt += 1
            rng = np.random.default_rng(s)
            sc = single_object_scenario(name, seed=s)
            world = _world(sc, s)
            try:
                world.randomize_appearance(s)
                obj = sc.objects[0]
                az = rng.uniform(-math.pi, math.pi)
                el = math.radians(rng.uniform(5.0, 50.0))
                dist = rng.uniform(1.0, 3.5) * max(1.0, obj.size[2] / 0.6)
                target = (obj.pose.x, obj.pose.y, 0.5 * obj.size[2])
                eye = (
                    target[0] + dist * math.cos(el) * math.cos(az),
                    target[1] + dist * math.cos(el) * math.sin(az),
                    target[2] + dist * math.sin(el),
                )
                # twice the data size: cut-outs are pasted up to 65 % of the image height
                rgb, _depth, labels = world.render_camera(eye=eye, target=target, width=2 * size[0], height=2 * size[1])
            finally:
                world.close()
            cut = cutout_from_render(rgb, labels)
            if cut is not None:
                out.append((name, cut))
                made += 1
                bar.update(1)
    bar.close()
    return out


def _look_at_pose(rng, target_xy, corridor_half_width, dist_range=(0.5, 3.0), yaw_noise_deg=18.0):
    """A robot pose (x, y, yaw) at a random distance / bearing from ``target_xy`` that looks at it
    (+- noise) and stays inside the corridor; the robot looks mostly along +x as in the paper's runs."""
    for _ in range(50):
        d = rng.uniform(*dist_range)
        bearing = rng.uniform(-0.6 * math.pi, 0.6 * math.pi) + (math.pi if rng.random() < 0.8 else 0.0)
        x = target_xy[0] + d * math.cos(bearing)
        y = target_xy[1] + d * math.sin(bearing)
        if abs(y) < corridor_half_width - 0.35:
            yaw = math.atan2(target_xy[1] - y, target_xy[0] - x) + math.radians(
                rng.uniform(-yaw_noise_deg, yaw_noise_deg)
            )
            return x, y, yaw
    return target_xy[0] - 1.5, 0.0, 0.0


def _close_pose(rng, obj, corridor_half_width, robot_radius, max_gap=0.35, yaw_noise_deg=10.0):
    """A robot pose (x, y, yaw) facing ``obj`` (an ObjectSpec), its disc (``robot_radius``) from 0 to
    about ``max_gap`` metres off the object's surface: the view while lining up behind an object and
    while pushing it, which a pose ``dist_range`` from the object's centre rarely gives. The footprint's
    support function along the bearing bounds the distance to the surface from below, so the disc
    always clears the object (a corner off the bearing can leave a little more than ``max_gap``).
    None when no bearing keeps the robot inside the corridor."""
    cx, cy = obj.pose.x, obj.pose.y
    footprint = obj.footprint()
    for _ in range(50):
        bearing = rng.uniform(-0.6 * math.pi, 0.6 * math.pi) + (math.pi if rng.random() < 0.8 else 0.0)
        ux, uy = math.cos(bearing), math.sin(bearing)
        reach = max((px - cx) * ux + (py - cy) * uy for px, py in footprint)
        d = reach + robot_radius + rng.uniform(0.0, max_gap)
        x, y = cx + d * ux, cy + d * uy
        if abs(y) < corridor_half_width - robot_radius:
            yaw = math.atan2(cy - y, cx - x) + math.radians(rng.uniform(-yaw_noise_deg, yaw_noise_deg))
            return x, y, yaw
    return None


def check_view_weights(view_weights: dict[str, float] | None) -> dict[str, float] | None:
    """``view_weights`` checked: known object kinds, finite weights >= 0 (ValueError otherwise)."""
    from swipebot_sim.scenario import OBJECT_KINDS

    if view_weights is None:
        return None
    for kind, w in view_weights.items():
        if kind not in OBJECT_KINDS:
            raise ValueError("view weight for unknown object kind %r (kinds: %s)" % (kind, ", ".join(OBJECT_KINDS)))
        if not (math.isfinite(w) and w >= 0.0):
            raise ValueError("view weight of %s must be a finite number >= 0, got %r" % (kind, w))
    return dict(view_weights)


def _view_target(rng: np.random.Generator, objects, weights: dict[str, float] | None) -> int:
    """Index of the object a view looks at: uniform (one integer draw, as earlier versions) without
    weights, else proportional to the kind's weight (uniform when every weight in the scene is 0)."""
    if weights is None:
        return int(rng.integers(0, len(objects)))
    w = np.array([weights.get(o.kind, 1.0) for o in objects], dtype=np.float64)
    if w.sum() <= 0.0:
        w = np.ones_like(w)
    return int(rng.choice(len(objects), p=w / w.sum()))


def render_scenes(
    n: int,
    seed: int,
    size=(320, 240),
    views_per_scene: int = 8,
    progress=True,
    empty=False,
    close_fraction=0.0,
    view_weights: dict[str, float] | None = None,
):
    """Yield ``(scene_seed, rgb, depth_m, labels)`` robot-camera renders, deterministic by ``seed``.

    Scene k uses ``random_scenario(seed + k)``; each of its views gets its own appearance
    (``randomize_appearance``) and a robot pose looking at one of its objects (1 view in 10 at a
    random free pose). ``empty`` removes the objects: backgrounds for the compositor.
    ``close_fraction`` of the object views are close-ups instead (``_close_pose``: the robot up to
    0.35 m off the object's surface, as while pushing it); 0 gives the renders of earlier versions.
    ``view_weights`` (object kind -> weight, default 1 for a kind not named) draws the object a view
    looks at with probability proportional to its kind's weight instead of uniformly: more views of
    the kinds the network confuses (food trolleys, the oil barrels it calls trash cans). None gives
    the renders of earlier versions.
    """
    if not 0.0 <= close_fraction <= 1.0:
        raise ValueError(f"close_fraction must be in [0, 1], got {close_fraction}")
    weights = check_view_weights(view_weights)
    from swipebot_sim.robot import RobotParams
    from swipebot_sim.scenario import random_scenario

    robot_radius = RobotParams().radius
    bar = tqdm(total=n, desc="backgrounds" if empty else "scene renders", disable=not progress)
    made, k = 0, 0
    while made < n:
        scene_seed = seed + k
        k += 1
        sc = random_scenario(seed=scene_seed)
        if empty:
            sc = dataclasses.replace(sc, objects=())
        rng = np.random.default_rng(scene_seed)
        world = _world(sc, scene_seed)
        half = 0.5 * sc.corridor.width if sc.corridor is not None else 1.0
        try:
            for _view in range(min(views_per_scene, n - made)):
                world.randomize_appearance(int(rng.integers(0, 2**31 - 1)))
                if sc.objects and rng.random() > 0.1:
                    obj = sc.objects[_view_target(rng, sc.objects, weights)]
                    # No draw at close_fraction 0: the renders of earlier versions, byte for byte.
                    close = None
                    if close_fraction and rng.random() < close_fraction:
                        close = _close_pose(rng, obj, half, robot_radius)
                    x, y, yaw = close or _look_at_pose(rng, (obj.pose.x, obj.pose.y), half)
                else:
                    x = rng.uniform(0.0, sc.goal.x + 1.0)
                    y = rng.uniform(-half + 0.4, half - 0.4)
                    yaw = rng.uniform(-math.pi, math.pi)
                world.set_robot_pose(x, y, yaw)
                rgb, depth, labels = world.render_robot_camera(width=size[0], height=size[1])
                yield scene_seed, rgb, depth, labels
                made += 1
                bar.update(1)
        finally:
            world.close()
    bar.close()
