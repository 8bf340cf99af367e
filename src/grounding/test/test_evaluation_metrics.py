# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The evaluation's figures past the paper: intervals, calibration, coverage, confusion."""

import json
import math

from curiosity_common.calibration import ece_if_calibrated
from curiosity_common.ground_truth import NONE
from grounding.category_tree import CategoryTree
from grounding.evaluation import (accuracy_at_coverage, auroc, confusion, evaluate,
                                  expected_calibration_error, reliability_bins, wilson_interval)
from grounding.grounder import Grounder, GroundingParameters
from grounding.report import render_markdown
from grounding.synthetic import synthetic_run
import numpy as np
import pytest


def test_wilson_interval_of_8_in_10():
    z = 1.959963984540054
    n, p = 10, 0.8
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / (1 + z * z / n)
    low, high = wilson_interval(8, 10)
    assert low == pytest.approx(centre - half) and high == pytest.approx(centre + half)
    assert wilson_interval(0, 0) is None
    assert wilson_interval(0, 5)[0] == pytest.approx(0.0, abs=1e-12)


def test_ece_and_reliability_of_a_hand_made_set():
    confidence = [0.95, 0.95, 0.15, 0.55, 1.0]
    right = [1, 0, 0, 1, 1]
    # Bins: [0.9, 1.0] holds 0.95, 0.95, 1.0 (mean 0.9667, accuracy 2/3); [0.1, 0.2) 0.15
    # (accuracy 0); [0.5, 0.6) 0.55 (accuracy 1).
    expected = 3 / 5 * abs(2 / 3 - 2.9 / 3) + 1 / 5 * 0.15 + 1 / 5 * 0.45
    assert expected_calibration_error(confidence, right) == pytest.approx(expected)
    bins = reliability_bins(confidence, right)
    assert [b['count'] for b in bins] == [0, 1, 0, 0, 0, 1, 0, 0, 0, 3]
    assert bins[9] == {'low': 0.9, 'high': 1.0, 'count': 3,
                       'mean_confidence': pytest.approx(2.9 / 3),
                       'accuracy': pytest.approx(2 / 3)}
    assert bins[0]['mean_confidence'] is None and bins[0]['accuracy'] is None
    assert expected_calibration_error([], []) is None


def test_auroc_of_a_hand_made_set():
    # Right ones at 0.9 and 0.7, wrong ones at 0.8 and 0.6: 3 of the 4 pairs are ordered.
    assert auroc([0.9, 0.8, 0.7, 0.6], [1, 0, 1, 0]) == pytest.approx(0.75)
    assert auroc([0.5, 0.5], [1, 0]) == pytest.approx(0.5)
    assert auroc([0.9, 0.8], [1, 1]) is None and auroc([], []) is None


def test_accuracy_at_80_coverage_and_its_ties():
    confidence = np.linspace(1.0, 0.1, 10)
    right = [1, 1, 1, 0, 1, 1, 0, 1, 0, 0]
    assert accuracy_at_coverage(confidence, right) == pytest.approx(6 / 8)
    # Four tied at the cut: 3 places left among them, their accuracy 1/4 -> 1 + 0.75 of 4.
    assert accuracy_at_coverage([0.9, 0.5, 0.5, 0.5, 0.5], [1, 1, 0, 0, 0]) == pytest.approx(
        1.75 / 4)
    # One constant confidence: the overall accuracy, whatever the order.
    assert accuracy_at_coverage([0.7] * 5, [1, 0, 0, 1, 0]) == pytest.approx(0.4)
    assert accuracy_at_coverage([], []) is None


def test_confusion_matrix_counts_actual_against_predicted():
    data = confusion([1, 1, 2, 3], [1, 2, 2, 1], [1, 2, 3])
    assert data == {'labels': [1, 2, 3], 'matrix': [[1, 1, 0], [0, 1, 0], [1, 0, 0]]}
    assert confusion([], [], [4]) == {'labels': [4], 'matrix': [[0]]}


def _nothing_seen_run():
    # Three separable categories: 1 shows a cat (8 of 12, the rest 'none'), 2 nothing, 3 an
    # elephant. WAC predicts every held-out exemplar's own category.
    rng = np.random.default_rng(0)
    X = np.vstack([rng.normal(c * 10.0, 0.3, (12, 4)) for c in range(3)])
    y = np.repeat([1, 2, 3], 12)
    objects = ['cat'] * 8 + [NONE] * 4 + [NONE] * 12 + ['elephant'] * 12
    return X, y, objects


def test_nothing_seen_share_counts_none_exemplars_sent_to_object_categories():
    X, y, objects = _nothing_seen_run()
    result = evaluate(X, y, objects=objects, seed=3, negative_ratio=3.0)
    assert all(p.actual == p.predicted for p in result.predictions)
    nothing = [p for p in result.predictions if p.exemplar_object == NONE]
    in_cat = sum(p.actual == 1 for p in nothing)
    assert result.nothing_seen_to_object_count == [in_cat, len(nothing)]
    assert len(nothing) >= 2            # category 2's 2 held-out exemplars at least
    assert result.nothing_seen_to_object == pytest.approx(in_cat / len(nothing))
    assert result.object_confusion['labels'] == ['cat', 'elephant', NONE]
    matrix = np.array(result.object_confusion['matrix'])
    assert np.array_equal(matrix, np.diag(np.diag(matrix))) and matrix.sum() == 6
    assert result.confusion == {'labels': [1, 2, 3],
                                'matrix': [[2, 0, 0], [0, 2, 0], [0, 0, 2]]}


def test_without_ground_truth_the_object_figures_are_absent():
    X, y, _ = _nothing_seen_run()
    result = evaluate(X, y, seed=0)
    assert result.nothing_seen_to_object is None and result.object_confusion is None
    assert result.same_object_accuracy_ci is None
    assert result.exact_accuracy_ci == wilson_interval(6, 6)


def test_the_new_figures_are_in_the_dict_and_the_report():
    run = synthetic_run(n_categories=4, per_category=15, dim=8, separation=1.0, seed=4)
    tree = CategoryTree(run['regions'])
    result = evaluate(run['X'], run['y'], run['turns'], run['objects'],
                      tree.all_neighbour_rings(), seed=0, confidence='normalised',
                      negatives='all')
    data = json.loads(json.dumps(result.to_dict()))
    k = sum(p.actual == p.predicted for p in result.predictions)
    assert data['exact_accuracy_ci'] == wilson_interval(k, len(result.predictions))
    for name in ('same_object_accuracy_ci', 'expected_calibration_error', 'reliability',
                 'auroc_right_vs_wrong', 'accuracy_at_80_coverage', 'nothing_seen_to_object',
                 'nothing_seen_to_object_count', 'confusion', 'object_confusion'):
        assert name in data
    assert data['options']['confidence'] == 'normalised'
    assert data['options']['negatives'] == 'all'
    assert len(data['reliability']) == 10
    assert data['ece_if_calibrated'] == pytest.approx(
        ece_if_calibrated([p.confidence for p in result.predictions]))
    text = render_markdown(result)
    assert '| the same, of a perfectly calibrated confidence (its floor at this n) |' in text
    assert 'confidence normalised' in text and 'negatives all' in text
    low, high = data['exact_accuracy_ci']
    assert (f'| exact accuracy, 95 % Wilson interval | {100 * result.exact_accuracy:.1f} % '
            f'[{100 * low:.1f}, {100 * high:.1f}] |') in text
    assert '| expected calibration error (10 bins) |' in text
    assert '## Confusion (categories)' in text and '## Confusion (majority objects)' in text
    assert '## Reliability' in text


def test_the_grounder_passes_its_options_and_retrains_when_they_change():
    run = synthetic_run(n_categories=4, per_category=10, dim=6, separation=4.0, seed=2)
    grounder = Grounder(GroundingParameters())
    for x, turn in zip(run['X'], run['turns']):
        grounder.add_turn(turn, x, run['frames'][turn])
    grounder.set_tree(run['regions'], turn_index=40)
    grounder.classify(run['X'][0])
    assert grounder.retrain_count == 1
    assert grounder.evaluate().options['negatives'] == 'rings'
    grounder.parameters = GroundingParameters(negatives='all', confidence='normalised',
                                              scale_features=True)
    answer = grounder.classify(run['X'][0])
    assert grounder.retrain_count == 2
    assert sum(answer.ranked_confidences) == pytest.approx(1.0)
    options = grounder.evaluate().options
    assert (options['negatives'], options['confidence'], options['scale_features']) == (
        'all', 'normalised', True)
    grounder.classify(run['X'][0])
    assert grounder.retrain_count == 2
