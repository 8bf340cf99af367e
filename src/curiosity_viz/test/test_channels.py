# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A ROS topic as a Foxglove channel: its schema, the QoS that matches, what to serve next."""

from curiosity_viz.channels import missing_topics, ros2msg_schema, split_type, subscription_qos
import pytest
from rosbags.typesys import get_typestore, Stores


def test_message_types_split_and_others_are_refused():
    assert split_type('sensor_msgs/msg/Image') == ('sensor_msgs', 'msg', 'Image')
    for bad in ('Image', 'sensor_msgs/Image', 'std_srvs/srv/Trigger', 'a//b'):
        with pytest.raises(ValueError, match='is not a message type'):
            split_type(bad)


def test_the_image_schema_is_the_ros2msg_text_with_its_dependencies():
    text = ros2msg_schema(get_typestore(Stores.ROS2_JAZZY), 'sensor_msgs/msg/Image')
    first, *others = text.split('=' * 80 + '\n')
    assert first.splitlines()[0] == 'std_msgs/Header header' and 'uint8[] data' in first
    assert [o.splitlines()[0] for o in others] == ['MSG: std_msgs/Header',
                                                   'MSG: builtin_interfaces/Time']


def test_the_projects_own_types_come_from_their_installed_definitions():
    text = ros2msg_schema(get_typestore(Stores.ROS2_JAZZY), 'curiosity_msgs/msg/Turn')
    assert 'uint8 STATUS_OK=0' in text and 'MSG: curiosity_msgs/MotorCommand' in text


def test_a_type_without_a_definition_is_named():
    with pytest.raises(LookupError, match="no definition of 'nowhere_msgs/msg/Gone'"):
        ros2msg_schema(get_typestore(Stores.ROS2_JAZZY), 'nowhere_msgs/msg/Gone')


def test_the_subscription_asks_only_what_every_publisher_offers():
    assert subscription_qos([(True, True)]) == (True, True)           # curiosity's topics
    assert subscription_qos([(True, True), (True, False)]) == (True, False)
    assert subscription_qos([(False, False), (True, True)]) == (False, False)
    assert subscription_qos([]) == (True, False)


def test_a_topic_is_served_once_the_graph_has_one_type_for_it():
    graph = {'/a': ['std_msgs/msg/String'], '/b': ['x/msg/A', 'y/msg/B'], '/c': []}
    assert missing_topics(['/a', '/b', '/c', '/d'], {}, graph) == [('/a', 'std_msgs/msg/String')]
    assert missing_topics(['/a'], {'/a': object()}, graph) == []
