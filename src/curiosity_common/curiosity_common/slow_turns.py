# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""
Slow turns: a turn much slower than the run's usual one, and the phase that waited.

A stall (a lost frame repaired at the next heartbeat, a peer gone for a while) otherwise passes
without a word: the turn succeeds, only later. `SlowTurns.check(record)` compares a successful
turn's time (motion + perception + models, as the TurnRecord measured them) with the median of
the run's recent successful turns and returns a line naming each phase's time when the turn
took more than `factor` times the median and more than `floor_s`; None otherwise.
"""

from collections import deque
import statistics

from curiosity_common.status import STATUS_OK

PHASES = (('motion', 'motion_time_s', 'goal sent to result'),
          ('perception', 'perception_time_s', 'Perceive call'),
          ('models', 'model_time_s', 'prediction and updates'))


class SlowTurns:
    """Watches the turns' times; says which turn was slow and where it waited."""

    def __init__(self, factor=5.0, floor_s=1.0, window=50, warm_up=5):
        self.factor, self.floor_s, self.warm_up = factor, floor_s, warm_up
        self._recent = deque(maxlen=window)

    def check(self, record):
        """Return the slow-turn line of record, or None (failed turns are not timed)."""
        if record.status != STATUS_OK:
            return None
        times = {name: float(getattr(record, field)) for name, field, _ in PHASES}
        total = sum(times.values())
        line = None
        if len(self._recent) >= self.warm_up:
            median = statistics.median(self._recent)
            if total > self.floor_s and total > self.factor * median:
                slowest = max(times, key=times.get)
                what = {name: why for name, _, why in PHASES}[slowest]
                parts = ', '.join(f'{name} {seconds:.2f} s' for name, seconds in times.items())
                line = (f'turn {record.index} took {total:.2f} s, {total / median:.0f}x the '
                        f'median {median:.2f} s of the last {len(self._recent)} turns; it '
                        f'waited in {slowest} ({what}): {parts}')
        self._recent.append(total)
        return line
