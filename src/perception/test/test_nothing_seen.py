# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The `nothing_seen` option: 'embed_frame' embeds the empty view instead of the -1 vector."""

from curiosity_common.nothing_seen import is_nothing_seen
import numpy as np
from perception.clip import ClipEmbedder
from perception.detection import from_box
from perception.dinov2 import Dinov2Embedder
from perception.pipeline import NOTHING_SEEN_RULES, Perception, PerceptionConfig
from perception.synthetic import arena_frame
from perception.threshold import ThresholdDetector
import pytest

UNIFORM = (0, 127, 128, 200, 255)       # grey levels of frames of one colour


def cosine(a, b):
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))


def uniform(level):
    return np.full((240, 320, 3), level, np.uint8)


def test_an_empty_view_is_the_embedding_of_the_whole_frame(efficientnet):
    perception = Perception(ThresholdDetector(), efficientnet, nothing_seen='embed_frame')
    frame = arena_frame(np.random.default_rng(21), None)[0]
    percept = perception.perceive(frame)
    assert not percept.object_present and percept.detection is None
    assert percept.vector.shape == (1280,) and perception.dimension == 1280
    assert np.array_equal(percept.vector,
                          efficientnet.embed(frame, from_box(frame, 0, 0, 320, 240, 0.0)))
    assert not is_nothing_seen(percept.vector)


def test_with_positional_features_an_empty_view_ends_with_zeros(efficientnet):
    perception = Perception(ThresholdDetector(), efficientnet, positional_features=True,
                            nothing_seen='embed_frame')
    percept = perception.perceive(arena_frame(np.random.default_rng(22), None)[0])
    assert not percept.object_present and percept.vector.shape == (1287,)
    assert np.array_equal(percept.vector[1280:], np.zeros(7, np.float32))
    assert not is_nothing_seen(percept.vector)


@pytest.mark.parametrize('positional', [False, True])
def test_a_frame_of_one_colour_is_never_taken_for_nothing_seen(efficientnet, positional):
    perception = Perception(ThresholdDetector(), efficientnet, positional_features=positional,
                            nothing_seen='embed_frame')
    for level in UNIFORM:
        percept = perception.perceive(uniform(level))
        assert not percept.object_present, level
        vector = percept.vector
        assert np.isfinite(vector).all() and np.linalg.norm(vector) > 0, level
        assert not is_nothing_seen(vector), level
        # EfficientNet-Lite pools ReLU6 outputs: never negative, so never -1.
        assert vector.min() >= 0.0, level


def test_transformer_embedders_embed_empty_views_too(models):
    frame = arena_frame(np.random.default_rng(23), None)[0]
    for embedder in (ClipEmbedder(str(models / 'clip')), Dinov2Embedder(str(models / 'dinov2'))):
        perception = Perception(ThresholdDetector(), embedder, positional_features=True,
                                nothing_seen='embed_frame')
        for view in (frame, uniform(0), uniform(255)):
            percept = perception.perceive(view)
            assert not percept.object_present and percept.vector.shape == (perception.dimension,)
            assert not is_nothing_seen(percept.vector), embedder.name
        if embedder.name == 'clip':     # CLIP+'s own "+" is "no box" too, not the whole frame
            assert perception.dimension == 519
            assert np.array_equal(percept.vector[512:], np.zeros(7, np.float32))


def test_empty_views_are_alike_and_unlike_an_object_under_the_cosine(efficientnet):
    # What the competence and the variance-of-cosine split then see: plain cosines.
    perception = Perception(ThresholdDetector(), efficientnet, positional_features=True,
                            nothing_seen='embed_frame')
    rng = np.random.default_rng(24)
    empty = [perception.perceive(arena_frame(rng, None)[0]).vector for _ in range(3)]
    seen = perception.perceive(arena_frame(rng, 'china.jpg', (160, 130), (110, 80))[0])
    assert seen.object_present
    alike = min(cosine(a, b) for a in empty for b in empty)
    unlike = max(cosine(a, seen.vector) for a in empty)
    assert alike > 0.95 and unlike < alike - 0.3, (alike, unlike)


def test_an_embedder_that_gives_minus_ones_for_an_empty_view_is_refused():
    class MinusOnes:
        name, dimension = 'minus_ones', 4

        def embed(self, frame, detection):
            return np.full(4, -1.0, np.float32)

    perception = Perception(ThresholdDetector(), MinusOnes(), nothing_seen='embed_frame')
    with pytest.raises(ValueError, match="embedder 'minus_ones' embedded an empty view as the "
                                         'all -1'):
        perception.perceive(arena_frame(np.random.default_rng(25), None)[0])


def test_bad_rules_and_presence_with_embed_frame_name_the_parameter():
    assert NOTHING_SEEN_RULES == ('paper', 'embed_frame')
    with pytest.raises(ValueError, match="'nothing_seen' is 'frame'; expected one of "
                                         r"\('paper', 'embed_frame'\)"):
        Perception.from_config(PerceptionConfig(embedder='presence', nothing_seen='frame'))
    with pytest.raises(ValueError, match="'nothing_seen' is 'embed_frame' but embedder "
                                         "'presence'"):
        Perception.from_config(PerceptionConfig(embedder='presence', nothing_seen='embed_frame'))
