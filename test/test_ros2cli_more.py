# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The venv's `ros2`: the verbs added after the first 35 (issue 14), against upstream's output.

`param load|delete` against a parameter node, `topic bw` and `topic echo --timeout|-i` against a
talker, `bag info -t|-v` of a bag with a recorded service, `daemon`, and `interface show` and
`--flow-style`/`--csv` compared with upstream jazzy: the interface_show/ fixtures were recorded
with ros2interface's show.py (jazzy), the YAML and CSV expectations come from rosidl_runtime_py
(jazzy)'s convert.py run on the same messages.
"""

import re
import subprocess
import time

import pytest
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer
from test_ros2cli import child_env
from test_ros2cli import fixture_process
from test_ros2cli import FIXTURES
from test_ros2cli import ros2
from test_ros2cli import ros2_command
from test_ros2cli import RUN_TIMEOUT_S
from test_ros2cli import start_talker
from test_ros2cli import stop
from test_ros2cli import watch
import yaml

PARAMS_NODE = FIXTURES / 'params_more_node.py'
NODE = '/ros2cli_test_params_more'
TOPIC = '/ros2cli_more/motor'
SHOWN = FIXTURES / 'interface_show'


def ok(*args, **kwargs):
    """Run `ros2 ARGS`, expect exit 0 without a traceback; return the CompletedProcess."""
    result = ros2(*args, **kwargs)
    assert result.returncode == 0, (result.stdout, result.stderr)
    assert 'Traceback' not in result.stderr, result.stderr
    return result


def fails(*args):
    """Run `ros2 ARGS`, expect exit 1 without a traceback; return its stderr."""
    result = ros2(*args)
    assert result.returncode == 1, (result.stdout, result.stderr)
    assert 'Traceback' not in result.stderr, result.stderr
    return result.stderr


# --- no graph needed -------------------------------------------------------------------------

def test_daemon_says_there_is_none_and_exits_0():
    assert ok('daemon', 'stop').stdout == 'The daemon is not running\n'
    assert ok('daemon', 'status').stdout == 'The daemon is not running\n'
    assert 'no daemon' in ok('daemon', 'start').stdout


def _recorded_cases():
    for path in sorted(SHOWN.glob('*.txt')):
        parts = path.stem.split('.')
        flag = parts[3] if len(parts) > 3 else ''
        yield '/'.join(parts[:3]), flag, path


@pytest.mark.parametrize('type_name,flag,path', list(_recorded_cases()),
                         ids=lambda value: getattr(value, 'name', None) or str(value))
def test_interface_show_is_upstreams(type_name, flag, path):
    from curiosity_ros2cli.verbs import interface
    lines = list(interface.definition_lines(type_name, all_comments=flag == 'all-comments',
                                            no_comments=flag == 'no-comments'))
    assert ''.join(line + '\n' for line in lines) == path.read_text()


def test_interface_show_on_the_command_line():
    # '-' reads the name from a pipe; jazzy's quirks stay: a bare '#' line and the '#' of a
    # trailing comment survive --no-comments (ros2/ros2cli#769), blank lines have no indent.
    result = subprocess.run(ros2_command() + ['interface', 'show', '-', '--no-comments'],
                            input='sensor_msgs/msg/Range\n', env=child_env(), capture_output=True,
                            text=True, timeout=RUN_TIMEOUT_S)
    assert result.returncode == 0, result.stderr
    assert result.stdout == (SHOWN / 'sensor_msgs.msg.Range.no-comments.txt').read_text()
    stderr = fails('interface', 'show', 'std_msgs/String')
    assert stderr == "Invalid name 'std_msgs/String'. Expected three parts separated by '/'\n"
    stderr = fails('interface', 'show', 'std_msgs/msg/NoSuchType')
    assert re.fullmatch(r"Could not find the interface '/\S+/share/std_msgs/msg/NoSuchType\.idl'"
                        r'\n', stderr), stderr


def test_interface_proto_of_a_service_and_an_action_and_package_filters():
    assert ok('interface', 'proto', 'std_srvs/srv/SetBool').stdout == '"data: false\n"\n'
    goal = ok('interface', 'proto', 'curiosity_msgs/action/ExecuteMotion').stdout
    assert goal.startswith('"command:\n  rotation_deg: 0.0\n')
    assert ok('interface', 'package', 'std_srvs', '-s').stdout.split() == [
        'std_srvs/srv/Empty', 'std_srvs/srv/SetBool', 'std_srvs/srv/Trigger']


def _array_message():
    from std_msgs.msg import Float32MultiArray, MultiArrayDimension
    msg = Float32MultiArray(data=[0.1, -2.0])
    msg.layout.dim = [MultiArrayDimension(label='x', size=2, stride=2)]
    return msg


def test_flow_style_and_csv_are_upstreams():
    from curiosity_ros2cli import msgutil
    from curiosity_ros2cli.verbs import topic_echo
    from sensor_msgs.msg import JointState
    from std_msgs.msg import ByteMultiArray
    msg = _array_message()
    # Upstream's mappings stay in block style: only the lists flow.
    assert msgutil.message_to_yaml(msg, flow_style=True) == (
        'layout:\n  dim: [{label: x, size: 2, stride: 2}]\n  data_offset: 0\n'
        'data: [0.10000000149011612, -2.0]\n')
    assert msgutil.message_to_yaml(msg) == (
        'layout:\n  dim:\n  - label: x\n    size: 2\n    stride: 2\n  data_offset: 0\n'
        'data:\n- 0.10000000149011612\n- -2.0\n')
    assert topic_echo.message_to_csv(msg) == 'x,2,2,0,0.10000000149011612,-2.0'
    # A comma only after a non-empty text: an empty leading array leaves no column; an
    # empty field later does; bytes print as Python writes them.
    joints = JointState(name=['', 'a'], position=[1.0, 2.0, 3.0])
    assert topic_echo.message_to_csv(joints) == '0,0,,a,1.0,2.0,3.0,,'
    assert topic_echo.message_to_csv(joints, truncate_length=2, no_str=True) == \
        '0,0,<string length: <0>>,<string length: <0>>,<string length: <1>>,1.0,2.0,...,,'
    assert topic_echo.message_to_csv(ByteMultiArray(data=[b'a', b'\x01'])) == \
        "0,b'a',b'\\x01'"


def test_bandwidth_meter_is_upstreams_arithmetic():
    from curiosity_ros2cli.verbs.topic_bw import BandwidthMeter
    meter = BandwidthMeter(window=3)
    meter.add(100, now=10.0)
    assert meter.report(now=10.5) is None  # one message is no rate
    for stamp, size in ((10.5, 200), (11.0, 300), (11.5, 400)):
        meter.add(size, now=stamp)
    # The window holds the last three (200, 300, 400 B from t=10.5): 900 B over 1 s.
    assert meter.report(now=11.5) == (
        '900 B/s from 3 messages\n\tMessage size mean: 300 B min: 200 B max: 400 B')
    big = BandwidthMeter()
    big.add(82110, now=0.0)
    big.add(82110, now=0.1)
    assert big.report(now=0.2) == (
        '821.10 KB/s from 2 messages\n\tMessage size mean: 82.11 KB min: 82.11 KB '
        'max: 82.11 KB')
    big.add(2_000_000, now=0.2)
    assert big.report(now=0.4) == ('5.41 MB/s from 3 messages\n\tMessage size mean: 0.72 MB '
                                   'min: 0.08 MB max: 2.00 MB')


# --- bags with a recorded service ------------------------------------------------------------

T0 = 1_700_000_000 * 10**9
CHAT = '/ros2cli_more/chat'
SERVICE = '/ros2cli_more/reset'


def _write_service_bag(path):
    from curiosity_ros2cli import bagtypes
    from rclpy.serialization import serialize_message
    from std_srvs.srv import Trigger
    store = bagtypes.new_typestore()
    string = store.types['std_msgs/msg/String']
    with Writer(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        chat = writer.add_connection(CHAT, 'std_msgs/msg/String', typestore=store)
        events = writer.add_connection(
            SERVICE + '/_service_event', 'std_srvs/srv/Trigger_Event',
            msgdef='service_msgs/ServiceEventInfo info', rihs01='RIHS01_' + '0' * 64)
        for i in range(3):
            writer.write(chat, T0 + i * 10**8, store.serialize_cdr(
                string(data=f'chat {i}'), 'std_msgs/msg/String'))
        # Two calls seen at both ends (4 events each), a third whose request alone was sent:
        # 3 requests, 2 responses, 9 events.
        stamp = T0
        for sequence, kinds in ((1, (0, 1, 2, 3)), (2, (0, 1, 2, 3)), (3, (0,))):
            for kind in kinds:
                event = Trigger.Event()
                event.info.event_type = kind
                event.info.sequence_number = sequence
                event.info.client_gid = list(range(16))
                stamp += 1000
                writer.write(events, stamp, serialize_message(event))
    return path


def test_bag_info_lists_services_apart(tmp_path):
    bag = _write_service_bag(tmp_path / 'bag')
    out = ok('bag', 'info', bag).stdout
    assert f'Messages:          3\nTopic information: Topic: {CHAT} | Type: std_msgs/msg/String' \
        ' | Count: 3 | Serialization Format: cdr\n' in out
    assert out.endswith(
        'Service:           1\n'
        f'Service information: Service: {SERVICE} | Type: std_srvs/srv/Trigger | '
        'Event Count: 9 | Serialization Format: cdr\n\n')
    assert ok('bag', 'info', bag, '-t').stdout == f'{CHAT}\n'
    verbose = ok('bag', 'info', bag, '-v', '-t').stdout
    assert verbose.startswith("Warning! You have set both the '-t' and '-v' parameters.")
    assert verbose.endswith(
        'Service:           1\n'
        f'Service information: Service: {SERVICE} | Type: std_srvs/srv/Trigger | '
        'Request Count: 3 | Response Count: 2 | Serialization Format: cdr\n\n')


def test_service_counts_are_per_client_and_sequence():
    from curiosity_ros2cli.verbs.bag import count_requests_and_responses
    a, b = bytes(16), bytes([1] * 16)
    # The same sequence number from two clients is two requests; _SENT and _RECEIVED one.
    assert count_requests_and_responses(
        [(0, a, 1), (1, a, 1), (0, b, 1), (2, a, 1), (3, a, 1), (3, b, 1)]) == (2, 2)


# --- against a parameter node ----------------------------------------------------------------

@pytest.fixture(scope='module')
def params_node(_localhost_dds):
    """Run the parameter node (with two deletable parameters) for the whole module."""
    with fixture_process(PARAMS_NODE, what='params node') as proc:
        yield proc


def test_param_dump_loads_back(params_node, tmp_path):
    dumped = ok('param', 'dump', NODE).stdout
    path = tmp_path / 'params.yaml'
    path.write_text(dumped.replace('gain: 0.1', 'gain: 0.7').replace('retries: 3', 'retries: 4'))
    result = ok('param', 'load', NODE, path)
    lines = result.stdout.splitlines()
    assert 'Set parameter gain successful' in lines and 'Set parameter retries successful' in lines
    assert 'Set parameter limits.speed_mm_s successful' in lines
    # Read-only ones are refused on stderr, and the load still exits 0 (as upstream).
    assert 'Set parameter robot_id failed: Trying to set a read-only parameter: robot_id.' in \
        result.stderr.splitlines()

    # '/**' applies unless --no-use-wildcard; then the file has nothing for the node.
    wildcard = tmp_path / 'wildcard.yaml'
    wildcard.write_text('/**:\n  ros__parameters:\n    retries: 9\n')
    assert ok('param', 'load', NODE, wildcard).stdout == 'Set parameter retries successful\n'
    now = yaml.safe_load(ok('param', 'dump', NODE).stdout)[NODE]['ros__parameters']
    assert (now['gain'], now['retries'], now['mode']) == (0.7, 9, 'experiment1')
    assert fails('param', 'load', NODE, wildcard, '--no-use-wildcard') == (
        f"The parameter file '{wildcard}': Param file does not contain selected parameters\n")


def test_param_load_refuses_bad_files_before_asking(tmp_path):
    from curiosity_ros2cli.verbs import param
    # No node is needed: the file is read first.
    missing = tmp_path / 'missing.yaml'
    assert fails('param', 'load', NODE, missing) == \
        f"Cannot read the parameter file '{missing}': No such file or directory\n"
    for name, text, error in (
            ('list.yaml', '- 1\n', 'is not a parameter file: expected'),
            ('cut.yaml', 'a: [1\n', 'is not valid YAML: while parsing a flow sequence'),
            ('flat.yaml', 'gain: 3\n', 'not a valid ROS parameter file for node gain')):
        (tmp_path / name).write_text(text)
        with pytest.raises(Exception) as info:
            param.read_parameter_file(str(tmp_path / name), True)
        assert error in str(info.value) and name in str(info.value)


def test_param_delete(params_node):
    assert ok('param', 'delete', NODE, 'scratch').stdout == 'Deleted parameter successfully\n'
    assert 'scratch' not in ok('param', 'list', NODE).stdout.split()
    assert fails('param', 'delete', NODE, 'gain') == \
        'Deleting parameter failed: Static parameter cannot be undeclared\n'


# --- against a talker ------------------------------------------------------------------------

@pytest.fixture(scope='module')
def talker(_localhost_dds):
    """Run a MotorCommand publisher on TOPIC at 20 Hz for the whole module."""
    proc = start_talker(TOPIC, 'motor', 'ros2cli_more_talker')
    try:
        yield proc
    finally:
        stop(proc)


def test_topic_bw(talker):
    with watch(ros2_command() + ['topic', 'bw', TOPIC, '--window', '5']) as bw:
        bw.wait_for(lambda out, _: out.count('from 5 messages') >= 2)
        out, err = bw.stop()
    assert bw.proc.returncode == 0, err
    assert out.startswith(f'Subscribed to [{TOPIC}]\n'), out + err
    # A MotorCommand is 20 bytes serialized (header and two doubles): about 400 B/s at 20 Hz,
    # but a busy machine may deliver a burst, so the rate's unit may be KB.
    reports = re.findall(r'^([\d.]+) (B|KB)/s from 5 messages\n'
                         r'\tMessage size mean: (\S+ \S+) min: (\S+ \S+) max: (\S+ \S+)$',
                         out, re.MULTILINE)
    assert len(reports) >= 2, out + err
    for rate, unit, mean, low, high in reports:
        assert float(rate) > 0 and mean == low == high == ('20 B' if unit == 'B' else '0.02 KB')


def test_topic_echo_timeout_and_message_info(talker):
    start = time.monotonic()
    result = ok('topic', 'echo', TOPIC, '--timeout', '1', '-i')
    took = time.monotonic() - start
    blocks = result.stdout.split('---\n')
    assert len(blocks) > 4, result.stdout
    info, message = blocks[0], blocks[1]
    assert re.fullmatch(r'publication_sequence_number: \d+\nreceived_timestamp: \d+\n'
                        r'reception_sequence_number: \S+\nsource_timestamp: \d+\n', info), info
    assert message.startswith('rotation_deg: ') and message.endswith('distance_mm: -12.5\n')
    assert took < 15, took
    # No publisher: the timeout ends the wait, exit 0 and nothing printed.
    silent = ok('topic', 'echo', '/ros2cli_more/silent', 'std_msgs/msg/String', '--timeout',
                '0.5')
    assert silent.stdout == ''
    refused = ros2('topic', 'echo', TOPIC, '--timeout', '0')
    assert refused.returncode == 2 and 'Value must be positive' in refused.stderr
