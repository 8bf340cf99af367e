# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A node with parameters of every common kind, for the tests of `ros2 param`."""

import argparse
import sys

import fixture_node
from rcl_interfaces.msg import FloatingPointRange
from rcl_interfaces.msg import IntegerRange
from rcl_interfaces.msg import ParameterDescriptor
from rcl_interfaces.msg import SetParametersResult
from rclpy.parameter import Parameter


def reject_negative_integers(parameters):
    """Refuse a negative integer, naming the parameter in the reason."""
    for parameter in parameters:
        if parameter.type_ == Parameter.Type.INTEGER and parameter.value < 0:
            return SetParametersResult(
                successful=False, reason=f'{parameter.name} must not be negative')
    return SetParametersResult(successful=True)


def declare(node):
    """Declare the node's parameters."""
    node.declare_parameter('mode', 'experiment1')
    node.declare_parameter('max_steps', 300, ParameterDescriptor(
        description='Steps before a run stops',
        integer_range=[IntegerRange(from_value=0, to_value=1000, step=1)]))
    node.declare_parameter('retries', 3)
    node.declare_parameter('gain', 0.1, ParameterDescriptor(
        description='Controller gain',
        floating_point_range=[FloatingPointRange(from_value=0.0, to_value=1.0, step=0.0)]))
    node.declare_parameter('enabled', True)
    node.declare_parameter('names', ['a', 'b'])
    node.declare_parameter('limits.speed_mm_s', 50.0)
    node.declare_parameter('robot_id', 'cozmo-1', ParameterDescriptor(
        description='Which robot this is', read_only=True))
    node.add_on_set_parameters_callback(reject_negative_integers)


def main(argv=None):
    """Serve the parameters until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--name', default='ros2cli_test_params')
    args, ros_args = parser.parse_known_args(argv)

    node, stop = fixture_node.start(args.name, ros_args)
    declare(node)
    return fixture_node.serve(node, stop)


if __name__ == '__main__':
    sys.exit(main())
