# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Loading a transformers vision model from a local folder only, and its preprocessing constants.

The folder is what `save_pretrained` writes (config.json + model.safetensors or
pytorch_model.bin, optionally preprocessor_config.json). The hub is never asked: the path must
be a folder, loading is `local_files_only`, and HF_HUB_OFFLINE is set before transformers is
imported. A folder of another architecture, or one whose weights leave parameters of the model
uninitialised, is a CheckpointError rather than a silently random model.
"""

import json
import os

from perception.checkpoints import CheckpointError, require_folder

CONFIG = 'config.json'
WEIGHTS = ('model.safetensors', 'pytorch_model.bin')
PREPROCESSOR = 'preprocessor_config.json'


def expected_files(model_types):
    """Describe the files a folder must hold, for error messages."""
    return (f"{CONFIG} (model_type {' or '.join(model_types)}) + "
            f"{' or '.join(WEIGHTS)} [+ {PREPROCESSOR}]")


def check_folder(parameter, path):
    """Raise CheckpointError unless ``path`` is a folder with a config and weights."""
    require_folder(parameter, path, (CONFIG,), WEIGHTS)


def load_local(model_class, parameter, path, model_types, device):
    """Return ``model_class`` loaded from the folder ``path``, in eval mode on ``device``."""
    expected = expected_files(model_types)
    require_folder(parameter, path, (CONFIG,), WEIGHTS)
    try:
        with open(os.path.join(path, CONFIG)) as stream:
            model_type = json.load(stream).get('model_type')
    except (OSError, ValueError) as error:
        raise CheckpointError(parameter, path, expected,
                              f'{CONFIG} is not readable JSON ({error})') from None
    if model_type not in model_types:
        raise CheckpointError(parameter, path, expected,
                              f"{CONFIG} is of model_type '{model_type}'")
    os.environ.setdefault('HF_HUB_OFFLINE', '1')
    os.environ.setdefault('TRANSFORMERS_OFFLINE', '1')
    from transformers.utils import logging as hf_logging
    hf_logging.disable_progress_bar()
    try:
        model, info = model_class.from_pretrained(path, local_files_only=True,
                                                  output_loading_info=True)
    except Exception as error:  # corrupt weights, shape mismatches
        raise CheckpointError(parameter, path, expected,
                              f'could not load it ({type(error).__name__}: '
                              f'{str(error).splitlines()[0][:200]})') from None
    missing = list(info.get('missing_keys', ())) + list(info.get('mismatched_keys', ()))
    if missing:
        raise CheckpointError(parameter, path, expected,
                              f'its weights leave {len(missing)} parameters of '
                              f'{model_class.__name__} unset (first: {missing[0]})')
    return model.eval().to(device)


def preprocessing(path, mean, std, size):
    """
    Return (mean, std, size) in 8-bit units, from preprocessor_config.json when there is one.

    ``mean``/``std`` (in [0, 1] units) and ``size`` are the defaults of the model family.
    """
    file = os.path.join(path, PREPROCESSOR)
    if os.path.isfile(file):
        with open(file) as stream:
            config = json.load(stream)
        mean = config.get('image_mean', mean)
        std = config.get('image_std', std)
        crop = config.get('crop_size', size)
        size = crop.get('height', size) if isinstance(crop, dict) else int(crop)
    return [255.0 * m for m in mean], [255.0 * s for s in std], int(size)
