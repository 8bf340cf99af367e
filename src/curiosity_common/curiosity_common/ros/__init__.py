# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The rclpy side of what the nodes share: QoS profiles, the node main(), the ActionClient."""
