# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Raw camera buffers (the fields of a sensor_msgs/Image) to RGB arrays, with precise errors.

Bad input never reaches a detector: each problem (empty image, unsupported encoding, a size that
does not match the buffer, a truncated buffer) is a FrameError that says what was wrong.
"""

import numpy as np

# Encodings the Perceive service accepts, and whether their channels are in BGR order.
ENCODINGS = {'rgb8': False, 'bgr8': True}
MIN_SIDE = 8        # smaller frames cannot hold an object a detector could isolate
MAX_SIDE = 8192     # larger ones are a corrupt header, not a camera


class FrameError(ValueError):
    """A camera frame that cannot be perceived; the message names the problem."""


def decode_frame(width, height, encoding, step, data):
    """
    Return the frame as a (height, width, 3) uint8 RGB array.

    ``data`` is any buffer (bytes, array.array, memoryview); rows may be padded (``step`` bytes
    each). Raises FrameError naming the problem.
    """
    size = len(data)
    if width == 0 or height == 0 or size == 0:
        raise FrameError(f'empty image ({width}x{height}, {size} bytes)')
    if encoding not in ENCODINGS:
        raise FrameError(f"unsupported encoding '{encoding}'; expected one of "
                         + ', '.join(ENCODINGS))
    if not (MIN_SIDE <= width <= MAX_SIDE and MIN_SIDE <= height <= MAX_SIDE):
        raise FrameError(f'wrong size {width}x{height}: each side must be in '
                         f'[{MIN_SIDE}, {MAX_SIDE}] pixels')
    row = width * 3
    if step < row:
        raise FrameError(f'wrong size: step {step} bytes is shorter than a row of '
                         f'{width} {encoding} pixels ({row} bytes)')
    expected = step * height
    if size < expected:
        raise FrameError(f'truncated buffer: {size} bytes, expected step x height = '
                         f'{step} x {height} = {expected}')
    if size > expected:
        raise FrameError(f'wrong size: {size} bytes for {width}x{height} {encoding} '
                         f'(step x height = {expected})')
    image = np.frombuffer(data, dtype=np.uint8).reshape(height, step)[:, :row]
    image = image.reshape(height, width, 3)
    if ENCODINGS[encoding]:
        image = image[:, :, ::-1]
    return np.ascontiguousarray(image)
