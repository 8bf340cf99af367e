# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

from curiosity_core.interest_tree import diff_regions, InterestTree
from curiosity_core.progress import learning_progress
from hypothesis import given, settings, strategies as st
import numpy as np
import pytest


def _tree(rule='middle', max_points=3, window=2, max_depth=20, vectors=None):
    return InterestTree([0.0, 0.0], [4.0, 4.0], max_points_per_region=max_points,
                        max_depth=max_depth, progress_window=window, split_rule=rule,
                        vectors_of=vectors)


def test_hand_case_splits_ids_and_progress():
    tree = _tree()
    for x, c in [((1, 1), 0.1), ((3, 1), 0.5), ((1, 3), 0.2)]:
        tree.add(x, c)
    assert len(tree.nodes) == 1 and tree.root.count == 3     # at the limit: no split yet
    # The root's window (2) holds .5, .2 -> progress .3
    assert tree.root.progress == pytest.approx(0.3)
    leaf = tree.add((3, 3), 0.9)                             # past the limit: split first
    root, lower, upper = tree.nodes
    assert root.split_value == 2.0 and root.axis == 0        # middle of [0, 4] on axis 0
    assert (lower.id, upper.id) == (1, 2) and leaf is upper
    assert lower.points == [0, 2] and upper.points == [1, 3]
    assert lower.axis == upper.axis == 1                     # alternating axes
    assert upper.low.tolist() == [2.0, 0.0] and upper.high.tolist() == [4.0, 4.0]
    assert upper.progress == pytest.approx(0.4)              # |.9 - .5|
    assert lower.progress == pytest.approx(0.1)              # |.2 - .1|
    assert root.progress == pytest.approx(0.7)               # |.9 - .2|
    assert root.max_leaf_progress == pytest.approx(0.4)
    assert [r['category_id'] for r in tree.regions()] == [-1, 1, 2]
    for x, c in [((3, 0.5), 0.3), ((3, 3.5), 0.3)]:
        tree.add(x, c)
    # upper held 3 points; the 6th point splits it on axis 1 at 2: ids 3 and 4
    assert [n.id for n in tree.leaves] == [1, 3, 4]
    assert tree.nodes[2].split_value == 2.0 and tree.nodes[2].axis == 1
    assert tree.nodes[4].points == [3, 5] and tree.nodes[3].points == [1, 4]
    assert tree.leaf_of((3.5, 3.9)).id == 4 and tree.leaf_of((2.0, 2.0)).id == 4
    assert tree.leaf_of((1.9, 3.9)).id == 1


def test_max_depth_stops_splits():
    tree = _tree(max_depth=1)
    rng = np.random.default_rng(0)
    for x in rng.random((40, 2)) * 4:
        tree.add(x, 0.5)
    assert max(n.depth for n in tree.nodes) == 1 and len(tree.leaves) == 2
    assert sum(n.count for n in tree.leaves) == 40


def test_regions_follow_region_msg_shape():
    tree = _tree()
    for i, x in enumerate([(1, 1), (3, 1), (1, 3), (3, 3)]):
        tree.add(x, 0.1 * i, turn_index=10 + i)
    regions = tree.regions()
    assert regions[0]['point_turn_indices'] == [10, 11, 12, 13]
    assert regions[0]['split_axis'] == 0 and regions[1]['split_axis'] == -1
    assert regions[2]['point_turn_indices'] == [11, 13] and regions[2]['parent_id'] == 0
    assert diff_regions(regions, tree.regions()) == []
    changed = [dict(r) for r in regions]
    changed[1]['learning_progress'] += 1e-3
    assert diff_regions(regions, changed) == [
        f"region 1: learning_progress {regions[1]['learning_progress']!r} expected, "
        f"{changed[1]['learning_progress']!r} rebuilt"]


def test_variance_cosine_rule_needs_vectors():
    with pytest.raises(ValueError, match='vectors_of'):
        _tree(rule='variance_cosine')


points = st.lists(st.tuples(st.floats(0, 4), st.floats(0, 4), st.floats(0, 1)),
                  min_size=0, max_size=120)


def _half_open_contains(node, x, root):
    for axis in range(len(x)):
        if not node.low[axis] <= x[axis]:
            return False
        at_edge = node.high[axis] == root.high[axis]
        if not (x[axis] < node.high[axis] or (at_edge and x[axis] <= node.high[axis])):
            return False
    return True


@settings(max_examples=60, deadline=None)
@given(points, st.integers(2, 6), st.integers(2, 5), st.integers(1, 8),
       st.sampled_from(['best_interest', 'variance_cosine', 'median', 'middle']))
def test_tree_properties(data, max_points, window, max_depth, rule):
    window = min(window, max_points - 1) if max_points > 2 else 2
    vectors = np.random.default_rng(len(data)).normal(size=(max(len(data), 1), 3))
    tree = _tree(rule, max_points, max(window, 2), max_depth,
                 vectors=lambda idx: vectors[idx])
    for x, y, c in data:
        tree.add((x, y), c)
    leaves = tree.leaves
    # Leaves partition the motor box: volumes add up, and every point of the box (the data
    # and random probes) lies in exactly one leaf under the half-open convention.
    volume = sum(np.prod(n.high - n.low) for n in leaves)
    assert volume == pytest.approx(16.0)
    probes = np.random.default_rng(1).random((50, 2)) * 4
    for x in list(tree.motor.values) + list(probes) + [np.array([4.0, 4.0])]:
        holders = [n for n in leaves if _half_open_contains(n, x, tree.root)]
        assert len(holders) == 1 and holders[0] is tree.leaf_of(x)
    # Every point sits in exactly one leaf's list, the leaf its coordinates route to.
    listed = sorted(i for n in leaves for i in n.points)
    assert listed == list(range(len(data)))
    for n in leaves:
        for i in n.points:
            assert tree.leaf_of(tree.motor.values[i]) is n
    # Splits only past the limit: a splittable leaf holds at most max_points; an inner node
    # received more than max_points.
    for n in tree.nodes:
        if n.is_leaf and n.depth < max_depth:
            assert n.count <= max_points
        if not n.is_leaf:
            assert n.count > max_points and n.depth < max_depth
    # Counts and incremental progress equal a recomputation from the points under each node.
    competences = tree.competences.values
    for n in tree.nodes:
        under = tree.points_of(n)
        assert n.count == len(under)
        assert n.progress == pytest.approx(
            learning_progress(competences[under], tree.progress_window), abs=1e-12)
        expected = (n.progress if n.is_leaf
                    else max(n.lower.max_leaf_progress, n.upper.max_leaf_progress))
        assert n.max_leaf_progress == expected
    # Ids: root 0, children consecutive, in creation order.
    assert [n.id for n in tree.nodes] == list(range(len(tree.nodes)))
    for n in tree.nodes:
        if not n.is_leaf:
            assert n.upper.id == n.lower.id + 1 > n.id
