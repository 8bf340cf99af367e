# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0
"""Resume from a recorded bag: the re-derived agent is the uninterrupted run's, RNG included."""

from curiosity_bag.bag_layout import bag_topics
from curiosity_bag.bag_reader import lineage, RunBag
from curiosity_bag.bag_writer import BagWriter
from curiosity_bag.synthetic import info, STORE, turn_cdr
from curiosity_common.topics import TURN_TOPIC
from curiosity_core.agent import CuriosityAgent
from curiosity_core.presets import preset_config
from curiosity_core.resume import rederive, ResumeError
import numpy as np
import pytest


CONFIG = preset_config('experiment2')
PROTOTYPE = np.linspace(-0.5, 0.8, 8)


def world(goal):
    """Return what the fake peers' world shows: a 'cat' near +55 deg, nothing elsewhere."""
    return (PROTOTYPE if abs(goal[0] - 55.0) < 40.0 else -np.ones(8)).astype(np.float32)


def live_turns(agent, count, fail_every=7):
    """Run `count` live turns; return their (index, goal, observed, status, competence)."""
    out = []
    for _ in range(count):
        proposal = agent.propose()
        if proposal.turn_index % fail_every == fail_every - 1:
            out.append((proposal.turn_index, proposal.goal, world(proposal.goal), 2, 0.0))
            continue
        observed = world(proposal.goal)
        outcome = agent.observe(proposal, observed)
        out.append((proposal.turn_index, proposal.goal, observed, 0, outcome.competence))
    return out


def record(path, turns, seed, parent=''):
    writer = BagWriter(path, path.name, bag_topics(), STORE, info(seed, parent), split_turns=20)
    for index, goal, observed, status, competence in turns:
        writer.write(TURN_TOPIC, (index + 1) * 10**6, turn_cdr(
            index, seed, goal, observed, status, competence))
    writer.close()


def test_resumed_agent_continues_as_the_uninterrupted_run(tmp_path):
    seed = 11
    uninterrupted = CuriosityAgent(CONFIG, seed)
    turns = live_turns(uninterrupted, 150)
    bag = tmp_path / 'parent'
    record(bag, turns[:100], seed)
    resumed = rederive(CONFIG, seed, RunBag(bag).turns())
    reference = CuriosityAgent(CONFIG, seed)
    live_turns(reference, 100)
    assert resumed.rng.bit_generator.state == reference.rng.bit_generator.state
    assert resumed.regions() == reference.regions()
    assert (resumed.turns, resumed.learned) == (reference.turns, reference.learned)
    # The next 50 turns are those of the uninterrupted run, goal for goal.
    more = live_turns(resumed, 50)
    for (i, goal, _, status, competence), (j, goal2, _, status2, competence2) in zip(
            more, turns[100:]):
        assert i == j and np.array_equal(goal, goal2) and competence == competence2
    assert resumed.regions() == uninterrupted.regions()


def test_a_chain_of_resumes_is_read_from_its_first_run(tmp_path):
    seed = 4
    turns = live_turns(CuriosityAgent(CONFIG, seed), 60)
    record(tmp_path / 'a', turns[:25], seed)
    record(tmp_path / 'b', turns[25:40], seed, parent='a')
    record(tmp_path / 'c', turns[40:], seed, parent='b')
    chain = lineage(tmp_path / 'c')
    assert [run.path.name for run in chain] == ['a', 'b', 'c']
    agent = rederive(CONFIG, seed, [t for run in chain for t in run.turns()])
    reference = CuriosityAgent(CONFIG, seed)
    live_turns(reference, 60)
    assert agent.regions() == reference.regions()


def test_a_record_of_another_seed_or_with_a_gap_is_refused(tmp_path):
    turns = live_turns(CuriosityAgent(CONFIG, 1), 30)
    record(tmp_path / 'run', turns, 1)
    recorded = RunBag(tmp_path / 'run').turns()
    with pytest.raises(ResumeError, match='turn 0 was made with seed 1, not 2'):
        rederive(CONFIG, 2, recorded)
    narrower = preset_config('experiment2', motor_low=(-90.0, -80.0), motor_high=(90.0, 80.0))
    with pytest.raises(ResumeError, match='turn 0 goal .*another preset'):
        rederive(narrower, 1, recorded)
    with pytest.raises(ResumeError, match='turn 0 is marked OK but observed_vector'):
        rederive(preset_config('baseline'), 1, recorded)        # 1-d presence vectors
    with pytest.raises(ResumeError, match='turn 12 is missing'):
        rederive(CONFIG, 1, recorded[:12] + recorded[13:])
