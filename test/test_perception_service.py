# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The perception node across a real process boundary, over Fast DDS kept on this host.

One `ros2 run perception perception` process (default back-ends: threshold + EfficientNet-Lite0,
live mode on) is started for the module. This process calls /perception/perceive with good and
bad frames, then streams camera frames faster than the node perceives them and checks that it
drops frames rather than queueing them. A missing checkpoint stops a second process at start-up.
"""

import os
import re
import signal
import subprocess
import time

from conftest import DOMAIN_ID
from curiosity_msgs.msg import Observation
from curiosity_msgs.srv import Perceive
import numpy as np
from perception.synthetic import arena_frame, iou
import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.signals import SignalHandlerOptions
from sensor_msgs.msg import Image

UP_TIMEOUT_S = 60.0     # torch import + weights + warm-up on a loaded 2-core machine
CALL_TIMEOUT_S = 10.0


def image_msg(frame, encoding='rgb8'):
    """Return a sensor_msgs/Image of an RGB uint8 frame."""
    msg = Image(height=frame.shape[0], width=frame.shape[1], encoding=encoding,
                step=frame.shape[1] * 3)
    msg.data = (frame if encoding == 'rgb8' else frame[:, :, ::-1]).tobytes()
    msg.header.frame_id = 'cozmo_camera'
    return msg


def _wait_for(path, pattern, timeout_s, proc):
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        if re.search(pattern, path.read_text(errors='replace')):
            return True
        if proc.poll() is not None:
            return False
        time.sleep(0.1)
    return False


@pytest.fixture(scope='module')
def node(ros_env_module, tmp_path_factory):
    """Start the perception process in live mode; stop it with Ctrl-C at the end."""
    log = tmp_path_factory.mktemp('perception') / 'perception.log'
    with log.open('w') as stream:
        proc = subprocess.Popen(['ros2', 'run', 'perception', 'perception', '--ros-args',
                                 '-p', 'live:=true'], env=ros_env_module, stdout=stream,
                                stderr=subprocess.STDOUT)
    try:
        assert _wait_for(log, r'perception up', UP_TIMEOUT_S, proc), log.read_text()
        yield proc, log
        proc.send_signal(signal.SIGINT)
        assert proc.wait(timeout=20) == 0, log.read_text()
        text = log.read_text()
        assert 'perception shutting down' in text and 'Traceback' not in text, text
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()


@pytest.fixture(scope='module')
def ros_env_module(_localhost_dds):
    """Return the child-process environment of conftest's ros_env, for module fixtures."""
    env = dict(os.environ)
    env.update(ROS_AUTOMATIC_DISCOVERY_RANGE='LOCALHOST', ROS_STATIC_PEERS='127.0.0.1',
               ROS_DOMAIN_ID=str(DOMAIN_ID), PYTHONUNBUFFERED='1')
    return env


@pytest.fixture(scope='module')
def ros(_localhost_dds):
    """Give this process its own context, one node and an executor."""
    context = Context()
    rclpy.init(args=[], context=context, signal_handler_options=SignalHandlerOptions.NO)
    test_node = rclpy.create_node('perception_service_test', context=context)
    executor = SingleThreadedExecutor(context=context)
    executor.add_node(test_node)
    try:
        yield test_node, executor
    finally:
        executor.shutdown(timeout_sec=1.0)
        test_node.destroy_node()
        context.try_shutdown()


@pytest.fixture(scope='module')
def perceive(node, ros):
    """Return a function that calls /perception/perceive with a frame and returns the answer."""
    test_node, executor = ros
    client = test_node.create_client(Perceive, '/perception/perceive')
    assert client.wait_for_service(timeout_sec=20.0), 'no /perception/perceive'

    def call(frame_msg, attach=False):
        future = client.call_async(Perceive.Request(frame=frame_msg, attach_frame=attach))
        executor.spin_until_future_complete(future, timeout_sec=CALL_TIMEOUT_S)
        assert future.done(), 'no answer from /perception/perceive'
        return future.result()
    return call


def test_a_good_frame_gives_the_observation(perceive):
    frame, truth = arena_frame(np.random.default_rng(0), 'china.jpg', (170, 130), (110, 80))
    answer = perceive(image_msg(frame), attach=True)
    assert answer.success, answer.message
    obs = answer.observation
    assert obs.object_present and len(obs.sensory_vector) == 1280
    assert (obs.encoder_name, obs.detector_name) == ('efficientnet', 'threshold')
    box = (obs.box.x_offset, obs.box.y_offset, obs.box.width, obs.box.height)
    assert iou(box, truth) > 0.8
    assert obs.detection_confidence == 1.0 and 0 < obs.mask_area_fraction < 0.2
    assert 0 < obs.mask_mean_pixel_value < 191.25
    assert obs.header.frame_id == 'cozmo_camera' and obs.frame.width == 320
    # bgr8 is the same picture.
    again = perceive(image_msg(frame, 'bgr8')).observation
    assert np.allclose(again.sensory_vector, obs.sensory_vector, atol=1e-4)
    assert again.frame.width == 0      # not attached when not asked


def test_an_empty_arena_gives_the_minus_one_vector(perceive):
    frame, _ = arena_frame(np.random.default_rng(1), None)
    answer = perceive(image_msg(frame))
    assert answer.success and not answer.observation.object_present
    assert list(answer.observation.sensory_vector) == [-1.0] * 1280


def _bad(kind):
    frame, _ = arena_frame(np.random.default_rng(2))
    msg = image_msg(frame)
    if kind == 'empty':
        return Image(encoding='rgb8')
    if kind == 'encoding':
        msg.encoding = 'mono16'
    elif kind == 'size':
        msg.height = 200     # the buffer holds 240 rows
    elif kind == 'truncated':
        msg.data = msg.data[:1000]
    return msg


@pytest.mark.parametrize('kind,message', [
    ('empty', 'empty image'),
    ('encoding', "unsupported encoding 'mono16'"),
    ('size', 'wrong size: 230400 bytes for 320x200 rgb8'),
    ('truncated', 'truncated buffer: 1000 bytes'),
])
def test_bad_frames_get_an_error_and_the_node_keeps_serving(perceive, kind, message):
    answer = perceive(_bad(kind))
    assert not answer.success and message in answer.message, answer.message
    frame, _ = arena_frame(np.random.default_rng(3))
    assert perceive(image_msg(frame)).success


def test_live_mode_drops_frames_rather_than_queueing(node, ros):
    test_node, executor = ros
    observations = []
    sub = test_node.create_subscription(Observation, '/perception/observation',
                                        observations.append, 10)
    pub = test_node.create_publisher(Image, '/cozmo/camera/image_raw', 10)
    try:
        deadline = time.monotonic() + 10.0
        while pub.get_subscription_count() == 0 and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.1)
        assert pub.get_subscription_count() == 1, 'perception does not follow the camera'
        rng = np.random.default_rng(4)
        frames = [image_msg(arena_frame(rng, 'flower.jpg', (100 + 4 * i, 120), (70, 70))[0])
                  for i in range(40)]
        for msg in frames:          # ~ 40 frames in a few ms: far faster than 1 per 35 ms
            pub.publish(msg)
            executor.spin_once(timeout_sec=0.0)
        sent = time.monotonic()
        while time.monotonic() - sent < 3.0:
            executor.spin_once(timeout_sec=0.05)
        assert observations, 'no observation published'
        assert len(observations) < len(frames), 'every frame was perceived: nothing dropped'
        indices = [obs.frame_index for obs in observations]
        assert indices == sorted(set(indices))
        # The newest frame is perceived last: the node did not fall behind by a queue.
        last = observations[-1]
        assert last.object_present and len(last.sensory_vector) == 1280
        assert last.box.x_offset > 150, 'the last observation is not of the newest frame'
    finally:
        test_node.destroy_subscription(sub)
        test_node.destroy_publisher(pub)


def test_missing_checkpoint_stops_the_node_with_exit_code_2(ros_env, tmp_path):
    path = str(tmp_path / 'clip-vit-base-patch32')
    out = subprocess.run(['ros2', 'run', 'perception', 'perception', '--ros-args',
                          '-p', 'embedder:=clip', '-p', f'clip_model:={path}'],
                         env=ros_env, capture_output=True, text=True, timeout=60)
    assert out.returncode == 2, out.stderr
    assert f"parameter 'clip_model' is '{path}': no such folder" in out.stderr
    assert 'config.json' in out.stderr and 'model.safetensors' in out.stderr
    assert 'Traceback' not in out.stderr
