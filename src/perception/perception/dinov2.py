# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `dinov2` embedder: DINOv2 (transformers Dinov2Model) of the masked crop, 384-d for small.

As in the paper's experiment 3 the object is isolated by its mask: the box crop with the pixels
outside the mask blacked out. The vector is the model's pooled output (the layer-normed CLS
token), of the checkpoint's hidden size (384 for dinov2-small).
"""

import numpy as np

from perception.embedding import image_tensor, require_modules, torch_device
from perception.local_transformers import check_folder, load_local, preprocessing

IMAGENET_MEAN = (0.485, 0.456, 0.406)
IMAGENET_STD = (0.229, 0.224, 0.225)
INPUT_SIZE = 224    # DINOv2's image processor crop; its position embeddings interpolate


class Dinov2Embedder:
    """DINOv2 CLS embedding of the masked crop."""

    name = 'dinov2'

    def __init__(self, model_path, device='cpu', parameter='dinov2_model'):
        """Load a local DINOv2 checkpoint folder."""
        check_folder(parameter, model_path)     # a missing folder is named even without torch
        require_modules("embedder 'dinov2'", 'torch', 'transformers')
        from transformers import Dinov2Model
        self.device = torch_device(device)
        self.model = load_local(Dinov2Model, parameter, model_path, ('dinov2',), self.device)
        self.mean, self.std, self.size = preprocessing(model_path, IMAGENET_MEAN, IMAGENET_STD,
                                                       INPUT_SIZE)
        self.dimension = self.model.config.hidden_size

    def embed(self, frame, detection):
        """Return the DINOv2 vector of the detection's masked crop."""
        import torch
        x = image_tensor(detection.masked_crop(frame), self.size, self.mean, self.std,
                         self.device)
        with torch.inference_mode():
            embedding = self.model(pixel_values=x).pooler_output[0]
        return embedding.float().cpu().numpy().astype(np.float32)
