# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The start and the loop every fixture node of the ros2 command's tests shares."""

import signal

import rclpy
from rclpy.signals import SignalHandlerOptions


def start(name, ros_args=()):
    """Init rclpy (SIGINT/SIGTERM only raise a flag) and return (node, stopped)."""
    stopped = []
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda number, frame: stopped.append(number))
    rclpy.init(args=['fixture', *ros_args], signal_handler_options=SignalHandlerOptions.NO)
    return rclpy.create_node(name), stopped


def serve(node, stopped):
    """Print 'ready' (what the tests wait for), spin until a signal, clean up; return 0."""
    print('ready', flush=True)
    while not stopped:
        rclpy.spin_once(node, timeout_sec=0.05)
    node.destroy_node()
    rclpy.try_shutdown()
    return 0
