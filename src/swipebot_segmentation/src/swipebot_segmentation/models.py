"""Segmentation networks (torchvision) and the model file format (ROS-free).

Every network is built with ``weights=None, weights_backbone=None``: nothing is ever downloaded.
A user-given local checkpoint (a torchvision/ImageNet/COCO state_dict file, or one of our model
files) may initialise the network: tensors whose names and shapes match are copied, the rest
(typically the class-count-dependent last layers) keep their fresh initialisation.

Model file (``torch.save`` of a plain dict, loadable with ``torch.load(weights_only=True)``):

=================  ==========================================================================
``format``         ``"swipebot_segmentation/1"``
``arch``           one of :data:`ARCHITECTURES`
``num_classes``    network outputs; must equal ``SemanticClasses.num_classes`` of the node
``class_names``    names by id (``""`` for unused ids)
``input_size``     ``[width, height]`` the model was trained at (the node's default input size)
``mean``, ``std``  per-channel normalisation of the input scaled to [0, 1] (3 values; 4 for ``rgbd``)
``inputs``         ``"rgb"`` (the paper's colour input; files without the key) or ``"rgbd"``: colour plus
                   the aligned depth as a fourth channel (:func:`depth_channel`)
``logit_bias``     optional: per-class values added to the network's logits before labels and confidence
                   (``train`` writes ``-log(class weight)``: it undoes the class-weighted loss, "logit
                   adjustment", so that labels follow the data's class frequencies; default 0)
``state_dict``     the network's weights (no auxiliary head)
``info``           free-form dict of strings / numbers (training command, epochs, metrics)
=================  ==========================================================================
"""

from __future__ import annotations

import os

import numpy as np
import torch
from torchvision.models import segmentation as tvseg

from .projection import depth_to_metres

FORMAT = "swipebot_segmentation/1"
IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
INPUTS = {"rgb": 3, "rgbd": 4}
"""Input kinds and their channel counts."""
DEPTH_MEAN, DEPTH_STD = 0.37, 0.25
"""Normalisation of the depth channel (:func:`depth_channel` / 255): its mean and spread over the
generated scene renders (seg_scenes_train, every 8th image)."""
MAX_INVERSE_DEPTH = 4.0
"""1/m: nearer than 0.25 m the depth channel saturates."""

ARCHITECTURES = {
    "lraspp_mobilenet_v3_large": tvseg.lraspp_mobilenet_v3_large,
    "deeplabv3_mobilenet_v3_large": tvseg.deeplabv3_mobilenet_v3_large,
    "fcn_resnet101": tvseg.fcn_resnet101,
    "deeplabv3_resnet101": tvseg.deeplabv3_resnet101,
}
"""The paper's FCN-ResNet101 and DeepLabv3-ResNet101, and the two CPU real-time networks."""

DEFAULT_ARCH = "lraspp_mobilenet_v3_large"
_REQUIRED_KEYS = ("format", "arch", "num_classes", "class_names", "input_size", "mean", "std", "state_dict")


class ModelFileError(RuntimeError):
    """A model file cannot be used; the message names the file and the reason."""


def depth_channel(depth: np.ndarray) -> np.ndarray:
    """The depth input channel of an ``rgbd`` network: inverse depth as uint8 (HxW), 255 at 0.25 m and
    nearer, 64 at 1 m, 0 for no return (0, NaN, inf), so that the paired image transforms treat it as
    a fourth image channel. ``depth``: uint16 millimetres or float metres."""
    z = depth_to_metres(depth)
    inv = np.divide(1.0, z, out=np.zeros_like(z), where=z > 0.0)
    return (np.minimum(inv, MAX_INVERSE_DEPTH) * (255.0 / MAX_INVERSE_DEPTH) + 0.5).astype(np.uint8)


def input_normalisation(inputs: str) -> tuple[tuple[float, ...], tuple[float, ...]]:
    """``(mean, std)`` per input channel: ImageNet's for colour, :data:`DEPTH_MEAN` / ``STD`` for depth."""
    if inputs not in INPUTS:
        raise ValueError("unknown inputs %r (known: %s)" % (inputs, ", ".join(INPUTS)))
    if inputs == "rgbd":
        return IMAGENET_MEAN + (DEPTH_MEAN,), IMAGENET_STD + (DEPTH_STD,)
    return IMAGENET_MEAN, IMAGENET_STD


def _stem(model: torch.nn.Module) -> tuple[torch.nn.Module, str, torch.nn.Conv2d]:
    """The first convolution (the one that sees the input) with its parent module and attribute name."""
    for parent in model.modules():
        for name, child in parent.named_children():
            if isinstance(child, torch.nn.Conv2d):
                return parent, name, child
    raise ValueError("the network has no convolution")


def build_model(arch: str, num_classes: int, aux_loss: bool = False, in_channels: int = 3) -> torch.nn.Module:
    """A randomly initialised torchvision segmentation network with ``num_classes`` outputs.

    ``aux_loss`` adds the FCN auxiliary head (not available for LR-ASPP); ``in_channels`` 4 widens the
    first convolution for colour plus depth.
    """
    if arch not in ARCHITECTURES:
        raise ValueError("unknown architecture %r (known: %s)" % (arch, ", ".join(ARCHITECTURES)))
    if num_classes < 2:
        raise ValueError("num_classes must be >= 2, got %r" % num_classes)
    kwargs = {"weights": None, "weights_backbone": None, "num_classes": int(num_classes)}
    if arch.startswith("lraspp"):
        if aux_loss:
            raise ValueError("%s has no auxiliary head" % arch)
    else:
        kwargs["aux_loss"] = bool(aux_loss)
    model = ARCHITECTURES[arch](**kwargs)
    if in_channels != 3:
        if in_channels < 1:
            raise ValueError("in_channels must be >= 1, got %r" % in_channels)
        parent, name, conv = _stem(model)
        wide = torch.nn.Conv2d(
            in_channels,
            conv.out_channels,
            conv.kernel_size,
            conv.stride,
            conv.padding,
            conv.dilation,
            conv.groups,
            conv.bias is not None,
        )
        setattr(parent, name, wide)
    return model


def init_from_checkpoint(model: torch.nn.Module, path: str) -> tuple[int, int]:
    """Copy the matching tensors of a local checkpoint into ``model``.

    Accepts a plain state_dict, one of our model files (``state_dict`` key), or a training
    checkpoint (``model`` key). A backbone-only file (keys without ``backbone.``) is matched under
    ``backbone.``. A convolution of the file with fewer input channels than the network's (a colour
    network into an ``rgbd`` one) fills the first channels and zeroes the rest, so that the widened
    network starts out computing exactly what the file's did, whatever the extra channels hold.
    Returns ``(copied, total)`` tensor counts; raises ``ModelFileError`` when
    nothing matches (the wrong file).
    """
    data = _torch_load(path)
    if isinstance(data, dict) and "state_dict" in data:
        data = data["state_dict"]
    elif isinstance(data, dict) and "model" in data and isinstance(data["model"], dict):
        data = data["model"]
    if not isinstance(data, dict):
        raise ModelFileError("%s: not a state_dict" % path)
    own = model.state_dict()
    copied = {}
    for key, value in data.items():
        for name in (key, "backbone." + key, key.replace("module.", "", 1)):
            if name not in own or not isinstance(value, torch.Tensor):
                continue
            if own[name].shape == value.shape:
                copied[name] = value
                break
            if _widens(own[name], value):
                wide = torch.zeros_like(own[name])
                wide[:, : value.shape[1]] = value
                copied[name] = wide
                break
    if not copied:
        raise ModelFileError("%s: no tensor matches the network (%d tensors in file)" % (path, len(data)))
    model.load_state_dict(copied, strict=False)
    return len(copied), len(own)


def _widens(own: torch.Tensor, value: torch.Tensor) -> bool:
    """True when ``value`` is a convolution kernel like ``own`` with fewer input channels."""
    return (
        own.dim() == 4
        and value.dim() == 4
        and own.shape[0] == value.shape[0]
        and own.shape[2:] == value.shape[2:]
        and value.shape[1] < own.shape[1]
    )


def _torch_load(path: str):
    if not os.path.isfile(path):
        raise ModelFileError("%s: no such file" % path)
    try:
        return torch.load(path, map_location="cpu", weights_only=True)
    except Exception as exc:  # corrupt zip, pickle with code, truncated file ...
        raise ModelFileError("%s: cannot load (corrupt or not a torch file): %s" % (path, exc)) from exc


def save_model_file(
    path: str,
    model: torch.nn.Module,
    arch: str,
    class_names: list[str],
    input_size: tuple[int, int],
    mean=IMAGENET_MEAN,
    std=IMAGENET_STD,
    info: dict | None = None,
    inputs: str = "rgb",
    logit_bias=None,
) -> None:
    """Write a model file (weights without the auxiliary head, as float32)."""
    if len(mean) != INPUTS[inputs] or len(std) != INPUTS[inputs]:
        raise ValueError("%s inputs need %d mean/std values, got %d/%d" % (inputs, INPUTS[inputs], len(mean), len(std)))
    model = getattr(model, "module", model)  # unwrap DistributedDataParallel
    state = {k: v.detach().cpu().float() for k, v in model.state_dict().items() if not k.startswith("aux_classifier")}
    data = {
        "format": FORMAT,
        "arch": arch,
        "num_classes": len(class_names),
        "class_names": list(class_names),
        "input_size": [int(input_size[0]), int(input_size[1])],
        "mean": [float(m) for m in mean],
        "std": [float(s) for s in std],
        "inputs": inputs,
        "logit_bias": [float(b) for b in (logit_bias if logit_bias is not None else [0.0] * len(class_names))],
        "state_dict": state,
        "info": dict(info or {}),
    }
    tmp = path + ".tmp"
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    torch.save(data, tmp)
    os.replace(tmp, path)


def load_model_file(path: str, class_names: list[str] | None = None) -> tuple[torch.nn.Module, dict]:
    """Load a model file into a network in eval mode; returns ``(model, metadata)``.

    ``class_names`` (names by id, from semantic_classes.yaml) makes a model with another class
    count or other class names an error: the labels would mean something else.
    """
    data = _torch_load(path)
    if not isinstance(data, dict):
        raise ModelFileError("%s: not a swipebot_segmentation model file (got %s)" % (path, type(data).__name__))
    missing = [k for k in _REQUIRED_KEYS if k not in data]
    if missing:
        raise ModelFileError("%s: not a swipebot_segmentation model file (missing %s)" % (path, ", ".join(missing)))
    if data["format"] != FORMAT:
        raise ModelFileError("%s: format %r, expected %r" % (path, data["format"], FORMAT))
    if data["arch"] not in ARCHITECTURES:
        raise ModelFileError("%s: unknown architecture %r" % (path, data["arch"]))
    num_classes = int(data["num_classes"])
    if class_names is not None:
        if num_classes != len(class_names):
            raise ModelFileError(
                "%s: the model has %d classes but semantic_classes.yaml has %d (%s): retrain or pass the classes "
                "file it was trained with" % (path, num_classes, len(class_names), ", ".join(class_names))
            )
        if list(data["class_names"]) != list(class_names):
            raise ModelFileError(
                "%s: the model's classes %s differ from semantic_classes.yaml's %s"
                % (path, list(data["class_names"]), list(class_names))
            )
    inputs = data.get("inputs", "rgb")
    if inputs not in INPUTS:
        raise ModelFileError("%s: unknown inputs %r (known: %s)" % (path, inputs, ", ".join(INPUTS)))
    if len(data["mean"]) != INPUTS[inputs] or len(data["std"]) != INPUTS[inputs]:
        raise ModelFileError("%s: %s inputs need %d mean/std values" % (path, inputs, INPUTS[inputs]))
    bias = data.get("logit_bias", [0.0] * num_classes)
    if len(bias) != num_classes or not all(np.isfinite(b) for b in bias):
        raise ModelFileError("%s: logit_bias needs %d finite values, got %r" % (path, num_classes, bias))
    model = build_model(data["arch"], num_classes, in_channels=INPUTS[inputs])
    try:
        model.load_state_dict(data["state_dict"], strict=True)
    except RuntimeError as exc:
        raise ModelFileError("%s: weights do not fit %s: %s" % (path, data["arch"], str(exc)[:500])) from exc
    model.eval()
    meta = {k: v for k, v in data.items() if k != "state_dict"}
    meta["inputs"] = inputs
    meta["logit_bias"] = [float(b) for b in bias]
    return model, meta


def set_logit_bias(path: str, bias, out: str | None = None) -> None:
    """Rewrite a model file (to ``out``, default in place) with ``logit_bias`` set; weights unchanged."""
    data = _torch_load(path)
    load_model_file(path)  # refuse a file that is not a model file
    if len(bias) != int(data["num_classes"]):
        raise ValueError("logit_bias needs %d values, got %d" % (data["num_classes"], len(bias)))
    data["logit_bias"] = [float(b) for b in bias]
    target = out or path
    torch.save(data, target + ".tmp")
    os.replace(target + ".tmp", target)


def class_names_by_id(classes) -> list[str]:
    """Names indexed by class id (``""`` for ids the file leaves unused), length ``num_classes``."""
    names = [""] * classes.num_classes
    for c in classes:
        names[c.id] = c.name
    return names
