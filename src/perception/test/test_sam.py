# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The SAM detector: the paper's average-pixel rule, and a tiny SAM through the real loader."""

import numpy as np
from perception.checkpoints import CheckpointError
from perception.pipeline import Perception, PerceptionConfig
from perception.sam import SamDetector, select_object_segment
from perception.synthetic import arena_frame
import pytest


def _segments(frame, truth):
    """SAM-like records: the wall, the floor, the object and one of its parts."""
    wall = np.zeros(frame.shape[:2], bool)
    wall[:96] = True
    floor = ~wall
    obj = np.zeros_like(wall)
    x, y, w, h = truth
    obj[y:y + h, x:x + w] = True
    part = np.zeros_like(wall)
    part[y:y + h // 2, x:x + w // 2] = True
    return [{'segmentation': m & ~(obj if m is not obj and m is not part else 0),
             'predicted_iou': 0.9} for m in (wall, floor, obj, part)]


def test_the_rule_keeps_the_object_not_the_white_arena():
    frame, truth = arena_frame(np.random.default_rng(0), 'flower.jpg', (200, 150), (70, 70))
    truth_box = truth
    segments = _segments(frame, truth)
    for record in segments[:2]:
        assert frame[record['segmentation']].mean() > 191.25   # the background's mean
    detection = select_object_segment(frame, segments)
    assert detection is not None and detection.box == truth_box
    assert detection.mean_pixel_value <= 191.25 and detection.confidence == 0.9


def test_only_background_segments_mean_nothing_seen():
    frame, truth = arena_frame(np.random.default_rng(0), 'flower.jpg', (200, 150), (70, 70))
    assert select_object_segment(frame, _segments(frame, truth)[:2]) is None
    empty, _ = arena_frame(np.random.default_rng(0), None)
    whole = [{'segmentation': np.ones(empty.shape[:2], bool), 'predicted_iou': 1.0}]
    assert select_object_segment(empty, whole) is None
    assert select_object_segment(empty, []) is None


def test_the_threshold_is_a_parameter():
    frame, truth = arena_frame(np.random.default_rng(0), 'flower.jpg', (200, 150), (70, 70))
    assert select_object_segment(frame, _segments(frame, truth), mean_pixel_threshold=10) is None


def test_tiny_sam_loads_and_segments_through_segment_anything(tiny_sam):
    model_type, checkpoint = tiny_sam
    config = PerceptionConfig(detector='sam', embedder='presence', sam_model_type=model_type,
                              sam_checkpoint=checkpoint, sam_points_per_side=2)
    perception = Perception.from_config(config)
    frame, _ = arena_frame(np.random.default_rng(0), 'flower.jpg', (160, 120), (100, 100))
    percept = perception.perceive(frame)
    # Random weights segment nonsense; the rule still holds for whatever SAM returned.
    assert percept.vector.tolist() == ([1.0] if percept.object_present else [-1.0])
    if percept.object_present:
        assert percept.detection.mean_pixel_value <= 191.25


def test_missing_and_wrong_sam_checkpoints(tiny_sam, tmp_path):
    from perception import sam
    model_type, checkpoint = tiny_sam
    missing = str(tmp_path / 'sam_vit_b_01ec64.pth')
    with pytest.raises(CheckpointError) as error:
        SamDetector(missing, 'vit_b')
    message = str(error.value)
    assert "'sam_checkpoint'" in message and missing in message and 'no such file' in message
    assert 'segment-anything vit_b state dict' in message
    sam.ARCHITECTURES['test_wider'] = dict(sam.ARCHITECTURES[model_type], encoder_embed_dim=32)
    try:
        with pytest.raises(CheckpointError, match="'sam_checkpoint'.*could not load it"):
            SamDetector(checkpoint, 'test_wider')
    finally:
        sam.ARCHITECTURES.pop('test_wider')
    with pytest.raises(ValueError, match="'sam_model_type' is 'vit_x'"):
        SamDetector(checkpoint, 'vit_x')
