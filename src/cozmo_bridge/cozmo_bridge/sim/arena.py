# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The simulated world's state: where the robot truly is, and how its motions go wrong.

Every turn lands within +-turn_drift_deg of its goal (uniform; Cozmo's turn_in_place has a 2 deg
tolerance), every drive within +-drive_noise_mm. The bridge returns to the centre by reversing
the *commanded* motion, as the robot knows no better, so the errors accumulate as a random walk
until a recentre puts the robot back at the centre facing 0 deg. Each motion draws its errors
from a generator of its own, seeded from the run's seed and the motion's key (its turn index):
a motion's errors do not depend on the motions before it, so a turn made again after a crash
(or by a resumed run) goes wrong exactly as it did, or would have, the first time.
"""

import math

import numpy as np

from .pose import Pose, wrap_deg


class SimArena:
    """The robot's true pose and its motion errors on a layout's floor."""

    def __init__(self, layout, seed=0):
        self.layout, self.seed = layout, int(seed)
        self.begin_motion((1, 0))
        self.pose = Pose()

    def begin_motion(self, key):
        """Draw the next motion's errors from (seed, key): key is a tuple of ints."""
        self._rng = np.random.default_rng([self.seed, 0xD21F7, *key])

    def turn_drift(self):
        """Draw the error of the next turn, degrees."""
        drift = self.layout.robot.turn_drift_deg
        return float(self._rng.uniform(-drift, drift)) if drift > 0 else 0.0

    def drive_error(self):
        """Draw the error of the next straight drive, millimetres."""
        noise = self.layout.robot.drive_noise_mm
        return float(self._rng.uniform(-noise, noise)) if noise > 0 else 0.0

    def rotate(self, angle_deg):
        """Apply a rotation exactly (errors are drawn by the caller)."""
        self.pose = self.pose.turned(angle_deg)

    def translate(self, distance_mm):
        """Apply a straight drive exactly."""
        self.pose = self.pose.driven(distance_mm)

    def _floor(self):
        """Half the floor's sides that the robot's centre can reach (its radius off the walls)."""
        margin = self.layout.robot.radius_mm
        return (self.layout.arena.size_mm[0] / 2 - margin,
                self.layout.arena.size_mm[1] / 2 - margin)

    def check_drive(self, distance_mm):
        """Return why a straight drive of distance_mm would leave the arena, or None."""
        end = self.pose.driven(distance_mm)
        half_x, half_y = self._floor()
        if abs(end.x_mm) > half_x or abs(end.y_mm) > half_y:
            return (f'driving {distance_mm:.0f} mm from ({self.pose.x_mm:.0f}, '
                    f'{self.pose.y_mm:.0f}) mm at {self.pose.heading_deg:.1f} deg would leave the '
                    f'arena (ends at ({end.x_mm:.0f}, {end.y_mm:.0f}) mm)')
        return None

    def check_pose(self, pose):
        """Return why the robot cannot stand at pose, or None."""
        values = (pose.x_mm, pose.y_mm, pose.heading_deg)
        if not all(math.isfinite(v) for v in values):
            return f'the pose {values} is not finite'
        half_x, half_y = self._floor()
        if abs(pose.x_mm) > half_x or abs(pose.y_mm) > half_y:
            return (f'({pose.x_mm:g}, {pose.y_mm:g}) mm is outside the arena floor the robot '
                    f'can stand on (|x| <= {half_x:g}, |y| <= {half_y:g} mm)')
        return None

    def place(self, pose):
        """Put the robot at pose (checked with check_pose first); the heading is wrapped."""
        self.pose = Pose(float(pose.x_mm), float(pose.y_mm), wrap_deg(float(pose.heading_deg)))

    def recentre(self):
        """Put the robot back at the centre facing 0 deg; return (pose_before, pose_after)."""
        before, self.pose = self.pose, Pose()
        return before, self.pose

    def distance_from_centre(self):
        """Return how far the robot stands from the centre, millimetres."""
        return math.hypot(self.pose.x_mm, self.pose.y_mm)
