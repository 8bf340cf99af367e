# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The simulated arena: layout, world state, pinhole camera; plain Python, no rclpy."""
