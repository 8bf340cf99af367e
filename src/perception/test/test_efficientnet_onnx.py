# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The default embedder's ONNX runtime: torch-free loading and building, same vectors as torch.

The comparison with the torch model (the runtime the project had before) needs the optional
model group and skips without it; everything else runs on the light install.
"""

import os
import pathlib
import pickle
import subprocess
import sys

from conftest import NO_MODELS
import numpy as np
from perception.checkpoints import CheckpointError
from perception.detection import from_box
from perception.efficientnet import bundled_weights, EfficientNetEmbedder
from perception.embedding import require_modules
from perception.lite0_onnx import blocks, expected_shapes, same_pads
from perception.pipeline import Perception, PerceptionConfig
from perception.pth import PthError, read_state_dict
from perception.synthetic import arena_frame
import pytest

PACKAGE = pathlib.Path(__file__).resolve().parents[1]
MIN_COSINE = 0.999          # the bound, frame by frame


def cosine(a, b):
    return float(a @ b / (np.linalg.norm(a) * np.linalg.norm(b)))


def synthetic_frames(count=12, seed=0):
    """Frames of both photos at several poses and sizes, and empty views (as in the bench)."""
    rng = np.random.default_rng(seed)
    out = []
    for i in range(count):
        if i % 3 == 2:
            out.append(arena_frame(rng, None)[0])
            continue
        photo = ('china.jpg', 'flower.jpg')[i % 2]
        centre = (int(rng.integers(60, 260)), int(rng.integers(60, 180)))
        size = (int(rng.integers(30, 240)), int(rng.integers(30, 200)))
        out.append(arena_frame(rng, photo, centre, size)[0])
    return out


@pytest.fixture(scope='module')
def onnx_pipeline():
    return Perception.from_config(PerceptionConfig(nothing_seen='embed_frame'))


def test_onnx_vectors_are_the_torch_vectors_frame_by_frame(onnx_pipeline):
    pytest.importorskip('torch', reason=NO_MODELS)
    pytest.importorskip('efficientnet_lite_pytorch', reason=NO_MODELS)
    torch_pipeline = Perception.from_config(PerceptionConfig(
        nothing_seen='embed_frame', efficientnet_runtime='torch'))
    cosines, objects = [], 0
    for frame in synthetic_frames():
        a, b = onnx_pipeline.perceive(frame), torch_pipeline.perceive(frame)
        assert a.object_present == b.object_present
        objects += a.object_present
        cosines.append(cosine(a.vector, b.vector))
        assert a.vector.dtype == np.float32 and a.vector.shape == (1280,)
    assert objects >= 6 and len(cosines) - objects >= 3, 'frames of both kinds compared'
    assert min(cosines) > MIN_COSINE, cosines


def test_the_reader_gives_the_arrays_torch_loads_in_both_file_formats(tmp_path):
    torch = pytest.importorskip('torch', reason=NO_MODELS)
    legacy = bundled_weights()
    reference = torch.load(legacy, map_location='cpu', weights_only=True)
    odd = {'transposed': torch.arange(12.).reshape(3, 4).t(), 'row': torch.arange(8.)[2:5],
           'half': torch.ones(3, dtype=torch.float16), 'count': torch.tensor(7)}
    torch.save(reference, tmp_path / 'zip.pth')
    torch.save(odd, tmp_path / 'odd.pth')
    torch.save(odd, tmp_path / 'odd_legacy.pth', _use_new_zipfile_serialization=False)
    for path, expected in ((legacy, reference), (tmp_path / 'zip.pth', reference),
                           (tmp_path / 'odd.pth', odd), (tmp_path / 'odd_legacy.pth', odd)):
        state = read_state_dict(path)
        assert list(state) == list(expected)
        for name, tensor in expected.items():
            assert state[name].dtype == tensor.numpy().dtype, name
            assert np.array_equal(state[name], tensor.numpy()), name


class _Callable:
    """Pickles as a call of os.getcwd: harmless, but a name no state dict holds."""

    def __reduce__(self):
        return (os.getcwd, ())


def test_the_reader_refuses_a_pickle_that_names_anything_else(tmp_path):
    path = tmp_path / 'call.pth'
    path.write_bytes(pickle.dumps({'weight': _Callable()}, protocol=2))
    with pytest.raises(PthError, match='names posix.getcwd'):
        read_state_dict(path)
    path.write_bytes(pickle.dumps({'weight': [1.0, 2.0]}, protocol=2))
    with pytest.raises(PthError, match='not a torch.save file'):
        read_state_dict(path)


def test_a_state_dict_of_another_network_names_the_parameter(tmp_path):
    torch = pytest.importorskip('torch', reason=NO_MODELS)
    path = tmp_path / 'other.pth'
    torch.save({'_conv_stem.weight': torch.zeros(16, 3, 3, 3)}, path)
    with pytest.raises(CheckpointError) as error:
        EfficientNetEmbedder(str(path))
    message = str(error.value)
    assert "'efficientnet_weights'" in message and 'could not load it' in message
    assert 'missing keys' in message or 'wrong shapes' in message


def test_the_architecture_is_lite0s():
    assert len(list(blocks())) == 16
    shapes = expected_shapes()
    assert len(shapes) == len(read_state_dict(bundled_weights())) == 296
    assert shapes['_blocks.15._project_conv.weight'] == (320, 1152, 1, 1)
    # TensorFlow's 'SAME': the odd pixel of padding goes at the end.
    assert same_pads(224, 3, 2) == (0, 1) and same_pads(112, 3, 1) == (1, 1)
    assert same_pads(56, 5, 2) == (1, 2) and same_pads(7, 1, 1) == (0, 0)


def test_threads_change_nothing_but_the_time():
    frame, box = arena_frame(np.random.default_rng(6), 'flower.jpg', (150, 120), (100, 90))
    detection = from_box(frame, box[0], box[1], box[0] + box[2], box[1] + box[3], 1.0)
    one, two = (EfficientNetEmbedder(threads=n).embed(frame, detection) for n in (1, 2))
    assert cosine(one, two) > 0.999999


def test_the_default_pipeline_imports_no_torch():
    code = ('import sys; import numpy as np; '
            'from perception.pipeline import Perception, PerceptionConfig; '
            'from perception.synthetic import arena_frame; '
            'p = Perception.from_config(PerceptionConfig()); '
            'percept = p.perceive(arena_frame(np.random.default_rng(0))[0]); '
            'assert percept.object_present and percept.vector.shape == (1280,); '
            "print(sorted(m for m in ('rclpy', 'torch', 'torchvision', 'transformers') "
            'if m in sys.modules))')
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         cwd=PACKAGE, timeout=120)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]'


def test_a_back_end_of_the_optional_group_names_what_is_missing():
    with pytest.raises(ImportError, match="embedder 'x' needs no_such_module_here, of the "
                                          'optional model group'):
        require_modules("embedder 'x'", 'numpy', 'no_such_module_here')
