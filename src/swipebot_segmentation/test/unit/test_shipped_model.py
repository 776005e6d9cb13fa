"""The shipped models load (weights_only) and label rendered held-out test images above a floor.

Every file in the package's models/ folder (the default and any other file shipped beside it).

The images are 640x480 robot-camera renders from the test split (scene seeds no training set
used), run through the node's own inference path (the default, stage 8, scores mIoU 75 %, background 88 % on
them). The floors catch a broken or wrong model (untrained: mIoU < 20 %), not a small regression.
"""

import glob
import os

import numpy as np
import pytest
import torch

from swipebot_segmentation.dataset import read_sample, read_split
from swipebot_segmentation.inference import Segmenter
from swipebot_segmentation.metrics import ConfusionMatrix
from swipebot_segmentation.models import INPUTS
from swipebot_segmentation.params import DEFAULT_MODEL

NAMES = ["background", "box", "trash_can", "food_trolley", "glass_vase"]
SAMPLE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "scenes_test_sample")
MIOU_FLOOR = 0.30
BACKGROUND_FLOOR = 0.60
SHIPPED = sorted(glob.glob(os.path.join(os.path.dirname(DEFAULT_MODEL), "*.pt")))


def test_the_default_model_is_shipped():
    assert DEFAULT_MODEL in SHIPPED, SHIPPED


@pytest.mark.parametrize("model", SHIPPED, ids=os.path.basename)
def test_shipped_model_metadata_and_size(model):
    assert os.path.getsize(model) <= 20 * 1024 * 1024
    data = torch.load(model, map_location="cpu", weights_only=True)
    assert data["arch"] == "lraspp_mobilenet_v3_large" and data["class_names"] == NAMES
    channels = INPUTS[data.get("inputs", "rgb")]
    assert data["input_size"] == [320, 240] and len(data["mean"]) == channels and len(data["std"]) == channels


@pytest.mark.parametrize("model", SHIPPED, ids=os.path.basename)
def test_shipped_model_labels_rendered_test_images(model):
    torch.set_num_threads(1)
    seg = Segmenter.from_file(model, NAMES)
    cm = ConfusionMatrix(len(NAMES))
    for sid in read_split(SAMPLE, "test"):
        rgb, labels, depth = read_sample(SAMPLE, sid, depth=True)
        assert rgb.shape == (480, 640, 3) and depth.shape == (480, 640)
        pred, conf = seg.predict(rgb, depth)  # depth is used by an rgbd model, ignored by an rgb one
        assert pred.shape == labels.shape and ((conf > 0) & (conf <= 1.0 + 1e-6)).all()
        cm.update(
            torch.from_numpy(labels.astype(np.int64)).flatten(), torch.from_numpy(pred.astype(np.int64)).flatten()
        )
    iou = cm.iou()
    present = [c for c in range(len(NAMES)) if np.isfinite(iou[c])]
    assert iou[0] >= BACKGROUND_FLOOR, iou
    assert np.mean(iou[present]) >= MIOU_FLOOR, iou
