# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The calibration bins and the ECE a calibrated confidence would show (exact, then sampled)."""

from curiosity_common.calibration import bin_index, ece_if_calibrated
import numpy as np
import pytest


def test_bins_are_equal_width_with_one_in_the_last():
    assert bin_index([0.0, 0.05, 0.1, 0.55, 0.9999, 1.0]).tolist() == [0, 0, 1, 5, 9, 9]


def test_exact_values_on_small_cases():
    assert ece_if_calibrated([]) is None
    assert ece_if_calibrated([1.0, 1.0, 0.0]) == 0.0          # certain either way: no luck
    assert ece_if_calibrated([0.5]) == pytest.approx(0.5)     # |0 - 0.5| or |1 - 0.5|
    # Two at 0.5 in one bin: 0, 1 or 2 right with 1/4, 1/2, 1/4; E|S - 1| = 1/2, over n = 2.
    assert ece_if_calibrated([0.5, 0.5]) == pytest.approx(0.25)
    # In two bins each bin counts alone: 0.15 (E|S - 0.15| = 2 * 0.15 * 0.85) and 0.85 alike.
    assert ece_if_calibrated([0.15, 0.85]) == pytest.approx(2 * 0.15 * 0.85)


def test_it_is_what_sampling_a_calibrated_confidence_gives():
    rng = np.random.default_rng(3)
    confidence = rng.uniform(0.2, 0.95, 60)
    index = bin_index(confidence)
    samples = []
    for _ in range(4000):
        right = rng.random(60) < confidence
        samples.append(sum(abs(right[index == k].sum() - confidence[index == k].sum())
                           for k in range(10)) / 60)
    assert ece_if_calibrated(confidence) == pytest.approx(np.mean(samples), abs=0.003)
    assert 0.08 < ece_if_calibrated(confidence) < 0.16    # the floor a 60-exemplar run meets
