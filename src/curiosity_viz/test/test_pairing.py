# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Pairing by stamp: any arrival order, a bounded buffer, failed turns with fewer parts."""

import itertools
import random

from curiosity_common import status
from curiosity_viz.pairing import FRAME, OBSERVATION, parts_of, StampPairer, TURN
import pytest


class FakeTurn:
    def __init__(self, index, turn_status=status.STATUS_OK):
        self.index, self.status = index, turn_status


def _pairer(capacity=4):
    return StampPairer(lambda turn: parts_of(turn.status), capacity=capacity)


def _parts(index, turn_status=status.STATUS_OK):
    turn = FakeTurn(index, turn_status)
    return [(TURN, turn)] + [(kind, f'{kind} {index}') for kind in sorted(parts_of(turn_status))]


def test_the_parts_each_status_comes_with():
    assert parts_of(status.STATUS_OK) == {FRAME, OBSERVATION}
    assert parts_of(status.STATUS_INVALID_OBSERVATION) == {FRAME, OBSERVATION}
    assert parts_of(status.STATUS_PERCEPTION_FAILED) == {FRAME}
    assert parts_of(status.STATUS_PERCEPTION_TIMEOUT) == {FRAME}
    assert parts_of(status.STATUS_MOTION_FAILED) == set()
    assert parts_of(status.STATUS_MOTION_TIMEOUT) == set()


@pytest.mark.parametrize('order', list(itertools.permutations(range(3))))
def test_a_turn_completes_on_its_last_part_in_any_order(order):
    pairer = _pairer()
    parts = _parts(0)
    results = [pairer.add((5, 0), *parts[i]) for i in order]
    assert results[:2] == [None, None]
    done = results[2]
    assert done[FRAME] == 'frame 0' and done[OBSERVATION] == 'observation 0'
    assert done[TURN].index == 0 and len(pairer) == 0 and pairer.completed == 1


def test_failed_turns_complete_with_the_parts_they_have():
    pairer = _pairer()
    assert pairer.add((1, 0), FRAME, 'frame') is None
    assert set(pairer.add((1, 0), TURN, FakeTurn(1, status.STATUS_PERCEPTION_FAILED))) == {
        TURN, FRAME}
    assert set(pairer.add((2, 0), TURN, FakeTurn(2, status.STATUS_MOTION_TIMEOUT))) == {TURN}
    assert len(pairer) == 0 and pairer.dropped == 0


def test_interleaved_turns_in_random_order_all_pair_with_their_own_parts():
    rng = random.Random(3)
    for _ in range(50):
        pairer = _pairer(capacity=8)
        statuses = [rng.choice([status.STATUS_OK, status.STATUS_PERCEPTION_FAILED,
                                status.STATUS_MOTION_FAILED]) for _ in range(40)]
        messages = [(i, part) for i, s in enumerate(statuses) for part in _parts(i, s)]
        # DDS keeps order within a topic only, and a turn's parts arrive close together:
        # shuffle within windows of 3 turns.
        shuffled = []
        for start in range(0, len(messages), 9):
            window = messages[start:start + 9]
            rng.shuffle(window)
            shuffled += window
        done = [pairer.add((i, 0), kind, value) for i, (kind, value) in shuffled]
        done = [d for d in done if d is not None]
        assert sorted(d[TURN].index for d in done) == list(range(40))
        for d in done:
            i = d[TURN].index
            assert set(d) == {TURN} | parts_of(statuses[i])
            assert all(d[k] == f'{k} {i}' for k in d if k != TURN)
        assert len(pairer) == 0 and pairer.dropped == 0 and pairer.late == 0


def test_the_buffer_holds_at_most_capacity_turns_and_counts_what_it_drops():
    pairer = _pairer(capacity=3)
    for i in range(10):                     # frames whose turns never come
        assert pairer.add((i, 0), FRAME, i) is None
        assert len(pairer) <= 3
    assert len(pairer) == 3 and pairer.dropped == 7
    # A dropped turn's part coming later is ignored, not held again.
    assert pairer.add((0, 0), TURN, FakeTurn(0)) is None and pairer.late == 1
    # The turns still held complete as usual.
    pairer.add((9, 0), OBSERVATION, 'o')
    assert pairer.add((9, 0), TURN, FakeTurn(9)) is not None


def test_a_part_after_its_turn_was_handed_over_is_late():
    pairer = _pairer()
    for kind, value in _parts(0):
        pairer.add((0, 0), kind, value)
    assert pairer.add((0, 0), FRAME, 'again') is None
    assert pairer.late == 1 and len(pairer) == 0


def test_the_same_part_twice_keeps_the_newest():
    pairer = _pairer()
    pairer.add((0, 0), FRAME, 'old')
    pairer.add((0, 0), FRAME, 'new')
    pairer.add((0, 0), OBSERVATION, 'o')
    assert pairer.add((0, 0), TURN, FakeTurn(0))[FRAME] == 'new'


def test_bad_arguments_are_refused():
    with pytest.raises(ValueError, match='capacity must be >= 1'):
        StampPairer(lambda t: set(), capacity=0)
    with pytest.raises(ValueError, match="kind 'pose' is not one of"):
        _pairer().add((0, 0), 'pose', None)
