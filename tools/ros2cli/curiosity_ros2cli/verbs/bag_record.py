# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 bag record -o OUT TOPIC... | -a`: write raw CDR messages into a rosbag2 until Ctrl-C."""

import datetime
import os
import re
import signal
import sys
import time

from curiosity_ros2cli import bagtypes
from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
import rclpy
from rclpy.qos import QoSProfile
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden


def add_verb(verbs):
    """Add `ros2 bag record`."""
    parser = verbs.add_parser('record', help='Record ROS data to a bag')
    parser.add_argument('topics_positional', metavar='topics', nargs='*',
                        help='List of topics to record')
    parser.add_argument('--topics', nargs='+', default=[], help='List of topics to record')
    parser.add_argument('-a', '--all', action='store_true',
                        help='Record all topics (hidden ones excluded; services are not '
                             'recorded by this ros2)')
    parser.add_argument('--all-topics', action='store_true', help='Record all topics')
    parser.add_argument('-e', '--regex', default='', help='Record only topics matching the '
                        'regular expression')
    parser.add_argument('-x', '--exclude-regex', default='', help='Exclude topics matching the '
                        'regular expression')
    parser.add_argument('--include-hidden-topics', action='store_true',
                        help='Record hidden topics as well')
    parser.add_argument('-o', '--output', help='Destination of the bag folder; by default '
                        'rosbag2_<date>-<time> in the current folder')
    parser.add_argument('-s', '--storage', choices=('mcap', 'sqlite3'), default='mcap',
                        help='Storage identifier (default: mcap)')
    parser.add_argument('-p', '--polling-interval', type=int, default=100,
                        help='Time in ms to wait between querying available topics for '
                             'recording (default: 100)')
    parser.set_defaults(func=_record)


def log(level, text):
    """Print a log line like rosbag2's, on stderr."""
    print(f'[{level}] [{time.time():.9f}] [rosbag2_recorder]: {text}', file=sys.stderr)


def _qos_time(duration):
    from rosbags.interfaces import QosTime
    ns = duration.nanoseconds
    if ns >= 2**63 - 1:
        return QosTime(9223372036, 854775807)
    return QosTime(ns // 10**9, ns % 10**9)


def to_bag_qos(profile):
    """Convert an rclpy QoSProfile into a rosbags Qos (for offered_qos_profiles)."""
    from rosbags.interfaces import Qos
    from rosbags.interfaces import QosDurability
    from rosbags.interfaces import QosHistory
    from rosbags.interfaces import QosLiveliness
    from rosbags.interfaces import QosReliability
    return Qos(QosHistory(int(profile.history)), profile.depth,
               QosReliability(int(profile.reliability)), QosDurability(int(profile.durability)),
               _qos_time(profile.deadline), _qos_time(profile.lifespan),
               QosLiveliness(int(profile.liveliness)),
               _qos_time(profile.liveliness_lease_duration),
               profile.avoid_ros_namespace_conventions)


class Recorder:
    """Subscribes to the selected topics as they appear and writes what arrives."""

    def __init__(self, node, writer, args):
        """Record with `node` into an open rosbags `writer` as the options say."""
        self.node = node
        self.writer = writer
        self.args = args
        self.wanted = {graph.expand(node, t) for t in args.topics_positional + args.topics}
        self.record_all = args.all or args.all_topics
        self.regex = re.compile(args.regex) if args.regex else None
        self.exclude = re.compile(args.exclude_regex) if args.exclude_regex else None
        self.store = bagtypes.new_typestore()
        self.subscriptions = {}
        self.skipped = set()

    def selected(self, topic):
        """Whether the options ask for this topic."""
        if self.exclude and self.exclude.search(topic):
            return False
        if topic in self.wanted:
            return True
        if not self.args.include_hidden_topics and topic_or_service_is_hidden(topic):
            return False
        if self.regex:
            return bool(self.regex.search(topic))
        return self.record_all

    def done_discovering(self):
        """Tell whether every named topic is subscribed (and nothing else is asked for)."""
        return (not self.record_all and not self.regex and
                self.wanted <= set(self.subscriptions))

    def poll(self):
        """Subscribe to the selected topics that have publishers now."""
        for topic, types in self.node.get_topic_names_and_types():
            if topic in self.subscriptions or topic in self.skipped or not self.selected(topic):
                continue
            infos = self.node.get_publishers_info_by_topic(topic)
            if not infos:
                continue
            self.subscribe(topic, types, infos)

    def subscribe(self, topic, types, infos):
        """Subscribe raw to one topic and add its connection to the bag."""
        type_name = types[0]
        if len(types) > 1:
            log('WARN', f"Topic '{topic}' has several types {types}; recording {type_name}")
        try:
            msg_class = msgutil.get_interface_class(type_name)
            bagtypes.ensure_type(self.store, type_name)
            offered = [to_bag_qos(i.qos_profile) for i in infos if i.topic_type == type_name]
            connection = self.writer.add_connection(
                topic, type_name, typestore=self.store, offered_qos_profiles=offered)
        except Exception as exc:  # noqa: B902 (unknown type, bad definition: skip the topic)
            log('ERROR', f"Skipping topic '{topic}': {exc}")
            self.skipped.add(topic)
            return
        profile = graph.adapt_to_publishers(QoSProfile(depth=10), infos)
        writer = self.writer

        def write(data):
            writer.write(connection, time.time_ns(), data)
        self.subscriptions[topic] = self.node.create_subscription(
            msg_class, topic, write, profile, raw=True)
        log('INFO', f"Subscribed to topic '{topic}'")


def _output_path(args):
    if args.output:
        return args.output
    return datetime.datetime.now().strftime('rosbag2_%Y_%m_%d-%H_%M_%S')


def _record(args):
    from rosbags.rosbag2 import StoragePlugin
    from rosbags.rosbag2 import Writer
    if not (args.all or args.all_topics or args.regex or args.topics_positional or args.topics):
        return ('Need to specify at least one option out of --all, --all-topics, --regex, '
                '--topics or topics')
    output = _output_path(args)
    if os.path.exists(output):
        return f"Output folder '{output}' already exists."
    plugin = StoragePlugin.MCAP if args.storage == 'mcap' else StoragePlugin.SQLITE3
    # A signal only sets a flag: raising inside a write could leave a broken chunk.
    stop = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda number, frame: stop.append(number))
    try:
        writer = Writer(output, version=9, storage_plugin=plugin)
        writer.open()
    except Exception as exc:  # noqa: B902
        return f"ros2 bag record: cannot create '{output}': {exc}"
    try:
        with graph.cli_node('rosbag2_recorder') as node:
            recorder = Recorder(node, writer, args)
            log('INFO', 'Listening for topics...')
            next_poll = 0.0
            discovering = True
            while rclpy.ok() and not stop:
                if discovering and time.monotonic() >= next_poll:
                    recorder.poll()
                    next_poll = time.monotonic() + args.polling_interval / 1000.0
                    if recorder.done_discovering():
                        log('INFO', 'All requested topics are subscribed. Stopping '
                            'discovery...')
                        discovering = False
                rclpy.spin_once(node, timeout_sec=0.05)
            for subscription in recorder.subscriptions.values():
                node.destroy_subscription(subscription)
    finally:
        writer.close()
    log('INFO', 'Recording stopped')
    return 0
