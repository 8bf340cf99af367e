# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""WAC: separable categories are learnt, negatives come from neighbours and never positives."""

import math

from grounding.category_tree import CategoryTree
from grounding.synthetic import synthetic_run
from grounding.wac import NotTrainedError, WordsAsClassifiers
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


@pytest.fixture(scope='module')
def run():
    return synthetic_run(n_categories=8, per_category=20, dim=12, separation=4.0, seed=1)


def test_separable_categories_are_predicted_from_their_own_exemplars(run):
    tree = CategoryTree(run['regions'])
    # Negatives from the whole tree: every classifier has seen every other category.
    model = WordsAsClassifiers(negative_ratio=10.0, random_state=0)
    model.fit(run['X'], run['y'], tree.all_neighbour_rings())
    assert list(model.classes_) == tree.category_ids
    predicted, confidence = model.predict_with_confidence(run['X'])
    assert np.mean(predicted == run['y']) > 0.97
    assert np.all((confidence > 0) & (confidence <= 1))


def test_negatives_fill_the_nearest_ring_first(run):
    tree = CategoryTree(run['regions'])
    rings = tree.all_neighbour_rings()
    model = WordsAsClassifiers(negative_ratio=1.0, random_state=0)
    model.fit(run['X'], run['y'], rings)
    for category in model.classes_:
        negatives = model.negatives_[category]
        assert len(negatives) == 20        # ceil(1.0 * 20) wanted, the sibling leaf has 20
        assert set(run['y'][negatives]) == set(rings[category][0])


def test_a_ratio_past_the_near_rings_widens_to_the_next(run):
    tree = CategoryTree(run['regions'])
    rings = tree.all_neighbour_rings()
    model = WordsAsClassifiers(negative_ratio=1.5, random_state=0)
    model.fit(run['X'], run['y'], rings)
    for category in model.classes_:
        drawn = run['y'][model.negatives_[category]]
        assert len(drawn) == 30
        assert np.sum(np.isin(drawn, rings[category][0])) == 20      # the first ring whole
        assert set(drawn) - set(rings[category][0]) <= set(rings[category][1])


@settings(max_examples=40, deadline=None)
@given(st.lists(st.integers(0, 5), min_size=2, max_size=60), st.floats(0.2, 4.0),
       st.integers(0, 2**31 - 1))
def test_neighbour_sampling_never_draws_a_positive(labels, ratio, seed):
    y = np.array(labels)
    X = np.random.default_rng(seed).normal(size=(len(y), 3))
    # Rings over categories 0..5 as in a balanced tree, with a category outside it too.
    rings = {c: [[c ^ 1], [c ^ 2, c ^ 3]] for c in range(4)}
    model = WordsAsClassifiers(negative_ratio=ratio, min_exemplars=1, random_state=seed)
    model.fit(X, y, rings)
    for category, negatives in model.negatives_.items():
        assert not np.any(y[negatives] == category)
        assert len(set(negatives.tolist())) == len(negatives)       # no exemplar twice
        n_pos = int(np.sum(y == category))
        assert len(negatives) == min(math.ceil(ratio * n_pos), int(np.sum(y != category)))


def test_too_few_exemplars_or_no_other_category_gives_no_classifier():
    X = np.array([[0.0], [0.1], [5.0], [5.1], [5.2]])
    model = WordsAsClassifiers(min_exemplars=3).fit(X, [0, 0, 1, 1, 1])
    assert list(model.classes_) == [1]
    assert 'fewer than min_exemplars 3' in model.skipped_[0]
    model = WordsAsClassifiers().fit(X, [4] * 5)
    assert list(model.classes_) == [] and 'no exemplar of another category' in model.skipped_[4]
    with pytest.raises(NotTrainedError, match='no category classifier is trained'):
        model.predict(X)


def test_ranking_scores_every_category_most_confident_first(run):
    model = WordsAsClassifiers(random_state=0).fit(run['X'], run['y'])
    proba = model.predict_proba(run['X'][:5])
    assert proba.shape == (5, 8)
    ids, probs = model.rank(run['X'][0])
    assert sorted(ids) == sorted(model.classes_)
    assert list(probs) == sorted(probs, reverse=True)
    assert ids[0] == model.predict(run['X'][0])[0]


def test_malformed_vectors_are_refused_with_their_fault(run):
    model = WordsAsClassifiers(random_state=0).fit(run['X'], run['y'])
    with pytest.raises(ValueError,
                       match='vectors of 3 values; the classifiers were trained on 12'):
        model.predict([0.0, 1.0, 2.0])
    with pytest.raises(ValueError, match='NaN or infinite'):
        model.predict([np.nan] * 12)
    with pytest.raises(ValueError, match='5 exemplars but 4 labels'):
        WordsAsClassifiers().fit(np.zeros((5, 2)), [0, 0, 1, 1])
    with pytest.raises(ValueError, match='negative_ratio must be > 0'):
        WordsAsClassifiers(negative_ratio=0).fit(np.zeros((4, 2)), [0, 0, 1, 1])


def test_same_random_state_gives_the_same_classifiers(run):
    tree = CategoryTree(run['regions'])
    fits = [WordsAsClassifiers(negative_ratio=1.5, random_state=s).fit(
        run['X'], run['y'], tree.all_neighbour_rings()) for s in (3, 3, 4)]
    assert all(np.array_equal(fits[0].negatives_[c], fits[1].negatives_[c])
               for c in fits[0].classes_)
    assert np.array_equal(fits[0].predict_proba(run['X']), fits[1].predict_proba(run['X']))
    assert any(not np.array_equal(fits[0].negatives_[c], fits[2].negatives_[c])
               for c in fits[0].classes_)
