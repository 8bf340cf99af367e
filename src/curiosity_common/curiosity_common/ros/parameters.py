# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The ranges of parameter descriptors, as every node declares them."""

from rcl_interfaces.msg import FloatingPointRange, IntegerRange


def float_range(low, high):
    """Return the floating_point_range of a ParameterDescriptor: [low, high]."""
    return [FloatingPointRange(from_value=float(low), to_value=float(high))]


def int_range(low, high):
    """Return the integer_range of a ParameterDescriptor: [low, high], step 1."""
    return [IntegerRange(from_value=int(low), to_value=int(high), step=1)]
