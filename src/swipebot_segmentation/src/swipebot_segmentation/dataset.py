"""The dataset layout written by ``generate_data`` and read by ``train`` / ``evaluate`` (ROS-free).

::

    <root>/manifest.json        what made it: generator, seed, command, size, classes, counts,
                                per-split pixel count per class (class cardinality), intrinsics
    <root>/rgb/<id>.png         8-bit RGB colour image
    <root>/labels/<id>.png      8-bit single channel, class ids of semantic_classes.yaml (255 = ignore)
    <root>/depth/<id>.png       16-bit single channel, depth in millimetres aligned to rgb (0 = no return;
                                composites carry the background's depth and 0 under pasted cut-outs)
    <root>/splits/<split>.txt   sample ids, one per line (train, val, test)

``<id>`` is a zero-padded index (``000042``). Any folder in this layout works, e.g. real images
labelled by hand.
"""

from __future__ import annotations

import json
import os

import cv2
import numpy as np
import torch

from .models import depth_channel

FORMAT = "swipebot_segmentation/dataset/1"


class DatasetError(RuntimeError):
    pass


class DatasetWriter:
    """Writes samples and, on :meth:`close`, the split lists and ``manifest.json``."""

    def __init__(self, root: str, num_classes: int, manifest: dict):
        self.root = root
        self.num_classes = int(num_classes)
        for sub in ("rgb", "labels", "depth", "splits"):
            os.makedirs(os.path.join(root, sub), exist_ok=True)
        self.manifest = dict(manifest)
        self.splits: dict[str, list[str]] = {}
        self.class_pixels: dict[str, np.ndarray] = {}

    def add(self, index: int, split: str, rgb: np.ndarray, labels: np.ndarray, depth_m: np.ndarray | None) -> str:
        sid = "%06d" % index
        if rgb.shape[:2] != labels.shape:
            raise DatasetError("sample %s: rgb %s and labels %s differ in size" % (sid, rgb.shape, labels.shape))
        cv2.imwrite(os.path.join(self.root, "rgb", sid + ".png"), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
        cv2.imwrite(os.path.join(self.root, "labels", sid + ".png"), labels.astype(np.uint8))
        if depth_m is None:
            depth_m = np.zeros(labels.shape, np.float32)
        depth_mm = np.clip(np.nan_to_num(depth_m, nan=0.0, posinf=0.0) * 1000.0 + 0.5, 0, 65535).astype(np.uint16)
        cv2.imwrite(os.path.join(self.root, "depth", sid + ".png"), depth_mm)
        self.splits.setdefault(split, []).append(sid)
        counts = np.bincount(labels.reshape(-1), minlength=256)[: self.num_classes]
        self.class_pixels[split] = self.class_pixels.get(split, 0) + counts
        return sid

    def close(self) -> dict:
        for split, ids in self.splits.items():
            with open(os.path.join(self.root, "splits", split + ".txt"), "w") as f:
                f.write("\n".join(ids) + "\n")
        manifest = dict(self.manifest)
        manifest.update(
            {
                "format": FORMAT,
                "count": sum(len(v) for v in self.splits.values()),
                "splits": {k: len(v) for k, v in self.splits.items()},
                "class_pixels": {k: [int(x) for x in v] for k, v in self.class_pixels.items()},
            }
        )
        with open(os.path.join(self.root, "manifest.json"), "w") as f:
            json.dump(manifest, f, indent=2)
        return manifest


def read_manifest(root: str) -> dict:
    path = os.path.join(root, "manifest.json")
    try:
        with open(path) as f:
            return json.load(f)
    except OSError as exc:
        raise DatasetError("%s: cannot read the manifest: %s" % (path, exc.strerror)) from exc


def read_split(root: str, split: str) -> list[str]:
    path = os.path.join(root, "splits", split + ".txt")
    if not os.path.exists(path):
        return []
    with open(path) as f:
        return [line.strip() for line in f if line.strip()]


def read_sample(root: str, sid: str, depth: bool = False):
    """``(rgb uint8 HxWx3, labels uint8 HxW[, depth_m float32 HxW])`` of one sample."""
    bgr = cv2.imread(os.path.join(root, "rgb", sid + ".png"), cv2.IMREAD_COLOR)
    labels = cv2.imread(os.path.join(root, "labels", sid + ".png"), cv2.IMREAD_UNCHANGED)
    if bgr is None or labels is None:
        raise DatasetError("%s: sample %s is missing or unreadable" % (root, sid))
    rgb = cv2.cvtColor(bgr, cv2.COLOR_BGR2RGB)
    if not depth:
        return rgb, labels
    d = cv2.imread(os.path.join(root, "depth", sid + ".png"), cv2.IMREAD_UNCHANGED)
    return rgb, labels, (d.astype(np.float32) * 0.001 if d is not None else None)


def class_cardinality(roots: list[str], split: str, num_classes: int) -> np.ndarray:
    """Pixels per class of ``split`` over the datasets, from their manifests."""
    total = np.zeros(num_classes, dtype=np.int64)
    for root in roots:
        counts = read_manifest(root).get("class_pixels", {}).get(split)
        if counts is None:
            raise DatasetError("%s: manifest has no class_pixels for split %r" % (root, split))
        total += np.asarray(counts[:num_classes], dtype=np.int64)
    return total


class SegmentationFolder(torch.utils.data.Dataset):
    """One split of one dataset folder; items are ``transforms(image uint8 (3,H,W), mask (H,W))``.

    ``depth``: the image gets the depth channel (``models.depth_channel``) as a fourth channel. A
    composite's depth is no scene's (the background's, 0 under the pasted cut-outs), so composites
    get an all-zero depth channel: "no depth", which teaches an ``rgbd`` network to fall back on
    colour where the camera has no return.
    """

    def __init__(self, root: str, split: str, transforms=None, depth: bool = False):
        self.root = root
        self.ids = read_split(root, split)
        self.transforms = transforms
        self.depth = bool(depth)
        self.scene_depth = self.depth and read_manifest(root).get("generator") != "composite"

    def __len__(self):
        return len(self.ids)

    def __getitem__(self, i):
        if self.scene_depth:
            rgb, labels, depth_m = read_sample(self.root, self.ids[i], depth=True)
            if depth_m is None:
                raise DatasetError("%s: sample %s has no depth image" % (self.root, self.ids[i]))
            rgb = np.dstack([rgb, depth_channel(depth_m)])
        else:
            rgb, labels = read_sample(self.root, self.ids[i])
            if self.depth:
                rgb = np.dstack([rgb, np.zeros(labels.shape, np.uint8)])
        image = torch.from_numpy(rgb).permute(2, 0, 1).contiguous()
        mask = torch.from_numpy(labels.astype(np.int64))
        if self.transforms is not None:
            image, mask = self.transforms(image, mask)
        return image, mask
