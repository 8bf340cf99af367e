# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Incremental k-nearest-neighbour search over a growing set of points.

Up to BRUTE_FORCE_MAX points a plain scan is cheaper than a cKDTree query's fixed overhead
(~13 µs), so there is no tree. Past it, a scipy cKDTree indexes the older points and a
brute-force buffer holds the recent ones; the tree is rebuilt over everything when the buffer
holds as many points as the tree (a doubling schedule), but at most BUFFER_PER_ROOT · √N points,
so a query costs one tree query plus O(√N) distances and the rebuilds cost O(√N log N) per turn
amortised — never an O(N) rebuild every turn. (Explauto rebuilds a cKDTree over all points every
200 points.)

Results equal a brute-force search over all points: sorted by distance, ties by index.
"""

import numpy as np
from scipy.spatial import cKDTree

from curiosity_core.growing_array import GrowingArray

BRUTE_FORCE_MAX = 256
BUFFER_PER_ROOT = 2


class IncrementalNeighbours:
    """Points appended one at a time; k nearest by Euclidean distance."""

    def __init__(self, dims):
        self.points = GrowingArray(dims)
        self._tree = None
        self._indexed = 0             # points [0, _indexed) are in the tree
        self.rebuilds = 0

    def __len__(self):
        return len(self.points)

    def add(self, x):
        """Append point x; return its index."""
        index = self.points.append(x)
        buffered = len(self.points) - self._indexed
        if buffered >= self.buffer_limit():
            self._tree = cKDTree(self.points.values.copy())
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
        k = min(k, len(self.points))
        if k == 0:
            return np.empty(0), np.empty(0, np.int64)
        buffer = self.points.values[self._indexed:]
        difference = buffer - x
        squared = np.einsum('ij,ij->i', difference, difference)
        if len(squared) > k:
            near = np.argpartition(squared, k - 1)[:k]
            squared = squared[near]
        else:
            near = np.arange(len(squared))
        d, i = np.sqrt(squared), near + self._indexed
        if self._indexed:
            tree_d, tree_i = self._tree.query(x, k=min(k, self._indexed))
            d = np.concatenate((np.atleast_1d(tree_d), d))
            i = np.concatenate((np.atleast_1d(tree_i), i))
        order = np.lexsort((i, d))[:k]
        return d[order], i[order]
