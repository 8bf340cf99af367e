# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Fixtures of the perception tests: tiny models written to disk the way a user's checkpoints are.

CLIP and DINOv2 come from tiny random configs saved with `save_pretrained`, SAM from
segment-anything's builder with a tiny encoder saved as a state dict, YOLO from a generated
darknet .cfg and .weights file. Each back-end then loads them through its normal path.

torch, transformers and segment-anything are an optional install (ros2_ws/requirements.txt,
group models): the fixtures that need them skip their tests, with the reason, when they are
absent, and the default pipeline's tests run without them.
"""

import os

import numpy as np
import pytest

os.environ.setdefault('HF_HUB_OFFLINE', '1')
os.environ.setdefault('TRANSFORMERS_OFFLINE', '1')

NO_MODELS = 'needs the optional model group (ros2_ws/bootstrap.sh without --without models)'
TINY_SAM = {'encoder_embed_dim': 16, 'encoder_depth': 1, 'encoder_num_heads': 1,
            'encoder_global_attn_indexes': [0]}


@pytest.fixture(scope='session', autouse=True)
def _one_torch_thread():
    """Keep torch on one thread: the test machine's cores are shared."""
    try:
        import torch
    except ImportError:         # the light install: only the tests that need it skip
        return
    torch.set_num_threads(1)
    torch.manual_seed(0)


@pytest.fixture(scope='session')
def efficientnet():
    """Return the default embedder, EfficientNet-Lite0 (its weights ship in a package)."""
    from perception.efficientnet import EfficientNetEmbedder
    return EfficientNetEmbedder()


@pytest.fixture(scope='session')
def models(tmp_path_factory):
    """Return a folder with tiny clip/, clip_vision_only/, dinov2/ checkpoints."""
    pytest.importorskip('torch', reason=NO_MODELS)
    pytest.importorskip('transformers', reason=NO_MODELS)
    from transformers import (CLIPVisionConfig, CLIPVisionModel, CLIPVisionModelWithProjection,
                              Dinov2Config, Dinov2Model)
    root = tmp_path_factory.mktemp('models')
    clip = CLIPVisionConfig(hidden_size=32, intermediate_size=64, num_hidden_layers=1,
                            num_attention_heads=2, image_size=32, patch_size=8,
                            projection_dim=512)
    CLIPVisionModelWithProjection(clip).save_pretrained(root / 'clip')
    CLIPVisionModel(clip).save_pretrained(root / 'clip_vision_only')
    dino = Dinov2Config(hidden_size=384, intermediate_size=64, num_hidden_layers=1,
                        num_attention_heads=2, image_size=56, patch_size=14)
    Dinov2Model(dino).save_pretrained(root / 'dinov2')
    return root


@pytest.fixture(scope='session')
def tiny_sam(tmp_path_factory):
    """Return (model_type, checkpoint path) of a tiny SAM registered in perception.sam."""
    pytest.importorskip('torch', reason=NO_MODELS)
    pytest.importorskip('segment_anything', reason=NO_MODELS)
    import torch
    from segment_anything.build_sam import _build_sam
    from perception import sam
    sam.ARCHITECTURES['test_tiny'] = TINY_SAM
    path = tmp_path_factory.mktemp('sam') / 'sam_test_tiny.pth'
    torch.save(_build_sam(**TINY_SAM).state_dict(), path)
    yield 'test_tiny', str(path)
    sam.ARCHITECTURES.pop('test_tiny', None)


def darknet_weights(arrays, major=0, minor=2):
    """
    Return the bytes of a darknet .weights file holding ``arrays`` in order.

    The header is major, minor, revision (int32) and the images seen, 64-bit from version 0.2
    on and 32-bit before, as darknet writes it and OpenCV's importer reads it.
    """
    header = np.array([major, minor, 0], np.int32).tobytes()
    seen = np.array([0], np.uint64 if major * 10 + minor >= 2 else np.int32).tobytes()
    return header + seen + b''.join(np.asarray(a, np.float32).tobytes() for a in arrays)


# A two-convolution YOLO on 8x8-pixel cells of a 64x64 input, 3 anchors, 1 class. The first
# convolution (batch-normalised) measures each cell's darkness, the second turns it into anchor
# 0's objectness logit, so the darkest region of a white frame wins.
TINY_YOLO_CFG = """[net]
width=64
height=64
channels=3

[convolutional]
batch_normalize=1
filters=1
size=8
stride=8
pad=0
activation=linear

[convolutional]
filters=18
size=1
stride=1
pad=1
activation=linear

[yolo]
mask=0,1,2
anchors=16,16, 24,24, 32,32
classes=1
num=3
"""
CLASS_LOGIT = 5.0       # the one class is always likely: sigmoid(5) = 0.9933


def tiny_yolo_logit(brightness, objectness_bias=0.0):
    """Return anchor 0's objectness logit of a cell of mean ``brightness`` in [0, 1]."""
    return 10.0 - 20.0 * brightness + objectness_bias


def tiny_yolo_weights(objectness_bias=0.0, **header):
    """
    Return the weights of TINY_YOLO_CFG in the order OpenCV reads them.

    Convolution 0: bias, bn scale, rolling mean, rolling variance, then its 1x3x8x8 weights;
    it gives -mean brightness, normalised to (0.5 - brightness) x 10. Convolution 1 (no batch
    norm): its 18 biases, then its 18x1x1x1 weights; anchor 0's objectness is 2 x that.
    """
    bias, scale, mean, variance = [0.0], [1.0], [-0.5], [0.01]
    darkness = np.full((1, 3, 8, 8), -1.0 / 192)
    head_bias = np.zeros(18)
    head_bias[[10, 16]] = -20.0             # anchors 1 and 2: never an object
    head_bias[[5, 11, 17]] = CLASS_LOGIT
    head_bias[4] = objectness_bias
    head = np.zeros((18, 1, 1, 1))
    head[4] = 2.0
    return darknet_weights([bias, scale, mean, variance, darkness, head_bias, head], **header)


@pytest.fixture
def tiny_yolo(tmp_path):
    """Return (cfg, weights) paths of the tiny YOLO."""
    cfg, weights = tmp_path / 'tiny.cfg', tmp_path / 'tiny.weights'
    cfg.write_text(TINY_YOLO_CFG)
    weights.write_bytes(tiny_yolo_weights())
    return str(cfg), str(weights)
