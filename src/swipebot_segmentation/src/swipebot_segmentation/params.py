"""Parameters of ``segmentation_node`` (ROS-free).

Each field is documented once, in ``config/segmentation_node.yaml``; the ROS ring loads
``~<name>`` into :class:`NodeParams` and refuses to start when :meth:`NodeParams.validate` fails.
"""

from __future__ import annotations

import dataclasses
import math
import os

PERCEPTION_MODES = ("network", "oracle")
PACKAGE_DIR = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DEFAULT_MODEL = os.path.join(PACKAGE_DIR, "models", "lraspp_mobilenet_v3_large_rgbd.pt")


class ParamsError(ValueError):
    """A parameter has an invalid value; the message names it."""


@dataclasses.dataclass
class NodeParams:
    perception: str = "network"
    model_path: str = ""
    semantic_classes: str = ""
    input_width: int = 0
    input_height: int = 0
    device: str = "cpu"
    optimize: bool = True
    num_threads: int = 1
    cloud_stride: int = 2
    min_depth_m: float = 0.05
    max_depth_m: float = 10.0
    sync_queue_size: int = 5
    sync_slop_s: float = 0.05
    overlay_alpha: float = 0.5
    input_timeout_s: float = 5.0

    def resolved_model_path(self) -> str:
        return self.model_path or DEFAULT_MODEL

    def validate(self) -> NodeParams:
        def bad(name, what):
            raise ParamsError("~%s: %s, got %r" % (name, what, getattr(self, name)))

        if self.perception not in PERCEPTION_MODES:
            bad("perception", "expected one of %s" % ", ".join(PERCEPTION_MODES))
        for name in ("input_width", "input_height", "num_threads"):
            if int(getattr(self, name)) < 0:
                bad(name, "expected an integer >= 0 (0 = the model's / torch's default)")
        if (self.input_width == 0) != (self.input_height == 0):
            bad("input_width", "set input_width and input_height together (or both 0 = the model's size)")
        if int(self.cloud_stride) < 1:
            bad("cloud_stride", "expected an integer >= 1")
        if int(self.sync_queue_size) < 1:
            bad("sync_queue_size", "expected an integer >= 1")
        for name in ("sync_slop_s", "input_timeout_s"):
            if not (math.isfinite(getattr(self, name)) and getattr(self, name) > 0):
                bad(name, "expected a number > 0")
        if not (0.0 <= self.min_depth_m < self.max_depth_m):
            bad("min_depth_m", "expected 0 <= min_depth_m < max_depth_m (max_depth_m=%r)" % self.max_depth_m)
        if not (0.0 <= self.overlay_alpha <= 1.0):
            bad("overlay_alpha", "expected a number in [0, 1]")
        if self.device != "cpu" and not self.device.startswith("cuda"):
            bad("device", "expected 'cpu' or 'cuda[:N]'")
        return self

    @classmethod
    def from_dict(cls, values: dict) -> NodeParams:
        """Typed construction from a parameter dict (unknown keys are rejected by name)."""
        fields = {f.name: f for f in dataclasses.fields(cls)}
        kwargs = {}
        for key, value in values.items():
            if key not in fields:
                raise ParamsError("~%s: unknown parameter (known: %s)" % (key, ", ".join(sorted(fields))))
            default = fields[key].default
            try:
                if isinstance(default, bool):
                    kwargs[key] = bool(value)
                elif isinstance(default, int):
                    if isinstance(value, float) and not value.is_integer():
                        raise ValueError
                    kwargs[key] = int(value)
                elif isinstance(default, float):
                    kwargs[key] = float(value)
                else:
                    kwargs[key] = str(value)
            except (TypeError, ValueError):
                raise ParamsError("~%s: expected a %s, got %r" % (key, type(default).__name__, value)) from None
        return cls(**kwargs).validate()
