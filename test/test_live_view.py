# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The live view across processes: a run annotated and served to a Foxglove client.

A 10-turn run on the simulator (bridge, perception with the presence embedder, curiosity) with
the annotator and the foxglove node beside it. Every annotated image this process receives is
the turn's frame drawn as curiosity_viz.annotate draws it from the turn's own messages and the
lexicon's word; a turn that saw an object has its box; and a WebSocket client of the foxglove
node gets the annotated image as a channel message, the ROS message byte for byte, while the
turn channel is advertised with its schema.
"""

import re
import subprocess
import threading
import time

from conftest import DOMAIN_ID
from procs import stop_processes, wait_for_log

TURNS = 10
SEED = 1
ANNOTATED = '/curiosity/annotated_image'
LEXICON = {'format': 'grounding-lexicon', 'version': 1,
           'words': [{'category_id': 0, 'word': 'cat'}]}


def _stamp(message):
    return (message.header.stamp.sec, message.header.stamp.nanosec)


class Listener:
    """This process's subscriptions: the annotated images and each turn's own messages."""

    def __init__(self, context):
        import rclpy
        from curiosity_msgs.msg import Observation, Turn
        from rclpy.executors import SingleThreadedExecutor
        from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy
        from sensor_msgs.msg import Image
        from std_msgs.msg import String
        import json
        self.node = rclpy.create_node('live_view_test', context=context)
        deep = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.TRANSIENT_LOCAL)
        latched = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                             durability=DurabilityPolicy.TRANSIENT_LOCAL)
        self.got = {name: {} for name in ('annotated', 'frame', 'observation', 'turn')}
        self.lock = threading.Lock()
        for name, cls, topic in (('annotated', Image, ANNOTATED),
                                 ('frame', Image, '/curiosity/frame'),
                                 ('observation', Observation, '/curiosity/observation'),
                                 ('turn', Turn, '/curiosity/turn')):
            self.node.create_subscription(cls, topic, lambda m, n=name: self._take(n, m), deep)
        # wac's latched words, as wac publishes them: category 0 (the root, all 10 turns) is
        # 'cat'.
        self.lexicon = self.node.create_publisher(String, '/grounding/lexicon', latched)
        self.lexicon.publish(String(data=json.dumps(LEXICON)))
        self.executor = SingleThreadedExecutor(context=context)
        self.executor.add_node(self.node)
        self.spinner = threading.Thread(target=self.executor.spin, daemon=True)
        self.spinner.start()

    def _take(self, name, message):
        with self.lock:
            self.got[name][_stamp(message)] = message

    def count(self, name):
        with self.lock:
            return len(self.got[name])

    def close(self):
        self.executor.shutdown()
        self.spinner.join(timeout=5)
        self.node.destroy_node()


def _wait(condition, timeout):
    deadline = time.monotonic() + timeout
    while not condition():
        if time.monotonic() > deadline:
            return False
        time.sleep(0.05)
    return True


def test_a_run_is_annotated_and_served_to_foxglove(ros_env, tmp_path, ros_context):
    from curiosity_viz.annotate import annotate, frame_to_rgb
    from curiosity_viz.annotator_node import annotation_of
    from curiosity_viz.foxglove_client import FoxgloveClient
    import numpy as np
    from rclpy.serialization import deserialize_message
    from sensor_msgs.msg import Image
    assert ros_env['ROS_DOMAIN_ID'] == str(DOMAIN_ID)
    started = time.monotonic()
    procs, logs = [], {}

    def start(name, *command):
        logs[name] = tmp_path / f'{name}.log'
        procs.append(subprocess.Popen(['ros2', 'run', *command], env=ros_env, cwd=tmp_path,
                                      stdout=logs[name].open('w'), stderr=subprocess.STDOUT))
    listener = client = None
    try:
        start('annotator', 'curiosity_viz', 'annotator')
        start('foxglove', 'curiosity_viz', 'foxglove', '--ros-args', '-p', 'port:=0')
        start('bridge', 'cozmo_bridge', 'bridge', '--ros-args', '-p', f'seed:={SEED}',
              '-p', 'camera_rate_hz:=0.0')
        start('perception', 'perception', 'perception', '--ros-args',
              '-p', 'embedder:=presence')
        for name, ready in (('annotator', 'annotator up'), ('foxglove', r'foxglove up'),
                            ('bridge', 'bridge up'), ('perception', 'perception up')):
            assert wait_for_log(logs[name], ready, 30), logs[name].read_text()
        port = int(re.search(r'serving ws://127\.0\.0\.1:(\d+)',
                             logs['foxglove'].read_text()).group(1))
        listener = Listener(ros_context)
        assert wait_for_log(logs['annotator'], r'lexicon: 1 words', 15), \
            logs['annotator'].read_text()
        # Subscribed before the run: a Foxglove client gets what is logged after it subscribes.
        client = FoxgloveClient(port=port, timeout=10)
        image_channel = client.channel(ANNOTATED, timeout=15)
        assert image_channel['schemaName'] == 'sensor_msgs/msg/Image'
        assert image_channel['encoding'] == 'cdr'
        assert image_channel['schemaEncoding'] == 'ros2msg'
        subscription = client.subscribe(image_channel['id'])

        start('curiosity', 'curiosity', 'curiosity', '--ros-args', '-p', f'seed:={SEED}',
              '-p', f'turns:={TURNS}', '-p', 'preset:=experiment2')
        assert wait_for_log(logs['curiosity'], rf'{TURNS} turns done \(0 failed\)', 40), \
            logs['curiosity'].read_text()
        assert _wait(lambda: all(listener.count(n) == TURNS for n in
                                 ('frame', 'observation', 'turn')), 10), listener.got
        # The annotated images of the last turns: reliable, so they come (or come again from
        # the annotator's transient-local history, 5 deep, for a subscription that matched late).
        assert _wait(lambda: listener.count('annotated') >= 5, 10), listener.count('annotated')
        _, payload = client.message(subscription, timeout=10)
        served = [deserialize_message(payload, Image)]
        turn_channel = client.channel('/curiosity/turn', timeout=10)
        assert turn_channel['schemaName'] == 'curiosity_msgs/msg/Turn'
        assert 'MSG: curiosity_msgs/MotorCommand' in turn_channel['schema']
        # curiosity exits by itself after its turns: no signal while Python finalises it.
        procs[-1].wait(timeout=60)
    finally:
        codes = stop_processes(procs)
        if client is not None:
            client.close()
        if listener is not None:
            listener.close()
    # Each log's end in full (a dict's repr is cut short by pytest).
    assert codes == [0] * len(procs), f'exit codes {codes}:\n' + '\n'.join(
        f'--- {n}:\n{p.read_text()[-2000:]}' for n, p in logs.items())
    text = logs['annotator'].read_text()
    assert f'annotator shutting down ({TURNS} images published, 0 turns without a frame, ' \
           '0 frames refused, 0 turns incomplete' in text, text
    assert 'Traceback' not in text + logs['foxglove'].read_text()

    got = listener.got

    def expected(stamp):
        """Return the turn's frame as the annotator must draw it, and the frame itself."""
        turn, frame = got['turn'][stamp], got['frame'][stamp]
        rgb = frame_to_rgb(frame.height, frame.width, frame.encoding, frame.step, frame.data)
        word = 'cat' if turn.category_id == 0 else ''
        return annotate(rgb, annotation_of(turn, got['observation'][stamp], word)), rgb

    with_object = 0
    for stamp, image in got['annotated'].items():
        frame, observation = got['frame'][stamp], got['observation'][stamp]
        assert (image.width, image.height, image.encoding, image.step) == (
            frame.width, frame.height, 'rgb8', 3 * frame.width)
        assert image.header.frame_id == 'cozmo_camera'
        drawn, rgb = expected(stamp)
        pixels = np.frombuffer(bytes(image.data), np.uint8).reshape(drawn.shape)
        assert np.array_equal(pixels, drawn), f'turn {got["turn"][stamp].index}'
        assert not np.array_equal(pixels, rgb)
        if observation.object_present:
            with_object += 1
            b = observation.box
            assert tuple(pixels[b.y_offset, b.x_offset + b.width // 2]) == (0, 255, 0)
    assert with_object >= 1, [t.object_present for t in got['turn'].values()]
    # Foxglove got the ROS message itself: a turn's annotated image, byte for byte.
    image = served[0]
    assert (image.width, image.height, image.encoding) == (320, 240, 'rgb8')
    assert bytes(image.data) == expected(_stamp(image))[0].tobytes()
    print(f'live view test: {time.monotonic() - started:.1f} s, {len(got["annotated"])} '
          f'annotated images received, {with_object} with an object')
