"""Paired image/mask transforms (torchvision-references style, ROS-free).

Every transform is called as ``image, mask = t(image, mask)`` on tensors: ``image`` uint8
(3, H, W), or (4, H, W) with the depth channel of an ``rgbd`` network, until :class:`Normalize`
makes it float, ``mask`` (H, W) integer class ids. Geometry is
applied jointly with bilinear interpolation for the image and nearest for the mask (class ids
are never blended); pixels that a transform brings in from outside the image get mask value
:data:`IGNORE` (255), which the loss and the metrics skip.
"""

from __future__ import annotations

import random

import torch
from torchvision.transforms import InterpolationMode
from torchvision.transforms.v2 import functional as F

IGNORE = 255


class Compose:
    def __init__(self, transforms):
        self.transforms = list(transforms)

    def __call__(self, image, mask):
        for t in self.transforms:
            image, mask = t(image, mask)
        return image, mask


class Resize:
    """To exactly ``size`` = (width, height)."""

    def __init__(self, size):
        self.hw = [int(size[1]), int(size[0])]

    def __call__(self, image, mask):
        if list(image.shape[-2:]) == self.hw:
            return image, mask
        image = F.resize(image, self.hw, interpolation=InterpolationMode.BILINEAR, antialias=True)
        mask = F.resize(mask[None], self.hw, interpolation=InterpolationMode.NEAREST)[0]
        return image, mask


class RandomCrop:
    """A random ``size`` = (width, height) window at the image's scale (padding: image 0, mask 255).

    Cheaper training steps for a fully convolutional network that still runs on the full image.
    """

    def __init__(self, size):
        self.w, self.h = int(size[0]), int(size[1])

    def __call__(self, image, mask):
        h, w = image.shape[-2:]
        if h < self.h or w < self.w:
            ph, pw = max(0, self.h - h), max(0, self.w - w)
            image = F.pad(image, [0, 0, pw, ph], fill=0)
            mask = F.pad(mask[None], [0, 0, pw, ph], fill=IGNORE)[0]
            h, w = image.shape[-2:]
        y = random.randint(0, h - self.h)
        x = random.randint(0, w - self.w)
        return image[..., y : y + self.h, x : x + self.w], mask[y : y + self.h, x : x + self.w]


class RandomHorizontalFlip:
    def __init__(self, p=0.5):
        self.p = p

    def __call__(self, image, mask):
        if random.random() < self.p:
            return F.horizontal_flip(image), F.horizontal_flip(mask)
        return image, mask


class RandomAffine:
    """The paper's rotation, translation and scaling, applied jointly to image and mask.

    ``degrees``: rotation uniformly in [-degrees, degrees]; ``translate``: fraction of the width /
    height, uniformly in [-t, t]; ``scale``: (min, max) zoom factor.
    """

    def __init__(self, degrees=10.0, translate=0.1, scale=(0.75, 1.25), p=1.0):
        self.degrees, self.translate, self.scale, self.p = float(degrees), float(translate), tuple(scale), p

    def __call__(self, image, mask):
        if random.random() >= self.p:
            return image, mask
        h, w = image.shape[-2:]
        angle = random.uniform(-self.degrees, self.degrees)
        tx = round(random.uniform(-self.translate, self.translate) * w)
        ty = round(random.uniform(-self.translate, self.translate) * h)
        scale = random.uniform(*self.scale)
        image = F.affine(
            image, angle=angle, translate=[tx, ty], scale=scale, shear=[0.0], interpolation=InterpolationMode.BILINEAR
        )
        mask = F.affine(
            mask[None],
            angle=angle,
            translate=[tx, ty],
            scale=scale,
            shear=[0.0],
            interpolation=InterpolationMode.NEAREST,
            fill=IGNORE,
        )[0]
        return image, mask


class RandomIntensity:
    """The paper's random intensity shift: brightness +-``brightness`` x 255, contrast and saturation
    factors in [1 - c, 1 + c]; colour channels only (a depth channel is left as it is)."""

    def __init__(self, brightness=0.2, contrast=0.3, saturation=0.3, p=0.8):
        self.brightness, self.contrast, self.saturation, self.p = brightness, contrast, saturation, p

    def __call__(self, image, mask):
        if random.random() >= self.p:
            return image, mask
        img = image[:3].float()
        img = F.adjust_contrast(img / 255.0, random.uniform(1 - self.contrast, 1 + self.contrast))
        img = F.adjust_saturation(img, random.uniform(1 - self.saturation, 1 + self.saturation))
        img = img + random.uniform(-self.brightness, self.brightness)
        colour = (img.clamp(0.0, 1.0) * 255.0 + 0.5).to(torch.uint8)
        return torch.cat([colour, image[3:]]) if image.shape[0] > 3 else colour, mask


class RandomDepthDrop:
    """With probability ``p`` the depth channel (channel 3) becomes 0, "no return": an ``rgbd`` network
    must still label by colour where the camera sees no depth (glass, black or too-near surfaces)."""

    def __init__(self, p=0.1):
        self.p = p

    def __call__(self, image, mask):
        if image.shape[0] > 3 and random.random() < self.p:
            image = image.clone()
            image[3:] = 0
        return image, mask


class Normalize:
    """uint8 image -> float ((x / 255 - mean) / std), one mean/std per channel; mask -> int64."""

    def __init__(self, mean, std):
        self.mean = torch.tensor(mean, dtype=torch.float32).view(-1, 1, 1)
        self.std = torch.tensor(std, dtype=torch.float32).view(-1, 1, 1)

    def __call__(self, image, mask):
        return (image.float() / 255.0 - self.mean) / self.std, mask.long()
