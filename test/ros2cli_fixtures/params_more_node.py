# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""params_node's parameters and two that `ros2 param delete` may delete (dynamically typed)."""

import argparse
import sys

import fixture_node
import params_node
from rcl_interfaces.msg import ParameterDescriptor


def main(argv=None):
    """Serve the parameters until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--name', default='ros2cli_test_params_more')
    args, ros_args = parser.parse_known_args(argv)

    node, stop = fixture_node.start(args.name, ros_args)
    params_node.declare(node)
    for name in ('scratch', 'scratch_too'):
        node.declare_parameter(name, 'delete me', ParameterDescriptor(dynamic_typing=True))
    return fixture_node.serve(node, stop)


if __name__ == '__main__':
    sys.exit(main())
