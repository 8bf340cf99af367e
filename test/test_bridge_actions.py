# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The bridge's actions across processes over DDS.

`ros2 run cozmo_bridge bridge` (the simulator, in real time so that a motion lasts long enough
to cancel) serves them and this test process is the client.
"""

import math
import pathlib
import re
import signal
import subprocess
import time

from action_msgs.msg import GoalStatus
from builtin_interfaces.msg import Duration
from curiosity_msgs.action import ExecuteMotion, Recentre
from curiosity_msgs.msg import GroundTruth, MotorCommand, RobotPose
from curiosity_msgs.srv import SetPose
import pytest
import rclpy
from rclpy.action import ActionClient
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import qos_profile_sensor_data
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import Image

UP_TIMEOUT_S = 30.0
CALL_TIMEOUT_S = 10.0


class Client:
    """The test's rclpy side: action clients and the bridge's topics, spun on demand."""

    def __init__(self, context):
        self.node = rclpy.create_node('bridge_action_test', context=context)
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.motion = ActionClient(self.node, ExecuteMotion, '/cozmo/execute_motion')
        self.recentre = ActionClient(self.node, Recentre, '/cozmo/recentre')
        self.set_pose = self.node.create_client(SetPose, '/cozmo/set_pose')
        self.truths, self.images, self.poses = [], [], []
        self.node.create_subscription(GroundTruth, '/cozmo/ground_truth', self.truths.append, 50)
        self.node.create_subscription(Image, '/cozmo/camera/image_raw', self.images.append,
                                      qos_profile_sensor_data)
        self.node.create_subscription(RobotPose, '/cozmo/pose', self.poses.append, 10)

    def wait(self, future, timeout_s=CALL_TIMEOUT_S, what='future'):
        self.executor.spin_until_future_complete(future, timeout_sec=timeout_s)
        assert future.done(), f'{what} not done after {timeout_s} s'
        return future.result()

    def spin_until(self, condition, timeout_s=CALL_TIMEOUT_S):
        deadline = time.monotonic() + timeout_s
        while not condition() and time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.05)
        return condition()

    def send(self, rotation_deg, distance_mm, return_to_centre=True, allowance_s=0.0,
             feedback=None, turn_index=-1):
        goal = ExecuteMotion.Goal(
            command=MotorCommand(rotation_deg=rotation_deg, distance_mm=distance_mm),
            return_to_centre=return_to_centre, turn_index=turn_index,
            time_allowance=Duration(sec=math.floor(allowance_s),
                                    nanosec=int((allowance_s % 1) * 1e9)))
        return self.wait(self.motion.send_goal_async(goal, feedback_callback=feedback),
                         what='goal response')


@pytest.fixture(scope='module')
def bridge(_localhost_dds, tmp_path_factory):
    """Start a simulated bridge and a client (real time, recentre every 3 turns); stop both."""
    import os
    log_path = tmp_path_factory.mktemp('bridge') / 'bridge.log'
    env = dict(os.environ, PYTHONUNBUFFERED='1')
    log = log_path.open('w')
    proc = subprocess.Popen(
        ['ros2', 'run', 'cozmo_bridge', 'bridge', '--ros-args', '-p', 'time_scale:=1.0',
         '-p', 'seed:=3', '-p', 'camera_rate_hz:=10.0', '-p', 'recentre_every_n_turns:=3'],
        env=env, stdout=log, stderr=subprocess.STDOUT)
    context = Context()
    rclpy.init(args=[], context=context, signal_handler_options=SignalHandlerOptions.NO)
    client = None
    try:
        client = Client(context)
        assert client.motion.wait_for_server(timeout_sec=UP_TIMEOUT_S), log_path.read_text()
        assert client.recentre.wait_for_server(timeout_sec=UP_TIMEOUT_S)
        client.log_path = log_path
        yield client
    finally:
        if client is not None:
            client.executor.shutdown(timeout_sec=1.0)
            client.node.destroy_node()
        context.try_shutdown()
        proc.send_signal(signal.SIGINT)
        try:
            rc = proc.wait(timeout=15)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            rc = None
        log.close()
        text = log_path.read_text()
        assert rc == 0 and 'bridge shutting down' in text, text
        assert 'Traceback' not in text and 'Failed to publish' not in text, text


def test_goal_feedback_and_result_with_the_frame(bridge):
    phases = []
    handle = bridge.send(55.0, 30.0, feedback=lambda msg: phases.append(msg.feedback))
    assert handle.accepted
    response = bridge.wait(handle.get_result_async(), what='result')
    result = response.result
    assert response.status == GoalStatus.STATUS_SUCCEEDED, result.error_msg
    assert result.error_code == ExecuteMotion.Result.ERROR_NONE and result.error_msg == ''
    frame = result.frame
    assert (frame.width, frame.height, frame.encoding, frame.step) == (320, 240, 'rgb8', 960)
    assert len(frame.data) == 320 * 240 * 3 and frame.header.frame_id == 'cozmo_camera'
    # Turns drift within +-2 deg; the drive lands within +-1 mm.
    assert abs(result.executed.rotation_deg - 55.0) <= 2.0
    assert abs(result.executed.distance_mm - 30.0) <= 1.0
    assert abs(result.capture_pose.heading_deg - 55.0) <= 2.0
    assert math.hypot(result.final_pose.x_mm, result.final_pose.y_mm) < 3.0
    assert result.total_elapsed_time.sec + result.total_elapsed_time.nanosec * 1e-9 > 0.5
    # Feedback per phase, in order, each phase reaching its end.
    order = [msg.phase for msg in phases]
    firsts = [phase for i, phase in enumerate(order) if i == 0 or order[i - 1] != phase]
    assert firsts == [ExecuteMotion.Feedback.PHASE_TURNING, ExecuteMotion.Feedback.PHASE_DRIVING,
                      ExecuteMotion.Feedback.PHASE_CAPTURING,
                      ExecuteMotion.Feedback.PHASE_RETURNING]
    turning = [msg for msg in phases if msg.phase == ExecuteMotion.Feedback.PHASE_TURNING]
    assert len(turning) > 3 and turning[-1].phase_fraction == 1.0
    assert phases[-1].phase_fraction == 1.0
    # The frame's ground truth, on its own topic, stamped like the frame: the cat is in view.
    assert bridge.spin_until(lambda: any(t.header.stamp == frame.header.stamp
                                         for t in bridge.truths))
    truth = next(t for t in bridge.truths if t.header.stamp == frame.header.stamp)
    assert 'toy_cat' in truth.object_names
    assert truth.visible_fractions[truth.object_names.index('toy_cat')] == 1.0
    assert abs(truth.pose.heading_deg - result.capture_pose.heading_deg) < 1e-9
    assert truth.frame_index == result.frame_index     # how a turn finds its ground truth


def test_cancel_stops_the_turn_and_returns(bridge):
    phases = []
    handle = bridge.send(180.0, 0.0, feedback=lambda msg: phases.append(msg.feedback))
    assert handle.accepted
    assert bridge.spin_until(lambda: len(phases) >= 5)
    started = time.monotonic()
    cancel = bridge.wait(handle.cancel_goal_async(), what='cancel response')
    assert len(cancel.goals_canceling) == 1
    response = bridge.wait(handle.get_result_async(), what='result')
    assert time.monotonic() - started < 1.5           # the 2 s turn did not run to its end
    assert response.status == GoalStatus.STATUS_CANCELED
    assert response.result.error_code == ExecuteMotion.Result.ERROR_CANCELED
    assert len(response.result.frame.data) == 0
    assert 0 < abs(response.result.executed.rotation_deg) < 170
    # What was done is undone: the robot faces about 0 deg again.
    assert abs(response.result.final_pose.heading_deg) < 8.0


@pytest.mark.parametrize('rotation_deg,distance_mm,reason', [
    (200.0, 0.0, r'rotation_deg 200 deg is outside \[-180, 180\] deg'),
    (0.0, -80.5, r'distance_mm -80.5 mm is outside \[-80, 80\] mm'),
    (float('nan'), 0.0, r'rotation_deg is nan, not a finite number'),
    (180.0001, 0.0, r'rotation_deg 180\.0001 deg is outside \[-180, 180\] deg'),
])
def test_goal_outside_the_motor_bounds_is_rejected_with_its_reason(
        bridge, rotation_deg, distance_mm, reason):
    handle = bridge.send(rotation_deg, distance_mm)
    assert not handle.accepted
    deadline = time.monotonic() + 5
    while not re.search('motion goal rejected: ' + reason, bridge.log_path.read_text()):
        assert time.monotonic() < deadline, bridge.log_path.read_text()
        time.sleep(0.1)


def _wait_for_log(bridge, pattern):
    deadline = time.monotonic() + 5
    while not re.search(pattern, bridge.log_path.read_text()):
        assert time.monotonic() < deadline, bridge.log_path.read_text()
        time.sleep(0.1)


@pytest.mark.parametrize('allowance_s,shown', [(-1.0, '-1'), (-0.5, '-0.5')])
def test_goal_with_a_negative_time_allowance_is_rejected(bridge, allowance_s, shown):
    handle = bridge.send(10.0, 0.0, allowance_s=allowance_s)
    assert not handle.accepted
    _wait_for_log(bridge, rf'motion goal rejected: time_allowance {re.escape(shown)} s is '
                          r'negative \(0 = the default of 60 s\)')
    recentre = bridge.wait(bridge.recentre.send_goal_async(Recentre.Goal(
        use_cube=True, time_allowance=Duration(sec=-1))))
    assert not recentre.accepted
    _wait_for_log(bridge, r'recentre goal rejected: time_allowance -1 s is negative')
    # Zero is still the default allowance, and the robot is free again after the rejections.
    handle = bridge.send(10.0, 0.0, allowance_s=0.0)
    assert handle.accepted
    response = bridge.wait(handle.get_result_async(), what='result')
    assert response.status == GoalStatus.STATUS_SUCCEEDED, response.result.error_msg


def test_second_goal_while_busy_is_rejected(bridge):
    first = bridge.send(90.0, 0.0)
    assert first.accepted
    second = bridge.send(10.0, 0.0)
    assert not second.accepted
    assert bridge.wait(first.get_result_async()).status == GoalStatus.STATUS_SUCCEEDED


def test_time_allowance_aborts(bridge):
    handle = bridge.send(180.0, 80.0, allowance_s=0.3)
    response = bridge.wait(handle.get_result_async(), what='result')
    assert response.status == GoalStatus.STATUS_ABORTED
    assert response.result.error_code == ExecuteMotion.Result.ERROR_TIMEOUT
    assert 'time allowance' in response.result.error_msg


def test_recentre_clears_the_drift(bridge):
    handle = bridge.wait(bridge.recentre.send_goal_async(Recentre.Goal(use_cube=True)))
    assert handle.accepted
    response = bridge.wait(handle.get_result_async(), what='recentre result')
    assert response.status == GoalStatus.STATUS_SUCCEEDED
    after = response.result.pose_after
    assert (after.x_mm, after.y_mm, after.heading_deg) == (0.0, 0.0, 0.0)


def test_a_turns_frame_has_its_turn_index_and_the_robot_can_be_put_back(bridge):
    assert bridge.set_pose.wait_for_service(timeout_sec=UP_TIMEOUT_S)
    start = RobotPose(x_mm=3.5, y_mm=-2.25, heading_deg=17.0)
    placed = bridge.wait(bridge.set_pose.call_async(SetPose.Request(pose=start)))
    assert placed.success, placed.message
    results = []
    for _ in range(2):          # the same turn twice from the same pose: the same motion
        handle = bridge.send(25.0, 10.0, turn_index=41)
        results.append(bridge.wait(handle.get_result_async(), what='result').result)
        bridge.wait(bridge.set_pose.call_async(SetPose.Request(pose=start)))
    assert [r.frame_index for r in results] == [41, 41]
    assert results[0].executed == results[1].executed
    assert results[0].final_pose == results[1].final_pose
    assert bytes(results[0].frame.data) == bytes(results[1].frame.data)
    # A goal without a turn index is counted apart from the turns.
    handle = bridge.send(5.0, 0.0)
    assert bridge.wait(handle.get_result_async()).result.frame_index >= 1 << 32
    handle = bridge.send(5.0, 0.0, turn_index=-5)
    assert not handle.accepted
    _wait_for_log(bridge, r'motion goal rejected: turn_index -5 is neither a turn index')
    outside = bridge.wait(bridge.set_pose.call_async(SetPose.Request(
        pose=RobotPose(x_mm=5000.0))))
    assert not outside.success and 'outside the arena floor' in outside.message


def test_camera_stream_and_pose_topics(bridge):
    assert bridge.spin_until(lambda: len(bridge.images) >= 3 and bridge.poses)
    image = bridge.images[-1]
    assert (image.width, image.height, image.encoding) == (320, 240, 'rgb8')
    assert bridge.spin_until(lambda: bridge.truths)


def test_malformed_layout_stops_the_node_at_start(ros_env, tmp_path):
    layout = tmp_path / 'bad.yaml'
    layout.write_text('arena:\n  size_mm: [762, 508]\nobjects:\n  - name: cat\n    look: cat\n'
                      '    bearing_deg: 55\n    distance_mm: 230\n    size_mm: [80, -5]\n')
    out = subprocess.run(['ros2', 'run', 'cozmo_bridge', 'bridge', '--ros-args', '-p',
                          f'layout_file:={layout}'], env=ros_env, capture_output=True,
                         text=True, timeout=30)
    assert out.returncode == 2, out.stderr
    assert f'{layout}:8: objects[0].size_mm' in out.stderr, out.stderr
    assert 'Traceback' not in out.stderr and 'bridge up' not in out.stdout + out.stderr


def _start_with_layout(ros_env, layout):
    return subprocess.run(['ros2', 'run', 'cozmo_bridge', 'bridge', '--ros-args', '-p',
                           f'layout_file:={layout}'], env=ros_env, capture_output=True,
                          text=True, timeout=30)


def _refused_layout(ros_env, layout):
    """Return the one line a bridge refusing layout at start says (exit 2, no traceback)."""
    out = _start_with_layout(ros_env, layout)
    assert out.returncode == 2, out.stderr
    lines = out.stderr.strip().splitlines()
    assert len(lines) == 1 and 'Traceback' not in out.stderr, out.stderr
    assert 'bridge up' not in out.stdout + out.stderr
    return lines[0]


@pytest.mark.parametrize('content', [None, b'not an image'])
def test_layout_with_an_unreadable_image_stops_the_node_at_start(ros_env, tmp_path, content):
    image = tmp_path / 'photo.png'
    if content is not None:
        image.write_bytes(content)
    layout = tmp_path / 'bad.yaml'
    layout.write_text(f'objects:\n  - name: photo\n    look: image\n    image: {image}\n'
                      '    position_mm: [200, 0]\n    size_mm: [90, 70]\n')
    line = _refused_layout(ros_env, layout)
    assert f'{layout}:4: objects[0].image: cannot read the image {image}' in line, line


def test_layout_with_an_object_inside_the_robot_stops_the_node_at_start(ros_env, tmp_path):
    layout = tmp_path / 'bad.yaml'
    layout.write_text('objects:\n  - name: cat\n    look: cat\n    bearing_deg: 0\n'
                      '    distance_mm: 0\n    size_mm: [80, 95]\n')
    line = _refused_layout(ros_env, layout)
    assert f'{layout}:4: objects[0].bearing_deg: ' in line, line
    assert "comes 0 mm from the robot's start" in line, line


def test_recentre_every_n_turns(bridge):
    # The bridge runs with recentre_every_n_turns:=3; the recentre action resets the count.
    handle = bridge.wait(bridge.recentre.send_goal_async(Recentre.Goal(use_cube=True)))
    bridge.wait(handle.get_result_async())
    finals = []
    for _ in range(3):
        handle = bridge.send(10.0, 0.0)
        finals.append(bridge.wait(handle.get_result_async()).result.final_pose)
    assert any(pose.heading_deg != 0.0 for pose in finals[:2])      # drift before ...
    assert (finals[2].x_mm, finals[2].y_mm, finals[2].heading_deg) == (0.0, 0.0, 0.0)
    assert 'recentred (every 3 turns)' in pathlib.Path(bridge.log_path).read_text()
