# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The drawing core: frames decoded, the box drawn where the observation puts it, text written."""

import json

from curiosity_common import status
from curiosity_viz.annotate import (annotate, Annotation, ascii_text, BOX_COLOUR, caption,
                                    clip_box, frame_to_rgb, FrameError, LINE_HEIGHT,
                                    words_from_lexicon)
import numpy as np
import pytest

W, H = 320, 240


def _frame(value=230):
    rng = np.random.default_rng(0)
    return np.clip(rng.normal(value, 5, (H, W, 3)), 0, 255).astype(np.uint8)


def _seen(**changes):
    values = {'turn_index': 7, 'region_id': 3, 'category_id': 2, 'object_present': True,
              'box': (100, 80, 60, 50), 'confidence': 0.9, 'mask_area_fraction': 0.031}
    values.update(changes)
    return Annotation(**values)


def test_rgb8_bgr8_and_mono8_frames_decode_to_rgb():
    rgb = _frame()
    assert np.array_equal(frame_to_rgb(H, W, 'rgb8', 3 * W, rgb.tobytes()), rgb)
    bgr = rgb[:, :, ::-1].tobytes()
    assert np.array_equal(frame_to_rgb(H, W, 'bgr8', 3 * W, bgr), rgb)
    mono = rgb[:, :, 0]
    out = frame_to_rgb(H, W, 'mono8', W, mono.tobytes())
    assert out.shape == (H, W, 3) and np.array_equal(out[:, :, 2], mono)


def test_row_padding_is_dropped():
    rgb = _frame()
    padded = np.zeros((H, 3 * W + 4), np.uint8)
    padded[:, :3 * W] = rgb.reshape(H, 3 * W)
    assert np.array_equal(frame_to_rgb(H, W, 'rgb8', 3 * W + 4, padded.tobytes()), rgb)


@pytest.mark.parametrize('args,reason', [
    ((H, W, 'yuv422', 2 * W, b'\0' * 2 * W * H), "encoding 'yuv422' is not one of"),
    ((0, W, 'rgb8', 3 * W, b''), 'frame is empty (320x0)'),
    ((H, W, 'rgb8', W, b'\0' * W * H), 'step 320 is below width x channels = 960'),
    ((H, W, 'rgb8', 3 * W, b'\0' * 100), 'frame holds 100 bytes; 320x240 rgb8 with step 960 '
                                         'needs 230400'),
])
def test_a_bad_frame_is_refused_naming_the_fault(args, reason):
    with pytest.raises(FrameError) as error:
        frame_to_rgb(*args)
    assert reason in str(error.value)


def test_the_box_is_drawn_on_its_edges_and_nowhere_inside():
    frame = _frame()
    out = annotate(frame, _seen())
    x0, y0, x1, y1 = 100, 80, 159, 129
    for x in range(x0, x1 + 1):
        assert tuple(out[y0, x]) == BOX_COLOUR and tuple(out[y1, x]) == BOX_COLOUR
    for y in range(y0, y1 + 1):
        assert tuple(out[y, x0]) == BOX_COLOUR and tuple(out[y, x1]) == BOX_COLOUR
    # Inside the box (past the 2-pixel line) the frame is untouched, and the input too.
    assert np.array_equal(out[y0 + 3:y1 - 2, x0 + 3:x1 - 2], frame[y0 + 3:y1 - 2, x0 + 3:x1 - 2])
    assert not np.array_equal(out, frame) and np.array_equal(frame, _frame())


def test_no_box_without_an_object():
    out = annotate(_frame(), _seen(object_present=False))
    assert not (out == np.array(BOX_COLOUR, np.uint8)).all(axis=2).any()


def test_a_box_past_the_frame_is_clipped_to_it():
    assert clip_box((300, 200, 100, 100), W, H) == (300, 200, 319, 239)
    assert clip_box((-10, -10, 20, 20), W, H) == (0, 0, 9, 9)
    assert clip_box((400, 10, 5, 5), W, H) is None and clip_box((0, 0, 0, 5), W, H) is None
    out = annotate(_frame(), _seen(box=(300, 200, 100, 100)))
    assert tuple(out[200, 310]) == BOX_COLOUR and tuple(out[239, 310]) == BOX_COLOUR


def _top_text_pixels(image):
    # Text is white on the darkened band: count the bright pixels of the band.
    return int((image[:2 * LINE_HEIGHT].min(axis=2) > 200).sum())


def test_the_text_is_written_and_the_word_adds_to_it():
    frame = _frame()
    without = annotate(frame, _seen(box=(100, 150, 20, 20)))
    with_word = annotate(frame, _seen(box=(100, 150, 20, 20), word='elephant'))
    # The band darkens the white arena; what is bright there is text.
    assert without[1, W - 2].max() < 100
    assert _top_text_pixels(without) > 100
    assert _top_text_pixels(with_word) > _top_text_pixels(without)
    # The word is on the second line only.
    assert np.array_equal(without[:LINE_HEIGHT], with_word[:LINE_HEIGHT])
    assert not np.array_equal(without[LINE_HEIGHT:2 * LINE_HEIGHT],
                              with_word[LINE_HEIGHT:2 * LINE_HEIGHT])


def test_the_caption_says_what_the_turn_saw():
    top, bottom, _ = caption(_seen(word='cat'))
    assert top == ['turn 7 | region 3 | category 2', 'word: cat']
    assert bottom == 'object | confidence 0.90 | mask 3.1 %'
    top, bottom, _ = caption(_seen(object_present=False, category_id=-1))
    assert top == ['turn 7 | region 3 | category ?', 'word: (none)'] and bottom == 'nothing seen'
    _, bottom, colour = caption(_seen(status=status.STATUS_PERCEPTION_FAILED,
                                      object_present=False, status_message='empty image'))
    assert bottom == 'perception failed: empty image' and colour != (255, 255, 255)


def test_a_failed_turn_is_written_in_its_own_colour():
    out = annotate(_frame(), _seen(status=status.STATUS_PERCEPTION_TIMEOUT,
                                   object_present=False))
    bottom = out[H - LINE_HEIGHT:].reshape(-1, 3).astype(int)
    assert ((bottom[:, 0] > 200) & (bottom[:, 1] < 150)).sum() > 20     # reddish text


def test_non_ascii_words_are_drawn_with_question_marks():
    assert ascii_text('chat noir été') == 'chat noir ?t?'
    annotate(_frame(), _seen(word='猫'))            # no error


def test_a_frame_that_is_not_rgb_is_refused():
    with pytest.raises(FrameError, match=r'expected an \(H, W, 3\) frame'):
        annotate(np.zeros((H, W), np.uint8), _seen())


def test_the_lexicon_topic_reads_into_words():
    text = json.dumps({'format': 'grounding-lexicon', 'version': 1,
                       'words': [{'category_id': 2, 'word': 'cat'},
                                 {'category_id': 5, 'word': 'elephant'}]})
    assert words_from_lexicon(text) == {2: 'cat', 5: 'elephant'}
    with pytest.raises(ValueError, match='lexicon is not JSON'):
        words_from_lexicon('{')
    with pytest.raises(ValueError, match='lexicon refused: not a lexicon'):
        words_from_lexicon('[]')
