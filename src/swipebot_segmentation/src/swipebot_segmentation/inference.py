"""Inference: RGB image (+ aligned depth for ``rgbd`` models) -> class labels + confidence at the
image's size (ROS-free).

This is the one path from a colour image to labels: the node, the ``evaluate`` CLI and the
latency benchmark all call :meth:`Segmenter.predict`, so the figures measure what the robot runs.
"""

from __future__ import annotations

import warnings

import cv2
import numpy as np
import torch

from .models import INPUTS, depth_channel, load_model_file


class InputError(ValueError):
    """An input image the segmenter cannot use (wrong shape or dtype)."""


class Segmenter:
    """A network in eval mode plus its input size and normalisation."""

    def __init__(
        self,
        model,
        mean,
        std,
        input_size: tuple[int, int],
        device: str = "cpu",
        meta: dict | None = None,
        optimize: bool = False,
    ):
        self.device = torch.device(device)
        self.model = model.to(self.device).eval()
        self.input_size = (int(input_size[0]), int(input_size[1]))
        self.meta = dict(meta or {})
        self.channels = len(mean)
        if self.channels not in INPUTS.values() or len(std) != self.channels:
            raise ValueError("mean/std must have 3 (rgb) or 4 (rgbd) values, got %d/%d" % (len(mean), len(std)))
        self.uses_depth = self.channels == INPUTS["rgbd"]
        self._forward = self.model
        if optimize:
            self._forward = self._optimized()
        # Normalisation folded into one multiply-add on uint8 input: (x / 255 - mean) / std.
        mean_t = torch.tensor(mean, dtype=torch.float32, device=self.device).view(1, -1, 1, 1)
        std_t = torch.tensor(std, dtype=torch.float32, device=self.device).view(1, -1, 1, 1)
        self._scale = 1.0 / (255.0 * std_t)
        self._shift = -mean_t / std_t
        bias = self.meta.get("logit_bias")
        self._logit_bias = (
            torch.tensor(bias, dtype=torch.float32, device=self.device).view(1, -1, 1, 1)
            if bias and any(bias)
            else None
        )

    def _optimized(self):
        """The network traced at the input size, frozen and optimised for inference (batch-norm
        folded into the convolutions, fused ops): about a third faster on CPU, same outputs."""
        w, h = self.input_size
        example = torch.zeros(1, self.channels, h, w, device=self.device)
        with torch.inference_mode(), warnings.catch_warnings():
            warnings.simplefilter("ignore")
            traced = torch.jit.trace(self.model, example, strict=False)
            return torch.jit.optimize_for_inference(torch.jit.freeze(traced))

    @classmethod
    def from_file(cls, path: str, class_names=None, device="cpu", input_size=None, optimize=False) -> Segmenter:
        """Load a model file (see ``models``); ``input_size`` None = the size it was trained at."""
        model, meta = load_model_file(path, class_names)
        size = tuple(input_size) if input_size else tuple(meta["input_size"])
        return cls(model, meta["mean"], meta["std"], size, device, meta, optimize)

    @torch.inference_mode()
    def logits(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> torch.Tensor:
        """The network's (1, C, h, w) logits at the input size for an HxWx3 uint8 RGB image, plus the model
        file's ``logit_bias`` (labels, confidence and the evaluated cross-entropy all come from these).

        ``depth`` (uint16 mm or float m, aligned to ``rgb``, same size) is required by an ``rgbd``
        model and ignored by an ``rgb`` one.
        """
        if rgb.ndim != 3 or rgb.shape[2] != 3 or rgb.dtype != np.uint8:
            raise InputError("expected an HxWx3 uint8 RGB image, got shape %s dtype %s" % (rgb.shape, rgb.dtype))
        w, h = self.input_size
        image = rgb if rgb.shape[:2] == (h, w) else cv2.resize(rgb, (w, h), interpolation=cv2.INTER_AREA)
        if self.uses_depth:
            if depth is None:
                raise InputError("this model takes colour and depth (inputs rgbd): no depth image given")
            if depth.shape != rgb.shape[:2]:
                raise InputError("depth %s and colour %s differ in size" % (depth.shape, rgb.shape[:2]))
            if depth.shape != (h, w):  # nearest: never blends a surface with no return or with another surface
                depth = cv2.resize(depth, (w, h), interpolation=cv2.INTER_NEAREST)
            image = np.dstack([image, depth_channel(depth)])
        x = torch.from_numpy(np.ascontiguousarray(image)).to(self.device).permute(2, 0, 1).unsqueeze(0).float()
        out = self._forward(x * self._scale + self._shift)["out"]
        return out if self._logit_bias is None else out + self._logit_bias

    @staticmethod
    def labels_from_logits(logits: torch.Tensor, out_hw: tuple[int, int]) -> tuple[np.ndarray, np.ndarray]:
        """Argmax labels (uint8) and their softmax probability (float32), nearest-resized to ``out_hw``."""
        conf, labels = torch.softmax(logits, dim=1).max(dim=1)
        labels = labels[0].to(torch.uint8).cpu().numpy()
        conf = conf[0].float().cpu().numpy()
        h, w = out_hw
        if labels.shape != (h, w):
            labels = cv2.resize(labels, (w, h), interpolation=cv2.INTER_NEAREST)
            conf = cv2.resize(conf, (w, h), interpolation=cv2.INTER_NEAREST)
        return labels, conf

    def predict(self, rgb: np.ndarray, depth: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
        """Labels (uint8 class ids) and confidence (float32 softmax probability) at ``rgb``'s size.

        The network runs at ``input_size``; its outputs are resized back with nearest neighbour
        (labels stay class ids). ``depth``: see :meth:`logits`.
        """
        return self.labels_from_logits(self.logits(rgb, depth), rgb.shape[:2])


def palette_array(classes) -> np.ndarray:
    """(256, 3) uint8 RGB colour per label value (from semantic_classes.yaml; unused ids black)."""
    return np.asarray(classes.palette(), dtype=np.uint8)


def overlay(rgb: np.ndarray, labels: np.ndarray, palette: np.ndarray, alpha: float = 0.5) -> np.ndarray:
    """``rgb`` with the class colour blended in (weight ``alpha``) on every non-background pixel."""
    if labels.shape != rgb.shape[:2]:
        raise InputError("labels %s and image %s differ in size" % (labels.shape, rgb.shape[:2]))
    labels = np.ascontiguousarray(labels, dtype=np.uint8)
    # cv2 (LUT, addWeighted, copyTo) instead of numpy fancy indexing: ~5x faster at 640x480.
    colours = cv2.LUT(cv2.merge([labels, labels, labels]), palette.reshape(256, 1, 3))
    blend = cv2.addWeighted(rgb, 1.0 - alpha, colours, alpha, 0.0)
    out = rgb.copy()
    cv2.copyTo(blend, (labels != 0).view(np.uint8), out)
    return out
