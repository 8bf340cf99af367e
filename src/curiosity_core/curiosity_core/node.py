# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The `curiosity` node (minimal): parameters, the initial interest tree, and the bridge's pose.

The curiosity loop itself (sampling, LWLR, updates, the motion action) comes with the
curiosity-core issue. Until then the node publishes the tree at turn 0 — one root region over
the whole motor space — and reports the robot's pose when the bridge is up.
"""

import sys

from curiosity_msgs.msg import InterestTree, Region, RobotPose
from rcl_interfaces.msg import FloatingPointRange, IntegerRange, ParameterDescriptor
import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.node import Node

from curiosity_core.qos import TREE_QOS

PRESETS = ('baseline', 'experiment1', 'experiment2', 'experiment3')


def _float_range(low, high):
    return [FloatingPointRange(from_value=low, to_value=high)]


class CuriosityNode(Node):
    """Publishes /curiosity/interest_tree and listens to /cozmo/pose."""

    def __init__(self):
        super().__init__('curiosity')
        self.declare_parameter('preset', 'experiment2', ParameterDescriptor(
            description='experiment preset of the paper (sensory space, competence, split rule)',
            additional_constraints='one of: ' + ', '.join(PRESETS), read_only=True))
        self.declare_parameter('seed', 0, ParameterDescriptor(
            description='the one seed every random choice of the run flows from',
            integer_range=[IntegerRange(from_value=0, to_value=2**31 - 1, step=1)],
            read_only=True))
        self.declare_parameter('rotation_bounds_deg', [-180.0, 180.0], ParameterDescriptor(
            description='motor bounds of the rotation, [min, max] degrees', read_only=True))
        self.declare_parameter('distance_bounds_mm', [-80.0, 80.0], ParameterDescriptor(
            description='motor bounds of the straight travel, [min, max] millimetres',
            read_only=True))
        self.declare_parameter('max_points_per_region', 30, ParameterDescriptor(
            description='a region holding more points than this splits',
            integer_range=[IntegerRange(from_value=2, to_value=10000, step=1)]))
        self.declare_parameter('epsilon', 0.1, ParameterDescriptor(
            description='probability of sampling a random region (epsilon-greedy)',
            floating_point_range=_float_range(0.0, 1.0)))
        preset = self.get_parameter('preset').value
        if preset not in PRESETS:
            raise ValueError(f"parameter 'preset' is '{preset}'; expected one of {PRESETS}")
        bounds = [self.get_parameter(name).value
                  for name in ('rotation_bounds_deg', 'distance_bounds_mm')]
        for name, pair in zip(('rotation_bounds_deg', 'distance_bounds_mm'), bounds):
            if len(pair) != 2 or not pair[0] < pair[1]:
                raise ValueError(f"parameter '{name}' is {list(pair)}; expected [min, max], "
                                 'min < max')
        self._tree_publisher = self.create_publisher(
            InterestTree, '/curiosity/interest_tree', TREE_QOS)
        self._tree_publisher.publish(self._initial_tree(bounds))
        self._seen_bridge = False
        self._pose_subscription = self.create_subscription(
            RobotPose, '/cozmo/pose', self._on_pose, 10)
        self.get_logger().info(
            f"curiosity up, preset '{preset}', seed {self.get_parameter('seed').value}; "
            'published the interest tree at turn 0; waiting for the bridge on /cozmo/pose')

    def _initial_tree(self, bounds):
        root = Region(id=0, parent_id=-1, lower_child_id=-1, upper_child_id=-1, depth=0,
                      is_leaf=True, category_id=0,
                      lower_bounds=[float(pair[0]) for pair in bounds],
                      upper_bounds=[float(pair[1]) for pair in bounds], split_axis=-1)
        tree = InterestTree(turn_index=0, split_rule='variance_cosine',
                            max_points_per_region=self.get_parameter(
                                'max_points_per_region').value,
                            axis_names=['rotation_deg', 'distance_mm'], regions=[root])
        tree.header.stamp = self.get_clock().now().to_msg()
        return tree

    def _on_pose(self, pose):
        if not self._seen_bridge:
            self._seen_bridge = True
            self.get_logger().info(
                f'bridge is up: robot at ({pose.x_mm:.0f} mm, {pose.y_mm:.0f} mm), '
                f'heading {pose.heading_deg:.1f} deg')


def main(args=None):
    """Run the node until Ctrl-C."""
    rclpy.init(args=args)
    node = None
    try:
        node = CuriosityNode()
        rclpy.spin(node)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except ValueError as error:
        print(f'curiosity: {error}', file=sys.stderr)
        return 2
    finally:
        if node is not None:
            node.destroy_node()
            # After Ctrl-C the context is gone: log through the plain logger, not rosout.
            rclpy.logging.get_logger('curiosity').info('curiosity shutting down')
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
