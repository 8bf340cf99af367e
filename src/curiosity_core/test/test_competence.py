# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import math

from curiosity_common.nothing_seen import is_nothing_seen as nothing_seen
from curiosity_core.competence import (competence_cosine, competence_dist, competence_exp,
                                       cosine_similarity, cosine_similarity_matrix,
                                       make_competence)
import numpy as np
import pytest


def test_competence_dist_clips_the_distance_to_its_bounds():
    # ||(0,0) - (3,4)|| = 5
    assert competence_dist([0, 0], [3, 4]) == -1.0                      # Explauto's default max 1
    assert competence_dist([0, 0], [3, 4], 0.0, 10.0) == -5.0
    assert competence_dist([0, 0], [3, 4], 6.0, 10.0) == -6.0           # below dist_min
    assert competence_dist([1, 1], [1, 1], 0.0, 10.0) == 0.0


def test_competence_exp_is_exp_of_power_times_dist():
    assert competence_exp([0, 0], [3, 4], 0.0, 10.0) == pytest.approx(math.exp(-5))
    assert competence_exp([0, 0], [3, 4], 0.0, 10.0, power=2.0) == pytest.approx(math.exp(-10))
    assert competence_exp([0], [30], 0.0, 10.0) == pytest.approx(math.exp(-10))  # clipped
    assert competence_exp([1], [1]) == 1.0


def test_cosine_competence_hand_cases():
    assert competence_cosine([1, 0], [2, 0]) == pytest.approx(1.0)             # same direction
    assert competence_cosine([1, 0], [0, 3]) == pytest.approx(math.exp(-2))     # orthogonal
    assert competence_cosine([1, 0], [-1, 0]) == pytest.approx(math.exp(-4))    # opposite
    # cos((1, 1), (1, 0)) = 1/sqrt(2)
    assert competence_cosine([1, 1], [1, 0]) == pytest.approx(
        math.exp(-2 * (1 - 1 / math.sqrt(2))))


def test_nothing_seen_rules():
    none = [-1.0, -1.0, -1.0]
    assert nothing_seen(none) and nothing_seen(np.float32([-1, -0.9999999, -1]))
    assert not nothing_seen([-1, -1, 0.5]) and not nothing_seen([])
    assert cosine_similarity(none, none) == 1.0
    assert competence_cosine(none, none) == 1.0
    # The raw cosine of (-1,-1,-1) and (1,1,1) is -1; "nothing seen" vs an object is 0 here.
    assert cosine_similarity(none, [1, 1, 1]) == 0.0
    assert cosine_similarity([-2, -2, -2], none) == 0.0
    assert competence_cosine([0.3, 0.1, 0.2], none) == pytest.approx(math.exp(-2))
    assert cosine_similarity([0, 0, 0], [1, 2, 3]) == 0.0


def test_similarity_matrix_agrees_with_the_pairwise_rule():
    rng = np.random.default_rng(1)
    vectors = np.vstack([rng.normal(size=(4, 5)), -np.ones((2, 5)), np.zeros((1, 5))])
    matrix = cosine_similarity_matrix(vectors)
    for i in range(len(vectors)):
        for j in range(len(vectors)):
            if i != j:
                assert matrix[i, j] == pytest.approx(cosine_similarity(vectors[i], vectors[j]))


def test_make_competence_names_the_unknown_one():
    assert make_competence('euclidean_exp')([0], [3]) == pytest.approx(math.exp(-3))
    assert make_competence('euclidean_dist')([0], [3]) == -3.0
    with pytest.raises(ValueError, match="competence 'manhattan'"):
        make_competence('manhattan')
