# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""QoS profiles of the curiosity topics, shared by their publishers and subscribers."""

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# Turns are the run's record: reliable, and a deep queue so a slow subscriber loses none.
TURN_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST)
# The latest interest-tree snapshot is kept for late joiners (a recorder or wac started later).
TREE_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      history=HistoryPolicy.KEEP_LAST)
