# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic bw TOPIC`: print the bandwidth a topic uses, once a second, as upstream does."""

import argparse
import collections
import sys
import time

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
import rclpy
from rclpy.qos import qos_profile_sensor_data

DEFAULT_WINDOW_SIZE = 100


def positive_int(text):
    """Parse a positive integer option (argparse type), as upstream's positive_int."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value <= 0:
        raise argparse.ArgumentTypeError('value must be a positive integer')
    return value


def add_verb(verbs):
    """Add `ros2 topic bw`."""
    parser = verbs.add_parser('bw', help='Display bandwidth used by topic')
    parser.add_argument('topic', help='Topic name to monitor for bandwidth utilization')
    parser.add_argument('-w', '--window', type=positive_int, default=DEFAULT_WINDOW_SIZE,
                        metavar='WINDOW',
                        help='maximum window size, in # of messages, for calculating rate '
                             f'(default: {DEFAULT_WINDOW_SIZE})')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_bw)


def format_size(num_bytes, bytes_per_s):
    """Write a byte count in the unit the rate picks: B under 1000 B/s, KB (1000 B), MB."""
    if bytes_per_s < 1000:
        return f'{num_bytes:.0f} B'
    if bytes_per_s < 1000000:
        return f'{num_bytes / 1000:.2f} KB'
    return f'{num_bytes / 1000 / 1000:.2f} MB'


class BandwidthMeter:
    """
    The sizes of the last `window` messages and when they came, summarised like upstream.

    The rate is every byte of the window over the time from its first message to now, so the
    first message's bytes count although the time before it does not (as upstream computes it).
    """

    def __init__(self, window=DEFAULT_WINDOW_SIZE):
        """Keep at most `window` messages."""
        self.received = collections.deque(maxlen=max(1, window))

    def add(self, size, now=None):
        """Record a message of `size` bytes received at `now` (seconds, monotonic)."""
        self.received.append((time.monotonic() if now is None else now, size))

    def report(self, now=None):
        """Return the text upstream prints now, or None before two messages."""
        if len(self.received) < 2:
            return None
        now = time.monotonic() if now is None else now
        sizes = [size for _, size in self.received]
        total = sum(sizes)
        # A monotonic clock: now is past the first message (upstream's "time is reset!" is
        # for a ROS clock that jumped back).
        rate = total / max(now - self.received[0][0], 1e-9)
        mean, low, high = (format_size(value, rate)
                           for value in (total / len(sizes), min(sizes), max(sizes)))
        return (f'{format_size(rate, rate)}/s from {len(sizes)} messages\n'
                f'\tMessage size mean: {mean} min: {low} max: {high}')


def _bw(args):
    meter = BandwidthMeter(args.window)
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic)
        try:
            warned = False
            # Like upstream, wait until the topic is published (for ever; Ctrl-C ends it).
            while not graph.wait_for_graph(
                    node, args.spin_time, ready=lambda: bool(graph.topic_types(node, topic)),
                    settle=0.1):
                if not warned:
                    print(f'WARNING: topic [{topic}] does not appear to be published yet',
                          file=sys.stderr)
                    warned = True
            types = graph.topic_types(node, topic)
            if len(types) > 1:
                return (f"Cannot echo topic '{topic}', as it contains more than one type: "
                        f"[{', '.join(types)}]")
            try:
                msg_class = msgutil.get_interface_class(types[0])
            except ValueError as exc:
                return str(exc)
            # Raw: the size is that of the serialized message, as upstream measures it.
            node.create_subscription(msg_class, topic, lambda data: meter.add(len(data)),
                                     qos_profile_sensor_data, raw=True)
            print(f'Subscribed to [{topic}]')
            next_print = time.monotonic() + 1.0
            while rclpy.ok():
                rclpy.spin_once(node, timeout_sec=max(0.0, min(0.1, next_print -
                                                               time.monotonic())))
                if time.monotonic() >= next_print:
                    next_print += 1.0
                    text = meter.report()
                    if text is not None:
                        print(text)
        except KeyboardInterrupt:
            pass
    return 0
