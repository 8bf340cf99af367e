# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The `positional_features` option: the "+" of CLIP+ appended to any embedder's vector."""

from box_detector import BoxDetector
import numpy as np
from perception.clip import ClipEmbedder
from perception.pipeline import Perception, PerceptionConfig
from perception.positional import NO_BOX_FEATURES, POSITION_FEATURES, position_features
from perception.presence import PresenceEmbedder
from perception.synthetic import arena_frame
import pytest

FRAME_SHAPE = (240, 320, 3)
# Box (x=32, y=48, w=64, h=96) in a 320x240 frame: width 64/320, height 96/240, centre
# (32 + 32)/320 and (48 + 48)/240, left 32/320, top 48/240, area 64 * 96 / (320 * 240).
BOX = (32, 48, 64, 96)
BOX_FEATURES = np.array([0.2, 0.4, 0.2, 0.4, 0.1, 0.2, 0.08], np.float32)


def test_the_seven_features_of_a_box_are_exact_and_in_the_documented_order():
    assert POSITION_FEATURES == ('width', 'height', 'centre_x', 'centre_y', 'left', 'top',
                                 'area')
    features = position_features(BOX, FRAME_SHAPE)
    assert features.dtype == np.float32 and np.array_equal(features, BOX_FEATURES)
    assert position_features((0, 0, 320, 240), FRAME_SHAPE).tolist() == \
        [1.0, 1.0, 0.5, 0.5, 0.0, 0.0, 1.0]
    assert np.array_equal(NO_BOX_FEATURES, np.zeros(7, np.float32))


def test_the_option_appends_the_box_features_to_the_embedders_vector():
    frame = np.full(FRAME_SHAPE, 220, np.uint8)
    perception = Perception(BoxDetector(BOX), PresenceEmbedder(), positional_features=True)
    assert perception.dimension == 1 + 7
    percept = perception.perceive(frame)
    assert percept.object_present and percept.detection.box == BOX
    assert percept.vector.dtype == np.float32
    assert np.array_equal(percept.vector, np.concatenate([[1.0], BOX_FEATURES]).astype(
        np.float32))


def test_efficientnet_plus_is_1287_d_and_its_first_1280_are_the_plain_vector(efficientnet):
    frame, (x, y, w, h) = arena_frame(np.random.default_rng(11), 'china.jpg', (120, 140),
                                      (90, 70))
    plain = Perception(BoxDetector((x, y, w, h)), efficientnet)
    plus = Perception(BoxDetector((x, y, w, h)), efficientnet, positional_features=True)
    assert (plain.dimension, plus.dimension) == (1280, 1287)
    vector = plus.perceive(frame).vector
    assert vector.shape == (1287,) and vector.dtype == np.float32
    assert np.array_equal(vector[:1280], plain.perceive(frame).vector)
    assert np.array_equal(vector[1280:], position_features((x, y, w, h), frame.shape))


def test_with_the_option_and_the_papers_rule_nothing_seen_is_all_minus_one(efficientnet):
    frame = arena_frame(np.random.default_rng(12), None)[0]
    for embedder, length in ((PresenceEmbedder(), 8), (efficientnet, 1287)):
        perception = Perception(BoxDetector(None), embedder, positional_features=True)
        percept = perception.perceive(frame)
        assert not percept.object_present and percept.detection is None
        assert np.array_equal(percept.vector, np.full(length, -1.0, np.float32))


def test_off_by_default_the_vectors_are_the_embedders_own_bit_for_bit(efficientnet):
    config = PerceptionConfig()
    assert (config.positional_features, config.nothing_seen) == (False, 'paper')
    frame, (x, y, w, h) = arena_frame(np.random.default_rng(13), 'flower.jpg')
    perception = Perception(BoxDetector((x, y, w, h)), efficientnet)
    detection = BoxDetector((x, y, w, h)).detect(frame)
    assert np.array_equal(perception.perceive(frame).vector, efficientnet.embed(frame,
                                                                                detection))
    presence = Perception.from_config(PerceptionConfig(embedder='presence'))
    assert presence.dimension == 1
    assert presence.perceive(arena_frame(np.random.default_rng(14), None)[0]).vector.tolist() \
        == [-1.0]


def test_clip_already_has_the_plus_and_gets_it_once(models):
    frame, (x, y, w, h) = arena_frame(np.random.default_rng(15), 'flower.jpg', (120, 100),
                                      (80, 60))
    embedder = ClipEmbedder(str(models / 'clip'))
    perception = Perception(BoxDetector((x, y, w, h)), embedder, positional_features=True)
    assert perception.dimension == 519
    vector = perception.perceive(frame).vector
    assert vector.shape == (519,)
    assert np.array_equal(vector[512:], position_features((x, y, w, h), frame.shape))


def test_the_option_is_a_parameter_of_the_config():
    perception = Perception.from_config(PerceptionConfig(embedder='presence',
                                                         positional_features=True))
    assert perception.dimension == 8 and perception.positional_features
    frame, _ = arena_frame(np.random.default_rng(16), 'china.jpg', (150, 140), (120, 90))
    percept = perception.perceive(frame)
    assert percept.object_present and percept.vector[0] == 1.0
    assert np.array_equal(percept.vector[1:],
                          position_features(percept.detection.box, frame.shape))


def test_a_positional_weight_multiplies_the_seven_features_and_nothing_else(efficientnet):
    frame = arena_frame(np.random.default_rng(5))[0]
    plain = Perception(BoxDetector(BOX), efficientnet, positional_features=True,
                       view_layout=True).perceive(frame).vector
    weighted = Perception(BoxDetector(BOX), efficientnet, positional_features=True,
                          view_layout=True, positional_weight=20.0).perceive(frame).vector
    assert weighted.shape == plain.shape == (1280 + 7 + 576,) and weighted.dtype == np.float32
    np.testing.assert_array_equal(weighted[1280:1287], BOX_FEATURES * np.float32(20.0))
    np.testing.assert_array_equal(weighted[:1280], plain[:1280])
    np.testing.assert_array_equal(weighted[1287:], plain[1287:])
    # A view without an object keeps its zeros, and the paper's -1 vector stays all -1.
    empty = Perception(BoxDetector(None), efficientnet, positional_features=True,
                       nothing_seen='embed_frame', positional_weight=20.0).perceive(frame)
    assert np.array_equal(empty.vector[1280:], NO_BOX_FEATURES)
    paper = Perception(BoxDetector(None), efficientnet, positional_features=True,
                       positional_weight=20.0).perceive(frame)
    assert np.array_equal(paper.vector, np.full(1287, -1.0, np.float32))


def test_a_positional_weight_needs_the_features_and_its_range():
    assert PerceptionConfig().positional_weight == 1.0
    with pytest.raises(ValueError, match="'positional_weight' is 20.0 but the vectors have no"):
        Perception(BoxDetector(BOX), PresenceEmbedder(), positional_weight=20.0)
    for bad in (0.5, 101.0, 'x'):
        with pytest.raises(ValueError, match="'positional_weight' is"):
            Perception(BoxDetector(BOX), PresenceEmbedder(), positional_features=True,
                       positional_weight=bad)
