# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The one salient object a detector isolates in a frame: its box, its mask and its crops.

Every detector (threshold, sam, yolo) returns a Detection or None, so that every embedder works
with every detector. Box-only detectors (YOLO) give a mask that is the box.
"""

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Detection:
    """One object: box (x, y, width, height) in pixels, a boolean mask, and scores."""

    box: tuple
    mask: np.ndarray
    confidence: float
    area_fraction: float        # object pixels / frame pixels
    mean_pixel_value: float     # mean 8-bit value over the object's pixels, all channels

    def crop(self, frame):
        """Return the box's sub-image (the YOLO/CLIP crop of the paper)."""
        x, y, w, h = self.box
        return frame[y:y + h, x:x + w]

    def masked_crop(self, frame, fill=0):
        """Return the box's sub-image with the pixels outside the mask set to ``fill``."""
        x, y, w, h = self.box
        crop = frame[y:y + h, x:x + w].copy()
        crop[~self.mask[y:y + h, x:x + w]] = fill
        return crop


def from_mask(frame, mask, confidence=1.0):
    """Return the Detection of a non-empty boolean mask over ``frame``."""
    ys, xs = np.nonzero(mask)
    x0, y0 = int(xs.min()), int(ys.min())
    box = (x0, y0, int(xs.max()) - x0 + 1, int(ys.max()) - y0 + 1)
    return Detection(box=box, mask=mask, confidence=float(confidence),
                     area_fraction=float(len(xs)) / mask.size,
                     mean_pixel_value=float(frame[mask].mean()))


def from_box(frame, x0, y0, x1, y1, confidence):
    """
    Return the Detection of the box [x0, x1) x [y0, y1), clipped to the frame.

    None when nothing of it is left inside the frame.
    """
    height, width = frame.shape[:2]
    x0, x1 = (int(np.clip(round(v), 0, width)) for v in (x0, x1))
    y0, y1 = (int(np.clip(round(v), 0, height)) for v in (y0, y1))
    if x1 <= x0 or y1 <= y0:
        return None
    mask = np.zeros((height, width), dtype=bool)
    mask[y0:y1, x0:x1] = True
    return Detection(box=(x0, y0, x1 - x0, y1 - y0), mask=mask, confidence=float(confidence),
                     area_fraction=(x1 - x0) * (y1 - y0) / float(width * height),
                     mean_pixel_value=float(frame[y0:y1, x0:x1].mean()))
