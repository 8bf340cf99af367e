# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
rclpy's ActionClient, safe to use from a thread other than the one spinning its executor.

rclpy 7.1 (the PyPI wheels here) sends a goal, result or cancel request and only then records
its sequence number. A response that the executor takes in between is dropped with "Ignoring
unexpected goal response", and the request's future never completes (ros2/rclpy#1123, fixed
upstream by #1308). The curiosity node sends from its turn-loop thread against a bridge that
answers in about a millisecond: 5 goals in 3,600 simulated turns waited out service_timeout_s
and were sent again, an extra motion that also broke same-seed reproducibility. Here each send
and its record happen under one lock, which the executor takes before it handles a response.
"""

import threading

from rclpy.action import ActionClient as _RclpyActionClient


class ActionClient(_RclpyActionClient):
    """An rclpy ActionClient whose requests cannot race their responses."""

    def __init__(self, *args, **kwargs):
        self._requests_lock = threading.Lock()
        super().__init__(*args, **kwargs)

    def send_goal_async(self, *args, **kwargs):
        """Send a goal; see rclpy.action.ActionClient.send_goal_async."""
        with self._requests_lock:
            return super().send_goal_async(*args, **kwargs)

    def _get_result_async(self, *args, **kwargs):
        with self._requests_lock:
            return super()._get_result_async(*args, **kwargs)

    def _cancel_goal_async(self, *args, **kwargs):
        with self._requests_lock:
            return super()._cancel_goal_async(*args, **kwargs)

    async def execute(self, taken_data):
        """Handle taken responses once any request being sent has been recorded."""
        with self._requests_lock:
            pass
        return await super().execute(taken_data)
