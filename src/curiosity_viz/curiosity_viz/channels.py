# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What the foxglove node needs to serve a ROS topic as a Foxglove channel, without rclpy.

A channel carries the ROS message as it travels on DDS (CDR, the bytes rclpy hands a raw
subscription) with its definition as the schema (`ros2msg`: the .msg text with every type it
uses, the format rosbag2 writes into MCAP). That is what foxglove_bridge serves on a ROS
install, so Foxglove shows each message as it shows a ROS topic: an Image in the Image panel,
any message in Raw Messages and Plot.
"""

from dataclasses import dataclass

MESSAGE_ENCODING = 'cdr'
SCHEMA_ENCODING = 'ros2msg'


@dataclass(frozen=True)
class ChannelSpec:
    """A topic as a Foxglove channel: its name, type and schema text."""

    topic: str
    type_name: str                  # 'pkg/msg/Name'
    schema: str                     # the ros2msg definition


def split_type(type_name):
    """Return (package, 'msg', Name) of a 'pkg/msg/Name' message type; ValueError if not one."""
    parts = type_name.split('/')
    if len(parts) != 3 or not all(parts) or parts[1] != 'msg':
        raise ValueError(f"'{type_name}' is not a message type 'pkg/msg/Name'")
    return tuple(parts)


def ros2msg_schema(typestore, type_name):
    """
    Return the ros2msg definition of type_name (with the types it uses) from a rosbags store.

    Types the store lacks are read from the installed share/<pkg>/msg files first; LookupError
    names a type whose definition is not installed.
    """
    from curiosity_bag.bag_layout import register_from_share
    split_type(type_name)
    register_from_share(typestore, type_name)
    text, _ = typestore.generate_msgdef(type_name, ros_version=2)
    return text


def subscription_qos(publishers):
    """
    Return (reliable, transient_local) for a subscription that matches every publisher.

    publishers: (reliable, transient_local) of each publisher of the topic. A reliable request
    does not match a best-effort publisher, nor a transient-local request a volatile one, so each
    is asked for only when every publisher offers it (foxglove_bridge does the same).
    """
    publishers = list(publishers)
    if not publishers:
        return True, False
    return (all(reliable for reliable, _ in publishers),
            all(transient for _, transient in publishers))


def missing_topics(wanted, served, graph):
    """
    Return [(topic, type)] of wanted topics not served yet that the graph knows one type of.

    graph: {topic: [type, ...]} as rclpy's get_topic_names_and_types gives it. A topic with
    several types is left out (its name is ambiguous); the caller may warn about it.
    """
    out = []
    for topic in wanted:
        types = graph.get(topic, [])
        if topic not in served and len(types) == 1:
            out.append((topic, types[0]))
    return out
