"""Training and evaluation presets (torchvision references' ``presets.py``), ROS-free."""

from __future__ import annotations

from . import transforms as T
from .models import IMAGENET_MEAN, IMAGENET_STD


class SegmentationPresetTrain:
    """Resize to the input size, then the paper's augmentation: random rotation, translation and
    scaling (joint, nearest for masks, 255 outside), horizontal flip, random intensity shift;
    optionally a random crop (``crop_size`` = (w, h), at the input scale) for cheaper steps. With a
    depth channel (4 mean/std values) the geometry moves it with the colour, the intensity shift
    leaves it, and ``depth_drop`` of the images lose it."""

    def __init__(
        self,
        input_size,
        mean=IMAGENET_MEAN,
        std=IMAGENET_STD,
        hflip_prob=0.5,
        degrees=10.0,
        translate=0.1,
        scale=(0.75, 1.25),
        intensity=0.2,
        crop_size=None,
        depth_drop=0.1,
    ):
        steps = [
            T.Resize(input_size),
            T.RandomAffine(degrees, translate, scale, p=0.8),
            T.RandomHorizontalFlip(hflip_prob),
        ]
        if crop_size:
            steps.append(T.RandomCrop(crop_size))
        steps += [
            T.RandomIntensity(brightness=intensity, contrast=1.5 * intensity, saturation=1.5 * intensity),
            T.RandomDepthDrop(depth_drop),
            T.Normalize(mean, std),
        ]
        self.transforms = T.Compose(steps)

    def __call__(self, image, mask):
        return self.transforms(image, mask)


class SegmentationPresetEval:
    def __init__(self, input_size, mean=IMAGENET_MEAN, std=IMAGENET_STD):
        self.transforms = T.Compose([T.Resize(input_size), T.Normalize(mean, std)])

    def __call__(self, image, mask):
        return self.transforms(image, mask)
