# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The interest tree of IAC: a binary tree of boxes of the motor space, as Explauto's Tree.

- A leaf that already holds max_points_per_region points splits when the next point arrives,
  before the point is inserted (Explauto's Tree.add); a node at depth max_depth never splits.
- The split axis alternates: a node at depth d splits on axis d mod dims.
- Each node's learning progress is taken over the last progress_window competences of its
  points by time (progress.learning_progress); max_leaf_progress is its own progress for a
  leaf, else the larger of its children's.
- Ids: the root is 0 and a split gives the lower child the next free id and the upper child the
  one after; a leaf's category id is its node id. Ids depend only on the sequence of points, so
  a tree rebuilt from the same sequence has the same ids, and an id is never reused.

Unlike Explauto, inner nodes keep only a count and their last progress_window competences, not
the list of every point below them: memory is linear in the number of points, and an insert
costs O(depth) plus a split now and then (O(max_points_per_region²) at most).
"""

from collections import deque

from curiosity_core.growing_array import GrowingArray
from curiosity_core.progress import learning_progress
from curiosity_core.split_rules import NEEDS_VECTORS, SPLIT_RULES
import numpy as np


class Region:
    """One node of the tree: a box, its points (leaves only) and its progress."""

    __slots__ = ('id', 'parent', 'depth', 'low', 'high', 'axis', 'split_value', 'lower',
                 'upper', 'points', 'count', 'recent', 'window', '_progress',
                 'max_leaf_progress')

    def __init__(self, region_id, parent, depth, low, high, axis, points, competences, window):
        self.id = region_id
        self.parent = parent
        self.depth = depth
        self.low = low
        self.high = high
        self.axis = axis              # the axis this node splits on (depth mod dims)
        self.split_value = None
        self.lower = None
        self.upper = None
        self.points = list(points)    # point indices, oldest first; None once split
        self.count = len(self.points)
        self.recent = deque(competences[-window:], maxlen=window)
        self.window = window
        self._progress = learning_progress(self.recent, window)
        self.max_leaf_progress = self._progress

    @property
    def progress(self):
        """Return the learning progress over the last window competences."""
        # Inner nodes' progress only feeds snapshots (sampling reads leaves), so it is
        # computed on demand; None marks it stale.
        if self._progress is None:
            self._progress = learning_progress(self.recent, self.window)
        return self._progress

    @property
    def is_leaf(self):
        """Return True for a leaf (a category)."""
        return self.lower is None

    @property
    def category_id(self):
        """Return the stable category id of a leaf (its node id), -1 for an inner node."""
        return self.id if self.is_leaf else -1

    def contains(self, x):
        """Return True when x lies in the box [low, high] (closed: the motor box's edges)."""
        return bool(np.all(x >= self.low) and np.all(x <= self.high))


class InterestTree:
    """The tree over a motor box, fed one (motor point, competence) at a time."""

    def __init__(self, low, high, max_points_per_region=30, max_depth=20, progress_window=10,
                 split_rule='best_interest', vectors_of=None):
        self.low = np.asarray(low, np.float64)
        self.high = np.asarray(high, np.float64)
        self.dims = len(self.low)
        self.max_points_per_region = max_points_per_region
        self.max_depth = max_depth
        self.progress_window = progress_window
        self.split_rule = split_rule
        self._split_value = SPLIT_RULES[split_rule]
        if split_rule in NEEDS_VECTORS and vectors_of is None:
            raise ValueError(f"split rule '{split_rule}' needs the sensory vectors (vectors_of)")
        self._vectors_of = vectors_of
        self.motor = GrowingArray(self.dims)
        self.competences = GrowingArray(None)
        self.turn_indices = GrowingArray(None, dtype=np.int64)
        self.root = Region(0, None, 0, self.low.copy(), self.high.copy(), 0, [], [],
                           progress_window)
        self.nodes = [self.root]      # by id
        self.leaves = [self.root]     # in the order they were created

    def __len__(self):
        return len(self.competences)

    def add(self, x, competence, turn_index=None):
        """Insert point x with its competence; return the leaf it went to."""
        x = np.asarray(x, np.float64)
        competence = float(competence)
        index = self.motor.append(x)
        self.competences.append(competence)
        self.turn_indices.append(index if turn_index is None else turn_index)
        coordinates = x.tolist()          # plain floats: compared once per level below
        node = self.root
        path = []
        while True:
            if (node.lower is None and node.count >= self.max_points_per_region
                    and node.depth < self.max_depth):
                self._split(node)
            node.count += 1
            node.recent.append(competence)
            if node.lower is None:
                node.points.append(index)
                node._progress = learning_progress(node.recent, self.progress_window)
                node.max_leaf_progress = node._progress
                break
            node._progress = None
            path.append(node)
            node = node.upper if coordinates[node.axis] >= node.split_value else node.lower
        for visited in reversed(path):
            visited.max_leaf_progress = max(visited.lower.max_leaf_progress,
                                            visited.upper.max_leaf_progress)
        return node

    def _split(self, node):
        points = np.asarray(node.points, np.int64)
        values = self.motor.values[points, node.axis]
        competences = self.competences.values[points]
        vectors = self._vectors_of(points) if self.split_rule in NEEDS_VECTORS else None
        value = self._split_value(values, competences, vectors, node.low[node.axis],
                                  node.high[node.axis], self.progress_window)
        lower = values < value
        axis = (node.axis + 1) % self.dims
        low_high = node.high.copy()
        low_high[node.axis] = value
        up_low = node.low.copy()
        up_low[node.axis] = value
        window = self.progress_window
        node.split_value = value
        node.lower = Region(len(self.nodes), node, node.depth + 1, node.low.copy(), low_high,
                            axis, points[lower].tolist(), competences[lower].tolist(), window)
        node.upper = Region(len(self.nodes) + 1, node, node.depth + 1, up_low, node.high.copy(),
                            axis, points[~lower].tolist(), competences[~lower].tolist(), window)
        node.points = None
        self.nodes += [node.lower, node.upper]
        self.leaves.remove(node)
        self.leaves += [node.lower, node.upper]
        node.max_leaf_progress = max(node.lower.progress, node.upper.progress)

    def leaf_of(self, x):
        """Return the leaf whose box holds x (upper child at or above a split value)."""
        x = np.asarray(x, np.float64)
        node = self.root
        while not node.is_leaf:
            node = node.upper if x[node.axis] >= node.split_value else node.lower
        return node

    def points_of(self, node):
        """Return the point indices under node, oldest first."""
        if node.is_leaf:
            return list(node.points)
        return sorted(self.points_of(node.lower) + self.points_of(node.upper))

    def regions(self):
        """Return every node as a dict with Region.msg's fields, by id (root first)."""
        return [self._record(node, self.points_of(node)) for node in self.nodes]

    def regions_since(self, node_count, point_count):
        """
        Return the nodes changed since the tree had node_count nodes and point_count points.

        That is every node on the path of a point added since (its count and progress
        changed) and every node created since, by id; point_turn_indices lists only the points
        added to a node since (all of them for a new node): an InterestTreeUpdate's regions.
        Costs O(points added x depth), not O(tree).
        """
        added = {}                    # node id -> point indices added under it since
        for index in range(point_count, len(self)):
            node = self.leaf_of(self.motor.values[index])
            while node is not None:
                added.setdefault(node.id, []).append(index)
                node = node.parent
        for node in self.nodes[node_count:]:
            added[node.id] = self.points_of(node)
        return [self._record(self.nodes[i], added[i]) for i in sorted(added)]

    def _record(self, node, points):
        turns = self.turn_indices.values
        return {
            'id': node.id,
            'parent_id': -1 if node.parent is None else node.parent.id,
            'lower_child_id': -1 if node.is_leaf else node.lower.id,
            'upper_child_id': -1 if node.is_leaf else node.upper.id,
            'depth': node.depth,
            'is_leaf': node.is_leaf,
            'category_id': node.category_id,
            'lower_bounds': node.low.tolist(),
            'upper_bounds': node.high.tolist(),
            'split_axis': -1 if node.is_leaf else node.axis,
            'split_value': 0.0 if node.is_leaf else float(node.split_value),
            'point_count': node.count,
            'point_turn_indices': [int(turns[i]) for i in points],
            'learning_progress': float(node.progress),
            'max_leaf_progress': float(node.max_leaf_progress),
        }


# Region fields compared exactly by diff_regions; the floats below within a tolerance.
_EXACT_FIELDS = ('parent_id', 'lower_child_id', 'upper_child_id', 'depth', 'is_leaf',
                 'category_id', 'split_axis', 'point_count', 'point_turn_indices')
_FLOAT_FIELDS = ('lower_bounds', 'upper_bounds', 'split_value', 'learning_progress',
                 'max_leaf_progress')


def diff_regions(expected, actual, rtol=1e-9, atol=1e-9):
    """
    Return a list of human-readable differences between two lists of region dicts.

    Floats compare within rtol/atol: a bag stores them as float64, so a rebuilt tree matches to
    the last bit in practice; the tolerance only absorbs summation order.
    """
    problems = []
    if len(expected) != len(actual):
        problems.append(f'{len(expected)} regions expected, {len(actual)} rebuilt')
    by_id = {region['id']: region for region in actual}
    for region in expected:
        other = by_id.get(region['id'])
        if other is None:
            problems.append(f"region {region['id']} missing")
            continue
        for field in _EXACT_FIELDS:
            if list(np.atleast_1d(region[field])) != list(np.atleast_1d(other[field])):
                problems.append(f"region {region['id']}: {field} {region[field]!r} expected, "
                                f'{other[field]!r} rebuilt')
        for field in _FLOAT_FIELDS:
            a, b = np.atleast_1d(region[field]), np.atleast_1d(other[field])
            if a.shape != b.shape or not np.allclose(a, b, rtol=rtol, atol=atol):
                problems.append(f"region {region['id']}: {field} {region[field]!r} expected, "
                                f'{other[field]!r} rebuilt')
    return problems
