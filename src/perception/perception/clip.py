# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `clip` embedder: the paper's CLIP+ vector, CLIP's image embedding plus the box's position.

CLIP's vision tower with its projection (transformers CLIPVisionModelWithProjection, 512-d for
ViT-B/32) embeds the box crop; the paper adds "width, height, and object location relative to
the overall image" and writes the empty vector as [-1] * 519, so 7 positional features follow
the 512: box width and height, the centre's x and y, the left and top edges (all divided by the
frame's width or height) and the box's area fraction (perception.positional). The paper does
not give their order; this is ours.
"""

import numpy as np

from perception.embedding import image_tensor, require_modules, torch_device
from perception.local_transformers import check_folder, load_local, preprocessing
from perception.positional import POSITION_FEATURES, position_features

CLIP_MEAN = (0.48145466, 0.4578275, 0.40821073)
CLIP_STD = (0.26862954, 0.26130258, 0.27577711)


class ClipEmbedder:
    """CLIP image embedding of the box crop + 7 positional features ('CLIP+')."""

    name = 'clip'
    positional = True   # its vector already ends with the 7 positional features

    def __init__(self, model_path, device='cpu', parameter='clip_model'):
        """Load a local CLIP checkpoint folder (a full CLIP model or its vision tower)."""
        check_folder(parameter, model_path)     # a missing folder is named even without torch
        require_modules("embedder 'clip'", 'torch', 'transformers')
        from transformers import CLIPVisionModelWithProjection
        self.device = torch_device(device)
        self.model = load_local(CLIPVisionModelWithProjection, parameter, model_path,
                                ('clip', 'clip_vision_model'), self.device)
        config = self.model.config
        self.mean, self.std, _ = preprocessing(model_path, CLIP_MEAN, CLIP_STD, config.image_size)
        self.size = config.image_size   # CLIP's position embeddings fix the input size
        self.dimension = config.projection_dim + len(POSITION_FEATURES)

    def embed(self, frame, detection):
        """Return the CLIP+ vector of the detection's box crop."""
        import torch
        x = image_tensor(detection.crop(frame), self.size, self.mean, self.std, self.device)
        with torch.inference_mode():
            embedding = self.model(pixel_values=x).image_embeds[0]
        return np.concatenate([embedding.float().cpu().numpy(),
                               position_features(detection.box, frame.shape)]).astype(np.float32)
