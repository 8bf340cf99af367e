# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The log filter: every distinct line passes; identical repeats are held back and counted."""

from grounding.repeats import RepeatFilter


def test_four_different_bad_turns_give_four_lines_at_once():
    lines = RepeatFilter(window_s=5.0)
    out = [line for k in range(4) for line in lines.lines(f'turn ignored: turn {k}', 1.0)]
    assert out == [f'turn ignored: turn {k}' for k in range(4)]
    assert lines.suppressed == 0


def test_identical_repeats_are_counted_and_reported_after_the_window():
    lines = RepeatFilter(window_s=5.0)
    assert lines.lines('turn ignored: turn 7', 0.0) == ['turn ignored: turn 7']
    assert lines.lines('turn ignored: turn 7', 1.0) == []
    assert lines.lines('turn ignored: turn 7', 2.0) == []
    assert lines.suppressed == 2
    out = lines.lines('turn ignored: turn 7', 6.0)
    assert len(out) == 2 and 'repeated 2 more time(s) within 5 s' in out[0]
    assert out[1] == 'turn ignored: turn 7'


def test_flush_reports_what_is_still_held_and_the_table_stays_bounded():
    lines = RepeatFilter(window_s=5.0, max_lines=3)
    lines.lines('a', 0.0)
    lines.lines('a', 0.1)
    out = [line for name in 'bcd' for line in lines.lines(name, 0.2)]
    assert out[:3] == ['b', 'c', 'd'] and 'a [repeated 1 more' in out[3]
    assert lines.flush() == []
    lines.lines('e', 0.3)
    lines.lines('e', 0.4)
    assert ['repeated 1 more' in line for line in lines.flush()] == [True]
