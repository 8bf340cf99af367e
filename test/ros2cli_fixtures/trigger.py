# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Call std_srvs/srv/Trigger services in turn; print '<name> <success> <message>' for each."""

import sys

import rclpy
from rclpy.signals import SignalHandlerOptions
from std_srvs.srv import Trigger


def main(argv=None):
    """Call each service named on the command line (waiting up to 10 s for it)."""
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node('ros2cli_test_trigger')
    status = 0
    for name in (argv if argv is not None else sys.argv[1:]):
        client = node.create_client(Trigger, name)
        if not client.wait_for_service(timeout_sec=10.0):
            print(f'{name} unavailable', flush=True)
            status = 1
            break
        future = client.call_async(Trigger.Request())
        rclpy.spin_until_future_complete(node, future, timeout_sec=10.0)
        result = future.result()
        print(f'{name} {result.success} {result.message}' if result else f'{name} timeout',
              flush=True)
    node.destroy_node()
    rclpy.try_shutdown()
    return status


if __name__ == '__main__':
    sys.exit(main())
