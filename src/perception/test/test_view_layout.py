# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The `view_layout` option: the frame's 16 x 12 colour thumbnail after every vector."""

from box_detector import BoxDetector
import numpy as np
from perception.pipeline import Perception, PerceptionConfig
from perception.positional import NO_BOX_FEATURES, position_features
from perception.presence import PresenceEmbedder
from perception.synthetic import arena_frame
from perception.threshold import ThresholdDetector
from perception.view_layout import LAYOUT_FEATURES, LAYOUT_SIZE, view_layout
import pytest

FRAME_SHAPE = (240, 320, 3)
BOX = (40, 60, 80, 40)


def blocks_frame():
    """Return a frame of 20 x 20 pixel cells, cell (row r, column c) coloured (r, c, r + c)."""
    frame = np.zeros(FRAME_SHAPE, np.uint8)
    for r in range(12):
        for c in range(16):
            frame[r * 20:(r + 1) * 20, c * 20:(c + 1) * 20] = (10 * r, 10 * c, 5 * (r + c))
    return frame


def test_the_thumbnail_is_each_cells_mean_colour_row_by_row_from_the_top_left():
    assert LAYOUT_SIZE == (16, 12) and LAYOUT_FEATURES == 576
    layout = view_layout(blocks_frame())
    assert layout.shape == (576,) and layout.dtype == np.float32
    expected = np.array([[10 * r, 10 * c, 5 * (r + c)] for r in range(12) for c in range(16)],
                        np.float32).ravel() / np.float32(255.0)
    np.testing.assert_allclose(layout, expected, rtol=0, atol=1e-7)
    # A cell that mixes two colours is their mean (area interpolation), not one pixel's.
    frame = np.zeros(FRAME_SHAPE, np.uint8)
    frame[:, 10:20] = 255                  # the right half of column 0's cells
    np.testing.assert_allclose(view_layout(frame)[:3], [0.5, 0.5, 0.5], atol=1 / 255)


def test_the_option_appends_it_to_an_objects_vector_after_the_box_features(efficientnet):
    frame = blocks_frame()
    plain = Perception(BoxDetector(BOX), efficientnet, positional_features=True)
    both = Perception(BoxDetector(BOX), efficientnet, positional_features=True, view_layout=True)
    assert (plain.dimension, both.dimension) == (1287, 1287 + 576)
    vector = both.perceive(frame).vector
    assert vector.shape == (1863,) and vector.dtype == np.float32
    assert np.array_equal(vector[:1287], plain.perceive(frame).vector)
    assert np.array_equal(vector[1280:1287], position_features(BOX, frame.shape))
    assert np.array_equal(vector[1287:], view_layout(frame))


def test_an_embedded_empty_view_gets_it_too_and_the_papers_rule_stays_all_minus_one(
        efficientnet):
    frame = arena_frame(np.random.default_rng(21), None)[0]
    embedded = Perception(BoxDetector(None), efficientnet, positional_features=True,
                          nothing_seen='embed_frame', view_layout=True).perceive(frame)
    assert not embedded.object_present and embedded.vector.shape == (1863,)
    assert np.array_equal(embedded.vector[1280:1287], NO_BOX_FEATURES)
    assert np.array_equal(embedded.vector[1287:], view_layout(frame))
    paper = Perception(BoxDetector(None), efficientnet, view_layout=True).perceive(frame)
    assert np.array_equal(paper.vector, np.full(1280 + 576, -1.0, np.float32))


def test_it_is_off_by_default_and_refused_for_the_presence_embedder():
    assert PerceptionConfig().view_layout is False
    with pytest.raises(ValueError, match="'view_layout' is true but embedder 'presence'"):
        Perception(ThresholdDetector(), PresenceEmbedder(), view_layout=True)
    with pytest.raises(ValueError, match="'view_layout' is true but embedder 'presence'"):
        Perception.from_config(PerceptionConfig(embedder='presence', view_layout=True))
