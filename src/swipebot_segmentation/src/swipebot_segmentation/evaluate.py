"""``evaluate``: per-class IoU and cross-entropy of a model file on a dataset split.

The labels are those the node publishes (:class:`~swipebot_segmentation.inference.Segmenter`:
inference at the model's input size, nearest-neighbour back to the image's size); the CE uses the
log-softmax bilinearly resized to the image's size. Prints the paper's Table I form, writes
``metrics.json`` and ``confusion_matrix.png`` (rows = ground truth, normalised per row).

The IoU is also given over the pixels with a depth return only: the node drops zero depth from
``/segmentation/points``, so a label where the camera has no return (a surface nearer than its
minimum range fills the frame while the robot pushes an object) never reaches the costmap.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import os
import shlex
import sys
import time

import numpy as np
import torch
import torch.nn.functional as nnf
from tqdm import tqdm

from .dataset import read_manifest, read_sample, read_split
from .inference import Segmenter
from .metrics import ClassCrossEntropy, ConfusionMatrix, iou_from_confusion, pixel_accuracy
from .models import class_names_by_id

# The paper's Table I (IoU, CE at 640x480) for the comparison line in the report.
PAPER_TABLE_I = {
    "fcn_resnet101": {"box": (0.904, 0.066), "trash_can": (0.741, 0.094)},
    "deeplabv3_resnet101": {"box": (0.879, 0.074), "trash_can": (0.804, 0.125)},
}


def get_args_parser(add_help=True):
    p = argparse.ArgumentParser(description="Evaluate a SwipeBot segmentation model file", add_help=add_help)
    p.add_argument("--model", required=True, help="model file (.pt)")
    p.add_argument("--data", action="append", required=True, help="dataset folder (repeatable)")
    p.add_argument("--split", default="test")
    p.add_argument("--semantic-classes", default=None)
    p.add_argument("--input-size", type=int, nargs=2, default=None, metavar=("W", "H"), help="default: the model's")
    p.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--no-optimize", action="store_true", help="eager network instead of the node's traced one")
    p.add_argument("--max-images", type=int, default=0, help="at most N images per dataset (0 = all)")
    p.add_argument("--output-dir", default=None, help="where metrics.json and confusion_matrix.png go")
    p.add_argument("--no-progress", action="store_true")
    return p


@dataclasses.dataclass
class Evaluation:
    """What :func:`evaluate_model` measured."""

    confmat: ConfusionMatrix  # every labelled pixel
    ce: ClassCrossEntropy
    seconds_per_image: float  # predict (inference + resize back)
    # The labelled pixels with a depth return (depth > 0): the only ones the node turns into points of
    # /segmentation/points (zero depth is dropped), so the ones the costmap sees. None without depth.
    confmat_with_depth: ConfusionMatrix | None = None


@torch.inference_mode()
def evaluate_model(segmenter: Segmenter, samples, num_classes: int, progress=True) -> Evaluation:
    """``samples``: iterable of (rgb, labels) or (rgb, labels, depth_m); depth (None allowed) feeds an
    ``rgbd`` model and, for any model, the figures over the pixels with a depth return."""
    confmat = ConfusionMatrix(num_classes)
    with_depth = None
    ce = ClassCrossEntropy(num_classes)
    n, seconds = 0, 0.0
    for rgb, labels, *rest in tqdm(samples, desc="evaluate", disable=not progress):
        depth = rest[0] if rest else None
        t0 = time.perf_counter()
        logits = segmenter.logits(rgb, depth if segmenter.uses_depth else None)
        pred, _conf = segmenter.labels_from_logits(logits, rgb.shape[:2])
        seconds += time.perf_counter() - t0
        n += 1
        target = torch.from_numpy(labels.astype(np.int64))
        predicted = torch.from_numpy(pred.astype(np.int64))
        confmat.update(target.flatten(), predicted.flatten())
        if depth is not None:
            returned = torch.from_numpy(np.asarray(depth > 0))
            if with_depth is None:
                with_depth = ConfusionMatrix(num_classes)
            with_depth.update(target[returned], predicted[returned])
        logits = nnf.interpolate(logits, size=labels.shape, mode="bilinear", align_corners=False)
        ce.update(logits.cpu(), target[None])
    return Evaluation(confmat, ce, seconds / max(n, 1), with_depth)


def iou_table(class_names, iou):
    """Per-class IoU % as a Markdown table, without the paper's columns."""
    lines = ["| class | IoU % |", "|---|---|"]
    for c, name in enumerate(class_names):
        if name:
            lines.append("| %s | %s |" % (name, "%.1f" % (100 * iou[c]) if np.isfinite(iou[c]) else "n/a"))
    return "\n".join(lines)


def table(class_names, iou, ce, arch):
    """Table I as text: one row per class, IoU % and CE, with the paper's figures where it has them."""
    lines = [
        "| class | IoU % | CE | paper FCN-R101 IoU / CE | paper DeepLabv3-R101 IoU / CE |",
        "|---|---|---|---|---|",
    ]
    for c, name in enumerate(class_names):
        if not name:
            continue
        paper = []
        for a in ("fcn_resnet101", "deeplabv3_resnet101"):
            fig = PAPER_TABLE_I[a].get(name)
            paper.append("%.1f / %.3f" % (100 * fig[0], fig[1]) if fig else "-")
        iou_s = "%.1f" % (100 * iou[c]) if np.isfinite(iou[c]) else "n/a"
        ce_s = "%.3f" % ce[c] if np.isfinite(ce[c]) else "n/a"
        lines.append("| %s | %s | %s | %s | %s |" % (name, iou_s, ce_s, paper[0], paper[1]))
    return "\n".join(lines)


def save_confusion_png(cm, class_names, path, title):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    keep = [c for c, n in enumerate(class_names) if n]
    cm = cm[np.ix_(keep, keep)].astype(np.float64)
    norm = cm / np.maximum(cm.sum(1, keepdims=True), 1)
    names = [class_names[c] for c in keep]
    fig, ax = plt.subplots(figsize=(5.5, 4.8))
    im = ax.imshow(norm, vmin=0, vmax=1, cmap="Blues")
    for i in range(len(keep)):
        for j in range(len(keep)):
            ax.text(j, i, "%.2f" % norm[i, j], ha="center", va="center", color="white" if norm[i, j] > 0.5 else "black")
    ax.set_xticks(range(len(keep)), names, rotation=30, ha="right")
    ax.set_yticks(range(len(keep)), names)
    ax.set_xlabel("predicted")
    ax.set_ylabel("ground truth")
    ax.set_title(title, fontsize=9)
    fig.colorbar(im, ax=ax, fraction=0.046)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def main(argv=None):
    args = get_args_parser().parse_args(argv)
    command = "evaluate " + " ".join(shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv))
    if args.threads:
        torch.set_num_threads(args.threads)
    from swipebot_msgs.semantic_classes import load_semantic_classes

    classes = load_semantic_classes(args.semantic_classes)
    class_names = class_names_by_id(classes)
    segmenter = Segmenter.from_file(args.model, class_names, args.device, args.input_size, not args.no_optimize)
    arch = segmenter.meta["arch"] + (" RGB-D" if segmenter.uses_depth else "")

    def samples():
        for root in args.data:
            ids = read_split(root, args.split)
            if args.max_images:
                ids = ids[: args.max_images]
            for sid in ids:
                yield read_sample(root, sid, depth=True)

    count = sum(min(len(read_split(r, args.split)), args.max_images or 10**9) for r in args.data)
    if count == 0:
        print("no images in split %r of %s" % (args.split, args.data), file=sys.stderr)
        return 1
    ev = evaluate_model(segmenter, samples(), classes.num_classes, not args.no_progress)
    ce, sec = ev.ce, ev.seconds_per_image
    cm = ev.confmat.numpy()
    iou = iou_from_confusion(cm)
    ce_c = ce.per_class()
    present = [c for c, n in enumerate(class_names) if n and np.isfinite(iou[c])]
    sizes = sorted({tuple(read_manifest(r).get("size", [])) for r in args.data})
    print(
        "%s on %s split %r: %d images %s, input %dx%d"
        % (arch, ", ".join(args.data), args.split, count, sizes, *segmenter.input_size)
    )
    print(table(class_names, iou, ce_c, arch))
    print(
        "mIoU %.1f %%, pixel accuracy %.1f %%, mean CE %.4f, %.1f ms/image (predict)"
        % (100 * np.mean(iou[present]), 100 * pixel_accuracy(cm), ce.mean(), 1e3 * sec)
    )
    depth_figures = {}
    cm_d = ev.confmat_with_depth.numpy() if ev.confmat_with_depth is not None else np.zeros_like(cm)
    if cm_d.sum() == 0:
        print("No labelled pixel has a depth return: no figures over the pixels with depth.")
    else:
        iou_d = iou_from_confusion(cm_d)
        present_d = [c for c, n in enumerate(class_names) if n and np.isfinite(iou_d[c])]
        fraction = float(cm_d.sum() / max(cm.sum(), 1))
        print(
            "Over the %.1f %% of the labelled pixels with a depth return (the only ones the node projects into "
            "/segmentation/points):" % (100 * fraction)
        )
        print(iou_table(class_names, iou_d))
        print("mIoU %.1f %%, pixel accuracy %.1f %%" % (100 * np.mean(iou_d[present_d]), 100 * pixel_accuracy(cm_d)))
        depth_figures = {
            "with_depth": {
                "pixel_fraction": fraction,
                "iou": {
                    n: (float(iou_d[c]) if np.isfinite(iou_d[c]) else None) for c, n in enumerate(class_names) if n
                },
                "miou": float(np.mean(iou_d[present_d])) if present_d else None,
                "pixel_accuracy": pixel_accuracy(cm_d),
                "confusion_matrix": cm_d.tolist(),
            }
        }
    result = {
        "command": command,
        "model": os.path.abspath(args.model),
        "arch": segmenter.meta["arch"],
        "inputs": segmenter.meta.get("inputs", "rgb"),
        "data": [os.path.abspath(d) for d in args.data],
        "split": args.split,
        "images": count,
        "input_size": list(segmenter.input_size),
        "class_names": class_names,
        "iou": {n: (float(iou[c]) if np.isfinite(iou[c]) else None) for c, n in enumerate(class_names) if n},
        "ce": {n: (float(ce_c[c]) if np.isfinite(ce_c[c]) else None) for c, n in enumerate(class_names) if n},
        "miou": float(np.mean(iou[present])),
        "pixel_accuracy": pixel_accuracy(cm),
        "mean_ce": ce.mean(),
        "confusion_matrix": cm.tolist(),
        "predict_ms_per_image": 1e3 * sec,
        **depth_figures,
    }
    out = args.output_dir or os.path.join(os.path.dirname(os.path.abspath(args.model)), "eval_" + args.split)
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "metrics.json"), "w") as f:
        json.dump(result, f, indent=2)
    save_confusion_png(cm, class_names, os.path.join(out, "confusion_matrix.png"), "%s, %s split" % (arch, args.split))
    print("wrote %s/metrics.json, confusion_matrix.png" % out)
    return 0
