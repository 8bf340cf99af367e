# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Ctrl-C while messages pour in: every node exits 0, with no traceback.

rclpy's own SIGINT handler raises KeyboardInterrupt wherever the main thread is; when that is
inside the conversion of a message being taken, it surfaces as "RuntimeError: Unable to convert
call argument '0' to Python object" and exit code 1 (it failed CI once;
ros/joint_state_publisher#117 is the same fault). Our nodes' signals only set a flag. Before that
change the same flood made the wac node fail 4 of 20 times.
"""

import pathlib
import random
import signal
import subprocess
import time

from curiosity_msgs.msg import RobotPose, Turn
import pytest
import rclpy

TRIES = 6
UP_TIMEOUT_S = 30.0

CASES = {
    'wac': (['grounding', 'wac'], Turn, '/curiosity/turn', 'wac up'),
    'curiosity': (['curiosity', 'curiosity'], RobotPose, '/cozmo/pose', 'bridge is up'),
}


@pytest.fixture
def publisher_node(ros_context):
    """Give a node of this process, on the test's domain, to publish from."""
    node = rclpy.create_node('ctrl_c_flooder', context=ros_context)
    yield node
    node.destroy_node()


def _flood(publisher, msg_type, seconds):
    deadline = time.monotonic() + seconds
    while time.monotonic() < deadline:
        publisher.publish(msg_type())


@pytest.mark.parametrize('name', sorted(CASES))
def test_ctrl_c_mid_flood_exits_cleanly(name, ros_env, tmp_path, publisher_node):
    command, msg_type, topic, up_line = CASES[name]
    publisher = publisher_node.create_publisher(msg_type, topic, 10)
    rng = random.Random(7)
    for attempt in range(TRIES):
        log = pathlib.Path(tmp_path, f'{name}-{attempt}.log')
        with log.open('w') as stream:
            proc = subprocess.Popen(['ros2', 'run', *command], env=ros_env, stdout=stream,
                                    stderr=subprocess.STDOUT)
        try:
            deadline = time.monotonic() + UP_TIMEOUT_S
            while up_line not in log.read_text() and time.monotonic() < deadline:
                _flood(publisher, msg_type, 0.05)
            assert up_line in log.read_text(), log.read_text()
            _flood(publisher, msg_type, rng.uniform(0.1, 0.5))
            proc.send_signal(signal.SIGINT)
            _flood(publisher, msg_type, 0.3)     # messages keep arriving while it stops
            code = proc.wait(timeout=20)
        finally:
            if proc.poll() is None:
                proc.kill()
                proc.wait()
        text = log.read_text()
        assert code == 0 and 'Traceback' not in text, f'attempt {attempt}: exit {code}\n{text}'
        assert 'shutting down' in text, text
