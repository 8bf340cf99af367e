# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Small synthetic arena frames for tests and the benchmark, made offline from one seed.

A 320x240 view of the white arena (a wall above a floor, both with the Cozmo camera's reddish
hue, a shading gradient and sensor noise), optionally with one object pasted in: a photo that
ships with scikit-learn ('china.jpg', 'flower.jpg'), cut to an ellipse. The simulator of
cozmo_bridge renders the real scene; these frames only stand in for it here.
"""

import functools

import cv2
import numpy as np

WIDTH, HEIGHT = 320, 240
WALL_RGB = (234.0, 206.0, 200.0)    # white with the camera's reddish hue
FLOOR_RGB = (222.0, 192.0, 187.0)
HORIZON_ROW = 96


@functools.lru_cache(maxsize=None)
def sample_photo(name):
    """Return one of scikit-learn's bundled photos as an RGB uint8 array (read-only)."""
    from sklearn.datasets import load_sample_image
    photo = load_sample_image(name)
    photo.setflags(write=False)
    return photo


def empty_arena(rng, noise=3.0):
    """Return a frame of the arena with no object in view."""
    rows = np.arange(HEIGHT, dtype=np.float32)[:, None, None]
    colour = np.where(rows < HORIZON_ROW, np.array(WALL_RGB, np.float32),
                      np.array(FLOOR_RGB, np.float32))
    shade = 1.0 - 0.06 * np.abs(np.linspace(-1.0, 1.0, WIDTH, dtype=np.float32))[None, :, None]
    frame = colour * shade * np.ones((HEIGHT, WIDTH, 1), np.float32)
    frame += rng.normal(0.0, noise, frame.shape)
    return np.clip(frame, 0, 255).astype(np.uint8)


def arena_frame(rng, photo='china.jpg', centre=(160, 130), size=(110, 80), noise=3.0):
    """
    Return (frame, box) with ``photo`` pasted as an ellipse of ``size`` (w, h) at ``centre``.

    ``box`` is the ground-truth (x, y, width, height) of the object's visible part; the object
    is cut at the frame's edge like a real one. ``photo`` None gives an empty arena and box None.
    """
    frame = empty_arena(rng, noise)
    if photo is None:
        return frame, None
    w, h = int(size[0]), int(size[1])
    patch = cv2.resize(sample_photo(photo), (w, h), interpolation=cv2.INTER_AREA)
    ellipse = np.zeros((h, w), np.uint8)
    cv2.ellipse(ellipse, (w // 2, h // 2), (w // 2, h // 2), 0, 0, 360, 1, -1)
    x0, y0 = int(centre[0]) - w // 2, int(centre[1]) - h // 2
    fx0, fy0 = max(x0, 0), max(y0, 0)
    fx1, fy1 = min(x0 + w, WIDTH), min(y0 + h, HEIGHT)
    if fx1 <= fx0 or fy1 <= fy0:
        return frame, None
    region = (slice(fy0, fy1), slice(fx0, fx1))
    local = (slice(fy0 - y0, fy1 - y0), slice(fx0 - x0, fx1 - x0))
    inside = ellipse[local].astype(bool)
    frame[region][inside] = patch[local][inside]
    ys, xs = np.nonzero(inside)
    box = (fx0 + int(xs.min()), fy0 + int(ys.min()),
           int(xs.max() - xs.min()) + 1, int(ys.max() - ys.min()) + 1)
    return frame, box


def iou(a, b):
    """Return the intersection over union of two (x, y, width, height) boxes."""
    ix = max(0, min(a[0] + a[2], b[0] + b[2]) - max(a[0], b[0]))
    iy = max(0, min(a[1] + a[3], b[1] + b[3]) - max(a[1], b[1]))
    inter = ix * iy
    return inter / float(a[2] * a[3] + b[2] * b[3] - inter)
