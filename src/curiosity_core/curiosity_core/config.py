# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The parameters of one curiosity agent, checked once with errors that name the parameter."""

from dataclasses import dataclass, field
import math

from curiosity_common.motor import AXIS_NAMES, MOTOR_HIGH, MOTOR_LOW
from curiosity_core.competence import COMPETENCES
from curiosity_core.sampling import SAMPLING_MODES
from curiosity_core.split_rules import SPLIT_RULES


@dataclass(frozen=True)
class AgentConfig:
    """Everything that fixes an agent's behaviour, but the seed."""

    motor_low: tuple = MOTOR_LOW
    motor_high: tuple = MOTOR_HIGH
    axis_names: tuple = AXIS_NAMES
    max_points_per_region: int = 30
    max_depth: int = 20
    progress_window: int = 10
    split_rule: str = 'best_interest'
    sampling: str = 'epsilon_greedy'
    epsilon: float = 0.1
    competence: str = 'cosine'
    dist_min: float = 0.0
    dist_max: float = 10.0
    power: float = 1.0
    k: int = 10
    sigma: float = 20.0
    sensory_dim: int = 0                  # 0: adopt the length of the first observation
    sensory_bounds: tuple = field(default=(-1.0, 1.0))

    def __post_init__(self):
        """Refuse inconsistent values, naming the parameter."""
        def fail(name, value, expected):
            raise ValueError(f"parameter '{name}' is {value!r}; expected {expected}")

        if len(self.motor_low) != len(self.motor_high) or not self.motor_low:
            fail('motor bounds', (self.motor_low, self.motor_high), 'as many lows as highs')
        if len(self.axis_names) != len(self.motor_low):
            fail('axis_names', self.axis_names, f'{len(self.motor_low)} names')
        for name, low, high in zip(self.axis_names, self.motor_low, self.motor_high):
            if not (math.isfinite(low) and math.isfinite(high) and low < high):
                fail(f'{name} bounds', [low, high], 'finite [min, max] with min < max')
        if self.split_rule not in SPLIT_RULES:
            fail('split_rule', self.split_rule, f'one of {tuple(SPLIT_RULES)}')
        if self.sampling not in SAMPLING_MODES:
            fail('sampling', self.sampling, f'one of {SAMPLING_MODES}')
        if self.competence not in COMPETENCES:
            fail('competence', self.competence, f'one of {COMPETENCES}')
        if not 2 <= self.max_points_per_region:
            fail('max_points_per_region', self.max_points_per_region, 'at least 2')
        if not 0 <= self.max_depth:
            fail('max_depth', self.max_depth, 'at least 0')
        if not 2 <= self.progress_window < self.max_points_per_region:
            # Explauto refuses a window >= the region size: an old outlier would then weigh in
            # every child's progress forever.
            fail('progress_window', self.progress_window,
                 f'2 <= window < max_points_per_region ({self.max_points_per_region})')
        if not 0.0 <= self.epsilon <= 1.0:
            fail('epsilon', self.epsilon, 'in [0, 1]')
        if not 0.0 <= self.dist_min <= self.dist_max:
            fail('dist_min/dist_max', (self.dist_min, self.dist_max), '0 <= dist_min <= dist_max')
        if not 1 <= self.k:
            fail('k', self.k, 'at least 1')
        if not (self.sigma > 0 and math.isfinite(self.sigma)):
            fail('sigma', self.sigma, 'a finite value > 0')
        if not 0 <= self.sensory_dim:
            fail('sensory_dim', self.sensory_dim, '0 (from the first observation) or more')
        low, high = self.sensory_bounds
        if not (math.isfinite(low) and math.isfinite(high) and low < high):
            fail('sensory_bounds', list(self.sensory_bounds), 'finite [min, max], min < max')
