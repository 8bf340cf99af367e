# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""What the packages agree on: status values, the object-in-view rule, run ids, nothing seen."""

import datetime
import pathlib
import re

from curiosity_common import motor, status
from curiosity_common.discovery import discovery_settings, this_host_only, what_to_check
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


def test_discovery_settings_name_domain_range_peers_and_server():
    env = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '10.0.0.2;10.0.0.3'}
    assert discovery_settings(7, env) == ('ROS_DOMAIN_ID 7, discovery range LOCALHOST, static '
                                          'peers 10.0.0.2, 10.0.0.3')
    assert 'can both hosts reach each other' in what_to_check(env)
    assert discovery_settings(0, {'ROS_DISCOVERY_SERVER': '10.0.0.9:11811'}) == (
        'ROS_DOMAIN_ID 0, discovery range unset (SUBNET), no static peers, discovery server '
        '10.0.0.9:11811')
    local = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '127.0.0.1'}
    assert 'needs ROS_STATIC_PEERS or SUBNET' in what_to_check(local)
    assert 'finds no other' in what_to_check({'ROS_AUTOMATIC_DISCOVERY_RANGE': 'OFF'})


def test_this_host_only_drops_wide_settings_and_the_multi_host_profile():
    wide = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'SUBNET', 'ROS_STATIC_PEERS': '10.0.0.2',
            'ROS_DISCOVERY_SERVER': '10.0.0.9:11811', 'FASTDDS_BUILTIN_TRANSPORTS': 'LARGE_DATA',
            'FASTRTPS_DEFAULT_PROFILES_FILE': '/ws/fastdds_profile_large_data.xml', 'HOME': '/h'}
    env = this_host_only(wide, 42)
    assert env == {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '127.0.0.1',
                   'ROS_DOMAIN_ID': '42', 'HOME': '/h',
                   'FASTRTPS_DEFAULT_PROFILES_FILE': '/ws/fastdds_profile.xml'}
    own = {'FASTRTPS_DEFAULT_PROFILES_FILE': '/mine/profile.xml'}      # a user's own is kept
    assert this_host_only(own, 1)['FASTRTPS_DEFAULT_PROFILES_FILE'] == '/mine/profile.xml'


def test_a_turn_much_slower_than_the_median_names_the_phase_that_waited():
    from types import SimpleNamespace

    from curiosity_common.slow_turns import SlowTurns

    def turn(index, motion, status=0):
        return SimpleNamespace(index=index, status=status, motion_time_s=motion,
                               perception_time_s=0.02, model_time_s=0.01)

    watch = SlowTurns(factor=5.0, floor_s=1.0, warm_up=5)
    assert [watch.check(turn(i, 0.05)) for i in range(5)] == [None] * 5     # warming up
    assert watch.check(turn(5, 0.3)) is None            # slower, but under the floor
    assert watch.check(turn(6, 9.0, status=2)) is None  # a failed turn has its own warning
    line = watch.check(turn(7, 3.05))
    assert line.startswith('turn 7 took 3.08 s, 38x the median 0.08 s of the last 6 turns; '
                           'it waited in motion (goal sent to result)'), line
    assert 'perception 0.02 s' in line
