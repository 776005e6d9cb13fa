"""One frame end to end: colour + aligned depth (+ ground truth labels) -> labels, overlay, cloud.

ROS-free; the node, the latency benchmark and the tests run exactly this code.
"""

from __future__ import annotations

import dataclasses
import time

import numpy as np

from .inference import InputError, Segmenter, overlay, palette_array
from .projection import BackProjector, Intrinsics


@dataclasses.dataclass
class FrameResult:
    labels: np.ndarray  # uint8 HxW class ids, the colour image's size
    confidence: np.ndarray | None  # float32 HxW softmax probability of the label (None in oracle mode = 1.0)
    overlay: np.ndarray | None  # uint8 HxWx3 RGB (None when not asked for)
    cloud: np.ndarray  # POINT_DTYPE records
    inference_s: float = 0.0
    total_s: float = 0.0


class FramePipeline:
    """Labels from the network (``segmenter``) or, in oracle mode, from the given ground truth."""

    def __init__(self, classes, segmenter: Segmenter | None, projector: BackProjector, overlay_alpha: float = 0.5):
        self.segmenter = segmenter
        self.projector = projector
        self.palette = palette_array(classes)
        self.valid_ids = np.zeros(256, dtype=bool)
        self.valid_ids[classes.ids] = True
        self.overlay_alpha = float(overlay_alpha)

    def process(
        self,
        rgb: np.ndarray,
        depth: np.ndarray,
        intr: Intrinsics,
        gt_labels: np.ndarray | None = None,
        with_overlay: bool = True,
    ) -> FrameResult:
        start = time.perf_counter()
        if rgb.ndim != 3 or rgb.shape[2] != 3:
            raise InputError("colour image must be HxWx3, got shape %s" % (rgb.shape,))
        if depth.shape != rgb.shape[:2]:
            raise InputError(
                "aligned depth %dx%d and colour %dx%d differ in size (is the depth aligned to colour?)"
                % (depth.shape[1], depth.shape[0], rgb.shape[1], rgb.shape[0])
            )
        confidence = None
        if gt_labels is None:
            if self.segmenter is None:
                raise InputError("no ground-truth labels in oracle mode")
            labels, confidence = self.segmenter.predict(rgb, depth)
        else:
            if gt_labels.shape != depth.shape:
                raise InputError(
                    "ground-truth labels %dx%d and depth %dx%d differ in size"
                    % (gt_labels.shape[1], gt_labels.shape[0], depth.shape[1], depth.shape[0])
                )
            if gt_labels.dtype != np.uint8:
                raise InputError("ground-truth labels must be uint8 class ids, got %s" % gt_labels.dtype)
            if not self.valid_ids[np.bincount(gt_labels.reshape(-1), minlength=256) > 0].all():
                unknown = sorted(set(np.unique(gt_labels).tolist()) - set(np.flatnonzero(self.valid_ids).tolist()))
                raise InputError("ground-truth labels contain ids %s not in semantic_classes.yaml" % unknown)
            labels = gt_labels
        inference_s = time.perf_counter() - start
        cloud = self.projector.labelled_cloud(depth, labels, intr, confidence)
        over = overlay(rgb, labels, self.palette, self.overlay_alpha) if with_overlay else None
        return FrameResult(labels, confidence, over, cloud, inference_s, time.perf_counter() - start)
