# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Learning progress of a region: Explauto's 'abs_deriv_smooth' measure.

Of the last progress_window competences of the region's points, in time order (v, n values):

    progress = |mean(v[n // 2:]) - mean(v[:n // 2])|,   0 when n <= 1

The newer half is the longer one when n is odd, as in Explauto.
"""

from math import fsum


def learning_progress(competences, window):
    """Return the progress of the last `window` values of competences (oldest first)."""
    # Plain floats and fsum: a window is at most a few dozen values, where numpy's per-call
    # overhead dominates; fsum is correctly rounded, so the result does not depend on order.
    recent = list(competences)[-window:]
    n = len(recent)
    if n <= 1:
        return 0.0
    half = n // 2
    return abs(fsum(recent[half:]) / (n - half) - fsum(recent[:half]) / half)
