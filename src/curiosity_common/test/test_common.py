# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""What the packages agree on: status values, the object-in-view rule, run ids, nothing seen."""

import datetime
import pathlib
import re

from curiosity_common import motor, status
from curiosity_common.ground_truth import MIN_AREA_FRACTION, NONE, object_in_view
from curiosity_common.nothing_seen import is_nothing_seen, nothing_seen_vector
from curiosity_common.run_id import check_run_id, make_run_id
import numpy as np
import pytest


def _turn_msg_constants():
    from ament_index_python.packages import get_package_share_directory
    text = pathlib.Path(get_package_share_directory('curiosity_msgs'), 'msg',
                        'Turn.msg').read_text()
    return {name: int(value) for name, value in
            re.findall(r'^uint8 (STATUS_\w+)\s*=\s*(\d+)', text, re.MULTILINE)}


def test_status_values_are_turn_msg_constants():
    constants = _turn_msg_constants()
    assert constants and constants == {name: getattr(status, name) for name in constants}
    mine = {name for name in dir(status) if name.startswith('STATUS_')}
    assert mine == set(constants)


def test_object_in_view_is_the_largest_object_above_the_smallest_perception_keeps():
    assert object_in_view(['cat', 'elephant'], [0.05, 0.2]) == 'elephant'
    assert object_in_view(['cat'], [MIN_AREA_FRACTION / 2]) == NONE
    assert object_in_view(['cat'], [MIN_AREA_FRACTION]) == 'cat'
    assert object_in_view([], []) == NONE


def test_object_in_view_ties_go_to_the_name_that_sorts_first_whatever_the_order():
    assert object_in_view(['elephant', 'cat'], [0.1, 0.1]) == 'cat'
    assert object_in_view(['cat', 'elephant'], [0.1, 0.1]) == 'cat'


def test_object_in_view_refuses_lists_of_different_lengths():
    with pytest.raises(ValueError, match='2 object names but 1'):
        object_in_view(['cat', 'elephant'], [0.1])


def test_run_id_format():
    when = datetime.datetime(2026, 12, 14, 4, 15, 0, tzinfo=datetime.timezone.utc)
    assert make_run_id('experiment2', 0, when) == '20261214T041500Z_experiment2_s0'
    assert make_run_id('my preset!', 3, when) == '20261214T041500Z_my-preset-_s3'
    assert check_run_id('a_b.c-1') == 'a_b.c-1'
    for bad in ('', '..', 'a/b', 'a b'):
        with pytest.raises(ValueError, match='may hold only'):
            check_run_id(bad)


def test_nothing_seen_vector_and_its_test():
    vector = nothing_seen_vector(5)
    assert vector.dtype == np.float32 and vector.tolist() == [-1.0] * 5
    assert is_nothing_seen(vector) and is_nothing_seen(np.float32([-1, -0.9999999]))
    assert not is_nothing_seen([-1, 0.5]) and not is_nothing_seen([])


def test_motor_bounds_are_the_papers():
    assert motor.MOTOR_LOW == (-180.0, -80.0) and motor.MOTOR_HIGH == (180.0, 80.0)
    assert motor.AXIS_NAMES == ('rotation_deg', 'distance_mm')
