# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The motor space of the paper: a rotation, then a straight travel.

Every turn the robot turns by rotation_deg in [-180, 180] and drives distance_mm in [-80, 80]
(the paper's bounds); the bridge, the curiosity agent and the report take their defaults here.
"""

AXIS_NAMES = ('rotation_deg', 'distance_mm')
ROTATION_BOUNDS_DEG = (-180.0, 180.0)
DISTANCE_BOUNDS_MM = (-80.0, 80.0)
MOTOR_BOUNDS = (ROTATION_BOUNDS_DEG, DISTANCE_BOUNDS_MM)
MOTOR_LOW = (ROTATION_BOUNDS_DEG[0], DISTANCE_BOUNDS_MM[0])
MOTOR_HIGH = (ROTATION_BOUNDS_DEG[1], DISTANCE_BOUNDS_MM[1])
