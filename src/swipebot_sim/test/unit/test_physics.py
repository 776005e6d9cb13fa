"""Pushing: a light box slides along, a loaded box stalls the motors at their current limit; brushing a wall
touches it with the body, not the wheels."""

import math

import pytest

from swipebot_sim.scenario import ObjectSpec, Pose2D, Scenario
from swipebot_sim.world import World, WorldParams


def push_world(mass):
    box = ObjectSpec("box", "box", (0.5, 0.6, 0.45), mass, Pose2D(1.0, 0.0, 0.0), 0.5)
    return World(Scenario("push", Pose2D(0.0, 0.0, 0.0), Pose2D(3.0, 0.0, 0.0), (box,)))


def drive(world, seconds, v=0.15):
    steps = int(seconds * world.params.physics_rate_hz)
    for _ in range(steps):
        world.set_cmd_vel(v, 0.0)
        world.step()


@pytest.mark.parametrize("mass", [2.0, 5.0])
def test_light_box_is_pushed_along(mass):
    with push_world(mass) as world:
        drive(world, 8.0)  # 1.2 m of travel; contact after about 0.5 m
        box = world.objects_ground_truth()[0]
        robot = world.robot_pose()
        assert box.centroid[0] > 1.5, "the box moved from x=1.0 to %.3f" % box.centroid[0]
        assert robot.x > 1.0
        assert abs(box.centroid[0] - robot.x - 0.5) < 0.05  # still in contact, in front of the robot
        left, right, limit = world.wheel_currents()
        assert 0.2 < left < 0.8 * limit and 0.2 < right < 0.8 * limit
        contacts = world.pop_contacts()
        assert [c.name for c in contacts] == ["box"] and contacts[0].normal_force > 0


@pytest.mark.parametrize("mass", [60.0, 90.0])
def test_loaded_box_stalls_and_current_reaches_limit(mass):
    with push_world(mass) as world:
        drive(world, 5.0)
        x_before = world.robot_pose().x
        drive(world, 2.0)
        box = world.objects_ground_truth()[0]
        assert abs(box.centroid[0] - 1.0) < 0.01, "the box should not move, it is at %.3f" % box.centroid[0]
        assert world.robot_pose().x - x_before < 0.005
        left, right, limit = world.wheel_currents()
        assert left >= 0.99 * limit and right >= 0.99 * limit
        # the motors stall (traction exceeds the torque limit's force): the wheels do not spin in place
        _, _, velocities, _ = world.joint_states()
        assert all(abs(w) * world.params.robot.wheel_radius < 0.01 for w in velocities)


def test_watchdog_stops_the_robot():
    with push_world(5.0) as world:
        world.robot.params.cmd_vel_timeout = 0.5
        drive(world, 1.0, v=0.3)
        assert world.odometry()[1][0] > 0.25
        world.step(int(1.0 * world.params.physics_rate_hz))  # no command for 1 s: stopped after 0.5 s + ramp
        assert abs(world.odometry()[1][0]) < 1e-3
        x = world.robot_pose().x
        world.step(int(10.0 * world.params.physics_rate_hz))  # stopped means stopped: no creep
        assert abs(world.robot_pose().x - x) < 5e-4


def wall_world(gap, robot_yaw=0.0):
    """A heavy 4 m box whose long face runs along x, gap m below the robot's rim (robot at the origin)."""
    wall = ObjectSpec("wall", "box", (4.0, 0.4, 0.45), 90.0, Pose2D(1.5, -(0.25 + gap + 0.2), 0.0), 0.5)
    return World(Scenario("graze", Pose2D(0.0, 0.0, robot_yaw), Pose2D(3.0, 0.0, 0.0), (wall,)))


def drive_tilt(world, seconds, v=0.3):
    """Drive straight for seconds; the body's largest tilt from upright on the way (degrees)."""
    tilt = 0.0
    for _ in range(int(seconds * world.params.physics_rate_hz)):
        world.set_cmd_vel(v, 0.0)
        world.step()
        _, roll, pitch = world.attitude()
        tilt = max(tilt, math.degrees(math.acos(math.cos(roll) * math.cos(pitch))))
    return tilt


@pytest.mark.parametrize("gap", [0.02, 0.01])
def test_passing_a_wall_with_the_rim_clear_touches_nothing(gap):
    # The wheels lie inside the body's radius: with the rim 1-2 cm clear of a wall the robot drives past it.
    # (With the wheels' collision spheres 3 cm out of the body, session 39's robot, they caught the wall's
    # end and the robot stopped there, tipped 4-16 degrees.)
    with wall_world(gap) as world:
        tilt = drive_tilt(world, 4.0)
        assert world.robot_pose().x > 1.1
        assert world.pop_contacts() == []
        assert tilt < 2.0


@pytest.mark.parametrize("angle", [0.1, 0.2, 0.35])
def test_driving_into_a_wall_at_a_shallow_angle_keeps_the_robot_upright(angle):
    # What touches the wall is the body (low friction), not a spinning wheel that climbs it (4-10 degrees before).
    with wall_world(0.05, robot_yaw=-angle) as world:
        tilt = drive_tilt(world, 4.0)
        assert [c.name for c in world.pop_contacts()][:1] == ["wall"]
        assert tilt < 2.0


@pytest.mark.parametrize(
    "key, value, message",
    [
        ("wheel_separation", 0.40, r"robot.wheel_separation: 0.400 m, but the URDF .* has 0.320 m"),
        ("wheel_radius", 0.10, r"robot.wheel_radius: 0.100 m, but the URDF .* has 0.080 m"),
    ],
)
def test_the_drive_model_must_match_the_urdf(key, value, message):
    params = WorldParams()
    setattr(params.robot, key, value)
    with pytest.raises(ValueError, match=message):
        World(Scenario("t", Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0), ()), params)


def test_the_wheels_lie_inside_the_body():
    # The costmap and the planner take the robot to be a disc of robot.radius: nothing that turns may reach past it.
    import pybullet as pb

    with World(Scenario("t", Pose2D(0.0, 0.0, 0.0), Pose2D(1.0, 0.0, 0.0), ())) as world:
        robot = world.robot
        for joint in robot.wheels:
            frame = pb.getJointInfo(robot.body, joint, physicsClientId=world.client)[14]  # in base_link
            sphere = pb.getCollisionShapeData(robot.body, joint, physicsClientId=world.client)[0]
            assert sphere[2] == pb.GEOM_SPHERE
            assert math.hypot(frame[0], frame[1]) + sphere[3][0] <= robot.params.radius - 0.005
