# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import copy

from curiosity_core.agent import CuriosityAgent
from curiosity_core.presets import preset_config
from curiosity_core.replay import ReplayChecker
import numpy as np


def _recording(turns=120, fail_every=9, updates=None):
    """Return (config, turn and snapshot messages); each turn's update goes to ``updates``."""
    config = preset_config('experiment2')
    agent = CuriosityAgent(config, 5)
    rng = np.random.default_rng(0)
    prototype = rng.normal(size=8)
    messages = [('tree', 0, agent.regions())]
    for t in range(turns):
        mark = agent.tree_mark()
        proposal = agent.propose()
        if t % fail_every == fail_every - 1:
            messages.append(('turn', t, False, proposal.goal, [], [], 0.0))
        else:
            seen = abs(proposal.goal[0] - 55) < 40
            observed = (prototype + rng.normal(0, .1, 8) if seen else -np.ones(8))
            observed = observed.astype(np.float32)
            outcome = agent.observe(proposal, observed)
            messages.append(('turn', t, True, proposal.goal, outcome.prediction, observed,
                             outcome.competence))
        messages.append(('tree', t, agent.regions()))
        if updates is not None:
            updates.append(('update', t, mark[1], agent.regions_since(mark)))
    return config, messages


def _play(config, messages):
    checker = ReplayChecker(config)
    for message in messages:
        if message[0] == 'turn':
            checker.on_turn(*message[1:])
        else:
            checker.on_snapshot(*message[1:])
    return checker


def test_replay_rebuilds_the_recorded_regions():
    config, messages = _recording()
    checker = _play(config, messages)
    assert len(checker.checks) == 121 and all(check.matches for check in checker.checks)
    assert checker.pending == [] and checker.competence_mismatches == 0


def test_replay_copes_with_snapshots_that_arrive_before_their_turn():
    config, messages = _recording(turns=60)
    swapped = list(messages)
    for i in range(1, len(swapped) - 1, 2):
        swapped[i], swapped[i + 1] = swapped[i + 1], swapped[i]     # tree before its turn
    checker = _play(config, swapped)
    assert len(checker.checks) == 61 and all(check.matches for check in checker.checks)


def test_replay_reports_a_region_that_differs():
    config, messages = _recording(turns=60)
    tampered = copy.deepcopy(messages)
    last = tampered[-1][2]
    last[-1]['learning_progress'] += 0.5
    checker = _play(config, tampered)
    assert not checker.checks[-1].matches
    assert 'learning_progress' in checker.checks[-1].problems[0]
    assert all(check.matches for check in checker.checks[:-1])


def test_replay_refuses_a_malformed_recorded_turn():
    config, messages = _recording(turns=20)
    bad = list(messages)
    kind, index, ok, goal, prediction, observed, competence = bad[3]
    observed = observed.copy()
    observed[2] = np.nan
    bad[3] = (kind, index, ok, goal, prediction, observed, competence)
    checker = _play(config, bad)
    assert checker.refused and 'observed_vector: [2] is nan' in checker.refused[0][1]


def test_a_refused_corrupt_copy_does_not_shadow_the_real_turn():
    # A damaged copy of a turn arrives first (refused), then the real one: the real one is
    # learned, and every snapshot still matches.
    config, messages = _recording(turns=40)
    kind, index, ok, goal, prediction, observed, competence = messages[3]
    corrupt = observed.copy()
    corrupt[0] = np.inf
    played = messages[:3] + [(kind, index, ok, goal, prediction, corrupt, competence)] + \
        messages[3:]
    checker = _play(config, played)
    assert [i for i, _ in checker.refused] == [index]
    assert len(checker.checks) == 41 and all(check.matches for check in checker.checks)


def test_a_second_copy_of_a_turn_is_ignored_and_named_when_it_differs():
    config, messages = _recording(turns=40)
    kind, index, ok, goal, prediction, observed, competence = messages[5]
    other = observed.copy()
    other[0] += 0.25
    played = messages[:6] + [messages[5], (kind, index, ok, goal, prediction, other,
                                           competence)] + messages[6:]
    checker = _play(config, played)
    # The identical re-delivery says nothing; the copy with other values is named.
    assert checker.duplicates == [(index, 'another copy with other values came after the one '
                                          'replayed; ignored')]
    assert checker.refused == [] and all(check.matches for check in checker.checks)


def _recording_with_updates(turns=120, fail_every=9):
    """Return (config, turn messages, update messages) of a run that publishes updates."""
    updates = []
    config, messages = _recording(turns, fail_every, updates)
    return config, [m for m in messages if m[0] == 'turn'], updates


def test_replay_checks_every_update_whatever_the_order():
    config, turns, updates = _recording_with_updates()
    rng = np.random.default_rng(1)
    for order in ('updates last', 'updates first', 'interleaved at random'):
        if order == 'updates last':
            messages = turns + updates
        elif order == 'updates first':
            messages = updates + turns
        else:           # each topic in its order, no order between the two (as DDS gives)
            streams, messages = [list(turns), list(updates)], []
            while any(streams):
                stream = streams[int(rng.integers(2))] if all(streams) else max(streams)
                messages.append(stream.pop(0))
        checker = ReplayChecker(config, 5)
        for message in messages:
            if message[0] == 'turn':
                checker.on_turn(*message[1:])
            else:
                checker.on_update(*message[1:])
        assert len(checker.checks) == 120 and checker.pending == [], order
        assert all(check.matches and check.update for check in checker.checks), order


def test_replay_reports_an_update_that_differs():
    config, turns, updates = _recording_with_updates(turns=40)
    _, t, base, regions = updates[30]
    tampered = [dict(r) for r in regions]
    tampered[-1]['learning_progress'] += 0.5
    updates[30] = ('update', t, base, tampered)
    checker = ReplayChecker(config, 5)
    for message in turns + updates:
        (checker.on_turn if message[0] == 'turn' else checker.on_update)(*message[1:])
    wrong = [check for check in checker.checks if not check.matches]
    assert [check.turn_index for check in wrong] == [30]
    assert 'learning_progress' in wrong[0].problems[0]


def test_turns_that_never_arrived_are_named_once_and_a_refused_turn_is_no_gap():
    config, messages = _recording(turns=40)
    turns = [m for m in messages if m[0] == 'turn']
    lost = {turns[i][1] for i in range(4)} | {turns[20][1]}
    checker = _play(config, [m for m in messages if m[0] != 'turn' or m[1] not in lost])
    assert checker.gaps == [(0, 3), (20, 20)]
    assert not all(check.matches for check in checker.checks)

    bad = [m if m[0] != 'turn' or m[1] != 5 or not m[2] else
           m[:5] + (np.full(8, np.nan, np.float32),) + m[6:] for m in messages]
    checker = _play(config, bad)
    assert [index for index, _ in checker.refused] == [5] and checker.gaps == []
