# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Incremental k-nearest-neighbour search over a growing set of points.

Up to BRUTE_FORCE_MAX points a plain scan is cheaper than a cKDTree query's fixed overhead
(~12 µs), so there is no tree. The scan reads the points axis by axis from a column copy
(contiguous per axis): 1,000 and 3,000 2-D points take ~8 and ~16 µs so, 26 and 68 µs row-wise.
Past BRUTE_FORCE_MAX, a scipy cKDTree indexes the older points and a scanned buffer holds the
recent ones; the tree is rebuilt over everything when the buffer holds as many points as the
tree (a doubling schedule), but at most BUFFER_PER_ROOT · √N points, so a query costs one tree
query plus O(√N) distances and the rebuilds cost O(√N log N) per turn amortised — never an O(N)
rebuild every turn. (Explauto rebuilds a cKDTree over all points every 200 points.)

Results equal a brute-force search over all points: sorted by distance, ties by index.
"""

import numpy as np
from scipy.spatial import cKDTree

from curiosity_core.growing_array import GrowingArray

BRUTE_FORCE_MAX = 2048
BUFFER_PER_ROOT = 4


class IncrementalNeighbours:
    """Points appended one at a time; k nearest by Euclidean distance."""

    def __init__(self, dims):
        self.dims = dims
        self.points = GrowingArray(dims)
        self._columns = np.empty((dims, 64))   # the points again, one row per axis
        self._tree = None
        self._indexed = 0             # points [0, _indexed) are in the tree
        self.rebuilds = 0

    def __len__(self):
        return len(self.points)

    def add(self, x):
        """Append point x; return its index."""
        index = self.points.append(x)
        if index == self._columns.shape[1]:
            grown = np.empty((self.dims, 2 * index))
            grown[:, :index] = self._columns
            self._columns = grown
        self._columns[:, index] = x
        buffered = len(self.points) - self._indexed
        if buffered >= self.buffer_limit():
            # Unbalanced, uncompacted: builds twice as fast here, queries as fast.
            self._tree = cKDTree(self.points.values.copy(), balanced_tree=False,
                                 compact_nodes=False)
            self._indexed = len(self.points)
            self.rebuilds += 1
        return index

    def buffer_limit(self):
        """Return the buffer size that triggers the next rebuild."""
        if not self._indexed:
            return BRUTE_FORCE_MAX
        return min(self._indexed, int(BUFFER_PER_ROOT * len(self.points) ** 0.5))

    def query(self, x, k):
        """Return (distances, indices) of the min(k, N) nearest points, nearest first."""
        x = np.asarray(x, np.float64)
        size = len(self.points)
        k = min(k, size)
        if k == 0:
            return np.empty(0), np.empty(0, np.int64)
        columns = self._columns[:, self._indexed:size]
        squared = np.zeros(size - self._indexed)
        for axis, value in enumerate(x.tolist()):
            difference = columns[axis] - value
            difference *= difference
            squared += difference
        if not self._indexed:
            # No tree yet. A few points: one stable sort orders by distance and, among
            # equals, by index; more: partition out the k nearest, then sort those.
            if size <= 64:
                near = np.argsort(squared, kind='stable')[:k]
            else:
                near = squared.argpartition(k - 1)[:k]
                near = near[np.lexsort((near, squared[near]))]
            return np.sqrt(squared[near]), near
        if len(squared) > k:
            near = squared.argpartition(k - 1)[:k]
            squared = squared[near]
        else:
            near = np.arange(len(squared))
        tree_k = min(k, self._indexed)
        tree_d, tree_i = self._tree.query(x, k=tree_k)
        if tree_k == 1:                  # cKDTree returns scalars for k=1
            tree_d, tree_i = np.atleast_1d(tree_d), np.atleast_1d(tree_i)
        d = np.concatenate((tree_d, np.sqrt(squared)))
        i = np.concatenate((tree_i, near + self._indexed))
        order = np.lexsort((i, d))[:k]
        return d[order], i[order]
