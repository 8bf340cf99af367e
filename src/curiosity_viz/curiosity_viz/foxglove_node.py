# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `foxglove` node: chosen ROS topics served live to Foxglove over its WebSocket protocol.

A pip-only venv has no foxglove_bridge; Foxglove's own SDK (the `foxglove-sdk` package) serves
the protocol from Python. Each topic of `topics` becomes a channel once it appears in the graph:
the ROS message as CDR, its definition as a ros2msg schema (channels.py), as foxglove_bridge
serves it. The messages are taken raw (serialized) and passed on without decoding them.

The channels of topics whose type is known in advance (topics.LIVE_TOPIC_TYPES: the defaults)
are opened before the server starts, so every client finds them in its first advertisement.
foxglove-sdk 0.30 advertises a channel opened while a client is connected before it registers
it for that client: a client that subscribes at once can get "Unknown channel ID" and no data
(seen here about once in eight tries on a loaded machine).
"""

import importlib
import sys

from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.parameters import float_range, int_range
import foxglove
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.validate_full_topic_name import validate_full_topic_name

from .channels import (MESSAGE_ENCODING, missing_topics, ros2msg_schema, SCHEMA_ENCODING,
                       split_type, subscription_qos)
from .topics import DEFAULT_LIVE_TOPICS, LIVE_TOPIC_TYPES

SUBPROTOCOL = 'foxglove.sdk.v1'     # what foxglove-sdk 0.30 (and foxglove_bridge 3) speak


def message_class(type_name):
    """Import the Python class of a 'pkg/msg/Name' type; LookupError when it is not installed."""
    package, kind, name = split_type(type_name)
    try:
        return getattr(importlib.import_module(f'{package}.{kind}'), name)
    except (ImportError, AttributeError):
        raise LookupError(f"message type '{type_name}' is not installed here") from None


class FoxgloveNode(Node):
    """A Foxglove WebSocket server with one channel per followed topic."""

    def __init__(self):
        super().__init__('foxglove')
        self._declare_parameters()
        p = {name: self.get_parameter(name).value for name in
             ('host', 'port', 'topics', 'queue_depth', 'backlog', 'discovery_period_s')}
        self.topics = self._resolve_topics(p['topics'])
        self.queue_depth = p['queue_depth']
        self.channels = {}              # topic -> (type name, foxglove.Channel)
        self.counts = {}                # topic -> messages passed on (subscribed topics)
        self._skipped = set()           # topics warned about (several types, no definition)
        self._typestore = None
        self._foxglove_context = foxglove.Context()
        for topic in self.topics:
            if topic in LIVE_TOPIC_TYPES:
                self._open_channel(topic, LIVE_TOPIC_TYPES[topic])
        try:
            self.server = foxglove.start_server(
                name='curiosity', host=p['host'], port=p['port'],
                context=self._foxglove_context, message_backlog_size=p['backlog'])
        except RuntimeError as error:   # FoxgloveError: the port is taken, a bad host
            raise ValueError(f"parameters 'host'/'port': cannot serve on "
                             f"{p['host']}:{p['port']}: {error}") from None
        self.url = f"ws://{p['host']}:{self.server.port}"
        self.get_logger().info(
            f'foxglove up: serving {self.url} (Foxglove WebSocket, {SUBPROTOCOL}); topics '
            f"{', '.join(self.topics)}, each once it is in the graph")
        self.create_timer(p['discovery_period_s'], self._discover)
        self._discover()

    def _declare_parameters(self):
        self.declare_parameter('host', '127.0.0.1', ParameterDescriptor(
            description='address the WebSocket server binds to (0.0.0.0: every interface)',
            read_only=True))
        self.declare_parameter('port', 8765, ParameterDescriptor(
            description="the server's TCP port (0: any free port, logged at start)",
            integer_range=int_range(0, 65535), read_only=True))
        self.declare_parameter('topics', list(DEFAULT_LIVE_TOPICS), ParameterDescriptor(
            description='the ROS topics served, each as a channel once it is in the graph',
            read_only=True))
        self.declare_parameter('queue_depth', 10, ParameterDescriptor(
            description="each topic's subscription depth",
            integer_range=int_range(1, 1000), read_only=True))
        self.declare_parameter('backlog', 100, ParameterDescriptor(
            description='messages queued per client before the oldest are dropped (a slow '
                        "client; foxglove-sdk's default, 1024, holds 230 MB of frames)",
            integer_range=int_range(1, 100000), read_only=True))
        self.declare_parameter('discovery_period_s', 1.0, ParameterDescriptor(
            description='how often the graph is looked at for topics not served yet',
            floating_point_range=float_range(0.05, 60.0), read_only=True))

    def _resolve_topics(self, names):
        topics = []
        for name in names:
            try:
                topic = self.resolve_topic_name(name)
                validate_full_topic_name(topic)
            except Exception as error:      # RCLError or InvalidTopicNameException
                text = ' '.join(str(error).replace('^', '').split()).split(', at /')[0]
                raise ValueError(f"parameter 'topics': '{name}' is not a topic name: "
                                 f'{text}') from None
            if topic not in topics:
                topics.append(topic)
        if not topics:
            raise ValueError("parameter 'topics': no topic to serve")
        return topics

    def _discover(self):
        graph = dict(self.get_topic_names_and_types())
        for topic in self.topics:
            types = graph.get(topic, [])
            if len(types) > 1 and topic not in self._skipped:
                self._skipped.add(topic)
                self.get_logger().warning(f'{topic} not served: it has several types {types}')
        for topic, type_name in missing_topics(self.topics, self.counts, graph):
            if topic not in self._skipped:
                self._serve(topic, type_name)

    def _open_channel(self, topic, type_name):
        """Open the topic's channel; return it, or None (warned about) when it cannot be."""
        try:
            if self._typestore is None:
                from rosbags.typesys import get_typestore, Stores
                self._typestore = get_typestore(Stores.ROS2_JAZZY)
            schema = ros2msg_schema(self._typestore, type_name)
        except (LookupError, ValueError) as error:
            self._skipped.add(topic)
            self.get_logger().warning(f'{topic} not served: {error}')
            return None
        channel = foxglove.Channel(
            topic, message_encoding=MESSAGE_ENCODING, context=self._foxglove_context,
            schema=foxglove.Schema(name=type_name, encoding=SCHEMA_ENCODING,
                                   data=schema.encode()))
        self.channels[topic] = (type_name, channel)
        return channel

    def _serve(self, topic, type_name):
        publishers = [(info.qos_profile.reliability == ReliabilityPolicy.RELIABLE,
                       info.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL)
                      for info in self.get_publishers_info_by_topic(topic)]
        if not publishers:
            return                          # only subscribers so far: wait for a publisher
        opened = self.channels.get(topic, (type_name, None))[0]
        if opened != type_name:
            self._skipped.add(topic)
            self.get_logger().warning(f'{topic} not served: its type in the graph is '
                                      f"'{type_name}', not '{opened}'")
            return
        try:
            cls = message_class(type_name)
        except (LookupError, ValueError) as error:
            self._skipped.add(topic)
            self.get_logger().warning(f'{topic} not served: {error}')
            return
        if topic not in self.channels and self._open_channel(topic, type_name) is None:
            return
        reliable, transient_local = subscription_qos(publishers)
        qos = QoSProfile(
            depth=self.queue_depth, history=HistoryPolicy.KEEP_LAST,
            reliability=ReliabilityPolicy.RELIABLE if reliable else
            ReliabilityPolicy.BEST_EFFORT,
            durability=DurabilityPolicy.TRANSIENT_LOCAL if transient_local else
            DurabilityPolicy.VOLATILE)
        channel = self.channels[topic][1]
        self.counts[topic] = 0
        self.create_subscription(cls, topic, lambda data: self._forward(channel, topic, data),
                                 qos, raw=True)
        self.get_logger().info(
            f"following {topic} ({type_name}, {'reliable' if reliable else 'best effort'}"
            f"{', transient local' if transient_local else ''})")

    def _forward(self, channel, topic, data):
        # The bytes as they came (CDR); stamped with the time they arrived, as foxglove_bridge.
        channel.log(bytes(data), log_time=self.get_clock().now().nanoseconds)
        self.counts[topic] += 1

    def finish(self):
        """Stop the server; return a one-line account for the shutdown log."""
        if getattr(self, 'server', None) is not None:
            self.server.stop()
        counts = ', '.join(f'{t} {n}' for t, n in self.counts.items()) or 'no topic followed'
        return f'messages passed on: {counts}'


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('foxglove', FoxgloveNode, args)


if __name__ == '__main__':
    sys.exit(main())
