"""Parameter loading: config/sim_node.yaml is valid; bad keys and values are refused by name."""

import os

import pytest
import yaml

from swipebot_sim.config import node_params_from_dict

CONFIG = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "sim_node.yaml")


def shipped():
    with open(CONFIG) as f:
        return yaml.safe_load(f)


def test_shipped_config_matches_the_defaults():
    params = node_params_from_dict(shipped())
    assert params.world.camera.width == 640 and params.world.robot.current_limit == 3.0
    assert params.world.robot.wheel_torque_limit == pytest.approx(2.8)
    assert params.camera_workers == 2 and params.real_time_factor == 1.0


@pytest.mark.parametrize(
    "patch, message",
    [
        ({"real_time_factor": -1.0}, "real_time_factor: expected a number >= 0"),
        ({"camera_workers": -1}, "camera_workers: expected an integer >= 0"),
        ({"speed": 1}, "speed: unknown parameter"),
        ({"robot": {"current_limit": "lots"}}, "robot/current_limit: expected a number"),
        ({"robot": {"wheel_count": 3}}, "robot/wheel_count: unknown parameter"),
        ({"camera": {"width": 640.5}}, "camera/width: expected int"),
        ({"lidar": {"range_min": 40.0}}, "lidar.range_min must be below lidar.range_max"),
        ({"robot": {"no_load_current": 5.0}}, "robot.no_load_current must be below robot.current_limit"),
    ],
)
def test_bad_parameters_are_refused_by_name(patch, message):
    data = shipped()
    for key, value in patch.items():
        if isinstance(value, dict):
            data[key] = dict(data[key], **value)
        else:
            data[key] = value
    with pytest.raises(ValueError, match=message):
        node_params_from_dict(data)
