# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The real Cozmo through the Anki SDK (cozmo 1.4.10), made to run on Python 3.11."""
