"""Camera intrinsics are consistent with the render: back-projected pixels land on the true surface
(floor plane or the face of a box) within 1 cm at 2 m, at 640x480 and 320x240."""

import math

import numpy as np
import pybullet as pb
import pytest

from swipebot_sim import render
from swipebot_sim.scenario import ObjectSpec, Pose2D, Scenario
from swipebot_sim.world import World

BOX = ObjectSpec("slab", "box", (0.3, 1.2, 0.8), 50.0, Pose2D(2.0, 0.1, math.radians(35)))


@pytest.fixture(scope="module")
def world():
    w = World(Scenario("camera", Pose2D(-0.2, 0.0, 0.0), Pose2D(-1.0, 0.0, 0.0), (BOX,)))
    yield w
    w.close()


def surface_error(world, eye, rotation, rgbd, intrinsics):
    """Distance of each interior pixel's back-projection to the true surface, and its depth."""
    _rgb, depth, labels = rgbd
    fx, fy, cx, cy = intrinsics
    inner = np.zeros(labels.shape, bool)
    inner[1:-1, 1:-1] = True
    for dv, du in ((-1, 0), (1, 0), (0, -1), (0, 1)):  # away from silhouettes and depth steps
        inner &= np.roll(labels, (dv, du), (0, 1)) == labels
        inner &= np.abs(np.roll(depth, (dv, du), (0, 1)) - depth) < 0.05
    vs, us = np.nonzero(inner & (depth > 0))
    z = depth[vs, us]
    points = eye[None, :] + np.stack([(us - cx) * z / fx, (vs - cy) * z / fy, z], axis=1) @ rotation.T
    pos, orn = pb.getBasePositionAndOrientation(world.object_body(1), physicsClientId=world.client)
    box_rot = np.asarray(pb.getMatrixFromQuaternion(orn)).reshape(3, 3)
    local = (points - np.asarray(pos)) @ box_rot
    box_error = np.abs(np.max(np.abs(local) - np.asarray(BOX.size) / 2, axis=1))
    lab = labels[vs, us]
    error = np.where(lab == 1, box_error, np.abs(points[:, 2]))  # label 0 here is the floor (z = 0)
    return error, z, lab


@pytest.mark.parametrize("width, height", [(640, 480), (320, 240)])
def test_back_projection_free_camera(world, width, height):
    eye, target = np.array([0.0, 0.0, 0.9]), np.array([2.0, 0.0, 0.3])
    rgbd = world.render_camera(eye, target, width, height, 42.0)
    intr = world.camera_intrinsics(width, height)
    assert intr[2:] == (width / 2, height / 2 - 1)
    error, z, lab = surface_error(world, eye, render.optical_rotation_look_at(eye, target), rgbd, intr)
    near_2m = np.abs(z - 2.0) < 0.3
    assert near_2m.sum() > 100 and np.any(lab[near_2m] == 1) and np.any(lab[near_2m] == 0)
    assert error[near_2m].max() < 0.01
    assert np.percentile(error, 99) < 0.01


@pytest.mark.parametrize("width, height", [(640, 480), (320, 240)])
def test_back_projection_robot_camera(world, width, height):
    world.set_robot_pose(-0.2, 0.0, 0.0)
    world.step(1)
    eye, rotation = world.camera_pose()
    # the optical frame: z forward pitched 30 degrees down, x right
    assert abs(math.degrees(math.asin(-rotation[2, 2])) - 30.0) < 0.5
    assert rotation[1, 0] < -0.99
    rgbd = world.render_robot_camera(width, height)
    error, z, _lab = surface_error(world, eye, rotation, rgbd, world.camera_intrinsics(width, height))
    assert np.percentile(error, 99) < 0.01 and error[np.abs(z - 2.0) < 0.3].max() < 0.01


def test_labels_and_depth_encoding(world):
    rgb, depth, labels = world.render_camera((0.0, 0.0, 0.9), (2.0, 0.0, 0.3), 320, 240)
    assert rgb.dtype == np.uint8 and rgb.shape == (240, 320, 3)
    assert depth.dtype == np.float32 and labels.dtype == np.uint8
    assert set(np.unique(labels)) == {0, 1}
    sky = world.render_camera((0.0, 0.0, 0.9), (0.0, 0.0, 5.0), 64, 48)[1]  # straight up: nothing
    assert np.all(sky == 0)


def test_a_surface_closer_than_min_range_gives_no_depth_and_hides_what_is_behind(world):
    # Pressed against the slab (as while pushing): the camera must not see through its face to the
    # floor behind it, which would tell the costmap that the object is gone.
    c = world.params.camera
    eye, target = np.array([1.78, 0.1, 0.4]), np.array([2.5, 0.1, 0.4])
    _rgb, depth, labels = world.render_camera(eye, target, 160, 120, 42.0)
    centre = (slice(50, 70), slice(70, 90))
    assert np.all(labels[centre] == 1), "the slab fills the middle of the image"
    assert np.all(depth[centre] == 0.0), "closer than min_range %.2f m: no return" % c.min_range
    assert not np.any((depth > 0) & (depth < c.min_range))
    # Control: a step back, beyond min_range, the same pixels measure the face.
    _rgb, depth, _labels = world.render_camera(eye - np.array([0.3, 0.0, 0.0]), target, 160, 120, 42.0)
    assert np.all(depth[centre] > c.min_range)
