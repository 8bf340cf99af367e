# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Incremental k-nearest-neighbour search over a growing set of points.

Up to BRUTE_FORCE_MAX points a plain scan is cheaper than a cKDTree query's fixed overhead
(~12 µs), so there is no tree. The scan is one compiled pass (numba) over the points, kept axis
by axis (contiguous per axis), holding the k best in a sorted insertion list: ~2 µs for 300
2-D points (numpy's vectorised scan took ~8 µs, nearly all per-call overhead), ~12 µs for
4,096, as much as the tree query.
Past BRUTE_FORCE_MAX, a scipy cKDTree indexes the older points and the scan covers the recent
ones; the tree is rebuilt over everything when the buffer holds as many points as the tree (a
doubling schedule), but at most BUFFER_PER_ROOT · √N points, so a query costs one tree query
plus O(√N) distances and the rebuilds cost O(√N log N) per turn amortised — never an O(N)
rebuild every turn. (Explauto rebuilds a cKDTree over all points every 200 points.)

Results equal a brute-force search over all points: sorted by distance, ties by index (but an
exact tie among the older points that the cKDTree holds is broken by the tree, the same way on
every run; continuous goals do not tie).
"""

from curiosity_core.growing_array import GrowingArray
import numba
import numpy as np
from scipy.spatial import cKDTree

BRUTE_FORCE_MAX = 4096
BUFFER_PER_ROOT = 4
_NONE = (np.empty(0), np.empty(0, np.int64))


@numba.njit(cache=True, nogil=True)
def scan_nearest(columns, start, stop, x, k, known_d, known_i):
    """
    Return (distances, indices) of the k nearest among points [start, stop) and known ones.

    columns[:, j] is point j; known_d / known_i are candidates found elsewhere (the cKDTree's
    answer for the older points; empty arrays for none). Nearest first, ties by index.
    """
    size = min(k, stop - start + len(known_d))
    best = np.full(size, np.inf)
    indices = np.full(size, -1, np.int64)
    for j in range(start, stop):
        squared = 0.0
        for axis in range(columns.shape[0]):
            difference = columns[axis, j] - x[axis]
            squared += difference * difference
        # Strictly nearer than the last kept: in index order, an equal distance keeps the
        # earlier point.
        if squared < best[size - 1]:
            _insert(best, indices, squared, j)
    np.sqrt(best, best)
    for c in range(len(known_d)):
        _insert(best, indices, known_d[c], known_i[c])
    return best, indices


@numba.njit(cache=True, nogil=True, inline='always')
def _insert(best, indices, value, index):
    """Insert (value, index) into the lists sorted by (value, index), dropping the last."""
    last = len(best) - 1
    if value > best[last] or (value == best[last] and index > indices[last] >= 0):
        return
    slot = last
    while slot > 0 and (best[slot - 1] > value
                        or (best[slot - 1] == value and indices[slot - 1] > index)):
        best[slot] = best[slot - 1]
        indices[slot] = indices[slot - 1]
        slot -= 1
    best[slot] = value
    indices[slot] = index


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

    @property
    def columns(self):
        """Return the points axis by axis: columns[:, j] is point j (spare capacity beyond)."""
        return self._columns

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
        known_d, known_i = _NONE
        if self._indexed:
            known_d, known_i = self._tree.query(x, k=min(k, self._indexed))
            known_d, known_i = np.atleast_1d(known_d), np.atleast_1d(known_i)
        return scan_nearest(self._columns, self._indexed, size, x, k, known_d, known_i)
