# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""CLIP+ and DINOv2 from tiny random checkpoints saved to disk and loaded back offline."""

import json

from conftest import NO_MODELS
import numpy as np
from perception.checkpoints import CheckpointError
from perception.clip import ClipEmbedder, position_features
from perception.detection import from_box, from_mask
from perception.dinov2 import Dinov2Embedder
from perception.synthetic import arena_frame
import pytest


@pytest.fixture(scope='module')
def scene():
    frame, (x, y, w, h) = arena_frame(np.random.default_rng(7), 'flower.jpg', (120, 100),
                                      (80, 60))
    return frame, from_box(frame, x, y, x + w, y + h, 0.9)


def test_clip_plus_is_512_plus_7_positional_features(models, scene):
    frame, detection = scene
    embedder = ClipEmbedder(str(models / 'clip'))
    assert embedder.dimension == 519
    vector = embedder.embed(frame, detection)
    assert vector.shape == (519,) and vector.dtype == np.float32 and np.isfinite(vector).all()
    x, y, w, h = detection.box
    assert np.allclose(vector[512:], [w / 320, h / 240, (x + w / 2) / 320, (y + h / 2) / 240,
                                      x / 320, y / 240, w * h / (320 * 240)])
    assert np.allclose(vector, embedder.embed(frame, detection))   # deterministic


def test_clip_reads_the_preprocessor_config_when_there_is_one(models, tmp_path, scene):
    import shutil
    folder = tmp_path / 'clip'
    shutil.copytree(models / 'clip', folder)
    (folder / 'preprocessor_config.json').write_text(json.dumps(
        {'image_mean': [0.5, 0.5, 0.5], 'image_std': [0.25, 0.25, 0.25], 'crop_size': 32}))
    embedder = ClipEmbedder(str(folder))
    assert embedder.mean == [127.5] * 3 and embedder.std == [63.75] * 3
    assert embedder.embed(*scene).shape == (519,)


def test_a_full_clip_checkpoint_loads_its_vision_tower(tmp_path, scene):
    # What users download (e.g. openai/clip-vit-base-patch32) is a whole CLIPModel folder.
    pytest.importorskip('torch', reason=NO_MODELS)
    transformers = pytest.importorskip('transformers', reason=NO_MODELS)
    CLIPConfig, CLIPModel = transformers.CLIPConfig, transformers.CLIPModel
    config = CLIPConfig(
        text_config={'hidden_size': 32, 'intermediate_size': 64, 'num_hidden_layers': 1,
                     'num_attention_heads': 2, 'vocab_size': 100, 'max_position_embeddings': 16},
        vision_config={'hidden_size': 32, 'intermediate_size': 64, 'num_hidden_layers': 1,
                       'num_attention_heads': 2, 'image_size': 32, 'patch_size': 8},
        projection_dim=512)
    CLIPModel(config).save_pretrained(tmp_path / 'clip-full')
    embedder = ClipEmbedder(str(tmp_path / 'clip-full'))
    assert embedder.dimension == 519 and embedder.embed(*scene).shape == (519,)


def test_position_features_span_the_frame():
    assert position_features((0, 0, 320, 240), (240, 320, 3)).tolist() == \
        [1.0, 1.0, 0.5, 0.5, 0.0, 0.0, 1.0]


def test_dinov2_small_is_384_on_the_masked_crop(models, scene):
    frame, _ = scene
    embedder = Dinov2Embedder(str(models / 'dinov2'))
    assert embedder.dimension == 384
    mask = np.zeros(frame.shape[:2], bool)
    mask[80:120, 90:150] = True
    detection = from_mask(frame, mask)
    vector = embedder.embed(frame, detection)
    assert vector.shape == (384,) and np.isfinite(vector).all()
    # Only the masked pixels matter: changing the frame outside the mask changes nothing.
    other = frame.copy()
    other[~mask] = 0
    assert np.allclose(vector, embedder.embed(other, detection), atol=1e-5)


@pytest.mark.parametrize('embedder,parameter', [(ClipEmbedder, 'clip_model'),
                                                (Dinov2Embedder, 'dinov2_model')])
def test_missing_checkpoint_names_parameter_path_and_files(tmp_path, embedder, parameter):
    path = str(tmp_path / 'nowhere')
    with pytest.raises(CheckpointError) as error:
        embedder(path)
    message = str(error.value)
    assert f"'{parameter}'" in message and path in message and 'no such folder' in message
    assert 'config.json' in message and 'model.safetensors or pytorch_model.bin' in message


def test_folder_without_weights_is_named(models, tmp_path):
    (tmp_path / 'config.json').write_text((models / 'clip' / 'config.json').read_text())
    with pytest.raises(CheckpointError, match='missing model.safetensors or pytorch_model.bin'):
        ClipEmbedder(str(tmp_path))


def test_checkpoint_of_another_architecture_is_refused(models):
    with pytest.raises(CheckpointError, match="'clip_model' .* model_type 'dinov2'"):
        ClipEmbedder(str(models / 'dinov2'))
    with pytest.raises(CheckpointError, match="'dinov2_model' .* model_type 'clip_vision"):
        Dinov2Embedder(str(models / 'clip'))


def test_weights_that_leave_the_projection_random_are_refused(models):
    # A CLIP vision tower saved without its projection would load with a random projection.
    with pytest.raises(CheckpointError, match='unset .*visual_projection'):
        ClipEmbedder(str(models / 'clip_vision_only'))
