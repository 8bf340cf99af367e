# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The report of a run, made from its bag alone: reading, metrics, figures and the Markdown page.

Pure Python (curiosity_bag's RunBag over rosbags, numpy, scikit-learn, matplotlib with the Agg
back-end): no rclpy, so an old bag can be reported on any machine that has the package.
"""
