# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The bridge's executor: one thread for instant motions, threads for motions that take time."""

from types import SimpleNamespace

from cozmo_bridge.node import executor_for
import rclpy
from rclpy.executors import MultiThreadedExecutor


def test_threads_only_where_a_motion_takes_time(monkeypatch):
    monkeypatch.delenv('CURIOSITY_EXECUTOR', raising=False)
    rclpy.init()
    try:
        instant, timed = SimpleNamespace(motions_are_instant=True), SimpleNamespace(
            motions_are_instant=False)
        executor = executor_for(instant)
        assert type(executor).__name__ == 'EventsExecutor'
        executor.shutdown()
        # A real robot or the simulator at time_scale > 0: cancel requests arrive mid-motion.
        assert isinstance(executor_for(timed), MultiThreadedExecutor)
        # CURIOSITY_EXECUTOR=rclpy: rclpy's executors, as before the events executor.
        monkeypatch.setenv('CURIOSITY_EXECUTOR', 'rclpy')
        assert isinstance(executor_for(instant), MultiThreadedExecutor)
    finally:
        rclpy.try_shutdown()
