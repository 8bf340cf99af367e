# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The command's own ROS node, discovery waits (there is no daemon) and QoS arguments."""

import contextlib
import os
import sys
import time

import rclpy
from rclpy.expand_topic_name import expand_topic_name
from rclpy.parameter import Parameter
from rclpy.qos import QoSDurabilityPolicy
from rclpy.qos import QoSHistoryPolicy
from rclpy.qos import QoSLivelinessPolicy
from rclpy.qos import QoSPresetProfiles
from rclpy.qos import QoSProfile
from rclpy.qos import QoSReliabilityPolicy
from rclpy.signals import SignalHandlerOptions
from rclpy.topic_or_service_is_hidden import topic_or_service_is_hidden

NODE_NAME_PREFIX = '_ros2cli'
DEFAULT_SPIN_TIME = 3.0
UNKNOWN_NODE = '_NODE_NAME_UNKNOWN_'


def add_spin_time_argument(parser):
    """Add --spin-time (and the no-op --no-daemon) like the real commands have."""
    parser.add_argument(
        '--spin-time', type=float, default=DEFAULT_SPIN_TIME,
        help='Spin time in seconds to wait for discovery (there is no daemon; default: '
             f'{DEFAULT_SPIN_TIME}, less once the graph stops changing)')
    parser.add_argument('--no-daemon', action='store_true',
                        help='Accepted for compatibility; this ros2 never uses a daemon')


@contextlib.contextmanager
def cli_node(name=None):
    """Init rclpy (no signal handlers of its own) and yield a node, hidden by default."""
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    node = None
    try:
        node = rclpy.create_node(
            name or f'{NODE_NAME_PREFIX}_{os.getpid()}', enable_rosout=False,
            start_parameter_services=False, use_global_arguments=False,
            parameter_overrides=[Parameter('start_type_description_service', value=False)])
        yield node
    finally:
        if node is not None:
            node.destroy_node()
        rclpy.try_shutdown()


def expand(node, topic):
    """Expand a relative topic name ('chatter') to a full one ('/chatter')."""
    return expand_topic_name(topic, node.get_name(), node.get_namespace())


def graph_snapshot(node):
    """Topics with their types and the nodes currently known."""
    return (sorted((n, tuple(t)) for n, t in node.get_topic_names_and_types()),
            sorted(node.get_node_names_and_namespaces()))


def endpoints_named(node, topic):
    """Tell whether the node of every endpoint of a topic is known yet."""
    known = set(node.get_node_names_and_namespaces())
    for info in (node.get_publishers_info_by_topic(topic) +
                 node.get_subscriptions_info_by_topic(topic)):
        if info.node_name == UNKNOWN_NODE or (info.node_name, info.node_namespace) not in known:
            return False
    return True


def graph_consistent(node):
    """Tell whether every endpoint's node is known (node names arrive after the endpoints)."""
    return all(endpoints_named(node, topic) for topic, _ in node.get_topic_names_and_types())


def wait_for_graph(node, timeout=DEFAULT_SPIN_TIME, ready=None, snapshot=None,
                   min_wait=0.5, settle=0.3):
    """
    Poll discovery until `ready()` and the graph has not changed for `settle` seconds.

    Without `ready` the wait lasts at least `min_wait` and until every endpoint's node is
    known; never longer than `timeout`.
    Returns whether `ready()` held in the end (True when no `ready` was given).
    """
    snapshot = snapshot or (lambda: graph_snapshot(node))
    start = time.monotonic()
    last, last_change = None, start
    while True:
        now = time.monotonic()
        snap = snapshot()
        if snap != last:
            last, last_change = snap, now
        if ready:
            is_ready = ready()
        else:
            is_ready = now - start >= min_wait and graph_consistent(node)
        if is_ready and now - last_change >= settle:
            return True
        if now - start >= timeout:
            return is_ready
        time.sleep(0.03)


def wait_for_entries(node, timeout, entries, ready=None):
    """wait_for_graph watching entries(node) (the services or actions) and the node names."""
    wait_for_graph(node, timeout, ready=ready,
                   snapshot=lambda: (entries(node), sorted(node.get_node_names_and_namespaces())))


def types_of(entries, name):
    """Return the types of name among (name, types) entries, None when it is not there."""
    return next((types for entry, types in entries if entry == name), None)


def print_names_and_types(entries, show_types=False, count=False):
    """Print a `list` verb's output: the count, or each name, with [types] if asked."""
    if count:
        print(len(entries))
        return
    for name, types in entries:
        print(f"{name} [{', '.join(types)}]" if show_types else name)


def topic_types(node, topic):
    """Types the graph knows for a topic (empty when the topic is unknown)."""
    for name, types in node.get_topic_names_and_types():
        if name == topic:
            return list(types)
    return []


def visible_topics(node, include_hidden=False):
    """Return the graph's (topic, types) pairs, sorted, hidden ones only if asked for."""
    return sorted((n, list(t)) for n, t in node.get_topic_names_and_types()
                  if include_hidden or not topic_or_service_is_hidden(n))


def add_qos_arguments(parser, entity, default_profile):
    """Add the --qos-* options of ros2 topic echo/pub/hz."""
    parser.add_argument(
        '--qos-profile', choices=QoSPresetProfiles.short_keys(), default=default_profile,
        help=f'Quality of service preset profile to {entity} with (default: {default_profile})')
    parser.add_argument('--qos-depth', metavar='N', type=int,
                        help='Queue size setting to subscribe with (overrides the profile)')
    parser.add_argument('--qos-history', choices=QoSHistoryPolicy.short_keys(),
                        help='History of samples setting (overrides the profile)')
    parser.add_argument('--qos-reliability', choices=QoSReliabilityPolicy.short_keys(),
                        help='Quality of service reliability setting (overrides the profile; '
                             'by default it matches the publishers)')
    parser.add_argument('--qos-durability', choices=QoSDurabilityPolicy.short_keys(),
                        help='Quality of service durability setting (overrides the profile; '
                             'by default it matches the publishers)')
    parser.add_argument('--qos-liveliness', choices=QoSLivelinessPolicy.short_keys(),
                        help='Quality of service liveliness setting (overrides the profile)')


def profile_from_args(args):
    """Return the QoS profile the --qos-* options ask for."""
    base = QoSPresetProfiles.get_from_short_key(args.qos_profile)
    profile = QoSProfile(history=base.history, depth=base.depth, reliability=base.reliability,
                         durability=base.durability, lifespan=base.lifespan,
                         deadline=base.deadline, liveliness=base.liveliness,
                         liveliness_lease_duration=base.liveliness_lease_duration)
    if args.qos_history:
        profile.history = QoSHistoryPolicy.get_from_short_key(args.qos_history)
    if args.qos_depth is not None:
        profile.depth = args.qos_depth
    if args.qos_reliability:
        profile.reliability = QoSReliabilityPolicy.get_from_short_key(args.qos_reliability)
    if args.qos_durability:
        profile.durability = QoSDurabilityPolicy.get_from_short_key(args.qos_durability)
    if args.qos_liveliness:
        profile.liveliness = QoSLivelinessPolicy.get_from_short_key(args.qos_liveliness)
    return profile


def adapt_to_publishers(profile, infos, reliability=True, durability=True):
    """Pick reliability/durability that match every publisher, like ros2 topic echo does."""
    if not infos:
        return profile
    reliable = sum(i.qos_profile.reliability == QoSReliabilityPolicy.RELIABLE for i in infos)
    latched = sum(i.qos_profile.durability == QoSDurabilityPolicy.TRANSIENT_LOCAL for i in infos)
    if reliability:
        if reliable == len(infos):
            profile.reliability = QoSReliabilityPolicy.RELIABLE
        else:
            if reliable:
                print('Some, but not all, publishers are offering RELIABLE reliability. '
                      'Falling back to BEST_EFFORT as it will connect to all publishers',
                      file=sys.stderr)
            profile.reliability = QoSReliabilityPolicy.BEST_EFFORT
    if durability:
        if latched == len(infos):
            profile.durability = QoSDurabilityPolicy.TRANSIENT_LOCAL
        else:
            if latched:
                print('Some, but not all, publishers are offering TRANSIENT_LOCAL durability. '
                      'Falling back to VOLATILE as it will connect to all publishers',
                      file=sys.stderr)
            profile.durability = QoSDurabilityPolicy.VOLATILE
    return profile


def choose_qos(node, topic, args):
    """Choose a subscription's QoS: the options given, the rest matched to the publishers."""
    profile = profile_from_args(args)
    return adapt_to_publishers(profile, node.get_publishers_info_by_topic(topic),
                               reliability=not args.qos_reliability,
                               durability=not args.qos_durability)


def spin_for(node, seconds):
    """Spin a node for a while (callbacks run; signals get their chance every 0.1 s)."""
    end = time.monotonic() + seconds
    while True:
        left = end - time.monotonic()
        if left <= 0:
            return
        rclpy.spin_once(node, timeout_sec=min(left, 0.1))
