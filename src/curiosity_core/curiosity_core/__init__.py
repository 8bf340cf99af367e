# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Intelligent Adaptive Curiosity: the interest tree, the sensorimotor model and their loop."""
