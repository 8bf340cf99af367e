# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
The WAC parameters outside ROS: their ranges, checks, and those an evaluation ran with.

The wac node declares its parameters with these ranges (rclpy enforces them there); the offline
commands (`ros2 run grounding evaluate BAG --set NAME=VALUE`) check values here, with the same
messages naming the parameter. A recorded evaluation (the /grounding/evaluation JSON) carries
every parameter it ran with (its seed, test_fraction and options), so an offline evaluation can
run with the same ones.
"""

from dataclasses import fields

from .grounder import GroundingParameters
from .wac import CALIBRATIONS, check_C_grid, check_choice, CONFIDENCES, NEGATIVES, SELECT_C

NAMES = tuple(f.name for f in fields(GroundingParameters))
# (low, high) of the numeric parameters, both included.
RANGES = {'negative_ratio': (0.1, 50.0), 'min_exemplars': (1, 1000),
          'test_fraction': (0.05, 0.5), 'seed': (0, 2**31 - 1), 'C': (1e-4, 1e4),
          'cv_folds': (2, 20)}
# The string parameters whose value must be one of a list.
CHOICES = {'select_C': SELECT_C, 'negatives': NEGATIVES, 'confidence': CONFIDENCES,
           'calibration': CALIBRATIONS}


def check_value(name, value):
    """Return value as the parameter's type; ValueError naming the parameter when it is bad."""
    if name not in NAMES:
        raise ValueError(f"unknown WAC parameter '{name}'; expected one of {', '.join(NAMES)}")
    default = getattr(GroundingParameters(), name)
    where = f"parameter '{name}'"
    if isinstance(default, bool):
        if not isinstance(value, bool):
            raise ValueError(f'{where} is {value!r}; expected true or false')
        return value
    if isinstance(default, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ValueError(f'{where} is {value!r}; expected an integer')
    elif isinstance(default, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ValueError(f'{where} is {value!r}; expected a number')
        value = float(value)
    elif isinstance(default, tuple):
        if not isinstance(value, (list, tuple)):
            raise ValueError(f'{where} is {value!r}; expected a list of numbers')
        try:
            return tuple(float(c) for c in check_C_grid(value))
        except (TypeError, ValueError) as error:
            raise ValueError(f'{where}: {error}') from None
    else:
        try:
            check_choice(name, value, CHOICES[name])
        except ValueError as error:
            raise ValueError(f'{where}: {error}') from None
        return value
    low, high = RANGES[name]
    if not low <= value <= high:
        raise ValueError(f'{where} is {value!r}; expected a value in [{low}, {high}]')
    return value


def grounding_parameters(values):
    """Return the GroundingParameters of {name: value} (the rest at defaults); ValueError."""
    return GroundingParameters(**{name: check_value(name, value)
                                  for name, value in values.items()})


def from_evaluation(evaluation):
    """
    Return {name: value} of the parameters a recorded evaluation (its JSON, a dict) ran with.

    Only those it names: an evaluation recorded before a parameter existed leaves it out.
    """
    values = {}
    for name in ('seed', 'test_fraction'):
        if name in evaluation:
            values[name] = evaluation[name]
    for name, value in (evaluation.get('options') or {}).items():
        if name in NAMES:
            values[name] = tuple(value) if isinstance(value, list) else value
    return values
