# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The commands of `ros2`: one module per command (topic_* / bag_* hold the bigger verbs)."""
