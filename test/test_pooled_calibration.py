# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""bench/pooled_calibration.py: pooling the recorded predictions of a sweep's seeds."""

from conftest import bench_module
from curiosity_common.calibration import ece_if_calibrated
from grounding.evaluation import expected_calibration_error
import numpy as np
import pytest

pooled_calibration = bench_module('pooled_calibration')


def _runs(rng, n_runs, n, over=0.0):
    """Return runs whose predictions are right with probability p, each claiming p + over."""
    out = []
    for _ in range(n_runs):
        p = rng.uniform(0.2, 0.8, size=n)
        right = rng.random(n) < p
        out.append((np.clip(p + over, 0, 1), right))
    return out


def test_pooling_is_the_evaluation_of_all_predictions_together():
    runs = _runs(np.random.default_rng(0), 5, 60)
    figures = pooled_calibration.pooled(runs)
    confidence = np.concatenate([c for c, _ in runs])
    right = np.concatenate([r for _, r in runs])
    assert figures['runs'] == 5 and figures['predictions'] == 300
    assert figures['ece'] == expected_calibration_error(confidence, right)
    assert figures['floor'] == pytest.approx(ece_if_calibrated(confidence))
    assert figures['mean_run_ece'] == pytest.approx(
        np.mean([expected_calibration_error(c, r) for c, r in runs]))
    assert figures['accuracy'] == pytest.approx(right.mean())


def test_a_calibrated_confidence_pooled_comes_near_its_floor_an_overconfident_one_does_not():
    rng = np.random.default_rng(1)
    calibrated = [pooled_calibration.pooled(_runs(rng, 5, 60)) for _ in range(40)]
    # One run's ECE is biased upwards; pooling five lowers both the ECE and its floor.
    assert np.mean([f['ece'] for f in calibrated]) < np.mean([f['mean_run_ece']
                                                              for f in calibrated])
    assert np.mean([f['ece'] for f in calibrated]) == pytest.approx(
        np.mean([f['floor'] for f in calibrated]), abs=0.01)
    over = pooled_calibration.pooled(_runs(rng, 5, 60, over=0.2))
    assert over['ece'] > over['floor'] + 0.1


def test_runs_without_predictions_are_left_out_and_none_gives_no_row():
    rng = np.random.default_rng(2)
    empty = (np.array([]), np.array([], dtype=bool))
    assert pooled_calibration.pooled([empty]) is None
    assert pooled_calibration.pooled([empty] + _runs(rng, 2, 30))['runs'] == 2


def test_a_folder_without_finished_runs_is_a_clear_error(tmp_path, capsys):
    with pytest.raises(SystemExit):
        pooled_calibration.main([str(tmp_path)])
    assert 'no finished run with a report' in capsys.readouterr().err
