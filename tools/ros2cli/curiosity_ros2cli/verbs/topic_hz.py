# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic hz TOPIC`: print the average publishing rate once a second."""

import collections
import math
import sys
import time

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
import rclpy
from rclpy.qos import qos_profile_sensor_data

DEFAULT_WINDOW_SIZE = 10000


def add_verb(verbs):
    """Add `ros2 topic hz`."""
    parser = verbs.add_parser('hz', help='Print the average publishing rate to screen')
    parser.add_argument('topic_name', help="Name of the ROS topic to listen to (e.g. '/chatter')")
    parser.add_argument('-w', '--window', type=int, default=DEFAULT_WINDOW_SIZE,
                        help='window size, in # of messages, for calculating rate '
                             f'(default: {DEFAULT_WINDOW_SIZE})')
    parser.add_argument('--filter', dest='filter_expr', default=None,
                        help='only measure messages matching the specified Python expression '
                             '(m is the message)')
    parser.add_argument('--wall-time', action='store_true',
                        help='calculates rate using wall time (this ros2 always does)')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_hz)


class RateMeter:
    """Intervals between messages over a window, summarised like ros2 topic hz."""

    def __init__(self, window):
        """Keep at most `window` intervals."""
        self.intervals = collections.deque(maxlen=max(1, window))
        self.last = None
        self.received = 0
        self.printed_at = 0

    def tick(self, now=None):
        """Record a message received at `now` (seconds, monotonic)."""
        now = time.monotonic() if now is None else now
        if self.last is not None:
            self.intervals.append(now - self.last)
        self.last = now
        self.received += 1

    def report(self):
        """Return the text ros2 topic hz prints now, or None before two messages arrived."""
        if not self.intervals:
            return None
        if self.received == self.printed_at:
            return 'no new messages'
        self.printed_at = self.received
        n = len(self.intervals)
        mean = sum(self.intervals) / n
        rate = 1.0 / mean if mean > 0 else 0.0
        std_dev = math.sqrt(sum((x - mean) ** 2 for x in self.intervals) / n)
        return (f'average rate: {rate:.3f}\n\tmin: {min(self.intervals):.3f}s '
                f'max: {max(self.intervals):.3f}s std dev: {std_dev:.5f}s window: {n + 1}')


def _hz(args):
    meter = RateMeter(args.window)
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic_name)
        warned = False
        try:
            while not graph.wait_for_graph(
                    node, args.spin_time, ready=lambda: bool(graph.topic_types(node, topic)),
                    settle=0.1):
                if not warned:
                    print(f'WARNING: topic [{topic}] does not appear to be published yet',
                          file=sys.stderr)
                    warned = True
            types = graph.topic_types(node, topic)
            try:
                msg_class = msgutil.get_interface_class(types[0])
            except ValueError as exc:
                return str(exc)
            if args.filter_expr:
                expr = compile(args.filter_expr, '<filter>', 'eval')
                node.create_subscription(
                    msg_class, topic,
                    lambda m: meter.tick() if eval(expr, {}, {'m': m}) else None,  # noqa: S307
                    qos_profile_sensor_data)
            else:
                node.create_subscription(msg_class, topic, lambda _: meter.tick(),
                                         qos_profile_sensor_data, raw=True)
            next_print = time.monotonic() + 1.0
            while rclpy.ok():
                rclpy.spin_once(node, timeout_sec=max(0.0, min(0.1, next_print -
                                                               time.monotonic())))
                if time.monotonic() >= next_print:
                    next_print += 1.0
                    text = meter.report()
                    if text:
                        print(text)
        except KeyboardInterrupt:
            pass
    return 0
