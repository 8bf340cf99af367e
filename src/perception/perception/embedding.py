# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What every embedder shares: the nothing-seen vector, the torch device, image tensors.

An embedder has a ``name``, a fixed ``dimension`` and ``embed(frame, detection)`` returning a
float32 vector of that length. No object in view is the vector of -1s of the same length
(the paper's ``[-1] * 519`` / ``[-1] * 384``).
"""

import cv2
import numpy as np


def torch_device(device):
    """Return the torch.device of the 'device' parameter, or raise naming the parameter."""
    import torch
    if device != 'cpu' and not str(device).startswith('cuda'):
        raise ValueError(f"parameter 'device' is '{device}'; expected one of ('cpu', 'cuda')")
    if device != 'cpu' and not torch.cuda.is_available():
        raise ValueError(f"parameter 'device' is '{device}' but torch sees no CUDA device "
                         "(use device:=cpu)")
    return torch.device(device)


def image_tensor(image, size, mean, std, device):
    """
    Return a (1, 3, size, size) float tensor of an RGB uint8 image, normalised per channel.

    The crop is resized to the square input (not centre-cropped): the whole object stays in.
    ``mean`` and ``std`` are in 8-bit units.
    """
    import torch
    resized = cv2.resize(image, (size, size), interpolation=cv2.INTER_AREA
                         if min(image.shape[:2]) > size else cv2.INTER_LINEAR)
    scaled = (resized.astype(np.float32) - np.asarray(mean, np.float32)) \
        / np.asarray(std, np.float32)
    return torch.from_numpy(scaled.transpose(2, 0, 1)[None].copy()).to(device)
