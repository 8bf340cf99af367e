# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The outcome of a turn: curiosity_msgs/msg/Turn's STATUS_ constants, for code without rclpy.

Pure modules (the agent's resume, the run report) read turns from bags without the generated
message classes; a test checks these values against Turn.msg.
"""

STATUS_OK = 0
STATUS_MOTION_FAILED = 1
STATUS_MOTION_TIMEOUT = 2
STATUS_PERCEPTION_FAILED = 3
STATUS_PERCEPTION_TIMEOUT = 4
STATUS_INVALID_OBSERVATION = 5
