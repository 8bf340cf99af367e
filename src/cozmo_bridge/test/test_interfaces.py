# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The motion module's constants are the action's: the node copies them without mapping."""

from cozmo_bridge import motion
from curiosity_msgs.action import ExecuteMotion


def test_phases_and_error_codes_match_the_action():
    feedback, result = ExecuteMotion.Feedback, ExecuteMotion.Result
    assert (motion.PHASE_TURNING, motion.PHASE_DRIVING, motion.PHASE_CAPTURING,
            motion.PHASE_RETURNING) == (feedback.PHASE_TURNING, feedback.PHASE_DRIVING,
                                        feedback.PHASE_CAPTURING, feedback.PHASE_RETURNING)
    assert (motion.ERROR_NONE, motion.ERROR_OUT_OF_BOUNDS, motion.ERROR_TIMEOUT,
            motion.ERROR_CANCELED, motion.ERROR_ROBOT) == (
        result.ERROR_NONE, result.ERROR_OUT_OF_BOUNDS, result.ERROR_TIMEOUT,
        result.ERROR_CANCELED, result.ERROR_ROBOT)
