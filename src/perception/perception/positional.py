# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The "+" of the paper's CLIP+: 7 positional features of the isolated object's box.

The paper appends to CLIP's 512-d embedding the box's "width, height, and object location
relative to the overall image" and writes the empty vector as [-1] * 519, so there are 7. It does
not give their order; ours (POSITION_FEATURES), each relative to the frame of width W and height
H, for a box (x, y, w, h) in pixels:

    width w/W, height h/H, centre x (x + w/2)/W, centre y (y + h/2)/H, left x/W, top y/H,
    area w*h/(W*H)

Nothing else of the object's position enters the vector. The `clip` embedder always appends them
(it is CLIP+); the pipeline's `positional_features` option appends them to any other embedder.

NO_BOX_FEATURES, all zeros, are the 7 values of a view with no box, used when an empty view is
embedded (`nothing_seen` 'embed_frame'): a real box covers at least one pixel, so its width,
height and area are > 0 and zeros never coincide with a box's features; zeros add nothing to a
dot product, so the cosine between views comes from the image embedding; and they keep the
vector from ever being the all -1 "nothing seen" vector. The whole frame's box (1, 1, 0.5, 0.5,
0, 0, 1) would instead say "an object fills the view", which is what a close-up gives.
"""

import numpy as np

POSITION_FEATURES = ('width', 'height', 'centre_x', 'centre_y', 'left', 'top', 'area')
NO_BOX_FEATURES = np.zeros(len(POSITION_FEATURES), dtype=np.float32)


def position_features(box, frame_shape):
    """Return the 7 positional features of a (x, y, w, h) box, relative to the frame."""
    x, y, w, h = box
    height, width = frame_shape[:2]
    return np.array([w / width, h / height, (x + w / 2) / width, (y + h / 2) / height,
                     x / width, y / height, w * h / float(width * height)], dtype=np.float32)
