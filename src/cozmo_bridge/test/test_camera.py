# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The pinhole camera: what is in view, apparent size, cut at the edge, ground truth, noise."""

import dataclasses
import math

from cozmo_bridge.sim.camera import Renderer
from cozmo_bridge.sim.layout import load_layout, parse_layout
from cozmo_bridge.sim.pose import Pose
import cv2
import numpy as np
import pytest

PAPER = load_layout()
EMPTY = dataclasses.replace(PAPER, objects=())


@pytest.fixture(scope='module')
def clean():
    """Render the paper's arena without noise: frames are a function of the pose alone."""
    return Renderer(PAPER, seed=0, noise=False)


def _drawn(renderer, empty, pose):
    """Pixels where a frame differs from the same frame of the empty arena."""
    diff = np.abs(renderer.render(pose).rgb.astype(int) - empty.render(pose).rgb.astype(int))
    return diff.max(axis=2) > 6


def test_frame_format(clean):
    frame = clean.render(Pose())
    assert frame.rgb.shape == (240, 320, 3) and frame.rgb.dtype == np.uint8


def test_cat_at_55_deg_is_in_view_after_a_55_deg_turn_and_not_at_0(clean):
    # The cat stands at +55 deg: outside the 56.5 deg field of view (+-28.25 deg) at heading 0.
    assert clean.render(Pose()).fraction_of('toy_cat') is None
    seen = clean.render(Pose().turned(55)).fraction_of('toy_cat')
    assert seen is not None and seen.visible_fraction == 1.0
    assert 0.03 < seen.image_area_fraction < 0.3
    # The elephant stands behind the robot: only a half turn shows it.
    assert clean.render(Pose()).in_view == ()
    assert clean.render(Pose().turned(180)).fraction_of('elephant').visible_fraction == 1.0


def test_object_is_drawn_at_its_bearing(clean):
    empty = Renderer(EMPTY, seed=0, noise=False)
    for heading, expected_column in ((55, 159.5), (45, None), (65, None)):
        drawn = _drawn(clean, empty, Pose().turned(heading))
        centre = np.nonzero(drawn.any(axis=0))[0].mean()
        if expected_column is not None:
            assert abs(centre - expected_column) < 6
        elif heading < 55:
            assert centre < 159.5 - 20       # the cat is left of the view's centre ...
        else:
            assert centre > 159.5 + 20       # ... or right of it (counter-clockwise turns)


def test_apparent_size_grows_when_driving_towards_the_object(clean):
    areas, widths = [], []
    empty = Renderer(EMPTY, seed=0, noise=False)
    for distance in (-80, -40, 0, 40, 80):
        pose = Pose().turned(55).driven(distance)
        areas.append(clean.render(pose).fraction_of('toy_cat').image_area_fraction)
        widths.append(np.count_nonzero(_drawn(clean, empty, pose).any(axis=0)))
    assert areas == sorted(areas) and areas[-1] > 2 * areas[0]
    assert widths == sorted(widths)
    # Pinhole: width in pixels ~ f * width_mm / depth; depth 230 - d mm for the cat.
    cat = PAPER.object_named('toy_cat')
    f = PAPER.camera.focal_px
    for distance, width in zip((-80, 0, 80), (widths[0], widths[2], widths[4])):
        assert width == pytest.approx(f * cat.size_mm[0] / (230 - distance), rel=0.12)


def test_object_is_cut_at_the_frame_edge(clean):
    seen = clean.render(Pose().turned(30)).fraction_of('toy_cat')
    assert 0.2 < seen.visible_fraction < 0.95


def test_ground_truth_matches_what_is_drawn(clean):
    empty = Renderer(EMPTY, seed=0, noise=False)
    # A camera twice as wide with the same focal length sees the whole cat; its middle half is
    # exactly the normal frame.
    f = PAPER.camera.focal_px
    wide_camera = dataclasses.replace(PAPER.camera, width_px=640,
                                      horizontal_fov_deg=2 * math.degrees(math.atan(320 / f)))
    wide = Renderer(dataclasses.replace(PAPER, camera=wide_camera), seed=0, noise=False)
    wide_empty = Renderer(dataclasses.replace(EMPTY, camera=wide_camera), seed=0, noise=False)
    for heading in (55, 45, 33, 30, 27, 85):
        pose = Pose().turned(heading).driven(40)
        frame, wide_frame = clean.render(pose), wide.render(pose)
        assert np.abs(frame.rgb[:, 2:-2].astype(int)
                      - wide_frame.rgb[:, 162:478].astype(int)).max() <= 2
        drawn = _drawn(clean, empty, pose)
        wide_drawn = _drawn(wide, wide_empty, pose)
        truth = frame.fraction_of('toy_cat')
        assert wide_frame.fraction_of('toy_cat').visible_fraction == 1.0
        if truth is None:
            assert drawn.sum() < 20
            continue
        # Image-area fraction: the share of the frame's pixels where the cat was drawn; its
        # anti-aliased one-pixel rim is the tolerance (between the core and the whole).
        core = cv2.erode(drawn.astype(np.uint8), np.ones((3, 3), np.uint8)).mean()
        assert core <= truth.image_area_fraction <= drawn.mean()
        # Visible fraction: the share of the whole cat (seen in the wide frame) in the frame.
        assert truth.visible_fraction == pytest.approx(drawn.sum() / wide_drawn.sum(), abs=0.04)


def test_nearer_object_hides_the_farther_one():
    text = """\
objects:
  - {name: near, look: cat, position_mm: [100, 0], size_mm: [80, 95]}
  - {name: far, look: elephant, position_mm: [300, 0], size_mm: [60, 50]}
"""
    frame = Renderer(parse_layout(text), noise=False).render(Pose())
    assert [item.name for item in frame.in_view] == ['near']        # far is behind the cat
    far_only = Renderer(parse_layout(text.replace('[100, 0]', '[100, 200]')),
                        noise=False).render(Pose())
    assert far_only.fraction_of('far').visible_fraction == 1.0


def test_object_beside_and_behind_the_camera_is_clipped_not_crashed():
    text = 'objects:\n  - {name: wall_art, look: elephant, position_mm: [10, 60], ' \
           'size_mm: [400, 100], facing_deg: -90}\n'
    renderer = Renderer(parse_layout(text), noise=False)
    for heading in range(-180, 180, 15):
        frame = renderer.render(Pose().turned(heading))
        for item in frame.in_view:
            assert 0 <= item.visible_fraction <= 1 and 0 < item.image_area_fraction <= 1


def test_photo_look_from_a_shipped_package():
    text = ('objects:\n  - {name: flower, look: image, '
            'image: "sklearn.datasets:images/flower.jpg", position_mm: [200, 0], '
            'size_mm: [90, 70]}\n')
    frame = Renderer(parse_layout(text), noise=False).render(Pose())
    seen = frame.fraction_of('flower')
    assert seen.visible_fraction == 1.0 and seen.image_area_fraction > 0.05


def test_objects_look_different_from_each_other_and_from_the_walls(clean):
    cat = clean.render(Pose().turned(55).driven(60))
    elephant = clean.render(Pose().turned(180).driven(60))
    wall = clean.render(Pose())
    # Mean colours per frame's centre crop: ginger, grey and reddish white are far apart.
    means = [frame.rgb[80:160, 120:200].reshape(-1, 3).mean(axis=0)
             for frame in (cat, elephant, wall)]
    for i in range(3):
        for j in range(i + 1, 3):
            assert np.linalg.norm(means[i] - means[j]) > 30
    # The arena is "white" with a reddish hue, as Cozmo's camera sees it.
    red, green, blue = wall.rgb.reshape(-1, 3).mean(axis=0)
    assert red > green + 10 and red > blue + 10 and red > 150


def test_same_seed_same_frames_and_noise_varies():
    a, b = Renderer(PAPER, seed=7), Renderer(PAPER, seed=7)
    pose = Pose().turned(50).driven(20)
    assert np.array_equal(a.render(pose, (2, 5)).rgb, b.render(pose, (2, 5)).rgb)
    assert not np.array_equal(a.render(pose, (2, 5)).rgb, a.render(pose, (2, 6)).rgb)
    assert not np.array_equal(a.render(pose, (2, 5)).rgb, Renderer(PAPER, seed=8).render(
        pose, (2, 5)).rgb)
    # Noise changes pixels, not what is in view.
    clean = Renderer(PAPER, seed=7, noise=False).render(pose)
    noisy = a.render(pose, (2, 5))
    assert noisy.in_view == clean.in_view
    assert 1.0 < np.abs(noisy.rgb.astype(int) - clean.rgb.astype(int)).mean() < 15.0
