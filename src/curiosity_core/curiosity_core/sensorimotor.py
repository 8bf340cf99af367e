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

Explauto computes β = pinv(XᵀW²X) XᵀW² Y; we take the same (minimum-norm) least-squares
solution from the SVD of the small k x (dims + 1) matrix W X, without squaring its condition
number, and apply it to the query directly (LWLRModel.hat_weights): O(k·D) per prediction.
σ is in motor units (degrees and millimetres mixed, as Explauto's raw
distances are): Explauto's LWLR default σ = 0.1 would make every weight underflow here.

Bootstrap (Explauto's): while fewer than k points are known, a prediction is drawn uniformly in
the sensory bounds. Predictions are returned as float32, the type Turn.msg records, so a model
rebuilt from a bag learns from exactly the values the live one did.
"""

import numpy as np
from scipy.linalg.lapack import dgesdd

from curiosity_core.growing_array import GrowingArray
from curiosity_core.neighbours import IncrementalNeighbours

_EPS = float(np.finfo(np.float64).eps)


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
        # The rows [1, m] of the regression's design matrix, kept beside the points so a
        # prediction gathers them instead of building them (a turn's cost is per-call overhead).
        self._design = GrowingArray(motor_dims + 1)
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
        m = np.asarray(m, np.float64)
        self.neighbours.add(m)
        row = np.empty(self.motor_dims + 1)
        row[0] = 1.0
        row[1:] = m
        self._design.append(row)

    def predict(self, m, rng):
        """Return the predicted sensory vector for motor command m (float32)."""
        if self.sensory_dim is None:
            raise ValueError('the sensory dimension is not known yet')
        if self.bootstrapping:
            low, high = self.sensory_bounds
            return (low + (high - low) * rng.random(self.sensory_dim)).astype(np.float32)
        distances, indices = self.neighbours.query(m, self.k)
        weights = self.weights(distances, self.sigma, self.motor_dims)
        design = self._design.values[indices]          # a copy: fancy indexing
        design *= weights[:, None]
        query = np.empty(self.motor_dims + 1)
        query[0] = 1.0
        query[1:] = m
        hat = self.hat_weights(design, query)
        # ŷ = q β with β the minimum-norm solution of (W X) β = W Y, so ŷ = (h ∘ w)ᵀ Y:
        # O(k·D) for a D-dimensional sensory space, no k x D least-squares solve.
        return ((hat * weights) @ self._sensory.values[indices]).astype(np.float32)

    @staticmethod
    def hat_weights(weighted_design, query):
        """
        Return h with q β = hᵀ (W Y) for the minimum-norm least-squares β of (W X) β = W Y.

        From the SVD W X = U S Vᵀ: β = V S⁺ Uᵀ W Y, so h = U S⁺ Vᵀ q; singular values below
        lstsq's default cut-off (machine eps · max(shape) · s_max) count as 0, as in np.linalg
        lstsq and pinv, so rank-deficient neighbourhoods get the same answer as Explauto's pinv.
        """
        # LAPACK's dgesdd straight from scipy: np.linalg.svd's overhead is ~4x for a 10 x 3.
        u, s, vt, info = dgesdd(weighted_design, full_matrices=0)
        if info != 0:
            u, s, vt = np.linalg.svd(weighted_design, full_matrices=False)
        if not len(s) or s[0] == 0.0:                # an all-zero design: β = 0
            return np.zeros(weighted_design.shape[0])
        cutoff = _EPS * max(weighted_design.shape) * s[0]
        inverse = 1.0 / np.maximum(s, cutoff)
        inverse[s <= cutoff] = 0.0
        return u @ (inverse * (vt @ query))

    @staticmethod
    def weights(distances, sigma, motor_dims):
        """Return Explauto's normalised Gaussian weights of the neighbour distances."""
        w = distances * distances
        w /= -2.0 * sigma * sigma                 # = -(d²) / (2σ²), bit for bit
        np.exp(w, out=w)
        total = w.sum()
        if total == 0.0:
            return np.full(len(distances), 1.0 / len(distances))
        w /= total
        small = w * total <= total * 1e-10 / motor_dims
        if small.any():
            w[small] = 0.0
        return w
