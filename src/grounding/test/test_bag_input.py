# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A run's bag as wac's input, offline: the same evaluation as a grounder fed live; the commands.

The bags are written with rosbags (curiosity_bag.synthetic): turns, a tree snapshot, ground
truth, words and a recorded evaluation, as the recorder writes them; no ROS graph.
"""

import json

from curiosity_bag.errors import BagError
from curiosity_bag.synthetic import curiosity_typestore, info, stamp, write_bag
from grounding.bag_input import load_bag
from grounding.categories import category_rows, render_categories
from grounding.cli import categories_main, evaluate_main, offline_grounder, parse_sets
from grounding.grounder import Grounder, GroundingParameters
from grounding.lexicon import Lexicon
from grounding.options import from_evaluation, grounding_parameters
from grounding.report import render_markdown
from grounding.synthetic import synthetic_run
import numpy as np
import pytest

PARAMETERS = GroundingParameters(seed=5, negative_ratio=2.0, scale_features=True,
                                 negatives='all', confidence='normalised')


@pytest.fixture(scope='module')
def run():
    return synthetic_run(n_categories=5, per_category=12, dim=6, separation=4.0,
                         objects=('toy_cat', 'elephant', 'none'), impurity=0.1, seed=2)


def _bounds(regions):
    # Each region a slice of the rotation axis, so every leaf has bounds to show.
    out = {}
    for k, region in enumerate(regions):
        out[region['id']] = ([-180.0 + k, -80.0], [-170.0 + k, 80.0])
    return out


def _live(run, parameters):
    """Return a grounder fed as the wac node feeds it from the topics (turns, truth, tree)."""
    grounder = Grounder(parameters)
    for x, turn in zip(run['X'], run['turns']):
        grounder.add_turn(int(turn), np.float32(x), run['frames'][turn])
    for turn, name in zip(run['turns'], run['objects']):
        names = [] if name == 'none' else [name]
        grounder.add_ground_truth(run['frames'][turn], names, [0.3] * len(names))
    grounder.set_tree(run['regions'], turn_index=len(run['turns']) - 1)
    return grounder


def _bag(tmp_path, run, evaluation=None, lexicon=None, failed=(7,), name='run'):
    messages = []
    order = sorted(range(len(run['turns'])), key=lambda i: run['turns'][i])
    for i in order:
        turn = int(run['turns'][i])
        t = 1.0 + 0.1 * turn
        name_in_view = run['objects'][i]
        names = [] if name_in_view == 'none' else [name_in_view]
        messages.append(('/cozmo/ground_truth', t, {
            'header': stamp(t), 'frame_index': run['frames'][turn], 'object_names': names,
            'image_area_fractions': [0.3] * len(names), 'visible_fractions': [1.0] * len(names)}))
        messages.append(('/curiosity/turn', t + 0.01, {
            'header': stamp(t), 'index': turn, 'frame_index': run['frames'][turn],
            'observed_vector': np.float32(run['X'][i]), 'status': 0}))
    for turn in failed:                  # a failed turn: never an exemplar
        messages.append(('/curiosity/turn', 0.5, {
            'header': stamp(0.5), 'index': 1000 + turn, 'status': 2,
            'status_message': 'time-out'}))
    bounds = _bounds(run['regions'])
    regions = [dict(region, lower_bounds=bounds[region['id']][0],
                    upper_bounds=bounds[region['id']][1],
                    point_count=len(region['point_turn_indices']))
               for region in run['regions']]
    last = len(run['turns']) - 1
    messages.append(('/curiosity/interest_tree', 1.0 + 0.1 * last + 0.02, {
        'header': stamp(1.0), 'turn_index': last, 'axis_names': ['rotation_deg', 'distance_mm'],
        'regions': regions}))
    if lexicon is not None:
        messages.append(('/grounding/lexicon', 20.0, lexicon.to_dict()))
    if evaluation is not None:
        messages.append(('/grounding/evaluation', 21.0, evaluation))
    return write_bag(tmp_path / name, curiosity_typestore(), messages, custom_data=info())


def test_a_bag_gives_the_evaluation_of_a_grounder_fed_live(tmp_path, run):
    live = _live(run, PARAMETERS).evaluate()
    bag = _bag(tmp_path, run)
    grounder = Grounder(PARAMETERS)
    loaded = load_bag(bag, grounder)
    assert (loaded.turns, loaded.turns_ignored, loaded.ground_truths) == (60, 1, 60)
    assert loaded.tree_turn == 59 and loaded.categories == 5
    offline = grounder.evaluate()
    assert offline.to_dict() == live.to_dict()
    assert offline.missing_exemplars == 0 and offline.exemplars_without_ground_truth == 0
    assert render_markdown(offline) == render_markdown(live)


def test_the_recorded_evaluation_gives_its_parameters(tmp_path, run):
    recorded = _live(run, PARAMETERS).evaluate().to_dict()
    values = from_evaluation(json.loads(json.dumps(recorded)))
    assert grounding_parameters(values) == PARAMETERS
    bag = _bag(tmp_path, run, evaluation=recorded)
    grounder, loaded, sources = offline_grounder(bag)
    assert grounder.parameters == PARAMETERS and sources['seed'] == 'recorded'
    assert grounder.evaluate().to_dict() == recorded
    grounder, _, sources = offline_grounder(bag, parse_sets(['seed=9', 'C=1e-2']))
    assert grounder.parameters.seed == 9 and grounder.parameters.C == 0.01
    assert sources['seed'] == '--set' and sources['negatives'] == 'recorded'
    grounder, _, sources = offline_grounder(bag, recorded_parameters=False)
    assert grounder.parameters == GroundingParameters() and not sources


def test_evaluate_prints_the_markdown_of_the_bag(tmp_path, run, capsys):
    recorded = _live(run, PARAMETERS).evaluate()
    bag = _bag(tmp_path, run, evaluation=recorded.to_dict())
    assert evaluate_main([str(bag)]) == 0
    out, err = capsys.readouterr()
    assert out == render_markdown(recorded)
    assert '\\n' not in out and out.count('\n') > 30
    assert '60 turns (1 failed or empty), 60 ground truths, the tree at turn 59' in err
    assert ("WAC parameters (the run's recorded evaluation's): negative_ratio 2.0, "
            'min_exemplars 2, test_fraction 0.2, seed 5, C 1.0, scale_features True') in err
    assert evaluate_main([str(bag), '--json']) == 0
    data = json.loads(capsys.readouterr().out)
    assert data['exact_accuracy'] == recorded.exact_accuracy
    assert data['markdown'] == render_markdown(recorded)


@pytest.mark.parametrize('argv, message', [
    (['--set', 'seed=-1'], "parameter 'seed' is -1; expected a value in [0, 2147483647]"),
    (['--set', 'negatives=near'], "parameter 'negatives': negatives must be one of"),
    (['--set', 'bogus=1'], "unknown WAC parameter 'bogus'"),
    (['--set', 'seed'], 'expected NAME=VALUE'),
])
def test_evaluate_refuses_a_bad_setting_naming_it(tmp_path, run, capsys, argv, message):
    bag = _bag(tmp_path, run)
    assert evaluate_main([str(bag), *argv]) == 2
    err = capsys.readouterr().err
    assert message in err and 'Traceback' not in err


def test_evaluate_of_a_folder_that_is_no_bag_says_so(tmp_path, capsys):
    assert evaluate_main([str(tmp_path)]) == 2
    assert f'{tmp_path}/metadata.yaml: is missing' in capsys.readouterr().err
    assert evaluate_main([str(tmp_path / 'nowhere')]) == 2
    assert 'is not a folder' in capsys.readouterr().err


def test_live_only_options_need_a_bag(capsys):
    assert evaluate_main(['--json']) == 2
    assert 'need a BAG' in capsys.readouterr().err


def test_categories_list_ids_regions_objects_and_words(tmp_path, run, capsys):
    # Leaves 4-8 (node 3 split into 7 and 8): 'thing' labels inner node 3, whose leaves answer
    # with it.
    lexicon = Lexicon({4: 'kitty', 3: 'thing'})
    bag = _bag(tmp_path, run, lexicon=lexicon)
    grounder = Grounder()
    load_bag(bag, grounder)
    grounder.lexicon = lexicon
    rows = category_rows(grounder)
    assert [r['category_id'] for r in rows] == [4, 5, 6, 7, 8]
    by_id = {r['category_id']: r for r in rows}
    assert by_id[4]['word'] == 'kitty' and not by_id[4]['inherited']
    assert by_id[7]['word'] == by_id[8]['word'] == 'thing' and by_id[7]['inherited']
    assert by_id[5]['word'] == ''
    assert by_id[4]['lower'] == (-176.0, -80.0) and by_id[4]['exemplars'] == 12
    truth = [run['objects'][i] for i in range(60) if run['y'][i] == 4]
    share = max(truth.count(o) for o in set(truth)) / len(truth)
    assert by_id[4]['object_share'] == pytest.approx(share)
    text = render_categories(rows, 59)
    assert text.startswith('# 5 categories at turn 59\n')
    assert '| 4 | kitty | -176.0 .. -166.0 | -80 .. 80 | 12 |' in text
    assert '| 7 | (thing) |' in text and '| 5 |  |' in text
    assert categories_main([str(bag)]) == 0
    out = capsys.readouterr().out
    assert out.startswith('# 5 categories at turn 59 (run run)\n')
    assert out.split('\n', 1)[1] == text.split('\n', 1)[1]          # the recorded words too


def test_a_tree_that_is_no_tree_is_refused_naming_the_bag(tmp_path, run):
    broken = dict(run, regions=[dict(r, parent_id=99) if r['id'] == 4 else r
                                for r in run['regions']])
    bag = _bag(tmp_path, broken)
    with pytest.raises(ValueError, match='the interest tree at turn 59 is not a tree'):
        load_bag(bag, Grounder())
    with pytest.raises(BagError):
        load_bag(tmp_path / 'nowhere', Grounder())
