# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Perception: the salient object of a camera frame, embedded as a sensory vector."""
