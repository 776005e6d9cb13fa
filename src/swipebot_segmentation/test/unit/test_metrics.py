"""IoU / CE on a known confusion matrix; class-cardinality weights."""

import math

import numpy as np
import torch

from swipebot_segmentation.metrics import ClassCrossEntropy, ConfusionMatrix, class_weights, iou_from_confusion


def test_iou_of_a_known_confusion_matrix():
    cm = np.array([[50, 2, 3], [4, 20, 1], [0, 0, 0]])
    iou = iou_from_confusion(cm)
    assert math.isclose(iou[0], 50 / (50 + 2 + 3 + 4), rel_tol=1e-12)
    assert math.isclose(iou[1], 20 / (20 + 4 + 1 + 2), rel_tol=1e-12)
    assert iou[2] == 0.0  # predicted (3 + 1 pixels) but never true: IoU 0, not NaN
    assert np.isnan(iou_from_confusion(np.array([[5, 0], [0, 0]]))[1])


def test_confusion_matrix_ignores_255():
    target = torch.tensor([0, 0, 1, 1, 255, 2])
    pred = torch.tensor([0, 1, 1, 1, 0, 0])
    cm = ConfusionMatrix(3)
    cm.update(target, pred)
    np.testing.assert_array_equal(cm.numpy(), [[1, 1, 0], [0, 2, 0], [1, 0, 0]])


def test_per_class_cross_entropy():
    # two pixels of class 0 with p(0) = 0.5 and 0.25, one of class 1 with p(1) = 0.5, one ignored
    probs = torch.tensor([[0.5, 0.5], [0.25, 0.75], [0.5, 0.5], [0.9, 0.1]])
    logits = probs.log().T.reshape(1, 2, 1, 4)
    target = torch.tensor([[[0, 0, 1, 255]]])
    ce = ClassCrossEntropy(2)
    ce.update(logits, target)
    per_class = ce.per_class()
    assert math.isclose(per_class[0], (math.log(2) + math.log(4)) / 2, rel_tol=1e-6)
    assert math.isclose(per_class[1], math.log(2), rel_tol=1e-6)
    assert math.isclose(ce.mean(), (2 * math.log(2) + math.log(4)) / 3, rel_tol=1e-6)


def test_class_weights_from_cardinality():
    counts = [900, 90, 10, 0]
    w = class_weights(counts, "median", max_weight=100.0)
    # median frequency of the present classes is 0.09
    np.testing.assert_allclose(w, [0.09 / 0.9, 1.0, 0.09 / 0.01, 0.0])
    assert class_weights(counts, "median", max_weight=5.0)[2] == 5.0
    inv = class_weights(counts, "inverse", max_weight=1e9)
    assert math.isclose(inv[:3].mean(), 1.0) and inv[2] > inv[1] > inv[0]
    np.testing.assert_array_equal(class_weights(counts, "none"), 1.0)
