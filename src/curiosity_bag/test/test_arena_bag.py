# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The arena in the bag: the /cozmo/arena message reads back, the metadata names the layout."""

import hashlib
import math
import os
import pathlib
import subprocess
import sys
import time

from curiosity_bag.bag_layout import TOPICS
from curiosity_bag.bag_reader import RunBag
from curiosity_bag.run_metadata import decode_run_info, encode_run_info
from curiosity_bag.synthetic import arena_cdr, write_run
from curiosity_common.topics import ARENA_TOPIC
import yaml

LAYOUT = '# two objects\nobjects:\n  - {name: cat, look: cat}\n  - {name: duck, look: duck}\n'


def test_the_arena_topic_is_in_the_layout_latched():
    assert TOPICS[ARENA_TOPIC] == ('curiosity_msgs/msg/Arena', (1, True))


def test_a_bag_with_an_arena_reads_it_back(tmp_path):
    writer = write_run(tmp_path / 'run', 3, close=False)
    writer.write(ARENA_TOPIC, 10**7, arena_cdr(LAYOUT, 'config/two.yaml', 0.375,
                                               {'cat': 0.25, 'duck': 0.125}))
    writer.close()
    arena = RunBag(tmp_path / 'run').arena
    assert arena['source'] == 'config/two.yaml' and arena['layout_yaml'] == LAYOUT
    assert arena['layout'] == yaml.safe_load(LAYOUT)
    assert arena['sha256'] == hashlib.sha256(LAYOUT.encode()).hexdigest()
    assert arena['object_in_view_share'] == 0.375
    assert arena['object_shares'] == {'cat': 0.25, 'duck': 0.125}
    assert arena['grid'] == {'rotation_step_deg': 5.0, 'distance_step_mm': 20.0,
                             'commands': 576, 'refused_commands': 0}


def test_a_bag_without_the_arena_gives_none_and_empty_metadata(tmp_path):
    write_run(tmp_path / 'run', 2)
    run = RunBag(tmp_path / 'run')
    assert run.arena is None
    assert len(run.turns()) == 2        # an older bag still reads
    assert (run.info['arena_source'], run.info['arena_sha256']) == ('', '')


def test_arena_keys_missing_from_older_metadata_read_empty():
    custom = encode_run_info({'run_id': 'r', 'preset': 'p'})
    for key in ('arena_source', 'arena_sha256', 'arena_object_in_view_share'):
        custom.pop(key)
    assert decode_run_info(custom)['arena_object_in_view_share'] == ''


def _spin_until(executor, condition, timeout_s=20.0):
    deadline = time.monotonic() + timeout_s
    while not condition() and time.monotonic() < deadline:
        executor.spin_once(timeout_sec=0.05)
    return condition()


def _recorder_probe(tmp_path):
    """Run in a child process (see below): rclpy in this one would break later forks."""
    import rclpy
    from curiosity_bag.recorder_node import RecorderNode
    from curiosity_common.ros.qos import ARENA_QOS, RUN_INFO_QOS
    from curiosity_common.topics import RUN_INFO_TOPIC
    from curiosity_msgs.msg import Arena, RunInfo
    from rclpy.executors import SingleThreadedExecutor

    # The recorder's parameters come from the command line, as `ros2 run` gives them.
    rclpy.init(args=['--ros-args', '-p', f'bag_root:={tmp_path}'],
               domain_id=int(os.environ.get('ROS_DOMAIN_ID', '151')))
    executor = SingleThreadedExecutor()
    try:
        bridge = rclpy.create_node('fake_bridge')
        arena_pub = bridge.create_publisher(Arena, ARENA_TOPIC, ARENA_QOS)
        arena_pub.publish(Arena(source='config/two.yaml', layout_yaml=LAYOUT, sha256='ab' * 32,
                                object_in_view_share=math.nan, object_names=['cat', 'duck'],
                                object_shares=[math.nan, math.nan]))
        recorder = RecorderNode()              # joins after the arena was published
        executor.add_node(bridge)
        executor.add_node(recorder)
        assert _spin_until(executor, lambda: recorder.arena is not None), 'no arena came'
        assert recorder.writer is None          # held until the run tells its identity
        run_pub = bridge.create_publisher(RunInfo, RUN_INFO_TOPIC, RUN_INFO_QOS)
        run = RunInfo(run_id='20261217T000000Z_test_s0', preset='test', seed=0)
        run.header.stamp = bridge.get_clock().now().to_msg()
        run_pub.publish(run)
        assert _spin_until(executor, lambda: recorder.writer is not None), 'no RunInfo came'
        recorder.finish()
        bag = RunBag(tmp_path / run.run_id)
        assert bag.arena['source'] == 'config/two.yaml' and bag.arena['layout_yaml'] == LAYOUT
        assert math.isnan(bag.arena['object_in_view_share'])
        assert bag.arena['object_shares'].keys() == {'cat', 'duck'}
        assert (bag.info['arena_source'], bag.info['arena_sha256'],
                bag.info['arena_object_in_view_share']) == ('config/two.yaml', 'ab' * 32, 'nan')
    finally:
        executor.shutdown()
        rclpy.shutdown()


def test_the_recorder_keeps_an_arena_latched_before_the_bag_opened(tmp_path):
    # In a child process: a process that ran rclpy crashes in the forks that flake8's checks
    # make later in the same test session.
    child = subprocess.run([sys.executable, __file__, str(tmp_path)], capture_output=True,
                           text=True, timeout=120)
    assert child.returncode == 0, child.stdout + child.stderr


if __name__ == '__main__':
    _recorder_probe(pathlib.Path(sys.argv[1]))
