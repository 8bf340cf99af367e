# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic pub TOPIC TYPE 'YAML'`: publish a message once, N times or at a rate."""

import time

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
import rclpy
import yaml


def add_verb(verbs):
    """Add `ros2 topic pub`."""
    parser = verbs.add_parser('pub', help='Publish a message to a topic')
    parser.add_argument('topic_name', help="Name of the ROS topic to publish to (e.g. '/chatter')")
    parser.add_argument('message_type', help="Type of the ROS message (e.g. 'std_msgs/String')")
    parser.add_argument('values', nargs='?', default='{}',
                        help='Values to fill the message with in YAML format (e.g. '
                             '"data: Hello World"), otherwise the message will be published '
                             "with default values; 'now' fills a time stamp, 'auto' a header")
    parser.add_argument('-r', '--rate', metavar='N', type=float, default=1.0,
                        help='Publishing rate in Hz (default: 1)')
    parser.add_argument('-p', '--print', metavar='N', type=int, default=1,
                        help='Only print every N-th published message (default: 1)')
    group = parser.add_mutually_exclusive_group()
    group.add_argument('-1', '--once', action='store_true',
                       help='Publish one message and exit')
    group.add_argument('-t', '--times', type=int, default=0,
                       help='Publish this number of times and then exit')
    parser.add_argument('-w', '--wait-matching-subscriptions', type=int, default=None,
                        help='Wait until finding the specified number of matching subscriptions. '
                             'Defaults to 1 when using "-1"/"--once"/"--times", otherwise 0')
    parser.add_argument('--max-wait-time-secs', type=float, default=None,
                        help='Give up waiting for matching subscriptions after this many seconds')
    parser.add_argument('--keep-alive', metavar='N', type=float, default=0.1,
                        help='Keep publishing node alive for N seconds after the last msg '
                             '(default: 0.1)')
    parser.add_argument('-n', '--node-name', help='Name of the created publishing node')
    graph.add_qos_arguments(parser, 'publish', 'default')
    parser.set_defaults(func=_pub)


def _build_message(args):
    try:
        msg_class = msgutil.get_interface_class(args.message_type)
    except ValueError as exc:
        return None, str(exc)
    msg, problem = msgutil.message_from_yaml(msg_class, args.values)
    return (msg_class, msg) if problem is None else (None, problem)


def _wait_for_subscriptions(publisher, wanted, max_wait):
    if publisher.get_subscription_count() >= wanted:
        return True
    print(f'Waiting for at least {wanted} matching subscription(s)...')
    start = time.monotonic()
    while publisher.get_subscription_count() < wanted:
        if max_wait is not None and time.monotonic() - start > max_wait:
            return False
        time.sleep(0.05)
    return True


def _pub(args):
    if args.rate <= 0:
        return 'rate must be greater than zero'
    msg_class, msg = _build_message(args)
    if msg_class is None:
        return msg
    times = 1 if args.once else args.times
    wanted = args.wait_matching_subscriptions
    if wanted is None:
        wanted = 1 if times else 0
    with graph.cli_node(args.node_name) as node:
        topic = graph.expand(node, args.topic_name)
        publisher = node.create_publisher(msg_class, topic, graph.profile_from_args(args))
        try:
            if wanted and not _wait_for_subscriptions(publisher, wanted,
                                                      args.max_wait_time_secs):
                return f'Timed out waiting for {wanted} matching subscription(s)'
            print('publisher: beginning loop')
            count = 0
            next_time = time.monotonic()
            while rclpy.ok():
                if count:
                    # Refresh 'now' / 'auto' stamps for every message, like ros2 does.
                    msg = msgutil.set_message_fields(msg_class(), yaml.safe_load(args.values)
                                                     or {})
                count += 1
                publisher.publish(msg)
                if args.print and count % args.print == 0:
                    print(f'publishing #{count}: {msg!r}\n')
                if times and count >= times:
                    break
                next_time += 1.0 / args.rate
                graph.spin_for(node, max(0.0, next_time - time.monotonic()))
            graph.spin_for(node, args.keep_alive)
        except KeyboardInterrupt:
            pass
    return 0
