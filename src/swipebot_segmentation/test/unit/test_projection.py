"""Back-projection: a synthetic depth plane gives the analytic points; invalid depth is dropped."""

import numpy as np
import pytest

from swipebot_segmentation.projection import POINT_DTYPE, BackProjector, Intrinsics, ProjectionError

INTR = Intrinsics(fx=100.0, fy=110.0, cx=31.5, cy=23.0)


def tilted_plane(w=64, h=48):
    """Depth of the plane z = 2 + 0.01 * v (metres) seen by INTR: exact per pixel."""
    v = np.arange(h, dtype=np.float32)[:, None]
    return np.broadcast_to(2.0 + 0.01 * v, (h, w)).astype(np.float32)


def test_point_layout_is_the_contract():
    assert POINT_DTYPE.itemsize == 20
    assert [POINT_DTYPE.fields[n][1] for n in ("x", "y", "z", "label", "confidence")] == [0, 4, 8, 12, 16]
    assert POINT_DTYPE.fields["label"][0] == np.dtype("<u4")


def test_plane_matches_analytic_points():
    depth = tilted_plane()
    xyz, valid = BackProjector(stride=1).points(depth, INTR)
    assert valid.all() and xyz.shape == (64 * 48, 3)
    v, u = np.mgrid[0:48, 0:64]
    z = 2.0 + 0.01 * v
    np.testing.assert_allclose(xyz[:, 0], ((u - INTR.cx) * z / INTR.fx).ravel(), atol=1e-5)
    np.testing.assert_allclose(xyz[:, 1], ((v - INTR.cy) * z / INTR.fy).ravel(), atol=1e-5)
    np.testing.assert_allclose(xyz[:, 2], z.ravel(), atol=1e-6)


def test_millimetre_depth_and_invalid_pixels_dropped():
    depth = np.full((48, 64), 1500, np.uint16)
    depth[5, 7] = 0
    depth[10, :] = 0
    xyz, valid = BackProjector(stride=1).points(depth, INTR)
    assert xyz.shape[0] == 48 * 64 - 64 - 1
    assert not valid[5, 7] and not valid[10].any()
    np.testing.assert_allclose(xyz[:, 2], 1.5)

    fdepth = np.full((48, 64), 3.0, np.float32)
    fdepth[0, 0] = np.nan
    fdepth[1, 1] = np.inf
    fdepth[2, 2] = 0.0
    xyz, _ = BackProjector(stride=1, max_depth_m=10.0).points(fdepth, INTR)
    assert xyz.shape[0] == 48 * 64 - 3 and np.isfinite(xyz).all()


def test_stride_keeps_full_resolution_pixel_coordinates():
    depth = tilted_plane()
    xyz, valid = BackProjector(stride=4).points(depth, INTR)
    assert valid.shape == (12, 16)
    # the strided sample (row 1, column 2) is full-resolution pixel (u, v) = (8, 4)
    k = 1 * 16 + 2
    z = 2.0 + 0.01 * 4
    np.testing.assert_allclose(xyz[k], [(8 - INTR.cx) * z / INTR.fx, (4 - INTR.cy) * z / INTR.fy, z], atol=1e-6)


def test_labelled_cloud_samples_labels_and_confidence():
    depth = np.full((8, 8), 1000, np.uint16)
    depth[:, 0] = 0
    labels = np.zeros((8, 8), np.uint8)
    labels[:, 4:] = 3
    conf = np.full((8, 8), 0.25, np.float32)
    cloud = BackProjector(stride=2).labelled_cloud(depth, labels, INTR, conf)
    assert cloud.dtype == POINT_DTYPE and cloud.size == 4 * 3
    np.testing.assert_array_equal(cloud["label"].reshape(4, 3), [[0, 3, 3]] * 4)
    np.testing.assert_allclose(cloud["confidence"], 0.25)
    oracle = BackProjector(stride=2).labelled_cloud(depth, labels, INTR)
    np.testing.assert_array_equal(oracle["confidence"], 1.0)


def test_bad_inputs_raise():
    with pytest.raises(ProjectionError, match="uncalibrated"):
        Intrinsics.from_k([0.0] * 9)
    with pytest.raises(ProjectionError, match="differ in size"):
        BackProjector().labelled_cloud(np.ones((4, 4), np.uint16), np.zeros((4, 5), np.uint8), INTR)
    with pytest.raises(ProjectionError, match="stride"):
        BackProjector(stride=0)
    with pytest.raises(ProjectionError, match="dtype"):
        BackProjector().points(np.ones((4, 4), np.int32), INTR)
