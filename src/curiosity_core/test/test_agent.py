# Copyright 2026 The Curious Cozmo authors. SPDX-License-Identifier: Apache-2.0

import dataclasses

from curiosity_core.agent import CuriosityAgent, InvalidObservation
from curiosity_core.config import AgentConfig
from curiosity_core.interest_tree import diff_regions
from curiosity_core.presets import preset_config, PRESET_NAMES
import numpy as np
import pytest

DIM = 6
PROTOTYPES = np.random.default_rng(42).normal(size=(2, DIM))


def world(goal, rng):
    """Return what a toy arena shows: a cat near +55 deg, an elephant near 180, else -1s."""
    rotation, distance = goal
    if abs(rotation - 55) < 30:
        return PROTOTYPES[0] * (1 + distance / 200) + rng.normal(0, 0.05, DIM)
    if abs(rotation) > 150:
        return PROTOTYPES[1] + rng.normal(0, 0.05, DIM)
    return -np.ones(DIM)


def run(config, seed, turns=150, fail_every=0):
    agent = CuriosityAgent(config, seed)
    env = np.random.default_rng(seed + 1)
    log, records = [], []
    for t in range(turns):
        proposal = agent.propose()
        if fail_every and t % fail_every == fail_every - 1:
            log.append((proposal.goal.tolist(), proposal.was_random, None))
            continue                                     # e.g. the motion timed out
        observed = world(proposal.goal, env)
        outcome = agent.observe(proposal, observed)
        log.append((proposal.goal.tolist(), proposal.was_random, outcome.competence))
        records.append((proposal.turn_index, proposal.goal, outcome.prediction,
                        observed.astype(np.float32)))
    return agent, log, records


@pytest.mark.parametrize('preset', PRESET_NAMES)
def test_same_seed_same_turns(preset):
    config = preset_config(preset, sensory_dim=1 if preset == 'baseline' else 0)
    if preset == 'baseline':
        config = dataclasses.replace(config, sensory_dim=DIM)
    _, first, _ = run(config, 7, turns=80)
    _, second, _ = run(config, 7, turns=80)
    _, other, _ = run(config, 8, turns=80)
    assert first == second
    assert first != other


@pytest.mark.parametrize('preset', ['experiment1', 'experiment2'])
def test_rebuilt_state_equals_the_live_one(preset):
    config = preset_config(preset)
    live, _, records = run(config, 3, turns=200, fail_every=7)
    assert live.learned == len(records) < live.turns == 200
    rebuilt = CuriosityAgent.rebuild(config, 3, records)
    assert len(live.tree.nodes) > 5
    assert diff_regions(live.regions(), rebuilt.regions()) == []
    assert live.regions() == rebuilt.regions()          # to the last bit
    assert np.array_equal(live.sensorimotor.neighbours.points.values,
                          rebuilt.sensorimotor.neighbours.points.values)
    query = np.array([50.0, 10.0])
    rng = np.random.default_rng(0)
    assert np.array_equal(live.sensorimotor.predict(query, rng),
                          rebuilt.sensorimotor.predict(query, rng))


def test_dimension_comes_from_the_first_observation():
    agent = CuriosityAgent(preset_config('experiment2'), 0)
    proposal = agent.propose()
    assert proposal.prediction is None
    outcome = agent.observe(proposal, np.ones(5))
    assert outcome.prediction.shape == (5,) and agent.sensory_dim == 5
    assert agent.propose().prediction.shape == (5,)


@pytest.mark.parametrize('bad,named', [
    ([0.1, float('nan'), 0.3, 0.4], r'observed_vector: \[1\] is nan'),
    ([0.1, 0.2, float('inf'), 0.4], r'observed_vector: \[2\] is inf'),
    ([0.1, 0.2, 0.3], 'observed_vector: has 3 values; expected 4'),
    ([], 'observed_vector: has shape'),
    ('abc', 'observed_vector: is not a vector of numbers'),
])
def test_bad_observations_are_refused_and_reach_no_model(bad, named):
    agent = CuriosityAgent(preset_config('experiment1', sensory_dim=4), 0)
    agent.observe(agent.propose(), np.ones(4))
    before = (len(agent.tree), len(agent.sensorimotor), agent.regions())
    with pytest.raises(InvalidObservation, match=named) as error:
        agent.observe(agent.propose(), bad)
    assert error.value.field == 'observed_vector'
    assert (len(agent.tree), len(agent.sensorimotor), agent.regions()) == before
    agent.observe(agent.propose(), np.ones(4))           # the run goes on
    assert len(agent.tree) == 2


def test_rebuild_refuses_a_goal_outside_the_motor_box():
    with pytest.raises(InvalidObservation, match=r'goal.rotation_deg: 200.0 is outside'):
        CuriosityAgent.rebuild(AgentConfig(), 0, [(0, [200.0, 0.0], [1.0], [1.0])])


def test_config_errors_name_the_parameter():
    with pytest.raises(ValueError, match="'progress_window' is 30"):
        AgentConfig(progress_window=30)
    with pytest.raises(ValueError, match="'split_rule' is 'random'"):
        AgentConfig(split_rule='random')
    with pytest.raises(ValueError, match="'preset' is 'bogus'; expected one of"):
        preset_config('bogus')
    with pytest.raises(ValueError, match="'rotation_deg bounds'"):
        AgentConfig(motor_low=(200.0, -80.0))


def test_presets_follow_the_paper():
    for name in PRESET_NAMES:
        config = preset_config(name)
        assert (config.max_points_per_region, config.epsilon, config.progress_window) == \
            (30, 0.1, 10)
    assert preset_config('baseline').competence == 'euclidean_exp'
    assert preset_config('experiment1').split_rule == 'best_interest'
    assert {preset_config(n).split_rule for n in ('experiment2', 'experiment3')} == \
        {'variance_cosine'}


def test_warm_up_loads_every_compiled_kernel():
    from curiosity_core.agent import warm_up
    from curiosity_core.neighbours import scan_nearest
    from curiosity_core.sensorimotor import lwlr_predict
    from curiosity_core.split_rules import best_interest_value
    assert warm_up() >= 0.0
    # (solve_normal and side_progress are compiled into their callers.)
    for kernel in (scan_nearest, lwlr_predict, best_interest_value):
        assert kernel.signatures, kernel
