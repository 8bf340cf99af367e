# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The venv's `ros2 param` against a real node process.

One node with parameters of each kind (ros2cli_fixtures/params_node.py) runs for the module;
`ros2 param list|get|set|describe|dump` run as subprocesses against it, on this test session's
own ROS_DOMAIN_ID and on localhost.
"""

import pytest
from rclpy.parameter import parameter_dict_from_yaml_file
from test_ros2cli import fixture_process
from test_ros2cli import FIXTURES
from test_ros2cli import ros2
import yaml

PARAMS_NODE = FIXTURES / 'params_node.py'
NODE = '/ros2cli_test_params'


@pytest.fixture(scope='module')
def params_node(_localhost_dds):
    """Run the parameter node for the whole module."""
    with fixture_process(PARAMS_NODE, what='params node') as proc:
        yield proc


def ok(*args):
    """Run `ros2 param ARGS`, expect success and return its stdout."""
    result = ros2('param', *args)
    assert result.returncode == 0, (result.stdout, result.stderr)
    assert 'Traceback' not in result.stderr, result.stderr
    return result.stdout


def fails(*args):
    """Run `ros2 param ARGS`, expect exit 1 without a traceback; return stdout + stderr."""
    result = ros2('param', *args)
    assert result.returncode == 1, (result.stdout, result.stderr)
    assert 'Traceback' not in result.stderr, result.stderr
    return result.stdout + result.stderr


def test_list_one_node_and_every_node(params_node):
    out = ok('list', NODE)
    names = out.splitlines()
    for name in ('enabled', 'gain', 'limits.speed_mm_s', 'max_steps', 'mode', 'names',
                 'retries', 'robot_id', 'use_sim_time'):
        assert f'  {name}' in names
    assert names == sorted(names) and not any(n.endswith(':') for n in names)

    out = ok('list')
    lines = out.splitlines()
    assert f'{NODE}:' in lines
    start = lines.index(f'{NODE}:')
    assert lines[start + 1:start + 3] == ['  enabled', '  gain']

    out = ok('list', NODE, '--param-type', '--filter', '^m')
    assert out.splitlines() == ['  max_steps (type: integer)', '  mode (type: string)']


def test_get_each_type(params_node):
    assert ok('get', NODE, 'robot_id') == 'String value is: cozmo-1\n'
    assert ok('get', 'ros2cli_test_params', 'max_steps') == 'Integer value is: 300\n'
    assert ok('get', NODE, 'gain') == 'Double value is: 0.1\n'
    assert ok('get', NODE, 'enabled') == 'Boolean value is: True\n'
    assert ok('get', NODE, 'names') == "String values are: ['a', 'b']\n"
    assert ok('get', NODE, 'gain', '--hide-type') == '0.1\n'


def test_set_and_get_back(params_node):
    assert ok('set', NODE, 'mode', 'experiment2') == 'Set parameter successful\n'
    assert ok('get', NODE, 'mode') == 'String value is: experiment2\n'
    assert ok('set', NODE, 'retries', '7') == 'Set parameter successful\n'
    assert ok('get', NODE, 'retries') == 'Integer value is: 7\n'
    ok('set', NODE, 'limits.speed_mm_s', '80.5')
    assert ok('get', NODE, 'limits.speed_mm_s') == 'Double value is: 80.5\n'
    ok('set', NODE, 'names', '[x, y, z]')
    assert ok('get', NODE, 'names') == "String values are: ['x', 'y', 'z']\n"


def test_set_rejected_with_the_reason(params_node):
    out = fails('set', NODE, 'retries', '-1')
    assert 'Setting parameter failed: retries must not be negative' in out
    out = fails('set', NODE, 'max_steps', '5000')
    assert 'Setting parameter failed' in out and 'max_steps' in out
    out = fails('set', NODE, 'robot_id', 'cozmo-2')
    assert 'Setting parameter failed' in out and 'read-only' in out
    out = fails('set', NODE, 'max_steps', 'lots')
    assert 'Setting parameter failed' in out
    assert ok('get', NODE, 'robot_id') == 'String value is: cozmo-1\n'
    assert ok('get', NODE, 'max_steps') == 'Integer value is: 300\n'


def test_describe_shows_ranges_and_description(params_node):
    out = ok('describe', NODE, 'max_steps', 'gain', 'robot_id')
    assert ('Parameter name: max_steps\n'
            '  Type: integer\n'
            '  Description: Steps before a run stops\n'
            '  Constraints:\n'
            '    Min value: 0\n'
            '    Max value: 1000\n'
            '    Step: 1\n') in out
    assert ('Parameter name: gain\n'
            '  Type: double\n'
            '  Description: Controller gain\n'
            '  Constraints:\n'
            '    Min value: 0.0\n'
            '    Max value: 1.0\n'
            'Parameter name: robot_id\n') in out
    assert '    Read only: true\n' in out
    assert 'Parameter not found: nope' in fails('describe', NODE, 'gain', 'nope')


def test_dump_is_a_params_file(params_node, tmp_path):
    ok('set', NODE, 'enabled', 'false')
    out = ok('dump', NODE)
    assert out.startswith(f'{NODE}:\n  ros__parameters:\n')
    dumped = yaml.safe_load(out)
    params = dumped[NODE]['ros__parameters']
    assert params['robot_id'] == 'cozmo-1' and params['enabled'] is False
    assert params['max_steps'] == 300 and params['gain'] == 0.1
    assert isinstance(params['limits']['speed_mm_s'], float)
    path = tmp_path / 'params.yaml'
    path.write_text(out)
    loaded = parameter_dict_from_yaml_file(str(path), target_nodes=[NODE])
    assert loaded['robot_id'].value.string_value == 'cozmo-1'
    assert 'limits.speed_mm_s' in loaded


def test_unknown_node_and_unknown_parameter(params_node):
    assert 'Parameter not set.' in fails('get', NODE, 'no_such_parameter')
    for args in (('get', '/no_such_node', 'mode'), ('list', '/no_such_node'),
                 ('set', '/no_such_node', 'mode', 'x'), ('dump', '/no_such_node'),
                 ('describe', '/no_such_node', 'mode')):
        assert 'Node not found' in fails(*args, '--spin-time', '1')
