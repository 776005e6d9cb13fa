"""LIDAR ranges against a wall at a known distance."""

import math

import numpy as np
import pytest

from swipebot_sim.scenario import Pose2D, Scenario, Wall
from swipebot_sim.world import World

LASER_X = 0.17  # laser_joint origin in base_link (urdf/swipebot.urdf)


@pytest.mark.parametrize("robot_x, yaw", [(0.0, 0.0), (1.3, 0.4), (-2.0, -0.2)])
def test_range_to_wall_within_1cm(robot_x, yaw):
    wall = Wall(x=3.05, y=0.0, length=12.0, yaw=math.pi / 2, thickness=0.1, height=1.0)  # face at x = 3.0
    scenario = Scenario("lidar", Pose2D(robot_x, 0.0, yaw), Pose2D(0.0, 0.0, 0.0), walls=(wall,))
    with World(scenario) as world:
        world.step(20)
        pose = world.robot_pose()
        ranges = world.scan()
        p = world.params.lidar
        assert len(ranges) == 1081
        angles = p.angle_min + p.angle_increment * np.arange(len(ranges))
        distance = 3.0 - (pose.x + LASER_X * math.cos(pose.yaw))  # laser origin to the wall's face
        world_angle = angles + pose.yaw
        facing = np.abs(world_angle) < math.radians(50)
        expected = distance / np.cos(world_angle[facing])
        assert np.max(np.abs(ranges[facing] - expected)) < 0.01
        assert np.all(np.isinf(ranges[np.abs(world_angle) > math.radians(100)]))  # nothing behind: no return


def test_a_surface_closer_than_range_min_is_minus_inf_not_seen_through():
    # A wall pressed against the robot's front (as a pushed box is): its face is 0.08 m from the
    # laser, inside range_min. REP 117: -inf (too close), never the range of what lies behind it.
    face = 0.25 + 0.005  # robot radius (base_link to the front), 5 mm of clearance
    near_wall = Wall(x=face + 0.05, y=0.0, length=0.6, yaw=math.pi / 2, thickness=0.1, height=1.0)
    far_wall = Wall(x=3.05, y=0.0, length=12.0, yaw=math.pi / 2, thickness=0.1, height=1.0)
    scenario = Scenario("lidar", Pose2D(0.0, 0.0, 0.0), Pose2D(-1.0, 0.0, 0.0), walls=(near_wall, far_wall))
    with World(scenario) as world:
        world.step(5)
        ranges = world.scan()
        p = world.params.lidar
        angles = p.angle_min + p.angle_increment * np.arange(len(ranges))
        ahead = np.abs(angles) < math.radians(20)
        assert (face - LASER_X) < p.range_min, "the set-up puts the face inside range_min"
        assert np.all(ranges[ahead] == -np.inf)
        # the robot's own body is never a return, and free directions still reach the far wall
        behind = np.abs(angles) > math.radians(120)
        assert np.all(np.isposinf(ranges[behind]))
