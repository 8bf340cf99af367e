# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 service list|type|find|call` against a SetBool server in another process."""

import signal
import time

import pytest
from test_ros2cli import fixture_process, FIXTURES, ros2, ros2_command, ros2_until, watch

SERVER = FIXTURES / 'server.py'
SERVICE = '/ros2cli_test/set_bool'
TYPE = 'std_srvs/srv/SetBool'


@pytest.fixture(scope='module')
def server(_localhost_dds):
    """Run the SetBool server for the whole module."""
    with fixture_process(SERVER, '--service', SERVICE, what='server') as proc:
        yield proc


def test_list_type_and_find_see_the_service(server):
    listed = ros2_until(lambda r: SERVICE in r.stdout, 'service', 'list', '-t')
    assert f'{SERVICE} [{TYPE}]' in listed.stdout.splitlines(), listed.stdout
    # The node's parameter services are there too, as in the real ros2.
    assert '/ros2cli_test_server/get_parameters [rcl_interfaces/srv/GetParameters]' \
        in listed.stdout
    # Each call is a new process that discovers the graph again: on a busy machine one call's
    # default spin time can pass before it sees anything (0 counted, beside another make test).
    expected = len([line for line in listed.stdout.splitlines() if line])
    count = ros2_until(lambda r: r.stdout.strip() == str(expected), 'service', 'list', '-c')
    assert int(count.stdout) == expected
    assert ros2_until(lambda r: r.stdout.strip() == TYPE, 'service', 'type',
                      SERVICE).stdout.strip() == TYPE
    for name in (TYPE, 'std_srvs/SetBool'):
        assert SERVICE in ros2_until(lambda r: SERVICE in r.stdout.split(), 'service', 'find',
                                     name).stdout.split()
    missing = ros2('service', 'type', '/ros2cli_test/nothing', '--spin-time', '1')
    assert missing.returncode == 1 and 'Unknown service: /ros2cli_test/nothing' in missing.stderr


def test_call_sends_the_yaml_values_and_prints_the_response(server):
    result = ros2('service', 'call', SERVICE, TYPE, '{data: true}')
    assert result.returncode == 0, result.stderr
    assert 'requester: making request: std_srvs.srv.SetBool_Request(data=True)' \
        in result.stdout
    assert "response:\nstd_srvs.srv.SetBool_Response(success=True, message='got True (#" \
        in result.stdout
    result = ros2('service', 'call', SERVICE, 'std_srvs/SetBool')    # defaults: data false
    assert 'SetBool_Response(success=False' in result.stdout, result.stdout + result.stderr


@pytest.mark.parametrize('args, error', [
    ((TYPE, '{nope: 1}'), "Failed to populate field: 'SetBool_Request' has no field 'nope'"),
    ((TYPE, '{data: [unclosed'), 'The passed value is not valid YAML'),
    ((TYPE, '[1, 2]'), 'The passed value needs to be a dictionary in YAML format'),
    (('std_srvs/srv/Nope',), 'The passed service type is invalid'),
    (('std_msgs/msg/String',), 'The passed service type is invalid'),
])
def test_bad_input_is_an_error_message_not_a_traceback(server, args, error):
    result = ros2('service', 'call', SERVICE, *args)
    assert result.returncode == 1 and error in result.stderr, result.stderr
    assert 'Traceback' not in result.stderr


PERCEIVE = 'curiosity_msgs/srv/Perceive'


@pytest.mark.parametrize('values, error', [
    ('{frame: {width: -1}}', 'frame.width: -1 is outside uint32 [0, 4294967295]'),
    ('{frame: {width: 99999999999}}',
     'frame.width: 99999999999 is outside uint32 [0, 4294967295]'),
    ('{frame: {width: 1.5}}', 'frame.width: 1.5 is not an integer (uint32)'),
    ("{frame: {width: '640'}}", "frame.width: '640' is not an integer (uint32)"),
    ('{frame: {width: true}}', 'frame.width: true is not an integer (uint32)'),
    ('{frame: {data: [1, 300]}}', 'frame.data[1]: 300 is outside uint8 [0, 255]'),
    ('{frame: {data: abc}}', "frame.data: 'abc' is not a list of uint8"),
    ('{frame: {header: {stamp: {sec: 2147483648}}}}',
     'frame.header.stamp.sec: 2147483648 is outside int32 [-2147483648, 2147483647]'),
    ('{frame: {encoding: [rgb8]}}', "frame.encoding: ['rgb8'] is not a string"),
    ('{attach_frame: 2}', 'attach_frame: 2 is not a boolean (true or false)'),
    ('{frame: 3}', "frame: Value '3' is expected to be a dictionary but is a int"),
    ('{frame: {nope: 1}}', "'Image' has no field 'nope'"),
])
def test_a_value_that_does_not_fit_its_field_is_refused_before_the_call(
        _localhost_dds, values, error):
    # Before: -1 ended in an OverflowError traceback at the call, 99999999999 was sent wrapped
    # (1215752191), 1.5 and true as 1. Nobody serves the name: the check comes first.
    result = ros2('service', 'call', '/ros2cli_test/perceive', PERCEIVE, values, '--timeout', '1')
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stderr.splitlines() == [f'Failed to populate field: {error}'], result.stderr
    assert 'making request' not in result.stdout


def test_call_of_an_absent_service_gives_up_after_the_timeout(_localhost_dds):
    started = time.monotonic()
    result = ros2('service', 'call', '/ros2cli_test/absent', TYPE, '--timeout', '1.5')
    assert result.returncode == 1
    assert "service '/ros2cli_test/absent' did not become available within 1.5 s" \
        in result.stderr
    assert time.monotonic() - started < 15


def test_call_at_a_rate_repeats_until_ctrl_c(server):
    with watch(ros2_command() + ['service', 'call', SERVICE, TYPE, '{data: true}',
                                 '-r', '10']) as call:
        call.wait_for(lambda out, _: out.count('response:') >= 3)
        out, err = call.stop(signal.SIGINT)
    assert call.proc.returncode == 0, err
    assert out.count('response:') >= 3 and 'Traceback' not in err, out + err
