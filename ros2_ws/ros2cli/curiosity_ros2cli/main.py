# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Entry point of the `ros2` command (placeholder until the verbs land)."""

import sys


def main(argv=None):
    """Run the ros2 command line."""
    print('ros2: not implemented yet', file=sys.stderr)
    return 2
