#!/usr/bin/env python3
"""Real-time factor of the simulator core (simulated seconds per wall second), with all sensors at
their default rates (camera rgb+depth+labels 10 Hz, LIDAR 20 Hz, odometry/currents/joints/contacts
50 Hz, ground truth 5 Hz, as sim_node runs them) at 640x480 and 320x240, next to the physics-only
factor measured in the same run. The CPU-time factor (simulated seconds per CPU second of the busiest
process, or of all processes over all cores if that is more) is what an otherwise idle machine
reaches. Goal (issue 3): >= 1.0x at 640x480, >= 3x at 320x240 (2 cores).

Two figures per resolution: with the camera rendered by worker processes (sim_node's default,
~camera_workers: 2) and all in one process.

Usage: bench_realtime.py [--seconds 10] [--scenario paper_2]
"""

import argparse
import os
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "src"))

from swipebot_sim.render import depth_mm  # noqa: E402
from swipebot_sim.render_worker import CameraWorker  # noqa: E402
from swipebot_sim.scenario import load_scenario  # noqa: E402
from swipebot_sim.world import World, WorldParams  # noqa: E402


def run(world, seconds, sensors, worker=None):
    """(wall-clock real-time factor, CPU-time factor): the second is simulated seconds per CPU second
    of the busiest process, the factor an otherwise idle machine with a core per process reaches."""
    steps = int(seconds * world.params.physics_rate_hz)
    p = world.params
    worker_cpu0 = worker.cpu_seconds() if worker is not None else []
    start, cpu0 = time.perf_counter(), time.process_time()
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
        frame = worker.poll() if worker is not None else None
        if world.due(p.camera.rate_hz):
            if worker is None:
                frame = (world.time,) + world.render_robot_camera()
            else:
                if worker.full:
                    frame = worker.poll(block=True)  # the oldest frame in flight
                worker.request()
        if frame is not None:
            depth_mm(frame[2]).tobytes()  # the node's millimetre conversion
    if worker is not None:
        worker.drain()
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu0
    cpus = [cpu] + ([b - a for a, b in zip(worker_cpu0, worker.cpu_seconds(), strict=True)] if worker else [])
    bound = max(max(cpus), sum(cpus) / (os.cpu_count() or 1))  # the busiest process, or all cores busy
    return seconds / wall, seconds / bound


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--seconds", type=float, default=10.0, help="simulated seconds per measurement")
    parser.add_argument("--scenario", default="paper_2")
    parser.add_argument("--workers", type=int, default=2, help="camera worker processes (sim_node's ~camera_workers)")
    args = parser.parse_args()
    scenario = load_scenario(args.scenario)
    physics = None
    for width, height, goal in ((640, 480, 1.0), (320, 240, 3.0)):
        params = WorldParams()
        params.camera.width, params.camera.height = width, height
        with World(scenario, params) as world:
            if physics is None:
                physics, physics_cpu = run(world, args.seconds, sensors=False)
                print(
                    "physics only (%g Hz steps): real-time factor %.1fx (CPU-time factor %.1fx)"
                    % (params.physics_rate_hz, physics, physics_cpu)
                )
            world.reset()
            serial, serial_cpu = run(world, args.seconds, sensors=True)
            world.reset()
            worker = CameraWorker(world, workers=args.workers)
            try:
                parallel, parallel_cpu = run(world, args.seconds, sensors=True, worker=worker)
            finally:
                worker.close()
        verdict = "meets" if parallel >= goal else "BELOW"
        print(
            "all sensors %dx%d: real-time factor %.2fx with %d camera workers (sim_node's default; goal >= %gx: %s), "
            "%.2fx in one process; ratio to physics-only %.3f; CPU-time factors %.2fx with workers, %.2fx one process"
            % (
                width,
                height,
                parallel,
                args.workers,
                goal,
                verdict,
                serial,
                parallel / physics,
                parallel_cpu,
                serial_cpu,
            )
        )
    print(
        "load average during the run: %.2f %.2f %.2f (2 cores; other processes slow the wall-clock figures)"
        % os.getloadavg()
    )


if __name__ == "__main__":
    main()
