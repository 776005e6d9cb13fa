"""Node parameters validate with the key's name; the frame pipeline rejects bad input clearly."""

import numpy as np
import pytest

from swipebot_msgs.semantic_classes import load_semantic_classes
from swipebot_segmentation.inference import InputError, overlay, palette_array
from swipebot_segmentation.params import NodeParams, ParamsError
from swipebot_segmentation.pipeline import FramePipeline
from swipebot_segmentation.projection import BackProjector, Intrinsics

INTR = Intrinsics(50.0, 50.0, 16.0, 12.0)


def test_defaults_are_valid_and_documented():
    import os

    import yaml

    p = NodeParams().validate()
    assert p.perception == "network" and p.cloud_stride == 2
    here = os.path.dirname(os.path.abspath(__file__))
    with open(os.path.join(here, "..", "..", "config", "segmentation_node.yaml")) as f:
        documented = yaml.safe_load(f)
    assert NodeParams.from_dict(documented) == p  # the YAML documents every field with its default


@pytest.mark.parametrize(
    "values, key",
    [
        ({"perception": "magic"}, "~perception"),
        ({"cloud_stride": 0}, "~cloud_stride"),
        ({"input_width": 320}, "~input_width"),
        ({"min_depth_m": 5.0, "max_depth_m": 1.0}, "~min_depth_m"),
        ({"bogus": 1}, "~bogus"),
        ({"cloud_stride": "two"}, "~cloud_stride"),
        ({"device": "tpu"}, "~device"),
    ],
)
def test_bad_parameters_name_the_key(values, key):
    with pytest.raises(ParamsError, match=key):
        NodeParams.from_dict(values)


def test_oracle_pipeline_and_bad_input():
    classes = load_semantic_classes()
    pipe = FramePipeline(classes, None, BackProjector(stride=1))
    rgb = np.zeros((24, 32, 3), np.uint8)
    depth = np.full((24, 32), 1000, np.uint16)
    gt = np.zeros((24, 32), np.uint8)
    gt[5:10, 5:10] = 4
    result = pipe.process(rgb, depth, INTR, gt)
    assert result.cloud.size == 24 * 32 and (result.cloud["label"] == 4).sum() == 25
    assert (result.overlay[5:10, 5:10] != 0).any() and (result.overlay[0, 0] == 0).all()
    with pytest.raises(InputError, match="differ in size"):
        pipe.process(rgb, np.zeros((10, 10), np.uint16), INTR, gt)
    with pytest.raises(InputError, match="not in semantic_classes"):
        pipe.process(rgb, depth, INTR, np.full((24, 32), 9, np.uint8))
    with pytest.raises(InputError, match="oracle"):
        pipe.process(rgb, depth, INTR, None)


def test_overlay_blends_class_colour():
    classes = load_semantic_classes()
    labels = np.array([[0, 1]], np.uint8)
    rgb = np.full((1, 2, 3), 100, np.uint8)
    out = overlay(rgb, labels, palette_array(classes), alpha=1.0)
    assert tuple(out[0, 0]) == (100, 100, 100) and tuple(out[0, 1]) == classes.by_id(1).color
