# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The sensory vector of an empty view: every value -1 (the paper's ``[-1] * 519``).

Perception returns it when no object is kept; the competence treats it apart (curiosity_core
.competence). A vector counts as "nothing seen" when every value is within NOTHING_SEEN_ATOL of
-1: an LWLR prediction from neighbours that all saw nothing reproduces -1 only up to rounding.
"""

import numpy as np

NOTHING_SEEN_VALUE = -1.0
NOTHING_SEEN_ATOL = 1e-6


def nothing_seen_vector(dimension):
    """Return the float32 vector of an empty view: ``dimension`` times -1."""
    return np.full(dimension, NOTHING_SEEN_VALUE, dtype=np.float32)


def is_nothing_seen(vector):
    """Return True when vector is the all -1 'nothing seen' vector."""
    vector = np.asarray(vector)
    return vector.size > 0 and bool(np.all(np.abs(vector - NOTHING_SEEN_VALUE)
                                           <= NOTHING_SEEN_ATOL))
