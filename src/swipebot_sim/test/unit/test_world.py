"""World bookkeeping: TF chain map -> odom -> base_link equals the true pose (also with odometry
noise), ground-truth footprints, object ids, labels per kind."""

import math

import numpy as np

from swipebot_sim.scenario import load_scenario, single_object_scenario
from swipebot_sim.world import World, WorldParams


def compose(a, b):
    c, s = math.cos(a.yaw), math.sin(a.yaw)
    return (a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, a.yaw + b.yaw)


def test_map_odom_base_chain_is_the_true_pose_with_noisy_odometry():
    params = WorldParams()
    params.robot.odom_noise = 0.05
    with World(load_scenario("random:3"), params, seed=1) as world:
        for _ in range(600):
            world.set_cmd_vel(0.3, 0.4)
            world.step()
        odom, (v, w) = world.odometry()
        true = world.robot_pose()
        x, y, yaw = compose(world.map_to_odom(), odom)
        assert abs(x - true.x) < 1e-9 and abs(y - true.y) < 1e-9
        assert abs(math.remainder(yaw - true.yaw, 2 * math.pi)) < 1e-9
        start = world.scenario.robot_start
        drift = math.hypot(odom.x - (true.x - start.x), odom.y - (true.y - start.y))
        assert drift > 1e-4  # the noise is there (odom starts at the start pose)
        assert 0.2 < v < 0.4 and 0.2 < w < 0.6


def test_ground_truth_objects_ids_and_footprints():
    with World(load_scenario("paper_2")) as world:
        objects = world.objects_ground_truth()
        assert [o.id for o in objects] == [1, 2, 3]
        box_left = objects[0]
        assert box_left.class_name == "box" and box_left.movable and not box_left.fragile
        assert len(box_left.footprint) == 4
        xs = [p[0] for p in box_left.footprint]
        ys = [p[1] for p in box_left.footprint]
        assert abs(min(xs) - 2.15) < 0.01 and abs(max(xs) - 2.85) < 0.01
        assert abs(min(ys) - 0.38) < 0.01 and abs(max(ys) - 1.08) < 0.01
        assert np.allclose(box_left.centroid, (2.5, 0.73), atol=0.01)
        barrel = objects[1]
        assert (barrel.class_id, barrel.class_name, barrel.movable) == (0, "oil_barrel", False)


def test_each_kind_is_labelled_with_its_class():
    expected = {"box": 1, "trash_can": 2, "food_trolley": 3, "glass_vase": 4, "oil_barrel": 0}
    for kind, class_id in expected.items():
        with World(single_object_scenario(kind, seed=2)) as world:
            _rgb, depth, labels = world.render_camera((1.5, 0.0, 1.0), (0.0, 0.0, 0.3), 160, 120)
            assert set(np.unique(labels)) <= {0, class_id}
            centre = labels[40:80, 60:100]
            assert (centre == class_id).mean() > 0.2 or class_id == 0
            assert depth[60, 80] > 0


def rot_zyx(yaw, pitch, roll):
    cy, sy, cp, sp, cr, sr = (
        math.cos(yaw),
        math.sin(yaw),
        math.cos(pitch),
        math.sin(pitch),
        math.cos(roll),
        math.sin(roll),
    )
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    return rz @ ry @ rx


def test_attitude_completes_the_tf_chain_of_a_tipped_body():
    """map -> odom -> base_link (x, y, yaw of odometry with the attitude's z, roll, pitch) -> laser is the laser's
    true pose: level on the floor, and tipped (a body wedged onto an object) too -- what the costmap needs to know
    where a tipped laser's rays go."""
    import pybullet as pb

    with World(load_scenario("random:3"), seed=1) as world:
        for _ in range(100):
            world.set_cmd_vel(0.2, 0.3)
            world.step()
        z, roll, pitch = world.attitude()
        assert abs(z) < 0.01 and abs(roll) < 0.02 and abs(pitch) < 0.02  # level floor: level
        body = world.robot.body
        pos, orn = pb.getBasePositionAndOrientation(body, physicsClientId=world.client)
        _, _, yaw = pb.getEulerFromQuaternion(orn)
        tipped = pb.getQuaternionFromEuler((0.05, 0.25, yaw))
        pb.resetBasePositionAndOrientation(body, (pos[0], pos[1], pos[2] + 0.05), tipped, physicsClientId=world.client)
        z, roll, pitch = world.attitude()
        assert abs(pitch - 0.25) < 1e-6 and abs(roll - 0.05) < 1e-6 and z > 0.03
        odom, _ = world.odometry()
        mo = world.map_to_odom()
        r_base = rot_zyx(mo.yaw, 0, 0) @ rot_zyx(odom.yaw, pitch, roll)
        c, s = math.cos(mo.yaw), math.sin(mo.yaw)
        t_base = np.array([mo.x + c * odom.x - s * odom.y, mo.y + s * odom.x + c * odom.y, z])
        laser_pos, laser_rot = world.robot.link_pose("laser")
        assert np.allclose(t_base + r_base @ np.array([0.17, 0.0, 0.22]), laser_pos, atol=1e-6)
        assert np.allclose(r_base, laser_rot, atol=1e-6)
