# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The YOLO detector through OpenCV DNN, on generated darknet .cfg/.weights files."""

from conftest import (CLASS_LOGIT, darknet_weights, TINY_YOLO_CFG, tiny_yolo_logit,
                      tiny_yolo_weights)
import cv2
import numpy as np
from perception.checkpoints import CheckpointError
from perception.pipeline import Perception, PerceptionConfig
from perception.synthetic import arena_frame, iou
from perception.yolo import YoloDetector
import pytest


def sigmoid(x):
    return 1.0 / (1.0 + np.exp(-x))


def write(tmp_path, cfg=TINY_YOLO_CFG, weights=None, name='net'):
    """Write a .cfg/.weights pair (the tiny YOLO's weights unless given); return the paths."""
    cfg_path, weights_path = tmp_path / f'{name}.cfg', tmp_path / f'{name}.weights'
    cfg_path.write_text(cfg)
    weights_path.write_bytes(tiny_yolo_weights() if weights is None else weights)
    return str(cfg_path), str(weights_path)


def one_grey_cell(grey):
    """
    Return a white 320x256 frame whose network cell (row 3, column 4) is ``grey``.

    320x256 is 5 x 4 times the 64x64 input, so the cell's 40x32 pixels resize exactly onto it.
    """
    frame = np.full((256, 320, 3), 255, np.uint8)
    frame[96:128, 160:200] = grey
    return frame


def test_a_dark_object_gives_one_box_on_it_inside_the_frame(tiny_yolo):
    detector = YoloDetector(*tiny_yolo, confidence=0.5)
    assert (detector.width, detector.height) == (64, 64)
    frame, truth = arena_frame(np.random.default_rng(0), 'flower.jpg', (230, 150), (90, 90))
    detection = detector.detect(frame)
    assert detection is not None and detection.confidence > 0.9
    x, y, w, h = detection.box
    assert 0 <= x and 0 <= y and x + w <= frame.shape[1] and y + h <= frame.shape[0]
    assert iou(detection.box, truth) > 0.2
    assert truth[0] <= x + w / 2 <= truth[0] + truth[2]
    assert truth[1] <= y + h / 2 <= truth[1] + truth[3]
    assert detection.mask.sum() == w * h        # a box detector's mask is its box
    assert detector.detect(arena_frame(np.random.default_rng(0), None)[0]) is None


def test_confidence_is_objectness_times_class_probability_and_the_box_is_the_anchor(tiny_yolo):
    grey = 140
    expected = sigmoid(tiny_yolo_logit(grey / 255)) * sigmoid(CLASS_LOGIT)
    assert 0.2 < expected < 0.9                 # neither saturated nor under OpenCV's thresh
    detection = YoloDetector(*tiny_yolo, confidence=0.1).detect(one_grey_cell(grey))
    assert detection.confidence == pytest.approx(expected, abs=2e-3)
    # Cell centre ((4 + 0.5) / 8 x 320, (3 + 0.5) / 8 x 256); anchor 16x16 of 64 = 1/4 frame.
    assert detection.box == (140, 80, 80, 64)
    assert YoloDetector(*tiny_yolo, confidence=expected + 0.01).detect(
        one_grey_cell(grey)) is None


def test_scores_under_the_yolo_layers_own_threshold_are_zero_in_opencv(tiny_yolo):
    # A score of ~0.1 is under the [yolo] layer's default thresh=0.2: OpenCV zeroes it.
    grey = 156
    assert 0.05 < sigmoid(tiny_yolo_logit(grey / 255)) < 0.2
    assert YoloDetector(*tiny_yolo, confidence=0.0).detect(one_grey_cell(grey)) is None


def test_a_strongly_negative_objectness_bias_sees_nothing_the_minus_one_vector(tmp_path):
    cfg, weights = write(tmp_path, weights=tiny_yolo_weights(objectness_bias=-40.0))
    perception = Perception.from_config(PerceptionConfig(
        detector='yolo', embedder='presence', yolo_cfg=cfg, yolo_weights=weights,
        yolo_confidence=0.0))
    frame = arena_frame(np.random.default_rng(0), 'flower.jpg', (230, 150), (90, 90))[0]
    seen = perception.perceive(frame)
    assert not seen.object_present and seen.vector.tolist() == [-1.0]
    assert perception.perceive(one_grey_cell(0)).detection is None


def test_yolo_with_clip_plus_gives_519_or_the_minus_one_vector(tiny_yolo, models):
    config = PerceptionConfig(detector='yolo', embedder='clip', yolo_cfg=tiny_yolo[0],
                              yolo_weights=tiny_yolo[1], yolo_confidence=0.5,
                              clip_model=str(models / 'clip'))
    perception = Perception.from_config(config)
    rng = np.random.default_rng(1)
    seen = perception.perceive(arena_frame(rng, 'flower.jpg', (100, 100), (80, 80))[0])
    assert seen.object_present and seen.vector.shape == (519,)
    assert (seen.detector_name, seen.encoder_name) == ('yolo', 'clip')
    empty = perception.perceive(arena_frame(rng, None)[0])
    assert not empty.object_present and empty.vector.tolist() == [-1.0] * 519


def test_an_old_header_with_a_32_bit_seen_counter_loads(tmp_path):
    cfg, weights = write(tmp_path, weights=tiny_yolo_weights(major=0, minor=1))
    assert YoloDetector(cfg, weights).detect(one_grey_cell(0)).box == (140, 80, 80, 64)


def test_missing_files_name_parameter_path_and_files(tiny_yolo, tmp_path):
    cfg, weights = tiny_yolo
    missing = str(tmp_path / 'yolov4.weights')
    with pytest.raises(CheckpointError) as error:
        YoloDetector(cfg, missing)
    assert "'yolo_weights'" in str(error.value) and missing in str(error.value)
    assert 'darknet weights' in str(error.value) and 'no such file' in str(error.value)
    with pytest.raises(CheckpointError, match="'yolo_cfg' is ''.*no path given.*yolov4.cfg"):
        YoloDetector('', weights)
    with pytest.raises(CheckpointError, match="'yolo_cfg'.*is a folder"):
        YoloDetector(str(tmp_path), weights)


@pytest.mark.parametrize('cut,message', [
    (-4, 'truncated'), (-200, 'truncated'), (8, 'longer'), ('header only', 'truncated')])
def test_weights_of_the_wrong_length_name_the_weights_file(tmp_path, cut, message):
    full = tiny_yolo_weights()
    data = full[:19] if cut == 'header only' else full[:cut] if cut < 0 else full + b'\0' * cut
    cfg, weights = write(tmp_path, weights=data)
    with pytest.raises(CheckpointError) as error:
        YoloDetector(cfg, weights)
    text = str(error.value)
    assert f"'yolo_weights' is '{weights}'" in text and message in text
    assert 'needs 232 float32' in text and cfg in text     # bn conv 4 + 192, head 18 + 18


@pytest.mark.parametrize('cfg,message', [
    (TINY_YOLO_CFG.replace('[yolo]', '[dropoutx]'), 'cannot read.*Unknown layer type: dropoutx'),
    (TINY_YOLO_CFG.replace('filters=18', 'filters=12'), 'cannot run this network.*classes'),
    (TINY_YOLO_CFG.split('[yolo]')[0], 'no YOLO detections'),
])
def test_networks_opencv_rejects_are_clear_errors_not_cv2_errors(tmp_path, cfg, message):
    filters = 12 if 'filters=12' in cfg else 18
    weights = darknet_weights([np.full(4, 0.5), np.zeros(192), np.zeros(filters * 2)])
    cfg_path, weights_path = write(tmp_path, cfg=cfg, weights=weights)
    with pytest.raises(CheckpointError, match=f"'yolo_cfg' is '{cfg_path}'.*{message}") as error:
        YoloDetector(cfg_path, weights_path)
    assert not isinstance(error.value, cv2.error)


def test_bad_device_and_confidence_name_the_parameter(tiny_yolo):
    with pytest.raises(ValueError, match="'device' is 'tpu'"):
        YoloDetector(*tiny_yolo, device='tpu')
    with pytest.raises(ValueError, match="'yolo_confidence' is 1.5"):
        YoloDetector(*tiny_yolo, confidence=1.5)
    if cv2.cuda.getCudaEnabledDeviceCount() > 0 and cv2.dnn.DNN_TARGET_CUDA in \
            cv2.dnn.getAvailableTargets(cv2.dnn.DNN_BACKEND_CUDA):
        assert YoloDetector(*tiny_yolo, device='cuda').detect(one_grey_cell(0)) is not None
    else:
        with pytest.raises(ValueError, match="'device' is 'cuda'.*no CUDA DNN backend"):
            YoloDetector(*tiny_yolo, device='cuda')
