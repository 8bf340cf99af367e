# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Goal sampling over the interest tree (Explauto's Tree.sample, 'multiscale' off).

- greedy: from the root, go to the child with the larger max_leaf_progress (the upper child on
  a tie, as Explauto), then draw uniformly in that leaf's box.
- random: a leaf drawn uniformly among the leaves, then uniformly in its box. (Explauto's
  default 'volume' flag weights leaves by volume instead, which amounts to drawing uniformly
  in the whole motor box; we follow the paper's "random region".)
- epsilon_greedy: at every sample, a fresh draw: random with probability epsilon, else greedy.
  Explauto 1.4.0 writes its first draw's outcome into the shared sampling_mode dict, so every
  later sample repeats it and a whole run is all-greedy or all-random; we draw afresh each time.

Every draw comes from the numpy Generator passed in, in a fixed order (the epsilon draw, the
leaf draw, then the point in the box), so one seed fixes the whole sequence.
"""

import numpy as np

SAMPLING_MODES = ('greedy', 'random', 'epsilon_greedy')


def greedy_leaf(tree):
    """Return the leaf reached by following max_leaf_progress from the root."""
    node = tree.root
    while node.lower is not None:                # not node.is_leaf, without a call per level
        upper, lower = node.upper, node.lower
        node = upper if upper.max_leaf_progress >= lower.max_leaf_progress else lower
    return node


def random_leaf(tree, rng):
    """Return a leaf drawn uniformly (leaves in creation order)."""
    return tree.leaves[int(rng.integers(len(tree.leaves)))]


def point_in(region, rng):
    """Return a point drawn uniformly in the region's box."""
    return region.low + (region.high - region.low) * rng.random(len(region.low))


def sample_goal(tree, rng, mode='epsilon_greedy', epsilon=0.1):
    """Return (goal, leaf, was_random) for the next turn."""
    if mode == 'epsilon_greedy':
        was_random = bool(rng.random() < epsilon)
    elif mode in ('greedy', 'random'):
        was_random = mode == 'random'
    else:
        raise ValueError(f"sampling mode '{mode}' is unknown; expected one of {SAMPLING_MODES}")
    leaf = random_leaf(tree, rng) if was_random else greedy_leaf(tree)
    return point_in(leaf, rng), leaf, was_random


def uniform_in_box(low, high, rng):
    """Return a point drawn uniformly in [low, high] (used for bootstrap predictions too)."""
    low = np.asarray(low, np.float64)
    high = np.asarray(high, np.float64)
    return low + (high - low) * rng.random(np.shape(low))
