# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 bag play PATH`: publish a bag's raw CDR messages, timed by their recorded stamps."""

import sys
import time

import rclpy
from rclpy.qos import QoSDurabilityPolicy
from rclpy.qos import QoSProfile
from rclpy.qos import QoSReliabilityPolicy

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil


def add_verb(verbs):
    """Add `ros2 bag play`."""
    parser = verbs.add_parser('play', help='Play back ROS data from a bag')
    parser.add_argument('bag_path', help='Bag to open')
    parser.add_argument('-s', '--storage', default='', help='Storage implementation of bag '
                        '(accepted for compatibility; it is detected)')
    parser.add_argument('-r', '--rate', type=float, default=1.0,
                        help='rate at which to play back messages. Valid range > 0.0.')
    parser.add_argument('--topics', nargs='+', default=[], help='topics to replay, separated '
                        'by space. If none specified, all topics will be replayed.')
    parser.add_argument('-l', '--loop', action='store_true',
                        help='enables loop playback when playing a bagfile: it starts back at '
                             'the beginning on reaching the end and plays indefinitely.')
    parser.add_argument('-d', '--delay', type=float, default=0.0,
                        help='Sleep duration before play (each loop), in seconds.')
    parser.add_argument('--start-offset', type=float, default=0.0,
                        help='Start the playback player this many seconds into the bag file.')
    parser.add_argument('--wait-for-subscribers', type=float, default=1.5, metavar='SEC',
                        help='Wait up to SEC seconds for the subscriptions already in the graph '
                             'to match before the first message (default: 1.5)')
    parser.set_defaults(func=_play)


def log(level, text):
    """Print a log line like rosbag2's, on stderr."""
    print(f'[{level}] [{time.time():.9f}] [rosbag2_player]: {text}', file=sys.stderr)


def publisher_qos(offered):
    """Pick a QoS matching the recorded publishers: reliable / transient local if all were."""
    profile = QoSProfile(depth=max([10] + [q.depth for q in offered]))
    if offered and not all(q.reliability.name == 'RELIABLE' for q in offered):
        profile.reliability = QoSReliabilityPolicy.BEST_EFFORT
    if offered and all(q.durability.name == 'TRANSIENT_LOCAL' for q in offered):
        profile.durability = QoSDurabilityPolicy.TRANSIENT_LOCAL
    return profile


def _make_publishers(node, reader, wanted):
    publishers = {}
    for topic, info in sorted(reader.topics.items()):
        if wanted and topic not in wanted:
            continue
        try:
            msg_class = msgutil.get_interface_class(info.msgtype or '')
        except ValueError:
            log('ERROR', f"Ignoring topic '{topic}': its type '{info.msgtype}' is not "
                'installed here')
            continue
        offered = [q for c in info.connections
                   for q in getattr(c.ext, 'offered_qos_profiles', [])]
        publishers[topic] = node.create_publisher(msg_class, topic, publisher_qos(offered))
    return publishers


def _wait_for_matches(node, publishers, timeout):
    """Let existing subscriptions match, so the first messages are not lost to discovery."""
    if timeout <= 0 or not publishers:
        return
    start = time.monotonic()
    # No daemon: first let discovery show the subscriptions there are, then let them match.
    graph.wait_for_graph(node, timeout, min_wait=min(0.5, timeout / 2), settle=0.2)

    def matched():
        return all(p.get_subscription_count() >= node.count_subscribers(t)
                   for t, p in publishers.items())
    left = timeout - (time.monotonic() - start)
    if left > 0:
        graph.wait_for_graph(node, left, ready=matched, settle=0.1, snapshot=lambda: [
            (node.count_subscribers(t), p.get_subscription_count())
            for t, p in publishers.items()])


def _play_once(node, reader, publishers, args):
    connections = [c for c in reader.connections if c.topic in publishers]
    start = reader.start_time + int(args.start_offset * 1e9)
    wall_start = None
    for connection, stamp, data in reader.messages(connections=connections, start=start):
        if wall_start is None:
            wall_start, bag_start = time.monotonic(), stamp
        delay = wall_start + (stamp - bag_start) / 1e9 / args.rate - time.monotonic()
        if delay > 0:
            graph.spin_for(node, delay)
        if not rclpy.ok():
            return
        publishers[connection.topic].publish(bytes(data))


def _play(args):
    from curiosity_ros2cli.verbs.bag import open_bag
    if args.rate <= 0:
        return 'rate must be greater than zero'
    reader = open_bag(args.bag_path)
    if isinstance(reader, str):
        return reader
    try:
        with graph.cli_node('rosbag2_player') as node:
            wanted = {graph.expand(node, t) for t in args.topics}
            publishers = _make_publishers(node, reader, wanted)
            if not publishers:
                return 'ros2 bag play: no topic of the bag to play'
            _wait_for_matches(node, publishers, args.wait_for_subscribers)
            try:
                while True:
                    if args.delay > 0:
                        graph.spin_for(node, args.delay)
                    _play_once(node, reader, publishers, args)
                    if not args.loop:
                        break
                # Reliable delivery of the last messages needs the publishers a moment longer.
                graph.spin_for(node, 0.2)
            except KeyboardInterrupt:
                pass
    except Exception as exc:  # noqa: B902 (a bag corrupt past its index)
        return f"ros2 bag play: error reading '{args.bag_path}': {' '.join(str(exc).split())}"
    finally:
        reader.close()
    return 0
