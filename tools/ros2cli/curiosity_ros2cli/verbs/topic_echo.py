# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic echo TOPIC [TYPE]`: print the messages of a topic as YAML, '---' after each."""

import argparse
import array
import sys
import time

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil
import numpy
import rclpy
from rclpy.event_handler import SubscriptionEventCallbacks
from rclpy.event_handler import UnsupportedEventTypeError
import yaml

DEFAULT_TRUNCATE_LENGTH = 128


def unsigned_int(text):
    """Parse a non-negative integer option (argparse type), as upstream's unsigned_int."""
    try:
        value = int(text)
    except ValueError:
        value = -1
    if value < 0:
        raise argparse.ArgumentTypeError('value must be non-negative integer')
    return value


def positive_float(text):
    """Parse a positive number of seconds (argparse type), as upstream's positive_float."""
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError('Expects a floating point number') from None
    if not value > 0.0:
        raise argparse.ArgumentTypeError('Value must be positive')
    return value


def add_verb(verbs):
    """Add `ros2 topic echo`."""
    parser = verbs.add_parser('echo', help='Output messages from a topic')
    parser.add_argument('topic_name', help="Name of the ROS topic to listen to (e.g. '/chatter')")
    parser.add_argument('message_type', nargs='?',
                        help="Type of the ROS message (e.g. 'std_msgs/msg/String'); by default "
                             'the type the graph has for the topic')
    graph.add_qos_arguments(parser, 'subscribe', 'sensor_data')
    parser.add_argument('--csv', action='store_true',
                        help='Output all recursive fields separated by commas (e.g. for plotting)')
    parser.add_argument('--field', type=str, default=None,
                        help="Echo a selected field of a message. Use '.' to select sub-fields "
                             "(e.g. 'header.stamp')")
    parser.add_argument('-f', '--full-length', action='store_true',
                        help='Output all elements for arrays, bytes, and strings longer than '
                             '--truncate-length (by default they are truncated)')
    parser.add_argument('-l', '--truncate-length', type=unsigned_int,
                        default=DEFAULT_TRUNCATE_LENGTH,
                        help='The length to truncate arrays, bytes, and strings to '
                             f'(default: {DEFAULT_TRUNCATE_LENGTH})')
    parser.add_argument('--no-arr', action='store_true', help="Don't print array fields of "
                        'messages')
    parser.add_argument('--no-str', action='store_true', help="Don't print string fields of "
                        'messages')
    parser.add_argument('--flow-style', action='store_true',
                        help='Print lists in the flow style ([1, 2]) inside block mappings, as '
                             'upstream does (not available with --csv)')
    parser.add_argument('--no-lost-messages', action='store_true',
                        help="Don't report when a message is lost")
    parser.add_argument('--raw', action='store_true', help='Echo the raw binary representation')
    parser.add_argument('--filter', dest='filter_expr', default=None,
                        help='Python expression to filter messages that are printed; it can use '
                             'Python builtins and m (the message)')
    parser.add_argument('--once', action='store_true',
                        help='Print the first message received and then exit')
    parser.add_argument('--timeout', metavar='N', type=positive_float, default=None,
                        help='Stop after N seconds (counted from the subscription), with or '
                             'without a message; exit 0')
    parser.add_argument('-i', '--include-message-info', action='store_true',
                        help='Shows the associated message info')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_echo)


def _select_field(msg, fields):
    for field in fields:
        try:
            msg = getattr(msg, field)
        except AttributeError as exc:
            raise RuntimeError(f"Invalid field '{'.'.join(fields)}': {exc}") from None
    return msg


def _csv_text(value, field_type=None, truncate_length=None, no_arr=False, no_str=False):
    """Write one field as rosidl_runtime_py's message_to_csv does (an empty array is '')."""
    # Items, like fields, get a comma before them only after a non-empty text (upstream's).
    if isinstance(value, (list, tuple, array.array, numpy.ndarray)):
        if no_arr and field_type is not None:
            return msgutil.abbreviate_array(value, field_type)
        text = ''
        for index, item in enumerate(value):
            if text:
                text += ','
            if truncate_length is not None and index >= truncate_length:
                return text + '...'
            text += _csv_text(item, None, truncate_length, no_arr, no_str)
        return text
    if isinstance(value, (bool, bytes, float, int, str, numpy.number)):
        if no_str and isinstance(value, str):
            return f'<string length: <{len(value)}>>'
        if isinstance(value, (bytes, str)) and truncate_length is not None \
                and len(value) > truncate_length:
            value = value[:truncate_length] + (b'...' if isinstance(value, bytes) else '...')
        # str() as upstream: a byte is b'a', a float32 element its shortest digits.
        return str(value)
    return message_to_csv(value, truncate_length, no_arr, no_str)


def message_to_csv(msg, truncate_length=None, no_arr=False, no_str=False):
    """
    Write a message as `ros2 topic echo --csv` does: its fields in order, comma-separated.

    As upstream, a comma comes before a field only once the text so far is not empty, so
    empty leading fields (an empty array first) leave no column.
    """
    text = ''
    for name, slot_type in zip(msg.get_fields_and_field_types(), msg.SLOT_TYPES):
        if text:
            text += ','
        text += _csv_text(getattr(msg, name), slot_type, truncate_length, no_arr, no_str)
    return text


def _csv_values(value):
    if isinstance(value, dict):
        for item in value.values():
            yield from _csv_values(item)
    elif isinstance(value, list):
        for item in value:
            yield from _csv_values(item)
    else:
        yield str(value)


class _Printer:
    """Formats each received message like ros2 topic echo."""

    def __init__(self, args):
        self.args = args
        self.fields = [f for f in args.field.split('.') if f] if args.field else []
        self.truncate = None if args.full_length else args.truncate_length
        self.filter_fn = None
        if args.filter_expr:
            expr = compile(args.filter_expr, '<filter>', 'eval')
            self.filter_fn = lambda m: eval(expr, {}, {'m': m})  # noqa: S307 (as ros2 does)
        self.count = 0

    def __call__(self, msg, info=None):
        value = _select_field(msg, self.fields)
        if self.filter_fn is not None and not self.filter_fn(value):
            return
        self.count += 1
        opts = {'truncate_length': self.truncate, 'no_arr': self.args.no_arr,
                'no_str': self.args.no_str}
        if not hasattr(value, 'get_fields_and_field_types'):
            # The raw bytes, or a field that is not a message.
            if info is not None:
                print('---Got new message, message info:---')
                print(info)
                print('---Message data:---')
            if self.args.raw:
                print(value, end='\n---\n')
                return
            data = msgutil.convert_value(value, **opts)
            text = ','.join(_csv_values(data)) if self.args.csv else data
            print(text, end='\n---\n' if not self.args.csv else '\n')
            return
        if self.args.csv:
            text = message_to_csv(value, **opts)
            if info is not None:
                text = ','.join([str(v) for v in info.values()] + [text])
            print(text)
            return
        if info is not None:
            print(yaml.dump(info), end='---\n')
        print(msgutil.message_to_yaml(value, flow_style=self.args.flow_style, **opts),
              end='---\n')


def _message_lost(status):
    print('A message was lost!!!\n\ttotal count change:'
          f'{status.total_count_change}\n\ttotal count: {status.total_count}', end='---\n')


def _subscribe(node, msg_class, topic, printer, qos, args):
    """Subscribe like upstream: with message info if asked, reporting lost messages if asked."""
    callback = (lambda msg, info: printer(msg, info)) if args.include_message_info else printer
    events = None if args.no_lost_messages else SubscriptionEventCallbacks(
        message_lost=_message_lost)
    try:
        return node.create_subscription(msg_class, topic, callback, qos, raw=args.raw,
                                        event_callbacks=events)
    except UnsupportedEventTypeError:
        return node.create_subscription(msg_class, topic, callback, qos, raw=args.raw)


def _resolve_type(node, topic, args):
    """Return the message class to subscribe with, or an error string."""
    if args.message_type:
        try:
            msg_class = msgutil.get_interface_class(args.message_type)
        except ValueError as exc:
            return str(exc)
        # Give discovery a moment, so the QoS can match the publishers already there.
        graph.wait_for_graph(node, min(args.spin_time, 0.5),
                             ready=lambda: node.count_publishers(topic) > 0, settle=0.1)
        return msg_class
    # Wait for a publisher, not only the type: the type may come first from a subscriber,
    # and the QoS chosen before the publishers are known would be volatile, missing what a
    # transient-local publisher (a latched /curiosity/run_info) holds. Without a daemon
    # this is a race each run; a topic with subscribers only is echoed after --spin-time.
    graph.wait_for_graph(node, args.spin_time, settle=0.1, ready=lambda: bool(
        graph.topic_types(node, topic)) and node.count_publishers(topic) > 0)
    types = graph.topic_types(node, topic)
    if not types:
        print(f'WARNING: topic [{topic}] does not appear to be published yet', file=sys.stderr)
        return 'Could not determine the type for the passed topic'
    if len(types) > 1:
        return (f"Cannot echo topic '{topic}', as it contains more than one type: "
                f"[{', '.join(types)}]")
    try:
        return msgutil.get_interface_class(types[0])
    except ValueError:
        return (f"The message type '{types[0]}' of topic '{topic}' is not installed here "
                '(is the workspace sourced?)')


def _echo(args):
    if args.field is not None and not [f for f in args.field.split('.') if f]:
        return f"Invalid field value '{args.field}'"
    printer = _Printer(args)
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic_name)
        msg_class = _resolve_type(node, topic, args)
        if isinstance(msg_class, str):
            return msg_class
        qos = graph.choose_qos(node, topic, args)
        _subscribe(node, msg_class, topic, printer, qos, args)
        # Upstream starts its --timeout timer here, once the subscription exists.
        end = None if args.timeout is None else time.monotonic() + args.timeout
        try:
            while rclpy.ok():
                left = 0.1 if end is None else min(0.1, end - time.monotonic())
                if left <= 0:
                    break
                rclpy.spin_once(node, timeout_sec=left)
                if args.once and printer.count:
                    break
        except KeyboardInterrupt:
            pass
        except RuntimeError as exc:
            return str(exc)
    return 0
