# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The two nodes in this process: bad parameters named at start, bad input skipped, not fatal."""

import json
import os
import socket
import threading
import time

from curiosity_common import status
import pytest
import rclpy
from rclpy.executors import SingleThreadedExecutor
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

# make test gives every test its own domain (ROS_DOMAIN_ID); alone, one away from users' 0.
DOMAIN_ID = int(os.environ.get('ROS_DOMAIN_ID', '175'))
LATCHED = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                     durability=DurabilityPolicy.TRANSIENT_LOCAL)
DEEP = QoSProfile(depth=50, reliability=ReliabilityPolicy.RELIABLE,
                  durability=DurabilityPolicy.TRANSIENT_LOCAL)


@pytest.fixture
def start():
    """Return a function that starts a node class with parameters (name:=value strings)."""
    nodes = []

    def make(node_class, *parameters):
        if not rclpy.ok():
            rclpy.init(args=['--ros-args'] + [a for p in parameters for a in ('-p', p)],
                       domain_id=DOMAIN_ID)
        nodes.append(node_class())
        return nodes[-1]
    yield make
    for node in nodes:
        if hasattr(node, 'finish'):
            node.finish()
        node.destroy_node()
    rclpy.try_shutdown()


def test_a_bad_topic_name_is_refused_naming_it(start):
    from curiosity_viz.foxglove_node import FoxgloveNode
    with pytest.raises(ValueError) as error:
        start(FoxgloveNode, 'port:=0', "topics:=['/ok', '/not ok']")
    assert "parameter 'topics': '/not ok' is not a topic name" in str(error.value)


def test_a_port_in_use_is_refused_naming_it(start):
    from curiosity_viz.foxglove_node import FoxgloveNode
    with socket.create_server(('127.0.0.1', 0)) as taken:
        port = taken.getsockname()[1]
        with pytest.raises(ValueError) as error:
            start(FoxgloveNode, f'port:={port}')
    assert f"parameters 'host'/'port': cannot serve on 127.0.0.1:{port}" in str(error.value)
    assert 'Address already in use' in str(error.value)


def test_port_0_serves_on_a_free_port_and_the_defaults_are_the_live_topics(start):
    from curiosity_viz.foxglove_client import FoxgloveClient
    from curiosity_viz.foxglove_node import FoxgloveNode
    node = start(FoxgloveNode, 'port:=0')
    assert node.server.port > 0 and node.url == f'ws://127.0.0.1:{node.server.port}'
    assert node.topics == ['/curiosity/annotated_image', '/curiosity/turn', '/cozmo/pose']
    with FoxgloveClient(port=node.server.port, timeout=5) as client:
        assert client.server_info['name'] == 'curiosity'
        # Their channels are there before the topics are: opened before the server started,
        # they come in the client's first advertisement (foxglove_node.py says why).
        client.channel('/cozmo/pose', timeout=5)
        assert {c['topic']: c['schemaName'] for c in client.channels.values()} == {
            '/curiosity/annotated_image': 'sensor_msgs/msg/Image',
            '/curiosity/turn': 'curiosity_msgs/msg/Turn',
            '/cozmo/pose': 'curiosity_msgs/msg/RobotPose'}
    assert node.counts == {}                # no topic followed: none is in the graph


def _frame_turn_observation(stamp, index, encoding='rgb8', present=True):
    from curiosity_msgs.msg import Observation, Turn
    from sensor_msgs.msg import Image
    frame = Image(height=240, width=320, encoding=encoding, step=960)
    frame.data = bytes(230_400)
    turn = Turn(index=index, region_id=4, category_id=2, status=status.STATUS_OK)
    observation = Observation(object_present=present)
    observation.box.x_offset, observation.box.y_offset = 10, 20
    observation.box.width, observation.box.height = 30, 40
    for message in (frame, turn, observation):
        message.header.stamp.sec, message.header.stamp.nanosec = stamp, 0
        message.header.frame_id = 'cozmo_camera'
    return frame, turn, observation


def test_the_annotator_pairs_draws_and_skips_bad_input(start):
    from curiosity_msgs.msg import Observation, Turn
    from curiosity_viz.annotator_node import AnnotatorNode
    from sensor_msgs.msg import Image
    from std_msgs.msg import String
    annotator = start(AnnotatorNode)
    peer = rclpy.create_node('annotator_test_peer')
    got = []
    peer.create_subscription(Image, '/curiosity/annotated_image', got.append, DEEP)
    publishers = [peer.create_publisher(cls, topic, DEEP) for cls, topic in (
        (Image, '/curiosity/frame'), (Turn, '/curiosity/turn'),
        (Observation, '/curiosity/observation'))]
    lexicon = peer.create_publisher(String, '/grounding/lexicon', LATCHED)
    executor = SingleThreadedExecutor()
    executor.add_node(annotator)
    executor.add_node(peer)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        lexicon.publish(String(data='not json'))           # warned about, not fatal
        lexicon.publish(String(data=json.dumps({'format': 'grounding-lexicon', 'version': 1,
                                                'words': [{'category_id': 2,
                                                           'word': 'cat'}]})))
        deadline = time.monotonic() + 10
        while annotator.words != {2: 'cat'} and time.monotonic() < deadline:
            time.sleep(0.02)
        assert annotator.words == {2: 'cat'}
        # Turn 1's frame has an encoding the annotator does not draw on: refused, logged.
        turns = [_frame_turn_observation(100, 0), _frame_turn_observation(101, 1, 'yuv422'),
                 _frame_turn_observation(102, 2, present=False)]
        for parts in turns:
            for publisher, message in reversed(list(zip(publishers, parts))):
                publisher.publish(message)                  # observation first, then turn
        while (len(got) < 2 or annotator.refused < 1) and time.monotonic() < deadline:
            time.sleep(0.02)
    finally:
        executor.shutdown()
        spinner.join(timeout=5)
        peer.destroy_node()
    assert sorted(m.header.stamp.sec for m in got) == [100, 102] and annotator.refused == 1
    first = next(m for m in got if m.header.stamp.sec == 100)
    assert (first.width, first.height, first.encoding, first.step) == (320, 240, 'rgb8', 960)
    assert first.header.frame_id == 'cozmo_camera'
    assert tuple(bytes(first.data)[3 * (20 * 320 + 25):][:3]) == (0, 255, 0)   # the box
    assert annotator.finish() == ('2 images published, 0 turns without a frame, 1 frames '
                                  'refused, 0 turns incomplete, 0 late parts')
