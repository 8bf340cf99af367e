# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The view's layout: the whole frame shrunk to a 16 x 12 colour thumbnail, an option of ours.

An image embedder pools its features over the image, so it keeps what is seen but little of
where: two views of one object, or of one bare wall, from nearby motor commands embed nearly
alike, and the categories the interest tree cuts between them cannot be told apart. Where the
wall's corners, the floor line and the object stand in the frame is what separates them, and a
thumbnail keeps exactly that. The `view_layout` option of the pipeline appends it to every
vector, an object's and an embedded empty view's: LAYOUT_FEATURES values, each a pixel's mean
red, green or blue over its cell (cv2.INTER_AREA), in [0, 1], row by row from the top left.

The values are >= 0, so a vector with them is never the all -1 "nothing seen" vector; with the
paper's `nothing_seen`, a view without an object stays all -1, thumbnail included.
"""

import cv2
import numpy as np

LAYOUT_SIZE = (16, 12)                          # (width, height) of the thumbnail, pixels
LAYOUT_FEATURES = LAYOUT_SIZE[0] * LAYOUT_SIZE[1] * 3


def view_layout(frame):
    """Return the LAYOUT_FEATURES values of an RGB uint8 (height, width, 3) frame."""
    small = cv2.resize(np.ascontiguousarray(frame), LAYOUT_SIZE, interpolation=cv2.INTER_AREA)
    return (small.reshape(-1) / np.float32(255.0)).astype(np.float32)
