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
