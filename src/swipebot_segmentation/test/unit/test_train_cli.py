"""The train / evaluate CLIs on a tiny generated dataset: epochs, resume, outputs, figures."""

import json
import os

import numpy as np

from swipebot_segmentation import evaluate, train
from swipebot_segmentation.dataset import DatasetWriter, class_cardinality, read_sample, read_split
from swipebot_segmentation.models import load_model_file

NAMES = ["background", "box", "trash_can", "food_trolley", "glass_vase"]


def tiny_dataset(root, n=6, size=(48, 32)):
    rng = np.random.default_rng(0)
    writer = DatasetWriter(root, 5, {"generator": "test", "seed": 0, "size": list(size)})
    for i in range(n):
        rgb = rng.integers(0, 60, (size[1], size[0], 3), dtype=np.uint8)
        labels = np.zeros((size[1], size[0]), np.uint8)
        labels[8:24, 10:30] = 1 + i % 4
        rgb[labels > 0] = 200
        depth = np.full(labels.shape, 1.25, np.float32)
        split = ["train", "train", "val", "test"][i % 4] if i > 1 else "train"
        writer.add(i, split, rgb, labels, depth)
    return writer.close()


def test_dataset_layout_round_trip(tmp_path):
    manifest = tiny_dataset(str(tmp_path))
    assert manifest["format"] == "swipebot_segmentation/dataset/1" and manifest["count"] == 6
    ids = read_split(str(tmp_path), "train")
    rgb, labels, depth = read_sample(str(tmp_path), ids[0], depth=True)
    assert rgb.shape == (32, 48, 3) and labels.max() > 0
    np.testing.assert_allclose(depth, 1.25)  # millimetre PNG
    counts = class_cardinality([str(tmp_path)], "train", 5)
    assert counts.sum() == len(ids) * 32 * 48


def test_train_resume_and_evaluate(tmp_path):
    data = str(tmp_path / "data")
    tiny_dataset(data)
    out = str(tmp_path / "run")
    common = ["--data", data, "--input-size", "48", "32", "--batch-size", "2", "--lr", "0.01", "--workers", "0"]
    common += ["--output-dir", out, "--no-progress", "--threads", "1", "--seed", "3"]
    assert train.main(common + ["--epochs", "1"]) == 0
    assert train.main(common + ["--epochs", "2", "--resume", os.path.join(out, "checkpoint.pth")]) == 0
    with open(os.path.join(out, "history.json")) as f:
        history = json.load(f)["history"]
    assert [h["epoch"] for h in history] == [0, 1]
    assert all(len(h["val_iou"]) == 5 and h["val_ce"] > 0 for h in history)
    assert os.path.getsize(os.path.join(out, "curves.png")) > 1000
    _model, meta = load_model_file(os.path.join(out, "model_last.pt"), NAMES)
    assert meta["info"]["epochs"] == 2 and meta["input_size"] == [48, 32]
    # The class weighting is undone at inference: logit_bias = -log(weight).
    weights = np.array(meta["info"]["class_weights"])
    expected = np.where(weights > 0, -np.log(np.where(weights > 0, weights, 1.0)), 0.0)  # 0: class not in the data
    np.testing.assert_allclose(meta["logit_bias"], expected, rtol=1e-5, atol=1e-6)
    ev = str(tmp_path / "eval")
    assert (
        evaluate.main(
            ["--model", os.path.join(out, "model_last.pt"), "--data", data, "--output-dir", ev, "--no-progress"]
        )
        == 0
    )
    with open(os.path.join(ev, "metrics.json")) as f:
        metrics = json.load(f)
    assert metrics["images"] == 1 and set(metrics["iou"]) == set(NAMES)
    assert np.array(metrics["confusion_matrix"]).sum() == 32 * 48
    assert os.path.exists(os.path.join(ev, "confusion_matrix.png"))
    # Depth 1.25 m everywhere: the figures over the pixels with a depth return are the same.
    assert metrics["with_depth"]["pixel_fraction"] == 1.0
    assert metrics["with_depth"]["confusion_matrix"] == metrics["confusion_matrix"]


class _FixedSegmenter:
    """Duck-typed Segmenter that labels every pixel 1 (logits at the image's size)."""

    uses_depth = False

    def logits(self, rgb, depth=None):
        import torch

        out = torch.zeros(1, 5, *rgb.shape[:2])
        out[:, 1] = 1.0
        return out

    @staticmethod
    def labels_from_logits(logits, out_hw):
        return logits.argmax(1)[0].numpy().astype(np.uint8), None


def test_the_figures_with_depth_count_only_the_pixels_with_a_depth_return():
    labels = np.zeros((4, 6), np.uint8)
    labels[:, 3:] = 1  # right half box, left half background; everything predicted box
    depth = np.full(labels.shape, 1.5, np.float32)
    depth[:, :2] = 0.0  # two columns of background with no return
    ev = evaluate.evaluate_model(_FixedSegmenter(), [(np.zeros((4, 6, 3), np.uint8), labels, depth)], 5, False)
    np.testing.assert_array_equal(ev.confmat.numpy()[:2, :2], [[0, 12], [0, 12]])
    np.testing.assert_array_equal(ev.confmat_with_depth.numpy()[:2, :2], [[0, 4], [0, 12]])
    assert ev.confmat_with_depth.iou()[1] == 12 / 16 and ev.confmat.iou()[1] == 0.5
    # Without depth there are no such figures.
    assert (
        evaluate.evaluate_model(
            _FixedSegmenter(), [(np.zeros((4, 6, 3), np.uint8), labels)], 5, False
        ).confmat_with_depth
        is None
    )
