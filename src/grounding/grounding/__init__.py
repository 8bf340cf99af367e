# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Words-as-Classifiers over the categories the curiosity loop discovers."""
