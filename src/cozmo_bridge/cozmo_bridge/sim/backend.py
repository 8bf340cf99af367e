# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The simulator as a bridge back-end: SimArena for the motion, Renderer for the frames.

With time_scale 0 (the default) motions are instant; with 1 they take as long as on the robot
(turn_speed_dps, drive_speed_mmps of the layout), in steps that report progress and can be
stopped, which is how cancel and time-outs are exercised without a robot.

A motion's randomness (its errors, its frame's noise) comes from the seed and the key that
begin_motion gave: (0, turn index) for a turn of a run, (1, n) for the n-th goal without one.
"""

import threading
import time

from .arena import SimArena
from .camera import Renderer
from ..backend import Backend, BackendError, Capture

STREAM_KEY, CAPTURE_KEY = 1, 2      # noise streams: live frames and captures never share noise
STEP_S = 0.02                       # real-time motions advance in steps of this length


class SimBackend(Backend):
    """A simulated Cozmo in the layout's arena."""

    name = 'sim'

    def __init__(self, layout, seed=0, time_scale=0.0, noise=True, base_dir=None):
        self.layout, self.time_scale = layout, float(time_scale)
        self.arena = SimArena(layout, seed)
        self.renderer = Renderer(layout, seed, base_dir=base_dir, noise=noise)
        self._lock = threading.Lock()           # the stream thread reads the pose
        self._motion_key = (1, 0)
        self._streamed = 0

    def pose(self):
        """Return the robot's true pose."""
        with self._lock:
            return self.arena.pose

    def begin_motion(self, key):
        """Draw the next motion's errors and its capture's noise from (seed, key)."""
        with self._lock:
            self._motion_key = tuple(int(k) for k in key)
            self.arena.begin_motion(self._motion_key)

    def place(self, pose):
        """Put the robot at pose; BackendError when it cannot stand there."""
        with self._lock:
            problem = self.arena.check_pose(pose)
            if problem is not None:
                raise BackendError(problem)
            self.arena.place(pose)
            return self.arena.pose

    def check_drive(self, distance_mm):
        """Return why driving distance_mm would leave the arena, or None."""
        with self._lock:
            return self.arena.check_drive(distance_mm)

    def _move(self, total, speed, apply, progress, stop):
        """Apply total in steps at speed (real time scaled); return the amount done."""
        duration = abs(total) / speed * self.time_scale
        steps = max(1, int(round(duration / STEP_S)))
        done = 0.0
        for step in range(1, steps + 1):
            if stop is not None and stop():
                break
            if duration > 0:
                time.sleep(duration / steps)
            target = total * step / steps
            with self._lock:
                apply(target - done)
            done = target
            if progress is not None:
                progress(step / steps)
        return done

    def turn(self, angle_deg, progress=None, stop=None):
        """Turn by angle_deg plus this turn's drift; return the rotation done."""
        with self._lock:
            total = angle_deg + (self.arena.turn_drift() if angle_deg else 0.0)
        return self._move(total, self.layout.robot.turn_speed_dps, self.arena.rotate,
                          progress, stop)

    def drive(self, distance_mm, progress=None, stop=None):
        """Drive by distance_mm plus this drive's error; return the distance done."""
        with self._lock:
            total = distance_mm + (self.arena.drive_error() if distance_mm else 0.0)
        return self._move(total, self.layout.robot.drive_speed_mmps, self.arena.translate,
                          progress, stop)

    def capture(self):
        """Render the frame at the true pose, with the current motion's capture noise."""
        with self._lock:
            pose, key = self.arena.pose, self._motion_key
        frame = self.renderer.render(pose, (CAPTURE_KEY, *key))
        return Capture(frame.rgb, pose, frame.in_view, key[-1])

    def stream_frame(self):
        """Render a live frame at the true pose, from the stream noise stream."""
        with self._lock:
            pose, index = self.arena.pose, self._streamed
            self._streamed += 1
        frame = self.renderer.render(pose, (STREAM_KEY, index))
        return Capture(frame.rgb, pose, frame.in_view, index)

    def recentre(self, use_cube, progress=None, stop=None):
        """Put the robot back at the centre (the cube is always found in the simulator)."""
        if self.time_scale > 0:
            with self._lock:
                pose = self.arena.pose
            # As long as turning and driving back would take.
            time.sleep(self.time_scale * (
                abs(pose.heading_deg) / self.layout.robot.turn_speed_dps
                + self.arena.distance_from_centre() / self.layout.robot.drive_speed_mmps))
        with self._lock:
            before, after = self.arena.recentre()
        if progress is not None:
            progress(1.0)
        return before, after
