# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What every embedder shares: the nothing-seen vector, the device, image arrays.

An embedder has a ``name``, a fixed ``dimension`` and ``embed(frame, detection)`` returning a
float32 vector of that length. No object in view is the vector of -1s of the same length
(the paper's ``[-1] * 519`` / ``[-1] * 384``).
"""

import importlib.util

import cv2
import numpy as np

MODEL_GROUP = ('the optional model group, which this install left out '
               '(ros2_ws/bootstrap.sh without --without models installs it)')


def require_modules(back_end, *modules):
    """Raise ImportError naming ``back_end`` and the group to install when a module is absent."""
    missing = [m for m in modules if importlib.util.find_spec(m) is None]
    if missing:
        raise ImportError(f"{back_end} needs {' and '.join(missing)}, of {MODEL_GROUP}")


def check_device(device):
    """Raise ValueError naming the parameter unless ``device`` is 'cpu' or 'cuda[:N]'."""
    if device != 'cpu' and not str(device).startswith('cuda'):
        raise ValueError(f"parameter 'device' is '{device}'; expected one of ('cpu', 'cuda')")


def torch_device(device):
    """Return the torch.device of the 'device' parameter, or raise naming the parameter."""
    check_device(device)
    require_modules(f"device '{device}'", 'torch')
    import torch
    if device != 'cpu' and not torch.cuda.is_available():
        raise ValueError(f"parameter 'device' is '{device}' but torch sees no CUDA device "
                         '(use device:=cpu)')
    return torch.device(device)


def image_array(image, size, mean, std):
    """
    Return a (1, 3, size, size) float32 array of an RGB uint8 image, normalised per channel.

    The crop is resized to the square input (not centre-cropped): the whole object stays in.
    ``mean`` and ``std`` are in 8-bit units. numpy and OpenCV only: the ONNX path needs no torch.
    """
    resized = cv2.resize(image, (size, size), interpolation=cv2.INTER_AREA
                         if min(image.shape[:2]) > size else cv2.INTER_LINEAR)
    scaled = (resized.astype(np.float32) - np.asarray(mean, np.float32)) \
        / np.asarray(std, np.float32)
    return np.ascontiguousarray(scaled.transpose(2, 0, 1)[None])


def image_tensor(image, size, mean, std, device):
    """Return image_array's values as a torch tensor on ``device``."""
    import torch
    return torch.from_numpy(image_array(image, size, mean, std)).to(device)
