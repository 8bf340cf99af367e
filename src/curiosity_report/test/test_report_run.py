# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The report of a run from a small hand-made bag: reading, metrics, figures, the page."""

import json
import re

from curiosity_report.bag import BagError, installed_typestore, read_run
from curiosity_report.cli import main, write_comparison, write_report
import numpy as np
import pytest
from sklearn.metrics import adjusted_mutual_info_score
from synthetic_bag import stamp, write_bag

# Leaf 1 = rotation < 0: three turns see the elephant, one nothing (an object too small to
# count). Leaf 2 = rotation >= 0: two see the cat, two nothing. Turn 8 failed.
GOALS = [(-170, 0), (-160, 10), (-150, -10), (-60, 0), (50, 20), (55, 0), (120, 0), (150, 5),
         (10, 10)]
VIEWS = [('elephant', 0.1), ('elephant', 0.2), ('elephant', 0.05), ('toy_cat', 0.001),
         ('toy_cat', 0.1), ('toy_cat', 0.1), None, None, ('toy_cat', 0.3)]
EVALUATION = {'paper_exact_hits': 1, 'paper_table': [
    {'turn_index': 2, 'actual': 1, 'predicted': 1, 'confidence': 0.9},
    {'turn_index': 5, 'actual': 2, 'predicted': 1, 'confidence': 0.6}],
    'evaluated_categories': [1, 2], 'exact_accuracy': 0.5, 'same_object_accuracy': 0.5,
    'random_baseline': 0.5, 'markdown': '# WAC evaluation\n\n| actual | predicted |\n|---|---|\n'
    '| 1 | 1 |\n| 2 | 1 |\n'}


def _region(id_, parent, low, high, leaf, category=-1, turns=(), progress=0.0, **extra):
    return dict(id=id_, parent_id=parent, is_leaf=leaf, category_id=category,
                lower_bounds=low, upper_bounds=high, point_count=len(turns),
                point_turn_indices=list(turns), learning_progress=progress,
                lower_child_id=extra.get('lower', -1), upper_child_id=extra.get('upper', -1),
                split_axis=extra.get('axis', -1), split_value=extra.get('value', 0.0),
                depth=0 if parent < 0 else 1, max_leaf_progress=progress)


def _tree(turn_index):
    return dict(header=stamp(turn_index), turn_index=turn_index, split_rule='variance_cosine',
                max_points_per_region=30, axis_names=['rotation_deg', 'distance_mm'],
                regions=[_region(0, -1, [-180, -80], [180, 80], False, lower=1, upper=2,
                                 axis=0, value=0.0, progress=0.2),
                         _region(1, 0, [-180, -80], [0, 80], True, 1, range(4), 0.2),
                         _region(2, 0, [0, -80], [180, 80], True, 2, range(4, 8), 0.05)])


def _messages(frame_indices=True, evaluation=True):
    out = [('/curiosity/interest_tree', 0.0, dict(_tree(0), regions=_tree(0)['regions'][:1]))]
    for i, ((rot, dist), view) in enumerate(zip(GOALS, VIEWS)):
        t = 1.0 + 0.5 * i
        heading = np.radians(rot)
        pose = dict(x_mm=dist * np.cos(heading), y_mm=dist * np.sin(heading), heading_deg=rot)
        frame = 100 + i if frame_indices else 0
        names, areas = ([], []) if view is None else ([view[0]], [view[1]])
        out.append(('/cozmo/ground_truth', t - 0.2, dict(
            header=stamp(t - 0.2), frame_index=100 + i, object_names=names,
            visible_fractions=[1.0] * len(names), image_area_fractions=areas, pose=pose)))
        # A frame streamed at the centre after the return: the pose pairing must skip it.
        out.append(('/cozmo/ground_truth', t - 0.1, dict(
            header=stamp(t - 0.1), frame_index=200 + i, object_names=[],
            visible_fractions=[], image_area_fractions=[], pose={})))
        failed = i == 8
        out.append(('/curiosity/turn', t, dict(
            header=stamp(t), index=i, seed=3, goal={'rotation_deg': rot, 'distance_mm': dist},
            executed={} if failed else {'rotation_deg': rot, 'distance_mm': dist},
            frame_index=frame, object_present=view is not None and view[1] > 0.002,
            competence=0.5, learning_progress=0.1 * (i % 3), region_id=1 + (rot >= 0),
            category_id=1 + (rot >= 0), region_count=1 if i < 4 else 2, status=1 if failed
            else 0, encoder_name='presence', motion_time_s=0.01, perception_time_s=0.02,
            model_time_s=0.003)))
        out.append(('/curiosity/interest_tree', t + 0.01, _tree(i)))
    if evaluation:
        out.append(('/grounding/evaluation', 9.0, EVALUATION))
    return out


@pytest.fixture(scope='module')
def store():
    return installed_typestore()


@pytest.fixture(params=[True, False], ids=['frame-index', 'pose'])
def bag(request, store, tmp_path):
    return write_bag(tmp_path / 'run-1', store, _messages(frame_indices=request.param),
                     custom_data={'preset': 'experiment2', 'seed': 3})


def test_reads_the_bag(bag):
    run = read_run(bag)
    assert [t.index for t in run.turns] == list(range(9))
    assert run.tree['turn_index'] == 8 and run.tree_count == 10
    assert len(run.truths) == 18 and run.evaluation['paper_exact_hits'] == 1
    assert run.metadata['preset'] == 'experiment2'
    assert run.turns[4].goal == (50, 20) and run.turns[8].status == 1


def test_metrics_of_the_hand_made_case(bag):
    _, m = write_report(bag)
    assert m['turns'] == 9 and m['ok_turns'] == 8 and m['failed_turns'] == 1
    assert m['categories'] == 2 and m['exemplars_mean'] == 4 and m['paired_turns'] == 8
    assert m['object_turn_share'] == pytest.approx(5 / 8)
    assert m['object_turn_share_first_third'] == pytest.approx(1.0)   # turns 0, 1
    assert m['object_turn_share_last_third'] == pytest.approx(0.0)    # turns 6, 7
    assert m['leaf_purity'] == pytest.approx((3 + 2) / 8)
    leaf = [1] * 4 + [2] * 4
    views = ['elephant'] * 3 + ['none', 'toy_cat', 'toy_cat', 'none', 'none']
    assert m['leaf_ami'] == pytest.approx(adjusted_mutual_info_score(views, leaf))
    assert m['object_leaves'] == 1                       # leaf 2 ties cat/none: 'none' first
    assert m['perception_object_share'] == pytest.approx(5 / 8)
    assert m['perception_agreement'] == pytest.approx(1.0)
    assert m['turns_per_s'] == pytest.approx(8 / 4.0)
    assert m['perception_time_s'] == pytest.approx(0.02)
    assert m['wac_paper_hits'] == 1 and m['wac_exact_accuracy'] == 0.5
    assert 0 < m['object_space_share'] < 1
    assert m['concentration'] == pytest.approx(m['object_turn_share'] / m['object_space_share'])


def test_page_links_every_figure(bag):
    page, _ = write_report(bag)
    text = page.read_text()
    links = re.findall(r'!\[[^\]]*\]\(([^)]+)\)', text)
    assert sorted(links) == ['grid.png', 'object_share.png', 'polar.png', 'progress.png']
    for name in links:
        png = page.parent / name
        assert png.read_bytes()[:8] == b'\x89PNG\r\n\x1a\n' and png.stat().st_size > 5000
    assert '## Grounding (WAC)' in text and '### WAC evaluation' in text
    assert '| 62.5 % |' in text                                     # purity and object share
    data = json.loads((page.parent / 'metrics.json').read_text())
    assert data['preset'] == 'experiment2' and len(data['leaves']) == 2


def test_no_evaluation_is_said(store, tmp_path):
    bag = write_bag(tmp_path / 'run-2', store, _messages(evaluation=False))
    page, m = write_report(bag)
    assert 'No WAC evaluation in this bag' in page.read_text()
    assert m['wac_exact_accuracy'] is None if 'wac_exact_accuracy' in m else True


def test_comparison(store, tmp_path):
    entries = []
    for preset in ('experiment1', 'experiment2'):
        bag = write_bag(tmp_path / preset, store, _messages())
        page, metrics = write_report(bag)
        entries.append((preset, preset, page, metrics))
    page = write_comparison(entries, tmp_path / 'comparison')
    text = page.read_text()
    assert '(comparison.png)' in text and (page.parent / 'comparison.png').stat().st_size > 5000
    assert '[experiment2](../experiment2/report/index.md)' in text
    assert 'does not hold: leaf/object AMI' in text          # equal runs: no improvement


def test_bad_bags_are_named(tmp_path, capsys):
    empty = tmp_path / 'empty'
    empty.mkdir()
    with pytest.raises(BagError, match='no metadata.yaml'):
        read_run(empty)
    (empty / 'metadata.yaml').write_text('not: [a bag')
    assert main([str(empty), str(tmp_path / 'missing')]) == 2
    err = capsys.readouterr().err
    assert 'cannot read the bag' in err and 'no such bag folder' in err
