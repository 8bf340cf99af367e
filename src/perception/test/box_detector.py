# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""A detector for the option tests: it always isolates the box it was given, or nothing."""

from perception.detection import from_box


class BoxDetector:
    """Always isolates ``box`` (x, y, width, height), or nothing when it is None."""

    name = 'box'

    def __init__(self, box):
        self.box = box

    def detect(self, frame):
        if self.box is None:
            return None
        x, y, w, h = self.box
        return from_box(frame, x, y, x + w, y + h, 1.0)
