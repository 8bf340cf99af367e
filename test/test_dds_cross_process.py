# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
curiosity_msgs across real process boundaries over Fast DDS, kept on this host.

One peer process (test/dds_peer.py) is started per module; it publishes a Turn, echoes a
digest of the InterestTree it receives, serves Classify and LabelCategory, and runs an
ExecuteMotion action server. This process talks to it through a plain rclpy node spun with
timeouts. The last tests check that the DDS traffic of such a process stays on loopback.
"""

import array
import importlib.util
import ipaddress
import json
import math
import os
import pathlib
import re
import shutil
import signal
import subprocess
import sys
import time

from action_msgs.msg import GoalStatus
from action_msgs.srv import CancelGoal
from builtin_interfaces.msg import Duration, Time
from curiosity_msgs.action import ExecuteMotion
from curiosity_msgs.msg import InterestTree, MotorCommand, Region, Turn
from curiosity_msgs.srv import Classify, LabelCategory
import numpy as np
import pytest
import rclpy
from rclpy.action import ActionClient
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future
from std_msgs.msg import String

PEER_SCRIPT = pathlib.Path(__file__).resolve().with_name('dds_peer.py')
_spec = importlib.util.spec_from_file_location('dds_peer', PEER_SCRIPT)
peer_lib = importlib.util.module_from_spec(_spec)
_spec.loader.exec_module(peer_lib)

READY_TIMEOUT_S = 20.0      # peer start-up + discovery; typically ~1-2 s here
CALL_TIMEOUT_S = 5.0        # one service call / goal response / latched sample
LOCAL_ENV = {'ROS_AUTOMATIC_DISCOVERY_RANGE': 'LOCALHOST', 'ROS_STATIC_PEERS': '127.0.0.1'}


class Ros:
    """The test process's side: a context, one node, an executor and the peer's clients."""

    def __init__(self, context, node, executor):
        """Create the clients of the peer's services and action on ``node``."""
        self.context = context
        self.node = node
        self.executor = executor
        self.classify = node.create_client(Classify, peer_lib.CLASSIFY_SERVICE)
        self.label = node.create_client(LabelCategory, peer_lib.LABEL_SERVICE)
        self.motion = ActionClient(node, ExecuteMotion, peer_lib.MOTION_ACTION)

    def wait(self, future, timeout_s=CALL_TIMEOUT_S, what='future'):
        """Spin until ``future`` is done or ``timeout_s`` passed; return its result."""
        self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        assert future.done(), f'{what} not done after {timeout_s} s'
        return future.result()

    def call(self, client, request, what='service call'):
        """Call a service of the peer and return its response."""
        return self.wait(client.call_async(request), what=what)


@pytest.fixture(scope='module')
def ros(_localhost_dds):
    """Give an rclpy context of this module's own, initialised once and shut down at the end."""
    context = Context()
    rclpy.init(args=[], context=context, signal_handler_options=SignalHandlerOptions.NO)
    node = executor = None
    try:
        node = rclpy.create_node('dds_cross_process_test', context=context)
        executor = SingleThreadedExecutor(context=context)
        executor.add_node(node)
        yield Ros(context, node, executor)
    finally:
        if executor is not None:
            executor.shutdown(timeout_sec=1.0)
        if node is not None:
            node.destroy_node()
        context.try_shutdown()


def _stop(proc, timeout_s=5.0):
    """Stop one child we started: SIGTERM, then SIGKILL after ``timeout_s``; return its rc."""
    if proc.poll() is None:
        proc.terminate()
        try:
            proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait(timeout=timeout_s)
    return proc.returncode


def _tail(path, lines=30):
    try:
        return '\n'.join(pathlib.Path(path).read_text(errors='replace').splitlines()[-lines:])
    except OSError as exc:
        return f'(no log: {exc})'


class PeerSlot:
    """Holds the module's one peer process; started by the first test that needs it."""

    proc = None
    log_path = None
    log_file = None
    error = None


@pytest.fixture(scope='module')
def _peer_slot(tmp_path_factory):
    slot = PeerSlot()
    slot.log_path = tmp_path_factory.mktemp('dds_peer') / 'peer.log'
    try:
        yield slot
    finally:
        if slot.proc is not None:
            rc = _stop(slot.proc)
            slot.log_file.close()
            # rclpy handles SIGTERM in the peer: it must shut down cleanly, not hang or crash.
            assert rc == 0, f'peer exited with {rc} on SIGTERM:\n{_tail(slot.log_path)}'


def _wait_until_ready(slot, ros):
    """Return None once the peer's services and action server are seen, else the reason."""
    deadline = time.monotonic() + READY_TIMEOUT_S
    waits = [('classify service', ros.classify.wait_for_service),
             ('label service', ros.label.wait_for_service),
             ('motion action server', ros.motion.wait_for_server)]
    for what, wait in waits:
        while not wait(timeout_sec=0.25):
            if slot.proc.poll() is not None:
                return f'peer exited with {slot.proc.returncode}:\n{_tail(slot.log_path)}'
            if time.monotonic() > deadline:
                return f'{what} not seen in {READY_TIMEOUT_S} s:\n{_tail(slot.log_path)}'
    return None


@pytest.fixture
def peer(_peer_slot, ros, ros_env):
    """Return the running peer process, started once per module with ``ros_env``, ready."""
    slot = _peer_slot
    if slot.proc is None:
        slot.log_file = open(slot.log_path, 'w')
        slot.proc = subprocess.Popen(
            [sys.executable, str(PEER_SCRIPT), '--lifetime-s', '120'],
            env=ros_env, stdin=subprocess.DEVNULL, stdout=slot.log_file,
            stderr=subprocess.STDOUT)
        slot.error = _wait_until_ready(slot, ros)
    if slot.error:
        pytest.fail(slot.error)
    if slot.proc.poll() is not None:
        pytest.fail(f'peer died with {slot.proc.returncode}:\n{_tail(slot.log_path)}')
    return slot


def _latched_sample(ros, msg_type, topic, what, timeout_s=CALL_TIMEOUT_S):
    """Subscribe (reliable, transient local) to ``topic`` and return the first sample."""
    future = Future()

    def on_msg(msg):
        if not future.done():
            future.set_result(msg)

    sub = ros.node.create_subscription(msg_type, topic, on_msg, peer_lib.LATCHED_QOS)
    try:
        return ros.wait(future, timeout_s, what)
    finally:
        ros.node.destroy_subscription(sub)


# 1. Custom messages across processes -------------------------------------------------------

def test_turn_from_peer_arrives_with_every_field(ros, peer):
    """The peer's Turn (float32[1280] vectors, nested MotorCommands, status) arrives intact."""
    received = _latched_sample(ros, Turn, peer_lib.TURN_TOPIC, 'Turn from the peer')
    expected = peer_lib.make_turn()

    # It really came from the other process, as curiosity_msgs/msg/Turn. Node names travel
    # on ros_discovery_info and can lag the endpoint discovery: poll for them a little.
    deadline = time.monotonic() + CALL_TIMEOUT_S
    while True:
        publishers = [(p.node_name, p.topic_type)
                      for p in ros.node.get_publishers_info_by_topic(peer_lib.TURN_TOPIC)]
        if publishers == [('dds_peer', 'curiosity_msgs/msg/Turn')]:
            break
        assert time.monotonic() < deadline, f'publishers of the Turn topic: {publishers}'
        ros.executor.spin_once(timeout_sec=0.05)

    assert received.header.stamp == Time(sec=1767225600, nanosec=123456789)
    assert received.header.frame_id == 'arena'
    assert received.index == 41
    assert received.seed == 2 ** 63 + 12345
    assert received.goal == MotorCommand(rotation_deg=-137.25, distance_mm=61.5)
    assert received.executed == MotorCommand(rotation_deg=-136.0, distance_mm=60.75)
    assert received.goal_was_random is True
    assert isinstance(received.observed_vector, array.array)
    assert received.observed_vector.typecode == 'f'
    observed = np.asarray(received.observed_vector, dtype=np.float32)
    assert observed.shape == (peer_lib.VECTOR_LENGTH,)
    assert np.array_equal(observed, peer_lib.make_vector(1.5))     # bit-exact float32
    assert np.array_equal(np.asarray(received.predicted_vector, dtype=np.float32),
                          peer_lib.make_vector(0.5))
    assert len(set(observed.tolist())) > 1000                       # not a constant vector
    assert received.object_present is True
    assert received.encoder_name == 'efficientnet'
    assert received.competence == 0.8125
    assert (received.region_id, received.category_id, received.region_count) == (17, -1, 9)
    assert received.learning_progress == 0.03125
    assert received.status == Turn.STATUS_PERCEPTION_TIMEOUT == 4
    assert received.status_message.endswith('— skipped')           # UTF-8 survives
    assert received == expected


def _region(rid, parent, lower, upper, depth, children=(-1, -1), split=(-1, 0.0),
            category=-1, points=(), progress=0.0, max_progress=0.0):
    leaf = children == (-1, -1)
    return Region(id=rid, parent_id=parent, lower_child_id=children[0],
                  upper_child_id=children[1], depth=depth, is_leaf=leaf,
                  category_id=category, lower_bounds=list(lower), upper_bounds=list(upper),
                  split_axis=split[0], split_value=split[1], point_count=len(points),
                  point_turn_indices=list(points), learning_progress=progress,
                  max_leaf_progress=max_progress)


def _make_tree():
    """Build a five-node tree: root split on rotation, its upper half split on distance."""
    tree = InterestTree()
    tree.header.stamp = Time(sec=1767225700, nanosec=5)
    tree.header.frame_id = 'motor_space'
    tree.turn_index = 7
    tree.split_rule = 'variance_cosine'
    tree.max_points_per_region = 3
    tree.max_depth = 6
    tree.progress_window = 4
    tree.axis_names = ['rotation_deg', 'distance_mm']
    tree.regions = [
        _region(0, -1, (-180.0, -80.0), (180.0, 80.0), 0, (1, 2), (0, 0.0),
                points=range(8), max_progress=0.25),
        _region(1, 0, (-180.0, -80.0), (0.0, 80.0), 1, category=0, points=(0, 3, 5),
                progress=0.125, max_progress=0.125),
        _region(2, 0, (0.0, -80.0), (180.0, 80.0), 1, (3, 4), (1, 12.5),
                points=(1, 2, 4, 6, 7), max_progress=0.25),
        _region(3, 2, (0.0, -80.0), (180.0, 12.5), 2, category=1, points=(1, 4),
                progress=0.25, max_progress=0.25),
        _region(4, 2, (0.0, 12.5), (180.0, 80.0), 2, category=2, points=(2, 6, 7),
                progress=1 / 3, max_progress=1 / 3),
    ]
    return tree


def test_interest_tree_to_peer_is_decoded(ros, peer):
    """The peer decodes our InterestTree (5 nested Regions) and echoes a digest of it."""
    tree = _make_tree()
    pub = ros.node.create_publisher(InterestTree, peer_lib.TREE_TOPIC, peer_lib.LATCHED_QOS)
    try:
        pub.publish(tree)
        digest_msg = _latched_sample(ros, String, peer_lib.DIGEST_TOPIC, 'tree digest')
    finally:
        ros.node.destroy_publisher(pub)
    digest = json.loads(digest_msg.data)
    assert digest['region_count'] == 5
    assert digest['region_ids'] == [0, 1, 2, 3, 4]
    assert digest['parent_ids'] == [-1, 0, 0, 2, 2]
    assert digest['leaf_ids'] == [1, 3, 4]
    assert digest['leaf_category_ids'] == [0, 1, 2]
    assert digest['split_axes'] == [0, -1, 1, -1, -1]
    assert digest['upper_bounds'][3] == [180.0, 12.5]
    assert digest['point_total'] == 8
    assert digest['point_turn_indices'][4] == [2, 6, 7]
    assert digest['max_leaf_progress'] == 1 / 3
    assert digest['axis_names'] == ['rotation_deg', 'distance_mm']
    assert (digest['frame_id'], digest['turn_index'], digest['split_rule']) == (
        'motor_space', 7, 'variance_cosine')
    assert digest == json.loads(json.dumps(peer_lib.tree_digest(tree)))


# 2. Services across processes --------------------------------------------------------------

def _observation_request(vector):
    request = Classify.Request()
    request.observation.header.stamp = Time(sec=1767225800, nanosec=42)
    request.observation.header.frame_id = 'cozmo_camera'
    request.observation.object_present = True
    request.observation.sensory_vector = list(vector)
    return request


def test_classify_success(ros, peer):
    """A well-formed vector is classified: category, word, ranking, header echoed."""
    scores = [0.1, 2.0, 0.3, -1.0, 0.0, 0.0, 0.0, 0.5]
    vector = np.concatenate([scores, peer_lib.make_vector(0.01)[8:]]).astype(np.float32)
    response = ros.call(ros.classify, _observation_request(vector), 'Classify')
    assert response.success is True
    assert response.message == ''
    prediction = response.prediction
    assert prediction.header.stamp == Time(sec=1767225800, nanosec=42)
    assert (prediction.category_id, prediction.word) == (1, 'cube')
    assert list(prediction.ranked_category_ids) == [1, 7, 2, 0, 4, 5, 6, 3]
    confidences = list(prediction.ranked_confidences)
    assert confidences == sorted(confidences, reverse=True)
    assert math.isclose(sum(confidences), 1.0, rel_tol=1e-12)
    assert prediction.confidence == confidences[0] > confidences[1]


@pytest.mark.parametrize('vector, message', [
    ([], 'empty sensory_vector'),
    ([0.5, float('nan'), 0.1], 'sensory_vector contains NaN or inf'),
], ids=['empty', 'nan'])
def test_classify_error_response(ros, peer, vector, message):
    """A malformed observation gets success false and the reason, not an exception."""
    response = ros.call(ros.classify, _observation_request(vector), 'Classify')
    assert response.success is False
    assert response.message == message
    assert len(response.prediction.ranked_category_ids) == 0


@pytest.mark.parametrize('word, category_id, vector, success, expected_id, message', [
    ('ball', 3, [], True, 3, ''),
    ('duck', -1, [0.0, 0.1, 0.9, 0.2], True, 2, ''),
    ('', 3, [], False, -1, 'word must be printable'),
    ('x' * 65, 3, [], False, -1, 'word must be printable'),
    ('cube', 99, [], False, -1, 'unknown category id 99'),
    ('cube', -1, [], False, -1, 'observation has no sensory_vector'),
], ids=['by-id', 'by-observation', 'empty-word', 'long-word', 'unknown-id', 'no-vector'])
def test_label_category(ros, peer, word, category_id, vector, success, expected_id, message):
    """Label a category by id or by observation; every refusal says why."""
    request = LabelCategory.Request(word=word, category_id=category_id)
    request.observation.sensory_vector = vector
    response = ros.call(ros.label, request, 'LabelCategory')
    assert (response.success, response.category_id) == (success, expected_id)
    assert message in response.message
    assert bool(response.message) != success


# 3. Action across processes ----------------------------------------------------------------

def _goal(rotation_deg, distance_mm, return_to_centre=True, allowance_s=0.0):
    nanos = int(allowance_s * 1e9)
    return ExecuteMotion.Goal(
        command=MotorCommand(rotation_deg=rotation_deg, distance_mm=distance_mm),
        return_to_centre=return_to_centre,
        time_allowance=Duration(sec=nanos // 10 ** 9, nanosec=nanos % 10 ** 9))


def _send(ros, goal, feedback):
    """Send ``goal``, collecting feedback messages into the list ``feedback``."""
    future = ros.motion.send_goal_async(goal, feedback_callback=lambda m: feedback.append(
        m.feedback))
    return ros.wait(future, what='goal response')


def _phases(feedback):
    """Phases in order of appearance, consecutive repeats collapsed."""
    phases = []
    for fb in feedback:
        if not phases or phases[-1] != fb.phase:
            phases.append(fb.phase)
    return phases


F = ExecuteMotion.Feedback
R = ExecuteMotion.Result


@pytest.mark.parametrize('return_to_centre', [True, False], ids=['return', 'stay'])
def test_motion_feedback_and_result(ros, peer, return_to_centre):
    """Feedback walks through the phases in order; the result carries a 32x24 rgb8 frame."""
    feedback = []
    goal_handle = _send(ros, _goal(36.0, -20.0, return_to_centre), feedback)
    assert goal_handle.accepted
    response = ros.wait(goal_handle.get_result_async(), 10.0, 'motion result')
    result = response.result
    assert response.status == GoalStatus.STATUS_SUCCEEDED
    assert (result.error_code, result.error_msg) == (R.ERROR_NONE, '')

    expected = [F.PHASE_TURNING, F.PHASE_DRIVING, F.PHASE_CAPTURING]
    if return_to_centre:
        expected.append(F.PHASE_RETURNING)
    assert _phases(feedback) == expected
    for phase in expected:
        fractions = [fb.phase_fraction for fb in feedback if fb.phase == phase]
        assert fractions == sorted(fractions) and fractions[-1] == 1.0
    end_of_turn = [fb for fb in feedback if fb.phase == F.PHASE_TURNING][-1]
    assert end_of_turn.rotated_deg == pytest.approx(36.0)
    end_of_drive = [fb for fb in feedback if fb.phase == F.PHASE_DRIVING][-1]
    assert end_of_drive.driven_mm == pytest.approx(-20.0)

    frame = result.frame
    assert (frame.width, frame.height, frame.encoding, frame.step) == (32, 24, 'rgb8', 96)
    assert len(frame.data) == 32 * 24 * 3
    pixels = np.frombuffer(bytes(frame.data), dtype=np.uint8).reshape(24, 32, 3)
    assert pixels[5, 7].tolist() == [56, 50, 36]
    assert frame.header.frame_id == 'cozmo_camera' and frame.header.stamp.sec > 0

    assert result.capture_pose.heading_deg == 36.0
    assert result.capture_pose.x_mm == pytest.approx(-20.0 * math.cos(math.radians(36.0)))
    if return_to_centre:
        assert (result.final_pose.x_mm, result.final_pose.heading_deg) == (0.0, 0.0)
    else:
        assert result.final_pose == result.capture_pose
    assert result.executed == MotorCommand(rotation_deg=36.0, distance_mm=-20.0)
    elapsed = result.total_elapsed_time.sec + result.total_elapsed_time.nanosec * 1e-9
    assert 0.2 < elapsed < 5.0


@pytest.mark.parametrize('rotation_deg, distance_mm', [
    (180.5, 0.0), (-181.0, 10.0), (0.0, 80.01), (10.0, -120.0), (float('nan'), 0.0),
], ids=['rot-high', 'rot-low', 'dist-high', 'dist-low', 'nan'])
def test_motion_out_of_bounds_goal_rejected(ros, peer, rotation_deg, distance_mm):
    """The goal callback rejects commands outside the motor bounds (or NaN) at goal time."""
    feedback = []
    goal_handle = _send(ros, _goal(rotation_deg, distance_mm), feedback)
    assert goal_handle.accepted is False
    assert feedback == []


def test_motion_bounds_are_inclusive(ros, peer):
    """The corners of the motor space themselves are accepted."""
    goal_handle = _send(ros, _goal(-180.0, 80.0, allowance_s=0.05), [])
    assert goal_handle.accepted is True
    ros.wait(goal_handle.get_result_async(), 5.0, 'motion result')


def test_motion_cancel(ros, peer):
    """A long motion is cancelled mid-turn: CANCELED, ERROR_CANCELED, partial rotation."""
    feedback = []
    first_feedback = Future()

    def on_feedback(msg):
        feedback.append(msg.feedback)
        if not first_feedback.done():
            first_feedback.set_result(msg.feedback)

    sent = time.monotonic()
    goal_handle = ros.wait(ros.motion.send_goal_async(_goal(180.0, 80.0),
                                                      feedback_callback=on_feedback),
                           what='goal response')
    assert goal_handle.accepted
    assert ros.wait(first_feedback, what='first feedback').phase == F.PHASE_TURNING
    cancel = ros.wait(goal_handle.cancel_goal_async(), what='cancel response')
    assert cancel.return_code == CancelGoal.Response.ERROR_NONE
    assert len(cancel.goals_canceling) == 1
    response = ros.wait(goal_handle.get_result_async(), 5.0, 'cancelled result')
    took_s = time.monotonic() - sent
    assert response.status == GoalStatus.STATUS_CANCELED
    result = response.result
    assert result.error_code == R.ERROR_CANCELED
    assert result.error_msg == 'cancelled by the client'
    assert result.frame.width == 0 and len(result.frame.data) == 0
    assert 0.0 < result.executed.rotation_deg < 180.0
    assert result.executed.distance_mm == 0.0
    assert F.PHASE_CAPTURING not in _phases(feedback)
    assert took_s < 1.5      # the full motion takes ~2.9 s


def test_motion_time_allowance_aborts(ros, peer):
    """A motion that outlasts its time_allowance is aborted with ERROR_TIMEOUT."""
    goal_handle = _send(ros, _goal(180.0, 0.0, allowance_s=0.2), [])
    assert goal_handle.accepted
    response = ros.wait(goal_handle.get_result_async(), 5.0, 'aborted result')
    assert response.status == GoalStatus.STATUS_ABORTED
    assert response.result.error_code == R.ERROR_TIMEOUT
    assert 'time_allowance' in response.result.error_msg


# 4. Discovery stays on this host -----------------------------------------------------------

def _proc_environ(pid):
    raw = pathlib.Path(f'/proc/{pid}/environ').read_bytes()
    return dict(item.split('=', 1) for item in raw.decode(errors='replace').split('\0')
                if '=' in item)


def test_child_env_is_localhost_only(ros, peer, ros_env):
    """The child env, and the running peer's real environment, pin DDS to this host."""
    for key, value in LOCAL_ENV.items():
        assert ros_env[key] == value
        assert os.environ[key] == value
    domain_id = os.environ['ROS_DOMAIN_ID']
    assert ros_env['ROS_DOMAIN_ID'] == domain_id != '0'
    assert ros.context.get_domain_id() == int(domain_id)
    actual = _proc_environ(peer.proc.pid)
    for key, value in dict(LOCAL_ENV, ROS_DOMAIN_ID=domain_id).items():
        assert actual.get(key) == value, f'peer has {key}={actual.get(key)!r}'


def _is_local_or_wildcard(address):
    host = address.rsplit(':', 1)[0].strip('[]').split('%')[0]
    if host in ('*', '0.0.0.0', '::'):
        return True
    return ipaddress.ip_address(host).is_loopback


def test_peer_udp_sockets_not_connected_off_host(ros, peer):
    """
    No UDP socket of the peer is connected to, or bound to a group of, another host.

    ``ss`` shows connected peers and bound addresses only; where an unconnected socket sends
    is checked by the strace test below.
    """
    if shutil.which('ss') is None:
        pytest.skip('ss (iproute2) is not installed')
    out = subprocess.run(['ss', '-u', '-a', '-n', '-p'], capture_output=True, text=True,
                         timeout=10, check=True).stdout
    mine = [line.split() for line in out.splitlines() if f'pid={peer.proc.pid},' in line]
    assert mine, f'no UDP socket of the peer (pid {peer.proc.pid}) in ss output'
    for fields in mine:
        local, remote = fields[3], fields[4]
        assert _is_local_or_wildcard(remote), f'connected off host: {fields}'
        local_host = local.rsplit(':', 1)[0].strip('[]')
        if local_host not in ('*', '0.0.0.0', '::'):
            assert not ipaddress.ip_address(local_host).is_multicast, f'multicast: {fields}'


_INET = re.compile(r'inet_addr\("([0-9.]+)"\)|inet_pton\(AF_INET6, "([0-9a-fA-F:.]+)"')
_SEND = re.compile(r'\b(sendto|sendmsg|sendmmsg|connect)\(')


def test_peer_sends_only_to_loopback(ros, peer, ros_env, tmp_path):
    """
    Every datagram a fresh peer sends during discovery goes to 127.x; it joins no group.

    A second, short-lived peer runs under ``strace -f``; while it discovers this process and
    the module's peer, every sendto/sendmsg/sendmmsg/connect destination is recorded.
    """
    strace = shutil.which('strace')
    if strace is None:
        pytest.skip('strace is not installed: unconnected UDP destinations are not visible')
    trace = tmp_path / 'peer.strace'
    log = tmp_path / 'peer.log'
    cmd = [strace, '-f', '-qq', '-e', 'trace=connect,sendto,sendmsg,sendmmsg,setsockopt',
           '-e', 'signal=none', '-o', str(trace),
           sys.executable, str(PEER_SCRIPT), '--roles', 'turn', '--lifetime-s', '2']
    with open(log, 'w') as log_file:
        proc = subprocess.Popen(cmd, env=ros_env, stdin=subprocess.DEVNULL, stdout=log_file,
                                stderr=subprocess.STDOUT, start_new_session=True)
        try:
            rc = proc.wait(timeout=30)
        finally:
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGTERM)     # strace and the peer it runs
                _stop(proc)
    text = trace.read_text(errors='replace') if trace.exists() else ''
    if rc != 0 and ('ptrace' in _tail(log).lower() or not text):
        pytest.skip(f'strace cannot trace here (rc {rc}): {_tail(log, 3)}')
    assert rc == 0, _tail(log)
    destinations = []
    for line in text.splitlines():
        if _SEND.search(line):
            destinations += [a or b for a, b in _INET.findall(line)]
    assert destinations, 'the traced peer sent nothing over IP: the check would be vacuous'
    off_host = sorted({d for d in destinations if not ipaddress.ip_address(d).is_loopback})
    assert off_host == [], f'the peer sent to {off_host}'
    assert 'ADD_MEMBERSHIP' not in text, 'the peer joined a multicast group'
