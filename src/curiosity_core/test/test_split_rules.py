# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import itertools

from curiosity_core.competence import cosine_similarity_matrix
from curiosity_core.progress import learning_progress
from curiosity_core.split_rules import (best_interest, median, middle,
                                        pairwise_variance_by_prefix, side_progress,
                                        SMALL_SIDE_VARIANCE, variance_cosine)
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


def test_progress_is_the_difference_of_the_window_halves():
    assert learning_progress([1, 2, 3, 4], 10) == pytest.approx(2.0)     # |3.5 - 1.5|
    assert learning_progress([1, 2, 3], 10) == pytest.approx(1.5)        # |mean(2, 3) - 1|
    assert learning_progress([5, 1, 2, 3], 2) == pytest.approx(1.0)      # window [2, 3]
    assert learning_progress([4, 0], 10) == pytest.approx(4.0)
    assert learning_progress([7], 10) == 0.0
    assert learning_progress([], 10) == 0.0


def test_best_interest_hand_case_in_value_order():
    # candidates 0.5, 1.5, 2.5 -> fitness 1*3*|0 - 1| = 3, 2*2*0 = 0, 3*1*|0.5 - 0| = 1.5
    assert best_interest([0, 1, 2, 3], [0, 0, 1, 1], None, 0, 3, 10) == 0.5


def test_best_interest_hand_case_uses_time_order_within_each_side():
    # values by time: 3, 1, 0, 2; competences by time: .2, .4, .9, .5
    # 0.5: L [.9] -> 0, G [.2, .4, .5] -> .25: 1*3*.25 = .75
    # 1.5: L [.4, .9] -> .5, G [.2, .5] -> .3: 2*2*.2 = .8
    # 2.5: L [.4, .9, .5] -> .3, G [.2] -> 0: 3*1*.3 = .9   <- best
    assert best_interest([3, 1, 0, 2], [.2, .4, .9, .5], None, 0, 3, 10) == 2.5


def test_best_interest_ties_go_to_the_first_candidate():
    assert best_interest([0, 1, 2, 3], [1, 1, 1, 1], None, 0, 3, 10) == 0.5


def test_variance_cosine_hand_case():
    x, y = [1, 0], [0, 1]
    vectors = [x, x, x, y, y, x]
    # m=1: 5/(100 + .24); m=2: 8/(0 + 2/9) = 36; m=3: 9/(0 + 2/9) = 40.5 <- best;
    # m=4: 8/(.25 + 0) = 32; m=5: 5/(.24 + 100)
    assert variance_cosine([0, 1, 2, 3, 4, 5], None, vectors, 0, 5, 10) == 2.5


def test_variance_cosine_prefers_two_uniform_sides():
    x, y = [1, 0], [0, 1]
    # 1.5 leaves two sides of identical vectors: both variances 0, score +inf.
    assert variance_cosine([3, 1, 0, 2], None, [y, x, x, y], 0, 3, 10) == 1.5


def test_median_and_middle():
    assert median([5, 1, 2, 9], None, None, 0, 10, 10) == 3.5
    assert middle([5, 1, 2, 9], None, None, -180, 100, 10) == -40.0


def _brute_variances(similarity, m):
    n = len(similarity)

    def var(indices):
        sims = [similarity[i, j] for i, j in itertools.combinations(indices, 2)]
        return np.var(sims) if len(indices) >= 2 else SMALL_SIDE_VARIANCE
    return var(range(m)), var(range(m, n))


@settings(max_examples=40, deadline=None)
@given(st.integers(2, 12), st.integers(1, 6), st.integers(0, 2**32 - 1),
       st.integers(0, 3))
def test_prefix_variances_equal_brute_force(n, dims, seed, nothing):
    rng = np.random.default_rng(seed)
    vectors = rng.normal(size=(n, dims))
    vectors[rng.choice(n, size=min(nothing, n), replace=False)] = -1.0
    similarity = cosine_similarity_matrix(vectors)
    var_l, var_u = pairwise_variance_by_prefix(similarity)
    for m in range(n + 1):
        low, up = _brute_variances(similarity, m)
        assert var_l[m] == pytest.approx(low, abs=1e-9)
        assert var_u[m] == pytest.approx(up, abs=1e-9)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(0, 1), min_size=2, max_size=40), st.integers(1, 12),
       st.integers(0, 2**31 - 1))
def test_side_progress_equals_learning_progress_row_by_row(competences, window, seed):
    competences = np.array(competences)
    members = np.random.default_rng(seed).random((7, len(competences))) < 0.5
    expected = [learning_progress(competences[row], window) for row in members]
    assert np.allclose([side_progress(row, True, competences, window) for row in members],
                       expected, rtol=1e-12, atol=1e-12)
