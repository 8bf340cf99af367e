# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The report of a run from a small hand-made bag: reading, metrics, figures, the page."""

import json
import re

from curiosity_bag.bag_layout import curiosity_typestore
from curiosity_bag.errors import BagError
from curiosity_bag.run_metadata import FORMAT_KEY, FORMAT_NAME
from curiosity_bag.synthetic import info, stamp, write_bag
from curiosity_common.ground_truth import NONE
from curiosity_report import cli, figures, page
from curiosity_report.bag import read_run, Run, TruthRecord, TurnRecord
from curiosity_report.cli import main, write_comparison, write_report
from curiosity_report.metrics import analyse, interruptions
import numpy as np
import pytest
from sklearn.metrics import adjusted_mutual_info_score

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
    return {'id': id_, 'parent_id': parent, 'is_leaf': leaf, 'category_id': category,
            'lower_bounds': low, 'upper_bounds': high, 'point_count': len(turns),
            'point_turn_indices': list(turns), 'learning_progress': progress,
            'lower_child_id': extra.get('lower', -1), 'upper_child_id': extra.get('upper', -1),
            'split_axis': extra.get('axis', -1), 'split_value': extra.get('value', 0.0),
            'depth': 0 if parent < 0 else 1, 'max_leaf_progress': progress}


def _tree(turn_index):
    return {'header': stamp(turn_index), 'turn_index': turn_index, 'split_rule': 'variance_cosine',
            'max_points_per_region': 30, 'axis_names': ['rotation_deg', 'distance_mm'],
            'regions': [_region(0, -1, [-180, -80], [180, 80], False, lower=1, upper=2,
                                axis=0, value=0.0, progress=0.2),
                        _region(1, 0, [-180, -80], [0, 80], True, 1, range(4), 0.2),
                        _region(2, 0, [0, -80], [180, 80], True, 2, range(4, 8), 0.05)]}


def _messages(frame_indices=True, evaluation=True):
    out = [('/curiosity/interest_tree', 0.0, dict(_tree(0), regions=_tree(0)['regions'][:1]))]
    for i, ((rot, dist), view) in enumerate(zip(GOALS, VIEWS)):
        t = 1.0 + 0.5 * i
        heading = np.radians(rot)
        pose = {'x_mm': dist * np.cos(heading), 'y_mm': dist * np.sin(heading), 'heading_deg': rot}
        frame = 100 + i if frame_indices else 0
        names, areas = ([], []) if view is None else ([view[0]], [view[1]])
        out.append(('/cozmo/ground_truth', t - 0.2, {
            'header': stamp(t - 0.2), 'frame_index': 100 + i, 'object_names': names,
            'visible_fractions': [1.0] * len(names), 'image_area_fractions': areas, 'pose': pose}))
        # A frame streamed at the centre after the return: the pose pairing must skip it.
        out.append(('/cozmo/ground_truth', t - 0.1, {
            'header': stamp(t - 0.1), 'frame_index': 200 + i, 'object_names': [],
            'visible_fractions': [], 'image_area_fractions': [], 'pose': {}}))
        failed = i == 8
        out.append(('/curiosity/turn', t, {
            'header': stamp(t), 'index': i, 'seed': 3,
            'goal': {'rotation_deg': rot, 'distance_mm': dist},
            'executed': {} if failed else {'rotation_deg': rot, 'distance_mm': dist},
            'frame_index': frame, 'object_present': view is not None and view[1] > 0.002,
            'competence': 0.5, 'learning_progress': 0.1 * (i % 3), 'region_id': 1 + (rot >= 0),
            'category_id': 1 + (rot >= 0), 'region_count': 1 if i < 4 else 2, 'status': 1 if failed
            else 0, 'encoder_name': 'presence', 'motion_time_s': 0.01, 'perception_time_s': 0.02,
            'model_time_s': 0.003}))
        out.append(('/curiosity/interest_tree', t + 0.01, _tree(i)))
    if evaluation:
        out.append(('/grounding/evaluation', 9.0, EVALUATION))
    return out


def _run_info(**changes):
    # A bag the project's reader accepts: the recorder's custom_data (bag format, run id, ...).
    return dict(info(seed=3), **changes)


@pytest.fixture(scope='module')
def store():
    return curiosity_typestore()


@pytest.fixture(params=[True, False], ids=['frame-index', 'pose'])
def bag(request, store, tmp_path):
    return write_bag(tmp_path / 'run-1', store, _messages(frame_indices=request.param),
                     custom_data=_run_info())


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
    bag = write_bag(tmp_path / 'run-2', store, _messages(evaluation=False),
                    custom_data=_run_info())
    page, m = write_report(bag)
    assert 'No WAC evaluation in this bag' in page.read_text()
    assert m['wac_exact_accuracy'] is None if 'wac_exact_accuracy' in m else True


def test_comparison(store, tmp_path):
    entries = []
    for preset in ('experiment1', 'experiment2'):
        bag = write_bag(tmp_path / preset, store, _messages(),
                        custom_data=_run_info(preset=preset))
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
    with pytest.raises(BagError, match='metadata.yaml: is missing'):
        read_run(empty)
    (empty / 'metadata.yaml').write_text('not: [a bag')
    assert main([str(empty), str(tmp_path / 'missing')]) == 2
    err = capsys.readouterr().err
    assert 'is not rosbag2 metadata' in err and 'missing: is not a folder' in err
    assert 'Traceback' not in err


def test_a_bag_of_another_project_is_refused_by_name(store, tmp_path, capsys):
    # A plain rosbag2 folder with the same topics but no bag_format: RunBag's error, exit 2.
    other = write_bag(tmp_path / 'other', store, _messages(), custom_data={'preset': 'x'})
    with pytest.raises(BagError, match='not a Curious Cozmo run bag') as caught:
        write_report(other)
    assert str(other / 'metadata.yaml') in str(caught.value)
    assert not (other / 'report').exists()
    assert main([str(other)]) == 2
    err = capsys.readouterr().err
    assert err.startswith(f'report: {other / "metadata.yaml"}: not a Curious Cozmo run bag')
    assert 'Traceback' not in err


def test_a_bag_of_format_1_reads(store, tmp_path):
    old = _run_info()
    old[FORMAT_KEY] = f'{FORMAT_NAME}/1'
    del old['messages_version']                 # format 1 had none
    bag = write_bag(tmp_path / 'run-v1', store, _messages(), custom_data=old)
    run = read_run(bag)
    assert run.metadata['bag_format_version'] == 1 and run.metadata['messages_version'] == '1'
    assert [t.index for t in run.turns] == list(range(9))
    _, m = write_report(bag)
    assert m['turns'] == 9 and m['paired_turns'] == 8


def test_side_files_override_the_bag(store, tmp_path):
    bag = write_bag(tmp_path / 'run-3', store, _messages(), custom_data=_run_info())
    (bag / 'experiment.yaml').write_text('preset: baseline\nnotes: [from the runner]\n')
    page_path, _ = write_report(bag)
    assert json.loads((page_path.parent / 'metrics.json').read_text())['preset'] == 'baseline'
    assert '> **Note.** from the runner' in page_path.read_text()
    assert read_run(bag).topics['/curiosity/turn'] == ('curiosity_msgs/msg/Turn', 9)


def test_one_analysis_feeds_the_table_the_figures_and_the_page(bag, monkeypatch):
    calls, drawn, pages = [], [], []

    def counted(run, *args, **kwargs):
        calls.append(run)
        return analyse(run, *args, **kwargs)

    def page_spy(analysis, notes=()):
        pages.append(analysis)
        return page.run_page(analysis, notes)

    monkeypatch.setattr(cli, 'analyse', counted)
    monkeypatch.setattr(cli, 'run_page', page_spy)
    for name in ('grid_plot', 'polar_plot', 'progress_plot', 'object_share_plot'):
        def spy(analysis, path, _original=getattr(figures, name)):
            drawn.append(analysis)
            return _original(analysis, path)
        monkeypatch.setattr(cli, name, spy)
    _, metrics = write_report(bag)
    assert len(calls) == 1 and len(drawn) == 4 and len(pages) == 1
    analysis = pages[0]
    assert all(a is analysis for a in drawn) and analysis.metrics is metrics
    # What the figures draw is what the table counted.
    assert len(analysis.labelled) == metrics['paired_turns']
    assert np.mean(analysis.view_map[2] != NONE) == metrics['object_space_share']
    assert analysis.truth_share[-1] == pytest.approx(
        np.mean([analysis.labels[t.index] != NONE for t in analysis.labelled[-30:]]))


def test_the_figures_and_the_page_compute_nothing_of_their_own():
    # They draw a RunAnalysis: no reduction of metrics.py is reachable from them.
    for module in (figures, page):
        for name in ('leaves', 'motor_bounds', 'rolling_share', 'view_map', 'turn_labels',
                     'leaf_alignment', 'analyse', 'pair_truths'):
            assert not hasattr(module, name), f'{module.__name__} has {name}'


def _record(index, names, areas, frame):
    turn = TurnRecord(index=index, goal=(10.0 * index, 0.0), executed=(10.0 * index, 0.0),
                      goal_was_random=False, object_present=True, competence=0.5,
                      learning_progress=0.0, region_id=0, category_id=0, region_count=1,
                      frame_index=frame, capture_pose=None, times=(0.0, 0.0, 0.0), status=0,
                      stamp_s=float(index), log_time_s=float(index))
    truth = TruthRecord(frame_index=frame, object_names=names, visible_fractions=(1.0,) * 2,
                        image_area_fractions=areas, pose=(0.0, 0.0, 0.0), stamp_s=float(index),
                        log_time_s=float(index) - 0.1)
    return turn, truth


def test_the_object_in_view_is_the_shared_rule(tmp_path):
    # A tie goes to the name that sorts first, whatever the order of the message's lists; a
    # GroundTruth whose lists disagree labels nothing and is said on the page.
    records = [_record(0, ('zebra', 'apple'), (0.1, 0.1), 10),
               _record(1, ('zebra', 'apple'), (0.001, 0.0015), 11),
               _record(2, ('zebra', 'apple'), (0.3,), 12)]
    run = Run(path=tmp_path, turns=[t for t, _ in records], truths=[t for _, t in records])
    analysis = analyse(run)
    assert analysis.labels == {0: 'apple', 1: NONE}
    assert any('frame 12 (turn 2)' in note for note in analysis.notes)


def test_a_gap_in_the_turn_indices_is_said(store, tmp_path):
    # E.g. a bag reindexed after a 0-byte middle file: the page must not pass over the hole.
    messages = [m for m in _messages() if not (m[0] == '/curiosity/turn' and
                                               m[2]['index'] in (3, 4, 6))]
    page, m = write_report(write_bag(tmp_path / 'gap', store, messages,
                                     custom_data=_run_info()))
    assert m['turns'] == 6
    assert '3 turns are missing from the bag (indices 3-4, 6)' in page.read_text()
    assert 'missing from the bag' not in write_report(
        write_bag(tmp_path / 'whole', store, _messages(), custom_data=_run_info()))[0].read_text()


def test_the_report_names_restarts_failed_stretches_and_stalls_with_when():
    def turn(index, motion=0.05, status=0, message=''):
        record, _ = _record(index, ('cat',), (0.2,), index)
        record.times, record.status, record.status_message = (motion, 0.02, 0.01), status, message
        record.stamp_s = 100.0 + index
        return record

    timeout = 'the bridge did not accept the goal within 10 s (2 tries)'
    turns = [turn(i) for i in range(10)]
    turns += [turn(10, status=2, message=timeout), turn(11, status=2, message=timeout)]
    turns += [turn(12, message='the bridge restarted before this turn (a new /cozmo/pose '
                               'publisher; restart 1 of this run)'), turn(13, motion=6.5)]
    lines = interruptions(turns)
    assert lines[0] == 'The bridge restarted before turn 12 (12.0 s into the run).'
    assert lines[1] == (f'Turns 10-11 failed (10.0 s into the run): {timeout}. An outage of the '
                        'bridge or the link?')
    assert lines[2].startswith('A stall: turn 13 took 6.53 s') and lines[2].endswith(
        '(13.0 s into the run).'), lines[2]
    assert interruptions([turn(i) for i in range(20)]) == []
