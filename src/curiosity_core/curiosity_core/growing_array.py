# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A row-appendable numpy array with amortised O(1) appends (capacity doubles)."""

import numpy as np


class GrowingArray:
    """
    Rows of a fixed width, appended one at a time.

    Memory stays linear in the number of rows: the buffer doubles when full, so a run of N
    appends copies O(N) values in all instead of O(N²) with np.append.
    """

    def __init__(self, width, dtype=np.float64, capacity=64):
        self._width = width
        self._data = np.empty((capacity,) if width is None else (capacity, width), dtype=dtype)
        self._size = 0

    def __len__(self):
        return self._size

    @property
    def values(self):
        """View of the rows appended so far (no copy; do not keep it across appends)."""
        return self._data[:self._size]

    @property
    def nbytes(self):
        """Bytes held, spare capacity included."""
        return self._data.nbytes

    def append(self, row):
        """Append one row (a scalar when the array has no width)."""
        if self._size == len(self._data):
            grown = np.empty((2 * len(self._data),) + self._data.shape[1:], self._data.dtype)
            grown[:self._size] = self._data
            self._data = grown
        self._data[self._size] = row
        self._size += 1
        return self._size - 1
