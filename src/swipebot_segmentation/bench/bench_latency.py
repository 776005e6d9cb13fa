#!/usr/bin/env python3
"""Latency of segmentation_node's frame path per 640x480 frame, for every architecture.

End to end as the node runs it: decode the sensor_msgs Images (colour rgb8, depth 16UC1) and
CameraInfo, inference at the node's input size (default 320x240), back-projection with
cloud_stride 2, packing of the PointCloud2 / labels / overlay messages and their serialisation
(what rospy.publish does). The peer is the oracle path (ground-truth labels instead of the
network) measured in the same run; the ratio is network / oracle. Untrained weights (latency does
not depend on them), traced and frozen as the node runs them (~optimize). Goal for the default
model (lraspp_mobilenet_v3_large): <= 50 ms (>= 20 Hz).

  bench_latency.py [--archs a,b] [--frames N] [--input-size W H] [--threads N]
"""

from __future__ import annotations

import argparse
import io
import os
import statistics
import sys
import time

import numpy as np
import torch

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, "..", "src"))

from sensor_msgs.msg import CameraInfo, Image  # noqa: E402

from swipebot_msgs.semantic_classes import load_semantic_classes  # noqa: E402
from swipebot_segmentation.inference import Segmenter  # noqa: E402
from swipebot_segmentation.models import (  # noqa: E402
    ARCHITECTURES,
    DEFAULT_ARCH,
    INPUTS,
    build_model,
    input_normalisation,
)
from swipebot_segmentation.pipeline import FramePipeline  # noqa: E402
from swipebot_segmentation.projection import BackProjector  # noqa: E402
from swipebot_segmentation.ros_conversions import (  # noqa: E402
    COLOR_ENCODINGS,
    DEPTH_ENCODINGS,
    LABEL_ENCODINGS,
    camera_info_to_intrinsics,
    cloud_to_msg,
    image_to_numpy,
    numpy_to_image,
)

W, H = 640, 480


def frame_messages():
    rng = np.random.default_rng(0)
    rgb = rng.integers(0, 255, (H, W, 3), dtype=np.uint8)
    v = np.arange(H, dtype=np.float32)[:, None]
    depth = np.broadcast_to(600 + 6 * v, (H, W)).astype(np.uint16).copy()  # a floor-like ramp, mm
    depth[:, :20] = 0
    labels = np.zeros((H, W), np.uint8)
    labels[200:400, 100:300] = 1
    labels[150:350, 400:560] = 2

    def img(arr, enc):
        m = Image()
        m.header.frame_id = "camera_color_optical_frame"
        m.height, m.width = arr.shape[:2]
        m.encoding, m.step, m.data = enc, arr.strides[0], arr.tobytes()
        return m

    info = CameraInfo()
    info.width, info.height = W, H
    info.K = [615.0, 0.0, 320.0, 0.0, 615.0, 239.0, 0.0, 0.0, 1.0]
    return img(rgb, "rgb8"), img(depth, "16UC1"), info, img(labels, "mono8")


def one_frame(pipeline, color_msg, depth_msg, info_msg, gt_msg=None):
    """The node's _process without the publishers: returns seconds."""
    t0 = time.perf_counter()
    rgb = image_to_numpy(color_msg, COLOR_ENCODINGS, "color")
    depth = image_to_numpy(depth_msg, DEPTH_ENCODINGS, "depth")
    gt = image_to_numpy(gt_msg, LABEL_ENCODINGS, "labels") if gt_msg is not None else None
    intr = camera_info_to_intrinsics(info_msg, rgb.shape[1], rgb.shape[0])
    result = pipeline.process(rgb, depth, intr, gt)
    header = color_msg.header
    for msg in (
        cloud_to_msg(result.cloud, header),
        numpy_to_image(result.labels, "mono8", header),
        numpy_to_image(result.overlay, "rgb8", header),
    ):
        msg.serialize(io.BytesIO())
    return time.perf_counter() - t0


def measure(pipeline, msgs, frames, warmup=2):
    for _ in range(warmup):
        one_frame(pipeline, *msgs)
    times = [one_frame(pipeline, *msgs) for _ in range(frames)]
    return statistics.median(times), statistics.mean(times)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--archs", default=",".join(ARCHITECTURES))
    p.add_argument("--frames", type=int, default=20, help="frames per real-time architecture")
    p.add_argument("--slow-frames", type=int, default=3, help="frames for the ResNet-101 networks")
    p.add_argument("--input-size", type=int, nargs=2, default=[320, 240])
    p.add_argument("--threads", type=int, default=0)
    p.add_argument("--no-optimize", action="store_true", help="eager networks (the node's ~optimize: false)")
    args = p.parse_args(argv)
    if args.threads:
        torch.set_num_threads(args.threads)
    torch.manual_seed(0)
    classes = load_semantic_classes()
    projector = BackProjector(stride=2, min_depth_m=0.05, max_depth_m=10.0)
    color, depth, info, gt = frame_messages()
    print(
        "segmentation_node frame path, %dx%d frame, network input %dx%d, cloud_stride 2, torch %d threads, CPU"
        % (W, H, args.input_size[0], args.input_size[1], torch.get_num_threads())
    )
    oracle = FramePipeline(classes, None, projector)
    o_med, o_mean = measure(oracle, (color, depth, info, gt), 50)
    print("%-32s median %8.1f ms  mean %8.1f ms  (%6.1f Hz)  [peer]" % ("oracle", 1e3 * o_med, 1e3 * o_mean, 1 / o_med))
    archs = args.archs.split(",")
    # The default network also with colour + depth input (the depth channel is made per frame).
    runs = [(arch, "rgb") for arch in archs] + [(a, "rgbd") for a in archs if a == DEFAULT_ARCH]
    for arch, inputs in runs:
        model = build_model(arch, classes.num_classes, in_channels=INPUTS[inputs]).eval()
        mean_std = input_normalisation(inputs)
        seg = Segmenter(model, *mean_std, tuple(args.input_size), optimize=not args.no_optimize)
        pipeline = FramePipeline(classes, seg, projector)
        frames = args.slow_frames if "resnet" in arch else args.frames
        med, mean = measure(pipeline, (color, depth, info), frames, warmup=1)
        goal = ""
        if arch == DEFAULT_ARCH:
            goal = "  goal <= 50 ms: %s" % ("met" if med <= 0.050 else "NOT met")
        name = arch + (" RGB-D" if inputs == "rgbd" else "")
        print(
            "%-32s median %8.1f ms  mean %8.1f ms  (%6.1f Hz)  ratio to oracle %6.1fx%s"
            % (name, 1e3 * med, 1e3 * mean, 1 / med, med / o_med, goal)
        )
    return 0


if __name__ == "__main__":
    sys.exit(main())
