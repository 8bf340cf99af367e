# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import math

from curiosity_core.interest_tree import InterestTree
from curiosity_core.sampling import greedy_leaf, sample_goal
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


def _split_tree():
    # Three leaves with different progress: ids 1 (x < 2), 3 and 4 (x >= 2, split on y).
    tree = InterestTree([0, 0], [4, 4], max_points_per_region=3, progress_window=2,
                        split_rule='middle')
    for x, c in [((1, 1), 0.0), ((3, 1), 0.0), ((1, 3), 0.0), ((3, 3), 0.0),
                 ((3, 0.5), 0.0), ((3, 3.5), 0.8)]:
        tree.add(x, c)
    return tree


def test_greedy_follows_max_leaf_progress():
    tree = _split_tree()
    assert [n.id for n in tree.leaves] == [1, 3, 4]
    assert greedy_leaf(tree).id == 4                 # its window (.0, .8) has progress .8
    rng = np.random.default_rng(0)
    for _ in range(50):
        goal, leaf, was_random = sample_goal(tree, rng, 'greedy')
        assert leaf.id == 4 and not was_random
        assert 2 <= goal[0] <= 4 and 2 <= goal[1] <= 4


def test_greedy_breaks_ties_towards_the_upper_child():
    tree = InterestTree([0, 0], [4, 4], max_points_per_region=2, progress_window=1 + 1,
                        split_rule='middle')
    for x in [(1, 1), (3, 1), (1, 3)]:
        tree.add(x, 0.5)
    assert greedy_leaf(tree) is tree.root.upper


def test_random_leaf_is_uniform_over_leaves():
    tree = _split_tree()
    rng = np.random.default_rng(3)
    counts = {1: 0, 3: 0, 4: 0}
    for _ in range(3000):
        _, leaf, was_random = sample_goal(tree, rng, 'random')
        assert was_random
        counts[leaf.id] += 1
    for count in counts.values():
        assert count == pytest.approx(1000, abs=5 * math.sqrt(3000 * 2 / 9))


@settings(max_examples=12, deadline=None)
@given(st.floats(0.0, 1.0), st.integers(0, 2**32 - 1))
def test_epsilon_greedy_draws_random_goals_at_rate_eps_afresh_each_time(eps, seed):
    tree = _split_tree()
    rng = np.random.default_rng(seed)
    n = 2000
    flags = [sample_goal(tree, rng, 'epsilon_greedy', eps)[2] for _ in range(n)]
    rate = sum(flags) / n
    assert rate == pytest.approx(eps, abs=4.5 * math.sqrt(eps * (1 - eps) / n) + 1e-9)
    if 0.05 < eps < 0.95:
        # Not Explauto's frozen first draw: both outcomes keep appearing.
        assert any(flags[n // 2:]) and not all(flags[n // 2:])


def test_unknown_mode_is_named():
    with pytest.raises(ValueError, match="sampling mode 'softmax'"):
        sample_goal(_split_tree(), np.random.default_rng(0), 'softmax')
