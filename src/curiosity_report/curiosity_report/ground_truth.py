# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Which GroundTruth message shows each turn's frame: the report's pairing of turns with frames.

A turn pairs with the GroundTruth of its captured frame by frame_index. Where the turns carry
no usable frame index (every index 0, as from a curiosity node that does not fill it), a turn
pairs with the ground truth, received between the previous turn and this one, whose true pose
is that of the turn's capture: heading = the executed rotation, position = the executed
distance along it. The view is a function of the pose, so a frame taken at the same pose shows
the same objects. What a paired frame shows is curiosity_common.ground_truth.object_in_view.
"""

import bisect
import math

# Pose match: degrees of heading plus millimetres / 10 of position.
POSE_TOLERANCE = 5.0
WINDOW_SLACK_S = 0.5


def expected_pose(turn):
    """Return the (x_mm, y_mm, heading_deg) a turn captured its frame at."""
    pose = turn.capture_pose
    if pose is not None and any(abs(v) > 1e-9 for v in pose):
        return pose
    rotation, distance = turn.executed if any(turn.executed) else turn.goal
    heading = math.radians(rotation)
    return (distance * math.cos(heading), distance * math.sin(heading), rotation)


def pose_error(a, b):
    """Return |heading difference| in degrees plus the position difference in mm / 10."""
    dh = abs((a[2] - b[2] + 180.0) % 360.0 - 180.0)
    return dh + math.hypot(a[0] - b[0], a[1] - b[1]) / 10.0


def _by_frame_index(turns, truths):
    indices = [t.frame_index for t in turns]
    if not turns or len(set(indices)) < len(indices) or (len(turns) == 1 and indices[0] == 0):
        return None
    known = {truth.frame_index: truth for truth in truths}
    paired = [known.get(i) for i in indices]
    return paired if sum(p is not None for p in paired) >= len(paired) / 2 else None


def _by_time_and_pose(turns, truths):
    truths = sorted(truths, key=lambda t: t.log_time_s)
    times = [t.log_time_s for t in truths]
    paired, previous = [], -math.inf
    for turn in sorted(turns, key=lambda t: t.log_time_s):
        low = bisect.bisect_left(times, previous - WINDOW_SLACK_S)
        high = bisect.bisect_right(times, turn.log_time_s + WINDOW_SLACK_S)
        want = expected_pose(turn)
        best, error = None, POSE_TOLERANCE
        for truth in truths[low:high]:
            e = pose_error(want, truth.pose)
            if e <= error:
                best, error = truth, e
        paired.append((turn.index, best))
        previous = turn.log_time_s
    found = dict(paired)
    return [found[t.index] for t in turns]


def pair_truths(turns, truths):
    """Return, per turn (same order), its GroundTruth record or None."""
    if not truths:
        return [None] * len(turns)
    return _by_frame_index(turns, truths) or _by_time_and_pose(turns, truths)
