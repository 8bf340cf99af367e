# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `wac` node (minimal): follows the interest tree to know the current categories.

The Words-as-Classifiers library, the label / classify services and the evaluation come with
the grounding issue; until then the node reports the categories it would train classifiers for.
"""

import sys

from curiosity_msgs.msg import InterestTree
from rcl_interfaces.msg import FloatingPointRange, ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, QoSProfile, ReliabilityPolicy

# Same profile as the curiosity node's publisher (grounding does not import curiosity_core:
# the packages talk through curiosity_msgs over DDS only).
TREE_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL)


class WacNode(Node):
    """Subscribes /curiosity/interest_tree and logs the categories (its leaves)."""

    def __init__(self):
        super().__init__('wac')
        self.declare_parameter('negative_ratio', 1.0, ParameterDescriptor(
            description='negatives sampled per positive exemplar when training a classifier',
            floating_point_range=[FloatingPointRange(from_value=0.1, to_value=20.0)]))
        self.categories = []
        self._trees = self.create_subscription(
            InterestTree, '/curiosity/interest_tree', self._on_tree, TREE_QOS)
        self.get_logger().info('wac up; following /curiosity/interest_tree')

    def _on_tree(self, tree):
        self.categories = sorted(r.category_id for r in tree.regions if r.is_leaf)
        self.get_logger().info(f'categories at turn {tree.turn_index}: {self.categories}')


def main(args=None):
    """Run the node until Ctrl-C."""
    rclpy.init(args=args)
    node = None
    try:
        node = WacNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        if node is not None:
            node.destroy_node()
            # After Ctrl-C the context is gone: log through the plain logger, not rosout.
            rclpy.logging.get_logger('wac').info('wac shutting down')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
