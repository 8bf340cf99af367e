# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""QoS profiles of the curiosity topics, shared by their publishers and subscribers."""

from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

# Subscribers of the run's record: reliable, a deep queue so a slow one loses none (volatile:
# a late subscriber gets what the transient-local publishers below still hold).
TURN_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                      history=HistoryPolicy.KEEP_LAST)
# The latest value is kept for late joiners: an interest-tree snapshot (a recorder or wac
# started later), the lexicon, the evaluation.
LATCHED_QOS = QoSProfile(depth=1, reliability=ReliabilityPolicy.RELIABLE,
                         durability=DurabilityPolicy.TRANSIENT_LOCAL,
                         history=HistoryPolicy.KEEP_LAST)
TREE_QOS = LATCHED_QOS
# What the live node publishes with: the same, but transient local with a deep history, so a
# recorder whose subscription matches a moment after the loop started (discovery is not
# instant, and the loop does not wait for it) still gets every turn and snapshot. Volatile
# subscribers (TURN_QOS, TREE_QOS) match these publishers too.
TURN_PUBLISHER_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                                durability=DurabilityPolicy.TRANSIENT_LOCAL,
                                history=HistoryPolicy.KEEP_LAST)
TREE_PUBLISHER_QOS = QoSProfile(depth=1000, reliability=ReliabilityPolicy.RELIABLE,
                                durability=DurabilityPolicy.TRANSIENT_LOCAL,
                                history=HistoryPolicy.KEEP_LAST)
# A turn's observation and captured frame (/curiosity/observation, /curiosity/frame), one each
# per turn, for the recorder: reliable and kept for a late match as above (100 frames of
# 320x240 rgb8 are 23 MB of history).
TURN_DATA_QOS = QoSProfile(depth=100, reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL,
                           history=HistoryPolicy.KEEP_LAST)
# The run's identity (/curiosity/run_info): published once at start and latched, so a recorder
# started before or after the first turn gets it.
RUN_INFO_QOS = LATCHED_QOS
# The bridge's arena (/cozmo/arena: the layout and its chance level): published once at start-up
# and latched, as the run's identity is.
ARENA_QOS = LATCHED_QOS
