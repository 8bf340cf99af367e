# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The robot's pose on the arena floor: origin at the centre, x at heading 0, y to its left."""

from dataclasses import dataclass
import math


def wrap_deg(angle):
    """Wrap an angle to (-180, 180] degrees."""
    wrapped = math.fmod(angle, 360.0)
    if wrapped <= -180.0:
        wrapped += 360.0
    elif wrapped > 180.0:
        wrapped -= 360.0
    return wrapped


@dataclass(frozen=True)
class Pose:
    """Position in millimetres and heading in degrees, counter-clockwise from the x axis."""

    x_mm: float = 0.0
    y_mm: float = 0.0
    heading_deg: float = 0.0

    def turned(self, angle_deg):
        """Return the pose after turning in place by angle_deg."""
        return Pose(self.x_mm, self.y_mm, wrap_deg(self.heading_deg + angle_deg))

    def driven(self, distance_mm):
        """Return the pose after driving straight by distance_mm along the heading."""
        heading = math.radians(self.heading_deg)
        return Pose(self.x_mm + distance_mm * math.cos(heading),
                    self.y_mm + distance_mm * math.sin(heading), self.heading_deg)
