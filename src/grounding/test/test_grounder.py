# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The grounder's state: exemplars from turns, lazy retraining, refusals that change nothing."""

from grounding.category_tree import CategoryTreeError
from grounding.grounder import Grounder, GroundingParameters
from grounding.lexicon import Lexicon, LexiconError
from grounding.synthetic import chain_regions, synthetic_run
from grounding.wac import NotTrainedError
import numpy as np
import pytest


@pytest.fixture
def run():
    return synthetic_run(n_categories=4, per_category=15, dim=8, separation=4.0,
                         objects=('cat', 'elephant'), seed=4)


def fed(run, parameters=None):
    grounder = Grounder(parameters or GroundingParameters(negative_ratio=3.0))
    for x, turn in zip(run['X'], run['turns']):
        grounder.add_turn(turn, x, run['frames'][turn])
    for turn, name in zip(run['turns'], run['objects']):
        grounder.add_ground_truth(run['frames'][turn], [name, 'wall'], [0.4, 0.1])
    grounder.set_tree(run['regions'], turn_index=len(run['turns']) - 1)
    return grounder


def test_classify_answers_with_the_category_its_word_and_the_ranking(run):
    grounder = fed(run)
    grounder.lexicon.attach('kitty', 3, grounder.categories)
    x = run['X'][list(run['y']).index(3)]
    answer = grounder.classify(x)
    assert answer.category_id == 3 and answer.word == 'kitty'
    assert answer.ranked_category_ids[0] == 3
    assert sorted(answer.ranked_category_ids) == [3, 4, 5, 6]
    assert answer.confidence == answer.ranked_confidences[0] > 0.5


def test_retraining_is_lazy_and_follows_splits(run):
    grounder = fed(run)
    assert grounder.retrain_count == 0
    grounder.classify(run['X'][0])
    grounder.classify(run['X'][1])
    assert grounder.retrain_count == 1
    # Category 3 splits into 7 and 8: the next request retrains over five categories.
    regions = [dict(r) for r in run['regions']]
    turns = regions[3]['point_turn_indices']
    regions[3].update(is_leaf=False, category_id=-1, lower_child_id=7, upper_child_id=8)
    regions += [{'id': 7, 'parent_id': 3, 'is_leaf': True, 'category_id': 7,
                 'point_turn_indices': turns[:8]},
                {'id': 8, 'parent_id': 3, 'is_leaf': True, 'category_id': 8,
                 'point_turn_indices': turns[8:]}]
    grounder.set_tree(regions, turn_index=99)
    assert grounder.categories == [4, 5, 6, 7, 8]
    answer = grounder.classify(run['X'][0])
    assert grounder.retrain_count == 2 and sorted(answer.ranked_category_ids) == [4, 5, 6, 7, 8]


def test_label_by_observation_uses_the_category_it_is_classified_in(run):
    grounder = fed(run)
    x = run['X'][list(run['y']).index(5)]
    assert grounder.label('elephant', -1, x) == (5, 'elephant')
    assert grounder.lexicon.words == {5: 'elephant'}


@pytest.mark.parametrize('word,category,vector,error,reason', [
    ('', 4, None, LexiconError, 'word is empty'),
    ('x' * 65, 4, None, LexiconError, 'at most 64'),
    ('a\tb', 4, None, LexiconError, 'non-printable'),
    ('cat', 42, None, LexiconError, r'unknown category id 42; the categories now are \[3, 4'),
    ('cat', -1, [1.0, 2.0], ValueError, 'vectors of 2 values; the classifiers were trained on 8'),
    ('cat', -1, [], ValueError, 'observation has no sensory_vector'),
    ('cat', -1, [float('nan')] * 8, ValueError, 'NaN'),
])
def test_bad_label_requests_change_nothing(run, word, category, vector, error, reason):
    grounder = fed(run)
    grounder.lexicon.attach('cat', 3, grounder.categories)
    with pytest.raises(error, match=reason):
        grounder.label(word, category, vector)
    assert grounder.lexicon.words == {3: 'cat'}


def test_refusals_before_training_and_for_bad_vectors(run):
    grounder = Grounder()
    with pytest.raises(NotTrainedError, match=r'categories \[\]'):
        grounder.classify([0.0, 1.0])
    grounder.set_tree([{'id': 0, 'parent_id': -1, 'is_leaf': True, 'category_id': 0,
                        'point_turn_indices': [0, 1]}])
    grounder.add_turn(0, [0.0, 1.0])
    grounder.add_turn(1, [0.5, 1.0])
    with pytest.raises(NotTrainedError, match='another category to contrast'):
        grounder.classify([0.0, 1.0])
    grounder.add_turn(2, [0.2, 1.0])            # the third turn of length 2 fixes it
    with pytest.raises(ValueError, match="turn 3: vectors of 3 values; the run's vectors "
                                         'have 2'):
        grounder.add_turn(3, [0.0, 1.0, 2.0])
    with pytest.raises(CategoryTreeError):
        grounder.set_tree([])
    assert grounder.categories == [0]          # the refused snapshot changed nothing
    X, y, turns, objects = grounder.dataset()
    assert y.tolist() == [0, 0] and objects is None


def test_evaluate_reads_exemplars_from_the_tree_and_objects_from_the_frames(run):
    grounder = fed(run, GroundingParameters(negative_ratio=3.0, seed=7))
    result = grounder.evaluate()
    assert result.turn_index == 59 and len(result.categories) == 4
    assert {c.object for c in result.categories} == {'cat', 'elephant'}
    assert result.purity == 1.0 and result.exact_accuracy > 0.9
    assert grounder.evaluate().to_dict() == result.to_dict()


def test_turns_missing_from_the_tree_points_are_counted(run):
    grounder = Grounder()
    grounder.set_tree(run['regions'])
    assert grounder.missing_exemplars() == 60
    with pytest.raises(ValueError, match='no exemplars to evaluate'):
        grounder.evaluate()
    grounder.lexicon = Lexicon({3: 'cat'})
    assert len(grounder.lexicon) == 1
    assert np.array_equal(grounder.dataset()[1], np.zeros(0, int))


def test_the_evaluation_counts_tree_points_whose_turn_never_arrived(run):
    grounder = Grounder()
    for x, turn in list(zip(run['X'], run['turns']))[:40]:
        grounder.add_turn(turn, x)
    grounder.set_tree(run['regions'])
    result = grounder.evaluate()
    assert result.missing_exemplars == 20
    assert sum(c.exemplars for c in result.categories) == 40


def test_a_stray_first_turn_does_not_fix_the_vector_length(run):
    grounder = Grounder(GroundingParameters(negative_ratio=3.0))
    assert grounder.add_turn(500, [1.0, 2.0, 3.0], 7) == []      # provisional, kept
    notes = []
    for x, turn in zip(run['X'], run['turns']):
        notes += grounder.add_turn(turn, x, run['frames'][turn])
    assert grounder.vector_length == 8 and grounder.turns_dropped == 1
    assert len(notes) == 1 and 'fixed at 8' in notes[0] and 'turns 500' in notes[0]
    with pytest.raises(ValueError, match="turn 501: vectors of 3 values; the run's vectors "
                                         'have 8'):
        grounder.add_turn(501, [1.0, 2.0, 3.0])
    grounder.set_tree(run['regions'], turn_index=59)
    assert grounder.classify(run['X'][0]).category_id == run['y'][0]
    assert grounder.missing_exemplars() == 0


def test_before_the_length_is_fixed_the_most_common_length_is_used(run):
    grounder = Grounder()
    grounder.add_turn(100, [1.0, 2.0, 3.0])
    grounder.add_turn(0, run['X'][0])
    assert grounder.current_vector_length() == 3            # a tie: the first seen
    grounder.add_turn(1, run['X'][1])
    assert grounder.current_vector_length() == 8 and grounder.vector_length is None
    grounder.set_tree(run['regions'])
    X, y, turns, _ = grounder.dataset()
    assert X.shape == (2, 8) and sorted(turns.tolist()) == [0, 1]


def test_a_turn_index_arriving_twice_keeps_the_first(run):
    grounder = fed(run)
    turn = int(run['turns'][5])
    x, frame = run['X'][5], run['frames'][turn]
    before = grounder.dataset()[0].copy()
    assert grounder.add_turn(turn, np.array(x, dtype=float), frame) == []    # a re-delivery
    assert grounder.redeliveries == 1
    with pytest.raises(ValueError, match=rf'turn {turn} arrived twice with a different '
                                         'vector; the first one is kept'):
        grounder.add_turn(turn, x + 1.0, frame)
    with pytest.raises(ValueError, match='different frame'):
        grounder.add_turn(turn, x, frame + 1)
    assert np.array_equal(grounder.dataset()[0], before)


def test_a_refused_tree_keeps_the_previous_one(run):
    grounder = fed(run)
    regions = [dict(r) for r in run['regions']]
    regions[4]['point_turn_indices'] = regions[4]['point_turn_indices'] + [
        regions[3]['point_turn_indices'][0]]
    with pytest.raises(CategoryTreeError, match='is a point of two leaves'):
        grounder.set_tree(regions, turn_index=70)
    assert grounder.tree.turn_index == 59 and grounder.categories == [3, 4, 5, 6]


def test_the_rings_are_computed_once_per_tree():
    regions = chain_regions(60, per_leaf=4)
    grounder = Grounder(GroundingParameters(negative_ratio=1.0))
    rng = np.random.default_rng(0)
    centres = rng.normal(0.0, 4.0, (60, 4))
    for turn in range(240):
        grounder.add_turn(turn, centres[turn // 4] + rng.normal(0.0, 1.0, 4), turn)
    grounder.set_tree(regions, turn_index=239)
    calls = {'rings': 0}
    rings = grounder.tree.neighbour_rings

    def counted(category):
        calls['rings'] += 1
        return rings(category)

    grounder.tree.neighbour_rings = counted
    model = grounder.model()
    grounder.evaluate()
    grounder.model()
    assert len(model.classes_) == 60
    assert calls['rings'] == 60                 # once per category, for training and evaluation
