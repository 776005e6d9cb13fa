"""The cut-out compositor: masks equal the visible pasted alpha after occlusion; seeds reproduce."""

import numpy as np
import pytest

from swipebot_segmentation.synth import CompositeParams, Cutout, composite, cutout_from_render, paste


def disk_cutout(radius, colour, class_id):
    size = 2 * radius + 1
    yy, xx = np.mgrid[0:size, 0:size]
    alpha = np.where((yy - radius) ** 2 + (xx - radius) ** 2 <= radius**2, 255, 0).astype(np.uint8)
    rgb = np.zeros((size, size, 3), np.uint8)
    rgb[:] = colour
    return Cutout(np.dstack([rgb, alpha]), class_id)


def pool():
    # a unique colour per cut-out, so every visible pixel tells which cut-out it came from
    return [
        disk_cutout(12, (250, 0, 0), 1),
        disk_cutout(9, (0, 250, 0), 2),
        disk_cutout(15, (0, 0, 250), 3),
        disk_cutout(7, (250, 250, 0), 4),
        disk_cutout(10, (0, 250, 250), 1),
    ]


COLOUR_TO_CLASS = {(250, 0, 0): 1, (0, 250, 0): 2, (0, 0, 250): 3, (250, 250, 0): 4, (0, 250, 250): 1}


def test_masks_equal_visible_alpha():
    background = np.full((60, 80, 3), 7, np.uint8)
    for seed in range(5):
        rng = np.random.default_rng(seed)
        rgb, labels, depth, inst = composite(background, pool(), rng, CompositeParams(min_objects=3, max_objects=7))
        expected = np.zeros(labels.shape, np.uint8)
        for colour, cls in COLOUR_TO_CLASS.items():
            expected[(rgb == colour).all(axis=2)] = cls
        np.testing.assert_array_equal(labels, expected)
        assert ((rgb == 7).all(axis=2) == (labels == 0)).all()  # untouched background is label 0
        assert (labels > 0).sum() > 0 and inst.max() >= 1
        np.testing.assert_array_equal(depth[labels > 0], 0.0)


def test_later_paste_occludes_earlier():
    image = np.zeros((40, 40, 3), np.uint8)
    labels = np.zeros((40, 40), np.uint8)
    a, b = disk_cutout(8, (255, 0, 0), 1), disk_cutout(8, (0, 255, 0), 2)
    first = paste(image, labels, a, np.array([[1.0, 0, 5], [0, 1.0, 5]]))
    second = paste(image, labels, b, np.array([[1.0, 0, 12], [0, 1.0, 12]]))
    overlap = first & second
    assert overlap.any()
    assert (labels[overlap] == 2).all() and (labels[first & ~second] == 1).all()
    assert (image[overlap] == (0, 255, 0)).all()


def test_seed_reproduces_the_image_exactly():
    background = np.random.default_rng(1).integers(0, 255, (48, 64, 3), dtype=np.uint8)
    one = composite(background, pool(), np.random.default_rng(42))
    two = composite(background, pool(), np.random.default_rng(42))
    other = composite(background, pool(), np.random.default_rng(43))
    for x, y in zip(one, two, strict=True):
        np.testing.assert_array_equal(x, y)
    assert not np.array_equal(one[0], other[0])


def test_object_count_range():
    background = np.zeros((100, 100, 3), np.uint8)
    params = CompositeParams(min_objects=2, max_objects=2, min_height_frac=0.05, max_height_frac=0.06)
    _rgb, _labels, _depth, inst = composite(background, pool(), np.random.default_rng(0), params)
    assert inst.max() == 2


def test_cutout_from_render_crops_alpha():
    rgb = np.zeros((30, 30, 3), np.uint8)
    labels = np.zeros((30, 30), np.uint8)
    labels[10:20, 5:25] = 3
    rgb[10:20, 5:25] = 99
    cut = cutout_from_render(rgb, labels, min_pixels=10)
    assert cut.class_id == 3 and cut.rgba.shape == (10, 20, 4)
    assert (cut.rgba[:, :, 3] == 255).all() and (cut.rgba[:, :, :3] == 99).all()
    labels[0, 0] = 3  # touches the border: would be a truncated object
    assert cutout_from_render(rgb, labels, min_pixels=10) is None


def test_bad_params():
    with pytest.raises(ValueError):
        CompositeParams(min_objects=0).validate()
    with pytest.raises(ValueError, match="no cut-outs"):
        composite(np.zeros((10, 10, 3), np.uint8), [], np.random.default_rng(0))


def test_user_folders_round_trip(tmp_path):
    """Cut-outs saved as <class>/*.png RGBA and background photos load back for the compositor."""
    import cv2

    from swipebot_msgs.semantic_classes import load_semantic_classes
    from swipebot_segmentation.synth import load_backgrounds, load_cutouts, save_cutout

    classes = load_semantic_classes()
    save_cutout(str(tmp_path / "cutouts"), "trash_can", 0, disk_cutout(5, (10, 20, 30), 2))
    (tmp_path / "bg").mkdir()
    cv2.imwrite(str(tmp_path / "bg" / "photo.jpg"), np.full((30, 40, 3), 50, np.uint8))
    cutouts = load_cutouts(str(tmp_path / "cutouts"), classes)
    assert len(cutouts) == 1 and cutouts[0].class_id == 2
    np.testing.assert_array_equal(cutouts[0].rgba, disk_cutout(5, (10, 20, 30), 2).rgba)
    backgrounds = load_backgrounds(str(tmp_path / "bg"), (64, 48))
    assert backgrounds[0].shape == (48, 64, 3)
    with pytest.raises(ValueError, match="no cut-outs"):
        load_cutouts(str(tmp_path / "bg"), classes)
