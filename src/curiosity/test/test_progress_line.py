# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The curiosity node's line per turn."""

from curiosity.node import progress_line
from curiosity_core.turn_loop import TurnRecord


def _record(**fields):
    values = {'index': 16, 'seed': 0, 'goal': (55.04, 12.4), 'goal_was_random': False,
              'region_id': 5, 'category_id': 5, 'object_present': True, 'competence': 0.8123,
              'region_count': 14}
    values.update(fields)
    return TurnRecord(**values)


def test_a_turn_of_a_run_of_n_turns():
    assert progress_line(17, 300, _record()) == (
        'turn 17/300: goal (55.0\u00b0, 12 mm), object seen, category 5, competence 0.812, '
        '14 categories')


def test_a_run_until_stopped_has_no_total():
    line = progress_line(4, 0, _record(object_present=False, goal=(-170.0, -80.0)))
    assert line.startswith('turn 4: goal (-170.0\u00b0, -80 mm), nothing seen, ')
