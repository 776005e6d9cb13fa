"""The camera worker renders exactly what the main world renders at the snapshot's instant."""

import numpy as np

from swipebot_sim.render_worker import CameraWorker
from swipebot_sim.scenario import load_scenario
from swipebot_sim.world import World, WorldParams


def test_worker_frames_match_direct_renders_in_order():
    params = WorldParams()
    params.camera.width, params.camera.height = 160, 120
    with World(load_scenario("paper_1"), params, seed=4) as world:
        world.reset()  # the mirror worlds have a different history (body ids): poses go by order
        camera = CameraWorker(world, seed=4, workers=2)
        try:
            expected = []
            for _ in range(3):
                for _ in range(40):
                    world.set_cmd_vel(0.3, 0.5)
                    world.step()
                expected.append((world.time,) + world.render_robot_camera())
                if camera.full:
                    camera.poll(block=True)
                    expected.pop(0)
                camera.request()
            got = [camera.poll(block=True) for _ in range(len(camera.in_flight))]
            assert len(got) == 2
            for (t0, *a), (t1, *b) in zip(expected, got, strict=True):
                assert t0 == t1
                for x, y in zip(a, b, strict=True):
                    assert np.array_equal(x, y)
            camera.randomize_appearance(9)
            world.randomize_appearance(9)
            camera.request()
            assert np.array_equal(camera.poll(block=True)[1], world.render_robot_camera()[0])
        finally:
            camera.close()
