# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""The tree rebuilt from a snapshot and per-turn updates equals the full tree at every turn."""

import copy
from types import SimpleNamespace

from curiosity_common.tree_updates import (is_snapshot_turn, tree_states, TreeState,
                                           TreeUpdateError)
from curiosity_core.agent import CuriosityAgent
from curiosity_core.presets import preset_config
import numpy as np
import pytest
from test_agent import world


def updates(preset, seed=3, turns=400, fail_every=9):
    """Yield (turn, base point count, update regions, full regions) of a toy run."""
    agent = CuriosityAgent(preset_config(preset), seed)
    env = np.random.default_rng(seed + 1)
    for t in range(turns):
        mark = agent.tree_mark()
        proposal = agent.propose()
        if not (fail_every and t % fail_every == fail_every - 1):
            agent.observe(proposal, world(proposal.goal, env))
        yield t, mark[1], agent.regions_since(mark), agent.regions()


@pytest.mark.parametrize('preset', ['experiment1', 'experiment2'])
def test_updates_rebuild_every_turns_tree_exactly(preset):
    state = TreeState()
    state.apply_snapshot(0, CuriosityAgent(preset_config(preset), 3).regions())
    sizes, splits = [], 0
    for turn, base, changed, full in updates(preset):
        assert state.apply_update(turn, base, changed)
        assert state.regions() == full, f'turn {turn}'
        assert state.turn_index == turn
        sizes.append(sum(len(r['point_turn_indices']) for r in changed))
        splits += any(r['id'] >= len(full) - 2 and r['is_leaf'] for r in changed)
    assert len(full) > 9 and splits >= 4
    # Per turn, an update carries the new point along its path and a split's children: bounded
    # by the leaf size and depth, not by the run's length.
    config = preset_config(preset)
    assert max(sizes) <= 2 * config.max_points_per_region + 2 * config.max_depth + 2


def test_a_failed_turn_updates_nothing():
    for turn, base, changed, full in updates('experiment2', turns=9, fail_every=9):
        pass
    assert turn == 8 and changed == [] and base == full[0]['point_count'] == 8


def test_a_snapshot_between_updates_resyncs_and_stale_updates_are_skipped():
    stream = list(updates('experiment2', turns=120))
    state = TreeState()
    with pytest.raises(TreeUpdateError, match='no snapshot'):
        state.apply_update(*stream[0][:3])
    state.apply_snapshot(50, stream[50][3])
    for turn, base, changed, full in stream[40:51]:
        assert not state.apply_update(turn, base, changed)      # already in the snapshot
    with pytest.raises(TreeUpdateError, match='updates are missing'):
        state.apply_update(*stream[53][:3])                       # 51 and 52 lost
    assert state.regions() == stream[50][3] and state.turn_index == 50
    for turn, base, changed, full in stream[51:]:
        assert state.apply_update(turn, base, changed)
    assert state.regions() == stream[-1][3]


def test_a_malformed_update_is_refused_and_the_tree_held_stays():
    stream = list(updates('experiment2', turns=60, fail_every=0))
    state = TreeState()
    state.apply_snapshot(40, stream[40][3])
    turn, base, changed, _ = stream[41]
    orphan = [dict(changed[-1], id=999, parent_id=998)]
    with pytest.raises(TreeUpdateError, match='parent 998 is unknown'):
        state.apply_update(turn, base, orphan)
    miscounted = [dict(r, point_count=r['point_count'] + 1) for r in changed]
    with pytest.raises(TreeUpdateError, match='would hold'):
        state.apply_update(turn, base, miscounted)
    assert state.regions() == stream[40][3]


def test_snapshot_turns_double():
    assert [t for t in range(70) if is_snapshot_turn(t)] == [0, 1, 3, 7, 15, 31, 63]


def test_tree_states_from_messages_in_any_order_and_across_a_lost_update():
    stream = list(updates('experiment2', turns=80))
    full = {turn: regions for turn, _, _, regions in stream}
    initial = CuriosityAgent(preset_config('experiment2'), 3).regions()
    snapshots = [SimpleNamespace(turn_index=0, regions=initial)] + [
        SimpleNamespace(turn_index=t, regions=full[t]) for t in (0, 1, 3, 7, 15, 31, 63, 79)]
    messages = [SimpleNamespace(turn_index=t, base_point_count=b, regions=c)
                for t, b, c, _ in stream]
    rng = np.random.default_rng(2)
    for shuffled_snapshots, shuffled_updates in ((snapshots, messages),
                                                 (rng.permutation(snapshots).tolist(),
                                                  rng.permutation(messages).tolist())):
        states = [(t, copy.deepcopy(r))
                  for t, r in tree_states(shuffled_snapshots, shuffled_updates)]
        assert [t for t, _ in states] == [0] + list(range(80))
        assert states[0][1] == initial
        assert all(regions == full[t] for t, regions in states[1:])
    problems = []
    lost = messages[:40] + messages[41:]                  # turn 40's update never recorded
    states = {t: copy.deepcopy(r) for t, r in tree_states(snapshots, lost, problems)}
    assert 'updates are missing' in problems[0]
    assert 40 not in states and 62 not in states and states[63] == full[63]
    assert states[79] == full[79]
