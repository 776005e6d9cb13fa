"""The shipped scenarios behave as their files say when the robot pushes their blockers."""

import pytest

from swipebot_sim.scenario import load_scenario
from swipebot_sim.world import World


def push(scenario, target, start_x, seconds=6.0, v=0.15):
    """Drive straight (+x) into object `target` from x = start_x at its y; return (moved m, currents at the end)."""
    with World(load_scenario(scenario)) as world:
        names = [o.name for o in world.scenario.objects]
        index = names.index(target)
        before = world.objects_ground_truth()[index].centroid
        world.set_robot_pose(start_x, before[1], 0.0)
        for _ in range(int(seconds * world.params.physics_rate_hz)):
            world.set_cmd_vel(v, 0.0)
            world.step()
        after = world.objects_ground_truth()[index].centroid
        left, right, limit = world.wheel_currents()
        return after[0] - before[0], min(left, right) / limit


@pytest.mark.parametrize(
    "scenario, target, start_x, movable",
    [
        ("paper_1", "box_front", 0.0, True),
        ("paper_2", "box_right", 1.9, True),
        ("heavy_box", "box_heavy", 1.95, False),
        ("heavy_box", "box_light", 1.9, True),
        ("impassable", "box_loaded", 1.9, False),
    ],
)
def test_blockers_move_or_stall_as_designed(scenario, target, start_x, movable):
    moved, current_fraction = push(scenario, target, start_x)
    if movable:
        assert moved > 0.4 and current_fraction < 0.9
    else:
        assert abs(moved) < 0.02 and current_fraction > 0.99
