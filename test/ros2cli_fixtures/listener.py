# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Print what arrives on some topics, one line each: '<monotonic time> <topic> <value>'.

Types installed here are subscribed with their generated typesupport; others (--bag given) with
curiosity_ros2cli.dyntypes from the bag's stored definitions, deserialized by rosbags.
"""

import argparse
import sys
import time

import fixture_node
from rclpy.qos import QoSProfile
from rclpy.qos import QoSReliabilityPolicy


def _value(msg):
    if hasattr(msg, 'clock'):
        return str(msg.clock.sec * 10**9 + msg.clock.nanosec)
    for field in ('data', 'label'):
        if hasattr(msg, field):
            return str(getattr(msg, field))
    return repr(msg)


def main(argv=None):
    """Subscribe to TOPIC=TYPE pairs until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('topics', nargs='+', metavar='TOPIC=TYPE')
    parser.add_argument('--bag', help='bag whose definitions describe types not installed')
    args = parser.parse_args(argv)
    node, stop = fixture_node.start('ros2cli_test_listener')
    store = None
    for spec in args.topics:
        topic, type_name = spec.split('=')
        qos = QoSProfile(depth=1000)
        if topic == '/clock':
            qos.reliability = QoSReliabilityPolicy.BEST_EFFORT

        def show(msg, topic=topic):
            print(f'{time.monotonic():.6f} {topic} {_value(msg)}', flush=True)
        try:
            from curiosity_ros2cli import msgutil
            cls = msgutil.get_interface_class(type_name)
            node.create_subscription(cls, topic, show, qos)
        except ValueError:
            from curiosity_ros2cli import bagtypes
            from curiosity_ros2cli import dyntypes
            from curiosity_ros2cli.verbs import bag_play
            from rosbags.rosbag2 import Reader
            if store is None:
                store = bagtypes.new_typestore()
                with Reader(args.bag) as reader:
                    for info in reader.topics.values():
                        bag_play._register_bag_schema(store, info)
            cls = dyntypes.raw_message_class(store, type_name)
            node.create_subscription(
                cls, topic, lambda raw, show=show, name=type_name: show(
                    store.deserialize_cdr(raw, name)), qos, raw=True)
    return fixture_node.serve(node, stop)


if __name__ == '__main__':
    sys.exit(main())
