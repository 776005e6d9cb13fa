#!/usr/bin/env python3
"""Real-time factor of the simulator core (simulated seconds per wall second), with all sensors at
their default rates (camera rgb+depth+labels 10 Hz, LIDAR 20 Hz, odometry/currents/joints/contacts
50 Hz, ground truth 5 Hz, as sim_node runs them) at 640x480 and 320x240, next to the physics-only
factor measured in the same run. Goal (issue 3): >= 1.0x at 640x480, >= 3x at 320x240 (2 cores).

Usage: bench_realtime.py [--seconds 10] [--scenario paper_2]
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))

from swipebot_sim.scenario import load_scenario  # noqa: E402
from swipebot_sim.world import World, WorldParams  # noqa: E402


def run(world, seconds, sensors):
    steps = int(seconds * world.params.physics_rate_hz)
    p = world.params
    start = time.perf_counter()
    for _ in range(steps):
        world.set_cmd_vel(0.2, 0.1)
        world.step(1)
        if not sensors:
            continue
        if world.due(p.odom_rate_hz):
            world.odometry(), world.map_to_odom(), world.joint_states(), world.wheel_currents(), world.pop_contacts()
        if world.due(p.lidar.rate_hz):
            world.scan()
        if world.due(p.objects_rate_hz):
            world.objects_ground_truth()
        if world.due(p.camera.rate_hz):
            _rgb, depth, _labels = world.render_robot_camera()
            (depth * 1000.0).astype("uint16").tobytes()  # the node's millimetre conversion
    return seconds / (time.perf_counter() - start)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per measurement")
    parser.add_argument("--scenario", default="paper_2")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario)
    physics = None
    for width, height, goal in ((640, 480, 1.0), (320, 240, 3.0)):
        params = WorldParams()
        params.camera.width, params.camera.height = width, height
        with World(scenario, params) as world:
            if physics is None:
                physics = run(world, args.seconds, sensors=False)
                print("physics only (%g Hz steps): real-time factor %.1fx" % (params.physics_rate_hz, physics))
            world.reset()
            rtf = run(world, args.seconds, sensors=True)
        verdict = "meets" if rtf >= goal else "BELOW"
        print(
            "all sensors %dx%d: real-time factor %.2fx (goal >= %gx: %s); ratio to physics-only %.3f"
            % (width, height, rtf, goal, verdict, rtf / physics)
        )


if __name__ == "__main__":
    main()
