# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
What a robot back-end offers the bridge: the simulated arena and the Anki SDK both implement it.

A back-end moves the robot (turn, drive: each may report progress and stops early when asked),
captures a frame, reports its pose and recentres. Methods are called from one motion at a time;
``stream_frame`` may be called from another thread between motions. ``begin_motion`` names the
motion that follows (its turn index), so that a simulator can draw its randomness from it.
"""

from dataclasses import dataclass

import numpy as np


class BackendError(RuntimeError):
    """The robot failed: connection lost, motion refused, camera silent."""


class CubeNotFoundError(BackendError):
    """Recentring on the cube was asked but the cube (the docking marker) was not seen."""


@dataclass(frozen=True)
class Capture:
    """A camera frame with the pose it was taken at; ground truth only in the simulator."""

    rgb: np.ndarray             # H x W x 3 uint8
    pose: object                # sim.pose.Pose: the robot's pose (true pose in the simulator)
    in_view: tuple = None       # tuple of sim.camera.ObjectInView, or None off the simulator
    index: int = 0              # frame counter of the back-end


class Backend:
    """The interface; each method documents what the bridge relies on."""

    name = 'abstract'

    def pose(self):
        """Return the current Pose."""
        raise NotImplementedError

    def begin_motion(self, key):
        """Say which motion comes next (key: a tuple of ints); a robot ignores it."""

    def place(self, pose):
        """Put the robot at pose; a robot that cannot be placed raises BackendError."""
        raise BackendError(f'the {self.name} back-end cannot place the robot (only the '
                           'simulator can); recentre it instead')

    def check_drive(self, distance_mm):
        """Return why driving distance_mm from here is impossible, or None."""
        return None

    def turn(self, angle_deg, progress=None, stop=None):
        """Turn in place by angle_deg; return the rotation done, degrees (drift included)."""
        raise NotImplementedError

    def drive(self, distance_mm, progress=None, stop=None):
        """Drive straight by distance_mm; return the distance done, millimetres."""
        raise NotImplementedError

    def capture(self):
        """Return a Capture taken now (after a motion: once the robot stands still)."""
        raise NotImplementedError

    def stream_frame(self):
        """Return the latest Capture for the live stream, or None when none is ready."""
        raise NotImplementedError

    def recentre(self, use_cube, progress=None, stop=None):
        """Bring the robot back to the centre facing 0 deg; return (pose_before, pose_after)."""
        raise NotImplementedError

    def close(self):
        """Release the robot."""
