"""``train``: train a segmentation network on generated data (torchvision-references style).

SGD (the paper's lr 0.001, momentum 0.9) with a polynomial lr decay, cross-entropy weighted by
class cardinality (ignore index 255), the paper's augmentation, per-epoch validation IoU and CE,
a checkpoint per epoch (``--resume``), curves as PNG, a fixed seed. CPU or CUDA; several GPUs::

    torchrun --nproc_per_node=4 $(rospack find swipebot_segmentation)/scripts/train --data ... --device cuda

Outputs in ``--output-dir``: ``checkpoint.pth`` (last epoch, for ``--resume``), ``history.json``,
``curves.png``, ``model_best.pt`` and ``model_last.pt`` (model files, see ``models``).
"""

from __future__ import annotations

import argparse
import datetime
import json
import os
import random
import shlex
import sys
import time

import numpy as np
import torch
import torch.nn.functional as nnf
from tqdm import tqdm

from .dataset import SegmentationFolder, class_cardinality
from .metrics import ClassCrossEntropy, ConfusionMatrix, class_weights
from .models import (
    ARCHITECTURES,
    DEFAULT_ARCH,
    INPUTS,
    build_model,
    class_names_by_id,
    init_from_checkpoint,
    input_normalisation,
    save_model_file,
)
from .presets import SegmentationPresetEval, SegmentationPresetTrain
from .transforms import IGNORE


def get_args_parser(add_help=True):
    p = argparse.ArgumentParser(description="Train a SwipeBot segmentation network", add_help=add_help)
    p.add_argument("--data", action="append", required=True, help="dataset folder (repeatable; splits train/val)")
    p.add_argument("--arch", default=DEFAULT_ARCH, choices=sorted(ARCHITECTURES))
    p.add_argument("--semantic-classes", default=None, help="semantic_classes.yaml (default: swipebot_msgs')")
    p.add_argument(
        "--inputs",
        default="rgb",
        choices=sorted(INPUTS),
        help="rgb (the paper's) or rgbd: the aligned depth as a fourth input channel",
    )
    p.add_argument("--input-size", type=int, nargs=2, default=[320, 240], metavar=("W", "H"))
    p.add_argument(
        "--crop-size",
        type=int,
        nargs=2,
        default=None,
        metavar=("W", "H"),
        help="train on random crops (at input scale)",
    )
    p.add_argument("--epochs", type=int, default=100, help="the paper trained 100 epochs")
    p.add_argument("--batch-size", type=int, default=8, help="per process")
    p.add_argument("--lr", type=float, default=0.001, help="the paper's 0.001 (from scratch needs more)")
    p.add_argument("--momentum", type=float, default=0.9)
    p.add_argument("--weight-decay", type=float, default=1e-4)
    p.add_argument("--lr-warmup-epochs", type=int, default=0)
    p.add_argument("--class-weights", default="median", choices=["median", "inverse", "sqrt", "none"])
    p.add_argument("--max-class-weight", type=float, default=10.0)
    p.add_argument("--aux-loss", action="store_true", help="FCN auxiliary head (not for lraspp)")
    p.add_argument("--pretrained", default=None, help="local checkpoint to initialise from (never downloaded)")
    p.add_argument("--resume", default=None, help="checkpoint.pth to continue from")
    p.add_argument("--output-dir", default="runs/segmentation")
    p.add_argument("--device", default="cuda" if torch.cuda.is_available() else "cpu")
    p.add_argument("--workers", type=int, default=1)
    p.add_argument("--threads", type=int, default=0, help="torch CPU threads (0 = default)")
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--val-max", type=int, default=0, help="validate on at most N images per dataset (0 = all)")
    p.add_argument("--no-progress", action="store_true", help="no tqdm bars (log files): a line every --print-freq")
    p.add_argument("--print-freq", type=int, default=50)
    return p


def is_main() -> bool:
    return not (torch.distributed.is_available() and torch.distributed.is_initialized()) or (
        torch.distributed.get_rank() == 0
    )


def init_distributed(args):
    """torchrun sets WORLD_SIZE/RANK/LOCAL_RANK; one process otherwise."""
    args.distributed = int(os.environ.get("WORLD_SIZE", "1")) > 1
    if not args.distributed:
        return
    local_rank = int(os.environ["LOCAL_RANK"])
    if args.device.startswith("cuda"):
        torch.cuda.set_device(local_rank)
        args.device = "cuda:%d" % local_rank
    torch.distributed.init_process_group(backend="nccl" if args.device.startswith("cuda") else "gloo")


def seed_everything(seed: int) -> None:
    random.seed(seed)
    np.random.seed(seed)
    torch.manual_seed(seed)


def make_loaders(args, num_classes):
    size = tuple(args.input_size)
    crop = tuple(args.crop_size) if args.crop_size else None
    mean, std = input_normalisation(args.inputs)
    depth = args.inputs == "rgbd"
    train_sets = [
        SegmentationFolder(r, "train", SegmentationPresetTrain(size, mean, std, crop_size=crop), depth)
        for r in args.data
    ]
    val_sets = []
    for r in args.data:
        ds = SegmentationFolder(r, "val", SegmentationPresetEval(size, mean, std), depth)
        if args.val_max:
            ds.ids = ds.ids[: args.val_max]
        val_sets.append(ds)
    train = torch.utils.data.ConcatDataset([d for d in train_sets if len(d)])
    val = torch.utils.data.ConcatDataset([d for d in val_sets if len(d)]) if any(len(d) for d in val_sets) else None
    if args.distributed:
        train_sampler = torch.utils.data.distributed.DistributedSampler(train, seed=args.seed)
        val_sampler = torch.utils.data.distributed.DistributedSampler(val, shuffle=False) if val else None
    else:
        gen = torch.Generator().manual_seed(args.seed)
        train_sampler = torch.utils.data.RandomSampler(train, generator=gen)
        val_sampler = torch.utils.data.SequentialSampler(val) if val else None
    common = {"num_workers": args.workers, "pin_memory": args.device.startswith("cuda")}
    if args.workers:
        common["worker_init_fn"] = _worker_init
        common["persistent_workers"] = True
    train_loader = torch.utils.data.DataLoader(
        train, batch_size=args.batch_size, sampler=train_sampler, drop_last=True, **common
    )
    val_loader = (
        torch.utils.data.DataLoader(val, batch_size=args.batch_size, sampler=val_sampler, **common) if val else None
    )
    return train_loader, val_loader, train_sampler


def _worker_init(worker_id):
    seed = torch.initial_seed() % 2**32
    random.seed(seed)
    np.random.seed(seed)


def criterion(outputs, target, weight):
    losses = {k: nnf.cross_entropy(v, target, weight=weight, ignore_index=IGNORE) for k, v in outputs.items()}
    if len(losses) == 1:
        return losses["out"]
    return losses["out"] + 0.5 * losses["aux"]


def train_one_epoch(model, weight, optimizer, data_loader, lr_scheduler, device, epoch, progress=True, print_freq=50):
    """One pass over the loader; without a progress bar, a log line every ``print_freq`` steps."""
    model.train()
    total, n = 0.0, 0
    start = time.time()
    bar = tqdm(data_loader, desc="epoch %d train" % epoch, disable=not (progress and is_main()), leave=False)
    for image, target in bar:
        image, target = image.to(device, non_blocking=True), target.to(device, non_blocking=True)
        loss = criterion(model(image), target, weight)
        optimizer.zero_grad(set_to_none=True)
        loss.backward()
        optimizer.step()
        lr_scheduler.step()
        total += loss.item()
        n += 1
        bar.set_postfix(loss="%.4f" % (total / n), lr="%.2g" % optimizer.param_groups[0]["lr"])
        if not progress and print_freq and n % print_freq == 0 and is_main():
            print(
                "  epoch %d step %d/%d loss %.4f lr %.3g %.2f s/step"
                % (
                    epoch + 1,
                    n,
                    len(data_loader),
                    total / n,
                    optimizer.param_groups[0]["lr"],
                    (time.time() - start) / n,
                ),
                flush=True,
            )
    return total / max(n, 1)


@torch.inference_mode()
def evaluate(model, data_loader, device, num_classes, progress=True, desc="val"):
    """Per-class IoU and CE over a loader (reduced over all processes)."""
    model.eval()
    confmat = ConfusionMatrix(num_classes)
    ce = ClassCrossEntropy(num_classes)
    for image, target in tqdm(data_loader, desc=desc, disable=not (progress and is_main()), leave=False):
        image, target = image.to(device), target.to(device)
        logits = model(image)["out"]
        confmat.update(target.flatten(), logits.argmax(1).flatten())
        ce.update(logits, target)
    confmat.reduce_from_all_processes()
    ce.reduce_from_all_processes()
    return confmat, ce


def save_curves(history, class_names, path):
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    epochs = [h["epoch"] for h in history]
    marker = "o"  # a run of one epoch has one point per curve: a line alone would draw nothing
    fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(10, 4))
    ax1.plot(epochs, [h["train_loss"] for h in history], marker=marker, label="train loss (weighted CE)")
    if history and "val_ce" in history[0]:
        ax1.plot(epochs, [h["val_ce"] for h in history], marker=marker, label="val CE")
    ax1.set_xlabel("epoch")
    ax1.set_ylabel("cross-entropy")
    ax1.legend()
    ax1.grid(alpha=0.3)
    if history and "val_iou" in history[0]:
        for c, name in enumerate(class_names):
            if name:
                ax2.plot(epochs, [100 * (h["val_iou"][c] or 0.0) for h in history], marker=marker, label=name)
        ax2.plot(epochs, [100 * h["val_miou"] for h in history], "k--", marker=marker, label="mean")
    ax2.set_xlabel("epoch")
    ax2.set_ylabel("val IoU %")
    ax2.set_ylim(0, 100)
    ax2.legend(fontsize=8)
    ax2.grid(alpha=0.3)
    fig.tight_layout()
    fig.savefig(path, dpi=80)
    plt.close(fig)


def _nan_to_none(values):
    return [None if not np.isfinite(v) else float(v) for v in values]


def main(argv=None):
    args = get_args_parser().parse_args(argv)
    command = "train " + " ".join(shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv))
    init_distributed(args)
    seed_everything(args.seed + (torch.distributed.get_rank() if args.distributed else 0))
    if args.threads:
        torch.set_num_threads(args.threads)
    device = torch.device(args.device)
    from swipebot_msgs.semantic_classes import load_semantic_classes

    classes = load_semantic_classes(args.semantic_classes)
    class_names = class_names_by_id(classes)
    num_classes = classes.num_classes
    os.makedirs(args.output_dir, exist_ok=True)

    train_loader, val_loader, train_sampler = make_loaders(args, num_classes)
    counts = class_cardinality(args.data, "train", num_classes)
    weight = torch.tensor(class_weights(counts, args.class_weights, args.max_class_weight), dtype=torch.float32)
    if is_main():
        print(
            "train images %d, val images %d" % (len(train_loader.dataset), len(val_loader.dataset) if val_loader else 0)
        )
        print("class pixels %s -> CE weights %s" % (counts.tolist(), np.round(weight.numpy(), 3).tolist()))
    # Undone at inference (model file's logit_bias): -log(weight); 0 for a class the data lacks (weight 0).
    logit_bias = [-float(np.log(w)) if w > 0 else 0.0 for w in weight.tolist()]
    weight = weight.to(device)

    model = build_model(args.arch, num_classes, aux_loss=args.aux_loss, in_channels=INPUTS[args.inputs])
    if args.pretrained:
        copied, total = init_from_checkpoint(model, args.pretrained)
        print("initialised %d of %d tensors from %s" % (copied, total, args.pretrained))
    model.to(device)
    if args.distributed:
        if device.type == "cuda":
            model = torch.nn.SyncBatchNorm.convert_sync_batchnorm(model)
        model = torch.nn.parallel.DistributedDataParallel(
            model, device_ids=[device.index] if device.type == "cuda" else None
        )
    bare = getattr(model, "module", model)
    params = [p for p in bare.parameters() if p.requires_grad]
    optimizer = torch.optim.SGD(params, lr=args.lr, momentum=args.momentum, weight_decay=args.weight_decay)
    iters = len(train_loader)
    warmup = args.lr_warmup_epochs * iters
    main_iters = max(1, (args.epochs - args.lr_warmup_epochs) * iters)
    poly = torch.optim.lr_scheduler.LambdaLR(optimizer, lambda x: (1 - min(x, main_iters - 1) / main_iters) ** 0.9)
    if warmup:
        warm = torch.optim.lr_scheduler.LinearLR(optimizer, start_factor=0.01, total_iters=warmup)
        lr_scheduler = torch.optim.lr_scheduler.SequentialLR(optimizer, [warm, poly], milestones=[warmup])
    else:
        lr_scheduler = poly

    start_epoch, history, best, elapsed = 0, [], -1.0, 0.0
    if args.resume:
        ckpt = torch.load(args.resume, map_location="cpu", weights_only=True)
        bare.load_state_dict(ckpt["model"])
        optimizer.load_state_dict(ckpt["optimizer"])
        lr_scheduler.load_state_dict(ckpt["lr_scheduler"])
        start_epoch, history, best = ckpt["epoch"] + 1, ckpt["history"], ckpt["best_miou"]
        elapsed = ckpt.get("elapsed_s", 0.0)
        print("resumed from %s at epoch %d" % (args.resume, start_epoch))

    info = {
        "command": command,
        "data": [os.path.abspath(d) for d in args.data],
        "train_images": len(train_loader.dataset),
        "seed": args.seed,
        "inputs": args.inputs,
        "lr": args.lr,
        "batch_size": args.batch_size,
        "class_weights": [float(w) for w in weight.cpu()],
    }
    start = time.time()
    for epoch in range(start_epoch, args.epochs):
        if args.distributed:
            train_sampler.set_epoch(epoch)
        t0 = time.time()
        loss = train_one_epoch(
            model, weight, optimizer, train_loader, lr_scheduler, device, epoch, not args.no_progress
        )
        record = {"epoch": epoch, "train_loss": loss, "lr": optimizer.param_groups[0]["lr"]}
        if val_loader is not None:
            confmat, ce = evaluate(bare, val_loader, device, num_classes, not args.no_progress)
            iou = confmat.iou()
            present = [c for c, n in enumerate(class_names) if n and np.isfinite(iou[c])]
            record.update(
                {
                    "val_iou": _nan_to_none(iou),
                    "val_miou": float(np.mean(iou[present])) if present else 0.0,
                    "val_ce": ce.mean(),
                    "val_ce_per_class": _nan_to_none(ce.per_class()),
                }
            )
        record["epoch_s"] = time.time() - t0
        history.append(record)
        total_s = elapsed + time.time() - start
        if is_main():
            ious = record.get("val_iou") or [None] * num_classes
            iou_text = " ".join("%s %.1f" % (n, 100 * (ious[c] or 0.0)) for c, n in enumerate(class_names) if n)
            print(
                "epoch %d/%d loss %.4f val CE %.4f mIoU %.1f [%s] %.0f s (total %s)"
                % (
                    epoch + 1,
                    args.epochs,
                    loss,
                    record.get("val_ce", float("nan")),
                    100 * record.get("val_miou", 0.0),
                    iou_text,
                    record["epoch_s"],
                    datetime.timedelta(seconds=int(total_s)),
                ),
                flush=True,
            )
            meta = dict(info, epochs=epoch + 1, train_time_s=round(total_s, 1), val_miou=record.get("val_miou", 0.0))
            mean, std = input_normalisation(args.inputs)
            names = ["model_last.pt"]
            if record.get("val_miou", 0.0) >= best:
                best = record.get("val_miou", 0.0)
                names.append("model_best.pt")
            for name in names:
                save_model_file(
                    os.path.join(args.output_dir, name),
                    bare,
                    args.arch,
                    class_names,
                    args.input_size,
                    mean,
                    std,
                    meta,
                    args.inputs,
                    logit_bias,
                )
            torch.save(
                {
                    "model": bare.state_dict(),
                    "optimizer": optimizer.state_dict(),
                    "lr_scheduler": lr_scheduler.state_dict(),
                    "epoch": epoch,
                    "history": history,
                    "best_miou": best,
                    "elapsed_s": total_s,
                },
                os.path.join(args.output_dir, "checkpoint.pth"),
            )
            with open(os.path.join(args.output_dir, "history.json"), "w") as f:
                json.dump({"command": command, "class_names": class_names, "history": history}, f, indent=1)
            save_curves(history, class_names, os.path.join(args.output_dir, "curves.png"))
    if args.distributed:
        torch.distributed.destroy_process_group()
    return 0
