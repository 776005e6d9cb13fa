"""Scene renders from the robot camera: the close-up views (lining up behind an object, pushing it)."""

import math

import numpy as np
import pytest

from swipebot_segmentation.synth import _close_pose, render_scenes
from swipebot_sim.robot import RobotParams

ROBOT_RADIUS_M = RobotParams().radius


def _distance_to_footprint(x, y, footprint):
    """Distance from (x, y) to a convex polygon's boundary (0 inside)."""
    best = math.inf
    for (ax, ay), (bx, by) in zip(footprint, footprint[1:] + footprint[:1], strict=True):
        dx, dy = bx - ax, by - ay
        t = max(0.0, min(1.0, ((x - ax) * dx + (y - ay) * dy) / (dx * dx + dy * dy)))
        best = min(best, math.hypot(x - ax - t * dx, y - ay - t * dy))
    return best


def test_a_close_pose_puts_the_robot_disc_just_off_the_object_facing_it():
    from swipebot_sim.scenario import random_scenario

    rng = np.random.default_rng(3)
    checked = 0
    for seed in range(6):
        sc = random_scenario(seed=seed)
        half = 0.5 * sc.corridor.width
        for obj in sc.objects:
            pose = _close_pose(rng, obj, half, ROBOT_RADIUS_M)
            if pose is None:
                continue
            x, y, yaw = pose
            # The disc clears the object (the support function is a lower bound of the distance); at
            # most the 0.35 m gap and a corner's lateral offset away.
            gap = _distance_to_footprint(x, y, list(obj.footprint())) - ROBOT_RADIUS_M
            assert -1e-6 <= gap <= 0.5, f"{obj.name}: robot disc {gap:.3f} m off the surface"
            bearing = math.atan2(obj.pose.y - y, obj.pose.x - x)
            assert abs(math.remainder(yaw - bearing, 2 * math.pi)) <= math.radians(10) + 1e-9
            assert abs(y) < half - ROBOT_RADIUS_M
            checked += 1
    assert checked > 10


def test_close_views_are_close_and_zero_keeps_the_earlier_renders():
    def renders(close):
        return list(render_scenes(3, seed=11, size=(80, 60), views_per_scene=3, progress=False, close_fraction=close))

    default = list(render_scenes(3, seed=11, size=(80, 60), views_per_scene=3, progress=False))
    for (_, rgb_a, _, lab_a), (_, rgb_b, _, lab_b) in zip(default, renders(0.0), strict=True):
        np.testing.assert_array_equal(rgb_a, rgb_b)
        np.testing.assert_array_equal(lab_a, lab_b)
    # Every close-up shows its object within 0.6 m of the camera (median of the object's pixels).
    near = [float(np.median(d[lab > 0])) for _, _, d, lab in renders(1.0) if (lab > 0).any()]
    assert len(near) >= 2
    assert max(near) < 0.6, near


def test_a_close_fraction_outside_zero_to_one_is_refused():
    with pytest.raises(ValueError, match="close_fraction"):
        next(render_scenes(1, seed=0, progress=False, close_fraction=1.5))


def test_view_weights_pick_the_object_a_view_looks_at_by_its_kind():
    from swipebot_segmentation.synth import _view_target
    from swipebot_sim.scenario import OBJECT_KINDS, random_scenario

    objects = next(sc.objects for sc in map(random_scenario, range(50)) if len({o.kind for o in sc.objects}) >= 3)
    # No weights: the one integer draw of earlier versions, so their renders stay byte for byte.
    a, b = np.random.default_rng(5), np.random.default_rng(5)
    assert [_view_target(a, objects, None) for _ in range(20)] == [int(b.integers(0, len(objects))) for _ in range(20)]
    only = objects[0].kind
    weights = {k: (1.0 if k == only else 0.0) for k in OBJECT_KINDS}
    rng = np.random.default_rng(1)
    assert {objects[_view_target(rng, objects, weights)].kind for _ in range(50)} == {only}
    # All weights 0 in a scene: uniform, not a division by zero.
    picked = {_view_target(rng, objects, dict.fromkeys(OBJECT_KINDS, 0.0)) for _ in range(200)}
    assert picked == set(range(len(objects)))


def test_weighted_views_show_the_weighted_kind():
    from swipebot_sim.scenario import OBJECT_KINDS, random_scenario

    seed = next(s for s in range(100) if any(o.kind == "trash_can" for o in random_scenario(s).objects))
    weights = {k: (1.0 if k == "trash_can" else 0.0) for k in OBJECT_KINDS}
    views = list(
        render_scenes(
            6, seed=seed, size=(80, 60), views_per_scene=6, progress=False, close_fraction=1.0, view_weights=weights
        )
    )
    trash_can = 2  # semantic_classes.yaml
    showing = sum(float((lab == trash_can).mean()) > 0.1 for _, _, _, lab in views)
    assert showing >= 4, showing  # 1 view in 10 is at a random pose


def test_malformed_view_weights_are_refused_with_the_reason():
    import argparse

    from swipebot_segmentation.generate_data import view_weights_arg

    assert view_weights_arg("food_trolley=3, oil_barrel=2.5") == {"food_trolley": 3.0, "oil_barrel": 2.5}
    for text, reason in (("sofa=2", "unknown object kind"), ("box=-1", ">= 0"), ("box", ">= 0"), ("box=x", ">= 0")):
        with pytest.raises(argparse.ArgumentTypeError, match=reason):
            view_weights_arg(text)
    with pytest.raises(ValueError, match="unknown object kind"):
        next(render_scenes(1, seed=0, progress=False, view_weights={"sofa": 1.0}))
