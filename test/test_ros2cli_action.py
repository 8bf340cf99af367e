# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 action list|type|info|send_goal` against an ExecuteMotion server in another process."""

import re
import select
import signal
import subprocess
import time

import pytest
from test_ros2cli import (child_env, fixture_process, FIXTURES, ros2, ros2_command, ros2_until,
                          stop)

SERVER = FIXTURES / 'action_server.py'
SERVER_NODE = '/ros2cli_test_action_server'
ACTION = '/ros2cli_test/execute_motion'
TYPE = 'curiosity_msgs/action/ExecuteMotion'


def test_help_lists_the_action_verbs():
    assert re.search(r'^    action +Various action related sub-commands$', ros2('--help').stdout,
                     re.MULTILINE)
    result = ros2('action')
    assert result.returncode == 0, result.stderr
    for verb in ('info', 'list', 'send_goal', 'type'):
        assert verb in result.stdout
    usage = ' '.join(ros2('action', 'send_goal', '-h').stdout.split())
    assert 'the real ros2 waits for ever' in usage, usage


@pytest.fixture(scope='module')
def server(_localhost_dds):
    """Run the ExecuteMotion server for the whole module."""
    with fixture_process(SERVER, '--action', ACTION, what='action server') as proc:
        yield proc


def test_list_type_and_info_see_the_action(server):
    listed = ros2_until(lambda r: ACTION in r.stdout, 'action', 'list', '-t')
    assert f'{ACTION} [{TYPE}]' in listed.stdout.splitlines(), listed.stdout
    # Each call is a new process that waits briefly for discovery: on a busy machine it may
    # see the graph only on a second try (as a user would run it again).
    assert ACTION in ros2_until(lambda r: ACTION in r.stdout, 'action', 'list').stdout.split()
    count = ros2_until(lambda r: r.stdout.strip() not in ('', '0'), 'action', 'list', '-c')
    assert int(count.stdout) == len([line for line in listed.stdout.splitlines() if line])
    assert ros2_until(lambda r: TYPE in r.stdout, 'action', 'type', ACTION).stdout.strip() == TYPE
    info = ros2_until(lambda r: 'Action servers: 1' in r.stdout, 'action', 'info', ACTION)
    assert info.returncode == 0, info.stderr
    assert info.stdout.splitlines() == [f'Action: {ACTION}', 'Action clients: 0',
                                        'Action servers: 1', f'    {SERVER_NODE}'], info.stdout
    info = ros2_until(lambda r: SERVER_NODE in r.stdout, 'action', 'info', ACTION, '-t')
    assert f'    {SERVER_NODE} [{TYPE}]' in info.stdout.splitlines(), info.stdout
    missing = ros2('action', 'type', '/ros2cli_test/nothing', '--spin-time', '1')
    assert missing.returncode == 1 and 'Unknown action: /ros2cli_test/nothing' in missing.stderr


def test_send_goal_prints_the_goal_the_result_and_the_status(server):
    result = ros2('action', 'send_goal', ACTION, TYPE,
                  '{command: {rotation_deg: 30.0, distance_mm: 40.0}}')
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.startswith('Waiting for an action server to become available...\n'
                          'Sending goal:\n     command:\n  rotation_deg: 30.0\n'
                          '  distance_mm: 40.0\n'), out
    assert re.search(r'^Goal accepted with ID: [0-9a-f]{32}$', out, re.MULTILINE), out
    assert 'Feedback:' not in out
    assert 'Result:\n    error_code: 0 (ERROR_NONE)\n' in out
    assert 'executed:\n  rotation_deg: 30.0\n  distance_mm: 40.0\n' in out
    # The frame in the result is one line, not 230,400 (ours; --full-arrays prints them all).
    assert "  data: '<sequence type: uint8, length: 230400>'\n" in out, out
    assert len(out.splitlines()) < 60, len(out.splitlines())
    assert out.rstrip().endswith('Goal finished with status: SUCCEEDED'), out
    # 230,400 YAML lines take seconds to format (14 s seen on a busy machine).
    full = ros2('action', 'send_goal', ACTION, TYPE, '{command: {rotation_deg: 30.0}}',
                '--full-arrays', timeout=120)
    assert full.returncode == 0, full.stderr
    assert 'Result:\n    error_code: 0\n' in full.stdout
    assert full.stdout.count('  - 0\n') == 230400


def test_send_goal_with_feedback_echoes_each_feedback(server):
    result = ros2('action', 'send_goal', ACTION, 'curiosity_msgs/ExecuteMotion',
                  '{command: {rotation_deg: -45, distance_mm: 10}}', '--feedback')
    assert result.returncode == 0, result.stderr
    out = result.stdout
    assert out.count('Feedback:\n    phase: ') == 3, out
    for phase, name in ((1, 'TURNING'), (2, 'DRIVING'), (3, 'CAPTURING')):
        assert f'Feedback:\n    phase: {phase} (PHASE_{name})\nrotated_deg: -45.0\n' in out, out
    assert out.index('Feedback:') < out.index('Result:')
    assert 'Goal finished with status: SUCCEEDED' in out


def test_a_goal_out_of_bounds_is_rejected(server):
    result = ros2('action', 'send_goal', ACTION, TYPE, '{command: {rotation_deg: 500}}')
    assert result.returncode == 1
    assert 'Goal was rejected.' in result.stdout, result.stdout + result.stderr
    assert 'Result:' not in result.stdout


def test_ctrl_c_cancels_the_running_goal(server):
    proc = subprocess.Popen(ros2_command() + ['action', 'send_goal', ACTION, TYPE,
                                              '{command: {rotation_deg: 99}}', '--timeout', '10'],
                            env=child_env(), text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)
    lines = []
    try:
        for line in proc.stdout:    # the goal runs for 30 s: its acceptance comes well before
            lines.append(line)
            if line.startswith('Goal accepted with ID:'):
                break
        assert lines and lines[-1].startswith('Goal accepted'), ''.join(lines)
        # While the goal runs, the command's node is a client of the action.
        info = ros2_until(lambda r: 'Action clients: 1' in r.stdout, 'action', 'info', ACTION)
        assert re.search(r'^Action clients: 1\n    /_ros2cli_\d+$', info.stdout, re.MULTILINE), \
            info.stdout
    finally:
        out, err = stop(proc, signal.SIGINT)
    out = ''.join(lines) + out
    assert 'Canceling goal...\nGoal canceled.' in out, out + err
    assert proc.returncode == 130, out + err
    assert 'Traceback' not in err, err
    assert 'Result:' not in out
    # The server saw the cancel request (select: no hanging read when it did not).
    assert select.select([server.stdout], [], [], 5.0)[0], 'the server did not cancel'
    assert server.stdout.readline().strip() == 'canceled 99'


@pytest.mark.parametrize('args, error', [
    ((TYPE, '{command: {nope: 1}}'),
     "Failed to populate field: 'MotorCommand' has no field 'nope'"),
    ((TYPE, '{nope: 1}'), "Failed to populate field: 'ExecuteMotion_Goal' has no field 'nope'"),
    ((TYPE, '{command: [unclosed'), 'The passed value is not valid YAML: '),
    ((TYPE, '[1, 2]'), 'The passed value needs to be a dictionary in YAML format'),
    (('curiosity_msgs/action/Nope', '{}'), 'The passed action type is invalid'),
    (('std_msgs/msg/String', '{}'), 'The passed action type is invalid'),
])
def test_bad_input_is_a_one_line_error_not_a_traceback(server, args, error):
    result = ros2('action', 'send_goal', ACTION, *args)
    assert result.returncode == 1 and error in result.stderr, result.stderr
    assert len(result.stderr.splitlines()) == 1, result.stderr
    assert 'Traceback' not in result.stderr


def test_send_goal_to_an_absent_action_gives_up_after_the_timeout(_localhost_dds):
    started = time.monotonic()
    result = ros2('action', 'send_goal', '/ros2cli_test/absent', TYPE, '{}', '--timeout', '1.5')
    assert result.returncode == 1
    assert "action server '/ros2cli_test/absent' did not become available within 1.5 s" \
        in result.stderr
    assert time.monotonic() - started < 15
