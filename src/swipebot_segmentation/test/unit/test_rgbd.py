"""RGB-D networks: the depth channel's encoding, a colour network widened to colour + depth computes what
it did, the segmenter asks for depth, transforms move depth with the colour but never shift its
intensity, and composites carry no depth."""

import json
import random

import cv2
import numpy as np
import pytest
import torch

from swipebot_segmentation import transforms as T
from swipebot_segmentation.dataset import SegmentationFolder
from swipebot_segmentation.inference import InputError, Segmenter
from swipebot_segmentation.models import (
    ModelFileError,
    build_model,
    depth_channel,
    init_from_checkpoint,
    input_normalisation,
    load_model_file,
    save_model_file,
)
from swipebot_segmentation.presets import SegmentationPresetTrain

NAMES = ["background", "box", "trash_can", "food_trolley", "glass_vase"]
ARCH = "lraspp_mobilenet_v3_large"


@pytest.fixture(scope="module")
def rgb_file(tmp_path_factory):
    torch.manual_seed(0)
    model = build_model(ARCH, len(NAMES)).eval()
    path = str(tmp_path_factory.mktemp("m") / "rgb.pt")
    save_model_file(path, model, ARCH, NAMES, (64, 48))
    return path


def test_depth_channel_is_inverse_depth_with_no_return_as_zero():
    metres = np.array([[1.0, 0.25, 0.1, 2.0], [0.0, np.nan, np.inf, 4.0]], np.float32)
    channel = depth_channel(metres)
    assert channel.dtype == np.uint8
    np.testing.assert_array_equal(channel, [[64, 255, 255, 32], [0, 0, 0, 16]])
    millimetres = np.array([[1000, 250, 100, 2000], [0, 0, 0, 4000]], np.uint16)
    np.testing.assert_array_equal(depth_channel(millimetres), channel)


def test_a_colour_network_widened_to_rgbd_computes_the_same(rgb_file, tmp_path):
    wide = build_model(ARCH, len(NAMES), in_channels=4)
    copied, total = init_from_checkpoint(wide, rgb_file)
    assert copied == total  # the widened first convolution is copied too, its depth weights zero
    mean, std = input_normalisation("rgbd")
    path = str(tmp_path / "rgbd.pt")
    save_model_file(path, wide.eval(), ARCH, NAMES, (64, 48), mean, std, inputs="rgbd")
    model, meta = load_model_file(path, NAMES)
    assert meta["inputs"] == "rgbd" and len(meta["mean"]) == 4
    colour, rgbd = Segmenter.from_file(rgb_file, NAMES), Segmenter.from_file(path, NAMES)
    assert not colour.uses_depth and rgbd.uses_depth
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (96, 128, 3), dtype=np.uint8)
    depth = rng.uniform(0.3, 5.0, (96, 128)).astype(np.float32)
    torch.testing.assert_close(rgbd.logits(rgb, depth), colour.logits(rgb), rtol=1e-4, atol=1e-4)
    # Once trained, depth changes the answer: the depth weights are live parameters of the first convolution.
    with torch.no_grad():
        stem = next(m for m in model.modules() if isinstance(m, torch.nn.Conv2d))
        assert stem.in_channels == 4
        stem.weight[:, 3] = 1.0
    moved = Segmenter(model, mean, std, (64, 48))
    assert not torch.allclose(moved.logits(rgb, depth), moved.logits(rgb, 2.0 * depth))


def test_the_rgbd_segmenter_asks_for_aligned_depth(rgb_file, tmp_path):
    wide = build_model(ARCH, len(NAMES), in_channels=4).eval()
    mean, std = input_normalisation("rgbd")
    seg = Segmenter(wide, mean, std, (64, 48))
    rgb = np.zeros((48, 64, 3), np.uint8)
    with pytest.raises(InputError, match="no depth image"):
        seg.predict(rgb)
    with pytest.raises(InputError, match="differ in size"):
        seg.predict(rgb, np.ones((24, 32), np.float32))
    labels, conf = seg.predict(rgb, np.full((48, 64), np.nan, np.float32))  # no return anywhere: still labels
    assert labels.shape == (48, 64) and np.isfinite(conf).all()
    # The colour segmenter ignores depth.
    assert Segmenter.from_file(rgb_file, NAMES).predict(rgb, None)[0].shape == (48, 64)
    # A file whose normalisation does not fit its inputs is refused with the reason.
    bad = tmp_path / "bad.pt"
    data = torch.load(rgb_file, weights_only=True)
    data["inputs"] = "rgbd"
    torch.save(data, bad)
    with pytest.raises(ModelFileError, match="rgbd inputs need 4 mean/std values"):
        load_model_file(str(bad), NAMES)


def test_transforms_move_depth_with_colour_and_keep_its_values():
    random.seed(1)
    image = torch.randint(0, 255, (4, 48, 64), dtype=torch.uint8)
    mask = torch.zeros(48, 64, dtype=torch.long)
    out, _ = T.RandomIntensity(brightness=0.5, contrast=0.5, saturation=0.5, p=1.0)(image, mask)
    assert torch.equal(out[3], image[3]) and not torch.equal(out[:3], image[:3])
    dropped, _ = T.RandomDepthDrop(p=1.0)(image, mask)
    assert (dropped[3] == 0).all() and torch.equal(dropped[:3], image[:3]) and image[3].any()
    flipped, _ = T.RandomHorizontalFlip(p=1.0)(image, mask)
    assert torch.equal(flipped[3], image[3].flip(-1))
    mean, std = input_normalisation("rgbd")
    img, m = SegmentationPresetTrain((32, 24), mean, std, crop_size=(16, 12))(image, mask)
    assert img.shape == (4, 12, 16) and img.dtype == torch.float32 and m.shape == (12, 16)


def _folder(root, generator):
    for sub in ("rgb", "labels", "depth", "splits"):
        (root / sub).mkdir(parents=True)
    cv2.imwrite(str(root / "rgb" / "000000.png"), np.full((8, 8, 3), 100, np.uint8))
    cv2.imwrite(str(root / "labels" / "000000.png"), np.ones((8, 8), np.uint8))
    cv2.imwrite(str(root / "depth" / "000000.png"), np.full((8, 8), 2000, np.uint16))
    (root / "splits" / "train.txt").write_text("000000\n")
    (root / "manifest.json").write_text(json.dumps({"generator": generator}))
    return str(root)


def test_scene_renders_carry_depth_and_composites_none(tmp_path):
    scene = SegmentationFolder(_folder(tmp_path / "s", "scenes"), "train", depth=True)
    image, mask = scene[0]
    assert image.shape == (4, 8, 8) and (image[3] == 32).all() and (image[0] == 100).all()
    composite = SegmentationFolder(_folder(tmp_path / "c", "composite"), "train", depth=True)
    assert (composite[0][0][3] == 0).all()  # the background's depth is not the pasted objects'
    assert SegmentationFolder(str(tmp_path / "s"), "train")[0][0].shape == (3, 8, 8)
