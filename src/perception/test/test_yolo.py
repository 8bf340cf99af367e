# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The darknet reader and the YOLO detector, on generated .cfg/.weights files."""

from conftest import darknet_weights
import numpy as np
from perception.checkpoints import CheckpointError
from perception.darknet import build, DarknetError, parse_cfg
from perception.pipeline import Perception, PerceptionConfig
from perception.synthetic import arena_frame, iou
from perception.yolo import YoloDetector
import pytest
import torch

# The layer types of YOLOv4 / YOLOv4-tiny: bn + mish/leaky convs, grouped route, SPP maxpools,
# shortcut, upsample and two yolo heads with scale_x_y.
V4_LIKE_CFG = """[net]
width=32
height=32
channels=3

[convolutional]
batch_normalize=1
filters=8
size=3
stride=2
pad=1
activation=mish

[route]
layers=-1
groups=2
group_id=1

[convolutional]
batch_normalize=1
filters=8
size=3
stride=1
pad=1
activation=leaky

[shortcut]
from=-3
activation=linear

[maxpool]
size=5
stride=1

[route]
layers=-1,-2

[maxpool]
size=2
stride=2

[convolutional]
filters=18
size=1
stride=1
pad=1
activation=linear

[yolo]
mask=0,1,2
anchors=4,4, 8,8, 12,12, 16,16, 20,20, 24,24
classes=1
num=6
scale_x_y=1.05

[route]
layers=-4

[upsample]
stride=2

[convolutional]
filters=18
size=1
stride=1
pad=1
activation=logistic

[yolo]
mask=3,4,5
anchors=4,4, 8,8, 12,12, 16,16, 20,20, 24,24
classes=1
num=6
"""
# Floats per convolution: bn conv 8x3x3x3 (+4x8), grouped-route conv 8x4x3x3 (+4x8),
# head 1x1 18x16 (+18), head 1x1 18x16 (+18).
V4_FLOATS = (8 * 27 + 32) + (8 * 36 + 32) + (18 * 16 + 18) + (18 * 16 + 18)


def test_yolov4_layer_types_build_run_and_use_every_weight():
    rng = np.random.default_rng(0)
    # Positive floats throughout keep the batch-norm variances valid.
    model = build(V4_LIKE_CFG, darknet_weights([rng.uniform(0.01, 0.2, V4_FLOATS)]))
    rows = model(torch.rand(1, 3, 32, 32))
    # Heads at 8x8 (after the stride-2 conv and maxpool) and 32x32 (the 16x16 route,
    # upsampled), 3 anchors each, rows of 5 + 1 numbers.
    assert rows.shape == (3 * 8 * 8 + 3 * 32 * 32, 6)
    assert torch.isfinite(rows).all() and ((rows[:, 4:] >= 0) & (rows[:, 4:] <= 1)).all()
    with pytest.raises(DarknetError, match='belongs to another network'):
        build(V4_LIKE_CFG, darknet_weights([rng.uniform(0.01, 0.2, V4_FLOATS + 1)]))
    with pytest.raises(DarknetError, match='too short'):
        build(V4_LIKE_CFG, darknet_weights([rng.uniform(0.01, 0.2, V4_FLOATS - 1)]))


def test_batch_norm_is_folded_as_darknet_computes_it():
    cfg = '[net]\nwidth=8\nheight=8\n\n[convolutional]\nbatch_normalize=1\nfilters=1\n' \
          'size=1\nstride=1\npad=1\nactivation=linear\n'
    bias, scale, mean, variance, weight = 0.5, 2.0, 0.25, 4.0, 3.0
    model = build(cfg, darknet_weights([[bias], [scale], [mean], [variance], [weight] * 3]))
    out = model.convs['0'](torch.full((1, 3, 2, 2), 0.1))
    expected = (3 * weight * 0.1 - mean) / (np.sqrt(variance) + 1e-6) * scale + bias
    assert torch.allclose(out, torch.full_like(out, expected))


def test_old_header_with_a_32_bit_seen_counter_is_read():
    cfg = '[net]\nwidth=8\nheight=8\n\n[convolutional]\nfilters=1\nsize=1\nactivation=linear\n'
    build(cfg, darknet_weights([[0.0], [1.0] * 3], major=0, minor=1))


@pytest.mark.parametrize('text,message', [
    ('[convolutional]\nfilters=1\n', r'first section must be \[net\]'),
    ('[net]\n\n[dropout]\n', r'\[dropout\] is not supported'),
    ('[net]\nfilters\n', 'expected \\[section\\] or key=value'),
    ('[net]\n\n[convolutional]\nfilters=2\nactivation=gelu\n', "activation 'gelu'"),
])
def test_bad_cfg_files_are_errors_that_say_where(text, message):
    with pytest.raises(DarknetError, match=message):
        build(text, darknet_weights([]))
    if 'first section' in message:
        with pytest.raises(DarknetError):
            parse_cfg(text)


def test_yolo_keeps_the_most_confident_box(dark_finder):
    detector = YoloDetector(*dark_finder, confidence=0.5)
    frame, truth = arena_frame(np.random.default_rng(0), 'flower.jpg', (230, 150), (90, 90))
    detection = detector.detect(frame)
    assert detection is not None and detection.confidence > 0.9
    assert iou(detection.box, truth) > 0.2
    x, y, w, h = detection.box
    assert truth[0] <= x + w / 2 <= truth[0] + truth[2]
    assert truth[1] <= y + h / 2 <= truth[1] + truth[3]
    assert detector.detect(arena_frame(np.random.default_rng(0), None)[0]) is None


def test_yolo_with_clip_plus_gives_519_or_the_minus_one_vector(dark_finder, models):
    config = PerceptionConfig(detector='yolo', embedder='clip', yolo_cfg=dark_finder[0],
                              yolo_weights=dark_finder[1], yolo_confidence=0.5,
                              clip_model=str(models / 'clip'))
    perception = Perception.from_config(config)
    rng = np.random.default_rng(1)
    seen = perception.perceive(arena_frame(rng, 'flower.jpg', (100, 100), (80, 80))[0])
    assert seen.object_present and seen.vector.shape == (519,)
    assert (seen.detector_name, seen.encoder_name) == ('yolo', 'clip')
    empty = perception.perceive(arena_frame(rng, None)[0])
    assert not empty.object_present and empty.vector.tolist() == [-1.0] * 519


def test_missing_or_wrong_yolo_files_name_parameter_path_and_files(dark_finder, tmp_path):
    cfg, weights = dark_finder
    missing = str(tmp_path / 'yolov4.weights')
    with pytest.raises(CheckpointError) as error:
        YoloDetector(cfg, missing)
    assert "'yolo_weights'" in str(error.value) and missing in str(error.value)
    assert 'darknet weights' in str(error.value) and 'no such file' in str(error.value)
    with pytest.raises(CheckpointError, match="'yolo_cfg' is ''.*no path given"):
        YoloDetector('', weights)
    short = tmp_path / 'short.weights'
    short.write_bytes(darknet_weights([np.zeros(5)]))
    with pytest.raises(CheckpointError, match="'yolo_weights'.*too short"):
        YoloDetector(cfg, str(short))
