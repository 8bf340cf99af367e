# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A ros2 command for a venv that has rclpy from PyPI but no ros2cli."""
