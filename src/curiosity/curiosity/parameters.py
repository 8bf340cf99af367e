# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The agent's parameters, shared by the live and the replay node: declared once, read once."""

from curiosity_common.motor import DISTANCE_BOUNDS_MM, ROTATION_BOUNDS_DEG
from curiosity_common.ros.parameters import float_range, int_range
from curiosity_core.competence import COMPETENCES
from curiosity_core.config import AgentConfig
from curiosity_core.presets import preset_config, PRESET_NAMES
from curiosity_core.split_rules import SPLIT_RULES
from rcl_interfaces.msg import ParameterDescriptor


def agent_specs():
    """Return [(name, default, description, descriptor extras)] of the agent's parameters."""
    defaults = AgentConfig()
    return [
        ('preset', 'experiment2', 'experiment preset of the paper (competence, split rule): '
         + ', '.join(PRESET_NAMES), {}),
        ('seed', 0, 'the one seed every random choice of the run flows from',
         {'integer_range': int_range(0, 2**31 - 1)}),
        ('rotation_bounds_deg', list(ROTATION_BOUNDS_DEG), 'motor bounds of the rotation, '
         '[min, max] degrees', {}),
        ('distance_bounds_mm', list(DISTANCE_BOUNDS_MM), 'motor bounds of the straight '
         'travel, [min, max] millimetres', {}),
        ('max_points_per_region', defaults.max_points_per_region,
         'a region holding this many points splits when the next one arrives',
         {'integer_range': int_range(2, 100000)}),
        ('max_depth', defaults.max_depth, 'regions at this depth never split',
         {'integer_range': int_range(0, 64)}),
        ('epsilon', defaults.epsilon, 'probability of sampling a random region at each turn',
         {'floating_point_range': float_range(0.0, 1.0)}),
        ('progress_window', defaults.progress_window,
         "number of latest competences a region's learning progress is taken over "
         '(< max_points_per_region)', {'integer_range': int_range(2, 100000)}),
        ('split_rule', '', "split rule, one of {}; '' = the preset's".format(
            ', '.join(SPLIT_RULES)), {}),
        ('competence', '', "competence, one of {}; '' = the preset's".format(
            ', '.join(COMPETENCES)), {}),
        ('k', defaults.k, 'LWLR: number of nearest motor commands',
         {'integer_range': int_range(1, 1000)}),
        ('sigma', defaults.sigma, 'LWLR: Gaussian kernel width, in motor units',
         {'floating_point_range': float_range(1e-6, 1e6)}),
        ('sensory_dim', -1, "sensory vector length; 0 = the first observation's; -1 = the "
         "preset's", {'integer_range': int_range(-1, 100000)}),
    ]


def declare(node, specs):
    """Declare read-only parameters on node; return {name: value}."""
    for name, default, description, extra in specs:
        node.declare_parameter(name, default, ParameterDescriptor(
            description=description, read_only=True, **extra))
    return {name: node.get_parameter(name).value for name, *_ in specs}


def agent_config(p):
    """Return the AgentConfig of the parameter values p; ValueError naming a bad one."""
    overrides = {}
    for name in ('max_points_per_region', 'max_depth', 'epsilon', 'progress_window', 'k',
                 'sigma'):
        overrides[name] = p[name]
    for name in ('split_rule', 'competence'):
        if p[name]:
            overrides[name] = p[name]
    if p['sensory_dim'] >= 0:
        overrides['sensory_dim'] = p['sensory_dim']
    bounds = []
    for name in ('rotation_bounds_deg', 'distance_bounds_mm'):
        pair = list(p[name])
        if len(pair) != 2 or not pair[0] < pair[1]:
            raise ValueError(f"parameter '{name}' is {pair}; expected [min, max], min < max")
        bounds.append(pair)
    overrides['motor_low'] = (float(bounds[0][0]), float(bounds[1][0]))
    overrides['motor_high'] = (float(bounds[0][1]), float(bounds[1][1]))
    return preset_config(p['preset'], **overrides)
