"""Segmentation metrics: confusion matrix -> per-class IoU, per-class cross-entropy (ROS-free).

IoU of class c = TP / (TP + FP + FN) from the confusion matrix (rows = ground truth, columns =
prediction). Cross-entropy of class c (the paper's Table I "CE") = mean of -log p(c) over the
pixels whose ground truth is c. Pixels labelled 255 (ignore) count in neither.
"""

from __future__ import annotations

import numpy as np
import torch
import torch.nn.functional as nnf

from .transforms import IGNORE


def iou_from_confusion(cm: np.ndarray) -> np.ndarray:
    """Per-class IoU (NaN for a class absent from both ground truth and prediction)."""
    cm = np.asarray(cm, dtype=np.float64)
    tp = np.diag(cm)
    union = cm.sum(0) + cm.sum(1) - tp
    with np.errstate(invalid="ignore", divide="ignore"):
        return np.where(union > 0, tp / union, np.nan)


def pixel_accuracy(cm: np.ndarray) -> float:
    cm = np.asarray(cm, dtype=np.float64)
    return float(np.diag(cm).sum() / max(cm.sum(), 1.0))


class ConfusionMatrix:
    """Accumulates a (num_classes x num_classes) int64 confusion matrix on the tensors' device."""

    def __init__(self, num_classes: int):
        self.num_classes = int(num_classes)
        self.mat = None

    def update(self, target: torch.Tensor, pred: torch.Tensor) -> None:
        n = self.num_classes
        if self.mat is None:
            self.mat = torch.zeros((n, n), dtype=torch.int64, device=target.device)
        k = (target >= 0) & (target < n)
        idx = n * target[k].to(torch.int64) + pred[k].to(torch.int64)
        self.mat += torch.bincount(idx, minlength=n * n).reshape(n, n)

    def reduce_from_all_processes(self) -> None:
        if self.mat is not None and torch.distributed.is_available() and torch.distributed.is_initialized():
            torch.distributed.all_reduce(self.mat)

    def numpy(self) -> np.ndarray:
        if self.mat is None:
            return np.zeros((self.num_classes, self.num_classes), dtype=np.int64)
        return self.mat.cpu().numpy()

    def iou(self) -> np.ndarray:
        return iou_from_confusion(self.numpy())


class ClassCrossEntropy:
    """Per-class mean cross-entropy of the logits, grouped by ground-truth class."""

    def __init__(self, num_classes: int):
        self.num_classes = int(num_classes)
        self.sum = torch.zeros(self.num_classes, dtype=torch.float64)
        self.count = torch.zeros(self.num_classes, dtype=torch.float64)

    def update(self, logits: torch.Tensor, target: torch.Tensor) -> None:
        """``logits`` (N, C, H, W) at the target's size, ``target`` (N, H, W) ids (255 ignored)."""
        ce = nnf.cross_entropy(logits.float(), target.long(), ignore_index=IGNORE, reduction="none")
        keep = target != IGNORE
        t = target[keep].long().cpu()
        self.sum += torch.bincount(t, weights=ce[keep].double().cpu(), minlength=self.num_classes)
        self.count += torch.bincount(t, minlength=self.num_classes).double()

    def reduce_from_all_processes(self) -> None:
        if torch.distributed.is_available() and torch.distributed.is_initialized():
            both = torch.stack([self.sum, self.count])
            device = "cuda" if torch.distributed.get_backend() == "nccl" else "cpu"
            both = both.to(device)
            torch.distributed.all_reduce(both)
            self.sum, self.count = both[0].cpu(), both[1].cpu()

    def per_class(self) -> np.ndarray:
        with np.errstate(invalid="ignore", divide="ignore"):
            return np.where(self.count.numpy() > 0, (self.sum / self.count).numpy(), np.nan)

    def mean(self) -> float:
        return float(self.sum.sum() / self.count.sum().clamp(min=1))


def class_weights(pixel_counts, mode: str = "median", max_weight: float = 10.0) -> np.ndarray:
    """Cross-entropy weights from class cardinality (pixel counts per class of the training set).

    ``inverse``: w_c = 1 / f_c normalised to mean 1 over present classes; ``median``: median
    frequency balancing, w_c = median(f) / f_c (Eigen & Fergus); ``sqrt``: the square root of
    ``median``; ``none``: all 1. Weights are clipped to ``max_weight``; absent classes get 0.
    """
    counts = np.asarray(pixel_counts, dtype=np.float64)
    present = counts > 0
    if mode == "none" or not present.any():
        return np.ones_like(counts)
    freq = np.where(present, counts / counts.sum(), 0.0)
    w = np.zeros_like(counts)
    if mode == "inverse":
        w[present] = 1.0 / freq[present]
        w[present] /= w[present].mean()
    elif mode in ("median", "sqrt"):
        w[present] = np.median(freq[present]) / freq[present]
        if mode == "sqrt":
            w[present] = np.sqrt(w[present])
    else:
        raise ValueError("unknown class weight mode %r (inverse, median, sqrt, none)" % mode)
    return np.minimum(w, max_weight)
