# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `bridge` node (minimal): declares its parameters and publishes the robot's pose.

The simulator, the camera stream and the motion actions come with the bridge issue; until then
the robot stands at the arena's centre facing 0 deg, which is what this node reports.
"""

import sys

from curiosity_msgs.msg import RobotPose
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

BACKENDS = ('sim', 'cozmo')


class BridgeNode(Node):
    """Publishes /cozmo/pose at a fixed rate."""

    def __init__(self):
        super().__init__('bridge')
        self.declare_parameter('backend', 'sim', ParameterDescriptor(
            description="robot back-end: 'sim' (the simulated arena) or 'cozmo' (Anki SDK)",
            additional_constraints='one of: ' + ', '.join(BACKENDS), read_only=True))
        self.declare_parameter('pose_rate_hz', 2.0, ParameterDescriptor(
            description='rate of /cozmo/pose, Hz',
            floating_point_range=[FloatingPointRange(from_value=0.1, to_value=50.0)]))
        backend = self.get_parameter('backend').value
        if backend not in BACKENDS:
            raise ValueError(f"parameter 'backend' is '{backend}'; expected one of {BACKENDS}")
        self._pose = RobotPose(x_mm=0.0, y_mm=0.0, heading_deg=0.0)
        self._publisher = self.create_publisher(RobotPose, '/cozmo/pose', 10)
        self._timer = self.create_timer(1.0 / self.get_parameter('pose_rate_hz').value,
                                        self._publish_pose)
        self.get_logger().info(f"bridge up, back-end '{backend}'; publishing /cozmo/pose")

    def _publish_pose(self):
        self._publisher.publish(self._pose)


def main(args=None):
    """Run the node until Ctrl-C."""
    rclpy.init(args=args)
    node = None
    try:
        node = BridgeNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except ValueError as error:
        print(f'bridge: {error}', file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.destroy_node()
            # After Ctrl-C the context is gone: log through the plain logger, not rosout.
            rclpy.logging.get_logger('bridge').info('bridge shutting down')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
