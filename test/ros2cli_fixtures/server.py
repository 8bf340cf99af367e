# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A std_srvs/SetBool server for the ros2 command's tests: answers 'got <data> (#<n>)'."""

import argparse
import signal
import sys

import rclpy
from rclpy.signals import SignalHandlerOptions
from std_srvs.srv import SetBool


def main(argv=None):
    """Serve until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--service', default='/ros2cli_test/set_bool')
    parser.add_argument('--name', default='ros2cli_test_server')
    args = parser.parse_args(argv)

    stop = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda number, frame: stop.append(number))
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node(args.name)
    calls = [0]

    def answer(request, response):
        calls[0] += 1
        response.success = request.data
        response.message = f'got {request.data} (#{calls[0]})'
        return response

    node.create_service(SetBool, args.service, answer)
    print('ready', flush=True)
    while not stop:
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
