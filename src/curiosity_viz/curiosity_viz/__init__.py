# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Something to look at while a run goes on: annotated frames and a Foxglove live view."""
