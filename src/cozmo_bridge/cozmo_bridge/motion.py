# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
One action/perception turn of the robot: rotate, drive, capture, return to the centre.

The same sequence runs on every back-end. Phases and error codes carry the values of
curiosity_msgs/action/ExecuteMotion (checked by the node's tests), so the node only copies them.
A cancel or a time-out stops the current phase; what was done is undone so that the next turn
starts from the centre again, as the curiosity loop assumes.
"""

from dataclasses import dataclass
import math
import time

from curiosity_common.motor import DISTANCE_BOUNDS_MM, ROTATION_BOUNDS_DEG

from .backend import BackendError

PHASE_TURNING, PHASE_DRIVING, PHASE_CAPTURING, PHASE_RETURNING = 1, 2, 3, 4
ERROR_NONE, ERROR_OUT_OF_BOUNDS, ERROR_TIMEOUT, ERROR_CANCELED, ERROR_ROBOT = 0, 1, 2, 3, 4


def exact(value):
    """Format a number in the fewest digits that read back as it (200.0 -> '200')."""
    text = repr(float(value))
    return text[:-2] if text.endswith('.0') else text


@dataclass(frozen=True)
class MotorBounds:
    """The motor space of the paper: rotation in [-180, 180] deg, travel in [-80, 80] mm."""

    rotation_deg: tuple = ROTATION_BOUNDS_DEG
    distance_mm: tuple = DISTANCE_BOUNDS_MM

    def check(self, rotation_deg, distance_mm):
        """Return why (rotation_deg, distance_mm) is not a valid motor goal, or None."""
        for name, value, (low, high), unit in (
                ('rotation_deg', rotation_deg, self.rotation_deg, 'deg'),
                ('distance_mm', distance_mm, self.distance_mm, 'mm')):
            if not math.isfinite(value):
                return f'{name} is {value}, not a finite number'
            if not low <= value <= high:
                # Every digit: 180.0001 must not read as 180, a value inside the bounds.
                return (f'{name} {exact(value)} {unit} is outside '
                        f'[{exact(low)}, {exact(high)}] {unit}')
        return None


@dataclass(frozen=True)
class MotionOutcome:
    """What execute_motion did; capture is None unless error_code is ERROR_NONE."""

    error_code: int
    error_msg: str
    capture: object             # backend.Capture or None
    capture_pose: object        # Pose when the frame was taken (or when the motion stopped)
    final_pose: object          # Pose at the end
    rotated_deg: float          # rotation done, drift included
    driven_mm: float            # distance done
    elapsed_s: float
    recentred: bool = False     # a scheduled recentre ran at the end


class RecentreSchedule:
    """
    Recentre after every n-th turn (the paper: every 5th); n = 0 never.

    A turn of a run (its index known) recentres after indices n-1, 2n-1, ... when it completed,
    whatever came before it, so a turn made again after a crash recentres as it did the first
    time; goals without an index count the completed ones since the last recentre.
    """

    def __init__(self, every_n_turns):
        self.every_n_turns = int(every_n_turns)
        self.turns_since = 0

    def turn_done(self, turn_index=None):
        """Count a completed turn; return True when a recentre is due now."""
        self.turns_since += 1
        if self.every_n_turns <= 0:
            return False
        if turn_index is not None:
            return (turn_index + 1) % self.every_n_turns == 0
        return self.turns_since >= self.every_n_turns

    def reset(self):
        """Start counting again: a recentre happened."""
        self.turns_since = 0


class _Stop(Exception):
    def __init__(self, code, message):
        super().__init__(message)
        self.code, self.message = code, message


def execute_motion(backend, rotation_deg, distance_mm, return_to_centre=True, *,
                   bounds=MotorBounds(), feedback=None, cancelled=None, time_allowance_s=0.0,
                   schedule=None, turn_index=None, key=None, clock=time.monotonic):
    """
    Run one motion on backend and return a MotionOutcome (never raises for robot failures).

    feedback(phase, rotated_deg, driven_mm, phase_fraction) is called at each phase's start and
    end and as the back-end reports progress; cancelled() is polled between and within phases;
    time_allowance_s > 0 bounds the turn, drive and capture. A scheduled recentre (schedule) runs
    after the return, within PHASE_RETURNING. key (default (0, turn_index), or (1, 0) without
    one) names the motion to the back-end's randomness (Backend.begin_motion).
    """
    start = clock()
    deadline = start + time_allowance_s if time_allowance_s > 0 else math.inf
    # rotated/driven: done (drift included); turn_fraction: share of the commanded turn done.
    state = {'rotated': 0.0, 'driven': 0.0, 'turn_fraction': 0.0}

    def report(phase, fraction):
        if feedback is not None:
            feedback(phase, state['rotated'], state['driven'], fraction)

    def stop_now():
        return (cancelled is not None and cancelled()) or clock() > deadline

    def check_stop():
        if cancelled is not None and cancelled():
            raise _Stop(ERROR_CANCELED, 'the client cancelled the motion')
        if clock() > deadline:
            raise _Stop(ERROR_TIMEOUT, f'time allowance of {time_allowance_s:g} s exceeded')

    def outcome(code, message, capture=None, capture_pose=None, recentred=False):
        final = backend.pose()
        return MotionOutcome(code, message, capture, capture_pose or final, final,
                             state['rotated'], state['driven'], clock() - start, recentred)

    reason = bounds.check(rotation_deg, distance_mm)
    if reason is not None:
        return outcome(ERROR_OUT_OF_BOUNDS, reason)
    if key is None:
        key = (1, 0) if turn_index is None else (0, turn_index)
    capture = None
    try:
        backend.begin_motion(key)
        try:
            check_stop()
            report(PHASE_TURNING, 0.0)

            def turning(fraction):
                state['turn_fraction'] = fraction
                state['rotated'] = fraction * rotation_deg
                report(PHASE_TURNING, fraction)

            state['rotated'] = backend.turn(rotation_deg, turning, stop_now)
            check_stop()
            state['turn_fraction'] = 1.0
            report(PHASE_DRIVING, 0.0)
            reason = backend.check_drive(distance_mm)
            if reason is not None:
                raise _Stop(ERROR_OUT_OF_BOUNDS, reason)

            def driving(fraction):
                state['driven'] = fraction * distance_mm
                report(PHASE_DRIVING, fraction)

            state['driven'] = backend.drive(distance_mm, driving, stop_now)
            check_stop()
            report(PHASE_CAPTURING, 0.0)
            capture = backend.capture()
            report(PHASE_CAPTURING, 1.0)
        except _Stop as stop:
            # Undo what was done: the next turn must start from the centre.
            if return_to_centre:
                _return(backend, state, rotation_deg, report)
            return outcome(stop.code, stop.message)
        recentred = False
        if return_to_centre:
            _return(backend, state, rotation_deg, report)
            if schedule is not None and schedule.turn_done(turn_index):
                backend.recentre(use_cube=True)
                schedule.reset()
                recentred = True
            report(PHASE_RETURNING, 1.0)
        return outcome(ERROR_NONE, '', capture, capture.pose, recentred)
    except BackendError as error:
        return outcome(ERROR_ROBOT, f'{backend.name} back-end: {error}')


def _return(backend, state, rotation_deg, report):
    """Drive back what was driven, then turn back the commanded rotation (not its drift)."""
    report(PHASE_RETURNING, 0.0)
    if state['driven']:
        backend.drive(-state['driven'])
    if state['turn_fraction'] and rotation_deg:
        # The robot does not know its drift: it reverses what it was asked to do (or the part
        # of it done before a stop), so the drift accumulates until a recentre.
        backend.turn(-state['turn_fraction'] * rotation_deg)
