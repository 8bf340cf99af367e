# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A turn drawn on its frame: the salient object's box, the turn's region and category, the word.

Plain Python (numpy, OpenCV), no rclpy: the annotator node only adapts messages to these values.
An Observation carries the object's box and its mask's area fraction, not the mask's pixels, so
the mask shows as its share of the frame beside the box.
"""

from dataclasses import dataclass
import json

from curiosity_common import status as turn_status
import cv2
from grounding.lexicon import Lexicon, LexiconError
import numpy as np

BOX_COLOUR = (0, 255, 0)            # rgb: green reads on the white arena and the toys
TEXT_COLOUR = (255, 255, 255)
FAILED_COLOUR = (255, 80, 80)
BAND_SHADE = 0.35                   # the text bands keep this share of the frame's brightness
FONT = cv2.FONT_HERSHEY_SIMPLEX
FONT_SCALE = 0.4
LINE_HEIGHT = 13                    # pixels per text line at FONT_SCALE
ENCODINGS = ('rgb8', 'bgr8', 'mono8')

STATUS_NAMES = {
    turn_status.STATUS_OK: 'ok',
    turn_status.STATUS_MOTION_FAILED: 'motion failed',
    turn_status.STATUS_MOTION_TIMEOUT: 'motion timed out',
    turn_status.STATUS_PERCEPTION_FAILED: 'perception failed',
    turn_status.STATUS_PERCEPTION_TIMEOUT: 'perception timed out',
    turn_status.STATUS_INVALID_OBSERVATION: 'invalid observation',
}


class FrameError(ValueError):
    """A frame that cannot be drawn on; the message says why."""


@dataclass(frozen=True)
class Annotation:
    """What is written on a turn's frame."""

    turn_index: int
    region_id: int
    category_id: int                # -1: unknown
    status: int = turn_status.STATUS_OK
    status_message: str = ''
    object_present: bool = False
    box: tuple = (0, 0, 0, 0)       # x, y, width, height in pixels
    confidence: float = 0.0
    mask_area_fraction: float = 0.0
    word: str = ''                  # the category's word, '' when it has none


def frame_to_rgb(height, width, encoding, step, data):
    """Return a sensor_msgs/Image's fields as an (height, width, 3) uint8 RGB array (a copy)."""
    if encoding not in ENCODINGS:
        raise FrameError(f"frame encoding '{encoding}' is not one of {ENCODINGS}")
    if height <= 0 or width <= 0:
        raise FrameError(f'frame is empty ({width}x{height})')
    channels = 1 if encoding == 'mono8' else 3
    if step < width * channels:
        raise FrameError(f'frame step {step} is below width x channels = {width * channels}')
    buffer = np.frombuffer(bytes(data), dtype=np.uint8)
    if buffer.size < step * height:
        raise FrameError(f'frame holds {buffer.size} bytes; {width}x{height} {encoding} with '
                         f'step {step} needs {step * height}')
    rows = buffer[:step * height].reshape(height, step)[:, :width * channels]
    pixels = rows.reshape(height, width, channels)
    if encoding == 'mono8':
        return np.repeat(pixels, 3, axis=2)
    if encoding == 'bgr8':
        return np.ascontiguousarray(pixels[:, :, ::-1])
    return pixels.copy()


def clip_box(box, width, height):
    """Return (x0, y0, x1, y1), the box's corners inside a width x height frame, or None."""
    x, y, w, h = (int(v) for v in box)
    x0, y0 = max(0, x), max(0, y)
    x1, y1 = min(width, x + w) - 1, min(height, y + h) - 1
    if w <= 0 or h <= 0 or x1 < x0 or y1 < y0:
        return None
    return x0, y0, x1, y1


def ascii_text(text):
    """Return text as OpenCV's Hershey fonts can draw it: other characters become '?'."""
    return ''.join(ch if ' ' <= ch <= '~' else '?' for ch in text)


def caption(annotation):
    """Return the (top lines, bottom line, bottom colour) written on the frame."""
    a = annotation
    category = 'category ?' if a.category_id < 0 else f'category {a.category_id}'
    top = [f'turn {a.turn_index} | region {a.region_id} | {category}',
           f'word: {a.word}' if a.word else 'word: (none)']
    if a.status != turn_status.STATUS_OK:
        name = STATUS_NAMES.get(a.status, f'status {a.status}')
        detail = f': {a.status_message}' if a.status_message else ''
        return top, f'{name}{detail}', FAILED_COLOUR
    if not a.object_present:
        return top, 'nothing seen', TEXT_COLOUR
    return top, (f'object | confidence {a.confidence:.2f} | mask '
                 f'{100 * a.mask_area_fraction:.1f} %'), TEXT_COLOUR


def _band(image, y0, y1):
    if y1 > y0:
        image[y0:y1] = (image[y0:y1] * BAND_SHADE).astype(np.uint8)


def _text(image, text, y, colour):
    cv2.putText(image, ascii_text(text), (3, y), FONT, FONT_SCALE, colour, 1, cv2.LINE_AA)


def annotate(rgb, annotation):
    """Return a copy of the (H, W, 3) uint8 RGB frame with the annotation drawn on it."""
    image = np.array(rgb, dtype=np.uint8, copy=True)
    if image.ndim != 3 or image.shape[2] != 3:
        raise FrameError(f'expected an (H, W, 3) frame, got shape {image.shape}')
    height, width = image.shape[:2]
    top, bottom, bottom_colour = caption(annotation)
    # Text on darkened bands, so it reads on the white arena as on the toys.
    _band(image, 0, min(height, LINE_HEIGHT * len(top) + 3))
    _band(image, max(0, height - LINE_HEIGHT - 3), height)
    for row, line in enumerate(top):
        _text(image, line, LINE_HEIGHT * (row + 1) - 2, TEXT_COLOUR)
    _text(image, bottom, height - 5, bottom_colour)
    if annotation.object_present:
        corners = clip_box(annotation.box, width, height)
        if corners is not None:
            # Drawn last, over the bands: the box is what the turn is about.
            cv2.rectangle(image, corners[:2], corners[2:], BOX_COLOUR, 2)
    return image


def words_from_lexicon(text):
    """Return {category id: word} from wac's /grounding/lexicon JSON; ValueError saying why."""
    try:
        data = json.loads(text)
    except json.JSONDecodeError as error:
        raise ValueError(f'lexicon is not JSON: {error}') from None
    try:
        return Lexicon.from_dict(data).words
    except LexiconError as error:
        raise ValueError(f'lexicon refused: {error}') from None
