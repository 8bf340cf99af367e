# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""When the recorder takes a run as ended (RunEnd): last turn and final tree, or the node gone."""

from curiosity_bag.recorder_node import RunEnd

LIVE_STREAM = 2**40          # the bridge numbers its live-stream frames from here


def _fed(turns_requested, indices, snapshots=()):
    end = RunEnd()
    end.on_run_info(turns_requested)
    for index in indices:
        end.on_turn(index, frame_index=index)
    for turn_index in snapshots:
        end.on_snapshot(turn_index)
    return end


def test_a_run_ends_with_its_last_turn_and_the_tree_after_it():
    end = _fed(10, range(9), snapshots=(0, 1, 3, 7))
    assert not end.ended
    assert end.on_turn(9, 9) is None                  # the snapshot of turn 9 is still to come
    reason = end.on_snapshot(9)
    assert reason == 'its 10 turns and the tree after the last (turn 9) are recorded'
    assert end.ended and end.on_snapshot(9) is None   # said once


def test_the_order_they_arrive_in_does_not_matter():
    end = RunEnd()
    end.on_snapshot(4)
    for index in (4, 0, 3, 1, 2):
        end.on_turn(index, index)
    assert not end.ended                              # the RunInfo has not come
    assert end.on_run_info(5)                         # a recorder started after the run


def test_a_resumed_run_counts_its_own_turns():
    # The parent ran turns 0-49: the child's RunInfo asks for 20 more, indices 50-69, and its
    # first snapshot (the parent's tree) is at turn 49.
    end = _fed(20, range(50, 69), snapshots=(49, 63))
    assert not end.ended
    end.on_turn(69, 69)
    assert end.on_snapshot(69) and end.ended


def test_failed_turns_count_as_turns():
    # A failed turn is published (and recorded) like any other; it is not learned from, so
    # the tree's point count lags, but the snapshot of the last turn still comes.
    end = _fed(3, (0, 1, 2), snapshots=(2,))
    assert end.ended


def test_a_run_until_stopped_ends_only_when_its_node_leaves():
    end = _fed(0, range(500), snapshots=(255, 499))
    assert not end.ended
    assert end.on_publisher_left() == 'the curiosity node left the graph after 500 turns'
    end = _fed(300, range(120))
    assert end.on_publisher_left() == ('the curiosity node left the graph after 120 of 300 '
                                       'turns')
    assert RunEnd().on_publisher_left() is None      # no run yet: nothing ended


def test_after_the_end_only_a_turns_own_ground_truth_is_kept():
    end = _fed(2, (0, 1))
    assert end.keep_ground_truth(LIVE_STREAM + 5)     # before the end: everything
    end.on_snapshot(1)
    assert end.ended
    assert not end.keep_ground_truth(LIVE_STREAM + 6)
    assert not end.keep_ground_truth(LIVE_STREAM + 7)
    assert end.keep_ground_truth(1)                   # turn 1's frame, come late
    assert end.truth_dropped == 2
