# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The robot bridge: the simulated arena (default) or the real Cozmo, over ROS 2."""
