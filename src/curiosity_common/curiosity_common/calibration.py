# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Calibration bins, and the expected calibration error that a calibrated confidence would show.

One bin rule for every reader (WAC's evaluation, the run report): ``bins`` equal-width bins of
[0, 1], bin k holding [k / bins, (k + 1) / bins) and 1.0 in the last.

The ECE of a finite set of predictions is biased upwards: with ~60 held-out exemplars a run has,
a confidence that is exactly the probability of being right still shows an ECE of about 0.1,
from the luck of which predictions came out right. :func:`ece_if_calibrated` gives that floor
for the confidences at hand, exactly: each prediction right with probability its confidence,
independently, so that the number right in a bin is Poisson-binomial; a bin adds
E|right - sum of confidences| / n. A measured ECE near it is as good as these many predictions
can show.
"""

import numpy as np

CALIBRATION_BINS = 10


def bin_index(confidence, bins=CALIBRATION_BINS):
    """Return each confidence's bin, 0 .. bins - 1 (bin k: [k / bins, (k + 1) / bins))."""
    confidence = np.asarray(confidence, dtype=float)
    return np.clip((confidence * bins).astype(int), 0, bins - 1)


def ece_if_calibrated(confidence, bins=CALIBRATION_BINS):
    """Return the mean ECE of a perfectly calibrated confidence with these values; None if none."""
    confidence = np.clip(np.asarray(confidence, dtype=float).ravel(), 0.0, 1.0)
    n = len(confidence)
    if n == 0:
        return None
    index = bin_index(confidence, bins)
    total = 0.0
    for k in range(bins):
        member = confidence[index == k]
        if not len(member):
            continue
        pmf = np.ones(1)
        for p in member:                # the Poisson-binomial pmf of how many come out right
            pmf = np.convolve(pmf, (1.0 - p, p))
        total += float(np.dot(pmf, np.abs(np.arange(len(pmf)) - member.sum())))
    return total / n
