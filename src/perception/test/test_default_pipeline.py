# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The default pipeline (threshold + EfficientNet-Lite0, real weights) on synthetic frames."""

from conftest import NO_MODELS
import numpy as np
from perception.checkpoints import CheckpointError
from perception.pipeline import Perception, PerceptionConfig
from perception.synthetic import arena_frame, iou
from perception.threshold import ThresholdDetector
import pytest


@pytest.fixture(scope='module')
def default():
    return Perception.from_config(PerceptionConfig())


def cosine(a, b):
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))


@pytest.mark.parametrize('photo,centre,size', [
    ('china.jpg', (160, 130), (110, 80)),
    ('flower.jpg', (70, 60), (60, 60)),
    ('china.jpg', (300, 200), (100, 80)),      # cut by the frame's corner
    ('flower.jpg', (160, 120), (40, 30)),      # far away: small
])
def test_threshold_detector_finds_the_object(photo, centre, size):
    frame, truth = arena_frame(np.random.default_rng(1), photo, centre, size)
    detection = ThresholdDetector().detect(frame)
    assert detection is not None
    assert iou(detection.box, truth) > 0.8
    assert 0 < detection.area_fraction < 1 and detection.mean_pixel_value < 191.25


def test_threshold_detector_sees_nothing_in_the_empty_arena_even_when_shaded():
    rng = np.random.default_rng(2)
    frame, _ = arena_frame(rng, None)
    assert ThresholdDetector().detect(frame) is None
    shaded = (frame * np.linspace(0.75, 1.05, frame.shape[1])[None, :, None]).astype(np.uint8)
    assert ThresholdDetector().detect(shaded) is None


def test_threshold_parameters_are_checked():
    with pytest.raises(ValueError, match="'threshold'"):
        ThresholdDetector(threshold=0)
    with pytest.raises(ValueError, match="'min_area_fraction'"):
        ThresholdDetector(min_area_fraction=1.5)


def test_default_pipeline_object_and_nothing_seen(default):
    rng = np.random.default_rng(3)
    frame, truth = arena_frame(rng, 'china.jpg', (150, 140), (120, 90))
    percept = default.perceive(frame)
    assert percept.object_present and percept.vector.shape == (1280,)
    assert percept.vector.dtype == np.float32 and np.isfinite(percept.vector).all()
    assert (percept.detector_name, percept.encoder_name) == ('threshold', 'efficientnet')
    assert iou(percept.detection.box, truth) > 0.8
    empty = default.perceive(arena_frame(rng, None)[0])
    assert not empty.object_present and empty.detection is None
    assert np.array_equal(empty.vector, np.full(1280, -1.0, np.float32))


def test_nearby_poses_of_one_object_are_closer_than_another_object(default):
    rng = np.random.default_rng(4)
    poses = [((160, 130), (110, 80)), ((178, 122), (98, 71)), ((142, 140), (124, 90))]
    china = [default.perceive(arena_frame(rng, 'china.jpg', c, s)[0]).vector for c, s in poses]
    flower = [default.perceive(arena_frame(rng, 'flower.jpg', c, s)[0]).vector
              for c, s in poses]
    same = min(cosine(a, b) for group in (china, flower) for a in group for b in group)
    different = max(cosine(a, b) for a in china for b in flower)
    assert same > different + 0.2, (same, different)


@pytest.mark.parametrize('runtime', ['onnx', 'torch'])
def test_wrong_efficientnet_weights_name_the_parameter_path_and_files(tmp_path, runtime):
    if runtime == 'torch':
        pytest.importorskip('torch', reason=NO_MODELS)
    bogus = tmp_path / 'lite0.pth'
    bogus.write_bytes(b'not a state dict')
    for path, reason in ((str(tmp_path / 'none.pth'), 'no such file'),
                         (str(bogus), 'could not load it')):
        with pytest.raises(CheckpointError) as error:
            Perception.from_config(PerceptionConfig(efficientnet_weights=path,
                                                    efficientnet_runtime=runtime))
        message = str(error.value)
        assert "'efficientnet_weights'" in message and path in message
        assert reason in message and 'EfficientNet-Lite0 state dict' in message


def test_presence_embedder_is_one_or_minus_one():
    perception = Perception.from_config(PerceptionConfig(embedder='presence'))
    rng = np.random.default_rng(5)
    assert perception.perceive(arena_frame(rng)[0]).vector.tolist() == [1.0]
    assert perception.perceive(arena_frame(rng, None)[0]).vector.tolist() == [-1.0]


@pytest.mark.parametrize('field,value,named', [
    ('detector', 'ssd', "'detector' is 'ssd'; expected one of"),
    ('embedder', 'resnet', "'embedder' is 'resnet'; expected one of"),
    ('device', 'tpu', "'device' is 'tpu'"),
    ('efficientnet_runtime', 'tf', "'efficientnet_runtime' is 'tf'; expected one of"),
    ('onnx_threads', -1, "'onnx_threads' is -1; expected an integer >= 0"),
])
def test_bad_choices_name_the_parameter(field, value, named):
    with pytest.raises(ValueError, match=named):
        Perception.from_config(PerceptionConfig(**{field: value}))


def test_cuda_without_a_gpu_is_a_clear_error():
    import onnxruntime
    if 'CUDAExecutionProvider' in onnxruntime.get_available_providers():
        pytest.skip('this onnxruntime has a CUDA provider')
    with pytest.raises(ValueError, match="'device' is 'cuda' but onnxruntime has no CUDA "
                                         'provider'):
        Perception.from_config(PerceptionConfig(device='cuda'))


def test_cuda_without_a_gpu_is_a_clear_error_for_the_torch_runtime():
    torch = pytest.importorskip('torch', reason=NO_MODELS)
    if torch.cuda.is_available():
        pytest.skip('this machine has a CUDA device')
    with pytest.raises(ValueError, match="'device' is 'cuda' but torch sees no CUDA device"):
        Perception.from_config(PerceptionConfig(device='cuda', efficientnet_runtime='torch'))
