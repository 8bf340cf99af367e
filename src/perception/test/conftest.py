# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Fixtures of the perception tests: tiny models written to disk the way a user's checkpoints are.

CLIP and DINOv2 come from tiny random configs saved with `save_pretrained`, SAM from
segment-anything's builder with a tiny encoder saved as a state dict, YOLO from a generated
darknet .cfg and .weights file. Each back-end then loads them through its normal path.
"""

import os

import numpy as np
import pytest

os.environ.setdefault('HF_HUB_OFFLINE', '1')
os.environ.setdefault('TRANSFORMERS_OFFLINE', '1')

TINY_SAM = dict(encoder_embed_dim=16, encoder_depth=1, encoder_num_heads=1,
                encoder_global_attn_indexes=[0])


@pytest.fixture(scope='session', autouse=True)
def _one_torch_thread():
    """Keep torch on one thread: the test machine's cores are shared."""
    import torch
    torch.set_num_threads(1)
    torch.manual_seed(0)


@pytest.fixture(scope='session')
def models(tmp_path_factory):
    """Return a folder with tiny clip/, clip_vision_only/, dinov2/ checkpoints."""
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
    import torch
    from segment_anything.build_sam import _build_sam
    from perception import sam
    sam.ARCHITECTURES['test_tiny'] = TINY_SAM
    path = tmp_path_factory.mktemp('sam') / 'sam_test_tiny.pth'
    torch.save(_build_sam(**TINY_SAM).state_dict(), path)
    yield 'test_tiny', str(path)
    sam.ARCHITECTURES.pop('test_tiny', None)


def darknet_weights(arrays, major=0, minor=2):
    """Return the bytes of a darknet .weights file holding ``arrays`` in order."""
    header = np.array([major, minor, 0], np.int32).tobytes()
    seen = np.array([0], np.uint64 if major * 10 + minor >= 2 else np.int32).tobytes()
    return header + seen + b''.join(np.asarray(a, np.float32).tobytes() for a in arrays)


# A one-convolution YOLO: 8x8-pixel cells of a 64x64 input, 3 anchors, 1 class. Anchor 0's
# objectness rises with the cell's darkness, so the darkest region of a white frame wins.
DARK_FINDER_CFG = """[net]
width=64
height=64
channels=3

[convolutional]
filters=18
size=8
stride=8
pad=0
activation=linear

[yolo]
mask=0,1,2
anchors=16,16, 24,24, 32,32
classes=1
num=3
"""


def dark_finder_weights():
    """Return the weights of DARK_FINDER_CFG (biases, then conv weights)."""
    bias = np.zeros(18, np.float32)
    weight = np.zeros((18, 3, 8, 8), np.float32)
    bias[[10, 16]] = -10.0          # anchors 1 and 2: never an object
    bias[[5, 11, 17]] = 5.0         # the one class is always likely
    weight[4] = -20.0 / weight[4].size
    bias[4] = 10.0                  # objectness logit = 10 - 20 x mean brightness of the cell
    return darknet_weights([bias, weight])


@pytest.fixture
def dark_finder(tmp_path):
    """Return (cfg, weights) paths of the dark-finding YOLO."""
    cfg, weights = tmp_path / 'dark.cfg', tmp_path / 'dark.weights'
    cfg.write_text(DARK_FINDER_CFG)
    weights.write_bytes(dark_finder_weights())
    return str(cfg), str(weights)
