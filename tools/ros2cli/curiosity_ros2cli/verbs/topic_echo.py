# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`ros2 topic echo TOPIC [TYPE]`: print the messages of a topic as YAML, '---' after each."""

import sys

import rclpy

from curiosity_ros2cli import graph
from curiosity_ros2cli import msgutil

DEFAULT_TRUNCATE_LENGTH = 128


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
    parser.add_argument('-l', '--truncate-length', type=int, default=DEFAULT_TRUNCATE_LENGTH,
                        help='The length to truncate arrays, bytes, and strings to '
                             f'(default: {DEFAULT_TRUNCATE_LENGTH})')
    parser.add_argument('--no-arr', action='store_true', help="Don't print array fields of "
                        'messages')
    parser.add_argument('--no-str', action='store_true', help="Don't print string fields of "
                        'messages')
    parser.add_argument('--flow-style', action='store_true',
                        help='Print collections in the flow style')
    parser.add_argument('--raw', action='store_true', help='Echo the raw binary representation')
    parser.add_argument('--filter', dest='filter_expr', default=None,
                        help='Python expression to filter messages that are printed; it can use '
                             'Python builtins and m (the message)')
    parser.add_argument('--once', action='store_true',
                        help='Print the first message received and then exit')
    graph.add_spin_time_argument(parser)
    parser.set_defaults(func=_echo)


def _select_field(msg, fields):
    for field in fields:
        try:
            msg = getattr(msg, field)
        except AttributeError as exc:
            raise RuntimeError(f"Invalid field '{'.'.join(fields)}': {exc}") from None
    return msg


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
        self.fields = args.field.split('.') if args.field else []
        self.truncate = None if args.full_length else args.truncate_length
        self.filter_fn = None
        if args.filter_expr:
            expr = compile(args.filter_expr, '<filter>', 'eval')
            self.filter_fn = lambda m: eval(expr, {}, {'m': m})  # noqa: S307 (as ros2 does)
        self.count = 0

    def __call__(self, msg):
        if self.args.raw:
            print(msg, end='\n---\n')
            self.count += 1
            return
        value = _select_field(msg, self.fields)
        if self.filter_fn is not None and not self.filter_fn(value):
            return
        self.count += 1
        opts = dict(truncate_length=self.truncate, no_arr=self.args.no_arr,
                    no_str=self.args.no_str)
        if not hasattr(value, 'get_fields_and_field_types'):
            data = msgutil.convert_value(value, **opts)
            text = ','.join(_csv_values(data)) if self.args.csv else data
            print(text, end='\n---\n' if not self.args.csv else '\n')
            return
        if self.args.csv:
            print(','.join(_csv_values(msgutil.message_to_dict(value, **opts))))
            return
        print(msgutil.message_to_yaml(value, flow_style=self.args.flow_style, **opts),
              end='---\n')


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
    found = graph.wait_for_graph(node, args.spin_time,
                                 ready=lambda: bool(graph.topic_types(node, topic)), settle=0.1)
    types = graph.topic_types(node, topic)
    if not found or not types:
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
    printer = _Printer(args)
    with graph.cli_node() as node:
        topic = graph.expand(node, args.topic_name)
        msg_class = _resolve_type(node, topic, args)
        if isinstance(msg_class, str):
            return msg_class
        qos = graph.choose_qos(node, topic, args)
        node.create_subscription(msg_class, topic, printer, qos, raw=args.raw)
        try:
            while rclpy.ok():
                rclpy.spin_once(node, timeout_sec=0.1)
                if args.once and printer.count:
                    break
        except KeyboardInterrupt:
            pass
        except RuntimeError as exc:
            return str(exc)
    return 0
