"""segmentation_node: the ROS ring around :class:`~swipebot_segmentation.pipeline.FramePipeline`.

Subscribes (message_filters ApproximateTimeSynchronizer, ``~sync_slop_s``):
  camera/color/image_raw (rgb8/bgr8), camera/aligned_depth_to_color/image_raw (16UC1 mm or 32FC1 m),
  camera/color/camera_info, and in ``perception: oracle`` mode also camera/ground_truth/labels (mono8).
Publishes: segmentation/labels (mono8), segmentation/overlay (rgb8), segmentation/points
(PointCloud2, docs/architecture.md layout), all with the colour image's header.

Frames are processed by one worker thread, always the newest synchronised set (older ones are
dropped, not queued), so latency does not grow when inference is slower than the camera.
"""

from __future__ import annotations

import dataclasses
import threading
import time

import message_filters
import rospy
from sensor_msgs.msg import CameraInfo, Image, PointCloud2

from swipebot_msgs.semantic_classes import SemanticClassesError, load_semantic_classes

from .inference import InputError, Segmenter
from .models import ModelFileError, class_names_by_id
from .params import NodeParams, ParamsError
from .pipeline import FramePipeline
from .projection import BackProjector, ProjectionError
from .ros_conversions import (
    COLOR_ENCODINGS,
    DEPTH_ENCODINGS,
    LABEL_ENCODINGS,
    ConversionError,
    camera_info_to_intrinsics,
    cloud_to_msg,
    image_to_numpy,
    numpy_to_image,
)

TOPIC_COLOR = "camera/color/image_raw"
TOPIC_DEPTH = "camera/aligned_depth_to_color/image_raw"
TOPIC_INFO = "camera/color/camera_info"
TOPIC_GT = "camera/ground_truth/labels"


class StartupError(RuntimeError):
    """The node cannot start (bad parameter, classes file or model); the text says why."""


def load_params() -> NodeParams:
    values = {}
    for field in dataclasses.fields(NodeParams):
        if rospy.has_param("~" + field.name):
            values[field.name] = rospy.get_param("~" + field.name)
    return NodeParams.from_dict(values)


class SegmentationNode:
    def __init__(self):
        try:
            self.params = load_params()
            self.classes = load_semantic_classes(self.params.semantic_classes or None)
        except (ParamsError, SemanticClassesError) as exc:
            raise StartupError(str(exc)) from exc
        p = self.params
        self.oracle = p.perception == "oracle"
        segmenter = None
        if not self.oracle:
            if p.num_threads:
                import torch

                torch.set_num_threads(p.num_threads)
            size = (p.input_width, p.input_height) if p.input_width else None
            try:
                segmenter = Segmenter.from_file(
                    p.resolved_model_path(), class_names_by_id(self.classes), p.device, size, p.optimize
                )
            except ModelFileError as exc:
                raise StartupError("cannot use the model: %s" % exc) from exc
            rospy.loginfo(
                "segmentation_node: %s (%s) %s, input %dx%d on %s",
                segmenter.meta["arch"],
                segmenter.meta.get("inputs", "rgb"),
                p.resolved_model_path(),
                segmenter.input_size[0],
                segmenter.input_size[1],
                p.device,
            )
        else:
            rospy.loginfo("segmentation_node: perception oracle (labels from %s)", rospy.resolve_name(TOPIC_GT))
        projector = BackProjector(p.cloud_stride, p.min_depth_m, p.max_depth_m)
        self.pipeline = FramePipeline(self.classes, segmenter, projector, p.overlay_alpha)

        self.pub_labels = rospy.Publisher("segmentation/labels", Image, queue_size=2)
        self.pub_overlay = rospy.Publisher("segmentation/overlay", Image, queue_size=2)
        self.pub_points = rospy.Publisher("segmentation/points", PointCloud2, queue_size=2)

        topics = [(TOPIC_COLOR, Image), (TOPIC_DEPTH, Image), (TOPIC_INFO, CameraInfo)]
        if self.oracle:
            topics.append((TOPIC_GT, Image))
        self.counts = {name: 0 for name, _ in topics}
        self.subs = []
        for name, msg_type in topics:
            sub = message_filters.Subscriber(name, msg_type, queue_size=2, buff_size=2**24)
            sub.registerCallback(self._count, name)
            self.subs.append(sub)
        self.sync = message_filters.ApproximateTimeSynchronizer(self.subs, p.sync_queue_size, p.sync_slop_s)
        self.sync.registerCallback(self._on_set)

        self._cond = threading.Condition()
        self._latest = None
        self._last_set_wall = time.monotonic()
        self.frames = 0
        self.errors = 0
        self._sum_total = self._sum_inf = 0.0
        self._worker = threading.Thread(target=self._work, name="segmentation_worker", daemon=True)
        self._worker.start()
        self._watchdog = rospy.Timer(rospy.Duration(p.input_timeout_s), self._check_inputs)

    def _count(self, _msg, name):
        self.counts[name] += 1

    def _on_set(self, *msgs):
        with self._cond:
            self._latest = msgs
            self._last_set_wall = time.monotonic()
            self._cond.notify()

    def _check_inputs(self, _event):
        silent_for = time.monotonic() - self._last_set_wall
        if silent_for >= self.params.input_timeout_s:
            missing = [rospy.resolve_name(n) for n, c in self.counts.items() if c == 0]
            detail = (
                "never received: %s" % ", ".join(missing)
                if missing
                else "messages arrive (%s) but their stamps do not match within %.3f s"
                % (
                    ", ".join("%s %d" % (rospy.resolve_name(n), c) for n, c in self.counts.items()),
                    self.params.sync_slop_s,
                )
            )
            rospy.logwarn("segmentation_node: no synchronised input for %.0f s; %s", silent_for, detail)
        elif self.frames:
            rospy.loginfo_throttle(
                30.0,
                "segmentation_node: %d frames, %d bad, mean latency %.1f ms (inference %.1f ms)"
                % (self.frames, self.errors, 1e3 * self._sum_total / self.frames, 1e3 * self._sum_inf / self.frames),
            )

    def _work(self):
        while not rospy.is_shutdown():
            with self._cond:
                while self._latest is None and not rospy.is_shutdown():
                    self._cond.wait(0.5)
                msgs, self._latest = self._latest, None
            if msgs is None:
                continue
            try:
                self._process(*msgs)
            except (ConversionError, InputError, ProjectionError) as exc:
                self.errors += 1
                rospy.logerr_throttle(5.0, "segmentation_node: frame dropped: %s" % exc)
            except Exception as exc:  # keep running on anything unexpected, but say what happened
                self.errors += 1
                rospy.logerr_throttle(5.0, "segmentation_node: frame failed: %r" % exc)

    def _process(self, color_msg, depth_msg, info_msg, gt_msg=None):
        rgb = image_to_numpy(color_msg, COLOR_ENCODINGS, rospy.resolve_name(TOPIC_COLOR))
        depth = image_to_numpy(depth_msg, DEPTH_ENCODINGS, rospy.resolve_name(TOPIC_DEPTH))
        gt = image_to_numpy(gt_msg, LABEL_ENCODINGS, rospy.resolve_name(TOPIC_GT)) if gt_msg is not None else None
        intr = camera_info_to_intrinsics(info_msg, rgb.shape[1], rgb.shape[0])
        with_overlay = self.pub_overlay.get_num_connections() > 0  # rviz only: skip the work otherwise
        result = self.pipeline.process(rgb, depth, intr, gt, with_overlay)
        header = color_msg.header
        self.pub_points.publish(cloud_to_msg(result.cloud, header))
        self.pub_labels.publish(numpy_to_image(result.labels, "mono8", header))
        if with_overlay:
            self.pub_overlay.publish(numpy_to_image(result.overlay, "rgb8", header))
        self.frames += 1
        self._sum_total += result.total_s
        self._sum_inf += result.inference_s
        rospy.logdebug(
            "segmentation_node: frame %.1f ms (inference %.1f ms)", 1e3 * result.total_s, 1e3 * result.inference_s
        )


def main():
    rospy.init_node("segmentation_node")
    try:
        SegmentationNode()
    except StartupError as exc:
        rospy.logfatal("segmentation_node refuses to start: %s" % exc)
        raise SystemExit(1) from None
    rospy.spin()
