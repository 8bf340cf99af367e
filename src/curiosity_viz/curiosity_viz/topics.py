# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The topics of the live view, besides the graph's own (curiosity_common.topics)."""

from curiosity_common.topics import ANNOTATED_IMAGE_TOPIC, POSE_TOPIC, TURN_TOPIC

# What the foxglove node serves unless told otherwise.
DEFAULT_LIVE_TOPICS = (ANNOTATED_IMAGE_TOPIC, TURN_TOPIC, POSE_TOPIC)
# Their types, known before they are in the graph: the foxglove node opens these channels
# before its server starts (see foxglove_node.py for why).
LIVE_TOPIC_TYPES = {
    ANNOTATED_IMAGE_TOPIC: 'sensor_msgs/msg/Image',
    TURN_TOPIC: 'curiosity_msgs/msg/Turn',
    POSE_TOPIC: 'curiosity_msgs/msg/RobotPose',
}
