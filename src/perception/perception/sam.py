# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `sam` detector: Segment Anything's automatic masks, one kept by the paper's pixel rule.

SAM segments everything, the arena's wall and floor included. The paper (experiment 3) keeps
"an isolated segment if the average pixel color is above 191.25", a value "determined by
observing the average pixel value for segments consisting of only the whitespace background".
On a white arena the background segments are the bright ones, so read literally the rule would
keep the background: what it separates is the background (mean above 191.25) from the object
(darker). We keep the segments whose mean 8-bit value over their pixels and channels is at most
``mean_pixel_threshold`` and whose area is a plausible object's, and of those the largest (the
whole object rather than one of its parts). The mean is reported with the observation.

The model is built with segment-anything's own builder (`_build_sam`, the function behind
`sam_model_registry`) and the checkpoint is loaded here, on the CPU first, so that a missing or
wrong file is a CheckpointError and a CUDA-saved file loads on a CPU-only machine.
"""

import numpy as np

from perception.checkpoints import CheckpointError, require_file
from perception.detection import from_mask
from perception.embedding import require_modules, torch_device

# segment-anything's three published architectures (build_sam.py); tests add a tiny one.
ARCHITECTURES = {
    'vit_h': {'encoder_embed_dim': 1280, 'encoder_depth': 32, 'encoder_num_heads': 16,
              'encoder_global_attn_indexes': [7, 15, 23, 31]},
    'vit_l': {'encoder_embed_dim': 1024, 'encoder_depth': 24, 'encoder_num_heads': 16,
              'encoder_global_attn_indexes': [5, 11, 17, 23]},
    'vit_b': {'encoder_embed_dim': 768, 'encoder_depth': 12, 'encoder_num_heads': 12,
              'encoder_global_attn_indexes': [2, 5, 8, 11]},
}
MEAN_PIXEL_THRESHOLD = 191.25


def expected(model_type):
    """Describe the checkpoint file expected for ``model_type``."""
    return f'a segment-anything {model_type} state dict (.pth, e.g. sam_{model_type}_01ec64.pth)'


def select_object_segment(frame, segments, mean_pixel_threshold=MEAN_PIXEL_THRESHOLD,
                          min_area_fraction=0.002, max_area_fraction=0.6):
    """
    Return the Detection of the object segment among SAM's, or None (nothing but background).

    ``segments``: SAM's automatic-mask records ('segmentation' a boolean mask, 'predicted_iou').
    """
    best = None
    for segment in segments:
        mask = np.asarray(segment['segmentation'], dtype=bool)
        area = float(mask.mean())
        if not min_area_fraction <= area <= max_area_fraction:
            continue
        if frame[mask].mean() > mean_pixel_threshold:
            continue    # the white arena, by the paper's rule
        if best is None or area > best[0]:
            best = (area, mask, segment.get('predicted_iou', 1.0))
    if best is None:
        return None
    return from_mask(frame, best[1], confidence=float(np.clip(best[2], 0.0, 1.0)))


class SamDetector:
    """SAM automatic masks, then the paper's average-pixel rule."""

    name = 'sam'

    def __init__(self, checkpoint, model_type='vit_b', device='cpu', points_per_side=16,
                 mean_pixel_threshold=MEAN_PIXEL_THRESHOLD, min_area_fraction=0.002,
                 max_area_fraction=0.6):
        """Load a local segment-anything checkpoint of ``model_type`` onto ``device``."""
        if model_type not in ARCHITECTURES:
            raise ValueError(f"parameter 'sam_model_type' is '{model_type}'; expected one of "
                             f'{tuple(ARCHITECTURES)}')
        require_file('sam_checkpoint', checkpoint, expected(model_type))
        require_modules("detector 'sam'", 'torch', 'segment_anything')
        import torch
        from segment_anything import SamAutomaticMaskGenerator
        from segment_anything.build_sam import _build_sam
        self.device = torch_device(device)
        model = _build_sam(**ARCHITECTURES[model_type], checkpoint=None)
        try:
            state = torch.load(checkpoint, map_location='cpu', weights_only=True)
            model.load_state_dict(state)
        except Exception as error:  # pickle, zip, missing or mis-shaped keys: a wrong file
            raise CheckpointError('sam_checkpoint', checkpoint, expected(model_type),
                                  f'could not load it ({type(error).__name__}: '
                                  f'{str(error).splitlines()[0][:200]})') from None
        self.model = model.eval().to(self.device)
        self.generator = SamAutomaticMaskGenerator(self.model, points_per_side=points_per_side)
        self.mean_pixel_threshold = float(mean_pixel_threshold)
        self.min_area_fraction = float(min_area_fraction)
        self.max_area_fraction = float(max_area_fraction)

    def detect(self, frame):
        """Return the Detection of the object segment, or None."""
        segments = self.generator.generate(frame)    # runs under torch.no_grad itself
        return select_object_segment(frame, segments, self.mean_pixel_threshold,
                                     self.min_area_fraction, self.max_area_fraction)
