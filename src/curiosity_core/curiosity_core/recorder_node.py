# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `recorder` node (minimal): follows the turns and interest-tree snapshots.

Writing them to an MCAP bag under bags/ comes with the recording issue; until then it counts
what it would record and logs each interest-tree snapshot.
"""

import sys

from curiosity_msgs.msg import InterestTree, Turn
from rcl_interfaces.msg import ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from curiosity_core.qos import TREE_QOS, TURN_QOS


class RecorderNode(Node):
    """Subscribes /curiosity/turn and /curiosity/interest_tree."""

    def __init__(self):
        super().__init__('recorder')
        self.declare_parameter('bag_root', 'bags', ParameterDescriptor(
            description='folder that holds one rosbag2 folder per run', read_only=True))
        self.turns = 0
        self.snapshots = 0
        self._turns = self.create_subscription(Turn, '/curiosity/turn', self._on_turn, TURN_QOS)
        self._trees = self.create_subscription(
            InterestTree, '/curiosity/interest_tree', self._on_tree, TREE_QOS)
        self.get_logger().info('recorder up; following /curiosity/turn and '
                               '/curiosity/interest_tree')

    def _on_turn(self, turn):
        self.turns += 1

    def _on_tree(self, tree):
        self.snapshots += 1
        leaves = sum(1 for region in tree.regions if region.is_leaf)
        self.get_logger().info(f'interest tree at turn {tree.turn_index}: '
                               f'{len(tree.regions)} regions, {leaves} categories')


def main(args=None):
    """Run the node until Ctrl-C."""
    rclpy.init(args=args)
    node = None
    try:
        node = RecorderNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
            # After Ctrl-C the context is gone: log through the plain logger, not rosout.
            rclpy.logging.get_logger('recorder').info(
                f'recorder shutting down after {node.turns} turns, {node.snapshots} snapshots')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
