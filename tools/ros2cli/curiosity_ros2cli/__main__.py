# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""`python -m curiosity_ros2cli`: the same as the `ros2` command."""

import sys

from curiosity_ros2cli.main import main

sys.exit(main())
