"""Parameter loading for sim_node (ROS-free): nested dicts (from rosparam or config/sim_node.yaml)
into the parameter dataclasses, with the offending key named on error."""

from __future__ import annotations

import dataclasses
import math
import typing

from .robot import RobotParams
from .sensors import CameraParams, LidarParams
from .world import WorldParams


@dataclasses.dataclass
class NodeParams:
    """Documented in config/sim_node.yaml (top-level keys besides the world's)."""

    scenario: str = "paper_1"
    seed: int = 0
    real_time_factor: float = 1.0
    publish_labels: bool = True
    camera_workers: int = 2
    world: WorldParams = dataclasses.field(default_factory=WorldParams)

    def validate(self) -> None:
        rtf = self.real_time_factor
        if isinstance(rtf, bool) or not isinstance(rtf, (int, float)) or not math.isfinite(rtf) or rtf < 0:
            raise ValueError("real_time_factor: expected a number >= 0 (0 = as fast as possible), got %r" % (rtf,))
        if isinstance(self.camera_workers, bool) or not isinstance(self.camera_workers, int) or self.camera_workers < 0:
            raise ValueError("camera_workers: expected an integer >= 0, got %r" % (self.camera_workers,))
        self.world.validate()


_NESTED = {"robot": RobotParams, "lidar": LidarParams, "camera": CameraParams}


def _fill(cls, data: dict, prefix: str):
    hints = typing.get_type_hints(cls)
    kwargs = {}
    names = {f.name for f in dataclasses.fields(cls)}
    for key, value in data.items():
        full = prefix + key
        if key not in names:
            raise ValueError("%s: unknown parameter (allowed: %s)" % (full, ", ".join(sorted(names))))
        hint = hints[key]
        if key in _NESTED:
            if not isinstance(value, dict):
                raise ValueError("%s: expected a mapping, got %r" % (full, value))
            value = _fill(_NESTED[key], value, full + "/")
        elif hint is float:
            if isinstance(value, bool) or not isinstance(value, (int, float)):
                raise ValueError("%s: expected a number, got %r" % (full, value))
            value = float(value)
        elif hint is int or hint is bool or hint is str:
            if type(value) is not hint:
                raise ValueError("%s: expected %s, got %r" % (full, hint.__name__, value))
        kwargs[key] = value
    return cls(**kwargs)


def node_params_from_dict(data: dict) -> NodeParams:
    """NodeParams from the node's private parameters (keys as in config/sim_node.yaml); validated."""
    data = dict(data)
    node_keys = {f.name for f in dataclasses.fields(NodeParams)} - {"world"}
    world_keys = {f.name for f in dataclasses.fields(WorldParams)}
    node, world = {}, {}
    for key, value in data.items():
        if key in node_keys:
            node[key] = value
        elif key in world_keys:
            world[key] = value
        else:
            raise ValueError("%s: unknown parameter (allowed: %s)" % (key, ", ".join(sorted(node_keys | world_keys))))
    params = _fill(NodeParams, node, "")
    params.world = _fill(WorldParams, world, "")
    params.validate()
    return params
