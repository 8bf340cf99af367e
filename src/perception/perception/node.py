# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `perception` node (minimal): declares its parameters and follows the camera stream.

The detectors, embedders and the Perceive service come with the perception issue.
"""

import sys

from rcl_interfaces.msg import ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import qos_profile_sensor_data
from sensor_msgs.msg import Image

DETECTORS = ('threshold', 'sam', 'yolo')
EMBEDDERS = ('efficientnet', 'clip', 'dinov2', 'presence')


class PerceptionNode(Node):
    """Counts the frames of /cozmo/camera/image_raw (subscribed with sensor-data QoS)."""

    def __init__(self):
        super().__init__('perception')
        self.declare_parameter('detector', 'threshold', ParameterDescriptor(
            description='object detector back-end',
            additional_constraints='one of: ' + ', '.join(DETECTORS), read_only=True))
        self.declare_parameter('embedder', 'efficientnet', ParameterDescriptor(
            description='image embedder back-end',
            additional_constraints='one of: ' + ', '.join(EMBEDDERS), read_only=True))
        for name, allowed in (('detector', DETECTORS), ('embedder', EMBEDDERS)):
            value = self.get_parameter(name).value
            if value not in allowed:
                raise ValueError(f"parameter '{name}' is '{value}'; expected one of {allowed}")
        self.frames = 0
        self._subscription = self.create_subscription(
            Image, '/cozmo/camera/image_raw', self._on_frame, qos_profile_sensor_data)
        self.get_logger().info('perception up; following /cozmo/camera/image_raw')

    def _on_frame(self, frame):
        self.frames += 1
        if self.frames == 1:
            self.get_logger().info(f'first frame: {frame.width}x{frame.height} {frame.encoding}')


def main(args=None):
    """Run the node until Ctrl-C."""
    rclpy.init(args=args)
    node = None
    try:
        node = PerceptionNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except ValueError as error:
        print(f'perception: {error}', file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.destroy_node()
            # After Ctrl-C the context is gone: log through the plain logger, not rosout.
            rclpy.logging.get_logger('perception').info(
                f'perception shutting down after {node.frames} frames')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
