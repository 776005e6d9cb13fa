"""Model files: round trip, wrong class count / corrupt file rejected with the reason; one training
step on a tiny batch lowers the loss; transforms keep masks as class ids."""

import numpy as np
import pytest
import torch

from swipebot_segmentation import transforms as T
from swipebot_segmentation.inference import Segmenter
from swipebot_segmentation.models import ModelFileError, build_model, load_model_file, save_model_file, set_logit_bias
from swipebot_segmentation.presets import SegmentationPresetTrain
from swipebot_segmentation.train import criterion

NAMES = ["background", "box", "trash_can", "food_trolley", "glass_vase"]


@pytest.fixture(scope="module")
def tiny_model_file(tmp_path_factory):
    torch.manual_seed(0)
    model = build_model("lraspp_mobilenet_v3_large", len(NAMES)).eval()
    path = str(tmp_path_factory.mktemp("m") / "m.pt")
    save_model_file(path, model, "lraspp_mobilenet_v3_large", NAMES, (64, 48), info={"epochs": 0})
    return path, model


def test_model_file_round_trip(tiny_model_file):
    path, model = tiny_model_file
    loaded, meta = load_model_file(path, NAMES)
    assert meta["arch"] == "lraspp_mobilenet_v3_large" and meta["input_size"] == [64, 48]
    x = torch.rand(1, 3, 48, 64)
    with torch.no_grad():
        torch.testing.assert_close(loaded(x)["out"], model(x)["out"])
    seg = Segmenter.from_file(path, NAMES)
    labels, conf = seg.predict(np.zeros((96, 128, 3), np.uint8))
    assert labels.shape == (96, 128) and labels.dtype == np.uint8 and labels.max() < 5
    assert conf.shape == (96, 128) and (conf > 0).all() and (conf <= 1).all()


def test_optimized_segmenter_matches_eager(tiny_model_file):
    path, _ = tiny_model_file
    rgb = np.random.default_rng(0).integers(0, 255, (48, 64, 3), dtype=np.uint8)
    eager = Segmenter.from_file(path, NAMES)
    fast = Segmenter.from_file(path, NAMES, optimize=True)
    torch.testing.assert_close(fast.logits(rgb), eager.logits(rgb), rtol=1e-3, atol=1e-3)


def test_wrong_class_count_and_corrupt_file(tiny_model_file, tmp_path):
    path, _ = tiny_model_file
    with pytest.raises(ModelFileError, match="5 classes but semantic_classes.yaml has 3"):
        load_model_file(path, NAMES[:3])
    with pytest.raises(ModelFileError, match="differ"):
        load_model_file(path, ["background", "a", "b", "c", "d"])
    bad = tmp_path / "bad.pt"
    bad.write_bytes(b"\x00garbage")
    with pytest.raises(ModelFileError, match="corrupt"):
        load_model_file(str(bad))
    with pytest.raises(ModelFileError, match="no such file"):
        load_model_file(str(tmp_path / "missing.pt"))
    torch.save({"state_dict": {}}, tmp_path / "other.pt")
    with pytest.raises(ModelFileError, match="missing"):
        load_model_file(str(tmp_path / "other.pt"))


def test_one_training_step_lowers_the_loss():
    torch.manual_seed(0)
    model = build_model("lraspp_mobilenet_v3_large", 3)
    model.train()
    image = torch.rand(2, 3, 64, 64)
    target = torch.zeros(2, 64, 64, dtype=torch.long)
    target[:, 16:48, 16:48] = 1
    target[:, 0:8, :] = 255
    weight = torch.tensor([0.5, 2.0, 1.0])
    opt = torch.optim.SGD(model.parameters(), lr=0.05, momentum=0.9)
    before = criterion(model(image), target, weight)
    opt.zero_grad()
    before.backward()
    opt.step()
    model.eval()  # batch-norm statistics fixed: compare the same function before and after
    with torch.no_grad():
        after = criterion(model(image), target, weight)
        model.train(False)
    assert torch.isfinite(before) and after.item() < before.item()


def test_paired_transforms_keep_class_ids():
    import random

    random.seed(0)
    image = torch.randint(0, 255, (3, 48, 64), dtype=torch.uint8)
    mask = torch.zeros(48, 64, dtype=torch.long)
    mask[10:30, 10:40] = 3
    preset = SegmentationPresetTrain((32, 24))
    for _ in range(5):
        img, m = preset(image, mask)
        assert img.shape == (3, 24, 32) and img.dtype == torch.float32
        assert m.shape == (24, 32) and set(torch.unique(m).tolist()) <= {0, 3, 255}
    crop_img, crop_mask = T.RandomCrop((16, 12))(image, mask)
    assert crop_img.shape == (3, 12, 16) and crop_mask.shape == (12, 16)
    big_img, big_mask = T.RandomCrop((80, 50))(image, mask)  # larger than the image: padded, mask ignored
    assert big_img.shape == (3, 50, 80) and (big_mask == 255).sum() == 80 * 50 - 64 * 48
    rot_img, rot_mask = T.RandomAffine(degrees=30, translate=0.2, scale=(0.8, 0.9), p=1.0)(image, mask)
    assert (rot_mask == 255).any()  # pixels brought in from outside are ignored, not background
    assert set(torch.unique(rot_mask).tolist()) <= {0, 3, 255}


def test_logit_bias_is_added_to_the_logits_and_checked(tiny_model_file, tmp_path):
    path, _ = tiny_model_file
    rgb = np.random.default_rng(1).integers(0, 255, (48, 64, 3), dtype=np.uint8)
    plain = Segmenter.from_file(path, NAMES)
    biased_path = str(tmp_path / "biased.pt")
    set_logit_bias(path, [0.0, 0.0, 0.0, 0.0, 100.0], biased_path)
    biased = Segmenter.from_file(biased_path, NAMES)
    torch.testing.assert_close(biased.logits(rgb)[:, :4], plain.logits(rgb)[:, :4])
    torch.testing.assert_close(biased.logits(rgb)[:, 4] - 100.0, plain.logits(rgb)[:, 4])
    labels, conf = biased.predict(rgb)
    assert (labels == 4).all() and (conf > 0.99).all()
    assert load_model_file(path, NAMES)[1]["logit_bias"] == [0.0] * 5  # the original file is untouched
    with pytest.raises(ValueError, match="5 values"):
        set_logit_bias(path, [0.0, 1.0], str(tmp_path / "short.pt"))
    data = torch.load(path, weights_only=True)
    data["logit_bias"] = [0.0, 0.0, float("nan"), 0.0, 0.0]
    torch.save(data, tmp_path / "nan.pt")
    with pytest.raises(ModelFileError, match="logit_bias needs 5 finite values"):
        load_model_file(str(tmp_path / "nan.pt"), NAMES)
