# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The sensorimotor model: LWLR over the k nearest motor commands.

Locally weighted linear regression, as Explauto's LWLRForwardModel (Atkeson, Moore & Schaal
1997).

For a query x with neighbours x_i (i = 1..k) and their sensory vectors y_i:

    w_i = exp(-d_i² / (2 σ²)) / Σ_j exp(-d_j² / (2 σ²))      (uniform 1/k when all underflow;
                                                               w_i ≤ 1e-10·Σ/dims set to 0)
    β   = argmin_β || W (X β - Y) ||²,  X rows [1, x_i], W = diag(w)
    ŷ   = [1, x] β

As Explauto, β = pinv(XᵀW²X) XᵀW² Y (pinv's default cut-off, so rank-deficient
neighbourhoods get Explauto's answer); the prediction is applied to the query directly,
ŷ = [1, x] β = Σ_i h_i y_i with h_i = w_i² [1, x] pinv(XᵀW²X) [1, x_i]: O(k·D) for a
D-dimensional sensory space, no k x D solve. One compiled function (numba) does it: a turn's
prediction was ~20 numpy calls on 10 x 3 arrays, whose per-call overhead was nearly all its
cost. σ is in motor units (degrees and millimetres mixed, as Explauto's raw
distances are): Explauto's LWLR default σ = 0.1 would make every weight underflow here.

Bootstrap (Explauto's): while fewer than k points are known, a prediction is drawn uniformly in
the sensory bounds. Predictions are returned as float32, the type Turn.msg records, so a model
rebuilt from a bag learns from exactly the values the live one did.
"""

from curiosity_core.growing_array import GrowingArray
from curiosity_core.neighbours import IncrementalNeighbours
import numba
import numpy as np


@numba.njit(cache=True, nogil=True)
def lwlr_weights(distances, sigma, motor_dims):
    """Return Explauto's normalised Gaussian weights of the neighbour distances."""
    w = np.exp(distances * distances / (-2.0 * sigma * sigma))
    total = w.sum()
    if total == 0.0:                       # all underflow: uniform, as Explauto
        return np.full(len(distances), 1.0 / len(distances))
    w /= total
    for i in range(len(w)):
        if w[i] * total <= total * 1e-10 / motor_dims:
            w[i] = 0.0
    return w


@numba.njit(cache=True, nogil=True)
def solve_normal(normal, query):
    """
    Return pinv(normal) @ query for the symmetric positive semi-definite normal matrix.

    A Cholesky solve when no column is nearly a combination of the ones before it (its pivot
    keeps more than 1e-10 of its diagonal): there pinv and the inverse agree to rounding, and
    Cholesky costs a tenth of pinv's SVD. Otherwise pinv itself, Explauto's answer.
    """
    n = len(query)
    lower = np.zeros((n, n))
    for j in range(n):
        pivot = normal[j, j]
        for c in range(j):
            pivot -= lower[j, c] * lower[j, c]
        if not pivot > 1e-10 * normal[j, j]:
            return np.linalg.pinv(normal) @ query
        lower[j, j] = np.sqrt(pivot)
        for i in range(j + 1, n):
            value = normal[i, j]
            for c in range(j):
                value -= lower[i, c] * lower[j, c]
            lower[i, j] = value / lower[j, j]
    z = query.copy()
    for i in range(n):                                 # L y = q
        for c in range(i):
            z[i] -= lower[i, c] * z[c]
        z[i] /= lower[i, i]
    for i in range(n - 1, -1, -1):                     # Lᵀ z = y
        for c in range(i + 1, n):
            z[i] -= lower[c, i] * z[c]
        z[i] /= lower[i, i]
    return z


@numba.njit(cache=True, nogil=True)
def lwlr_predict(columns, sensory, indices, distances, x, sigma):
    """
    Return the LWLR prediction at x from the neighbours `indices` at `distances`.

    columns[:, j] is motor point j, sensory[j] its sensory vector.
    """
    dims = columns.shape[0]
    w = lwlr_weights(distances, sigma, dims)
    normal = np.zeros((dims + 1, dims + 1))            # XᵀW²X, X rows [1, x_i]
    row = np.empty(dims + 1)
    row[0] = 1.0
    for i in range(len(indices)):
        for axis in range(dims):
            row[axis + 1] = columns[axis, indices[i]]
        w2 = w[i] * w[i]
        for a in range(dims + 1):
            for b in range(dims + 1):
                normal[a, b] += w2 * row[a] * row[b]
    query = np.empty(dims + 1)
    query[0] = 1.0
    query[1:] = x
    z = solve_normal(normal, query)
    out = np.zeros(sensory.shape[1])
    for i in range(len(indices)):
        h = z[0]
        for axis in range(dims):
            h += z[axis + 1] * columns[axis, indices[i]]
        h *= w[i] * w[i]
        if h != 0.0:
            for c in range(len(out)):       # in float64, as float64 @ float32 does
                out[c] += h * sensory[indices[i], c]
    return out


class LWLRModel:
    """Forward model motor -> sensory, learned one (m, s) pair at a time."""

    def __init__(self, motor_dims, k=10, sigma=20.0, sensory_bounds=(-1.0, 1.0),
                 sensory_dim=None):
        self.motor_dims = motor_dims
        self.k = k
        self.sigma = sigma
        self.sensory_bounds = (float(sensory_bounds[0]), float(sensory_bounds[1]))
        self.sensory_dim = sensory_dim
        self.neighbours = IncrementalNeighbours(motor_dims)
        self._sensory = None if sensory_dim is None else GrowingArray(sensory_dim, np.float32)

    def __len__(self):
        return len(self.neighbours)

    @property
    def bootstrapping(self):
        """Return True while fewer than k points are known (predictions are random)."""
        return len(self) < self.k

    def set_sensory_dim(self, dim):
        """Fix the sensory dimension (once, before the first update)."""
        if self.sensory_dim is not None and self.sensory_dim != dim:
            raise ValueError(f'sensory dimension is {self.sensory_dim}, not {dim}')
        self.sensory_dim = dim
        if self._sensory is None:
            self._sensory = GrowingArray(dim, np.float32)

    def vectors(self, indices):
        """Return the sensory vectors of the given point indices."""
        return self._sensory.values[indices]

    def update(self, m, s):
        """Learn one pair: motor command m, observed sensory vector s."""
        s = np.asarray(s, np.float32)
        self.set_sensory_dim(len(s))
        self._sensory.append(s)
        self.neighbours.add(np.asarray(m, np.float64))

    def predict(self, m, rng):
        """Return the predicted sensory vector for motor command m (float32)."""
        if self.sensory_dim is None:
            raise ValueError('the sensory dimension is not known yet')
        if self.bootstrapping:
            low, high = self.sensory_bounds
            return (low + (high - low) * rng.random(self.sensory_dim)).astype(np.float32)
        m = np.asarray(m, np.float64)
        distances, indices = self.neighbours.query(m, self.k)
        return lwlr_predict(self.neighbours.columns, self._sensory.values, indices, distances,
                            m, self.sigma).astype(np.float32)

    @staticmethod
    def weights(distances, sigma, motor_dims):
        """Return Explauto's normalised Gaussian weights of the neighbour distances."""
        return lwlr_weights(np.asarray(distances, np.float64), float(sigma), motor_dims)
