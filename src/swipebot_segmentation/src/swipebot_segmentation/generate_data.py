"""``generate_data``: synthetic segmentation data in the ``dataset`` layout, deterministic by seed.

  generate_data scenes    --out data/scenes_train --count 1500 --seed 0
  generate_data scenes    --out data/scenes_test  --count 300  --seed 1000000 --test
  generate_data composite --out data/composite    --count 500  --seed 0 [--cutouts DIR --backgrounds DIR]

``scenes``: robot-camera renders of random corridors (scene k = random_scenario(seed + k)); the
val split takes whole scenes (every ``1/val-frac``-th scene), ``--test`` puts everything in the
test split (use a seed range no training set uses). ``composite``: the paper's cut-out
compositor; without ``--cutouts`` / ``--backgrounds`` they are rendered from the simulator and
saved under ``<out>/cutouts/<class>/`` and ``<out>/backgrounds/`` (the same layout users give).
"""

from __future__ import annotations

import argparse
import os
import shlex
import sys

import cv2
import numpy as np
from tqdm import tqdm

from . import synth
from .dataset import DatasetWriter


def get_args_parser():
    p = argparse.ArgumentParser(description="Generate SwipeBot segmentation data")
    p.add_argument("generator", choices=["scenes", "composite"])
    p.add_argument("--out", required=True)
    p.add_argument("--count", type=int, required=True)
    p.add_argument("--seed", type=int, default=0)
    p.add_argument("--size", type=int, nargs=2, default=[320, 240], metavar=("W", "H"))
    p.add_argument("--semantic-classes", default=None)
    p.add_argument("--val-frac", type=float, default=0.1, help="fraction for the val split")
    p.add_argument("--test", action="store_true", help="everything goes to the test split")
    p.add_argument("--views-per-scene", type=int, default=8, help="scenes: renders per random corridor")
    p.add_argument(
        "--close-views",
        type=float,
        default=0.0,
        metavar="FRACTION",
        help="scenes: this fraction of the object views are close-ups, the robot up to 0.35 m off the object "
        "(lining up behind it, pushing it); 0 = the renders of earlier versions",
    )
    p.add_argument(
        "--view-weights",
        type=view_weights_arg,
        default=None,
        metavar="KIND=W[,KIND=W...]",
        help="scenes: the object a view looks at is drawn with probability proportional to its kind's weight "
        "(kinds not named weigh 1), e.g. food_trolley=3,oil_barrel=3; default: uniform, the renders of earlier "
        "versions",
    )
    p.add_argument("--cutouts", default=None, help="composite: folder <class_name>/*.png RGBA (default: render)")
    p.add_argument("--backgrounds", default=None, help="composite: folder of background images (default: render)")
    p.add_argument("--cutouts-per-class", type=int, default=40, help="composite: renders per class")
    p.add_argument("--background-count", type=int, default=60, help="composite: background renders")
    p.add_argument("--min-objects", type=int, default=1)
    p.add_argument("--max-objects", type=int, default=7)
    p.add_argument("--no-progress", action="store_true")
    return p


def view_weights_arg(text: str) -> dict[str, float]:
    """``KIND=W[,KIND=W...]`` -> {kind: weight} (argparse type; a clear error for a malformed list)."""
    weights = {}
    for item in text.split(","):
        kind, sep, value = item.partition("=")
        try:
            weights[kind.strip()] = float(value) if sep else float("nan")
        except ValueError:
            weights[kind.strip()] = float("nan")
    try:
        return synth.check_view_weights(weights)
    except ValueError as exc:
        raise argparse.ArgumentTypeError("%s (expected KIND=W[,KIND=W...])" % exc) from exc


def split_of(index: int, val_frac: float, test: bool) -> str:
    if test:
        return "test"
    if val_frac <= 0:
        return "train"
    every = max(2, round(1.0 / val_frac))
    return "val" if index % every == every - 1 else "train"


def main(argv=None):
    args = get_args_parser().parse_args(argv)
    command = "generate_data " + " ".join(shlex.quote(a) for a in (sys.argv[1:] if argv is None else argv))
    from swipebot_msgs.semantic_classes import load_semantic_classes

    classes = load_semantic_classes(args.semantic_classes)
    size = tuple(args.size)
    progress = not args.no_progress
    manifest = {
        "generator": args.generator,
        "seed": args.seed,
        "size": list(size),
        "command": command,
        "class_names": [c.name for c in classes],
    }
    writer = DatasetWriter(args.out, classes.num_classes, manifest)
    if args.generator == "scenes":
        seeds = set()
        renders = synth.render_scenes(
            args.count,
            args.seed,
            size,
            args.views_per_scene,
            progress,
            close_fraction=args.close_views,
            view_weights=args.view_weights,
        )
        for i, (scene_seed, rgb, depth, labels) in enumerate(renders):
            seeds.add(scene_seed)
            writer.add(i, split_of(scene_seed - args.seed, args.val_frac, args.test), rgb, labels, depth)
        writer.manifest["scene_seeds"] = [min(seeds), max(seeds)]
        writer.manifest["views_per_scene"] = args.views_per_scene
        writer.manifest["close_views"] = args.close_views
        if args.view_weights is not None:
            writer.manifest["view_weights"] = args.view_weights
    else:
        if args.cutouts:
            cutouts = synth.load_cutouts(args.cutouts, classes)
        else:
            folder = os.path.join(args.out, "cutouts")
            cutouts = []
            for k, (name, cut) in enumerate(
                synth.render_cutouts(classes, args.cutouts_per_class, args.seed, size, progress)
            ):
                synth.save_cutout(folder, name, k, cut)
                cutouts.append(cut)
        if args.backgrounds:
            backgrounds, bg_depths = synth.load_backgrounds(args.backgrounds, size), None
        else:
            folder = os.path.join(args.out, "backgrounds")
            os.makedirs(folder, exist_ok=True)
            backgrounds, bg_depths = [], []
            # background scenes use their own seed range (no objects, so no overlap with training scenes matters)
            renders = synth.render_scenes(args.background_count, args.seed + 500000, size, 6, progress, empty=True)
            for k, (_s, rgb, depth, _labels) in enumerate(renders):
                cv2.imwrite(os.path.join(folder, "%05d.png" % k), cv2.cvtColor(rgb, cv2.COLOR_RGB2BGR))
                backgrounds.append(rgb)
                bg_depths.append(depth)
        params = synth.CompositeParams(min_objects=args.min_objects, max_objects=args.max_objects)
        rng = np.random.default_rng(args.seed)
        for i in tqdm(range(args.count), desc="composites", disable=not progress):
            b = int(rng.integers(0, len(backgrounds)))
            rgb, labels, depth, _inst = synth.composite(
                backgrounds[b], cutouts, rng, params, bg_depths[b] if bg_depths else None
            )
            writer.add(i, split_of(i, args.val_frac, args.test), rgb, labels, depth)
        writer.manifest["cutouts"] = len(cutouts)
        writer.manifest["backgrounds"] = len(backgrounds)
    result = writer.close()
    print("wrote %d images to %s: %s" % (result["count"], args.out, result["splits"]))
    return 0
