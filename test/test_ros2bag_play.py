# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
`ros2 bag info` and the options of `ros2 bag play`, across processes.

Bags are written here with rosbags; a listener process (ros2cli_fixtures/listener.py) prints what
the player publishes, a trigger process calls the player's services.
"""

import pathlib
import signal
import subprocess
import sys
import threading
import time

from curiosity_ros2cli.playclock import PlayClock
import numpy as np
import pytest
from rosbags.rosbag2 import StoragePlugin
from rosbags.rosbag2 import Writer
from rosbags.typesys import get_types_from_msg
from test_ros2cli import child_env
from test_ros2cli import ros2
from test_ros2cli import ros2_command
from test_ros2cli import stop
from test_ros2cli import watch
from test_ros2cli import Watched

FIXTURES = pathlib.Path(__file__).resolve().parent / 'ros2cli_fixtures'
T0 = 1_700_000_000 * 10**9
CHAT = '/play/chat'
SLOW = '/play/slow'
BLOB = '/play/blob'
BROKEN = '/play/broken'
BLOB_TYPE = 'ros2cli_test_msgs/msg/Blob'
BROKEN_TYPE = 'ros2cli_test_msgs/msg/Broken'
N_CHAT = 300


def _write_bag(path, unknown_types=False):
    from curiosity_ros2cli import bagtypes
    store = bagtypes.new_typestore()
    string = store.types['std_msgs/msg/String']
    with Writer(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        chat = writer.add_connection(CHAT, 'std_msgs/msg/String', typestore=store)
        slow = writer.add_connection(SLOW, 'std_msgs/msg/String', typestore=store)
        rows = [(T0 + i * 20_000_000, chat, f'chat {i}') for i in range(N_CHAT)]
        rows += [(T0 + i * 250_000_000, slow, f'slow {i}') for i in range(4)]
        if unknown_types:
            store.register(get_types_from_msg(
                'geometry_msgs/Point where\nstring label\nuint8[] blob\nint32[3] fixed',
                BLOB_TYPE))
            blob = writer.add_connection(BLOB, BLOB_TYPE, typestore=store)
            point = store.types['geometry_msgs/msg/Point']
            for i in range(5):
                msg = store.types[BLOB_TYPE](
                    where=point(1.0, 2.0, float(i)), label=f'blob {i}',
                    blob=np.arange(i, dtype=np.uint8), fixed=np.array([1, 2, 3], np.int32))
                rows.append((T0 + i * 20_000_000, blob, store.serialize_cdr(msg, BLOB_TYPE)))
            # A definition that names a type the bag does not hold.
            broken = writer.add_connection(BROKEN, BROKEN_TYPE, msgdef='ros2cli_test_msgs/Gone x',
                                           rihs01='RIHS01_' + '0' * 64)
            rows.append((T0, broken, b'\0\1\0\0'))
        for stamp, connection, value in sorted(rows, key=lambda r: r[0]):
            data = value if not isinstance(value, str) else store.serialize_cdr(
                string(data=value), 'std_msgs/msg/String')
            writer.write(connection, stamp, data)
    return path


@pytest.fixture(scope='module')
def bag(tmp_path_factory):
    """Write a bag of two String topics: 300 messages 20 ms apart, 4 messages 250 ms apart."""
    return _write_bag(tmp_path_factory.mktemp('play') / 'bag')


class Listener:
    """The listener child: lines '<monotonic> <topic> <value>', waited for and gathered."""

    def __init__(self, *topics, bag=None, env=None):
        """Start it and wait for its 'ready'."""
        cmd = [sys.executable, str(FIXTURES / 'listener.py'), *topics]
        if bag:
            cmd += ['--bag', str(bag)]
        self.watched = Watched(cmd, env)
        if not self.watched.wait_for(lambda out, _: out.startswith('ready\n')):
            out, err = self.watched.stop(signal.SIGTERM)
            pytest.fail(f'listener did not start: {out}{err}')

    @staticmethod
    def _parse(out):
        got = {}
        for line in out.splitlines()[1:]:  # after 'ready'
            stamp, topic, value = line.split(' ', 2)
            got.setdefault(topic, []).append((float(stamp), value))
        return got

    def wait_for(self, counts, timeout=15.0):
        """Wait until each topic of counts has had at least its number of messages."""
        return self.watched.wait_for(lambda out, _: all(
            len(self._parse(out).get(topic, ())) >= n for topic, n in counts.items()), timeout)

    def finish(self):
        """Stop it; return {topic: [(time, value), ...]} and its stderr."""
        out, err = self.watched.stop(signal.SIGTERM)
        return self._parse(out), err


def _trigger(*services):
    result = subprocess.run([sys.executable, str(FIXTURES / 'trigger.py'), *services],
                            env=child_env(), capture_output=True, text=True, timeout=30)
    assert result.returncode == 0, result.stdout + result.stderr
    return dict(line.split(' ', 1) for line in result.stdout.splitlines())


def _write_acked_bag(path, topics, n, pad=0):
    """Write a bag of n std_msgs/String 'TOPIC I PADDING' on each topic, 1 ms apart."""
    from curiosity_ros2cli import bagtypes
    store = bagtypes.new_typestore()
    string = store.types['std_msgs/msg/String']
    with Writer(path, version=8, storage_plugin=StoragePlugin.MCAP) as writer:
        connections = [writer.add_connection(t, 'std_msgs/msg/String', typestore=store)
                       for t in topics]
        for i in range(n):
            for k, connection in enumerate(connections):
                writer.write(connection, T0 + i * 1_000_000 + k, store.serialize_cdr(
                    string(data=f'{connection.topic} {i} ' + 'x' * pad),
                    'std_msgs/msg/String'))
    return path


def _player(*args):
    return subprocess.Popen(ros2_command() + ['bag', 'play', *[str(a) for a in args]],
                            env=child_env(), text=True, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE)


# --- no graph needed ----------------------------------------------------------------------------

def test_play_clock_rate_pause_and_jump():
    now = [10.0]
    clock = PlayClock(5 * 10**9, rate=2.0, now=lambda: now[0])
    now[0] += 1.0
    assert clock.bag_now() == 7 * 10**9
    assert clock.pause() and not clock.pause()
    now[0] += 3.0
    assert clock.bag_now() == 7 * 10**9 and clock.wall_until(8 * 10**9) is None
    assert clock.resume() and not clock.resume()
    assert clock.wall_until(8 * 10**9) == pytest.approx(0.5)
    clock.jump(20 * 10**9)
    assert clock.bag_now() == 20 * 10**9 and clock.wall_until(19 * 10**9) == 0.0
    assert clock.toggle() is True and clock.toggle() is False
    with pytest.raises(ValueError):
        PlayClock(0, rate=0.0)


def test_info_shows_duration_times_and_counts(bag):
    info = ros2('bag', 'info', bag)
    assert info.returncode == 0, info.stderr
    out = info.stdout
    last = T0 + (N_CHAT - 1) * 20_000_000
    assert 'Duration:          5.980000000s' in out
    assert f'({T0 // 10**9}.000000000)' in next(x for x in out.splitlines()
                                                if x.startswith('Start:'))
    assert f'({last // 10**9}.{last % 10**9:09d})' in next(x for x in out.splitlines()
                                                           if x.startswith('End:'))
    assert f'Messages:          {N_CHAT + 4}' in out
    assert (f'Topic: {CHAT} | Type: std_msgs/msg/String | Count: {N_CHAT} | '
            'Serialization Format: cdr') in out
    assert f'Topic: {SLOW} | Type: std_msgs/msg/String | Count: 4 |' in out


def test_rate_zero_is_refused_with_the_fast_flag_named(bag):
    result = ros2('bag', 'play', bag, '--rate', '0')
    assert result.returncode == 1 and '--as-fast-as-possible' in result.stderr
    assert 'Traceback' not in result.stderr


# --- across processes ---------------------------------------------------------------------------

def test_as_fast_as_possible_keeps_every_message_in_order(bag):
    listener = Listener(f'{CHAT}=std_msgs/msg/String')
    played = ros2('bag', 'play', bag, '--topics', CHAT, '--as-fast-as-possible')
    listener.wait_for({CHAT: N_CHAT})
    got, err = listener.finish()
    assert played.returncode == 0, played.stderr
    values = [v for _, v in got.get(CHAT, [])]
    assert values == [f'chat {i}' for i in range(N_CHAT)], err
    spread = got[CHAT][-1][0] - got[CHAT][0][0]
    assert spread < 1.5, f'{N_CHAT} messages (5.98 s of bag) took {spread:.2f} s'


def test_start_paused_play_next_and_resume_through_services(bag):
    listener = Listener(f'{SLOW}=std_msgs/msg/String')
    player = _player(bag, '--topics', SLOW, '--start-paused')
    try:
        assert _trigger('/rosbag2_player/is_paused') == {'/rosbag2_player/is_paused': 'True '}
        # The listener stamps with time.monotonic() too (one clock for every process).
        asked_next = time.monotonic()
        replies = _trigger('/rosbag2_player/play_next', '/rosbag2_player/is_paused')
        assert replies['/rosbag2_player/play_next'].startswith('True')
        assert replies['/rosbag2_player/is_paused'].startswith('True')
        assert listener.wait_for({SLOW: 1})
        asked_resume = time.monotonic()
        assert _trigger('/rosbag2_player/resume')['/rosbag2_player/resume'].startswith('True')
        player.wait(timeout=15)
        listener.wait_for({SLOW: 4})
    finally:
        out, err = stop(player)
        got, _ = listener.finish()
    assert player.returncode == 0, err
    stamps = [t for t, _ in got[SLOW]]
    assert [v for _, v in got[SLOW]] == [f'slow {i}' for i in range(4)]
    # Nothing came while paused: 'slow 0' came by play_next, the rest, 250 ms apart, only
    # after the resume.
    assert stamps[0] > asked_next and stamps[1] > asked_resume, (stamps, asked_next)
    assert 0.15 < stamps[3] - stamps[2] < 0.5
    assert 'Resuming play.' in err


def test_clock_publishes_the_playback_time(bag):
    listener = Listener('/clock=rosgraph_msgs/msg/Clock', f'{SLOW}=std_msgs/msg/String')
    played = ros2('bag', 'play', bag, '--topics', SLOW, '--clock', '20')
    listener.wait_for({SLOW: 4})
    got, err = listener.finish()
    assert played.returncode == 0, played.stderr
    ticks = got['/clock']
    values = [int(v) for _, v in ticks]
    assert values == sorted(values)
    playing = [(t, v) for t, v in zip([t for t, _ in ticks], values) if T0 < v < T0 + 750e6]
    # 0.75 s of bag at 20 Hz: about 15 ticks (discovery may cost the first ones).
    assert 8 <= len(playing) <= 20, values
    (t_a, v_a), (t_b, v_b) = playing[0], playing[-1]
    assert abs((v_b - v_a) / 1e9 - (t_b - t_a)) < 0.1  # bag time follows wall time at rate 1
    first_slow = got[SLOW][0][0]
    assert all(v >= T0 for t, v in zip([t for t, _ in ticks], values) if t > first_slow)


def test_unknown_types_play_from_the_bag_and_undefined_ones_are_skipped(tmp_path):
    bag = _write_bag(tmp_path / 'unknown', unknown_types=True)
    listener = Listener(f'{BLOB}={BLOB_TYPE}', f'{SLOW}=std_msgs/msg/String', bag=bag)
    # Every type from the bag's definitions, so that the generated String typesupport of the
    # listener shows they interoperate.
    env = child_env(CURIOSITY_ROS2_BAG_PLAY_FROM_SCHEMA='1')
    played = ros2('bag', 'play', bag, '--topics', BLOB, SLOW, BROKEN, '--rate', '4', env=env)
    listener.wait_for({BLOB: 5, SLOW: 4})
    got, err = listener.finish()
    assert played.returncode == 0, played.stderr
    assert 'Traceback' not in played.stderr
    assert [v for _, v in got[BLOB]] == [f'blob {i}' for i in range(5)], err
    assert [v for _, v in got[SLOW]] == [f'slow {i}' for i in range(4)]
    warnings = [x for x in played.stderr.splitlines() if '[WARN]' in x]
    assert len(warnings) == 1, played.stderr
    assert f"Skipping topic '{BROKEN}' of type '{BROKEN_TYPE}'" in warnings[0]
    assert 'ros2cli_test_msgs/msg/Gone' in warnings[0]


def test_as_fast_as_possible_delivers_the_end_of_the_bag_to_reliable_subscribers(
        tmp_path, ros_context):
    # The player used to destroy its publishers 0.2 s after the last publish, with the end of
    # the bag still unacknowledged: a reliable subscriber lost it now and then (exit 0, no word).
    # Messages of 16 KB keep the publishers' queues busy enough for that to show.
    import rclpy
    from rclpy.executors import SingleThreadedExecutor
    from rclpy.qos import QoSProfile
    from std_msgs.msg import String
    topics = ('/play/acked/a', '/play/acked/b')
    n, plays = 300, 5
    bag = _write_acked_bag(tmp_path / 'acked', topics, n, pad=16_000)
    node = rclpy.create_node('ros2cli_test_acked', context=ros_context)
    got = {t: [] for t in topics}
    arrived = threading.Condition()

    def take(msg, topic):
        with arrived:
            got[topic].append(msg.data.split(' ', 2)[1])
            arrived.notify_all()
    for topic in topics:
        # Reliable, volatile, keep last deeper than the bag: nothing is overwritten here.
        node.create_subscription(String, topic, lambda m, t=topic: take(m, t),
                                 QoSProfile(depth=2 * n))
    executor = SingleThreadedExecutor(context=ros_context)
    executor.add_node(node)
    spinner = threading.Thread(target=executor.spin, daemon=True)
    spinner.start()
    try:
        for play in range(plays):
            with arrived:
                for values in got.values():
                    values.clear()
            played = ros2('bag', 'play', bag, '--as-fast-as-possible', timeout=60)
            assert played.returncode == 0, played.stderr
            assert '[WARN]' not in played.stderr, played.stderr
            # Every message was acknowledged before the player exited: it is here or about
            # to be taken by the executor.
            with arrived:
                arrived.wait_for(lambda: all(len(v) >= n for v in got.values()), timeout=10)
                counts = {t: len(v) for t, v in got.items()}
                complete = all(v == [str(i) for i in range(n)] for v in got.values())
            assert complete, f'play {play + 1} of {plays}: {counts} of {n} each'
    finally:
        executor.shutdown()
        spinner.join(timeout=5)
        node.destroy_node()


def test_unacknowledged_messages_are_named_in_one_warning(tmp_path):
    # A reliable subscriber stopped (SIGSTOP) after it matched never acknowledges: the player
    # waits --wait-for-acks seconds, names the topic in one warning and still exits 0.
    topic = '/play/acked/stuck'
    bag = _write_acked_bag(tmp_path / 'stuck', (topic,), 20)
    listener = Listener(f'{topic}=std_msgs/msg/String')
    stopped = False
    # Paused, the player says so once its publishers matched the subscriptions in the graph.
    cmd = ros2_command() + ['bag', 'play', bag, '--as-fast-as-possible', '--start-paused',
                            '--wait-for-acks', '1', '--wait-for-subscribers', '10']
    with watch(cmd) as player:
        try:
            assert player.wait_for(lambda _, err: 'Playback paused' in err), player.stop()
            listener.watched.proc.send_signal(signal.SIGSTOP)
            stopped = True
            assert _trigger('/rosbag2_player/resume')['/rosbag2_player/resume'].startswith('True')
            player.proc.wait(timeout=30)
            out, err = player.stop()
        finally:
            if stopped:
                listener.watched.proc.send_signal(signal.SIGCONT)
            listener.finish()
    assert player.proc.returncode == 0, err
    warnings = [x for x in err.splitlines() if '[WARN]' in x]
    assert len(warnings) == 1, err
    assert f"'{topic}' (up to 20 of its 20 messages)" in warnings[0], err
