# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The report's arena, chance level, WAC calibration and confusion, and contact sheets."""

import json
import math
import re

from curiosity_bag import synthetic
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.synthetic import stamp, write_bag
from curiosity_common.topics import FRAME_TOPIC
from curiosity_report import bag as report_bag
from curiosity_report.bag import read_run, thumbnail
from curiosity_report.cli import write_report
from curiosity_report.metrics import analyse, contact_sheet, spread
import numpy as np
from PIL import Image
import pytest
from test_report_run import _messages, _run_info, EVALUATION, GOALS

LAYOUT = {'arena': {'size_mm': [762, 508]}, 'objects': [
    {'name': 'toy_cat', 'look': 'cat', 'bearing_deg': 55, 'distance_mm': 230,
     'size_mm': [80, 95]},
    {'name': 'elephant', 'look': 'elephant', 'position_mm': [-300, 0], 'size_mm': [140, 110],
     'marker': True}]}
ARENA = {'source': '/somewhere/config/paper_arena.yaml', 'layout_yaml': '...', 'layout': LAYOUT,
         'sha256': 'cd74adb09223' + '0' * 52, 'object_in_view_share': 0.4,
         'object_shares': {'toy_cat': 0.19, 'elephant': 0.21},
         'grid': {'rotation_steps': 72, 'distance_steps': 8, 'commands': 576}}
PREDICTIONS = [  # actual, predicted, confidence, actual object, predicted object
    (1, 1, 0.9, 'elephant', 'elephant'), (1, 2, 0.7, 'elephant', 'toy_cat'),
    (2, 2, 0.8, 'toy_cat', 'toy_cat'), (2, 1, 0.5, 'toy_cat', 'elephant'),
    (2, 2, 0.6, 'toy_cat', 'toy_cat')]
NEW_FIELDS = {
    'exact_accuracy_ci': [0.2, 0.9], 'same_object_accuracy_ci': [0.25, 0.95],
    'expected_calibration_error': 0.12, 'auroc_right_vs_wrong': 0.8,
    'accuracy_at_80_coverage': 0.75, 'nothing_seen_to_object': {'share': 0.04, 'count': 1},
    'reliability': [{'low': k / 10, 'high': (k + 1) / 10, 'count': int(k >= 5),
                     'mean_confidence': (k + 0.5) / 10 if k >= 5 else None,
                     'accuracy': (1.0 if k in (6, 8, 9) else 0.0) if k >= 5 else None}
                    for k in range(10)],
    'confusion': {'labels': [1, 2], 'matrix': [[1, 1], [1, 2]]},
    'object_confusion': {'labels': ['elephant', 'toy_cat'], 'matrix': [[1, 1], [1, 2]]},
    'options': {'scale': True}}
NEW_KEYS = ('wac_exact_accuracy_ci_low', 'wac_exact_accuracy_ci_high',
            'wac_same_object_accuracy_ci_low', 'wac_same_object_accuracy_ci_high',
            'wac_expected_calibration_error', 'wac_auroc_right_vs_wrong',
            'wac_accuracy_at_80_coverage', 'wac_nothing_seen_to_object',
            'wac_mean_confidence_right', 'wac_mean_confidence_wrong')


def _evaluation(**fields):
    predictions = [{'turn_index': i, 'actual': a, 'predicted': p, 'confidence': c,
                    'actual_object': ao, 'predicted_object': po}
                   for i, (a, p, c, ao, po) in enumerate(PREDICTIONS)]
    return dict(EVALUATION, predictions=predictions, **fields)


def _frames():
    # Turn i's frame is filled with grey level 20 * i, stamped with its turn's stamp.
    out = []
    for i in range(len(GOALS)):
        t = 1.0 + 0.5 * i
        out.append((FRAME_TOPIC, t + 0.001, {
            'header': stamp(t), 'height': 24, 'width': 32, 'encoding': 'rgb8', 'step': 96,
            'data': np.full(24 * 96, 20 * i, np.uint8)}))
    return out


@pytest.fixture
def frames_writable(monkeypatch):
    # synthetic.write_bag writes the report's topics only; the frames are one more here.
    monkeypatch.setitem(synthetic.TOPICS, FRAME_TOPIC, 'sensor_msgs/msg/Image')


@pytest.fixture
def with_arena(monkeypatch):
    def use(arena):
        monkeypatch.setattr(RunBag, 'arena', property(lambda self: arena), raising=False)
    return use


def _bag(tmp_path, name='run', evaluation=None, frames=True):
    messages = list(_messages(evaluation=evaluation is None))
    if evaluation is not None:
        messages.append(('/grounding/evaluation', 9.0, evaluation))
    if frames:
        messages += _frames()
    return write_bag(tmp_path / name, synthetic.curiosity_typestore(), messages,
                     custom_data=_run_info())


def _png(path):
    return path.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n'


def test_the_chance_comes_from_the_arena(tmp_path, with_arena, frames_writable):
    with_arena(ARENA)
    page, m = write_report(_bag(tmp_path))
    assert m['object_view_chance'] == 0.4 and m['object_view_chance_source'] == 'arena'
    # The turns' estimate stays under its own name, for what it was.
    assert 0 < m['object_space_share'] < 1 and m['object_space_share'] != 0.4
    assert m['object_view_concentration'] == pytest.approx(m['object_turn_share'] / 0.4)
    assert m['concentration'] == pytest.approx(m['object_turn_share'] / m['object_space_share'])
    text = page.read_text()
    assert '## Arena' in text and '`paper_arena.yaml`' in text and '`cd74adb09223`' in text
    assert '| toy_cat | cat | bearing 55 deg, 230 mm | 80 x 95 mm | 19.0 % |' in text
    assert '| elephant | elephant | at (-300, 0) mm | 140 x 110 mm | 21.0 % |' in text
    assert '40.0 %, from the arena' in text and '(arena.png)' in text
    data = json.loads((page.parent / 'metrics.json').read_text())
    assert data['arena']['object_chance'] == {'toy_cat': 0.19, 'elephant': 0.21}
    assert data['arena']['chance_source'] == 'arena'
    assert _png(page.parent / 'arena.png') and (page.parent / 'arena.png').stat().st_size > 5000


def test_without_an_arena_the_chance_is_estimated_from_the_turns(tmp_path, frames_writable):
    page, m = write_report(_bag(tmp_path))
    assert m['object_view_chance_source'] == 'turns'
    assert m['object_view_chance'] == m['object_space_share']
    text = page.read_text()
    assert 'No arena in this bag' in text and "estimated from the run's own turns" in text
    assert '(arena.png)' not in text and _png(page.parent / 'arena.png')


def test_a_real_robots_arena_has_no_share_the_turns_estimate_it(
        tmp_path, with_arena, frames_writable):
    with_arena(dict(ARENA, object_in_view_share=math.nan, object_shares={}))
    page, m = write_report(_bag(tmp_path))
    assert m['object_view_chance_source'] == 'turns'
    assert m['object_view_chance'] == m['object_space_share']
    assert '`paper_arena.yaml`' in page.read_text()


def test_a_bad_arena_is_said_not_fatal(tmp_path, with_arena, frames_writable):
    layout = {'objects': [{'name': 'lost', 'look': 'cat'}, LAYOUT['objects'][0]]}
    with_arena(dict(ARENA, layout=layout))
    run = read_run(_bag(tmp_path))
    analysis = analyse(run)
    assert [o['name'] for o in analysis.arena['objects']] == ['toy_cat']
    assert any('Arena layout object 1 cannot be placed' in n for n in analysis.notes)
    with_arena('not a dict')
    run = read_run(_bag(tmp_path, 'run-2'))
    assert run.arena is None and any('/cozmo/arena' in p for p in run.problems)


def test_the_new_wac_fields_reach_the_metrics_and_the_page(tmp_path, frames_writable):
    page, m = write_report(_bag(tmp_path, evaluation=_evaluation(**NEW_FIELDS)))
    assert (m['wac_exact_accuracy_ci_low'], m['wac_exact_accuracy_ci_high']) == (0.2, 0.9)
    assert (m['wac_same_object_accuracy_ci_low'], m['wac_same_object_accuracy_ci_high']) == \
        (0.25, 0.95)
    assert m['wac_expected_calibration_error'] == 0.12 and m['wac_auroc_right_vs_wrong'] == 0.8
    assert m['wac_accuracy_at_80_coverage'] == 0.75 and m['wac_nothing_seen_to_object'] == 0.04
    assert m['wac_mean_confidence_right'] == pytest.approx((0.9 + 0.8 + 0.6) / 3)
    assert m['wac_mean_confidence_wrong'] == pytest.approx((0.7 + 0.5) / 2)
    # The ECE's floor, from the five predictions' confidences: bins 5..9 hold one each.
    assert m['wac_ece_if_calibrated'] == pytest.approx(
        sum(2 * c * (1 - c) for c in (0.9, 0.7, 0.8, 0.5, 0.6)) / 5)
    assert m['wac_exact_accuracy'] == 0.5 and m['wac_paper_hits'] == 1     # the old ones stay
    text = page.read_text()
    assert '| expected calibration error (10 equal-width bins; 0 = confidence is accuracy) | ' \
        '0.12 |' in text
    assert '| exact accuracy over every held-out exemplar | 50.0 % | 20.0 % - 90.0 % |' in text
    assert ('| the same for a perfectly calibrated confidence with these values (its floor at '
            'this many predictions) | 0.38 |') in text
    assert '(reliability.png)' in text and '(confusion.png)' in text
    assert 'not measured' not in text.split('### WAC calibration')[1].split('## Bag')[0]
    for name in ('reliability.png', 'confusion.png'):
        assert _png(page.parent / name) and (page.parent / name).stat().st_size > 10000


def test_a_plain_float_nothing_seen_share_is_read(tmp_path, frames_writable):
    _, m = write_report(_bag(tmp_path, evaluation=_evaluation(nothing_seen_to_object=0.25)))
    assert m['wac_nothing_seen_to_object'] == 0.25


def test_an_older_evaluation_says_not_measured(tmp_path, frames_writable):
    page, m = write_report(_bag(tmp_path, evaluation=_evaluation()))
    for key in NEW_KEYS[:8]:
        assert m[key] is None, key
    assert m['wac_mean_confidence_right'] is not None           # from the predictions
    text = page.read_text()
    calibration = text.split('### WAC calibration')[1].split('## Bag')[0]
    assert calibration.count('not measured') == 7     # 2 intervals, 4 values, the diagram
    assert 'Reliability diagram: not measured' in calibration
    # The confusion matrices are counted from the predictions instead.
    assert '(counted by the report from the held-out predictions)' in calibration


def test_no_evaluation_at_all_says_not_measured(tmp_path, frames_writable):
    bag = write_bag(tmp_path / 'bare', synthetic.curiosity_typestore(),
                    _messages(evaluation=False), custom_data=_run_info())
    page, m = write_report(bag)
    assert all(m.get(key) is None for key in NEW_KEYS)
    text = page.read_text()
    assert 'Confusion matrix: not measured' in text and 'Reliability diagram: not measured' in text
    assert 'Contact sheet: no frame' in text                    # this bag has no frames
    for name in ('confusion.png', 'reliability.png', 'categories.png'):
        assert _png(page.parent / name)


def test_the_confusion_matrix_is_counted_from_the_predictions_when_absent(
        tmp_path, frames_writable):
    run = read_run(_bag(tmp_path, evaluation=_evaluation()))
    analysis = analyse(run)
    confusion = analysis.confusion
    assert confusion['source'] == 'predictions' and confusion['labels'] == [1, 2]
    assert confusion['matrix'].tolist() == [[1, 1], [1, 2]]
    assert confusion['names'] == ['elephant', 'none']     # the leaves' majority (a tie: none)
    objects = analysis.object_confusion
    assert objects['labels'] == ['elephant', 'toy_cat']
    assert objects['matrix'].tolist() == [[1, 1], [1, 2]]
    given = dict(NEW_FIELDS['confusion'], matrix=[[2, 0], [0, 3]])
    run.evaluation = _evaluation(confusion=given, categories=[
        {'category_id': 2, 'object': 'toy_cat'}])
    assert analyse(run).confusion['source'] == 'wac'
    assert analyse(run).confusion['names'] == ['elephant', 'toy_cat']   # the evaluation's
    assert analyse(run).confusion['matrix'].tolist() == [[2, 0], [0, 3]]
    run.evaluation = _evaluation(confusion={'labels': [1, 2], 'matrix': [[1]]}, reliability=[1])
    analysis = analyse(run)
    assert analysis.confusion['source'] == 'predictions' and analysis.reliability is None
    assert any('confusion is unusable' in n for n in analysis.notes)
    assert any('reliability bin 1' in n for n in analysis.notes)


def test_the_contact_sheet_shows_the_frames_of_each_category(tmp_path, frames_writable):
    page, _ = write_report(_bag(tmp_path))
    run = read_run(page.parent.parent)
    # Frames pair with their turn by stamp: turn i's thumbnail is grey level 20 * i.
    assert sorted(run.frames) == list(range(len(GOALS)))
    assert all(int(run.frames[i].mean()) == 20 * i for i in run.frames)
    analysis = analyse(run)
    assert [(r['category_id'], r['object'], r['exemplars'], r['turns'])
            for r in analysis.sheet] == [(1, 'elephant', 4, [0, 1, 2, 3]),
                                         (2, 'none', 4, [4, 5, 6, 7])]
    sheet = page.parent / 'categories.png'
    assert _png(sheet) and sheet.stat().st_size < 1_000_000
    picture = np.asarray(Image.open(sheet).convert('RGB'))
    assert picture.shape[0] > 2 * 18 and picture.shape[1] > 4 * 24
    assert re.search(r'!\[[^\]]*\]\(categories\.png\)', page.read_text())


def test_contact_sheet_rows_spread_over_a_category():
    leaf = {'category_id': 5, 'point_count': 30, 'point_turn_indices': list(range(100, 130))}
    frames = {i: None for i in range(100, 130) if i != 101}
    rows = contact_sheet([leaf], {5: 'duck'}, frames)
    # 29 turns with a frame (101 has none): the 1st, 5th, ... 29th of them.
    assert rows[0]['turns'] == [100, 105, 109, 113, 117, 121, 125, 129]
    assert rows[0]['object'] == 'duck' and rows[0]['exemplars'] == 30
    assert spread([1, 2, 3]) == [1, 2, 3] and spread(range(9), 3) == [0, 4, 8]
    assert contact_sheet([leaf], {}, {})[0]['turns'] == []


class _Image:
    def __init__(self, encoding, width=8, height=4, step=None, fill=None):
        self.encoding, self.width, self.height = encoding, width, height
        channels = report_bag.CHANNELS.get(encoding, (3, False))[0]
        self.step = step or width * channels
        data = np.zeros((height, self.step), np.uint8) if fill is None else fill
        self.data = data.ravel()


def test_thumbnails_of_every_encoding():
    pixels = np.zeros((4, 8, 3), np.uint8)
    pixels[..., 0] = 200                                      # red
    rgb = thumbnail(_Image('rgb8', fill=pixels), width=4)
    assert rgb.shape == (2, 4, 3) and rgb[0, 0].tolist() == [200, 0, 0]
    bgr = thumbnail(_Image('bgr8', fill=pixels), width=8)
    assert bgr.shape == (4, 8, 3) and bgr[0, 0].tolist() == [0, 0, 200]
    mono = thumbnail(_Image('mono8', fill=np.full((4, 8), 7, np.uint8)))
    assert mono.shape == (4, 8, 3) and mono[0, 0].tolist() == [7, 7, 7]
    with pytest.raises(ValueError, match="encoding 'yuv422'"):
        thumbnail(_Image('yuv422'))
    with pytest.raises(ValueError, match='do not fit'):
        thumbnail(_Image('rgb8', fill=np.zeros(10, np.uint8)))
