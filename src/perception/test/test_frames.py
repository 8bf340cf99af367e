# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import array

import numpy as np
from perception.frames import decode_frame, FrameError
import pytest


def test_rgb8_and_bgr8_decode_to_the_same_rgb_array():
    rgb = np.arange(12 * 10 * 3, dtype=np.uint8).reshape(10, 12, 3)
    assert np.array_equal(decode_frame(12, 10, 'rgb8', 36, rgb.tobytes()), rgb)
    bgr = array.array('B', rgb[:, :, ::-1].tobytes())   # rclpy's uint8[] type
    assert np.array_equal(decode_frame(12, 10, 'bgr8', 36, bgr), rgb)


def test_padded_rows_are_cut():
    rgb = np.arange(8 * 9 * 3, dtype=np.uint8).reshape(9, 8, 3)
    padded = np.concatenate([rgb.reshape(9, 24), np.zeros((9, 8), np.uint8)], axis=1)
    assert np.array_equal(decode_frame(8, 9, 'rgb8', 32, padded.tobytes()), rgb)


@pytest.mark.parametrize('width,height,encoding,step,size,message', [
    (0, 0, 'rgb8', 0, 0, 'empty image'),
    (320, 240, 'rgb8', 960, 0, 'empty image'),
    (320, 240, 'mono16', 640, 640 * 240, "unsupported encoding 'mono16'"),
    (320, 240, 'rgb8', 960, 960 * 240 - 1, 'truncated buffer: 230399 bytes, expected'),
    (320, 240, 'rgb8', 960, 960 * 240 + 5, 'wrong size'),
    (320, 240, 'rgb8', 900, 900 * 240, 'step 900 bytes is shorter than a row'),
    (4, 4, 'rgb8', 12, 48, 'wrong size 4x4'),
    (100000, 2, 'rgb8', 300000, 600000, 'wrong size 100000x2'),
])
def test_bad_frames_are_errors_that_name_the_problem(width, height, encoding, step, size,
                                                     message):
    with pytest.raises(FrameError, match=message):
        decode_frame(width, height, encoding, step, bytes(size))
