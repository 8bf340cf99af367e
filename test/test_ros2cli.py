# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The venv's `ros2` command (tools/ros2cli) across real process boundaries.

A publisher process (ros2cli_fixtures/talker.py) runs per module; `ros2 topic/node/bag ...`
run as subprocesses against it, on this test session's own ROS_DOMAIN_ID and on localhost.
The child processes load the project's Fast DDS profile (ros2_ws/fastdds_profile.xml), so that a
late discovery reply costs 0.3 s instead of up to 3 s. Every child has a timeout and is stopped
by its pid.
"""

import ast
import contextlib
import json
import os
import pathlib
import re
import signal
import subprocess
import sys
import threading
import time

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[1]
SHIM = ROOT / 'tools' / 'ros2cli' / 'curiosity_ros2cli'
FIXTURES = ROOT / 'test' / 'ros2cli_fixtures'
TALKER = FIXTURES / 'talker.py'
PROFILE = ROOT / 'ros2_ws' / 'fastdds_profile.xml'
TALKER_NODE = 'ros2cli_test_talker'
MOTOR_TOPIC = '/ros2cli_test/motor'
RUN_TIMEOUT_S = 20.0


def ros2_command():
    """Return the venv's console script (python -m while a reinstall has it missing)."""
    script = pathlib.Path(sys.prefix) / 'bin' / 'ros2'
    return [str(script)] if script.exists() else [sys.executable, '-m', 'curiosity_ros2cli']


def child_env(**extra):
    """Environment of a child: the session's DDS settings, no deference, quick discovery."""
    env = dict(os.environ)
    env.pop('CURIOSITY_REAL_ROS2', None)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1',
               PYTHONUNBUFFERED='1', CURIOSITY_ROS2_NO_DEFER='1',
               FASTRTPS_DEFAULT_PROFILES_FILE=str(PROFILE))
    env.update(extra)
    return env


def ros2(*args, env=None, timeout=RUN_TIMEOUT_S):
    """Run `ros2 ARGS` to completion and return the CompletedProcess (text output)."""
    return subprocess.run(ros2_command() + [str(a) for a in args], env=env or child_env(),
                          capture_output=True, text=True, timeout=timeout)


def ros2_until(predicate, *args, deadline_s=10.0):
    """Rerun a graph query until its result satisfies `predicate` (discovery is asynchronous)."""
    end = time.monotonic() + deadline_s
    while True:
        result = ros2(*args)
        if predicate(result) or time.monotonic() > end:
            return result
        time.sleep(0.2)


def stop(proc, sig=signal.SIGINT, timeout=10.0):
    """Stop a child by its pid (signal, then kill) and return its (stdout, stderr)."""
    if proc.poll() is None:
        proc.send_signal(sig)
    try:
        return proc.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        proc.kill()
        return proc.communicate(timeout=5)


@contextlib.contextmanager
def spawn(cmd, env=None):
    """Start a child process; on leaving, make sure it is gone."""
    proc = subprocess.Popen([str(c) for c in cmd], env=env or child_env(), text=True,
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    try:
        yield proc
    finally:
        if proc.poll() is None:
            stop(proc, signal.SIGTERM, timeout=5)


class Watched:
    """A child whose stdout and stderr are read as they come, so a test can wait on them."""

    def __init__(self, cmd, env=None):
        """Start cmd; threads gather its output lines."""
        self.proc = subprocess.Popen([str(c) for c in cmd], env=env or child_env(), text=True,
                                     stdout=subprocess.PIPE, stderr=subprocess.PIPE)
        self._lines = {'out': [], 'err': []}
        self._changed = threading.Condition()
        self._open = 2
        self._threads = [threading.Thread(target=self._pump, args=(stream, key), daemon=True)
                         for key, stream in (('out', self.proc.stdout),
                                             ('err', self.proc.stderr))]
        for thread in self._threads:
            thread.start()

    def _pump(self, stream, key):
        for line in stream:
            with self._changed:
                self._lines[key].append(line)
                self._changed.notify_all()
        with self._changed:
            self._open -= 1
            self._changed.notify_all()

    def _texts(self):
        return ''.join(self._lines['out']), ''.join(self._lines['err'])

    def wait_for(self, predicate, timeout=RUN_TIMEOUT_S):
        """Wait until predicate(stdout, stderr) holds, the output ends or timeout; return it."""
        with self._changed:
            self._changed.wait_for(lambda: predicate(*self._texts()) or not self._open, timeout)
            return predicate(*self._texts())

    def stop(self, sig=signal.SIGINT, timeout=10.0):
        """Stop the child by its pid (signal, then kill); return its whole (stdout, stderr)."""
        if self.proc.poll() is None:
            self.proc.send_signal(sig)
        try:
            self.proc.wait(timeout=timeout)
        except subprocess.TimeoutExpired:
            self.proc.kill()
            self.proc.wait(timeout=5)
        for thread in self._threads:
            thread.join(timeout=5)
        with self._changed:
            return self._texts()


@contextlib.contextmanager
def watch(cmd, env=None):
    """Run a Watched child for the block; on leaving, make sure it is gone."""
    watched = Watched(cmd, env)
    try:
        yield watched
    finally:
        if watched.proc.poll() is None:
            watched.stop(signal.SIGTERM, timeout=5)


@contextlib.contextmanager
def fixture_process(script, *args, what=None):
    """Run a fixture script until the block ends; it must print 'ready' once it serves."""
    proc = subprocess.Popen([sys.executable, str(script), *map(str, args)], env=child_env(),
                            text=True, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    line = proc.stdout.readline()
    if line.strip() != 'ready':
        out, err = stop(proc, signal.SIGTERM)
        pytest.fail(f'{what or script.name} did not start: {line}{out}{err}')
    try:
        yield proc
    finally:
        stop(proc, signal.SIGTERM)


def start_talker(topic, kind, name, rate=20.0):
    """Start a talker child and wait for its 'ready' (publisher created)."""
    proc = subprocess.Popen(
        [sys.executable, str(TALKER), '--topic', topic, '--kind', kind, '--name', name,
         '--rate', str(rate)], env=child_env(), text=True, stdout=subprocess.PIPE,
        stderr=subprocess.PIPE)
    line = proc.stdout.readline()
    if line.strip() != 'ready':
        out, err = stop(proc, signal.SIGTERM)
        pytest.fail(f'talker did not start: {line}{out}{err}')
    return proc


@pytest.fixture(scope='module')
def talker(_localhost_dds):
    """Run a MotorCommand publisher on MOTOR_TOPIC at 20 Hz for the whole module."""
    proc = start_talker(MOTOR_TOPIC, 'motor', TALKER_NODE)
    try:
        yield proc
    finally:
        stop(proc, signal.SIGTERM)


# --- no graph needed -------------------------------------------------------------------------

def project_packages():
    """Name the Python packages of the project (src/): the shim may import none of them."""
    names = {'cozmo_bridge', 'curiosity', 'curiosity_bag', 'curiosity_bringup',
             'curiosity_common', 'curiosity_core', 'curiosity_msgs', 'curiosity_report',
             'grounding', 'perception'}
    names.update(p.parent.name for p in (ROOT / 'src').glob('*/package.xml'))
    names.update(p.parent.name for p in (ROOT / 'src').glob('*/*/__init__.py'))
    return names


def shim_imports_of(modules_code):
    """Run code in a fresh interpreter; return the project modules sys.modules then holds."""
    code = (f'{modules_code}\nimport json, sys\n'
            f'project = set(json.loads(sys.argv[1]))\n'
            'print(json.dumps(sorted(m for m in sys.modules if m.split(".")[0] in project)))')
    result = subprocess.run([sys.executable, '-c', code, json.dumps(sorted(project_packages()))],
                            env=child_env(), capture_output=True, text=True,
                            timeout=RUN_TIMEOUT_S)
    assert result.returncode == 0, result.stderr
    return json.loads(result.stdout.splitlines()[-1])


def test_the_venv_runs_the_shim_from_tools():
    import curiosity_ros2cli
    assert pathlib.Path(curiosity_ros2cli.__file__).resolve().parent == SHIM
    assert not (ROOT / 'ros2_ws' / 'ros2cli').exists()


def test_the_shim_imports_nothing_of_the_project():
    modules = sorted('curiosity_ros2cli.' + '.'.join(p.relative_to(SHIM).with_suffix('').parts)
                     for p in SHIM.rglob('*.py') if p.name not in ('__init__.py', '__main__.py'))
    assert 'curiosity_ros2cli.verbs.bag_reindex' in modules
    code = ''.join(f'import {m}\n' for m in modules)
    # Building the parser loads every command through its entry point, as `ros2` does.
    code += 'curiosity_ros2cli.main.build_parser()\n'
    assert shim_imports_of(code) == []


def _imported_names(path):
    """Yield every module name a shim file imports (relative imports resolved)."""
    package = ['curiosity_ros2cli', *path.relative_to(SHIM).parent.parts]
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            yield from (alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            base = package[:len(package) - node.level + 1] if node.level else []
            module = '.'.join(base + ([node.module] if node.module else []))
            yield module
            yield from (f'{module}.{alias.name}' for alias in node.names)


def test_no_module_of_the_shim_imports_main_or_the_project():
    # Registration goes one way: main finds the commands through entry points, the command
    # modules import curiosity_ros2cli.command and the helpers, never main. Imports inside
    # functions count too.
    project = project_packages()
    for path in sorted(SHIM.rglob('*.py')):
        names = set(_imported_names(path))
        if path.name != '__main__.py':
            assert 'curiosity_ros2cli.main' not in names, path
        assert not {n for n in names if n.split('.')[0] in project}, path


def test_commands_come_from_entry_points():
    from importlib import metadata
    found = {e.name: e.value for e in metadata.entry_points(group='curiosity_ros2cli.command')}
    assert found == {name: f'curiosity_ros2cli.verbs.{name}:add_command' for name in (
        'action', 'bag', 'daemon', 'interface', 'launch', 'node', 'param', 'pkg', 'run',
        'service', 'topic')}


def test_help_lists_commands_and_unknown_command_fails():
    result = ros2('--help')
    assert result.returncode == 0, result.stderr
    for command in ('action', 'bag', 'interface', 'node', 'param', 'pkg', 'run', 'service',
                    'topic'):
        assert command in result.stdout
    result = ros2('frobnicate')
    assert result.returncode == 2
    assert "unknown command 'frobnicate'" in result.stderr
    result = ros2('topic', 'frobnicate')
    assert result.returncode == 2 and "unknown command 'frobnicate'" in result.stderr
    result = ros2('topic')
    assert result.returncode == 0 and 'echo' in result.stdout


def test_defers_to_a_real_ros2(tmp_path):
    fake = tmp_path / 'opt_ros' / 'ros2'
    fake.parent.mkdir()
    fake.write_text('#!/bin/sh\necho "REAL ros2 $*"\n')
    fake.chmod(0o755)
    venv_bin = str(pathlib.Path(sys.prefix) / 'bin')
    env = child_env(PATH=os.pathsep.join([venv_bin, str(fake.parent), os.environ['PATH']]))
    env.pop('CURIOSITY_ROS2_NO_DEFER')
    result = ros2('topic', 'list', '-t', env=env)
    assert result.stdout == 'REAL ros2 topic list -t\n'
    env = child_env(CURIOSITY_REAL_ROS2=str(fake))
    env.pop('CURIOSITY_ROS2_NO_DEFER')
    assert ros2('pkg', 'list', env=env).stdout == 'REAL ros2 pkg list\n'
    # CURIOSITY_ROS2_NO_DEFER=1 (child_env's default) keeps the venv's own command.
    result = ros2('pkg', 'prefix', 'rclpy', env=child_env(CURIOSITY_REAL_ROS2=str(fake)))
    assert result.returncode == 0 and 'REAL' not in result.stdout


def test_run_and_pkg():
    result = ros2('run', 'no_such_package', 'x')
    assert result.returncode == 1
    assert result.stderr.strip() == "Package 'no_such_package' not found"
    result = ros2('run', 'rosidl_adapter', 'no_such_executable')
    assert result.returncode == 1 and result.stderr.strip() == 'No executable found'
    # --prefix goes before the executable, the rest (--ros-args too) is passed on.
    result = ros2('run', '--prefix', 'echo PREFIXED', 'rosidl_adapter', 'msg2idl.py', 'a',
                  '--ros-args', '-p', 'x:=1')
    assert result.returncode == 0, result.stderr
    words = result.stdout.split()
    assert words[0] == 'PREFIXED' and words[1].endswith('/lib/rosidl_adapter/msg2idl.py')
    assert words[2:] == ['a', '--ros-args', '-p', 'x:=1']
    result = ros2('pkg', 'executables', 'rosidl_adapter')
    assert 'rosidl_adapter msg2idl.py' in result.stdout.splitlines()
    assert 'curiosity_msgs' in ros2('pkg', 'list').stdout.split()
    result = ros2('pkg', 'prefix', 'no_such_package')
    assert result.returncode == 1 and 'Package not found' in result.stderr


def test_interface_show_list_and_proto():
    result = ros2('interface', 'show', 'curiosity_msgs/msg/Turn')
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith('# One action/perception turn')
    assert any(line.startswith('uint8 STATUS_OK = 0') for line in lines)
    # Nested types are expanded, one tab per level, without their comments.
    header = lines.index(next(x for x in lines if x.startswith('std_msgs/Header header')))
    assert lines[header + 1:header + 5] == [
        '\tbuiltin_interfaces/Time stamp', '\t\tint32 sec', '\t\tuint32 nanosec',
        '\tstring frame_id']
    goal = lines.index(next(x for x in lines if x.startswith('MotorCommand goal')))
    # Nested types lose their comments but, as in jazzy's ros2cli, keep a trailing comment's '#'.
    assert lines[goal + 1:goal + 3] == ['\tfloat64 rotation_deg  #', '\tfloat64 distance_mm   #']
    # --no-comments as jazzy's ros2cli prints it: a trailing comment's '#' stays behind
    # (ros2/ros2cli#769; test_ros2cli_more.py compares with upstream's own output).
    bare = ros2('interface', 'show', 'curiosity_msgs/msg/Turn', '--no-comments').stdout
    assert 'One action/perception turn' not in bare and '\n\n' not in bare
    assert re.search(r'^uint32 index +#$', bare, re.M), bare
    action = ros2('interface', 'show', 'curiosity_msgs/action/ExecuteMotion').stdout
    assert action.count('\n---\n') == 2
    listed = ros2('interface', 'list', '-m').stdout.splitlines()
    assert listed[0] == 'Messages:' and '    curiosity_msgs/msg/Turn' in listed
    assert 'curiosity_msgs/msg/MotorCommand' in ros2('interface', 'package',
                                                     'curiosity_msgs').stdout.split()
    proto = ros2('interface', 'proto', 'curiosity_msgs/msg/MotorCommand').stdout
    assert proto == '"rotation_deg: 0.0\ndistance_mm: 0.0\n"\n'
    result = ros2('interface', 'show', 'curiosity_msgs/msg/NoSuchType')
    assert result.returncode == 1 and 'NoSuchType' in result.stderr
    assert 'Traceback' not in result.stderr


def test_message_yaml_like_ros2_echo():
    from curiosity_msgs.msg import InterestTree, Observation
    from curiosity_ros2cli import msgutil
    msg = Observation(sensory_vector=[0.5, -1.0], encoder_name='dinov2')
    text = msgutil.message_to_yaml(msg)
    assert text.startswith("header:\n  stamp:\n    sec: 0\n    nanosec: 0\n  frame_id: ''\n")
    assert 'sensory_vector:\n- 0.5\n- -1.0\nencoder_name: dinov2\n' in text
    assert "sensory_vector: '<sequence type: float, length: 2>'" in msgutil.message_to_yaml(
        msg, no_arr=True)
    assert "- '...'" in msgutil.message_to_yaml(Observation(sensory_vector=[0.0] * 5),
                                                truncate_length=3)
    tree = msgutil.set_message_fields(InterestTree(), {
        'axis_names': ['rotation_deg', 'distance_mm'],
        'regions': [{'id': 2, 'lower_bounds': [1, 2]}], 'header': {'stamp': 'now'}})
    assert tree.regions[0].id == 2 and list(tree.regions[0].lower_bounds) == [1.0, 2.0]
    assert tree.header.stamp.sec > 0


def test_yaml_values_are_checked_against_their_field_types():
    from curiosity_msgs.msg import InterestTree
    from curiosity_ros2cli import msgutil
    from sensor_msgs.msg import CameraInfo, Image
    from std_msgs.msg import Byte, Float32, Int64, UInt64

    def refused(msg_class, values):
        with pytest.raises((TypeError, ValueError)) as info:
            msgutil.set_message_fields(msg_class(), values)
        return str(info.value)

    # The ends of each range fit, one past them does not.
    assert msgutil.set_message_fields(Int64(), {'data': -2**63}).data == -2**63
    assert msgutil.set_message_fields(UInt64(), {'data': 2**64 - 1}).data == 2**64 - 1
    assert refused(UInt64, {'data': 2**64}) == \
        'data: 18446744073709551616 is outside uint64 [0, 18446744073709551615]'
    assert refused(Int64, {'data': -2**63 - 1}) == ('data: -9223372036854775809 is outside '
                                                    'int64 [-9223372036854775808, '
                                                    '9223372036854775807]')
    image = msgutil.set_message_fields(Image(), {'width': 4294967295, 'data': [0, 255]})
    assert image.width == 4294967295 and list(image.data) == [0, 255]
    assert refused(Image, {'data': [-1]}) == 'data[0]: -1 is outside uint8 [0, 255]'
    assert msgutil.set_message_fields(Byte(), {'data': 255}).data == b'\xff'
    assert refused(Byte, {'data': 256}) == 'data: 256 is outside octet [0, 255]'
    # Floats: integers are fine, strings are not, float32 has a range.
    assert msgutil.set_message_fields(Float32(), {'data': 2}).data == 2.0
    assert refused(Float32, {'data': 'fast'}) == "data: 'fast' is not a number (float)"
    assert refused(Float32, {'data': 1.0e39}).startswith('data: 1e+39 is outside float [')
    # Fixed-size arrays need their length; elements of nested sequences name their index.
    assert refused(CameraInfo, {'k': [1.0, 2.0]}) == \
        'k: 2 values given where double[9] needs exactly 9'
    assert refused(CameraInfo, {'roi': {'width': -5}}) == \
        'roi.width: -5 is outside uint32 [0, 4294967295]'
    assert refused(InterestTree, {'regions': [{}, {'id': 1.5}]}).startswith(
        'regions[1].id: 1.5 is not an integer (')
    assert refused(InterestTree, {'regions': [{'lower_bounds': ['a']}]}) == \
        "regions[0].lower_bounds[0]: 'a' is not a number (double)"


def test_topic_pub_and_action_send_goal_refuse_values_that_do_not_fit(_localhost_dds):
    # The same parser fills `topic pub` messages and `action send_goal` goals.
    result = ros2('topic', 'pub', '--once', '/ros2cli_test/bad_pub', 'std_msgs/msg/UInt8',
                  '{data: 256}', '--max-wait-time-secs', '1')
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stderr.splitlines() == [
        'Failed to populate field: data: 256 is outside uint8 [0, 255]'], result.stderr
    result = ros2('action', 'send_goal', '/ros2cli_test/absent_motion',
                  'curiosity_msgs/action/ExecuteMotion',
                  '{command: {rotation_deg: ninety}, time_allowance: {sec: -1, nanosec: -1}}',
                  '--timeout', '1')
    assert result.returncode == 1, result.stdout + result.stderr
    assert result.stderr.splitlines() == [
        "Failed to populate field: command.rotation_deg: 'ninety' is not a number (double)"], \
        result.stderr
    result = ros2('action', 'send_goal', '/ros2cli_test/absent_motion',
                  'curiosity_msgs/action/ExecuteMotion', '{time_allowance: {nanosec: -1}}',
                  '--timeout', '1')
    assert result.stderr.splitlines() == [
        'Failed to populate field: time_allowance.nanosec: -1 is outside uint32 '
        '[0, 4294967295]'], result.stderr


# --- against the talker ------------------------------------------------------------------------

def test_topic_list_info_and_type(talker):
    result = ros2_until(lambda r: MOTOR_TOPIC in r.stdout, 'topic', 'list', '-t')
    assert f'{MOTOR_TOPIC} [curiosity_msgs/msg/MotorCommand]' in result.stdout.splitlines()
    result = ros2('topic', 'info', MOTOR_TOPIC)
    assert result.returncode == 0, result.stderr
    assert result.stdout == ('Type: curiosity_msgs/msg/MotorCommand\nPublisher count: 1\n'
                             'Subscription count: 0\n')
    verbose = ros2('topic', 'info', MOTOR_TOPIC, '-v').stdout
    assert f'Node name: {TALKER_NODE}' in verbose and 'Reliability: RELIABLE' in verbose
    assert ros2('topic', 'type', MOTOR_TOPIC).stdout == 'curiosity_msgs/msg/MotorCommand\n'
    result = ros2('topic', 'info', '/ros2cli_test/nothing', '--spin-time', '0.5')
    assert result.returncode == 1
    assert result.stderr.strip() == "Unknown topic '/ros2cli_test/nothing'"


def test_node_list_and_info(talker):
    result = ros2_until(lambda r: f'/{TALKER_NODE}' in r.stdout.split(), 'node', 'list')
    names = result.stdout.split()
    assert f'/{TALKER_NODE}' in names
    assert not any(n.startswith('/_') for n in names), 'hidden nodes are listed'
    assert any(n.startswith('/_ros2cli_') for n in ros2('node', 'list', '-a').stdout.split())
    info = ros2('node', 'info', f'/{TALKER_NODE}').stdout
    assert info.startswith(f'/{TALKER_NODE}\n  Subscribers:\n')
    publishers = info.split('  Publishers:\n')[1].split('  Service Servers:')[0]
    assert f'    {MOTOR_TOPIC}: curiosity_msgs/msg/MotorCommand' in publishers.splitlines()
    assert 'Service Servers:' in info and 'Action Servers:' in info
    result = ros2('node', 'info', '/no_such_node', '--spin-time', '0.5')
    assert result.returncode == 1 and "Unable to find node '/no_such_node'" in result.stderr


def test_topic_echo_once_detects_the_type(talker):
    result = ros2('topic', 'echo', MOTOR_TOPIC, '--once')
    assert result.returncode == 0, result.stderr
    lines = result.stdout.splitlines()
    assert lines[0].startswith('rotation_deg: ') and lines[1:] == ['distance_mm: -12.5', '---']
    result = ros2('topic', 'echo', MOTOR_TOPIC, '--once', '--field', 'distance_mm')
    assert result.stdout == '-12.5\n---\n'


def test_topic_hz(talker):
    with watch(ros2_command() + ['topic', 'hz', MOTOR_TOPIC, '--window', '10']) as hz:
        # A full window of 11 messages (10 intervals), then two more reports.
        hz.wait_for(lambda out, _: 'window: 11' in out and out.count('average rate: ') >= 3)
        out, err = hz.stop()
    assert hz.proc.returncode == 0, err
    reports = [line for line in out.splitlines() if line.startswith('average rate: ')]
    assert reports, out + err
    rate = float(reports[-1].split()[-1])
    assert 10.0 < rate < 30.0, out
    assert '\tmin: ' in out and ' std dev: ' in out and 'window: 11' in out


def test_topic_echo_once_waits_for_the_publisher_when_a_subscriber_showed_the_type(
        _localhost_dds):
    # Without a daemon the type of a topic can be known from a subscriber before its
    # publisher is: echo must not then subscribe volatile and miss a latched message.
    topic = '/ros2cli_test/latched'
    with fixture_process(FIXTURES / 'listener.py', f'{topic}=std_msgs/msg/String',
                         what='listener'):
        with watch(ros2_command() + ['topic', 'echo', topic, '--once', '--spin-time',
                                     '120']) as echo:
            # The echo is up (its hidden node in the graph) and can see the listener's type.
            ros2_until(lambda r: sum(n.startswith('/_ros2cli_') for n in r.stdout.split()) >= 2,
                       'node', 'list', '-a', deadline_s=60)
            with spawn(ros2_command() + ['topic', 'pub', topic, 'std_msgs/msg/String',
                                         'data: kept', '--once', '-w', '0',
                                         '--qos-durability', 'transient_local',
                                         '--keep-alive', '120']):   # published unmatched
                assert echo.wait_for(lambda out, _: '---' in out, timeout=120), echo.stop()
            out, err = echo.stop()
    assert out == 'data: kept\n---\n', err


def test_topic_pub_is_seen_by_echo(_localhost_dds):
    topic = '/ros2cli_test/pubbed'
    with spawn(ros2_command() + ['topic', 'echo', topic, 'std_msgs/msg/String', '--once']) as echo:
        result = ros2('topic', 'pub', topic, 'std_msgs/msg/String', 'data: from pub', '-t', '20',
                      '-r', '10', '-w', '1', '--max-wait-time-secs', '10')
        assert result.returncode == 0, result.stderr
        assert "publishing #1: std_msgs.msg.String(data='from pub')" in result.stdout
        out, err = echo.communicate(timeout=10)
    assert out == 'data: from pub\n---\n', err


# --- bags --------------------------------------------------------------------------------------

def test_bag_record_info_play(tmp_path, talker):
    topic = '/ros2cli_test/bagged'
    bag = tmp_path / 'bag'
    source = start_talker(topic, 'string', 'ros2cli_test_bag_source')
    try:
        with watch(ros2_command() + ['bag', 'record', '-o', bag, topic, MOTOR_TOPIC]) as rec:
            subscribed = rec.wait_for(lambda _, err: all(
                f"Subscribed to topic '{t}'" in err for t in (topic, MOTOR_TOPIC)))
            assert subscribed, rec.stop()
            # An echo that subscribed after the recorder has seen ten messages: the recorder
            # has had them too.
            with watch(ros2_command() + ['topic', 'echo', topic, 'std_msgs/msg/String']) as echo:
                assert echo.wait_for(lambda out, _: out.count('---\n') >= 10), echo.stop()
            out, err = rec.stop()
        assert rec.proc.returncode == 0, err
    finally:
        stop(source, signal.SIGTERM)
    assert (bag / 'metadata.yaml').is_file()

    info = ros2('bag', 'info', bag)
    assert info.returncode == 0, info.stderr
    lines = info.stdout.splitlines()
    assert 'Storage id:        mcap' in lines
    counts = {m.group(1): (m.group(2), int(m.group(3))) for m in re.finditer(
        r'Topic: (\S+) \| Type: (\S+) \| Count: (\d+) \| Serialization Format: cdr$',
        info.stdout, re.MULTILINE)}
    assert counts[topic][0] == 'std_msgs/msg/String' and counts[topic][1] > 5
    assert counts[MOTOR_TOPIC][0] == 'curiosity_msgs/msg/MotorCommand'
    total = int(next(x for x in lines if x.startswith('Messages:')).split()[1])
    assert total == counts[topic][1] + counts[MOTOR_TOPIC][1]

    # The source is gone: what echo sees on the topic now comes from the bag. A reliable echo
    # with a queue deeper than the bag acknowledges every message, and the player waits for
    # that before it exits (a best-effort one may miss some, and had no publisher to match).
    n = counts[topic][1]
    with watch(ros2_command() + ['topic', 'echo', topic, 'std_msgs/msg/String',
                                 '--qos-reliability', 'reliable',
                                 '--qos-depth', str(2 * n + 10)]) as echo:
        seen = ros2_until(lambda r: 'Publisher count: 0\nSubscription count: 1\n' in r.stdout,
                          'topic', 'info', topic)
        assert 'Subscription count: 1' in seen.stdout, seen.stdout + seen.stderr
        played = ros2('bag', 'play', bag, '--topics', topic, '--rate', '4',
                      '--wait-for-subscribers', '10', timeout=60)
        assert played.returncode == 0, played.stderr
        assert '[WARN]' not in played.stderr, played.stderr
        delivered = echo.wait_for(lambda out, _: out.count('---\n') >= n, timeout=20)
        out, err = echo.stop()
    assert delivered, f"{out.count('---')} of {n} messages echoed: {err}"
    assert out.startswith('data: hello ')


def test_corrupt_or_missing_bags_fail_cleanly(tmp_path):
    garbage = tmp_path / 'garbage.mcap'
    garbage.write_bytes(b'not an mcap file at all')
    broken = tmp_path / 'broken'
    broken.mkdir()
    (broken / 'metadata.yaml').write_text('rosbag2_bagfile_information: {version: 9\n')
    (broken / 'broken_0.mcap').write_bytes(b'\x89MCAP0\r\n' + b'\0' * 40)
    for args in (('info', garbage), ('info', broken), ('play', broken),
                 ('info', tmp_path / 'missing')):
        result = ros2('bag', *args)
        assert result.returncode == 1, args
        assert 'Traceback' not in result.stderr, result.stderr
        assert len(result.stderr.strip().splitlines()) == 1, result.stderr
        assert result.stdout == ''
