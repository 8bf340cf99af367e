# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `threshold` detector: the object against the white arena, no weights.

The arena's floor and walls are white with the camera's reddish hue, so its colour is estimated
from the frame's border (the median, robust to an object touching one edge). A pixel belongs to
an object when its colour is far from that arena colour *after* the best brightness scaling
within [0.6, 1.2]: shading and shadows of the white arena change brightness, not hue, while a
dark or coloured object cannot be scaled onto it. The largest connected component of such
pixels, after a morphological opening (noise) and closing (joining the object's parts), is the
salient object.
"""

import cv2
import numpy as np

from perception.detection import from_mask

BORDER_PX = 4                   # width of the border strip the arena colour is estimated from
BRIGHTNESS_RANGE = (0.6, 1.2)   # shading the arena may show without becoming an object


class ThresholdDetector:
    """Colour distance to the arena's white, then connected components."""

    name = 'threshold'

    def __init__(self, threshold=40.0, min_area_fraction=0.002):
        """
        Keep the decision parameters.

        ``threshold``: colour distance (8-bit RGB units) above which a pixel is an object's;
        ``min_area_fraction``: smaller components are noise.
        """
        if not threshold > 0:
            raise ValueError(f"parameter 'threshold' is {threshold}; expected > 0")
        if not 0 <= min_area_fraction < 1:
            raise ValueError(f"parameter 'min_area_fraction' is {min_area_fraction}; "
                             'expected in [0, 1)')
        self.threshold = float(threshold)
        self.min_area_fraction = float(min_area_fraction)
        self._open = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (3, 3))
        self._close = cv2.getStructuringElement(cv2.MORPH_ELLIPSE, (7, 7))

    def arena_colour(self, frame):
        """Return the median RGB colour of the frame's border strip."""
        b = BORDER_PX
        border = np.concatenate([frame[:b].reshape(-1, 3), frame[-b:].reshape(-1, 3),
                                 frame[b:-b, :b].reshape(-1, 3), frame[b:-b, -b:].reshape(-1, 3)])
        return np.median(border, axis=0).astype(np.float32)

    def object_mask(self, frame):
        """Return the boolean mask of the pixels that are not the arena."""
        pixels = frame.reshape(-1, 3).astype(np.float32)
        arena = self.arena_colour(frame)
        # Least-squares brightness scale of each pixel onto the arena colour, bounded.
        scale = np.clip(pixels @ arena / max(float(arena @ arena), 1.0), *BRIGHTNESS_RANGE)
        residual = pixels - scale[:, None] * arena
        # The Euclidean norm of each row, summed in np.linalg.norm's order (x0² + x1²) + x2²
        # in float32 so the mask is bit for bit the same, but column by column: a reduction
        # over rows of 3 values is numpy's slow case (10 ms a frame here, this takes 1).
        squares = residual * residual
        distance = np.sqrt(squares[:, 0] + squares[:, 1] + squares[:, 2])
        mask = (distance > self.threshold).astype(np.uint8).reshape(frame.shape[:2])
        mask = cv2.morphologyEx(mask, cv2.MORPH_OPEN, self._open)
        return cv2.morphologyEx(mask, cv2.MORPH_CLOSE, self._close)

    def detect(self, frame):
        """Return the Detection of the largest object component, or None."""
        mask = self.object_mask(frame)
        count, labels, stats, _ = cv2.connectedComponentsWithStats(mask, connectivity=8)
        if count < 2:
            return None
        areas = stats[1:, cv2.CC_STAT_AREA]
        best = int(np.argmax(areas))
        if areas[best] < max(1.0, self.min_area_fraction * mask.size):
            return None
        return from_mask(frame, labels == best + 1, confidence=1.0)
