# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `annotator` node: each turn's frame with what the turn made of it, on an image topic.

Follows /curiosity/frame, /curiosity/observation and /curiosity/turn (stamped alike by the
curiosity node; pairing.StampPairer brings them together in any order) and /grounding/lexicon
(wac's words, latched). Publishes /curiosity/annotated_image (sensor_msgs/Image rgb8, the
frame's header): the object's box, the turn's index, region and category, the category's word,
and what perception saw (annotate.py draws it). Bad input is logged and skipped, never fatal.
"""

import sys

from curiosity_common.ros.node_main import run_node
from curiosity_common.ros.parameters import int_range
from curiosity_common.ros.qos import LATCHED_QOS
from curiosity_common.topics import FRAME_TOPIC, LEXICON_TOPIC, OBSERVATION_TOPIC, TURN_TOPIC
from curiosity_msgs.msg import Observation, Turn
from rcl_interfaces.msg import ParameterDescriptor
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from sensor_msgs.msg import Image
from std_msgs.msg import String

from .annotate import annotate, Annotation, frame_to_rgb, FrameError, words_from_lexicon
from .pairing import FRAME, OBSERVATION, parts_of, StampPairer, TURN
from .topics import ANNOTATED_IMAGE_TOPIC

# The annotated image: reliable and transient local, the most any image subscriber can ask for
# (rqt_image_view's and foxglove_bridge's best-effort or volatile requests match it too); the
# last few are kept, so a viewer opened between turns has a picture at once.
ANNOTATED_QOS = QoSProfile(depth=5, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL,
                           history=HistoryPolicy.KEEP_LAST)


def turn_data_qos(depth):
    """Return the QoS that follows curiosity's turn data: reliable, the last `depth` kept."""
    # Matches what curiosity publishes with (TURN_DATA_QOS: reliable, transient local), so an
    # annotator started after the loop still gets the last few turns; a shallow queue, so that
    # late start is not the publishers' whole history.
    return QoSProfile(depth=depth, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      history=HistoryPolicy.KEEP_LAST)


def annotation_of(turn, observation, word):
    """Return the Annotation of a Turn message and its Observation (None when none came)."""
    box = (0, 0, 0, 0)
    if observation is not None:
        b = observation.box
        box = (b.x_offset, b.y_offset, b.width, b.height)
    return Annotation(
        turn_index=turn.index, region_id=turn.region_id, category_id=turn.category_id,
        status=turn.status, status_message=turn.status_message,
        object_present=observation is not None and observation.object_present,
        box=box,
        confidence=0.0 if observation is None else observation.detection_confidence,
        mask_area_fraction=0.0 if observation is None else observation.mask_area_fraction,
        word=word)


class AnnotatorNode(Node):
    """Pairs each turn's frame, observation and Turn; publishes the frame annotated."""

    def __init__(self):
        super().__init__('annotator')
        self.declare_parameter('buffer_turns', 16, ParameterDescriptor(
            description='turns held while their frame, observation and Turn come together '
                        "(also each subscription's depth); a turn still incomplete when this "
                        'many newer ones arrived is dropped',
            integer_range=int_range(1, 100), read_only=True))
        depth = self.get_parameter('buffer_turns').value
        self.pairer = StampPairer(lambda turn: parts_of(turn.status), capacity=depth)
        self.words = {}
        self.published = 0
        self.without_frame = 0
        self.refused = 0
        self._publisher = self.create_publisher(Image, ANNOTATED_IMAGE_TOPIC, ANNOTATED_QOS)
        qos = turn_data_qos(depth)
        self.create_subscription(Image, FRAME_TOPIC, lambda m: self._add(m, FRAME), qos)
        self.create_subscription(Observation, OBSERVATION_TOPIC,
                                 lambda m: self._add(m, OBSERVATION), qos)
        self.create_subscription(Turn, TURN_TOPIC, lambda m: self._add(m, TURN), qos)
        self.create_subscription(String, LEXICON_TOPIC, self._on_lexicon, LATCHED_QOS)
        self.get_logger().info(
            f'annotator up; following {TURN_TOPIC}, {FRAME_TOPIC}, {OBSERVATION_TOPIC} and '
            f'{LEXICON_TOPIC}; publishing {ANNOTATED_IMAGE_TOPIC}')

    def _add(self, message, kind):
        stamp = (message.header.stamp.sec, message.header.stamp.nanosec)
        parts = self.pairer.add(stamp, kind, message)
        if parts is not None:
            self._publish(parts)

    def _on_lexicon(self, message):
        try:
            words = words_from_lexicon(message.data)
        except ValueError as error:
            self.get_logger().warning(f'{LEXICON_TOPIC} ignored: {error}')
            return
        if words != self.words:
            self.words = words
            self.get_logger().info(f'lexicon: {len(words)} words')

    def _publish(self, parts):
        turn = parts[TURN]
        frame = parts.get(FRAME)
        if frame is None:
            self.without_frame += 1        # the motion failed: no frame to draw on
            return
        try:
            rgb = frame_to_rgb(frame.height, frame.width, frame.encoding, frame.step, frame.data)
            image = annotate(rgb, annotation_of(turn, parts.get(OBSERVATION),
                                                self.words.get(turn.category_id, '')))
        except FrameError as error:
            self.refused += 1
            self.get_logger().warning(f'turn {turn.index} not annotated: {error}',
                                      throttle_duration_sec=5.0)
            return
        message = Image(header=frame.header, height=image.shape[0], width=image.shape[1],
                        encoding='rgb8', is_bigendian=0, step=3 * image.shape[1])
        message.data = image.tobytes()
        self._publisher.publish(message)
        self.published += 1

    def finish(self):
        """Return a one-line account for the shutdown log."""
        p = self.pairer
        return (f'{self.published} images published, {self.without_frame} turns without a '
                f'frame, {self.refused} frames refused, {p.dropped} turns incomplete, '
                f'{p.late} late parts')


def main(args=None):
    """Run the node until Ctrl-C (SIGINT) or SIGTERM."""
    return run_node('annotator', AnnotatorNode, args)


if __name__ == '__main__':
    sys.exit(main())
