# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The paper's evaluation, the ground-truth metrics, baselines and the Markdown report."""

import json

from curiosity_common.ground_truth import NONE, object_in_view
from grounding.category_tree import CategoryTree
from grounding.evaluation import evaluate, held_out_count, majority_objects
from grounding.report import render_markdown
from grounding.synthetic import synthetic_run
import numpy as np
import pytest


def _evaluate(run, **kwargs):
    tree = CategoryTree(run['regions'])
    return evaluate(run['X'], run['y'], run['turns'], run['objects'],
                    tree.all_neighbour_rings(), **kwargs)


@pytest.fixture(scope='module')
def separable():
    return synthetic_run(n_categories=8, per_category=20, dim=12, separation=4.0, seed=2)


def test_separable_categories_give_accuracy_near_one(separable):
    result = _evaluate(separable, seed=0, negative_ratio=10.0)
    assert result.exact_accuracy >= 0.95
    assert result.paper_exact_hits >= 7 and len(result.paper_table) == 8
    assert result.purity == 1.0
    assert result.random_baseline == pytest.approx(1 / 8)
    assert result.shuffled_exact_accuracy < 0.3


def test_shuffled_labels_give_near_chance(separable):
    y = np.random.default_rng(5).permutation(separable['y'])
    # Labels shuffled across exemplars: categories no longer mean anything.
    result = evaluate(separable['X'], y, separable['turns'], seed=0, negative_ratio=10.0)
    assert result.random_baseline == pytest.approx(1 / 8)
    assert result.exact_accuracy < 0.3
    assert abs(result.exact_accuracy - result.shuffled_exact_accuracy) < 0.2


def test_the_same_seed_gives_the_same_evaluation(separable):
    first = _evaluate(separable, seed=11, negative_ratio=1.5)
    again = _evaluate(separable, seed=11, negative_ratio=1.5)
    other = _evaluate(separable, seed=12, negative_ratio=1.5)
    assert first.to_dict() == again.to_dict()
    assert render_markdown(first) == render_markdown(again)
    assert [p.turn_index for p in first.predictions] != [p.turn_index for p in other.predictions]


def test_the_split_holds_out_a_fifth_of_every_category(separable):
    result = _evaluate(separable, seed=0)
    for category in result.categories:
        assert (category.exemplars, category.train, category.test) == (20, 16, 4)
    held = {p.turn_index for p in result.predictions}
    assert len(held) == 32


@pytest.mark.parametrize('n,expected', [(0, 0), (1, 0), (2, 1), (5, 1), (8, 2), (10, 2),
                                        (18, 4), (30, 6)])
def test_held_out_count(n, expected):
    assert held_out_count(n, 0.2) == expected


def test_same_object_counts_a_similar_category_as_correct():
    # Categories of one object share most of their centre: WAC confuses them, not the objects.
    run = synthetic_run(n_categories=6, per_category=20, dim=12, separation=4.0,
                        object_share=0.9, objects=('cat', 'elephant'), seed=3)
    result = _evaluate(run, seed=0)
    assert result.same_object_accuracy > result.exact_accuracy
    assert result.same_object_accuracy >= 0.9
    assert result.shuffled_same_object_accuracy == pytest.approx(0.5, abs=0.15)
    for row in result.predictions:
        assert row.actual_object == ('cat' if row.actual in (5, 7, 9) else 'elephant')


def test_purity_and_majority_from_ground_truth():
    y = np.array([1, 1, 1, 1, 2, 2, 3])
    objects = ['cat', 'cat', 'none', None, 'elephant', 'cat', None]
    majority, purity = majority_objects(y, objects)
    assert majority == {1: 'cat', 2: 'cat'}              # a tie goes to the first name
    assert purity == {1: pytest.approx(2 / 3), 2: 0.5}
    X = np.eye(7)
    result = evaluate(X, y, objects=objects, seed=0, min_exemplars=1)
    assert result.purity == pytest.approx(3 / 5)
    assert result.exemplars_without_ground_truth == 2


def test_without_ground_truth_the_truth_metrics_are_absent(separable):
    result = evaluate(separable['X'], separable['y'], seed=0)
    assert result.same_object_accuracy is None and result.purity is None
    text = render_markdown(result)
    assert '| same-object accuracy (all held-out) | n/a |' in text


def test_a_category_too_small_to_train_is_listed_as_skipped():
    X = np.vstack([np.zeros((10, 2)), np.ones((10, 2)), [[5.0, 5.0], [5.1, 5.0]]])
    y = [0] * 10 + [1] * 10 + [2, 2]
    result = evaluate(X, y, seed=0, min_exemplars=2)
    assert result.evaluated_categories == [0, 1]
    assert 'fewer than min_exemplars' in result.skipped[2]
    assert {p.actual for p in result.predictions} == {0, 1}


def test_the_report_holds_the_paper_table_and_the_metrics(separable):
    result = _evaluate(separable, seed=0)
    result.turn_index = 159
    text = render_markdown(result)
    assert text.startswith('# WAC evaluation at turn 159\n')
    assert '| actual category | predicted category | confidence |' in text
    assert '| random baseline (1 / categories evaluated) | 1/8 = 12.5 % |' in text
    assert '| exemplars per category (min / mean / max) | 20 / 20.00 / 20 |' in text
    paper_rows = text.split('## Paper table')[1].split('## Categories')[0]
    assert paper_rows.count('\n| ') == 1 + 8
    data = json.loads(json.dumps(result.to_dict()))
    assert data['exemplars_per_category'] == {'min': 20, 'mean': 20.0, 'max': 20}
    assert len(data['paper_table']) == 8 and data['evaluated_categories'] == data[
        'evaluated_categories']


@pytest.mark.parametrize('names,areas,expected', [
    (['cat', 'elephant'], [0.1, 0.3], 'elephant'),
    (['cat'], [0.0], NONE),
    ([], [], NONE),
    (['elephant', 'cat'], [0.2, 0.2], 'cat'),
])
def test_object_in_view_is_the_largest_on_screen(names, areas, expected):
    assert object_in_view(names, areas) == expected


def test_object_in_view_refuses_lists_of_different_lengths():
    with pytest.raises(ValueError, match='2 object names but 1 image-area'):
        object_in_view(['a', 'b'], [0.5])
