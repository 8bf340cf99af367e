# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
A curiosity_msgs/action/ExecuteMotion server for the ros2 command's tests.

It rejects goals whose command.rotation_deg lies outside [-180, 180]; otherwise it publishes 3
feedback messages 0.1 s apart and succeeds with `executed` = the goal's command. A goal with
rotation_deg == 99 runs for 30 s unless canceled (it then prints 'canceled <rotation_deg>'), so
that a test can cancel it. Goals run in the threads of a MultiThreadedExecutor.
"""

import argparse
import signal
import sys
import threading
import time

from curiosity_msgs.action import ExecuteMotion
import rclpy
from rclpy.action import ActionServer
from rclpy.action import CancelResponse
from rclpy.action import GoalResponse
from rclpy.callback_groups import ReentrantCallbackGroup
from rclpy.executors import MultiThreadedExecutor
from rclpy.signals import SignalHandlerOptions

LONG_GOAL_DEG = 99.0
LONG_GOAL_S = 30.0
FEEDBACK_PERIOD_S = 0.1


def main(argv=None):
    """Serve until SIGTERM/SIGINT."""
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument('--action', default='/ros2cli_test/execute_motion')
    parser.add_argument('--name', default='ros2cli_test_action_server')
    args = parser.parse_args(argv)

    stop = threading.Event()
    for signum in (signal.SIGINT, signal.SIGTERM):
        signal.signal(signum, lambda number, frame: stop.set())
    rclpy.init(args=[], signal_handler_options=SignalHandlerOptions.NO)
    node = rclpy.create_node(args.name)

    def accept_goal(goal):
        inside = -180.0 <= goal.command.rotation_deg <= 180.0
        return GoalResponse.ACCEPT if inside else GoalResponse.REJECT

    def execute(goal_handle):
        command = goal_handle.request.command
        result = ExecuteMotion.Result()
        if command.rotation_deg == LONG_GOAL_DEG:
            end = time.monotonic() + LONG_GOAL_S
            while time.monotonic() < end and not stop.is_set():
                if goal_handle.is_cancel_requested:
                    goal_handle.canceled()
                    print(f'canceled {command.rotation_deg:g}', flush=True)
                    result.error_code = ExecuteMotion.Result.ERROR_CANCELED
                    result.error_msg = 'canceled by the client'
                    return result
                time.sleep(0.05)
        for phase in (ExecuteMotion.Feedback.PHASE_TURNING, ExecuteMotion.Feedback.PHASE_DRIVING,
                      ExecuteMotion.Feedback.PHASE_CAPTURING):
            if stop.is_set():
                break
            feedback = ExecuteMotion.Feedback(phase=phase, phase_fraction=1.0)
            feedback.rotated_deg = command.rotation_deg
            if phase != ExecuteMotion.Feedback.PHASE_TURNING:
                feedback.driven_mm = command.distance_mm
            goal_handle.publish_feedback(feedback)
            time.sleep(FEEDBACK_PERIOD_S)
        if stop.is_set():
            goal_handle.abort()
            result.error_code = ExecuteMotion.Result.ERROR_ROBOT
            result.error_msg = 'the server is stopping'
            return result
        goal_handle.succeed()
        result.error_code = ExecuteMotion.Result.ERROR_NONE
        result.executed = command
        # A camera frame, as the bridge's result carries (230,400 bytes).
        result.frame.height, result.frame.width, result.frame.encoding = 240, 320, 'rgb8'
        result.frame.step = 960
        result.frame.data = bytes(240 * 960)
        return result

    server = ActionServer(node, ExecuteMotion, args.action, execute_callback=execute,
                          goal_callback=accept_goal,
                          cancel_callback=lambda request: CancelResponse.ACCEPT,
                          callback_group=ReentrantCallbackGroup())
    executor = MultiThreadedExecutor(num_threads=4)
    executor.add_node(node)
    print('ready', flush=True)
    while not stop.is_set():
        executor.spin_once(timeout_sec=0.05)
    executor.shutdown(timeout_sec=2.0)
    server.destroy()
    node.destroy_node()
    rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
